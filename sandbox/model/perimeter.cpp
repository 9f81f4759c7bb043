#include "sandbox/model/perimeter.h"

#include <algorithm>
#include <cmath>
#include "obstacles/random.h"

namespace carry::sandbox {

double perimeter_length(const Eigen::Vector2d& size) { return 2.0 * (size.x() + size.y()); }

Eigen::Vector2d perimeter_point(const Eigen::Vector2d& size, double s) {
  const double w = size.x(), h = size.y();
  s = std::fmod(s, perimeter_length(size));
  if (s < 0) s += perimeter_length(size);
  const Eigen::Vector2d c0(-w / 2, -h / 2);
  if (s < w) return c0 + Eigen::Vector2d(s, 0);
  s -= w;
  if (s < h) return Eigen::Vector2d(w / 2, -h / 2 + s);
  s -= h;
  if (s < w) return Eigen::Vector2d(w / 2 - s, h / 2);
  s -= w;
  return Eigen::Vector2d(-w / 2, h / 2 - s);
}

double distance_to_perimeter(const Eigen::Vector2d& size, const Eigen::Vector2d& p) {
  const Eigen::Vector2d half = size / 2;
  const Eigen::Vector2d q = p.cwiseAbs() - half;  // > 0 components: outside along that axis
  if (q.x() <= 0 && q.y() <= 0) return std::min(-q.x(), -q.y());  // inside: nearest edge
  return q.cwiseMax(0.0).norm();
}

std::vector<Eigen::Vector2d> even_placement(const Eigen::Vector2d& size, int n, double offset) {
  std::vector<Eigen::Vector2d> pts;
  const double step = perimeter_length(size) / n;
  for (int i = 0; i < n; ++i) pts.push_back(perimeter_point(size, offset + i * step));
  return pts;
}

std::vector<Eigen::Vector2d> random_placement(const Eigen::Vector2d& size, int n,
                                              std::uint64_t seed) {
  // The same placements with every standard library (obstacles/random.h).
  obstacles::Rng rng(seed);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(perimeter_point(size, obstacles::uniform01(rng) * perimeter_length(size)));
  return pts;
}

}  // namespace carry::sandbox
