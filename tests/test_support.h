#pragma once
// Helpers shared by the tests: paths, running the carry executable, scenarios.

#include <functional>
#include <string>
#include <vector>

#include "sandbox/model/scenario.h"
#include "sandbox/simulation/step_observer.h"

namespace carry::test {

std::string source_path(const std::string& relative);
/// A fresh empty folder under the system temp dir, private to this process.
std::string temp_dir(const std::string& name);
std::string read_text(const std::string& path);

struct Exec {
  int exit_code = -1;   ///< -1 if it died by a signal
  int signal = 0;
  std::string output;   ///< stdout and stderr together
};
/// Runs the carry executable with the given argument string (shell-quoted by the caller).
Exec run_carry(const std::string& args);
/// The same with another executable (a copy of carry's, say).
Exec run_program(const std::string& exe, const std::string& args);
/// The path of the carry executable under test.
std::string carry_exe();

/// Starts the carry executable in the background (stdout and stderr to `log`); returns its pid.
int spawn_carry(const std::vector<std::string>& args, const std::string& log);
/// Polls `holds` every 20 ms until it is true or `seconds` have passed; returns whether it holds.
/// Tests wait for a state this way, never for a fixed time (a loaded machine is slower).
bool wait_until(const std::function<bool()>& holds, double seconds = 60);
/// Whether process pid has a handler installed for signal sig (/proc/PID/status), so
/// that a test's signal reaches the handler rather than killing a process still starting.
bool catches_signal(int pid, int sig);
/// Waits for pid; returns its Exec (exit code or signal; output left in the log file).
Exec wait_carry(int pid);
/// Runs a shell command and returns its output (stdout and stderr).
std::string shell(const std::string& command);

/// Steps sim through the one loop (run/step_loop.h) to its end, calling each(sim)
/// after every step, as an observer would.
sandbox::RunInfo run_loop(sandbox::Simulation& sim,
                          const std::function<void(const sandbox::Simulation&)>& each = {});

/// A scenario from YAML text (the loader's defaults for anything left out).
sandbox::Scenario scenario_from(const std::string& yaml);

}  // namespace carry::test
