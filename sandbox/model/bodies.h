#pragma once
// The bodies of a scenario, payload, robots and floor, and how the robots are
// attached: what the Box2D world is built from (simulation/world_def.h), apart from
// the rest of the file model. Units are SI; angles in radians.

#include <Eigen/Core>
#include <vector>

#include "obstacles/obstacle.h"

namespace carry::sandbox {

struct PayloadDef {
  Eigen::Vector2d size{2.0, 0.8944};  ///< full width (x) and height (y) in its own frame [m], > 0
  double mass = 1.0;                  ///< m_o [kg], > 0
  double inertia = 0.4;               ///< I_o about its centre [kg m^2], > 0
  Eigen::Vector2d position{0.0, 0.0}; ///< initial centre in the world [m]
  double angle = 0.0;                 ///< initial orientation theta_o(0) [rad]
  /// Initial velocity of the system's centre of mass [m/s] (default at rest).
  Eigen::Vector2d velocity{0.0, 0.0};
  double angular_velocity = 0.0;      ///< initial angular velocity [rad/s]
};

enum class Placement { Explicit, Even, Random };

/// The paper's Section V team size, the default (placed evenly).
constexpr int kPaperTeamSize = 6;

struct RobotsDef {
  double mass = 0.05;    ///< m_r, each robot [kg], > 0 (unless masses says otherwise)
  double radius = 0.03;  ///< drawn and collision radius [m], > 0
  Placement placement = Placement::Even;
  /// Attachment points in the payload frame, on its perimeter [m]; resolved
  /// from the placement rule when not explicit. Never empty after loading.
  std::vector<Eigen::Vector2d> attach;
  /// Per-robot masses of a heterogeneous team (robots.overrides); empty: all `mass`.
  std::vector<double> masses;

  double mass_of(std::size_t i) const { return masses.empty() ? mass : masses[i]; }
};

/// A region of the floor with its own coefficients (box, circle or convex polygon).
struct FrictionPatch {
  obstacles::ObstacleDef region;
  double mu_f = 0.1;  ///< [-], >= 0
  double mu_v = 0.3;  ///< [N s/m], >= 0
};

struct FloorDef {
  double mu_f = 0.1;  ///< Coulomb coefficient mu_f, eq. (1), >= 0
  double mu_v = 0.3;  ///< viscous coefficient mu_v [N s/m], eq. (1), >= 0
  double g = 9.81;    ///< gravitational acceleration [m/s^2], > 0
  /// Lever arm of a Coulomb moment mu_f m g arm [m]. 0 is the paper's mode
  /// (no Coulomb moment, Section II); > 0 adds a moment with stiction.
  double coulomb_moment_arm = 0.0;
  /// Patches; where they overlap, the later one counts. With patches the weight is carried
  /// by support points (simulation/world.h): the payload's mass split evenly over a
  /// support_grid of its footprint, each robot's at its attachment point.
  std::vector<FrictionPatch> patches;
  Eigen::Vector2i support_grid{8, 4};  ///< cells along the payload's x and y, each >= 1
};

/// How the robots are fixed to the payload.
enum class Attachment {
  Weld,   ///< separate bodies joined by Box2D weld joints (the default)
  Rigid,  ///< robot fixtures on the payload body: exact rigid cross-check
};

/// m of eq. (2): payload and robots [kg].
double system_mass(const PayloadDef& payload, const RobotsDef& robots);
/// The system's centre of mass in the payload frame [m].
Eigen::Vector2d system_com_local(const PayloadDef& payload, const RobotsDef& robots);

}  // namespace carry::sandbox
