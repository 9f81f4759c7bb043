#pragma once
// A plane vector turned by an angle: the steering laws' one piece of shared geometry.

#include <Eigen/Core>
#include <cmath>

namespace carry::agents {

/// `d` turned counter-clockwise by the angle whose cosine and sine are `c` and `s`: for turning
/// many vectors by one angle, its cosine and sine taken once.
inline Eigen::Vector2d rotated(const Eigen::Vector2d& d, double c, double s) {
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

/// `d` turned counter-clockwise by `a` [rad].
inline Eigen::Vector2d rotated(const Eigen::Vector2d& d, double a) { return rotated(d, std::cos(a), std::sin(a)); }

}  // namespace carry::agents
