#include "video/camera.h"

#include <algorithm>
#include <stdexcept>

namespace carry::video {

Camera::Camera(const cv::Rect& viewport, const Eigen::Vector2d& center, double scale)
    : viewport_(viewport), center_(center), scale_(scale) {
  if (!(scale > 0.0) || viewport.width <= 0 || viewport.height <= 0)
    throw std::invalid_argument("Camera: needs a non-empty viewport and a scale > 0");
}

Camera Camera::framing(const cv::Rect& viewport, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi, double margin) {
  const Eigen::Vector2d span = (hi - lo).cwiseMax(1e-6) + Eigen::Vector2d::Constant(2 * margin);
  const double scale = std::min(viewport.width / span.x(), viewport.height / span.y());
  return Camera(viewport, 0.5 * (lo + hi), scale);
}

cv::Point2d Camera::to_pixel(const Eigen::Vector2d& w) const {
  const double cx = viewport_.x + 0.5 * viewport_.width, cy = viewport_.y + 0.5 * viewport_.height;
  return {cx + (w.x() - center_.x()) * scale_, cy - (w.y() - center_.y()) * scale_};
}

Eigen::Vector2d Camera::to_world(const cv::Point2d& p) const {
  const double cx = viewport_.x + 0.5 * viewport_.width, cy = viewport_.y + 0.5 * viewport_.height;
  return {center_.x() + (p.x - cx) / scale_, center_.y() - (p.y - cy) / scale_};
}

Eigen::Vector2d Camera::world_min() const {
  return to_world({double(viewport_.x), double(viewport_.y + viewport_.height)});
}
Eigen::Vector2d Camera::world_max() const {
  return to_world({double(viewport_.x + viewport_.width), double(viewport_.y)});
}

}  // namespace carry::video
