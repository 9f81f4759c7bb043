#pragma once
// The paper's decentralized composite adaptive law and its ablations, registered as
// "composite", "teb", "peb" and "pi":
//
//   s_i   = x_i' - v_des d                                   (velocity error)
//   u_i   = -k s_i - k_I int_0^t s_i + a_if^ + a_iv^ x_i'     eq. (3)
//   e_i   = w_i Theta_i^ - zeta_i                              eq. (20)
//   Theta_i^' = -Gamma (Y_i^T s_i + w_i^T e_i)                 eq. (21)
//   Y_i   = [0_{2x1}  I  x_i']                                 eq. (22)
//
// w_i and zeta_i are the filtered regressor and input power of eqs. (17)-(19)
// (power_regressor.h). "teb" keeps only Y^T s, "peb" only w^T e, "pi" holds Theta_i^
// at theta0.
//
// Sign convention: a_if is the Coulomb resistance the robot must overcome, so
// it points ALONG the motion and enters eq. (3) with a plus sign; eqs. (15)-(16)
// need this sign. (Eq. (4) writes a_if = eps_if f_f with f_f opposing the
// motion; we use a_if = -eps_if f_f.) The same holds for a_iv >= 0.

#include "agents/control_law.h"
#include "agents/power_regressor.h"

namespace carry::agents {

class AgentBatch;

/// The four laws as (name, factory): the registry holds them before any other.
std::vector<std::pair<std::string, ControlLawFactory>> composite_laws();

/// The parameters of the four laws: the paper's Section V values by default. They share
/// one table because they are one law, eq. (3), with the adaptation of eq. (21) in part or
/// off ("pi" reads k, k_i and theta0 alone), so that a sweep over the law keeps the gains.
const ParamTable& composite_law_table();

class CompositeLaw final : public ControlLaw {
 public:
  /// `params` holds every key of composite_law_table(), checked (the registry's).
  CompositeLaw(Adaptation adaptation, const Params& params);

  std::unique_ptr<ControlLaw> clone() const override { return std::make_unique<CompositeLaw>(*this); }
  Eigen::Vector2d act(const Measurement& m, const Eigen::Vector2d& target, bool hold) override;
  void corner(CornerIntegral rule, const Eigen::Matrix2d& turn, const Eigen::Vector2d& target) override;
  void set_params(const Params& params) override;

  Eigen::Vector4d estimates() const override { return theta_; }
  Eigen::Vector2d error_integral() const override { return integral_; }
  Eigen::Vector4d estimate_rate() const override { return theta_rate_; }
  double prediction_error() const override { return prediction_error_; }

 private:
  friend class AgentBatch;  // keeps the laws of a team of plain agents side by side
  void project_coulomb();   // controller.coulomb_bound

  Adaptation adaptation_;
  double k_, k_i_, lambda_;
  double coulomb_bound_ = 0.0;  // [N], 0: no projection
  Eigen::Vector4d gamma_;
  PowerRegressor regressor_;
  Eigen::Vector4d theta_;
  Eigen::Vector4d theta_rate_ = Eigen::Vector4d::Zero();
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d s_prev_ = Eigen::Vector2d::Zero();
  double prediction_error_ = 0.0;
  bool started_ = false;
  bool tracking_term_ = false, prediction_term_ = false, adapts_ = false;  // from the Adaptation
};

}  // namespace carry::agents
