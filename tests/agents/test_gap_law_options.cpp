// The gap law with a compass (its heading hold, the footprint where the payload turned,
// the goal line's offset, the other way round when blocked) and its options follow, lead,
// slide and agree, each against readings worked by hand.

#include <catch2/catch.hpp>
#include <cmath>

#include "agents/gap_law.h"
#include "agents/transport_agent.h"
#include "avoidance_test_readings.h"

using namespace carry::agents;
using namespace carry::agents::test;
using Catch::Matchers::WithinAbs;

TEST_CASE("agents: the gap law's heading hold, worked by hand", "[agents][gap][heading]") {
  // Nothing sensed, on the line, the payload turned 0.1 rad: the robot whose grasp arm was
  // (1, 0.5) m at the start adds its point's velocity of the turn omega = -0.2 * 0.1 rad/s
  // about the payload's centre, its arm now R(0.1) (1, 0.5) = (0.945087, 0.597335) m:
  // omega (-0.597335, 0.945087) = (0.0119467, -0.0189017) m/s.
  AvoidanceGains g = gains("gap");
  g.laws[g.law].set("heading_hold", 0.2);
  GapLaw law(avoidance_law_params(g));
  const Grasp grasp = grasp_at({1.0, 0.5});
  const auto r = ring(24);
  AvoidanceInput in = input(r, grasp);
  in.rotation = 0.1;
  in.has_rotation = true;
  const AvoidanceCommand c = law.act(in);
  CHECK(c.mode == GapLaw::Free);
  CHECK_THAT(c.target_velocity.x(), WithinAbs(0.1 + 0.0119467, 1e-7));
  CHECK_THAT(c.target_velocity.y(), WithinAbs(-0.0189017, 1e-7));
  // Without a compass reading (or with heading_hold 0) the fixed-angle law, untouched.
  in.has_rotation = false;
  CHECK(GapLaw(avoidance_law_params(g)).act(in).target_velocity == in.target_velocity);
}

TEST_CASE("agents: robots holding the heading ask for one rigid motion of the payload", "[agents][gap][heading]") {
  // Every robot reads the same rotation: the velocities they ask for differ as the points
  // of one rigid body turning at omega do, v_i - v_j = omega z x (r_i - r_j), so the
  // hold turns the team without robots pulling against each other.
  AvoidanceGains g = gains("gap");
  g.laws[g.law].set("heading_hold", 0.3);
  const double theta = -0.7, omega = -0.3 * theta;
  const Eigen::Vector2d arms[] = {{1.0, 0.5}, {-1.0, 0.5}, {0.2, -0.5}, {-0.6, -0.5}};
  std::vector<Eigen::Vector2d> v, now;
  for (const auto& arm : arms) {
    GapLaw law(avoidance_law_params(g));
    const Grasp grasp = grasp_at(arm);
    const auto r = ring(24);
    AvoidanceInput in = input(r, grasp);
    in.rotation = theta;
    in.has_rotation = true;
    v.push_back(law.act(in).target_velocity);
    now.push_back({std::cos(theta) * arm.x() - std::sin(theta) * arm.y(), std::sin(theta) * arm.x() + std::cos(theta) * arm.y()});
  }
  for (std::size_t i = 1; i < v.size(); ++i) {
    const Eigen::Vector2d d = now[i] - now[0];
    const Eigen::Vector2d expected = omega * Eigen::Vector2d(-d.y(), d.x());
    CHECK((v[i] - v[0] - expected).norm() < 1e-12);
  }
}

TEST_CASE("agents: with a compass the gap law places the footprint where the payload turned", "[agents][gap][heading]") {
  // A 2 x 1 m footprint (0.15 m clearance) held at its centre; a point 2 m ahead and
  // 0.8 m to the left. At the starting angle the footprint (half width 0.65 m) passes it;
  // turned by 90 degrees (half width 1.15 m) it would hit it 2 - 0.65 = 1.35 m ahead.
  AvoidanceGains g = gains("gap");
  g.laws[g.law].set("heading_hold", 0.2);
  const Grasp grasp = grasp_at({0.0, 0.0});
  const auto r = seen_from({0.0, 0.0}, {{2.0, 0.8}});
  CHECK(GapLaw::free_length(r, {1.0, 0.0}, grasp, 0.15) == std::numeric_limits<double>::infinity());
  Grasp turned = grasp;
  turned.angle = M_PI / 2;
  CHECK_THAT(GapLaw::free_length(r, {1.0, 0.0}, turned, 0.15), WithinAbs(1.35, 1e-9));
  // Through act(): not free at 90 degrees (3 m of lookahead), free at the start.
  AvoidanceInput in = input(r, grasp);
  in.has_rotation = true;
  CHECK(GapLaw(avoidance_law_params(g)).act(in).mode == GapLaw::Free);
  in.rotation = M_PI / 2;
  CHECK(GapLaw(avoidance_law_params(g)).act(in).mode != GapLaw::Free);
}

TEST_CASE("agents: with a compass the goal-line offset is the payload centre's", "[agents][gap][heading]") {
  // The payload turns about its centre at 0.1 rad/s for 5 s, nothing sensed. Robot 1's own
  // odometry moves 0.42 m to the left of the line (its arm (1, 0.5) turned by 0.5 rad), but
  // the centre has not moved: its offset is 0 and the way home is the task's heading. The
  // tracked velocity is then v_des d plus the hold's turn (worked as above) and nothing else.
  AgentConfig c;
  c.task.heading = {1.0, 0.0};
  c.avoidance = gains("gap");
  c.avoidance.laws[c.avoidance.law].set("heading_hold", 0.2);
  c.avoidance.laws[c.avoidance.law].set("return_gain", 0.5);  // a large pull home: an offset would show at once
  const Eigen::Vector2d arm(1.0, 0.5);
  TransportAgent agent(c, grasp_at(arm));
  const double w = 0.1, dt = 0.01;
  for (int k = 0; k <= 500; ++k) {
    const double theta = w * dt * k;
    const Eigen::Vector2d r(std::cos(theta) * arm.x() - std::sin(theta) * arm.y(),
                            std::sin(theta) * arm.x() + std::cos(theta) * arm.y());
    Measurement m;
    m.t = dt * k;
    m.dt = dt;
    m.velocity = w * Eigen::Vector2d(-r.y(), r.x());
    m.heading = 0.3 + theta;  // the compass's zero is not the payload's
    m.has_heading = true;
    m.ranges = ring(24);
    agent.act(m);
    if (k == 500) {
      CHECK(agent.odometry().y() > 0.4);  // the robot itself went left
      const Eigen::Vector2d hold = -0.2 * theta * Eigen::Vector2d(-r.y(), r.x());
      // (1e-6: the odometry's trapezoid rule; the uncorrected offset would turn it by 64 deg)
      CHECK((agent.tracked_velocity() - Eigen::Vector2d(0.1, 0.0) - hold).norm() < 1e-6);
    }
  }
}

TEST_CASE("agents: with a compass a gap-law robot blocked on its side goes round the other way", "[agents][gap][heading]") {
  // Tick 1: one point 2 m straight ahead; the turns either way are equal, on the line the
  // rule says right. Tick 2: a wall 0.9 m to the right (y = -0.9 from x = -1 to 3) and a
  // face across the way ahead (x = 2, y from -0.9 to 0.3): every heading to the right meets
  // the wall within 3 m, while 80 degrees left passes. The fixed-angle law keeps its side
  // and is blocked; with heading_hold the robot takes the open side.
  std::vector<Eigen::Vector2d> wall;
  for (int k = 0; k <= 16; ++k) wall.emplace_back(-1.0 + 0.25 * k, -0.9);
  for (int k = 0; k <= 6; ++k) wall.emplace_back(2.0, -0.9 + 0.2 * k);
  const Grasp grasp = grasp_at({0.0, 0.0});
  const auto ahead = seen_from({0.0, 0.0}, {{2.0, 0.0}}), boxed = seen_from({0.0, 0.0}, wall);
  for (const double hold : {0.0, 0.2}) {
    AvoidanceGains g = gains("gap");
    g.laws[g.law].set("heading_hold", hold);
    GapLaw law(avoidance_law_params(g));
    AvoidanceInput in = input(ahead, grasp, 0.0);
    in.has_rotation = true;
    CHECK(law.act(in).mode == GapLaw::Right);
    in = input(boxed, grasp, 0.01);
    in.has_rotation = true;
    CHECK(law.act(in).mode == (hold > 0.0 ? GapLaw::Left : GapLaw::Blocked));
  }
}

TEST_CASE("agents: with follow a free gap-law robot bends its way home towards its own velocity", "[agents][gap]") {
  const Grasp grasp = grasp_at({1.0, 0.5});
  const auto r = ring(24);
  const auto heading_after = [&](double follow, double speed) {
    AvoidanceGains g = gains("gap");
    g.laws[g.law].set("follow", follow);
    GapLaw law(avoidance_law_params(g));
    AvoidanceInput in = input(r, grasp);
    in.velocity = speed * Eigen::Vector2d(std::cos(0.2), std::sin(0.2));  // the team heads 0.2 rad left
    AvoidanceCommand c;
    for (int k = 0; k <= 1000; ++k) {  // 10 s: the 1 s low-pass of the own velocity has settled
      in.t = 0.01 * k;
      c = law.act(in);
    }
    REQUIRE(c.mode == GapLaw::Free);
    return std::atan2(c.target_velocity.y(), c.target_velocity.x());
  };
  // On the goal line the way home is 0; bent by half of 0.2 rad.
  CHECK_THAT(heading_after(0.5, 0.1), WithinAbs(0.1, 1e-4));
  CHECK_THAT(heading_after(0.0, 0.1), WithinAbs(0.0, 1e-12));
  // Under 0.3 v_des the own velocity's heading means little: not followed.
  CHECK_THAT(heading_after(0.5, 0.02), WithinAbs(0.0, 1e-12));
}

TEST_CASE("agents: with lead a turning gap-law robot turns further while the team lags", "[agents][gap]") {
  const Grasp grasp = grasp_at({1.0, 0.5});
  const auto blocked = ring(24, {{0.0, 2.0}});  // a point ahead: the robot turns
  const auto heading_after = [&](double lead) {
    AvoidanceGains g = gains("gap");
    g.laws[g.law].set("lead", lead);
    GapLaw law(avoidance_law_params(g));
    AvoidanceInput in = input(blocked, grasp);  // own velocity straight ahead: the team does not turn
    AvoidanceCommand c;
    for (int k = 0; k <= 2000; ++k) {
      in.t = 0.01 * k;
      c = law.act(in);
    }
    REQUIRE(c.mode != GapLaw::Free);
    return std::atan2(c.target_velocity.y(), c.target_velocity.x());
  };
  const double alone = heading_after(0.0), led = heading_after(0.5);
  REQUIRE(alone != 0.0);
  // By hand: the team's heading stays 0, so the shortfall is the choice itself and the added
  // turn grows at lead x choice: after 20 s, choice (1 + 0.5 x 20), within max_turn_deg (80).
  CHECK_THAT(led, WithinAbs(alone * (1.0 + 0.5 * 20.0), 1e-9));
  CHECK(std::abs(led) <= 80.0 * M_PI / 180.0);
}

TEST_CASE("agents: with slide a gap-law robot inside its clearance of a wall slides back along it", "[agents][gap]") {
  // The front robot of a 2 m x 1 m box, at the middle of its front face (1, 0); a wall across
  // the way 0.1 m from that face (x = 1.1, points every 0.25 m from y = -2.75 to 2.75): inside
  // the 0.15 m clearance, so every heading within max_turn advances into it (free length 0) and
  // the law stops. With slide it takes the freest heading on its side (on the line: the right)
  // from -90 degrees round to -135: by hand, at -110 and -115 degrees the grown box's side
  // reaches the wall point at y = -0.75 (0.1 m beyond it) before its front has backed out of
  // the clearance (0.05 m), at -120 degrees it has (the point would need y >= -0.7366): the
  // slide goes at -120 degrees, at half of v_des.
  std::vector<Eigen::Vector2d> wall;
  for (int k = 0; k <= 22; ++k) wall.emplace_back(1.1, -2.75 + 0.25 * k);
  const Grasp grasp = grasp_at({1.0, 0.0});
  const auto scan = seen_from({1.0, 0.0}, wall);
  for (const double slide : {0.0, 0.5}) {
    AvoidanceGains g = gains("gap");
    g.laws[g.law].set("slide", slide);
    GapLaw law(avoidance_law_params(g));
    AvoidanceCommand c;
    for (int k = 0; k <= 1000; ++k) c = law.act(input(scan, grasp, 0.01 * k));  // the 20 deg/s turn has settled
    INFO("slide " << slide << ": target " << c.target_velocity.transpose());
    CHECK(c.mode == GapLaw::Blocked);
    if (slide == 0.0) {
      CHECK(c.target_velocity.norm() < 1e-12);
    } else {
      CHECK_THAT(c.target_velocity.norm(), WithinAbs(0.05, 1e-12));
      CHECK_THAT(std::atan2(c.target_velocity.y(), c.target_velocity.x()), WithinAbs(-120.0 * M_PI / 180.0, 1e-9));
    }
  }
}

TEST_CASE("agents: with agree a gap-law robot whose team stands takes the goal line's side", "[agents][gap]") {
  // The front robot of a 2 m x 1 m box at the middle of its front face; a wall across the way
  // 2 m ahead reaching 6 m to the right of the line and 0.25 m to the left: the shorter way
  // round is the left (free for a 4 m lookahead from 30 degrees left, from 65 right: more
  // than the 30 degrees by which a turn counts as clearly shorter). On the goal line (offset
  // 0) the fixed rule's side is the right. While the robot's own velocity says the team
  // moves it keeps the left; standing still for `agree` seconds (zero velocity from the
  // start: the low-pass settles within a second) it takes the right, as every teammate
  // computing the same offset does.
  std::vector<Eigen::Vector2d> wall;
  for (int k = 0; k <= 20; ++k) wall.emplace_back(3.0, -6.0 + 0.3125 * k);  // 21 of the 24 rays
  const Grasp grasp = grasp_at({1.0, 0.0});
  const auto scan = seen_from({1.0, 0.0}, wall);
  const auto side_after = [&](double agree, const Eigen::Vector2d& velocity, double seconds) {
    AvoidanceGains g = gains("gap");
    g.laws[g.law].set("agree", agree);
    g.laws[g.law].set("lookahead", 4.0);
    GapLaw law(avoidance_law_params(g));
    AvoidanceCommand c;
    for (int k = 0; k <= static_cast<int>(std::lround(seconds / 0.01)); ++k) {
      AvoidanceInput in = input(scan, grasp, 0.01 * k);
      in.velocity = velocity;
      c = law.act(in);
    }
    INFO("agree " << agree << ", velocity " << velocity.transpose() << ": mode " << c.mode << ", target "
                  << c.target_velocity.transpose());
    return c.mode;
  };
  const Eigen::Vector2d still(0.0, 0.0), moving(0.1, 0.0);
  CHECK(side_after(0.0, still, 5.0) == GapLaw::Left);     // off: its own choice
  CHECK(side_after(1.5, moving, 5.0) == GapLaw::Left);    // the team moves: its own choice
  CHECK(side_after(1.5, still, 1.0) == GapLaw::Left);     // not yet 1.5 s
  CHECK(side_after(1.5, still, 5.0) == GapLaw::Right);    // the common side
}
