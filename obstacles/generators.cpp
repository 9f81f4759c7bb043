#include "obstacles/generators.h"

#include <cmath>
#include <stdexcept>

#include "obstacles/random.h"

namespace carry::obstacles {

std::vector<ObstacleDef> random_clutter(const ClutterDef& d, std::uint64_t seed) {
  const Eigen::Vector2d span = d.region_max - d.region_min;
  const int count = d.count > 0 ? d.count : static_cast<int>(std::lround(d.density * span.x() * span.y()));
  Rng rng(substream(seed, 0xC1u));
  std::vector<ObstacleDef> out;
  const long long max_tries = 200LL * std::max(1, count);
  for (long long tries = 0; static_cast<int>(out.size()) < count && tries < max_tries; ++tries) {
    ObstacleDef o;
    o.center = d.region_min + Eigen::Vector2d(uniform01(rng) * span.x(), uniform01(rng) * span.y());
    const double size = uniform(rng, d.size_min, d.size_max);
    const bool box = d.boxes && (!d.circles || uniform01(rng) < 0.5);
    const double angle = uniform(rng, 0.0, M_PI);  // drawn either way: same stream
    double reach = 0.5 * size;
    if (box) {
      o.shape = "box";
      o.size = Eigen::Vector2d(size, size);
      o.angle = angle;
      reach = 0.5 * size * std::sqrt(2.0);
    } else {
      o.shape = "circle";
      o.radius = 0.5 * size;
    }
    bool clear = true;
    for (const auto& k : d.keep_out)
      if ((o.center - k.center).norm() < k.radius + reach) clear = false;
    if (clear) out.push_back(o);
  }
  if (static_cast<int>(out.size()) < count)
    throw std::invalid_argument("could place only " + std::to_string(out.size()) + " of " + std::to_string(count) +
                                " obstacles outside the keep-out zones");
  return out;
}

std::vector<ObstacleDef> corridor(const CorridorDef& d) {
  const Eigen::Vector2d dir = (d.to - d.from).normalized();
  const Eigen::Vector2d side(-dir.y(), dir.x());
  std::vector<ObstacleDef> out(2);
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector2d off = (s == 0 ? 0.5 : -0.5) * d.width * side;
    out[s].shape = "wall";
    out[s].points = {d.from + off, d.to + off};
  }
  return out;
}

std::vector<ObstacleDef> slalom(const SlalomDef& d) {
  const Eigen::Vector2d dir = (d.to - d.from).normalized();
  const Eigen::Vector2d side(-dir.y(), dir.x());
  std::vector<ObstacleDef> out;
  for (int k = 1; k <= d.posts; ++k) {
    ObstacleDef o;
    o.shape = "circle";
    o.radius = d.radius;
    o.center = d.from + (d.to - d.from) * (double(k) / (d.posts + 1)) + (k % 2 ? 1.0 : -1.0) * d.offset * side;
    out.push_back(o);
  }
  return out;
}

}  // namespace carry::obstacles
