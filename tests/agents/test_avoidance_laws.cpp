// The vortex and gap avoidance laws: forces and headings against hand-computed
// readings, the same choice by robots that hold the payload at different points,
// and properties over random readings (bounded, nothing when nothing is sensed,
// continuity where the law claims it). The gap law's compass and its options:
// test_gap_law_options.cpp.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "agents/gap_law.h"
#include "agents/repulsive_term.h"
#include "agents/transport_agent.h"
#include "agents/vortex_law.h"
#include "avoidance_test_readings.h"

using namespace carry::agents;
using namespace carry::agents::test;
using Catch::Matchers::WithinAbs;

TEST_CASE("agents: the vortex force of one sensed point, worked by hand", "[agents][vortex]") {
  AvoidanceGains g = gains("vortex");
  g.laws[g.law].set("tangential", 2.0);
  VortexLaw law(avoidance_law_params(g));
  const Grasp grasp;
  // A point 0.6 m away at 30 degrees left of the heading +x, one of 8 rays.
  const double a = M_PI / 6, rho = 0.6;
  const auto r = ring(8, {{a, rho}});
  const double m = 0.5 * (1 / rho - 1 / 1.2) / (rho * rho);  // FIRAS magnitude, eta (1/rho - 1/rho0)/rho^2
  const Eigen::Vector2d dir(std::cos(a), std::sin(a)), perp(-dir.y(), dir.x());
  // Side S = -1 at the start (pass to the right); the tangential part weighs cos 30 deg ahead.
  const Eigen::Vector2d expected = (-m * dir - 2.0 * m * std::cos(a) * perp) / 8.0;
  const AvoidanceCommand c = law.act(input(r, grasp));
  CHECK_THAT(c.force.x(), WithinAbs(expected.x(), 1e-15));
  CHECK_THAT(c.force.y(), WithinAbs(expected.y(), 1e-15));
  CHECK(c.force.y() < 0.0);  // an obstacle ahead-left pushes the robot to the right
  CHECK(c.mode == VortexLaw::Right);
  CHECK(c.target_velocity == Eigen::Vector2d(0.1, 0.0));
  // Right of the goal line by more than the band: every robot passes to the left.
  AvoidanceInput in = input(r, grasp);
  in.line_offset = -0.2;
  const AvoidanceCommand left = law.act(in);
  CHECK_THAT(left.force.y(), WithinAbs((-m * dir + 2.0 * m * std::cos(a) * perp).y() / 8.0, 1e-15));
  CHECK(left.mode == VortexLaw::Left);
  // A point beside the robot (90 degrees) adds no tangential part.
  const auto beside = ring(8, {{M_PI / 2, rho}});
  CHECK_THAT(law.act(input(beside, grasp)).force.x(), WithinAbs(0.0, 1e-15));
}

TEST_CASE("agents: the gap law's free length, worked by hand", "[agents][gap]") {
  // Front-left robot of a 2 x 1 payload (half extents 1, 0.5), clearance 0.1: box 1.1 x 0.6.
  const Grasp grasp = grasp_at({1.0, 0.5});
  // A point 2 m ahead of the robot: q = (3, 0.5) from the centre.
  const auto r = ring(24, {{0.0, 2.0}});
  CHECK_THAT(GapLaw::free_length(r, {1.0, 0.0}, grasp, 0.1), WithinAbs(3.0 - 1.1, 1e-12));
  // At 45 degrees the box passes beside it: along -h from q, y leaves [-0.6, 0.6]
  // (s > 1.556) before x enters it (s > 2.687).
  const Eigen::Vector2d diag(std::sqrt(0.5), std::sqrt(0.5));
  CHECK(std::isinf(GapLaw::free_length(r, diag, grasp, 0.1)));
  // At +20 degrees q - s h stays within y in [-0.6, 0.6] until s = 1.1 / sin 20 and
  // enters x <= 1.1 at s = 1.9 / cos 20, before: blocked there.
  const Eigen::Vector2d up(std::cos(M_PI / 9), std::sin(M_PI / 9));
  const double s_x = 1.9 / std::cos(M_PI / 9), s_y = (0.5 + 0.6) / std::sin(M_PI / 9);
  REQUIRE(s_x < s_y);
  CHECK_THAT(GapLaw::free_length(r, up, grasp, 0.1), WithinAbs(s_x, 1e-12));
  // At -20 degrees the point leaves y <= 0.6 at s = 0.1 / sin 20, long before x: free.
  CHECK(std::isinf(GapLaw::free_length(r, {std::cos(M_PI / 9), -std::sin(M_PI / 9)}, grasp, 0.1)));
  // A robot that does not know its grasp is its own 0.1 m square: the point is 1.9 m on.
  CHECK_THAT(GapLaw::free_length(r, {1.0, 0.0}, Grasp{}, 0.1), WithinAbs(1.9, 1e-12));
  // A point within the clearance, beside the payload's left side: moving on is allowed,
  // moving towards it is not.
  const auto beside = ring(24, {{M_PI / 2, 0.05}});  // q = (1, 0.55)
  CHECK(std::isinf(GapLaw::free_length(beside, {1.0, 0.0}, grasp, 0.1)));
  CHECK(GapLaw::free_length(beside, {0.0, 1.0}, grasp, 0.1) == 0.0);
  // Missed rays never block.
  auto missed = r;
  missed[0].hit = false;
  CHECK(std::isinf(GapLaw::free_length(missed, {1.0, 0.0}, grasp, 0.1)));
}

TEST_CASE("agents: robots holding the payload at different points steer the same way", "[agents][gap]") {
  // An obstacle straight ahead of the payload's centre, seen by the front-left and the
  // front-right robot: each must choose the same side (the tie rule: to the right on
  // the goal line) although it lies to the right of one and the left of the other.
  const Eigen::Vector2d centre(0.0, 0.0);
  const std::vector<Eigen::Vector2d> obstacle = {{3.0, 0.0}, {2.9, 0.15}, {2.9, -0.15}};
  const double offset = GENERATE(0.0, 0.15, -0.15);  // on the line, within the band
  for (const Eigen::Vector2d& robot : {Eigen::Vector2d(1.0, 0.5), Eigen::Vector2d(1.0, -0.5), Eigen::Vector2d(0.0, 0.5)}) {
    INFO("robot at " << robot.transpose() << ", line offset " << offset);
    GapLaw law(avoidance_law_params(gains("gap")));
    const Grasp grasp = grasp_at(robot - centre);
    const auto r = seen_from(robot, obstacle);
    AvoidanceCommand c;
    for (int k = 0; k <= 200; ++k) {  // 2 s of ticks: the heading turns at a bounded rate
      AvoidanceInput in = input(r, grasp, 0.01 * k);
      in.line_offset = offset;
      c = law.act(in);
    }
    CHECK(c.mode == GapLaw::Right);
    CHECK(c.target_velocity.y() < -0.02);
    CHECK_THAT(c.target_velocity.norm(), WithinAbs(0.1, 1e-12));
  }
}

TEST_CASE("agents: with nothing sensed the gap law tracks the way home", "[agents][gap]") {
  AvoidanceGains g = gains("gap");
  g.laws[g.law].set("return_gain", 0.05);
  GapLaw law(avoidance_law_params(g));
  const Grasp grasp = grasp_at({1.0, 0.5});
  const auto r = ring(24);
  AvoidanceInput in = input(r, grasp);
  CHECK(law.act(in).target_velocity == in.target_velocity);  // on the line: the task itself
  CHECK(law.act(in).mode == GapLaw::Free);
  // 0.4 m left of the line: home heads back at atan(0.05 * 0.4 / 0.1), reached at 20 deg/s.
  in.line_offset = 0.4;
  const double home = std::atan2(-0.05 * 0.4, 0.1);
  AvoidanceCommand c;
  for (int k = 1; k <= 300; ++k) {
    in.t = 0.01 * k;
    c = law.act(in);
  }
  CHECK_THAT(std::atan2(c.target_velocity.y(), c.target_velocity.x()), WithinAbs(home, 1e-12));
  CHECK_THAT(c.target_velocity.norm(), WithinAbs(0.1, 1e-12));
  // Past the last goal line (v_des d = 0) nothing is steered.
  in.target_velocity.setZero();
  CHECK(law.act(in).target_velocity.isZero());
}

TEST_CASE("agents: between scans the gap law keeps the choice of the last scan", "[agents][gap]") {
  GapLaw law(avoidance_law_params(gains("gap")));
  const Grasp grasp = grasp_at({1.0, 0.5});
  // A point 2 m ahead of the robot (1.9 m in front of the footprint, lookahead 3 m): it turns.
  const auto blocked = ring(24, {{0.0, 2.0}});
  const auto clear = ring(24);
  AvoidanceInput in = input(blocked, grasp, 0.0);
  const int turned = law.act(in).mode;
  REQUIRE(turned != GapLaw::Free);
  // The scanner holds its last scan: what the robot is handed between scans is not a new
  // decision, even if it differs (here it is empty), and the turn towards the choice goes on.
  in = input(clear, grasp, 0.01);
  in.new_scan = false;
  const AvoidanceCommand held = law.act(in);
  CHECK(held.mode == turned);
  CHECK(held.target_velocity.y() != 0.0);
  // The next scan, clear: free, and on its way back towards the task's heading.
  in = input(clear, grasp, 0.02);
  CHECK(law.act(in).mode == GapLaw::Free);
  // With every tick a scan (sensing.rate 0) the same clear readings free it at once.
  GapLaw every(avoidance_law_params(gains("gap")));
  CHECK(every.act(input(blocked, grasp, 0.0)).mode == turned);
  CHECK(every.act(input(clear, grasp, 0.01)).mode == GapLaw::Free);
}

TEST_CASE("agents: avoidance laws over random readings", "[agents][vortex][gap][property]") {
  std::mt19937_64 rng(GENERATE(1u, 2u, 3u, 4u, 5u));
  std::uniform_real_distribution<double> dist(0.0, 4.0), coin(0.0, 1.0), angle(-M_PI, M_PI);
  const Grasp grasp = grasp_at({1.0, -0.5});
  AvoidanceGains vg = gains("vortex");
  vg.laws[vg.law].set("max_force", 0.3);
  VortexLaw vortex(avoidance_law_params(vg));
  GapLaw gap(avoidance_law_params(gains("gap")));
  AvoidanceGains hg = gains("gap");
  hg.laws[hg.law].set("heading_hold", 0.2);
  GapLaw held(avoidance_law_params(hg));  // with a compass: a random turn each tick
  double heading = 0.0;
  int seen = 0;
  for (int k = 0; k < 400; ++k) {
    auto r = ring(36);
    for (auto& reading : r) {
      reading.hit = coin(rng) < 0.3;
      reading.distance = reading.hit ? dist(rng) : 4.0;
    }
    const AvoidanceInput in = input(r, grasp, 0.01 * k);
    const AvoidanceCommand v = vortex.act(in), g = gap.act(in);
    // Bounded: the vortex force by its cap; the gap law never asks for more than v_des
    // and turns its heading by at most 20 deg/s.
    CHECK(v.force.allFinite());
    CHECK(v.force.norm() <= 0.3 + 1e-12);
    CHECK(g.force.isZero());
    CHECK(g.target_velocity.norm() <= 0.1 + 1e-12);
    // With a compass: no force, and no more than v_des plus the hold's turn of its arm
    // (|omega| |r| = 0.2 |theta| |(1, -0.5)|).
    AvoidanceInput turned = in;
    turned.has_rotation = true;
    turned.rotation = 0.5 * angle(rng) / M_PI;
    const AvoidanceCommand h = held.act(turned);
    CHECK(h.force.isZero());
    CHECK(h.target_velocity.allFinite());
    CHECK(h.target_velocity.norm() <= 0.1 + 0.2 * std::abs(turned.rotation) * std::sqrt(1.25) + 1e-12);
    if (g.target_velocity.norm() > 0.0) {  // stopped (blocked), the heading turns unseen
      const double a = std::atan2(g.target_velocity.y(), g.target_velocity.x());
      CHECK(std::abs(a - heading) <= 20.0 * M_PI / 180.0 * 0.01 * (k - seen) + 1e-12);
      heading = a;
      seen = k;
    }
    // Nothing within reach: no vortex force at all, and the same from FIRAS.
    auto far = r;
    for (auto& reading : far) reading.hit = false;
    CHECK(vortex.act(input(far, grasp, 0.01 * k)).force.isZero());
    // Continuity in the distances: moving every point by 1 um moves the force by
    // no more than the FIRAS term's slope allows at the nearest point.
    auto moved = r;
    double nearest = 1e9;
    for (auto& reading : moved) {
      if (reading.hit) nearest = std::min(nearest, reading.distance);
      reading.distance += 1e-6;
    }
    VortexLaw a(avoidance_law_params(vg)), b(avoidance_law_params(vg));
    const Eigen::Vector2d fa = a.act(input(r, grasp)).force, fb = b.act(input(moved, grasp)).force;
    // Each ray adds (radial + tangential) <= (1 + tangential) m(rho) / rays, and
    // |m'(rho)| <= 3 eta / rho^4 within the influence: the sum over rays bounds the change.
    const double rho = std::max(nearest, 1e-3);
    const Params p = avoidance_law_params(vg);
    const double bound = (1.0 + p.number("tangential")) * 3.0 * p.number("gain") / std::pow(rho, 4) * 1e-6;
    CHECK((fa - fb).norm() <= bound * (1 + 1e-6) + 1e-15);
  }
}

TEST_CASE("agents: a steering law turns the Coulomb estimate with the heading", "[agents][gap]") {
  // The PI law keeps its estimates at theta0: only the turn moves them. An obstacle
  // ahead makes the gap law steer; a_if^ must point along the tracked heading.
  AgentConfig c;
  c.gains.law = "pi";
  c.gains.params.set("theta0", std::vector<double>{0.0, 0.2, 0.0, 0.0});
  c.avoidance = gains("gap");
  TransportAgent agent(c, grasp_at({1.0, 0.5}));
  Measurement m;
  m.velocity = {0.1, 0.0};
  m.dt = 0.01;
  m.ranges = seen_from({1.0, 0.5}, {{3.0, 0.0}, {2.9, 0.15}, {2.9, -0.15}});
  for (int k = 0; k < 200; ++k) {
    m.t = 0.01 * k;
    agent.act(m);
  }
  const Eigen::Vector2d tracked = agent.tracked_velocity();
  REQUIRE(tracked.y() < -0.02);
  const Eigen::Vector2d af = agent.estimates().segment<2>(1);
  CHECK_THAT(af.norm(), WithinAbs(0.2, 1e-12));
  CHECK_THAT(af.x() * tracked.y() - af.y() * tracked.x(), WithinAbs(0.0, 1e-12));  // parallel
  CHECK(af.dot(tracked) > 0.0);
  CHECK(std::string(agent.avoidance_mode_name()) == "right");
}

TEST_CASE("agents: new parameter values reach the laws without rebuilding them", "[agents][gap][registry]") {
  // Two robots in the same situation; one is given new values half-way, as a slider does.
  // The same values again change nothing at all (the gap law keeps its chosen side, filter
  // and timers); a new lookahead is the law's from the next tick on, its state kept.
  AgentConfig c;
  c.avoidance = gains("gap");
  const Grasp grasp = grasp_at({1.0, 0.5});
  TransportAgent a(c, grasp), b(c, grasp);
  Measurement m;
  m.velocity = {0.1, 0.0};
  m.dt = 0.01;
  m.ranges = seen_from({1.0, 0.5}, {{3.0, 0.0}, {2.9, 0.15}, {2.9, -0.15}});
  for (int k = 0; k < 400; ++k) {
    m.t = 0.01 * k;
    m.velocity.y() = k >= 200 ? 0.03 : 0.0;  // the team moves left: a rebuilt law would weigh it afresh
    if (k == 100) b.set_config(c);
    CHECK(a.act(m) == b.act(m));
  }
  const std::string side = b.avoidance_mode_name();
  REQUIRE(side == "left");  // it followed the team
  AgentConfig longer = c;
  longer.avoidance.laws["gap"].set("lookahead", 4.0);
  b.set_config(longer);
  m.t += 0.01;
  b.act(m);
  CHECK(b.avoidance_mode_name() == side);  // the side is kept
  CHECK(b.config().avoidance.laws.at("gap").number("lookahead") == 4.0);
}

TEST_CASE("agents: the new laws refuse parameters out of range", "[agents][gap][vortex]") {
  AvoidanceGains g = gains("gap");
  g.laws[g.law].set("max_turn_deg", 95.0);
  CHECK_THROWS_AS(make_avoidance_law(g), std::invalid_argument);
  g = gains("gap");
  g.laws[g.law].set("clearance", 0.0);
  CHECK_THROWS_AS(make_avoidance_law(g), std::invalid_argument);
  g = gains("gap");
  g.laws[g.law].set("heading_hold", -0.1);
  CHECK_THROWS_AS(make_avoidance_law(g), std::invalid_argument);
  g = gains("vortex");
  g.laws[g.law].set("tangential", -1.0);
  CHECK_THROWS_AS(make_avoidance_law(g), std::invalid_argument);
  g.laws[g.law].set("tangential", 1.0);
  g.laws[g.law].set("gain", std::nan(""));
  CHECK_THROWS_AS(make_avoidance_law(g), std::invalid_argument);
}
