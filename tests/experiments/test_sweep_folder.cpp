// One sweep per folder: another sweep's folder is refused unless --force, which removes
// the old runs first; the same sweep resumes; a second process on a running folder is
// refused with the holder's pid, and a lock left by a killed process is taken over.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "test_support.h"

using carry::test::read_text;
using carry::test::run_carry;
using carry::test::source_path;
using carry::test::temp_dir;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

std::size_t run_folders(const std::string& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir + "/runs")) ++n;
  return n;
}

// A sweep of `points` runs of paper_n3, `duration` simulated seconds each.
std::string sweep_file(const std::string& dir, const std::string& name, int points, double duration) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << "base: " << source_path("assets/scenarios/paper_n3.yaml") << "\n"
                      << "set: {simulation.duration: " << duration << "}\nseeds: " << points << "\n";
  return path;
}

}  // namespace

TEST_CASE("experiments: an --out of another sweep is refused, --force replaces it whole, the same sweep resumes",
          "[experiments][sweep][folder]") {
  const std::string files = temp_dir("folder_files"), dir = temp_dir("folder_out");
  const std::string a = sweep_file(files, "a.yaml", 8, 10), b = sweep_file(files, "b.yaml", 5, 5);
  REQUIRE(run_carry("sweep " + q(a) + " --out " + q(dir)).exit_code == 0);
  const std::string results_a = read_text(dir + "/results.csv");
  REQUIRE(lines(results_a) == 9);

  // Another point set: refused, naming the folder and the sweep file it holds; nothing touched.
  const auto refused = run_carry("sweep " + q(b) + " --out " + q(dir));
  INFO(refused.output);
  CHECK(refused.exit_code == 2);
  CHECK(refused.output.find(dir + ": holds another sweep, of " + a) != std::string::npos);
  CHECK(read_text(dir + "/results.csv") == results_a);
  CHECK(run_folders(dir) == 8);
  // So is --emit-slurm into it.
  CHECK(run_carry("sweep " + q(b) + " --out " + q(dir) + " --emit-slurm").exit_code == 2);

  // The same sweep again: resumed, nothing rerun.
  const auto again = run_carry("sweep " + q(a) + " --out " + q(dir));
  INFO(again.output);
  CHECK(again.exit_code == 0);
  CHECK(again.output.find("0 ran, 8 complete already") != std::string::npos);
  CHECK(read_text(dir + "/results.csv") == results_a);

  // --force: the old run folders are gone before the new sweep runs, none mixed in.
  const auto forced = run_carry("sweep " + q(b) + " --out " + q(dir) + " --force");
  INFO(forced.output);
  CHECK(forced.exit_code == 0);
  CHECK(forced.output.find("5 ran, 0 complete already") != std::string::npos);
  CHECK(run_folders(dir) == 5);
  for (const auto& f : std::filesystem::directory_iterator(dir + "/runs"))
    CHECK(nlohmann::json::parse(read_text(f.path().string() + "/manifest.json")).at("sweep_file") == b);
  CHECK(lines(read_text(dir + "/results.csv")) == 6);
  CHECK(nlohmann::json::parse(read_text(dir + "/sweep.json")).at("sweep_file") == b);

  // Run folders without a sweep.json are not taken either.
  std::filesystem::remove(dir + "/sweep.json");
  CHECK(run_carry("sweep " + q(b) + " --out " + q(dir)).exit_code == 2);
}

TEST_CASE("experiments: a second process on a running sweep's folder exits 2 naming the holder, and a killed "
          "holder's lock is taken over",
          "[experiments][sweep][folder][lock]") {
  const std::string files = temp_dir("lock_files"), dir = temp_dir("lock_out");
  const std::string file = sweep_file(files, "long.yaml", 24, 60);
  const int first = carry::test::spawn_carry({"sweep", file, "--out", dir, "-j", "1"}, files + "/first.txt");
  REQUIRE(first > 0);
  const std::string holder = "pid " + std::to_string(first) + " on ";
  // The lock is taken (its record written) before any run starts.
  REQUIRE(carry::test::wait_until([&] { return read_text(dir + "/sweep.lock").rfind(holder, 0) == 0; }));

  const auto second = run_carry("sweep " + q(file) + " --out " + q(dir) + " -j 1");
  INFO(second.output);
  CHECK(second.exit_code == 2);
  CHECK(second.output.find(dir + ": another carry sweep is running in this folder (" + holder) != std::string::npos);
  // A shard of it too: a whole sweep holds the folder alone.
  const auto shard = run_carry("sweep " + q(file) + " --out " + q(dir) + " -j 1 --shard 1/2");
  INFO(shard.output);
  CHECK(shard.exit_code == 2);
  CHECK(shard.output.find(holder) != std::string::npos);

  // SIGKILL: no chance to clean up. The kernel drops the lock once the last worker ends;
  // until then a new sweep is told that the holder is gone and its workers still run.
  kill(first, SIGKILL);
  CHECK(carry::test::wait_carry(first).signal == SIGKILL);
  carry::test::Exec third;
  REQUIRE(carry::test::wait_until([&] {
    third = run_carry("sweep " + q(file) + " --out " + q(dir) + " -j 2");
    if (third.exit_code == 2) CHECK(third.output.find("its worker processes are still running") != std::string::npos);
    return third.exit_code != 2;
  }));
  INFO(third.output);
  CHECK(third.exit_code == 0);
  CHECK(third.output.find("note: took over a stale lock (" + holder) != std::string::npos);
  CHECK(lines(read_text(dir + "/results.csv")) == 25);
  // Released on exit: the record is cleared and the next call runs.
  CHECK(read_text(dir + "/sweep.lock").empty());
  CHECK(run_carry("sweep " + q(file) + " --out " + q(dir)).exit_code == 0);
}

TEST_CASE("experiments: shards of one sweep run side by side, the same shard twice is refused",
          "[experiments][sweep][folder][lock]") {
  const std::string files = temp_dir("shard_files"), dir = temp_dir("shard_out");
  const std::string file = sweep_file(files, "long.yaml", 20, 100);
  const int one = carry::test::spawn_carry({"sweep", file, "--out", dir, "-j", "1", "--shard", "1/2"}, files + "/1.txt");
  // Point 0 is shard 1's: its manifest is written after the folder was claimed.
  REQUIRE(carry::test::wait_until([&] { return std::filesystem::exists(dir + "/runs/00000/manifest.json"); }));
  // Stopped, it holds its locks and starts no more runs, however fast the other shard is.
  kill(one, SIGSTOP);
  const auto twice = run_carry("sweep " + q(file) + " --out " + q(dir) + " -j 1 --shard 1/2");
  INFO(twice.output);
  CHECK(twice.exit_code == 2);
  CHECK(twice.output.find("shard 1/2 is running already (pid " + std::to_string(one)) != std::string::npos);
  const auto whole = run_carry("sweep " + q(file) + " --out " + q(dir));
  CHECK(whole.exit_code == 2);
  CHECK(whole.output.find("shard-1-of-2: pid " + std::to_string(one)) != std::string::npos);
  // The other shard runs beside it.
  const auto other = run_carry("sweep " + q(file) + " --out " + q(dir) + " -j 1 --shard 2/2");
  INFO(other.output);
  CHECK(other.exit_code == 0);
  CHECK(other.output.find("shard 2/2 has 10: 10 ran") != std::string::npos);
  kill(one, SIGTERM);
  kill(one, SIGCONT);
  CHECK(carry::test::wait_carry(one).exit_code == 128 + SIGTERM);
}
