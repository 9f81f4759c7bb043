#pragma once
// World (metres, y up) to image (pixels, y down) inside a viewport.

#include <opencv2/core.hpp>

#include <Eigen/Core>

namespace carry::video {

class Camera {
 public:
  /// `center` (world) lands at the viewport's centre; `scale` pixels per metre, > 0.
  Camera(const cv::Rect& viewport, const Eigen::Vector2d& center, double scale);

  /// The camera that shows the box [lo, hi] whole, with `margin` metres around it.
  static Camera framing(const cv::Rect& viewport, const Eigen::Vector2d& lo,
                        const Eigen::Vector2d& hi, double margin);

  cv::Point2d to_pixel(const Eigen::Vector2d& world) const;
  Eigen::Vector2d to_world(const cv::Point2d& pixel) const;
  void center_on(const Eigen::Vector2d& world) { center_ = world; }

  double scale() const { return scale_; }
  const Eigen::Vector2d& center() const { return center_; }
  const cv::Rect& viewport() const { return viewport_; }
  /// World coordinates of the viewport's corners.
  Eigen::Vector2d world_min() const;
  Eigen::Vector2d world_max() const;

 private:
  cv::Rect viewport_;
  Eigen::Vector2d center_;
  double scale_;
};

}  // namespace carry::video
