// A user's control law: PI with a leaky integral, dI/dt = s - leak_rate I, which forgets
// old errors instead of carrying them for the whole run:
//   u_i = -k s_i - k_I I_i,  s_i = x_i' - v_des d
// Like every law it sees only its robot's own Measurement. One file and one
// registration with its parameter table: `controller.kind: leaky_pi` in a scenario
// selects it, and its keys (k, k_i, leak_rate) are the controller block's.
#include <memory>

#include "agents/control_law.h"

namespace {

using carry::agents::Measurement;
using carry::agents::ParamRange;
using carry::agents::Params;

class LeakyPiLaw : public carry::agents::ControlLaw {
 public:
  static carry::agents::ParamTable table() {
    return {{"k", "N s/m", ParamRange::positive(), {0.5}, "proportional gain"},
            {"k_i", "N/m", ParamRange::non_negative(), {2.0}, "integral gain"},
            {"leak_rate", "1/s", ParamRange::non_negative(), {0.01}, "how fast the integral forgets old errors"}};
  }

  explicit LeakyPiLaw(const Params& p) { set_params(p); }
  std::unique_ptr<ControlLaw> clone() const override { return std::make_unique<LeakyPiLaw>(*this); }
  void set_params(const Params& p) override {
    k_ = p.number("k");
    k_i_ = p.number("k_i");
    leak_ = p.number("leak_rate");
  }
  Eigen::Vector2d error_integral() const override { return integral_; }

  Eigen::Vector2d act(const Measurement& m, const Eigen::Vector2d& target, bool hold) override {
    const Eigen::Vector2d s = m.velocity - target;
    if (started_ && !hold) integral_ += m.dt * (s - leak_ * integral_);  // explicit Euler
    started_ = true;
    return -k_ * s - k_i_ * integral_;
  }

 private:
  double k_ = 0.0, k_i_ = 0.0, leak_ = 0.0;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

const carry::agents::ControlLawRegistrar registration("leaky_pi", LeakyPiLaw::table(),
                                                      [](const Params& p) { return std::make_unique<LeakyPiLaw>(p); });

}  // namespace
