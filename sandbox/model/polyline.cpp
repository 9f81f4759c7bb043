#include "sandbox/model/polyline.h"

#include <algorithm>
#include <limits>

namespace carry::sandbox {

double distance_to_polyline(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.empty()) return std::numeric_limits<double>::infinity();
  double best = (p - poly.front()).norm();
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], d = poly[i + 1] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * d)).norm());
  }
  return best;
}

}  // namespace carry::sandbox
