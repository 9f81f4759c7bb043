// Runs a scenario file with the law registered in leaky_pi_law.cpp, writing
// telemetry.csv and summary.json as `carry run` does, and an annotated MP4 when given
// one: the video component draws it (carry::video, <carry/video.h>).
//   custom_law scenario.yaml out_dir [video.mp4]
#include <carry/video.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: custom_law scenario.yaml out_dir [video.mp4]\n");
    return 2;
  }
  try {
    const carry::sandbox::Scenario sc = carry::sandbox::load_scenario(argv[1]);  // controller.kind: leaky_pi
    carry::sandbox::RunOptions options;
    options.out_dir = argv[2];
    options.progress = false;
    if (argc > 3) {
      carry::sandbox::VideoOptions video;
      video.path = argv[3];
      options.video = video;
      options.drawing = &carry::sandbox::video_drawing();
    }
    const carry::sandbox::RunResult r = carry::sandbox::run_scenario(sc, options);
    std::printf("%s", r.summary_json.c_str());
    return r.info.diverged ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
