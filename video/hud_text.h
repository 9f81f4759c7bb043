#pragma once
// The text the videos and the window write over the scene: the HUD's lines, and the
// printf-style number format they and the renderer's labels use.

#include <string>
#include <vector>

#include "video/scene.h"

namespace carry::video {

/// The HUD's lines for a scene: time, controller, speed and its error, drift or path
/// deviation, rotation, avoidance modes, failures, the goal.
std::vector<std::string> hud_lines(const SceneView& scene);

/// One number in a printf format ("t = %.1f s").
std::string format(const char* fmt, double a);

}  // namespace carry::video
