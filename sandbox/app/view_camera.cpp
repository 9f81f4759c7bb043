#include "sandbox/app/view_camera.h"

#include <algorithm>

#include "obstacles/obstacle.h"
#include "video/renderer.h"

namespace carry::sandbox {

video::Camera course_framing(const Scenario& s, const cv::Size& size, bool charts) {
  Eigen::Vector2d lo = s.payload.position, hi = lo;
  for (const auto& ob : s.course.obstacles) {
    Eigen::Vector2d a, b;
    obstacles::bounds(ob, a, b);
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  if (s.task.goal.enabled) lo = lo.cwiseMin(s.task.goal.position), hi = hi.cwiseMax(s.task.goal.position);
  lo -= Eigen::Vector2d::Constant(2.0);
  hi += Eigen::Vector2d::Constant(2.0);
  return video::Camera::framing(video::world_viewport(size, charts), lo, hi, 0.0);
}

Eigen::Vector2d recentred(const video::Camera& camera, const Eigen::Vector2d& point) {
  const cv::Rect v = camera.viewport();
  const cv::Point2d p = camera.to_pixel(point);
  const double margin = 0.1 * std::min(v.width, v.height);
  const bool near_edge =
      p.x < v.x + margin || p.x > v.x + v.width - margin || p.y < v.y + margin || p.y > v.y + v.height - margin;
  return near_edge ? point : camera.center();
}

}  // namespace carry::sandbox
