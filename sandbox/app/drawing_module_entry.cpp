// The drawing module's entry points (drawing_module_abi.h): the video component's Drawing
// and the window, for the carry executable, which loads this module only to draw.

#include "sandbox/app/drawing_module_abi.h"
#include "sandbox/drawing/video_drawing.h"
#include "sandbox/model/version.h"

using namespace carry::sandbox;

extern "C" {

__attribute__((visibility("default"))) const char* carry_drawing_module_version() { return kVersion; }

__attribute__((visibility("default"))) const Drawing* carry_drawing_module_drawing() { return &video_drawing(); }

__attribute__((visibility("default"))) int carry_drawing_module_view(const Scenario& scenario,
                                                                     const ViewOptions& options) {
  return run_viewer(scenario, options);
}
}
