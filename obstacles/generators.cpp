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
    // y drawn first: the order GCC gave the two draws of one constructor call before, which
    // the language leaves open (clang's differs); in sequence, a seed is one course everywhere.
    const double uy = uniform01(rng);
    const double ux = uniform01(rng);
    o.center = d.region_min + Eigen::Vector2d(ux * span.x(), uy * span.y());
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

std::vector<ObstacleDef> traps(const TrapDef& d, std::uint64_t seed) {
  if (d.count < 1 || !(d.width_min > 0.0 && d.width_min <= d.width_max) ||
      !(d.depth_min > 0.0 && d.depth_min <= d.depth_max) || !(d.offset >= 0.0) || (d.to - d.from).norm() < 1e-3)
    throw std::invalid_argument("traps: needs count >= 1, 0 < width_min <= width_max, 0 < depth_min <= depth_max, "
                                "offset >= 0 and from, to apart");
  Rng rng(seed);
  const double length = (d.to - d.from).norm();
  const Eigen::Vector2d dir = (d.to - d.from) / length, side(-dir.y(), dir.x());
  std::vector<double> mouths;  // along the line [m]
  std::vector<ObstacleDef> out;
  for (int k = 0; k < d.count; ++k) {
    const double width = uniform(rng, d.width_min, d.width_max), depth = uniform(rng, d.depth_min, d.depth_max);
    const double off = uniform(rng, -d.offset, d.offset);
    const bool u = d.u && (!d.l || uniform01(rng) < 0.5);
    const bool left = uniform01(rng) < 0.5;  // an L's open side
    double at = 0.0;
    for (int tries = 0; tries < 100; ++tries) {  // apart from the others where it fits
      at = uniform(rng, 0.1 * length, 0.9 * length - depth);
      bool clear = true;
      for (double m : mouths) clear = clear && std::abs(at - m) > depth + d.width_max;
      if (clear) break;
    }
    mouths.push_back(at);
    const Eigen::Vector2d mouth = d.from + at * dir + off * side;  // the mouth's centre
    const Eigen::Vector2d l = mouth + 0.5 * width * side, r = mouth - 0.5 * width * side;
    ObstacleDef o;
    o.shape = "polyline";
    if (u) o.points = {l, l + depth * dir, r + depth * dir, r};
    else if (left) o.points = {r, r + depth * dir, l + depth * dir};  // open on the left
    else o.points = {l, l + depth * dir, r + depth * dir};            // open on the right
    out.push_back(o);
  }
  return out;
}

std::vector<ObstacleDef> passages(const PassageDef& d, std::uint64_t seed) {
  if (d.walls < 1 || !(d.opening_min > 0.0 && d.opening_min <= d.opening_max) || !(d.offset >= 0.0) ||
      !(d.span > d.offset + 0.5 * d.opening_max) || (d.to - d.from).norm() < 1e-3)
    throw std::invalid_argument("passages: needs walls >= 1, 0 < opening_min <= opening_max, offset >= 0, "
                                "span > offset + opening_max / 2 and from, to apart");
  Rng rng(seed);
  const Eigen::Vector2d dir = (d.to - d.from).normalized(), side(-dir.y(), dir.x());
  std::vector<ObstacleDef> out;
  for (int k = 1; k <= d.walls; ++k) {
    const Eigen::Vector2d on = d.from + (d.to - d.from) * (double(k) / (d.walls + 1));
    const double opening = uniform(rng, d.opening_min, d.opening_max), c = uniform(rng, -d.offset, d.offset);
    ObstacleDef lower, upper;
    lower.shape = upper.shape = "wall";
    lower.points = {on - d.span * side, on + (c - 0.5 * opening) * side};
    upper.points = {on + (c + 0.5 * opening) * side, on + d.span * side};
    out.push_back(lower);
    out.push_back(upper);
  }
  return out;
}

}  // namespace carry::obstacles
