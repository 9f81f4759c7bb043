#pragma once
// A plane vector turned by an angle: the steering laws' one piece of shared geometry.

#include <Eigen/Core>
#include <cmath>

namespace carry::agents {

/// `d` turned counter-clockwise by `a` [rad].
inline Eigen::Vector2d rotated(const Eigen::Vector2d& d, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

}  // namespace carry::agents
