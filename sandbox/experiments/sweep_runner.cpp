#include "sandbox/experiments/sweep_runner.h"

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <thread>

#include "sandbox/experiments/sweep_folder.h"
#include "sandbox/model/atomic_file.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/version.h"
#include "sandbox/recording/summary_json.h"
#include "sandbox/run/drawing.h"
#include "sandbox/run/run.h"

namespace carry::sandbox {

namespace fs = std::filesystem;

namespace {

// In the child: one point, start to end. Returns the process's exit code.
int run_point(const Sweep& sweep, const SweepPoint& p, const std::string& dir, const SweepOptions& o) {
  try {
    fs::create_directories(dir);
    Json m;
    m["program"] = "carry";
    m["version"] = kVersion;
    m["command_line"] = o.command_line;
    m["sweep_file"] = sweep.def.file;
    m["point"] = p.id;
    m["hash"] = p.hash;
    Json values = Json::object();
    for (const auto& [k, v] : p.values) values[k] = v;
    m["values"] = values;
    m["scenario"] = p.scenario_yaml;
    write_file_atomically((fs::path(dir) / "scenario.yaml").string(), p.scenario_yaml);
    write_file_atomically((fs::path(dir) / "manifest.json").string(), m.dump(2) + "\n");
    fs::remove(fs::path(dir) / "summary.json");  // an older run's, of another scenario or unfinished
    Scenario s = p.scenario;
    if (!sweep.def.telemetry) s.outputs.telemetry.clear();
    RunOptions r;
    r.out_dir = dir;
    r.stop = o.stop;
    r.progress = false;
    r.figures = sweep.def.figures;
    r.drawing = o.drawing;
    if (sweep.def.video) {
      VideoOptions v;
      v.path = (fs::path(dir) / "run.mp4").string();
      r.video = v;
    }
    const RunResult result = run_scenario(s, r);
    return result.info.interrupted ? 3 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: point %d (%s): %s\n", p.id, dir.c_str(), e.what());
    return 1;
  }
}

// In the child, on a thread of its own: glibc gives the first new thread an arena of its
// own, fresh pages, so the run's allocations no longer land in the parent's heap, where
// each first write to a page shared since fork copies it (a sweep of paper_n6 spends a
// third less beyond its runs' own time: docs/performance.md, "Sweeps").
int run_point_in_child(const Sweep& sweep, const SweepPoint& p, const std::string& dir, const SweepOptions& o) {
  int code = 1;
  std::thread worker;
  try {
    worker = std::thread([&] { code = run_point(sweep, p, dir, o); });
  } catch (const std::system_error&) {  // no thread to be had: the same run, without the arena
    return run_point(sweep, p, dir, o);
  }
  worker.join();
  return code;
}

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

}  // namespace

std::string run_dir(const std::string& out_dir, int id) {
  char name[16];
  std::snprintf(name, sizeof name, "%05d", id);
  return (fs::path(out_dir) / "runs" / name).string();
}

std::string run_state(const std::string& dir, const std::string& hash) {
  if (!fs::exists(fs::path(dir) / "manifest.json")) return "not started";
  try {
    const auto m = Json::parse(read_whole_file((fs::path(dir) / "manifest.json").string()));
    if (m.value("hash", "") != hash) return "another scenario";
  } catch (const std::exception&) {
    return "unreadable manifest";
  }
  try {
    const auto s = Json::parse(read_whole_file((fs::path(dir) / "summary.json").string()));
    return s.value("interrupted", true) ? "interrupted" : "complete";
  } catch (const std::exception&) {
    return "unfinished";  // missing or half-written: the worker stopped, or is still running
  }
}

bool run_complete(const std::string& dir, const std::string& hash) { return run_state(dir, hash) == "complete"; }

SweepReport run_sweep(const Sweep& sweep, const SweepOptions& o) {
  SweepReport report;
  if (!o.drawing && (sweep.def.video || sweep.def.figures))
    throw InputError(no_drawing_message(sweep.def.file + ": outputs.video or outputs.figures"));
  const auto lock = lock_sweep_folder(o.out_dir, o.shard, o.shards, o.force, o.command_line);
  report.taken_over = lock->taken_over();
  claim_sweep_folder(o.out_dir, sweep, o.force, o.command_line);
  std::vector<const SweepPoint*> todo;
  for (const auto& p : sweep.points) {
    if (p.id % o.shards != o.shard - 1) continue;
    ++report.selected;
    if (run_complete(run_dir(o.out_dir, p.id), p.hash))
      ++report.skipped;
    else
      todo.push_back(&p);
  }
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  // The free chunks of loading every point merged here once, not by each worker's first
  // allocations, which would also copy the pages they touch (measured: 4 % of a short run).
  malloc_trim(0);
  const bool bar = o.progress && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, const SweepPoint*> running;
  std::size_t next = 0;
  int done = 0;
  while (next < todo.size() || !running.empty()) {
    const bool stopping = o.stop && o.stop->load();
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const SweepPoint* p = todo[next++];
      std::fflush(nullptr);  // nothing buffered is written twice
      const pid_t pid = fork();
      if (pid == 0) _exit(run_point_in_child(sweep, *p, run_dir(o.out_dir, p->id), o));
      if (pid < 0) throw std::runtime_error("cannot start a worker process");
      running[pid] = p;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) continue;  // interrupted by a signal: look again
    const SweepPoint* p = running[pid];
    running.erase(pid);
    ++done;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && run_complete(run_dir(o.out_dir, p->id), p->hash))
      ++report.ran;
    else
      ++report.failed;
    if (bar) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = elapsed / done * static_cast<double>(todo.size() - done);
      std::fprintf(stderr, "\r  %d/%zu runs (%d skipped), %s elapsed, ETA %s   ", done, todo.size(), report.skipped,
                   clock_text(elapsed).c_str(), clock_text(eta).c_str());
    }
  }
  if (bar) std::fprintf(stderr, "\n");
  report.interrupted = o.stop && o.stop->load();
  return report;
}

}  // namespace carry::sandbox
