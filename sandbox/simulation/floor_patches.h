#pragma once
// Friction patches of the floor (FloorDef::patches): where the floor under the system
// has other coefficients than eq. (1)'s mu_f, mu_v. Pure arithmetic, checked by hand.
//
// The stated rule: the weight rests on support points, the payload's mass split evenly
// over the cell centres of a support_grid on its footprint and each robot's at its
// attachment point. A point j of mass m_j on a patch (the last listed that contains it)
// has that patch's mu_f,j and mu_v,j, elsewhere the floor's. Then
//  - Coulomb: the limit is sum_j mu_f,j m_j g, and the force (with stiction, as for the
//    whole system, floor_friction.h) acts at the friction centroid
//    r_c = sum_j mu_f,j m_j r_j / sum_j mu_f,j m_j from the centre of mass: a payload
//    half on a stickier patch is held back on that side and turns towards it.
//    Like the paper's eq. (1), sliding friction is taken along the centre of mass's
//    velocity (no Coulomb moment from rotation, unless floor.coulomb_moment_arm).
//  - viscous: each point feels -mu_v,j (m_j / m) v_j; the floor's uniform mu_v part stays
//    Box2D's damping (world.h), the difference (mu_v,j - mu_v) is this extra force and
//    its moment about the centre of mass.
// Without patches none of this runs and eq. (1) is applied exactly as before.

#include <Eigen/Core>
#include <vector>

#include "sandbox/model/bodies.h"

namespace carry::sandbox {

struct PatchFriction {
  double coulomb_limit = 0.0;                               ///< sum mu_f,j m_j g [N]
  Eigen::Vector2d coulomb_arm = Eigen::Vector2d::Zero();    ///< r_c, world frame, from the com [m]
  Eigen::Vector2d viscous_force = Eigen::Vector2d::Zero();  ///< the patches' extra viscous force [N]
  double viscous_moment = 0.0;                              ///< its moment about the com [N m]
};

class SupportPoints {
 public:
  struct Point {
    Eigen::Vector2d local;  ///< payload frame [m]
    double mass;            ///< [kg]
  };
  SupportPoints() = default;
  /// The payload's grid and one point per robot with mass > 0 in `robot_masses`
  /// (0: a robot that no longer carries weight, detached).
  SupportPoints(const FloorDef& floor, const PayloadDef& payload, const std::vector<Eigen::Vector2d>& attach,
                const std::vector<double>& robot_masses);

  /// With the centre of mass at `com` (world), the payload frame turned by `rotation`,
  /// the com at `com_local` in the payload frame, moving at v with angular velocity w.
  PatchFriction evaluate(const Eigen::Vector2d& com, const Eigen::Matrix2d& rotation,
                         const Eigen::Vector2d& com_local, const Eigen::Vector2d& v, double w) const;

  const std::vector<Point>& points() const { return points_; }
  double total_mass() const { return mass_; }

 private:
  FloorDef floor_;
  std::vector<Point> points_;
  double mass_ = 0.0;
};

}  // namespace carry::sandbox
