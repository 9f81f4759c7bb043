#pragma once
// The Box2D transport world: a zero-gravity b2World with the rectangular
// payload, N robots attached at its perimeter, and the floor's friction, eq. (1):
//  - viscous force -mu_v v and moment -mu_v (J/m) w: a damping rate c = mu_v / m on
//    every body gives exactly these totals (sum of -c m_b v_b = -c m v_com, and
//    the parallel-axis sum of the moments is -c J w); applied as forces that step
//    exactly as Box2D's implicit damping would, computed in double;
//  - Coulomb force -mu_f m g e_v at the system's centre of mass with stiction
//    (floor_friction.h), no Coulomb moment in the paper's mode.
// Sleeping is off: a sleeping body would silently drop the robots' forces.
//
// The pose in double: Box2D keeps positions and angles in float and advances them as
// float(x + float(h v)), which rounds every increment against the coordinate. The
// system's pose (centre of mass and payload angle) is integrated here in double from
// Box2D's velocities, and after every step the payload body is placed from it, so
// rounding never accumulates into the geometry that the forces' moments and the welds'
// lever arms come from (a weld's velocity constraint depends on the payload's angle
// only; the welded robots follow the payload through the welds' position correction).
// Moments are computed in double from the pose, never from differences of Box2D's float
// coordinates. While the team touches an obstacle, Box2D's position solver pushes it
// out, and the pose is taken from Box2D as it is (docs/model.md).

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sandbox/simulation/floor_patches.h"
#include "sandbox/simulation/world_def.h"

namespace carry::sandbox {

class World {
 public:
  /// Throws std::invalid_argument without robots.
  explicit World(const WorldDef& def);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int robot_count() const { return static_cast<int>(forces_.size()); }
  double time() const { return time_; }
  double dt() const { return dt_; }

  /// Robot i lets go of the payload (weld mode only): its body leaves the world, the
  /// system's mass, centre of mass and inertia are those of the rest from now on.
  void detach_robot(int i);
  bool attached(int i) const { return attached_[i] != 0; }
  /// Sets the force robot i applies at its body from the next step on [N].
  void set_robot_force(int i, const Eigen::Vector2d& force) { forces_[i] = force; }  // i in [0, robot_count())
  const Eigen::Vector2d& robot_force(int i) const { return forces_[i]; }
  /// Zero for a detached robot.
  Eigen::Vector2d robot_velocity(int i) const;
  /// Where a detached robot let go.
  Eigen::Vector2d robot_position(int i) const;
  /// Robot i's orientation, as its own compass reads it [rad]: welded (or rigid), it turns
  /// with the payload (mounted at the payload's starting angle, so the two agree); a
  /// detached robot's is the payload's angle when it let go.
  double robot_heading(int i) const { return attached_[i] ? angle_ : last_heading_[i]; }
  /// Where robot i was designed to sit: its attachment point on the payload, in the world.
  Eigen::Vector2d attachment_position(int i) const { return com_ + arm(i); }

  /// One fixed step of dt.
  void step();

  double total_mass() const { return mass_; }
  /// J, about the system's centre of mass.
  double total_inertia() const { return inertia_; }
  /// The system's centre of mass [m] and the payload angle [rad], in double (see above).
  const Eigen::Vector2d& com_position() const { return com_; }
  double payload_angle() const { return angle_; }
  /// The velocity of the system's centre of mass [m/s], from Box2D's bodies.
  const Eigen::Vector2d& com_velocity() const { return com_velocity_; }
  double payload_angular_velocity() const;
  /// The payload's own centre (the origin of its frame) in the world [m].
  Eigen::Vector2d payload_position() const;
  /// How far the last step moved a welded robot from its attachment point [m]: the
  /// welds' flex over one step, before the bodies are placed from the pose again (0 in
  /// rigid mode). Where the team touches an obstacle, the flex accumulated since contact.
  double max_attachment_error() const { return flex_; }
  /// The Coulomb limit of the last step [N]: mu_f m g, or the support points' sum on patches.
  double coulomb_limit() const { return last_limit_; }
  /// The Coulomb force applied over the last step [N].
  const Eigen::Vector2d& coulomb_force() const { return coulomb_; }
  /// What it was built from, with the edits made since (obstacles, floor).
  const WorldDef& definition() const { return def_; }

  /// Robot i's own disc (a payload fixture in rigid mode); null once it has let go, and in a
  /// team that nothing can touch or see (no obstacles, no rays: add_team_fixtures()).
  const b2Fixture* robot_fixture(int i) const { return robot_fixtures_[i]; }
  /// The team's shapes (the payload's box, the robots' discs), if not made yet: for obstacles
  /// added later or rays switched on. Without them the bodies are masses and joints only, and
  /// Box2D does not move their bounding boxes through its broadphase every step (issue 26).
  void add_team_fixtures();

  b2World& box2d() { return *world_; }
  const b2World& box2d() const { return *world_; }

  /// Obstacles: one static body holding every obstacle's fixtures.
  int obstacle_count() const { return static_cast<int>(obstacle_fixtures_.size()); }
  /// Contacts of the payload or a robot with an obstacle that began so far.
  long long contact_count() const { return contacts_.begun; }
  /// Sum of the normal impulses of those contacts [N s].
  double contact_impulse() const { return contacts_.impulse; }
  /// Interactive edits (the window): the obstacles are rebuilt from `list`.
  void set_obstacles(const std::vector<obstacles::ObstacleDef>& list);
  /// The obstacle whose shape contains p (walls: within `reach` metres); -1 if none.
  int obstacle_at(const Eigen::Vector2d& p, double reach = 0.1) const;
  /// New floor coefficients from now on (the window's sliders).
  void set_floor(double mu_f, double mu_v);

  /// Smallest distance from the payload or a robot to any obstacle now [m];
  /// `horizon` (or more) when nothing is that close.
  double clearance(double horizon = 2.0) const;

 private:
  void build_weld();
  void update_system();  // mass, com, inertia and arms of the attached bodies
  // The viscous force and moment of eq. (1) on a body of that mass or inertia over the
  // next step, given the other force or torque on it (see .cpp).
  Eigen::Vector2d viscous(const b2Body* b, double mass, const Eigen::Vector2d& force) const;
  double viscous_moment(double inertia, double w, double torque) const;
  void build_rigid(const b2Vec2& com_local);
  void update_com_velocity();  // from the bodies, once per step
  void set_rotation();         // rotation_ from angle_
  void place_payload();        // the payload's Box2D transform from the double pose
  Eigen::Vector2d arm(int i) const { return rotation_ * arm_local_[i]; }  // robot i from the com
  void adopt_box2d_pose();     // the double pose from Box2D's bodies (in contact)
  double weld_flex() const;    // robots from their attachment points, in Box2D's floats

  // Counts team-obstacle contacts; Box2D calls it during Step.
  struct ContactCounter : b2ContactListener {
    long long begun = 0;
    int touching = 0;  // team-obstacle contacts touching now
    double impulse = 0.0;
    static bool team_obstacle(b2Contact* c);
    void BeginContact(b2Contact* c) override;
    void EndContact(b2Contact* c) override;
    void PostSolve(b2Contact* c, const b2ContactImpulse* impulse) override;
  };

  void build_obstacles();

  WorldDef def_;
  std::unique_ptr<b2World> world_;
  ContactCounter contacts_;
  b2Body* obstacle_body_ = nullptr;
  std::vector<std::vector<b2Fixture*>> obstacle_fixtures_;
  std::vector<b2Fixture*> team_fixtures_;
  std::vector<b2Fixture*> robot_fixtures_;  // per robot, null once detached (or no shapes yet)
  bool team_shapes_ = false;                // the team's fixtures made
  void add_payload_box();
  b2Fixture* add_robot_disc(std::size_t i);
  b2Body* payload_ = nullptr;
  std::vector<b2Body*> robots_;  // empty in rigid mode: robots are payload fixtures
  std::vector<Eigen::Vector2d> forces_;
  Eigen::Vector2d com_local_;  // system centre of mass in the payload frame
  std::vector<Eigen::Vector2d> arm_local_;  // each robot from the centre of mass, payload frame
  Eigen::Matrix2d rotation_ = Eigen::Matrix2d::Identity();  // R(angle_)
  double mass_ = 0.0, inertia_ = 0.0;
  double coulomb_limit_ = 0.0, moment_limit_ = 0.0, last_limit_ = 0.0;
  double viscous_gain_ = 0.0;  // c / (1 + h c), c = mu_v / m [1/s]
  std::vector<double> robot_masses_, robot_inertias_;
  std::vector<unsigned char> attached_;  // not vector<bool>: read per robot per step, bits cost shifts
  std::vector<Eigen::Vector2d> last_position_;  // of detached robots
  std::vector<double> last_heading_;
  SupportPoints support_;  // with friction patches
  Eigen::Vector2d coulomb_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_ = Eigen::Vector2d::Zero(), com_velocity_ = Eigen::Vector2d::Zero();
  double angle_ = 0.0;
  double flex_ = 0.0;
  double dt_ = 0.0, time_ = 0.0;
  long long steps_ = 0;
};

}  // namespace carry::sandbox
