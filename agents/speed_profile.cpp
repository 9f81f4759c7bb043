#include "agents/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agents/checks.h"

namespace carry::agents {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

inline void require(bool ok, const char* what, double value) { detail::require(ok, "speed profile", what, value); }

}  // namespace

double SpeedProfile::varying(double v_des, double t) const {
  switch (kind) {
    case Kind::Constant: return v_des;
    case Kind::Sine: return v_des * (1.0 + amplitude * std::sin(kTwoPi * t / period + phase));
    case Kind::Piecewise: {
      if (t <= points.front().x()) return points.front().y();
      if (t >= points.back().x()) return points.back().y();
      const auto hi = std::upper_bound(points.begin(), points.end(), t,
                                       [](double x, const Eigen::Vector2d& p) { return x < p.x(); });
      const Eigen::Vector2d& b = *hi;
      const Eigen::Vector2d& a = *(hi - 1);
      return a.y() + (b.y() - a.y()) * (t - a.x()) / (b.x() - a.x());
    }
  }
  return v_des;
}

double SpeedProfile::distance(double v_des, double t) const {
  switch (kind) {
    case Kind::Constant: return v_des * t;
    case Kind::Sine: {
      // int_0^t v (1 + A sin(w s + p)) ds = v t + v A (cos p - cos(w t + p)) / w
      const double w = kTwoPi / period;
      return v_des * (t + amplitude * (std::cos(phase) - std::cos(w * t + phase)) / w);
    }
    case Kind::Piecewise: {
      // v is linear between consecutive knots: 0, the points' times inside (0, t), t.
      double d = 0.0, from = 0.0;
      for (const auto& p : points) {
        if (p.x() <= from) continue;
        if (p.x() >= t) break;
        d += 0.5 * (p.x() - from) * (at(v_des, from) + at(v_des, p.x()));
        from = p.x();
      }
      if (t > from) d += 0.5 * (t - from) * (at(v_des, from) + at(v_des, t));
      return d;
    }
  }
  return v_des * t;
}

double SpeedProfile::nominal(double v_des) const {
  if (kind != Kind::Piecewise) return v_des;
  double peak = 0.0;
  for (const auto& p : points) peak = std::max(peak, p.y());
  return peak;
}

void check_speed_profile(const SpeedProfile& p, double v_des) {
  switch (p.kind) {
    case SpeedProfile::Kind::Constant:
      require(std::isfinite(v_des) && v_des > 0.0, "v_des must be finite and > 0", v_des);
      break;
    case SpeedProfile::Kind::Sine:
      require(std::isfinite(v_des) && v_des > 0.0, "v_des must be finite and > 0", v_des);
      require(p.amplitude >= 0.0 && p.amplitude <= 1.0, "amplitude must be in [0, 1]", p.amplitude);
      require(std::isfinite(p.period) && p.period > 0.0, "period must be finite and > 0", p.period);
      require(std::isfinite(p.phase), "phase must be finite", p.phase);
      break;
    case SpeedProfile::Kind::Piecewise: {
      require(!p.points.empty(), "needs at least one (t, v) point, count", 0.0);
      double peak = 0.0;
      for (std::size_t i = 0; i < p.points.size(); ++i) {
        const Eigen::Vector2d& q = p.points[i];
        require(std::isfinite(q.x()) && q.x() >= 0.0, "times must be finite and >= 0", q.x());
        require(std::isfinite(q.y()) && q.y() >= 0.0, "speeds must be finite and >= 0", q.y());
        if (i > 0) require(q.x() > p.points[i - 1].x(), "times must increase", q.x());
        peak = std::max(peak, q.y());
      }
      require(peak > 0.0, "needs a speed > 0 somewhere, largest", peak);
      break;
    }
  }
}

}  // namespace carry::agents
