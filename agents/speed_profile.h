#pragma once
// The desired speed v_des(t) of the task, which every robot evaluates from its own
// clock (no communication). The paper's v_des is the constant profile; a varying one
// asks whether the regressor can then tell Coulomb from viscous friction (eq. 17-21
// see the same speed otherwise).

#include <Eigen/Core>
#include <vector>

namespace carry::agents {

struct SpeedProfile {
  enum class Kind {
    Constant,   ///< v_des(t) = v_des, the paper's task
    Sine,       ///< v_des (1 + amplitude sin(2 pi t / period + phase))
    Piecewise,  ///< linear between (t, v) points, held before the first and after the last
  };
  Kind kind = Kind::Constant;
  double amplitude = 0.0;  ///< sine: relative, in [0, 1]
  double period = 20.0;    ///< sine [s], > 0
  double phase = 0.0;      ///< sine [rad]
  std::vector<Eigen::Vector2d> points;  ///< piecewise: (t [s], v [m/s]), t increasing, v >= 0

  /// v_des(t) [m/s], from the task's constant (or mean) v_des; piecewise ignores it.
  double at(double v_des, double t) const { return kind == Kind::Constant ? v_des : varying(v_des, t); }
  /// int_0^t v_des(s) ds [m]: how far the task asks the team to have gone by t.
  double distance(double v_des, double t) const;
  /// The speed that sets scales (arrows, bands): v_des, or the piecewise profile's largest.
  double nominal(double v_des) const;

 private:
  double varying(double v_des, double t) const;  // at() for the sine and piecewise profiles
};

/// Throws std::invalid_argument naming what is wrong (non-finite, negative speed, ...).
void check_speed_profile(const SpeedProfile& p, double v_des);

}  // namespace carry::agents
