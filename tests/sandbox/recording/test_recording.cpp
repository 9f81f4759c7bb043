// The recording layer on its own (sandbox/recording/): the telemetry CSV row by row against
// the simulation's state at the same steps, the summary JSON's fields and conversions, and
// the video recorder's frames (count, size, callback) decoded back by ffprobe.

#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <sstream>

#include "sandbox/drawing/video_recorder.h"
#include "sandbox/recording/scene_capture.h"
#include "sandbox/recording/summary_json.h"
#include "sandbox/recording/telemetry.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;

namespace {

Scenario short_run(double seconds) {
  return carry::test::scenario_from("robots: {count: 3, placement: random}\nsimulation: {duration: " +
                                    std::to_string(seconds) + ", seed: 4}\n");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  return out;
}

// Watches the run as the CSV does: the values of each row it should write, in floats.
struct Expected : StepObserver {
  long long every;
  long long since = 0;
  std::vector<std::vector<float>> rows;
  explicit Expected(long long e) : every(e) {}
  void take(const Simulation& sim) {
    const World& w = sim.world();
    const TrackingErrors e = sim.tracking();
    std::vector<float> r;
    for (double x : {w.time(), w.com_position().x(), w.com_position().y(), w.payload_angle(), w.com_velocity().x(),
                     w.com_velocity().y(), w.payload_angular_velocity(), e.sigma.x(), e.sigma.y(), e.s.x(), e.s.y()})
      r.push_back(static_cast<float>(x));
    for (int i = 0; i < w.robot_count(); ++i) {
      const auto& th = sim.agents()[i].estimates();
      for (double x : {w.robot_force(i).x(), w.robot_force(i).y(), th(0), th(1), th(2), th(3)}) r.push_back(static_cast<float>(x));
    }
    rows.push_back(r);
  }
  void start(const Simulation& sim) override { take(sim); }
  void step(const Simulation& sim) override {
    if (++since < every) return;
    since = 0;
    take(sim);
  }
};

}  // namespace

TEST_CASE("recording: each telemetry row holds the state of its step, in float", "[sandbox][recording]") {
  const Scenario s = short_run(10.0);
  const std::string path = carry::test::temp_dir("telemetry") + "/t.csv";
  const long long every = TelemetryCsv::rows_every(0.5, s.simulation.dt);
  REQUIRE(every == 250);
  Simulation sim(s);
  StepLoop loop(sim);
  TelemetryCsv csv(path, 3, every);
  Expected expected(every);
  loop.add(csv);
  loop.add(expected);
  loop.run();
  std::stringstream text(carry::test::read_text(path));
  std::string line;
  std::getline(text, line);
  const auto header = split(line);
  REQUIRE(header.size() == 11 + 3 * 6);
  CHECK(header[0] == "t");
  CHECK(header[8] == "sigma_y");
  CHECK(header[11] == "r1_ux");
  CHECK(header.back() == "r3_av");
  std::size_t n = 0;
  for (; std::getline(text, line); ++n) {
    REQUIRE(n < expected.rows.size());
    const auto fields = split(line);
    REQUIRE(fields.size() == header.size());
    for (std::size_t k = 0; k < fields.size(); ++k) {
      float v = 0;
      const auto r = std::from_chars(fields[k].data(), fields[k].data() + fields[k].size(), v);
      REQUIRE(r.ec == std::errc());
      INFO("row " << n << ", " << header[k]);
      CHECK(v == expected.rows[n][k]);  // the shortest text of the float reads back as that float
    }
  }
  CHECK(n == expected.rows.size());
  CHECK(n == 21);  // t = 0, 0.5, ..., 10
  CHECK(csv.error().empty());
}

TEST_CASE("recording: the summary JSON holds each field, the rotation also in degrees", "[sandbox][recording]") {
  Summary s;
  s.scenario = "x";
  s.controller = "composite";
  s.robots = 6;
  s.total_rotation = -0.5;
  s.final_drift = 0.031;
  s.time_within_5pct = 12.5;
  s.stalled_since.reset();
  s.estimates.coulomb_sum = {0.3, 0.4};
  s.estimates.coulomb_true = 1.0;
  const Json j = to_json(s);
  CHECK(j.at("scenario") == "x");
  CHECK(j.at("robots") == 6);
  CHECK(j.at("total_rotation") == -0.5);
  CHECK(j.at("total_rotation_deg").get<double>() == Approx(-0.5 * 180.0 / M_PI).epsilon(1e-15));
  CHECK(j.at("final_drift") == 0.031);
  CHECK(j.at("time_within_5pct") == 12.5);
  CHECK(j.at("stalled_since").is_null());  // never stalled: null, not 0
  CHECK(j.at("estimates").at("coulomb_sum_norm").get<double>() == Approx(0.5).epsilon(1e-15));
  CHECK(j.at("estimates").at("coulomb_ratio").get<double>() == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("recording: the video recorder writes ceil(duration fps / speed) frames of its size", "[sandbox][recording]") {
  const Scenario s = short_run(5.0);
  VideoOptions o;
  o.path = carry::test::temp_dir("video") + "/v.mp4";
  o.fps = 10.0;
  o.speed = 10.0 / 3.0;  // 5 s of simulation in 1.5 s of video: 15 frames
  o.width = 320;
  o.height = 240;
  REQUIRE(video_frame_count(s.simulation.duration, o.fps, o.speed) == 15);
  Simulation sim(s);
  StepLoop loop(sim);
  VideoRecorder video(s, o);
  std::vector<int> written;
  video.on_frame([&](int k) { written.push_back(k); });
  loop.add(video);
  loop.run();
  CHECK(video.error().empty());
  CHECK(video.frames() == 15);
  CHECK(video.total() == 15);
  REQUIRE(!written.empty());
  CHECK(written.back() == 15);
  CHECK(std::is_sorted(written.begin(), written.end()));
  // Decoded by FFmpeg's own ffprobe, every frame counted.
  const std::string probe = carry::test::shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=codec_name,width,height,nb_read_frames "
      "-of csv=p=0 '" + o.path + "'");
  CHECK(probe.find("h264,320,240,15") == 0);
}

TEST_CASE("recording: the scene of a picked robot holds its every ray, the others' their hits only", "[recording]") {
  // A 36-ray ring of 2 m and one circle ahead: robot 2 (index 1) picked.
  Scenario s = carry::test::scenario_from(
      "course: {obstacles: [{type: circle, center: [1.8, 1.0], radius: 0.4}]}\n"
      "sensing: {rays: 36, range: 2.0, occlusion: false}\nsimulation: {duration: 1, seed: 4}\n");
  Simulation sim(s);
  for (int k = 0; k < 10; ++k) sim.step();
  const SceneCapture capture(s);
  const auto picked = capture(sim, 1);
  CHECK(picked.selected_robot == 1);
  REQUIRE(picked.robots[1].rays.size() == 36);
  for (std::size_t i = 0; i < picked.robots.size(); ++i)
    if (i != 1) CHECK(picked.robots[i].rays.empty());
  int hits = 0;
  for (std::size_t k = 0; k < 36; ++k) {  // each end is the ray's own, from the simulation
    const auto& ray = sim.rays(1)[k];
    CHECK((picked.robots[1].rays[k].to - (sim.world().robot_position(1) + ray.distance * ray.direction)).norm() < 1e-12);
    CHECK(picked.robots[1].rays[k].hit == ray.hit);
    hits += ray.hit;
  }
  CHECK(hits == static_cast<int>(picked.robots[1].ray_hits.size()));
  CHECK(hits > 0);
  CHECK(hits < 36);
  CHECK(capture(sim).selected_robot == -1);      // nobody picked
  CHECK(capture(sim, 99).selected_robot == -1);  // nor a robot the team does not have
  CHECK(capture(sim, 99).robots[0].rays.empty());
}
