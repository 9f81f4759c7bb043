// The run layer without the video component: carry's core draws nothing, so a run that
// asks for an MP4 or the figures without a Drawing is refused before it writes anything,
// with a message that names the component; with the video component's Drawing it draws.

#include <catch2/catch.hpp>

#include <filesystem>

#include "sandbox/drawing/video_drawing.h"
#include "sandbox/model/input_error.h"
#include "sandbox/run/run.h"
#include "test_support.h"

using namespace carry::sandbox;

TEST_CASE("run: a video or figures without a drawing is refused before anything is written", "[run]") {
  const Scenario sc = carry::test::scenario_from("simulation: {duration: 0.5}\n");
  RunOptions o;
  o.out_dir = carry::test::temp_dir("no_drawing");
  o.progress = false;
  const bool video = GENERATE(true, false);
  if (video) o.video = VideoOptions{o.out_dir + "/run.mp4"};
  else o.figures = true;
  try {
    run_scenario(sc, o);
    FAIL("the run went ahead without a drawing");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find(video ? "--video" : "--figures") != std::string::npos);
    CHECK(what.find("carry::video") != std::string::npos);
    CHECK(what.find("video_drawing()") != std::string::npos);
  }
  CHECK(std::filesystem::is_empty(o.out_dir));

  o.drawing = &video_drawing();  // the same run with the video component's drawing
  const RunResult r = run_scenario(sc, o);
  if (video) {
    CHECK(r.video_frames > 0);
    CHECK(std::filesystem::file_size(o.out_dir + "/run.mp4") > 0);
  } else {
    CHECK(r.figure_paths.size() == 9);  // three figures, each PNG, SVG and PDF
  }
}
