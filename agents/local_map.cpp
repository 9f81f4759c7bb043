#include "agents/local_map.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <utility>

namespace carry::agents {

namespace {

// A search's own arrays, kept between searches of one thread so that a plan does not
// allocate: every entry is written before it is read (the stamp says which are this search's).
struct Search {
  std::vector<float> g;
  std::vector<int> parent;
  std::vector<std::uint32_t> stamp;
  std::uint32_t now = 0;
  void prepare(std::size_t cells) {
    if (g.size() < cells) g.resize(cells), parent.resize(cells), stamp.assign(cells, 0);
    if (++now == 0) std::fill(stamp.begin(), stamp.end(), 0), now = 1;
  }
};

}  // namespace

LocalMap::LocalMap(double cell, double half_size, const Eigen::Vector2d& footprint, double angle)
    : cell_(cell), half_(half_size), c_(std::cos(angle)), s_(std::sin(angle)) {
  if (!(cell > 0.0) || !(half_size > cell)) throw std::invalid_argument("LocalMap: cell > 0 and half_size > cell");
  n_ = static_cast<int>(std::ceil(2.0 * half_size / cell));
  // The footprint centred on a cell covers an occupied cell whose centre lies within its half
  // extent and half a cell.
  reach_ = (footprint / cell + Eigen::Vector2d::Constant(0.5)).array().floor().matrix();
}

int LocalMap::index(const Eigen::Vector2d& p) const {
  const double u = c_ * p.x() + s_ * p.y(), v = -s_ * p.x() + c_ * p.y();  // in the grid's axes
  const double fx = std::floor((u + half_) / cell_), fy = std::floor((v + half_) / cell_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < n_ && fy < n_)) return -1;
  return static_cast<int>(fy) * n_ + static_cast<int>(fx);
}

Eigen::Vector2d LocalMap::centre(int i) const {
  const double u = (i % n_ + 0.5) * cell_ - half_, v = (i / n_ + 0.5) * cell_ - half_;
  return {c_ * u - s_ * v, s_ * u + c_ * v};
}

void LocalMap::mark(const Eigen::Vector2d& p) {
  const int i = index(p);
  if (i < 0) return;
  if (occupied_.empty()) occupied_.assign(static_cast<std::size_t>(n_) * n_, 0), covered_.assign(occupied_.size(), 0);
  if (occupied_[i]) return;
  occupied_[i] = 1;
  ++occupied_count_;
  const int x = i % n_, y = i / n_, rx = static_cast<int>(reach_.x()), ry = static_cast<int>(reach_.y());
  for (int cy = std::max(0, y - ry); cy <= std::min(n_ - 1, y + ry); ++cy)
    for (int cx = std::max(0, x - rx); cx <= std::min(n_ - 1, x + rx); ++cx) ++covered_[cy * n_ + cx];
}

void LocalMap::see(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  if (seen_.empty()) seen_.assign(static_cast<std::size_t>(n_) * n_, 0);
  const int samples = static_cast<int>(std::ceil((to - from).norm() / (0.5 * cell_)));
  for (int k = 0; k < samples; ++k)
    if (const int i = index(from + (static_cast<double>(k) / samples) * (to - from)); i >= 0) seen_[i] = 1;
}

bool LocalMap::seen(const Eigen::Vector2d& p) const {
  const int i = index(p);
  return i >= 0 && !seen_.empty() && seen_[i];
}

bool LocalMap::occupied(const Eigen::Vector2d& p) const {
  const int i = index(p);
  return i >= 0 && !occupied_.empty() && occupied_[i];
}

bool LocalMap::blocked(const Eigen::Vector2d& p) const {
  const int i = index(p);
  return i >= 0 && !covered_.empty() && covered_[i] > 0;
}

bool LocalMap::clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (covered_.empty()) return true;
  const double length = (b - a).norm();
  const int samples = static_cast<int>(std::ceil(length / (0.5 * cell_)));
  for (int k = 0; k <= samples; ++k)
    if (blocked(a + (samples > 0 ? static_cast<double>(k) / samples : 0.0) * (b - a))) return false;
  return true;
}

std::vector<Eigen::Vector2d> LocalMap::plan(const Eigen::Vector2d& from, const Eigen::Vector2d& on_line,
                                            const Eigen::Vector2d& d, double ahead, double side_cost,
                                            int max_expansions) const {
  const int start = index(from);
  if (start < 0) return {};
  const Eigen::Vector2d n(-d.y(), d.x());
  const double goal = (from - on_line).dot(d) + ahead;
  // Progress along the line and distance from it are linear in a cell's grid coordinates.
  const Eigen::Vector2d origin = centre(0);
  const Eigen::Vector2d ex = centre(1) - origin, ey = centre(n_) - origin;  // one cell along each grid axis
  const double p0 = (origin - on_line).dot(d), px = ex.dot(d), py = ey.dot(d);
  const double y0 = (origin - on_line).dot(n), yx = ex.dot(n), yy = ey.dot(n);
  const auto progress = [&](int i) { return p0 + (i % n_) * px + (i / n_) * py; };
  // A step's cost per metre into cell i: off the line, and on the side not preferred.
  const auto weight = [&](int i) {
    const double y = y0 + (i % n_) * yx + (i / n_) * yy;
    return 1.0 + kLineCost * std::abs(y) + (y * side_cost > 0.0 ? std::abs(side_cost) : 0.0);
  };
  const auto is_blocked = [&](int i) { return !covered_.empty() && covered_[i] > 0; };
  const auto heuristic = [&](int i) { return static_cast<float>(std::max(0.0, goal - progress(i))); };

  thread_local Search s;
  s.prepare(static_cast<std::size_t>(n_) * n_);
  using Entry = std::pair<float, int>;  // f, cell
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  s.g[start] = 0.0f;
  s.parent[start] = -1;
  s.stamp[start] = s.now;
  open.push({heuristic(start), start});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float diagonal = static_cast<float>(std::sqrt(2.0) * cell_), straight = static_cast<float>(cell_);
  int reached = -1, expansions = 0;
  while (!open.empty() && expansions < max_expansions) {
    const auto [f, i] = open.top();
    open.pop();
    if (f > s.g[i] + heuristic(i) + 1e-4f) continue;  // a stale entry: reached cheaper since
    if (progress(i) >= goal) {
      reached = i;
      break;
    }
    ++expansions;
    const int x = i % n_, y = i / n_;
    const bool inside = is_blocked(i);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= n_ || ny >= n_) continue;
      const int j = ny * n_ + nx;
      const bool b = is_blocked(j);
      if (b && !inside) continue;  // never into what was seen from outside it
      const float step = (k < 4 ? straight : diagonal) * static_cast<float>(weight(j)) * (b ? 4.0f : 1.0f);
      const float g = s.g[i] + step;
      if (s.stamp[j] == s.now && s.g[j] <= g) continue;
      s.stamp[j] = s.now;
      s.g[j] = g;
      s.parent[j] = i;
      open.push({g + heuristic(j), j});
    }
  }
  if (reached < 0) return {};
  std::vector<Eigen::Vector2d> path;
  for (int i = reached; i >= 0; i = s.parent[i]) path.push_back(centre(i));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace carry::agents
