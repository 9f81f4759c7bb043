#include "sandbox/simulation/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sandbox/simulation/box2d_support.h"
#include "sandbox/simulation/box2d_timer.h"
#include "sandbox/simulation/floor_friction.h"

namespace carry::sandbox {

using detail::cross;
using detail::from_b2;
using detail::to_b2;

World::World(const WorldDef& def)
    : def_(def), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  const auto& p = def_.payload;
  const auto& r = def_.robots;
  const int n = static_cast<int>(r.attach.size());
  if (n == 0) throw std::invalid_argument("World: the scenario has no robots");
  detail::box2d_profile_timed();  // links in carry's b2Timer, which reads no clock unless asked (box2d_timer.h)
  dt_ = def_.dt;
  world_->SetAllowSleeping(false);
  world_->SetContactListener(&contacts_);
  forces_.assign(n, Eigen::Vector2d::Zero());

  for (int i = 0; i < n; ++i) {
    robot_masses_.push_back(r.mass_of(i));
    robot_inertias_.push_back(0.5 * r.mass_of(i) * r.radius * r.radius);  // a disc; Box2D needs > 0
  }
  attached_.assign(n, 1);
  last_position_.assign(n, Eigen::Vector2d::Zero());
  last_heading_.assign(n, 0.0);
  update_system();
  set_floor(def_.floor.mu_f, def_.floor.mu_v);  // eq. (1): the Coulomb limits, the viscous rate

  // The pose in double; the bodies are placed from it below.
  angle_ = p.angle;
  set_rotation();
  com_ = p.position + rotation_ * com_local_;

  payload_ = detail::add_dynamic_body(*world_, to_b2(p.position), static_cast<float>(p.angle));
  // The team's shapes only where something can touch them or a ray stop at them; made here,
  // in the order of the bodies, or by add_team_fixtures() when that comes later.
  team_shapes_ = !def_.obstacles.empty() || def_.rays_cast;
  if (team_shapes_) add_payload_box();

  if (def_.attachment == Attachment::Weld)
    build_weld();
  else
    build_rigid(to_b2(com_local_));
  place_payload();
  for (std::size_t i = 0; i < robots_.size(); ++i)
    robots_[i]->SetTransform(to_b2(attachment_position(i)), static_cast<float>(angle_));

  // Initial rigid-body motion about the system's centre of mass.
  auto set_motion = [&](b2Body* b, const Eigen::Vector2d& arm) {
    const Eigen::Vector2d v = p.velocity + p.angular_velocity * Eigen::Vector2d(-arm.y(), arm.x());
    b->SetLinearVelocity(to_b2(v));
    b->SetAngularVelocity(static_cast<float>(p.angular_velocity));
  };
  set_motion(payload_, robots_.empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(-rotation_ * com_local_));
  for (int i = 0; i < static_cast<int>(robots_.size()); ++i) set_motion(robots_[i], arm(i));
  update_com_velocity();
  build_obstacles();
}

// System mass, centre of mass (payload frame) and inertia J about it, eq. (2), over the
// robots still attached.
void World::update_system() {
  const auto& p = def_.payload;
  const auto& r = def_.robots;
  mass_ = p.mass;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < r.attach.size(); ++i)
    if (attached_[i]) mass_ += robot_masses_[i], c += robot_masses_[i] * r.attach[i];
  com_local_ = c / mass_;
  inertia_ = p.inertia + p.mass * com_local_.squaredNorm();
  arm_local_.clear();
  for (std::size_t i = 0; i < r.attach.size(); ++i) {
    arm_local_.push_back(r.attach[i] - com_local_);
    if (attached_[i]) inertia_ += robot_inertias_[i] + robot_masses_[i] * arm_local_.back().squaredNorm();
  }
}

void World::set_floor(double mu_f, double mu_v) {
  def_.floor.mu_f = mu_f;
  def_.floor.mu_v = mu_v;
  if (!def_.floor.patches.empty()) {
    std::vector<double> carried(robot_masses_);
    for (std::size_t i = 0; i < carried.size(); ++i)
      if (!attached_[i]) carried[i] = 0.0;
    support_ = SupportPoints(def_.floor, def_.payload, def_.robots.attach, carried);
  }
  coulomb_limit_ = mu_f * mass_ * def_.floor.g;
  last_limit_ = coulomb_limit_;
  moment_limit_ = coulomb_limit_ * def_.floor.coulomb_moment_arm;
  const double rate = mu_v / mass_;  // c: mu_v / m per body gives the totals of eq. (1), see header
  viscous_gain_ = rate / (1.0 + dt_ * rate);
}

void World::build_weld() {
  const auto& p = def_.payload;
  const auto& r = def_.robots;
  detail::set_mass(payload_, p.mass, b2Vec2(0.0f, 0.0f), p.inertia);

  for (std::size_t i = 0; i < r.attach.size(); ++i) {
    const Eigen::Vector2d& a = r.attach[i];
    b2Body* body = detail::add_dynamic_body(*world_, payload_->GetWorldPoint(to_b2(a)), payload_->GetAngle());
    robots_.push_back(body);
    robot_fixtures_.push_back(team_shapes_ ? add_robot_disc(i) : nullptr);
    detail::set_mass(body, robot_masses_[i], b2Vec2(0.0f, 0.0f), robot_inertias_[i]);

    // Stiffness 0: a rigid weld, up to the solver's flex. The anchors are given in the
    // bodies' frames, not found from their float world positions (Initialize would).
    b2WeldJointDef jd;
    jd.bodyA = payload_;
    jd.bodyB = body;
    jd.localAnchorA = to_b2(a);
    jd.localAnchorB = b2Vec2(0.0f, 0.0f);
    jd.referenceAngle = 0.0f;
    jd.collideConnected = false;
    world_->CreateJoint(&jd);
  }
}

void World::build_rigid(const b2Vec2& c) {
  robot_fixtures_.assign(def_.robots.attach.size(), nullptr);
  if (team_shapes_)
    for (std::size_t i = 0; i < robot_fixtures_.size(); ++i) robot_fixtures_[i] = add_robot_disc(i);
  // The whole system as one body; Box2D wants I about the body origin. The discs have no
  // density: the mass is the system's either way.
  detail::set_mass(payload_, mass_, c, inertia_ + mass_ * com_local_.squaredNorm());
}

void World::add_payload_box() {
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(def_.payload.size.x() / 2), static_cast<float>(def_.payload.size.y() / 2));
  team_fixtures_.push_back(detail::add_team_fixture(payload_, box));
}

// Robot i's disc: on its own body (welded), or on the team's one body at its attachment (rigid).
b2Fixture* World::add_robot_disc(std::size_t i) {
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(def_.robots.radius);
  if (robots_.empty()) disc.m_p = to_b2(def_.robots.attach[i]);
  team_fixtures_.push_back(detail::add_team_fixture(robots_.empty() ? payload_ : robots_[i], disc));
  return team_fixtures_.back();
}

void World::add_team_fixtures() {
  if (team_shapes_) return;
  team_shapes_ = true;
  add_payload_box();
  for (std::size_t i = 0; i < robot_fixtures_.size(); ++i)
    if (attached_[i]) robot_fixtures_[i] = add_robot_disc(i);
}

void World::detach_robot(int i) {
  if (robots_.empty()) throw std::logic_error("World: robots of a rigid team cannot detach");
  if (!attached_.at(i)) return;
  const Eigen::Vector2d payload = payload_position();  // stays where it is; the com moves
  last_position_[i] = robot_position(i);
  last_heading_[i] = angle_;
  b2Body* body = robots_[i];
  team_fixtures_.erase(std::remove_if(team_fixtures_.begin(), team_fixtures_.end(),
                                      [body](const b2Fixture* f) { return f->GetBody() == body; }),
                       team_fixtures_.end());
  world_->DestroyBody(robots_[i]);  // and its weld
  robots_[i] = nullptr;
  robot_fixtures_[i] = nullptr;
  attached_[i] = 0;
  forces_[i].setZero();
  update_system();
  set_floor(def_.floor.mu_f, def_.floor.mu_v);
  com_ = payload + rotation_ * com_local_;
  update_com_velocity();
}

Eigen::Vector2d World::robot_velocity(int i) const {
  if (!attached_[i]) return Eigen::Vector2d::Zero();
  if (robots_.empty()) {  // rigid: the payload body's centre is the system's centre of mass
    const Eigen::Vector2d r = arm(i);
    return from_b2(payload_->GetLinearVelocity()) +
           static_cast<double>(payload_->GetAngularVelocity()) * Eigen::Vector2d(-r.y(), r.x());
  }
  return from_b2(robots_[i]->GetLinearVelocity());
}

Eigen::Vector2d World::robot_position(int i) const {
  if (!attached_[i]) return last_position_[i];
  if (robots_.empty()) return attachment_position(i);
  return from_b2(robots_[i]->GetPosition());
}

Eigen::Vector2d World::payload_position() const { return com_ - rotation_ * com_local_; }
double World::payload_angular_velocity() const { return payload_->GetAngularVelocity(); }

void World::update_com_velocity() {
  if (robots_.empty()) {
    com_velocity_ = from_b2(payload_->GetLinearVelocity());
    return;
  }
  Eigen::Vector2d v = def_.payload.mass * from_b2(payload_->GetLinearVelocity());
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i]) v += robot_masses_[i] * from_b2(robots_[i]->GetLinearVelocity());
  com_velocity_ = v / mass_;
}

void World::set_rotation() {
  const double c = std::cos(angle_), s = std::sin(angle_);
  rotation_ << c, -s, s, c;
}

void World::place_payload() {
  payload_->SetTransform(to_b2(payload_position()), static_cast<float>(angle_));
}

void World::adopt_box2d_pose() {
  angle_ = payload_->GetAngle();
  if (robots_.empty()) {
    com_ = from_b2(payload_->GetWorldCenter());
  } else {
    Eigen::Vector2d c = def_.payload.mass * from_b2(payload_->GetWorldCenter());
    for (std::size_t i = 0; i < robots_.size(); ++i)
      if (robots_[i]) c += robot_masses_[i] * from_b2(robots_[i]->GetWorldCenter());
    com_ = c / mass_;
  }
  set_rotation();
}

double World::weld_flex() const {
  double worst2 = 0.0;  // squared: one square root per call, not one per robot
  const auto& attach = def_.robots.attach;
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i]) worst2 = std::max(worst2, (from_b2(robots_[i]->GetPosition()) -
                               from_b2(payload_->GetWorldPoint(to_b2(attach[i])))).squaredNorm());
  return std::sqrt(worst2);
}

// eq. (1), viscous part. Box2D's damping, v <- (v + h F/m) / (1 + h c), is applied as the
// force that gives the same step, -m c / (1 + h c) (v + h F/m), with the factor in double:
// Box2D rounds 1 + h c to float (1 + 5e-4 to within 6e-8), which changes c by up to 1e-4 of
// itself, differently for every step size.
Eigen::Vector2d World::viscous(const b2Body* b, double mass, const Eigen::Vector2d& force) const {
  return -viscous_gain_ * (mass * from_b2(b->GetLinearVelocity()) + dt_ * force);
}
double World::viscous_moment(double inertia, double w, double torque) const {
  return -viscous_gain_ * (inertia * w + dt_ * torque);
}

void World::step() {
  // Forces and their moments about the system's centre of mass, from the double pose.
  Eigen::Vector2d total = Eigen::Vector2d::Zero();
  double moment = 0.0;
  const bool moments = robots_.empty() || moment_limit_ > 0.0;  // the welds carry them otherwise
  for (int i = 0; i < robot_count(); ++i) {
    if (!attached_[i]) continue;
    const Eigen::Vector2d& f = forces_[i];
    total += f;
    if (moments) moment += cross(arm(i), f);
    if (!robots_.empty()) {
      b2Body* b = robots_[i];
      b->ApplyForceToCenter(to_b2(f + viscous(b, robot_masses_[i], f)), true);
      b->ApplyTorque(static_cast<float>(viscous_moment(robot_inertias_[i], b->GetAngularVelocity(), 0.0)), true);
    }
  }
  // eq. (1): Coulomb force at the system's centre of mass, so it exerts no moment; on
  // patches, with the support points' limit at their friction centroid (floor_patches.h).
  PatchFriction patch;
  patch.coulomb_limit = coulomb_limit_;
  if (!def_.floor.patches.empty())
    patch = support_.evaluate(com_, rotation_, com_local_, com_velocity_, payload_angular_velocity());
  coulomb_ = sandbox::coulomb_force(mass_, patch.coulomb_limit, com_velocity_, total + patch.viscous_force, dt_);
  last_limit_ = patch.coulomb_limit;
  const Eigen::Vector2d floor_force = coulomb_ + patch.viscous_force;
  const double floor_moment = cross(patch.coulomb_arm, coulomb_) + patch.viscous_moment;  // about the com
  Eigen::Vector2d force;  // on the payload body, at its centre
  double torque = 0.0;    // on the payload body, about its centre
  if (robots_.empty()) {  // rigid: the body's centre is the system's centre of mass
    force = total + floor_force;
    torque = moment + floor_moment;
  } else {  // weld: the payload's centre sits at -R c from the system's centre of mass
    force = floor_force;
    torque = cross(rotation_ * com_local_, floor_force) + floor_moment;
  }
  if (moment_limit_ > 0.0)
    torque += coulomb_moment(inertia_, moment_limit_, payload_angular_velocity(), moment, dt_);
  const double w = payload_angular_velocity();
  if (robots_.empty()) {
    force += viscous(payload_, mass_, force);
    torque += viscous_moment(inertia_, w, torque);
  } else {
    force += viscous(payload_, def_.payload.mass, force);
    torque += viscous_moment(def_.payload.inertia, w, torque);
  }
  payload_->ApplyForceToCenter(to_b2(force), true);
  if (torque != 0.0) payload_->ApplyTorque(static_cast<float>(torque), true);
  world_->Step(static_cast<float>(dt_), def_.velocity_iterations,
               def_.position_iterations);
  time_ = static_cast<double>(++steps_) * dt_;  // no round-off drift over long runs
  update_com_velocity();
  flex_ = weld_flex();
  if (contacts_.touching > 0) {  // Box2D's position solver may be pushing the team out
    adopt_box2d_pose();
    return;
  }
  // Box2D has just moved the bodies with these velocities: x += h v, in double.
  com_ += dt_ * com_velocity_;
  angle_ += dt_ * payload_angular_velocity();
  set_rotation();
  place_payload();
}

}  // namespace carry::sandbox
