// A user's control law: PI with a leaky integral, dI/dt = s - leak I, which forgets
// old errors instead of carrying them for the whole run:
//   u_i = -k s_i - k_I I_i,  s_i = x_i' - v_des d,   leak = controller.lambda [1/s]
// Like every law it sees only its robot's own Measurement. One file and one
// registration: `controller.kind: leaky_pi` in a scenario selects it.
#include <memory>

#include "agents/control_law.h"

namespace {

using carry::agents::ControllerGains;
using carry::agents::Measurement;

class LeakyPiLaw : public carry::agents::ControlLaw {
 public:
  explicit LeakyPiLaw(const ControllerGains& g) : g_(g) {}
  std::unique_ptr<ControlLaw> clone() const override { return std::make_unique<LeakyPiLaw>(*this); }
  void set_gains(const ControllerGains& g) override { g_ = g; }
  Eigen::Vector2d error_integral() const override { return integral_; }

  Eigen::Vector2d act(const Measurement& m, const Eigen::Vector2d& target, bool hold) override {
    const Eigen::Vector2d s = m.velocity - target;
    if (started_ && !hold) integral_ += m.dt * (s - g_.lambda * integral_);  // explicit Euler
    started_ = true;
    return -g_.k * s - g_.k_i * integral_;
  }

 private:
  ControllerGains g_;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

const carry::agents::ControlLawRegistrar registration(
    "leaky_pi", [](const ControllerGains& g) { return std::make_unique<LeakyPiLaw>(g); });

}  // namespace
