// The robots' own hardware beyond the paper's assumptions (issue 16): the velocity sensor's
// bias, noise, rounding, delay and scale error, and the actuator's cap and failures, by
// hand and in whole runs against the drift and the reduced model they imply.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "obstacles/random.h"
#include "realistic_runs.h"
#include "sandbox/simulation/robot_io.h"

using namespace carry::sandbox;
using namespace carry::test::realistic;

TEST_CASE("sandbox: the velocity sensor adds its bias and noise, rounds and delays as stated", "[sandbox][robustness]") {
  VelocitySensorDef def;
  def.delay = 3;
  def.quantization = 0.01;
  def.bias = {0.002, 0.0};
  VelocitySensor delayed(def, 7);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector2d r = delayed.read(Eigen::Vector2d(0.1 * k, -0.1 * k));
    const int from = std::max(0, k - 3);  // the first reading until 3 ticks have passed
    CHECK(r.x() == Approx(std::round((0.1 * from + 0.002) / 0.01) * 0.01));
    CHECK(r.y() == Approx(-0.1 * from));
  }
  VelocitySensorDef noisy;
  noisy.noise = 0.005;
  VelocitySensor n(noisy, 11);
  double sum = 0.0, sum2 = 0.0;
  const int samples = 20000;
  for (int k = 0; k < samples; ++k) {
    const double e = n.read(Eigen::Vector2d(0.1, 0.0)).x() - 0.1;
    sum += e, sum2 += e * e;
  }
  const double mean = sum / samples, sd = std::sqrt(sum2 / samples - mean * mean);
  CHECK(std::abs(mean) < 4 * 0.005 / std::sqrt(samples));
  CHECK(sd == Approx(0.005).epsilon(0.03));
}

TEST_CASE("sandbox: the velocity sensor's scale error is each robot's own, drawn once", "[sandbox][robustness]") {
  VelocitySensorDef def;
  def.scale_error = 0.02;
  VelocitySensor one(def, 5);
  CHECK_FALSE(one.ideal());
  for (int k = 0; k < 50; ++k) {  // the same factor at every tick
    const Eigen::Vector2d truth(0.01 * k, -0.005 * k);
    CHECK(one.read(truth) == one.scale() * truth);
  }
  // Over robots (seeds) the factor is N(1, 0.02^2).
  double sum = 0.0, sum2 = 0.0;
  const int robots = 4000;
  for (int seed = 0; seed < robots; ++seed) {
    const double s = VelocitySensor(def, static_cast<std::uint64_t>(seed)).scale() - 1.0;
    sum += s, sum2 += s * s;
  }
  const double mean = sum / robots, sd = std::sqrt(sum2 / robots - mean * mean);
  CHECK(std::abs(mean) < 4 * 0.02 / std::sqrt(robots));
  CHECK(sd == Approx(0.02).epsilon(0.05));
  // Drawn only when asked for: a sensor with noise alone reads the stream's normals as before.
  VelocitySensorDef noisy;
  noisy.noise = 0.005;
  VelocitySensor n(noisy, 11);
  CHECK(n.scale() == 1.0);
  carry::obstacles::Rng rng(11);
  for (int k = 0; k < 20; ++k) {
    const double ey = 0.005 * carry::obstacles::normal(rng);  // y drawn first (robot_io.cpp)
    const double ex = 0.005 * carry::obstacles::normal(rng);
    const Eigen::Vector2d r = n.read(Eigen::Vector2d(0.1, 0.0));
    CHECK(r.x() == 0.1 + ex);
    CHECK(r.y() == ey);
  }
}

TEST_CASE("sandbox: robots whose velocity sensors disagree in scale settle between their targets and push apart",
          "[sandbox][robustness]") {
  // Robot i regulates its own reading (1 + e_i) v to v_des. A team moving steadily cannot
  // have every robot's error of one sign (each integral would move its force the same way),
  // so its speed lies between v_des / (1 + max e) and v_des / (1 + min e); the robots'
  // integrals and estimates then move apart for good: the one that reads slowest pushes
  // hardest, the one that reads fastest least, ever more so.
  const Scenario sc = shipped("paper_n6", {"robots.velocity_sensor.scale_error=0.03"});
  const int n = static_cast<int>(sc.robots.attach.size());
  std::vector<double> e(n);
  for (int i = 0; i < n; ++i) {  // each robot's factor from its own stream (sensors/velocity.cpp)
    carry::obstacles::Rng rng(carry::obstacles::substream(sc.simulation.seed, 2000 + static_cast<std::uint64_t>(i)));
    e[i] = 0.03 * carry::obstacles::normal(rng);
  }
  const int slow = static_cast<int>(std::min_element(e.begin(), e.end()) - e.begin());
  const int fast = static_cast<int>(std::max_element(e.begin(), e.end()) - e.begin());
  const Eigen::Vector2d d(std::cos(sc.task.heading), std::sin(sc.task.heading));
  double spread_100 = 0.0, spread_end = 0.0;  // the slowest reader's push less the fastest's [N]
  const Trace tr = run(sc, 0.0, 0.0, [&](const Simulation& s) {
    spread_end = (s.world().robot_force(slow) - s.world().robot_force(fast)).dot(d);
    if (spread_100 == 0.0 && s.world().time() >= 100.0) spread_100 = spread_end;
  });
  const double v = tr.velocity.norm(), v_des = sc.task.v_des;
  INFO("speed " << v << " between " << v_des / (1 + e[fast]) << " and " << v_des / (1 + e[slow]));
  CHECK(v > v_des / (1.0 + e[fast]));
  CHECK(v < v_des / (1.0 + e[slow]));
  CHECK(std::abs(tr.velocity.dot(d) - v) < 1e-3 * v);  // along the heading, no sidewise slide to speak of
  INFO("push of the slowest reader less the fastest's: " << spread_100 << " N at 100 s, " << spread_end << " N at the end");
  CHECK(spread_100 > 0.0);
  CHECK(spread_end > 2.0 * spread_100);
  check_reduced_model(sc, tr, 0.01, 1e-4, 1e-5);  // the second integrator, with the factors drawn again
}

TEST_CASE("sandbox: the actuator caps the force's norm and fails to zero or to its constant", "[sandbox][robustness]") {
  Actuator a(0.5);
  CHECK(a.apply({0.3, 0.4}) == Eigen::Vector2d(0.3, 0.4));  // |u| = 0.5: not capped
  const Eigen::Vector2d capped = a.apply({3.0, 4.0});
  CHECK(capped.x() == Approx(0.3));
  CHECK(capped.y() == Approx(0.4));
  CHECK(a.saturated_ticks() == 1);
  a.fail(FailureMode::Constant, {0.1, -0.2});
  CHECK(a.apply({5, 5}) == Eigen::Vector2d(0.1, -0.2));
  Actuator b;
  b.fail(FailureMode::Stop, {1, 1});
  CHECK(b.apply({5, 5}).isZero());
}

TEST_CASE("sandbox: a velocity bias b drifts the team by -b t, as tracking v_des d - b says", "[sandbox][robustness]") {
  // Every robot regulates its reading x_i' + b to v_des d, so at steady state the team
  // moves at v_des d - b: across the line at -b.n, along it b.d slower (by hand).
  const Scenario sc = shipped("paper_n6", {"robots.velocity_sensor.bias=[0.001, 0.0005]"});
  Simulation sim(sc);
  double t1 = 0.0, y1 = 0.0, x1 = 0.0;
  carry::test::run_loop(sim, [&](const Simulation& s) {
    if (t1 == 0.0 && s.world().time() >= 100.0) t1 = s.world().time(), y1 = s.tracking().sigma.y(), x1 = s.tracking().sigma.x();
  });
  const Eigen::Vector2d b(0.001, 0.0005), d = sim.heading(), n(-d.y(), d.x());
  const double dt = sim.world().time() - t1;
  CHECK((sim.tracking().sigma.y() - y1) / dt == Approx(-b.dot(n)).epsilon(0.01));
  // Along the line the adaptation is still settling (the viscous estimate drifts slowly): 5 %.
  CHECK((sim.tracking().sigma.x() - x1) / dt == Approx(-b.dot(d)).epsilon(0.05));
}
