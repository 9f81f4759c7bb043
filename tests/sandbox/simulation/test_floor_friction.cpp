// The Coulomb force of one step, eq. (1), by hand.

#include <catch2/catch.hpp>

#include "sandbox/simulation/floor_friction.h"

using carry::sandbox::coulomb_force;
using carry::sandbox::coulomb_moment;
using Catch::Matchers::WithinAbs;

TEST_CASE("sandbox: Coulomb friction holds a push below the limit (stiction)", "[sandbox][friction]") {
  const Eigen::Vector2d f = coulomb_force(2.0, 1.0, {0, 0}, {0.6, -0.3}, 0.01);
  CHECK_THAT(f.x(), WithinAbs(-0.6, 1e-15));
  CHECK_THAT(f.y(), WithinAbs(0.3, 1e-15));
}

TEST_CASE("sandbox: Coulomb friction opposes the motion with mu_f m g when sliding", "[sandbox][friction]") {
  // m = 2 kg moving at 1 m/s along (3, 4)/5, no push: f = -limit (3, 4)/5.
  const Eigen::Vector2d f = coulomb_force(2.0, 1.0, {0.6, 0.8}, {0, 0}, 0.01);
  CHECK_THAT(f.x(), WithinAbs(-0.6, 1e-15));
  CHECK_THAT(f.y(), WithinAbs(-0.8, 1e-15));
}

TEST_CASE("sandbox: Coulomb friction stops a slow body exactly instead of reversing it", "[sandbox][friction]") {
  // 2 kg at 0.004 m/s: stopping within 0.01 s needs 0.8 N < limit 1 N.
  const Eigen::Vector2d f = coulomb_force(2.0, 1.0, {0.004, 0}, {0, 0}, 0.01);
  CHECK_THAT(f.x(), WithinAbs(-0.8, 1e-15));
  CHECK_THAT(f.y(), WithinAbs(0.0, 1e-15));
}

TEST_CASE("sandbox: Coulomb moment has the same stiction and limit", "[sandbox][friction]") {
  CHECK_THAT(coulomb_moment(0.5, 1.0, 0.0, 0.4, 0.01), WithinAbs(-0.4, 1e-15));
  CHECK_THAT(coulomb_moment(0.5, 1.0, 2.0, 0.0, 0.01), WithinAbs(-1.0, 1e-15));
  CHECK_THAT(coulomb_moment(0.5, 1.0, -2.0, 0.0, 0.01), WithinAbs(1.0, 1e-15));
}
