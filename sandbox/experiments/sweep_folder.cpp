#include "sandbox/experiments/sweep_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "sandbox/model/atomic_file.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/version.h"
#include "sandbox/recording/summary_json.h"

namespace carry::sandbox {

namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char h[256] = {};
  return gethostname(h, sizeof h - 1) == 0 ? h : "?";
}

int open_lock_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open the lock file: " + std::strerror(errno));
  return fd;
}

// The record a holder leaves in its lock file: "pid P on HOST since T: COMMAND".
void write_record(int fd, const std::string& command_line) {
  const std::time_t now = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::ostringstream r;
  r << "pid " << getpid() << " on " << host_name() << " since " << when << ": " << command_line << "\n";
  const std::string text = r.str();
  // The record is for people; the lock holds without it, so a failed write is let be.
  if (ftruncate(fd, 0) == 0) (void)!pwrite(fd, text.data(), text.size(), 0);
}

// Whether flock(fd, how | LOCK_NB) took the lock; false when another process holds it.
// A file system without locks is an error of its own, not "held".
bool try_lock(int fd, int how, const fs::path& path) {
  if (flock(fd, how | LOCK_NB) == 0) return true;
  if (errno == EWOULDBLOCK) return false;
  throw std::runtime_error(path.string() + ": cannot lock (" + std::strerror(errno) +
                           "); give --out on a file system with flock(2) locks");
}

std::string record_of(const fs::path& path) {
  std::string r = read_whole_file(path.string());
  while (!r.empty() && (r.back() == '\n' || r.back() == ' ')) r.pop_back();
  return r;
}

// Whether a record names a process of this host that no longer runs.
bool record_is_dead(const std::string& record) {
  int pid = 0;
  char host[256] = {};
  if (std::sscanf(record.c_str(), "pid %d on %255s", &pid, host) != 2 || pid <= 0) return false;
  return host == host_name() && kill(pid, 0) != 0 && errno == ESRCH;
}

// Who holds the folder: the shards whose locks are held, else the folder lock's record.
std::string holders(const fs::path& dir) {
  std::vector<std::string> shards;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir / "locks", ec)) {
    if (f.path().filename() == "claim.lock") continue;
    const int fd = ::open(f.path().c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    if (flock(fd, LOCK_SH | LOCK_NB) != 0) shards.push_back(f.path().stem().string() + ": " + record_of(f.path()));
    ::close(fd);
  }
  if (shards.empty()) return record_of(dir / "sweep.lock");
  std::string s;
  for (const auto& h : shards) s += (s.empty() ? "" : "; ") + h;
  return s;
}

std::string points_text(const Json& points) {
  std::string t;
  for (const auto& p : points) t += std::to_string(p.value("id", -1)) + ":" + p.value("hash", "") + " ";
  return t;
}

Json sweep_manifest(const Sweep& sweep, const std::string& command_line) {
  Json j;
  j["program"] = "carry";
  j["version"] = kVersion;
  j["command_line"] = command_line;
  j["sweep_file"] = sweep.def.file;
  j["sweep_text"] = read_whole_file(sweep.def.file);
  j["base"] = sweep.def.base;
  j["axes"] = sweep.def.axes;
  j["metrics"] = sweep.def.metrics;
  Json success = Json::array();
  for (const auto& c : sweep.def.success) success.push_back({{"field", c.field}, {"op", c.op}, {"value", c.value}});
  j["success"] = success;
  if (sweep.def.table.present) {
    Json counts = Json::array();
    for (const auto& [name, c] : sweep.def.table.counts)
      counts.push_back({{"name", name}, {"field", c.field}, {"op", c.op}, {"value", c.value}, {"text", c.text}});
    j["table"] = {{"counts", counts}, {"medians", sweep.def.table.medians}};
  }
  Json points = Json::array();
  for (const auto& p : sweep.points) {
    Json values = Json::object();
    for (const auto& [k, v] : p.values) values[k] = v;
    points.push_back({{"id", p.id}, {"hash", p.hash}, {"values", values}});
  }
  j["points"] = points;
  return j;
}

void remove_sweep_files(const fs::path& dir) {
  for (const char* name : {"runs", "plots", "slurm", "sweep.json", "results.csv", "aggregate.csv", "missing.csv", "table.csv", "table.md",
                           "sweep.sbatch"})
    fs::remove_all(dir / name);
}

}  // namespace

SweepLock::~SweepLock() {
  // Clear the records this process wrote (a record left behind is detected as stale by
  // the next holder), then release.
  for (int fd : {shard_fd_, folder_fd_}) {
    if (fd < 0) continue;
    if (fd == record_fd_) (void)!ftruncate(fd, 0);
    ::close(fd);
  }
}

std::unique_ptr<SweepLock> lock_sweep_folder(const std::string& out_dir, int shard, int shards, bool exclusive,
                                             const std::string& command_line) {
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  std::unique_ptr<SweepLock> lock(new SweepLock);
  const bool whole = exclusive || shards == 1;
  const std::string before = record_of(dir / "sweep.lock");
  lock->folder_fd_ = open_lock_file(dir / "sweep.lock");
  if (!try_lock(lock->folder_fd_, whole ? LOCK_EX : LOCK_SH, dir / "sweep.lock")) {
    const std::string who = holders(dir);
    throw InputError(out_dir + ": another carry sweep is running in this folder (" + who +
                     (record_is_dead(who) ? "; that process is gone, its worker processes are still running" : "") +
                     "); wait for it to end, stop it, or give this sweep its own --out");
  }
  if (whole) {
    write_record(lock->folder_fd_, command_line);
    lock->record_fd_ = lock->folder_fd_;
    if (!before.empty() && record_is_dead(before)) lock->taken_over_ = before;
    return lock;
  }
  fs::create_directories(dir / "locks");
  const fs::path shard_path = dir / "locks" / ("shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".lock");
  const std::string shard_before = record_of(shard_path);
  lock->shard_fd_ = open_lock_file(shard_path);
  if (!try_lock(lock->shard_fd_, LOCK_EX, shard_path))
    throw InputError(out_dir + ": shard " + std::to_string(shard) + "/" + std::to_string(shards) +
                     " is running already (" + record_of(shard_path) + "); wait for it to end or stop it");
  write_record(lock->shard_fd_, command_line);
  lock->record_fd_ = lock->shard_fd_;
  if (!shard_before.empty() && record_is_dead(shard_before)) lock->taken_over_ = shard_before;
  return lock;
}

void claim_sweep_folder(const std::string& out_dir, const Sweep& sweep, bool force, const std::string& command_line) {
  const fs::path dir(out_dir);
  // Shards claim one by one, so that two sweeps started at once cannot both find it empty.
  fs::create_directories(dir / "locks");
  const int fd = open_lock_file(dir / "locks" / "claim.lock");
  struct Unlock {
    int fd;
    ~Unlock() { ::close(fd); }
  } unlock{fd};
  if (flock(fd, LOCK_EX) != 0)
    throw std::runtime_error(out_dir + "/locks/claim.lock: cannot lock (" + std::strerror(errno) + ")");

  Json mine = Json::array();
  for (const auto& p : sweep.points) mine.push_back({{"id", p.id}, {"hash", p.hash}});
  const fs::path manifest = dir / "sweep.json";
  std::string problem;
  if (fs::exists(manifest)) {
    const Json held = Json::parse(read_whole_file(manifest.string()), nullptr, false);
    if (held.is_discarded() || !held.is_object() || !held.contains("points") || !held["points"].is_array())
      problem = "a sweep.json that carry cannot read";
    else if (points_text(held["points"]) != points_text(mine))
      problem = "another sweep, of " + held.value("sweep_file", std::string("?")) + " (" +
                std::to_string(held["points"].size()) + " points; this one has " + std::to_string(mine.size()) +
                (held["points"].size() == mine.size() ? ", other scenarios)" : ")");
  } else if (fs::exists(dir / "runs") && !fs::is_empty(dir / "runs")) {
    problem = "run folders (runs/) without a sweep.json";
  }
  if (!problem.empty()) {
    if (!force)
      throw InputError(out_dir + ": holds " + problem + "; give this sweep its own --out, or --force to remove the " +
                       "old sweep's runs and tables first");
    remove_sweep_files(dir);
  }
  fs::create_directories(dir / "runs");
  write_file_atomically(manifest.string(), sweep_manifest(sweep, command_line).dump(2) + "\n");
}

}  // namespace carry::sandbox
