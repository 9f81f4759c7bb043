// The MP4 a run writes, decoded by OpenCV and by ffprobe: codec, size, rate,
// length, and the payload drawn where the camera transform puts it.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>

#include "sandbox/drawing/video_drawing.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/recording/scene_capture.h"
#include "sandbox/run/run.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"
#include "video/palette.h"
#include "video/renderer.h"

using namespace carry;
using carry::test::shell;
using carry::test::source_path;
using carry::test::temp_dir;

namespace {

struct Written {
  sandbox::Scenario scenario;
  sandbox::VideoOptions video;
  std::string path;
};

// paper_n3 for 20 s at 25 fps and 4 simulated seconds per video second: 125 frames.
const Written& short_video() {
  static const Written w = [] {
    Written w;
    w.scenario = sandbox::load_scenario(source_path("assets/scenarios/paper_n3.yaml"), {"simulation.duration=20"});
    sandbox::RunOptions o;
    o.out_dir = temp_dir("mp4");
    o.progress = false;
    w.video.path = o.out_dir + "/run.mp4";
    w.video.fps = 25;
    w.video.speed = 4;
    w.video.width = 640;
    w.video.height = 360;
    o.video = w.video;
    o.drawing = &sandbox::video_drawing();
    sandbox::run_scenario(w.scenario, o);
    w.path = w.video.path;
    return w;
  }();
  return w;
}

std::string probe(const std::string& path, const std::string& entry) {
  std::string out = shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=" + entry +
                          " -of default=noprint_wrappers=1:nokey=1 '" + path + "'");
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

TEST_CASE("video: the MP4 is H.264 of the requested size, frame rate and length", "[video][mp4]") {
  const auto& w = short_video();
  const int expected = static_cast<int>(std::ceil(20.0 * 25 / 4));  // ceil(duration * fps / speed)
  CHECK(probe(w.path, "codec_name") == "h264");
  CHECK(probe(w.path, "pix_fmt") == "yuv420p");  // what browsers decode
  CHECK(probe(w.path, "width") == "640");
  CHECK(probe(w.path, "height") == "360");
  CHECK(probe(w.path, "r_frame_rate") == "25/1");
  CHECK(std::abs(std::stoi(probe(w.path, "nb_read_frames")) - expected) <= 1);

  cv::VideoCapture cap(w.path, cv::CAP_FFMPEG);
  REQUIRE(cap.isOpened());
  CHECK(cap.get(cv::CAP_PROP_FRAME_WIDTH) == 640);
  CHECK(cap.get(cv::CAP_PROP_FRAME_HEIGHT) == 360);
  CHECK(cap.get(cv::CAP_PROP_FPS) == 25);
  int decoded = 0;
  for (cv::Mat f; cap.read(f);) ++decoded;
  CHECK(std::abs(decoded - expected) <= 1);
}

TEST_CASE("video: the payload's colour is where the camera puts the payload", "[video][mp4]") {
  const auto& w = short_video();
  // The camera the renderer used: it frames the run's bounds.
  sandbox::Simulation run(w.scenario);
  sandbox::StepLoop loop(run);
  sandbox::RunExtent extent(w.scenario);
  loop.add(extent);
  loop.run();
  video::RenderOptions options;
  options.size = {w.video.width, w.video.height};
  options.follow = w.video.follow;
  options.charts = w.video.charts;
  const video::Renderer renderer(options, extent.lo(), extent.hi(), run.world().time(),
                                 static_cast<int>(w.scenario.robots.attach.size()));
  const video::Camera& cam = renderer.camera();

  cv::VideoCapture cap(w.path, cv::CAP_FFMPEG);
  REQUIRE(cap.isOpened());
  sandbox::Simulation sim(w.scenario);
  const double frame_dt = w.video.speed / w.video.fps, half = 0.5 * w.scenario.simulation.dt;
  cv::Mat frame;
  for (int k = 0; cap.read(frame); ++k) {
    while (sim.world().time() < k * frame_dt - half) sim.step();
    if (k % 31 != 0) continue;  // a few frames through the run, the turn included
    // Where the camera puts the payload's rectangle now, give or take 3 px.
    const Eigen::Vector2d c = sim.world().payload_position(), half = 0.5 * w.scenario.payload.size;
    const double a = sim.world().payload_angle();
    const Eigen::Vector2d ex(std::cos(a), std::sin(a)), ey(-std::sin(a), std::cos(a));
    std::vector<cv::Point> corners;
    for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const cv::Point2d p = cam.to_pixel(c + u * half.x() * ex + v * half.y() * ey);
      corners.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    }
    cv::Mat expected = cv::Mat::zeros(frame.size(), CV_8U), outer, inner;
    cv::fillConvexPoly(expected, corners, 255);
    cv::dilate(expected, outer, cv::Mat(), {-1, -1}, 3);
    cv::erode(expected, inner, cv::Mat(), {-1, -1}, 3);
    // The payload-coloured pixels of the decoded frame.
    const cv::Scalar want = video::palette::kPayload;
    cv::Mat found;
    cv::inRange(frame, want - cv::Scalar::all(30), want + cv::Scalar::all(30), found);
    const cv::Rect view = cam.viewport();  // the charts on the right are not the world
    found(cv::Rect(view.x + view.width, 0, frame.cols - view.x - view.width, frame.rows)).setTo(0);
    const int n = cv::countNonZero(found);
    const int stray = cv::countNonZero(found & ~outer);
    const int covered = cv::countNonZero(found & inner), inside = cv::countNonZero(inner);
    INFO("frame " << k << ": " << n << " payload pixels, " << stray << " outside the expected rectangle, "
                  << covered << " of its " << inside << " inner pixels");
    REQUIRE(inside > 200);
    CHECK(stray <= n / 100);            // nothing payload-coloured away from where it should be
    CHECK(covered >= 0.75 * inside);    // and it is there (robots and arrows cover the rest)
  }
}

TEST_CASE("video: a run stopped by a signal halfway leaves a playable MP4 and a complete CSV", "[video][signal]") {
  const int sig = GENERATE(SIGINT, SIGTERM);
  const std::string dir = temp_dir("signal_" + std::to_string(sig));
  // 30000 s at 100 simulated seconds per video second: 9000 frames. The signal comes once
  // the telemetry holds a dozen rows on disk (so the run is simulating and its handler is
  // in place; a fixed 3 s sleep once came before a loaded machine had even started it), and
  // no build simulates 30000 s in the time that takes (the fastest about 3000 s a second).
  const int pid = carry::test::spawn_carry({"run", source_path("assets/scenarios/paper_n6.yaml"), "--out", dir,
                                            "--set", "simulation.duration=30000", "--video", dir + "/run.mp4",
                                            "--size", "640x360", "--speed", "100"},
                                           dir + "/log.txt");
  REQUIRE(pid > 0);
  REQUIRE(carry::test::wait_until([&] {
    const std::string csv = carry::test::read_text(dir + "/telemetry.csv");
    return std::count(csv.begin(), csv.end(), '\n') > 12;
  }));
  kill(pid, sig);
  const auto e = carry::test::wait_carry(pid);
  INFO(carry::test::read_text(dir + "/log.txt"));
  CHECK(e.signal == 0);
  CHECK(e.exit_code == 128 + sig);

  const int frames = std::stoi("0" + probe(dir + "/run.mp4", "nb_read_frames"));
  // How many frames depends on where the signal falls (simulating or drawing) and on the
  // build's speed (the sanitizer build is several times slower): some, not all.
  CHECK(frames >= 1);
  CHECK(frames < 9000);
  CHECK(probe(dir + "/run.mp4", "codec_name") == "h264");

  std::ifstream csv(dir + "/telemetry.csv");
  std::string line;
  std::getline(csv, line);
  const auto fields = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(csv, line)) {
    REQUIRE(std::count(line.begin(), line.end(), ',') == fields);
    ++rows;
  }
  CHECK(rows > 10);
  CHECK(nlohmann::json::parse(carry::test::read_text(dir + "/summary.json")).at("interrupted") == true);
}
