#pragma once
// The Box2D transport world: a zero-gravity b2World with the rectangular
// payload, N robots attached at its perimeter, and the floor's friction, eq. (1):
//  - viscous force -mu_v v and moment -mu_v (J/m) w: a damping rate mu_v / m on
//    every body gives exactly these totals (sum of -c m_b v_b = -c m v_com, and
//    the parallel-axis sum of the moments is -c J w);
//  - Coulomb force -mu_f m g e_v at the system's centre of mass with stiction
//    (floor_friction.h), no Coulomb moment in the paper's mode.
// Sleeping is off: a sleeping body would silently drop the robots' forces.

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sandbox/scenario.h"

namespace carry::sandbox {

class World {
 public:
  explicit World(const Scenario& scenario);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int robot_count() const { return static_cast<int>(forces_.size()); }
  double time() const { return time_; }
  double dt() const { return dt_; }

  /// Sets the force robot i applies at its body from the next step on [N].
  void set_robot_force(int i, const Eigen::Vector2d& force);
  const Eigen::Vector2d& robot_force(int i) const { return forces_[i]; }
  Eigen::Vector2d robot_velocity(int i) const;
  Eigen::Vector2d robot_position(int i) const;
  /// Where robot i was designed to sit: its attachment point on the payload, in the world.
  Eigen::Vector2d attachment_position(int i) const;

  /// One fixed step of dt.
  void step();

  double total_mass() const { return mass_; }
  /// J, about the system's centre of mass.
  double total_inertia() const { return inertia_; }
  /// The system's centre of mass and its velocity, as of the last step, from
  /// Box2D's bodies: what is drawn, sensed and collided.
  const Eigen::Vector2d& com_position() const { return com_position_; }
  const Eigen::Vector2d& com_velocity() const { return com_velocity_; }
  /// The centre of mass and the payload angle integrated in double from Box2D's own
  /// velocities, as Box2D integrates them (x += h v after each step), for the metrics.
  /// Box2D keeps positions and angles in float, and its increments h v round off
  /// against them: paper_n6's centre of mass ends 3 cm (0.1 % of its 30 m) from the
  /// integral of its velocity, ten times its drift, and paper_n3's angle stops turning
  /// once h w falls below half an ulp (w < 1.5e-5 rad/s), 3.5 mrad short after 300 s.
  const Eigen::Vector2d& integrated_com() const { return integrated_com_; }
  double integrated_angle() const { return integrated_angle_; }
  Eigen::Vector2d payload_position() const;
  double payload_angle() const;
  double payload_angular_velocity() const;
  /// Largest distance of a robot from its attachment point now [m].
  double max_attachment_error() const;
  /// The Coulomb force applied over the last step [N].
  const Eigen::Vector2d& coulomb_force() const { return coulomb_; }
  const Scenario& scenario() const { return scenario_; }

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
  void build_weld(double robot_inertia, double damping);
  void build_rigid(const b2Vec2& com_local);
  void update_com();  // from the bodies, once per step

  // Counts team-obstacle contacts; Box2D calls it during Step.
  struct ContactCounter : b2ContactListener {
    long long begun = 0;
    double impulse = 0.0;
    static bool team_obstacle(b2Contact* c);
    void BeginContact(b2Contact* c) override;
    void PostSolve(b2Contact* c, const b2ContactImpulse* impulse) override;
  };

  void build_obstacles();

  Scenario scenario_;
  std::unique_ptr<b2World> world_;
  ContactCounter contacts_;
  b2Body* obstacle_body_ = nullptr;
  std::vector<std::vector<b2Fixture*>> obstacle_fixtures_;
  std::vector<b2Fixture*> team_fixtures_;
  b2Body* payload_ = nullptr;
  std::vector<b2Body*> robots_;  // empty in rigid mode: robots are payload fixtures
  std::vector<Eigen::Vector2d> forces_;
  Eigen::Vector2d com_local_;  // system centre of mass in the payload frame
  double mass_ = 0.0, inertia_ = 0.0;
  double coulomb_limit_ = 0.0, moment_limit_ = 0.0;
  Eigen::Vector2d coulomb_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d com_position_ = Eigen::Vector2d::Zero(), com_velocity_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d integrated_com_ = Eigen::Vector2d::Zero();
  double integrated_angle_ = 0.0;
  double dt_ = 0.0, time_ = 0.0;
  long long steps_ = 0;
};

}  // namespace carry::sandbox
