#include "planning/footprint_checker.h"

#include <box2d/b2_collision.h>

#include <cmath>

namespace carry::planning {

namespace {

class Candidates : public b2QueryCallback {
 public:
  std::vector<b2Fixture*> found;
  bool ReportFixture(b2Fixture* f) override {
    found.push_back(f);
    return true;
  }
};

}  // namespace

FootprintChecker::FootprintChecker(const PlanningProblem& p) : world_(std::make_unique<b2World>(b2Vec2(0, 0))), fp_(p.footprint) {
  b2BodyDef def;
  b2Body* body = world_->CreateBody(&def);
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) obstacles::add_fixtures(body, p.obstacles[i], int(i));

  // Grown shapes: Box2D's overlap test includes each shape's radius, so a
  // polygon with radius c is the box rounded out by c.
  const float c = static_cast<float>(fp_.clearance);
  auto box = std::make_unique<b2PolygonShape>();
  box->SetAsBox(float(fp_.payload_size.x() / 2), float(fp_.payload_size.y() / 2));
  box->m_radius += c;
  shapes_.push_back(std::move(box));
  for (const auto& a : fp_.robots) {
    auto disc = std::make_unique<b2CircleShape>();
    disc->m_p.Set(float(a.x()), float(a.y()));
    disc->m_radius = float(fp_.robot_radius) + c;
    shapes_.push_back(std::move(disc));
    reach_ = std::max(reach_, a.norm() + fp_.robot_radius);
  }
  reach_ = std::max(reach_, 0.5 * fp_.payload_size.norm()) + fp_.clearance + 0.01;
}

bool FootprintChecker::valid(const Eigen::Vector2d& com) const {
  const double ca = std::cos(fp_.angle), sa = std::sin(fp_.angle);
  const Eigen::Vector2d offset(ca * fp_.com_local.x() - sa * fp_.com_local.y(), sa * fp_.com_local.x() + ca * fp_.com_local.y());
  const Eigen::Vector2d center = com - offset;
  b2Transform xf;
  xf.Set(b2Vec2(float(center.x()), float(center.y())), float(fp_.angle));
  b2AABB box;
  box.lowerBound.Set(float(center.x() - reach_), float(center.y() - reach_));
  box.upperBound.Set(float(center.x() + reach_), float(center.y() + reach_));
  Candidates q;
  world_->QueryAABB(&q, box);
  b2Transform identity;
  identity.SetIdentity();
  for (const b2Fixture* f : q.found)
    for (int c = 0; c < f->GetShape()->GetChildCount(); ++c)
      for (const auto& s : shapes_)
        if (b2TestOverlap(s.get(), 0, f->GetShape(), c, xf, identity)) return false;
  return true;
}

bool FootprintChecker::motion_valid(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step) const {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = 0; k <= n; ++k)
    if (!valid(a + (b - a) * (double(k) / n))) return false;
  return true;
}

}  // namespace carry::planning
