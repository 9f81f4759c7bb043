// The control law eq. (3) and adaptation law eq. (21) step by step against
// hand-computed values, and the adaptation against a point mass integrated here.

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "agents/transport_agent.h"

using namespace carry::agents;
using Catch::Matchers::WithinAbs;

namespace {

AgentConfig config(Adaptation a, const Eigen::Vector4d& theta0 = Eigen::Vector4d::Zero()) {
  AgentConfig c;
  c.gains.law = adaptation_name(a);
  c.gains.params.set("k", 0.2);
  c.gains.params.set("k_i", 0.01);
  c.gains.params.set("gamma", Eigen::Vector4d::Constant(0.6));
  c.gains.params.set("lambda", 1.0);
  c.gains.params.set("theta0", theta0);
  c.task.v_des = 0.1;
  c.task.heading = Eigen::Vector2d::UnitX();
  return c;
}

Measurement meas(double vx, double vy, double dt, const Eigen::Vector2d& last = Eigen::Vector2d::Zero()) {
  Measurement m;
  m.velocity = {vx, vy};
  m.dt = dt;
  m.last_force = last;
  return m;
}

void check_vec(const Eigen::Vector2d& a, double x, double y) {
  CHECK_THAT(a.x(), WithinAbs(x, 1e-12));
  CHECK_THAT(a.y(), WithinAbs(y, 1e-12));
}

}  // namespace

TEST_CASE("agents: PI law eq. (3) by hand", "[agents][law]") {
  TransportAgent agent(config(Adaptation::None, {0.0, 0.3, -0.1, 0.2}));
  // Tick 1: s = (0.05 - 0.1, 0.02); integral 0.
  // u = -0.2 s + a_f + a_v x' = (0.01 + 0.3 + 0.01, -0.004 - 0.1 + 0.004).
  check_vec(agent.act(meas(0.05, 0.02, 0.0)), 0.32, -0.1);
  // Tick 2 after 0.1 s: s = (-0.02, 0); trapezoid integral = 0.05 (s1 + s2) = (-0.0035, 0.001).
  // u = (0.004 + 0.000035 + 0.3 + 0.016, -0.00001 - 0.1).
  check_vec(agent.act(meas(0.08, 0.0, 0.1)), 0.320035, -0.10001);
  check_vec(agent.error_integral(), -0.0035, 0.001);
  // PI never adapts.
  CHECK(agent.estimates() == Eigen::Vector4d(0.0, 0.3, -0.1, 0.2));
}

TEST_CASE("agents: TEB law eq. (21) by hand", "[agents][law]") {
  TransportAgent agent(config(Adaptation::TrackingError));
  // Tick 1: s = (-0.05, 0.02), Y^T s = [0, -0.05, 0.02, x'.s = -0.0021];
  // rate = -0.6 Y^T s = [0, 0.03, -0.012, 0.00126]; u = -0.2 s.
  check_vec(agent.act(meas(0.05, 0.02, 0.0)), 0.01, -0.004);
  CHECK(agent.estimates() == Eigen::Vector4d::Zero());
  // Tick 2 after 0.1 s: Theta = 0.1 rate = [0, 0.003, -0.0012, 0.000126].
  const Eigen::Vector2d u = agent.act(meas(0.08, 0.0, 0.1));
  CHECK_THAT(agent.estimates()(0), WithinAbs(0.0, 1e-15));
  CHECK_THAT(agent.estimates()(1), WithinAbs(0.003, 1e-15));
  CHECK_THAT(agent.estimates()(2), WithinAbs(-0.0012, 1e-15));
  CHECK_THAT(agent.estimates()(3), WithinAbs(0.000126, 1e-15));
  // u = -0.2 (-0.02, 0) - 0.01 (-0.0035, 0.001) + (0.003, -0.0012) + 0.000126 (0.08, 0).
  check_vec(u, 0.004 + 0.000035 + 0.003 + 0.00001008, -0.00001 - 0.0012);
}

TEST_CASE("agents: PEB law eq. (20)-(21) by hand", "[agents][law]") {
  const Eigen::Vector4d theta0(0.5, 0.1, 0.0, 0.2);
  TransportAgent agent(config(Adaptation::PredictionError, theta0));
  agent.act(meas(0.05, 0.02, 0.0));
  // At the first sample every filtered signal is 0, so e = 0 and nothing moves.
  CHECK(agent.prediction_error() == 0.0);
  const Eigen::Vector2d u1 = agent.act(meas(0.08, 0.0, 0.1, {0.01, -0.004}));
  CHECK(agent.estimates() == theta0);

  // By hand, lambda = 1, h = 0.1, first-order hold: y = a y0 + (c - d) x0 + d x1 with
  // a = e^{-0.1}, c = 1 - a, d = 1 - c / 0.1.
  const double a = std::exp(-0.1), c = 1.0 - a, d = 1.0 - c / 0.1;
  const double q0 = 0.5 * (0.05 * 0.05 + 0.02 * 0.02), q1 = 0.5 * 0.08 * 0.08;
  const double Fq = (c - d) * q0 + d * q1;
  const double w1 = q1 - Fq - a * q0;
  const double w2 = (c - d) * 0.05 + d * 0.08;
  const double w3 = (c - d) * 0.02;
  const double w4 = (c - d) * 2 * q0 + d * 2 * q1;
  const double zeta = d * (0.01 * 0.08);  // the first power sample is 0 (no force yet)
  const double e = w1 * 0.5 + w2 * 0.1 + w3 * 0.0 + w4 * 0.2 - zeta;
  CHECK_THAT(agent.prediction_error(), WithinAbs(e, 1e-15));
  // Tick 3 integrates the rate of tick 2: Theta += h (-0.6 w^T e).
  agent.act(meas(0.09, 0.0, 0.1, u1));
  const Eigen::Vector4d expected = theta0 - 0.1 * 0.6 * e * Eigen::Vector4d(w1, w2, w3, w4);
  for (int j = 0; j < 4; ++j) CHECK_THAT(agent.estimates()(j), WithinAbs(expected(j), 1e-15));
}

TEST_CASE("agents: composite rate is the sum of the TEB and PEB rates", "[agents][law]") {
  const Eigen::Vector4d theta0(0.5, 0.1, 0.0, 0.2);
  TransportAgent comp(config(Adaptation::Composite, theta0));
  TransportAgent teb(config(Adaptation::TrackingError, theta0));
  TransportAgent peb(config(Adaptation::PredictionError, theta0));
  // Tick 1 at the target velocity: s = 0 and e = 0, so all three keep theta0 and
  // see identical states at tick 2.
  const std::vector<Measurement> ms = {meas(0.1, 0.0, 0.0), meas(0.08, 0.01, 0.1, {0.01, -0.004})};
  for (const auto& m : ms) {
    comp.act(m);
    teb.act(m);
    peb.act(m);
  }
  const Eigen::Vector4d sum = teb.estimate_rate() + peb.estimate_rate();
  CHECK(teb.estimate_rate().norm() > 0.0);
  CHECK(peb.estimate_rate().norm() > 0.0);
  for (int j = 0; j < 4; ++j) CHECK_THAT(comp.estimate_rate()(j), WithinAbs(sum(j), 1e-15));
}

TEST_CASE("agents: every law gives zero force at the target with zero estimates", "[agents][law]") {
  const Adaptation a = GENERATE(Adaptation::None, Adaptation::TrackingError,
                                Adaptation::PredictionError, Adaptation::Composite);
  AgentConfig c = config(a);
  c.task.heading = Eigen::Vector2d(std::cos(0.7), std::sin(0.7));
  TransportAgent agent(c);
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector2d v = c.task.v_des * c.task.heading;
    const Eigen::Vector2d u = agent.act(meas(v.x(), v.y(), 0.01));
    CHECK(u.norm() < 1e-15);
  }
}

TEST_CASE("agents: bad configuration and measurements are rejected", "[agents][law]") {
  AgentConfig c = config(Adaptation::Composite);
  c.gains.params.set("k", 0.0);
  CHECK_THROWS_AS(TransportAgent(c), std::invalid_argument);
  c = config(Adaptation::Composite);
  c.gains.params.set("gamma", std::vector<double>{0.6, 0.6, -1.0, 0.6});
  CHECK_THROWS_AS(TransportAgent(c), std::invalid_argument);
  c = config(Adaptation::Composite);
  c.task.heading = {1.0, 1.0};
  CHECK_THROWS_AS(TransportAgent(c), std::invalid_argument);
  TransportAgent agent(config(Adaptation::Composite));
  agent.act(meas(0.0, 0.0, 0.0));
  CHECK_THROWS_AS(agent.act(meas(NAN, 0.0, 0.01)), std::invalid_argument);
  CHECK_THROWS_AS(agent.act(meas(0.0, 0.0, 0.0)), std::invalid_argument);
}

namespace {

// One robot alone pushing a point mass m on a floor with Coulomb resistance Fc
// (with stiction) and viscous c, integrated here with semi-implicit Euler: a
// model independent of Box2D and of sandbox/.
struct PointMass {
  double m = 1.0, Fc = 0.5, c = 0.3;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  void step(const Eigen::Vector2d& u, double h) {
    if (v.norm() < 1e-12 && u.norm() <= Fc) {
      v.setZero();
      return;
    }
    const Eigen::Vector2d dir = v.norm() < 1e-12 ? u.normalized() : v.normalized();
    const Eigen::Vector2d v_new = v + h * (u - Fc * dir - c * v) / m;
    v = (v.norm() > 1e-12 && v_new.dot(v) < 0) ? Eigen::Vector2d::Zero() : v_new;
  }
};

// The point mass's task: heading 30 deg, k_i = 0 so that the steady force is carried by the
// estimates alone.
AgentConfig point_mass_config(Adaptation a) {
  AgentConfig c = config(a);
  c.gains.params.set("k_i", 0.0);
  c.task.heading = Eigen::Vector2d(std::cos(M_PI / 6), std::sin(M_PI / 6));
  return c;
}

// The agent drives `body` from rest, ticks 0..last of h = 1 ms; on_tick(k) after each.
template <class OnTick>
void drive(TransportAgent& agent, PointMass& body, int last, OnTick on_tick) {
  const double h = 1e-3;
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (int k = 0; k <= last; ++k) {
    Measurement m;
    m.velocity = body.v;
    m.last_force = u;
    m.dt = h;
    u = agent.act(m);
    body.step(u, h);
    on_tick(k);
  }
}

}  // namespace

TEST_CASE("agents: adaptation drives the Coulomb estimate to the true resistance", "[agents][adaptation]") {
  const Adaptation a = GENERATE(Adaptation::TrackingError, Adaptation::Composite);
  const AgentConfig c = point_mass_config(a);
  TransportAgent agent(c);
  PointMass body;
  double last_along = -1.0;
  drive(agent, body, 300000, [&](int k) {  // 300 s
    const double along = agent.estimates().segment<2>(1).dot(c.task.heading);
    if (k > 0 && k < 1000) {  // the first second
      // Stuck (k v_des = 0.02 N < Fc): too slow, so the estimate grows along d, never across.
      REQUIRE(body.v.norm() == 0.0);
      REQUIRE(along > last_along);
      const Eigen::Vector2d across(-c.task.heading.y(), c.task.heading.x());
      REQUIRE(std::abs(agent.estimates().segment<2>(1).dot(across)) < 1e-12);
    }
    last_along = along;
  });
  // Converged: moving at v_des, and u = Fc d + c v_des d is split between a_f^ and a_v^ x'.
  CHECK((body.v - c.task.v_des * c.task.heading).norm() < 1e-4);
  const Eigen::Vector2d af = agent.estimates().segment<2>(1);
  const double av = agent.estimates()(3);
  CHECK_THAT((af + av * body.v).dot(c.task.heading), WithinAbs(body.Fc + body.c * c.task.v_des, 1e-3));
  // At constant speed the regressor cannot tell Coulomb from viscous resistance
  // (c v_des = 0.03 N here), so a_f^ lands near, not on, Fc: 90 % of the way from 0.
  CHECK_THAT(af.dot(c.task.heading), WithinAbs(body.Fc, 0.1 * body.Fc));
}

// controller.coulomb_bound: the projection of the Coulomb estimate onto a disc after each step
// of eq. (21). A body the robot cannot move (Fc = 0.5 N > k v_des) makes the estimate grow
// along the heading without end (the test above); with a bound of 0.3 N it stops on the disc's
// edge, still along the heading, and the robot's push k v_des + 0.3 N stays short of Fc, so the
// body never moves (by hand). With a bound beyond every estimate reached the run is the same
// to the last bit.
TEST_CASE("agents: the Coulomb bound keeps the estimate on its disc", "[agents][adaptation]") {
  struct Run {
    Eigen::Vector4d estimates;
    Eigen::Vector2d v;
    double largest = 0.0;  // |a_f^| over the run
  };
  const Eigen::Vector2d d = point_mass_config(Adaptation::Composite).task.heading;
  const auto run = [](double bound) {
    AgentConfig c = point_mass_config(Adaptation::Composite);
    c.gains.params.set("coulomb_bound", bound);
    TransportAgent agent(c);
    PointMass body;
    Run r;
    drive(agent, body, 60000, [&](int) { r.largest = std::max(r.largest, agent.estimates().segment<2>(1).norm()); });
    r.estimates = agent.estimates();
    r.v = body.v;
    return r;
  };
  const Run bounded = run(0.3);  // 60 s
  CHECK(bounded.v.norm() == 0.0);  // stuck: 0.2 x 0.1 + 0.3 N < 0.5 N
  CHECK(bounded.largest <= 0.3 + 1e-15);
  CHECK_THAT(bounded.estimates.segment<2>(1).dot(d), WithinAbs(0.3, 1e-12));  // on the edge, along the heading
  const Run free = run(0.0);
  CHECK(free.largest > 0.5);  // without the bound it grows past Fc and the body moves
  CHECK(free.v.norm() > 0.0);
  const Run wide = run(10.0);
  CHECK(wide.largest < 10.0);
  CHECK(wide.estimates == free.estimates);
  CHECK(wide.v == free.v);
}
