#pragma once
// Helpers shared by the tests: paths, running the carry executable, scenarios.

#include <string>

#include "sandbox/scenario.h"

namespace carry::test {

std::string source_path(const std::string& relative);
/// A fresh empty folder under the system temp dir.
std::string temp_dir(const std::string& name);
std::string read_text(const std::string& path);

struct Exec {
  int exit_code = -1;   ///< -1 if it died by a signal
  int signal = 0;
  std::string output;   ///< stdout and stderr together
};
/// Runs the carry executable with the given argument string (shell-quoted by the caller).
Exec run_carry(const std::string& args);

/// A scenario from YAML text (the loader's defaults for anything left out).
sandbox::Scenario scenario_from(const std::string& yaml);

}  // namespace carry::test
