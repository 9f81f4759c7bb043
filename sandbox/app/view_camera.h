#pragma once
// Where the window's camera looks: the whole course at the start, and the payload kept
// in view while the run goes (unless the user pans or the camera follows).

#include <Eigen/Core>

#include "sandbox/model/scenario.h"
#include "video/camera.h"

namespace carry::sandbox {

/// The camera that frames the start, every obstacle and the goal, 2 m around them, in
/// the world view of a frame of `size` (with or without charts).
video::Camera course_framing(const Scenario& scenario, const cv::Size& size, bool charts);

/// The camera's centre moved onto `point` when it is within a tenth of the view of the
/// view's edge (or outside it); otherwise the camera as it is.
Eigen::Vector2d recentred(const video::Camera& camera, const Eigen::Vector2d& point);

}  // namespace carry::sandbox
