// The drawing module (sandbox/app/drawing_module.h): loaded by the commands that draw
// and by no other; without it the commands that draw say why and write nothing, and the
// others run.

#include <catch2/catch.hpp>

#include <filesystem>

#include "test_support.h"

using carry::test::Exec;
namespace fs = std::filesystem;

namespace {

// How many of the OpenCV libraries the dynamic linker loaded for the command.
int opencv_libraries(const std::string& args) {
  const std::string out =
      carry::test::shell("LD_DEBUG=libs '" + carry::test::carry_exe() + "' " + args + " 2>&1 | grep -c 'init: .*libopencv_'");
  return std::stoi(out.empty() ? "0" : out);
}

}  // namespace

TEST_CASE("sandbox: only the commands that draw load the drawing module and OpenCV", "[sandbox][cli]") {
  const std::string dir = carry::test::temp_dir("module_loads");
  const std::string n6 = "'" + carry::test::source_path("assets/scenarios/paper_n6.yaml") + "'";
  CHECK(opencv_libraries("--help") == 0);
  CHECK(opencv_libraries("validate " + n6) == 0);
  CHECK(opencv_libraries("run " + n6 + " --set simulation.duration=0.5 --out '" + dir + "/run'") == 0);
  CHECK(opencv_libraries("figures " + n6 + " --set simulation.duration=0.5 --out '" + dir + "/fig'") >= 3);
  CHECK(fs::exists(dir + "/fig/timeseries.png"));
}

TEST_CASE("sandbox: without its drawing module carry runs, and refuses to draw with the reason", "[sandbox][cli]") {
  // A copy of the executable alone: neither beside it nor in ../lib/carry is the module.
  const std::string dir = carry::test::temp_dir("no_module");
  const std::string exe = dir + "/bin/carry";
  fs::create_directories(dir + "/bin");
  fs::copy_file(carry::test::carry_exe(), exe);
  const std::string n6 = "'" + carry::test::source_path("assets/scenarios/paper_n6.yaml") + "'";

  Exec e = carry::test::run_program(exe, "validate " + n6);
  CHECK(e.exit_code == 0);
  e = carry::test::run_program(exe, "run " + n6 + " --set simulation.duration=1 --out '" + dir + "/run'");
  CHECK(e.exit_code == 0);
  CHECK(fs::exists(dir + "/run/summary.json"));

  e = carry::test::run_program(exe, "run " + n6 + " --set simulation.duration=1 --out '" + dir + "/video' --video '" +
                                        dir + "/video/v.mp4'");
  CHECK(e.exit_code == 1);
  CHECK_THAT(e.output, Catch::Contains("cannot load carry's drawing module") && Catch::Contains("carry_drawing.so"));
  CHECK_FALSE(fs::exists(dir + "/video"));  // refused before anything was written
  e = carry::test::run_program(exe, "view " + n6);
  CHECK(e.exit_code == 1);
  CHECK_THAT(e.output, Catch::Contains("cannot load carry's drawing module"));

  // A sweep with an axis to plot against: its results and table, no plots, and a note that
  // says why (a sweep of seeds alone has no plots to draw and asks for no module).
  const std::string sweep = dir + "/sweep.yaml";
  carry::test::shell("printf 'base: %s\\nset: {simulation.duration: 1}\\ngrid: {controller.k: [0.2, 0.4]}\\nseeds: 1\\n' " +
                     n6 + " > '" + sweep + "'");
  e = carry::test::run_program(exe, "sweep '" + sweep + "' --out '" + dir + "/sweep' -j 1");
  CHECK(e.exit_code == 0);
  CHECK_THAT(e.output, Catch::Contains("note: no plots"));
  CHECK(fs::exists(dir + "/sweep/results.csv"));
}
