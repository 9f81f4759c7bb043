#pragma once
// The video component's Drawing (run/drawing.h): MP4s with OpenCV, figures and plots
// with cairo. Give it to RunOptions::drawing, SweepOptions::drawing or aggregate_sweep.

#include "sandbox/run/drawing.h"

namespace carry::sandbox {

const Drawing& video_drawing();

}  // namespace carry::sandbox
