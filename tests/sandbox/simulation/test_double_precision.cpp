// The Box2D world against the reduced model (reduced_model.h), a second integrator of
// eqs. (1)-(3), (17)-(22) in double written apart from World: the paper's runs, long
// runs, a run far from the origin, and convergence in the step. Box2D keeps positions
// and velocities in float; World keeps the pose in double (world.h), so what is left
// between the two is the rounding of Box2D's float velocities.
//
// The long cases are hidden ([.long]); run them with
//   build/tests/carry_tests_sandbox "[long]"

#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/reduced_model.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::ReducedModel;
using carry::test::source_path;

namespace {

constexpr double kDeg = 180.0 / M_PI;

struct Final {
  double rotation_deg = 0.0, drift = 0.0, speed = 0.0;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

std::string exactly(double x) {
  std::ostringstream o;
  o << std::setprecision(17) << x;
  return o.str();
}

Scenario paper(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return load_scenario(source_path("assets/scenarios/" + name + ".yaml"), overrides);
}

Final run_world(const Scenario& sc) {
  Simulation sim(sc);
  carry::test::run_loop(sim);
  const World& w = sim.world();
  return {(w.payload_angle() - sim.initial_angle()) * kDeg, sim.tracking().sigma.y(), w.com_velocity().norm(),
          w.com_velocity()};
}

Final run_reduced(const Scenario& sc) {
  ReducedModel m(sc);
  while (!m.finished()) m.step();
  return {(m.angle() - sc.payload.angle) * kDeg, m.sigma().y(), m.velocity().norm(), m.velocity()};
}

void check_agree(const Final& world, const Final& reduced, double degrees, double metres, double speed) {
  INFO("rotation " << world.rotation_deg << " vs " << reduced.rotation_deg << " deg, drift " << world.drift
                   << " vs " << reduced.drift << " m, velocity " << world.velocity.transpose() << " vs "
                   << reduced.velocity.transpose());
  CHECK(std::abs(world.rotation_deg - reduced.rotation_deg) < degrees);
  CHECK(std::abs(world.drift - reduced.drift) < metres);
  CHECK((world.velocity - reduced.velocity).norm() < speed);
}

}  // namespace

TEST_CASE("sandbox: the paper's runs agree with the reduced model at 300 s", "[sandbox][double]") {
  const std::string name = GENERATE("paper_n3", "paper_n6");
  const std::string mode = GENERATE("weld", "rigid");
  INFO(name << ", " << mode);
  const Scenario sc = paper(name, {"simulation.attachment=" + mode});
  const Final reduced = run_reduced(sc);
  if (name == "paper_n3") CHECK(std::abs(reduced.rotation_deg) > 30.0);  // a case that turns
  check_agree(run_world(sc), reduced, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: welded and rigid robots agree to 0.01 degrees and 0.1 mm", "[sandbox][double]") {
  const Final weld = run_world(paper("paper_n3")), rigid = run_world(paper("paper_n3", {"simulation.attachment=rigid"}));
  check_agree(weld, rigid, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: a team far from the origin moves as it does at the origin", "[sandbox][double]") {
  const std::string mode = GENERATE("weld", "rigid");
  INFO(mode);
  const Final origin = run_world(paper("paper_n3", {"simulation.attachment=" + mode}));
  const Final far = run_world(paper("paper_n3", {"simulation.attachment=" + mode, "payload.position=[1000, 1000]"}));
  check_agree(far, origin, 0.01, 1e-4, 1e-5);
}

TEST_CASE("sandbox: paper_n3 converges monotonically as the step shrinks", "[sandbox][double]") {
  // Rotation and drift at 300 s for dt = 1/120, 1/480, 0.002, 0.001, 0.0005 s: every
  // change goes the way of the first, and the last two agree within 0.005 deg and 0.1 mm.
  // Between 1/480 and 0.002 s the step changes by 4 %; that this still shows needs the
  // floor that Box2D's float velocities leave (measured here as the spread over steps
  // within 1 % of 0.002 s) to be well below the step's effect.
  const std::string mode = GENERATE("weld", "rigid");
  const std::string attachment = "simulation.attachment=" + mode;
  INFO(mode);
  const double steps[] = {1.0 / 120, 1.0 / 480, 0.002, 0.001, 0.0005};
  std::vector<Final> at;
  for (double dt : steps) at.push_back(run_world(paper("paper_n3", {attachment, "simulation.dt=" + exactly(dt)})));
  double rotation_floor = 0.0, drift_floor = 0.0;
  {
    std::vector<Final> near;
    for (double dt : {0.00198, 0.00199, 0.00201, 0.00202})
      near.push_back(run_world(paper("paper_n3", {attachment, "simulation.dt=" + exactly(dt)})));
    for (const Final& a : near)
      for (const Final& b : near) {
        rotation_floor = std::max(rotation_floor, std::abs(a.rotation_deg - b.rotation_deg));
        drift_floor = std::max(drift_floor, std::abs(a.drift - b.drift));
      }
  }
  const double rotation_sign = at[1].rotation_deg > at[0].rotation_deg ? 1.0 : -1.0;
  const double drift_sign = at[1].drift > at[0].drift ? 1.0 : -1.0;
  for (std::size_t k = 1; k < at.size(); ++k) {
    INFO("dt " << steps[k] << ": rotation " << at[k].rotation_deg << " deg, drift " << at[k].drift << " m (floor "
               << rotation_floor << " deg, " << drift_floor << " m)");
    CHECK(rotation_sign * (at[k].rotation_deg - at[k - 1].rotation_deg) > 0.0);
    CHECK(drift_sign * (at[k].drift - at[k - 1].drift) > 0.0);
  }
  CHECK(rotation_floor < 0.1 * std::abs(at[1].rotation_deg - at[0].rotation_deg));
  CHECK(drift_floor < 0.1 * std::abs(at[1].drift - at[0].drift));
  CHECK(std::abs(at[4].rotation_deg - at[3].rotation_deg) < 0.005);
  CHECK(std::abs(at[4].drift - at[3].drift) < 1e-4);
}

TEST_CASE("sandbox: paper_n3 over 5000 s agrees with the reduced model", "[.long][sandbox][double]") {
  const Scenario sc = paper("paper_n3", {"simulation.duration=5000", "simulation.dt=0.01"});
  check_agree(run_world(sc), run_reduced(sc), 0.1, 1e-3, 1e-4);
}

TEST_CASE("sandbox: a random N = 3 team that turns past 90 degrees agrees with the reduced model",
          "[.long][sandbox][double]") {
  // Seed 2's random placement turns past -120 degrees over 3000 s, still slowly turning.
  const Scenario sc = paper("paper_n3", {"robots={count: 3, placement: random}", "simulation.seed=2",
                                         "simulation.duration=3000", "simulation.dt=0.01"});
  const Final reduced = run_reduced(sc);
  CHECK(std::abs(reduced.rotation_deg) > 90.0);
  check_agree(run_world(sc), reduced, 0.5, 1e-2, 1e-4);
}
