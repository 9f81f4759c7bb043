#pragma once
// Small conversions and builders between carry's double-precision Eigen types and
// Box2D's float ones, private to the simulation library.

#include <box2d/box2d.h>

#include <Eigen/Core>

#include "obstacles/obstacle_fixtures.h"

namespace carry::sandbox::detail {

inline b2Vec2 to_b2(const Eigen::Vector2d& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
inline Eigen::Vector2d from_b2(const b2Vec2& v) { return Eigen::Vector2d(v.x, v.y); }
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A fixture of the team (payload or robot): team fixtures share a negative group,
/// so payload and robots never collide with each other, only with obstacles. No density:
/// every team body's mass is set whole (set_mass), and a fixture with a density makes Box2D
/// recompute its body's mass over all its fixtures, which for a rigid team of N robots on
/// one body is N^2 work at the start (50 million fixtures' masses for 10,000 robots).
inline b2Fixture* add_team_fixture(b2Body* body, const b2Shape& shape) {
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = 0.0f;
  fd.friction = 0.3f;
  fd.filter.groupIndex = -1;
  fd.filter.categoryBits = obstacles::kTeamCategory;
  fd.filter.maskBits = obstacles::kObstacleCategory;
  return body->CreateFixture(&fd);
}

/// A dynamic body that never sleeps (a sleeping body would silently drop forces).
inline b2Body* add_dynamic_body(b2World& world, const b2Vec2& position, float angle) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = position;
  def.angle = angle;
  def.allowSleep = false;
  return world.CreateBody(&def);
}

/// Sets a body's mass [kg], centre (body frame) and inertia about its origin [kg m^2].
inline void set_mass(b2Body* body, double mass, const b2Vec2& center, double inertia) {
  b2MassData md;
  md.mass = static_cast<float>(mass);
  md.center = center;
  md.I = static_cast<float>(inertia);
  body->SetMassData(&md);
}

}  // namespace carry::sandbox::detail
