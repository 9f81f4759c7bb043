#pragma once
// The paper's prediction of the steady state (its Section IV, under z -> 0 and
// estimation errors -> 0): the rotation theta_oss that solves eq. (29) and the error
// norm of eq. (31), from the robots' placement alone.
//
// r_i and theta_i are taken as Section II defines them: the vector from the system's
// centre of mass to robot i's attachment, its length and its angle at t = 0 in the frame
// whose x axis is the target direction (the paper takes theta_o(0) = 0 in that frame).
//
// b and beta are left implicit by the paper ("constants that depend on ||r_i|| and
// theta_i"). From eq. (12) = eq. (14):
//   (mu_v v_des / N) sum_i ||r_i|| sin(theta + theta_i)
//     = (mu_v v_des / N) (C sin theta + S cos theta),  C = sum ||r_i|| cos theta_i,
//                                                      S = sum ||r_i|| sin theta_i,
//     = b sin(theta + beta)  with  b = (mu_v v_des / N) sqrt(C^2 + S^2),  beta = atan2(S, C).
// So b is (mu_v v_des / N) times |sum_i r_i|, the length of the arms' sum; and
// rho^2 + D = C^2 + S^2 = |sum_i r_i|^2 (eqs. (13), (30)).
//
// Eq. (29), b sin(theta + beta) - D sin theta = 0, expands to
//   sin theta (b cos beta - D) + cos theta (b sin beta) = 0,
// so tan theta = b sin beta / (D - b cos beta): two roots half a turn apart, unless both
// sides vanish (then every angle solves it and none is predicted). Of the two, the one
// where the residual's slope b cos(theta + beta) - D cos theta is positive is stable (the
// moment the residual makes turns the payload back towards it); that is theta_oss.

#include <Eigen/Core>
#include <vector>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

struct RotationPrediction {
  std::vector<double> arm, arm_angle;  ///< ||r_i|| [m] and theta_i [rad], as above
  double rho = 0.0;                    ///< eq. (13) [m]
  double b = 0.0, beta = 0.0;          ///< eq. (14) [N m, rad]
  double D = 0.0;                      ///< eq. (30) [m^2]
  double arm_sum = 0.0;                ///< |sum_i r_i| [m]
  std::vector<double> roots;           ///< eq. (29) in (-pi, pi], the stable one first; empty if degenerate
  double theta_ss = 0.0;               ///< the stable root [rad]; NaN if degenerate
  double error_norm = 0.0;             ///< eq. (31): sqrt(2 rho^2 (1 - cos theta_ss)) [m]
};

/// From the arms alone: ||r_i||, theta_i, the viscous coefficient mu_v and v_des.
RotationPrediction predict_rotation(const std::vector<double>& arm, const std::vector<double>& arm_angle, double mu_v,
                                    double v_des);
/// From a scenario: its attachments and masses about the system's centre of mass, its
/// payload's initial angle, its heading, mu_v and v_des (the nominal speed of a profile).
RotationPrediction predict_rotation(const Scenario& scenario);

/// The steady state derived here from eqs. (1)-(3) directly (docs/analysis.md, "The steady
/// state from the model"), for the case eq. (29) cannot describe: each robot i adds a
/// constant force c_i (its estimates' a_if^ + a_iv^ v_des d at steady state, task frame).
/// With every s_i = 0 and the payload turned by theta and still, robot i's integral is
/// sigma + (R(theta) - I) r_i, and the forces and the moment about the centre of mass balance:
///   force:  sum_i c_i - k_I (N sigma + (R - I) S) = F,   S = sum_i r_i,  F the resistance
///   moment: -K sin theta + sum_i (R r_i) x w_i = 0,       K = k_I (rho^2 - |S|^2 / N) >= 0,
///           w_i = c_i - (1/N) sum_j c_j + F / N
/// which is -(K + Q) sin theta + P cos theta = 0 with P = sum_i r_i x w_i, Q = sum_i r_i . w_i:
/// one stable root, theta_ss = atan2(P, K + Q), and
///   sigma = (sum_i c_i - F) / (N k_I) - (R(theta_ss) - I) S / N.
struct SteadyRotation {
  double theta_ss = 0.0;       ///< [rad]; NaN when K + Q and P both vanish
  Eigen::Vector2d sigma = Eigen::Vector2d::Zero();  ///< task frame [m]
  double K = 0.0, P = 0.0, Q = 0.0;  ///< as above [N m]
};

/// From the arms r_i (task frame, from the system's centre of mass, at t = 0), k_I, each
/// robot's constant force c_i and the resistance F (task frame).
SteadyRotation steady_rotation(const std::vector<Eigen::Vector2d>& arms, double k_i,
                               const std::vector<Eigen::Vector2d>& shares, const Eigen::Vector2d& resistance);

/// The steady state of a scenario whose robots carry equal shares (any shares, equal for
/// every robot: then the result depends on the placement, k_I and the resistance
/// F = (mu_f m g + mu_v v_des) d alone; the PI law, whose integrals end up carrying F,
/// reaches it too). NaN fields when the control law has no k_i.
SteadyRotation steady_rotation_equal_shares(const Scenario& scenario);

/// The same with each robot's own constant force c_i (world frame): the balance that the
/// estimates where a run ends imply (c_i = a_if^ + a_iv^ v_des d), which a run whose estimates
/// have settled sits at. NaN fields when the control law has no k_i.
SteadyRotation steady_rotation_with_shares(const Scenario& scenario, const std::vector<Eigen::Vector2d>& shares);

/// The arms r_i of a scenario, task frame, from the system's centre of mass, at t = 0.
std::vector<Eigen::Vector2d> task_frame_arms(const Scenario& scenario);

}  // namespace carry::sandbox
