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

}  // namespace carry::sandbox
