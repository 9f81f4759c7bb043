// Robots and floors beyond the paper's assumptions (issue 16): failures, force caps,
// friction patches, speed profiles and heterogeneous teams, each run against the reduced
// model (reduced_model.h, its own implementation of the same rules) where the rule is
// deterministic, and against the behaviour the issue asks for. The robots' velocity
// sensors and actuators are in test_robot_hardware.cpp.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "realistic_runs.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/simulation/floor_patches.h"

using namespace carry::sandbox;
using namespace carry::test::realistic;
using carry::test::ReducedModel;
using carry::test::source_path;

TEST_CASE("sandbox: two of paper_n6's robots stopped at 100 s and the team is back within 5 % by 300 s",
          "[sandbox][robustness]") {
  const Scenario sc = shipped("failures_n6");
  REQUIRE(sc.team.failures.size() == 1);
  CHECK(sc.team.failures[0].robots == std::vector<int>{1, 4});  // the file's robots 2 and 5
  const Trace tr = run(sc, 100.0, 130.0);
  CHECK(tr.summary.failed_robots == 2);
  CHECK(tr.min_speed < 0.095);  // the failure shows: the speed dips
  CHECK(tr.summary.final_speed_error_fraction < 0.05);
  REQUIRE(tr.summary.time_within_5pct.has_value());
  CHECK(*tr.summary.time_within_5pct > 100.0);
  CHECK(*tr.summary.time_within_5pct < 300.0);
  check_reduced_model(sc, tr, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: robots drawn by count fail the same way for a seed and differently across seeds",
          "[sandbox][robustness]") {
  const auto drawn = [](int seed) {
    return shipped("failures_n6", {"robots.failures.0.robots=null", "robots.failures.0.count=3",
                                   "simulation.seed=" + std::to_string(seed)})
        .team.failures[0]
        .robots;
  };
  CHECK(drawn(1) == drawn(1));
  CHECK(drawn(1).size() == 3);
  bool differ = false;
  for (int seed = 2; seed < 10; ++seed) differ = differ || drawn(seed) != drawn(1);
  CHECK(differ);
}

TEST_CASE("sandbox: a robot that pushes a constant force and heavier robots with their own gains agree with the reduced model",
          "[sandbox][robustness]") {
  const Scenario sc = shipped("failures_n6", {"robots.failures.0.mode=constant", "robots.failures.0.force=[0.05, -0.02]",
                                              "robots.overrides=[{robot: 1, mass: 0.2, controller: {k: 0.4}}, "
                                              "{robot: 3, mass: 0.1, controller: {gamma: 0.3}}]"});
  REQUIRE(sc.robots.masses.size() == 6);
  CHECK(sc.robots.masses[0] == 0.2);
  CHECK(agent_config(sc, 0).gains.params.number("k") == 0.4);
  CHECK(agent_config(sc, 1).gains.params.number("k") == 0.2);
  const Trace tr = run(sc);
  check_reduced_model(sc, tr, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: a detached robot leaves the payload where it is and the others carry on",
          "[sandbox][robustness]") {
  const Scenario sc = shipped("failures_n6", {"robots.failures.0.mode=detach"});
  Simulation sim(sc);
  const double mass = sim.world().total_mass();
  Eigen::Vector2d before = Eigen::Vector2d::Zero();
  bool seen = false;
  carry::test::run_loop(sim, [&](const Simulation& s) {
    if (!seen && s.world().time() >= 100.0 - 1e-9 && s.world().attached(1)) before = s.world().payload_position();
    if (!seen && !s.world().attached(1)) {
      seen = true;
      // One step of motion at 0.1 m/s moves the payload 0.2 mm; no jump beyond that.
      CHECK((s.world().payload_position() - before).norm() < 5e-4);
      CHECK(s.world().total_mass() == Approx(mass - 2 * 0.05).epsilon(1e-12));
    }
  });
  CHECK(seen);
  CHECK(sim.failed_robots() == 2);
  CHECK(std::abs(sim.world().com_velocity().norm() - 0.1) < 0.005);
}

TEST_CASE("sandbox: velocity noise of 5 mm/s on every robot leaves the speed within 5 % at 300 s",
          "[sandbox][robustness]") {
  const Trace tr = run(shipped("paper_n6", {"robots.velocity_sensor.noise=0.005"}));
  INFO("speed error " << tr.summary.final_speed_error_fraction);
  CHECK(tr.summary.final_speed_error_fraction < 0.05);
  CHECK_FALSE(tr.summary.stalled);
}

TEST_CASE("sandbox: a force cap below what the friction needs is a stall in the summary, not a divergence",
          "[sandbox][robustness]") {
  // mu_f m g = 0.1 x 1.3 kg x 9.81 = 1.28 N; six robots capped at 0.15 N give 0.9 N at most.
  const Trace capped = run(shipped("paper_n6", {"robots.max_force=0.15", "simulation.duration=60"}));
  CHECK(capped.summary.stalled);
  REQUIRE(capped.summary.stalled_since.has_value());
  CHECK(*capped.summary.stalled_since < 1.0);
  CHECK_FALSE(capped.summary.diverged);
  CHECK(capped.summary.saturated_fraction > 0.9);
  CHECK(capped.velocity.norm() < 1e-6);
  // Above it (0.3 N each, 1.8 N) the team moves and nothing stalls.
  const Trace enough = run(shipped("paper_n6", {"robots.max_force=0.3", "simulation.duration=60"}));
  CHECK_FALSE(enough.summary.stalled);
  CHECK(enough.summary.final_speed_error_fraction < 0.05);
}

TEST_CASE("sandbox: the stall and the failures reach summary.json through carry run", "[sandbox][robustness]") {
  const std::string out = carry::test::temp_dir("stall");
  const auto r = carry::test::run_carry("run " + source_path("assets/scenarios/paper_n6.yaml") + " --out " + out +
                                        " --set robots.max_force=0.15 --set simulation.duration=30");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const std::string json = carry::test::read_text(out + "/summary.json");
  CHECK(json.find("\"stalled\": true") != std::string::npos);
  CHECK(json.find("\"diverged\": false") != std::string::npos);
}

TEST_CASE("sandbox: crossing a patch of twice mu_f the speed dips, the estimates re-adapt and the speed is back within 40 s",
          "[sandbox][robustness]") {
  const Scenario sc = shipped("friction_patch");
  const Eigen::Vector2d d(std::cos(sc.task.heading), std::sin(sc.task.heading));
  // The payload's front (1 m ahead of its centre) meets the patch at 8 m along the line;
  // its back leaves the patch's start at 8 + 2 m; its front leaves at 14 m.
  double t_front_on = -1, t_on = -1, t_front_off = -1, min_speed = INFINITY, last_out = -1;
  double coulomb_on = 0.0;
  const double vd = sc.task.v_des;
  const Trace tr = run(sc, 0, 0, [&](const Simulation& s) {
    const double along = (s.world().com_position() - s.initial_com()).dot(d), t = s.world().time();
    const double speed = s.world().com_velocity().norm();
    if (t_front_on < 0 && along + 1.0 >= 8.0) t_front_on = t;
    if (t_on < 0 && along - 1.0 >= 8.0) t_on = t;
    if (t_front_off < 0 && along + 1.0 >= 14.0) t_front_off = t;
    if (t_front_on >= 0 && t_front_off < 0) {
      min_speed = std::min(min_speed, speed);
      if (std::abs(speed - vd) > 0.05 * vd) last_out = t;
    }
    if (t_on >= 0 && t_front_off < 0) {
      double sum = 0.0;
      for (const auto& a : s.agents()) sum += a.estimates().segment<2>(1).dot(d);
      coulomb_on = sum;  // at the last step fully on the patch
    }
  });
  REQUIRE(t_front_on > 0);
  REQUIRE(t_front_off > t_front_on);
  INFO("front on at " << t_front_on << " s, fully on at " << t_on << " s, back in the band from " << last_out
                      << " s, front off at " << t_front_off << " s, min speed " << min_speed);
  CHECK(min_speed < 0.9 * vd);
  CHECK(last_out - t_front_on < 40.0);
  // On the patch the friction is 0.2 m g; the team's Coulomb estimates follow it.
  const double on_patch = 0.2 * 1.3 * 9.81;
  CHECK(coulomb_on == Approx(on_patch).epsilon(0.05));
  // After it, the floor's 0.1 m g again.
  CHECK(tr.summary.estimates.coulomb_sum_along_heading == Approx(0.1 * 1.3 * 9.81).epsilon(0.05));
  CHECK(tr.summary.final_speed_error_fraction < 0.05);
  check_reduced_model(sc, tr, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: a payload half on a sticky patch turns towards it, as the patch's moment says",
          "[sandbox][robustness]") {
  const Scenario sc = shipped("half_patch");
  // By hand at the start: the patch holds the support points with y > 0 (the left half,
  // moving along +x). Payload 1 kg over 8 x 4 cells: 16 cells at y = 0.112 and 0.335 m
  // with mu 0.3; 16 below with 0.1. Robots at y = +-0.447 (three each side, 0.05 kg).
  SupportPoints pts(sc.floor, sc.payload, sc.robots.attach, std::vector<double>(6, 0.05));
  const PatchFriction f = pts.evaluate(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(),
                                       Eigen::Vector2d::Zero(), Eigen::Vector2d(0.1, 0), 0.0);
  int up = 0;
  for (const auto& a : sc.robots.attach) up += a.y() > 0 ? 1 : 0;
  const double mu_m_hi = 0.3 * (0.5 + up * 0.05), mu_m_lo = 0.1 * (0.5 + (6 - up) * 0.05);
  CHECK(f.coulomb_limit == Approx((mu_m_hi + mu_m_lo) * 9.81).epsilon(1e-12));
  CHECK(f.coulomb_arm.y() > 0.0);
  // Sliding along +x the Coulomb force is -limit x; its moment r_c x F = +r_c,y limit: CCW.
  const double moment = f.coulomb_arm.x() * 0.0 - f.coulomb_arm.y() * (-f.coulomb_limit);
  CHECK(moment > 0.0);
  const Trace tr = run(sc);
  CHECK(tr.rotation_deg > 1.0);  // counter-clockwise, towards the sticky side
  CHECK(tr.summary.final_speed_error_fraction < 0.05);
  check_reduced_model(sc, tr, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: a sinusoidal v_des(t) is tracked within 5 mm/s after 60 s and a ramp within 2 mm/s",
          "[sandbox][robustness]") {
  const std::string kind = GENERATE("sine", "ramp");
  INFO(kind);
  std::vector<std::string> sets;
  double bound = 0.005;
  if (kind == "ramp") {
    sets = {"task.speed_profile={kind: piecewise, points: [[0, 0.05], [100, 0.15], [200, 0.15], [250, 0.05]]}",
            "task.v_des=null"};
    bound = 0.002;
  }
  const Scenario sc = shipped("speed_profile", sets);
  double worst = 0.0, worst_sigma = 0.0;
  const Trace tr = run(sc, 0, 0, [&](const Simulation& s) {
    const double t = s.world().time();
    if (t < 60.0) return;
    worst = std::max(worst, std::abs(s.world().com_velocity().norm() - desired_speed(s.scenario(), t)));
    worst_sigma = std::max(worst_sigma, std::abs(s.tracking().sigma.x()));
  });
  INFO("worst speed error " << worst << " m/s, worst |sigma_x| " << worst_sigma << " m");
  CHECK(worst < bound);
  CHECK(worst_sigma < 0.5);  // the distance lag stays bounded
  check_reduced_model(sc, tr, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: a speed profile's distance is the integral of its speed", "[sandbox][robustness]") {
  carry::agents::SpeedProfile sine;
  sine.kind = carry::agents::SpeedProfile::Kind::Sine;
  sine.amplitude = 0.5;
  sine.period = 20.0;
  sine.phase = 0.3;
  carry::agents::SpeedProfile ramp;
  ramp.kind = carry::agents::SpeedProfile::Kind::Piecewise;
  ramp.points = {{10.0, 0.05}, {20.0, 0.15}, {40.0, 0.0}};
  CHECK(ramp.at(0.1, 0.0) == 0.05);   // held before the first point
  CHECK(ramp.at(0.1, 15.0) == Approx(0.1));
  CHECK(ramp.at(0.1, 99.0) == 0.0);   // held after the last
  CHECK(ramp.nominal(0.1) == 0.15);
  // By hand: 10 s at 0.05, a trapezoid 10 s from 0.05 to 0.15, a triangle 20 s from 0.15.
  CHECK(ramp.distance(0.1, 40.0) == Approx(0.5 + 1.0 + 1.5).epsilon(1e-12));
  for (const auto* p : {&sine, &ramp}) {
    double sum = 0.0;
    const double h = 1e-4;
    for (int k = 0; k < 500000; ++k) sum += h * p->at(0.1, (k + 0.5) * h);  // midpoints to 50 s
    CHECK(p->distance(0.1, 50.0) == Approx(sum).epsilon(1e-8));
  }
}

TEST_CASE("sandbox: a patch that covers everything with the floor's coefficients changes nothing",
          "[sandbox][robustness]") {
  // The support rule must reduce to eq. (1): limit mu_f m g at the centre of mass.
  const Scenario plain = shipped("paper_n3");
  const Scenario covered = shipped("paper_n3", {"floor.patches=[{type: box, center: [0, 0], size: [500, 500], mu_f: 0.1, mu_v: 0.3}]"});
  SupportPoints pts(covered.floor, covered.payload, covered.robots.attach,
                    std::vector<double>(covered.robots.attach.size(), covered.robots.mass));
  const Eigen::Vector2d c = system_com_local(covered);
  const PatchFriction f = pts.evaluate(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity(), c, {0.1, 0}, 0.2);
  CHECK(f.coulomb_limit == Approx(0.1 * system_mass(covered) * 9.81).epsilon(1e-12));
  CHECK(f.coulomb_arm.norm() < 1e-12);
  CHECK(f.viscous_force.isZero());
  const Trace a = run(plain), b = run(covered);
  CHECK(std::abs(a.rotation_deg - b.rotation_deg) < 1e-6);
  CHECK((a.velocity - b.velocity).norm() < 1e-9);
}

TEST_CASE("sandbox: a saved scenario keeps its sensors, caps, failures, overrides, patches, profile and description",
          "[sandbox][robustness][scenario]") {
  const Scenario a = shipped("friction_patch", {
      "robots.velocity_sensor={noise: 0.005, bias: [0.001, 0], quantization: 0.0005, delay: 2, scale_error: 0.03}",
      "robots.max_force=0.5",
      "robots.failures=[{robots: [2], time: 50, mode: constant, force: [0.1, 0]}, {count: 2, time: 80, mode: detach}]",
      "robots.overrides=[{robot: 4, mass: 0.08, max_force: 0.3, controller: {k: 0.3}, velocity_sensor: {noise: 0.01}}]",
      "task.speed_profile={kind: sine, amplitude: 0.25, period: 30, phase: 1}"});
  const std::string path = carry::test::temp_dir("saved_team") + "/saved.yaml";
  save_scenario(a, path);
  const Scenario b = load_scenario(path);
  INFO(carry::test::read_text(path));
  CHECK(b.description == a.description);
  CHECK_FALSE(b.description.empty());
  CHECK(b.team.velocity_sensor.noise == a.team.velocity_sensor.noise);
  CHECK(b.team.velocity_sensor.bias == a.team.velocity_sensor.bias);
  CHECK(b.team.velocity_sensor.quantization == a.team.velocity_sensor.quantization);
  CHECK(b.team.velocity_sensor.delay == a.team.velocity_sensor.delay);
  CHECK(b.team.velocity_sensor.scale_error == a.team.velocity_sensor.scale_error);
  CHECK(b.team.max_force == a.team.max_force);
  REQUIRE(b.team.failures.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(b.team.failures[k].robots == a.team.failures[k].robots);
    CHECK(b.team.failures[k].mode == a.team.failures[k].mode);
    CHECK(b.team.failures[k].time == a.team.failures[k].time);
    CHECK(b.team.failures[k].force == a.team.failures[k].force);
  }
  CHECK(b.robots.masses == a.robots.masses);
  for (int i = 0; i < 6; ++i) {
    const auto ha = robot_hardware(a.team, a.controller.gains, i), hb = robot_hardware(b.team, b.controller.gains, i);
    CHECK(hb.gains.params.number("k") == ha.gains.params.number("k"));
    CHECK(hb.max_force == ha.max_force);
    CHECK(hb.velocity_sensor.noise == ha.velocity_sensor.noise);
  }
  REQUIRE(b.floor.patches.size() == 1);
  CHECK(b.floor.patches[0].region.center == a.floor.patches[0].region.center);
  CHECK(b.floor.patches[0].region.angle == a.floor.patches[0].region.angle);
  CHECK(b.floor.patches[0].mu_f == a.floor.patches[0].mu_f);
  CHECK(b.floor.support_grid == a.floor.support_grid);
  CHECK(b.task.profile.kind == a.task.profile.kind);
  CHECK(b.task.profile.amplitude == a.task.profile.amplitude);
  CHECK(b.task.profile.period == a.task.profile.period);
  CHECK(b.task.profile.phase == a.task.profile.phase);
}
