// Benchmark: frames per second of drawing plus H.264 encoding at 1280x720,
// against encoding the same number of frames with no drawing.
//
//   build/tests/bench/carry_bench_video [frames]
//
// Baselines: (a) plain frames, the background only, as the issue asks; (b) the
// very frames the renderer drew, encoded again without drawing, which isolates
// the cost of drawing from the cost of encoding richer pictures.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/recording/scene_capture.h"
#include "sandbox/simulation/simulation.h"
#include "video/mp4_writer.h"
#include "video/palette.h"
#include "video/renderer.h"

using namespace carry;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  const std::string scenario = std::string(CARRY_SOURCE_DIR) + "/assets/scenarios/paper_n6.yaml";
  const std::string dir = (std::filesystem::temp_directory_path() / "carry_bench_video").string();
  std::filesystem::create_directories(dir);
  try {
    const sandbox::Scenario sc = sandbox::load_scenario(scenario);
    const cv::Size size(1280, 720);
    video::RenderOptions ro;
    ro.size = size;
    ro.typical_force = sandbox::typical_robot_force(sc);
    const long long steps_per_frame = std::llround(sc.simulation.duration / frames / sc.simulation.dt);

    // Scenes first, so no measurement includes the physics.
    std::vector<video::SceneView> scenes;
    sandbox::Simulation sim(sc);
    const sandbox::SceneCapture capture(sc);
    for (int k = 0; k < frames; ++k) {
      scenes.push_back(capture(sim));
      for (long long s = 0; s < steps_per_frame && !sim.finished(); ++s) sim.step();
    }

    // The camera frames the floor the scenes cover, as a framed video's does.
    Eigen::Vector2d lo = scenes.front().payload_center, hi = lo;
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(0.5 * sc.payload.size.norm() + sc.robots.radius);
    for (const auto& s : scenes) {
      lo = lo.cwiseMin(s.payload_center - reach);
      hi = hi.cwiseMax(s.payload_center + reach);
    }
    std::vector<cv::Mat> drawn;
    video::Renderer renderer(ro, lo, hi, sc.simulation.duration, static_cast<int>(sc.robots.attach.size()));
    auto t0 = std::chrono::steady_clock::now();
    {
      video::Mp4Writer w(dir + "/drawn.mp4", size, 30);
      cv::Mat f;
      for (const auto& s : scenes) {
        renderer.draw(s, f);
        w.write(f);
      }
    }
    const double full = frames / seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    double draw_only = 0.0;
    {
      video::Renderer r2(ro, lo, hi, sc.simulation.duration, static_cast<int>(sc.robots.attach.size()));
      cv::Mat f;
      for (const auto& s : scenes) r2.draw(s, f);
      draw_only = frames / seconds_since(t0);
    }
    {  // the frames again, kept for baseline (b), outside any timing
      video::Renderer r3(ro, lo, hi, sc.simulation.duration, static_cast<int>(sc.robots.attach.size()));
      cv::Mat f;
      for (const auto& s : scenes) {
        r3.draw(s, f);
        drawn.push_back(f.clone());
      }
    }

    t0 = std::chrono::steady_clock::now();
    {
      video::Mp4Writer w(dir + "/plain.mp4", size, 30);
      const cv::Mat plain(size, CV_8UC3, video::palette::kBackground);
      for (int k = 0; k < frames; ++k) w.write(plain);
    }
    const double plain = frames / seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    {
      video::Mp4Writer w(dir + "/reencoded.mp4", size, 30);
      for (const auto& f : drawn) w.write(f);
    }
    const double encode_drawn = frames / seconds_since(t0);

    std::printf("%d frames at 1280x720 of paper_n6\n", frames);
    std::printf("  draw + encode            %7.1f frames/s\n", full);
    std::printf("  draw only                %7.1f frames/s\n", draw_only);
    std::printf("  (a) encode plain frames  %7.1f frames/s  -> drawing and richer frames add %5.1f %%\n", plain,
                100.0 * (plain / full - 1.0));
    std::printf("  (b) encode drawn frames  %7.1f frames/s  -> drawing adds %5.1f %%\n", encode_drawn,
                100.0 * (encode_drawn / full - 1.0));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::filesystem::remove_all(dir);
  return 0;
}
