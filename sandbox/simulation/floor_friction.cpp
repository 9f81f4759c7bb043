#include "sandbox/simulation/floor_friction.h"

#include <cmath>

namespace carry::sandbox {

Eigen::Vector2d coulomb_force(double mass, double limit, const Eigen::Vector2d& v,
                              const Eigen::Vector2d& applied, double h) {
  // The force that brings v to exactly zero at the end of the step.
  const Eigen::Vector2d stop = -(applied + mass * v / h);
  if (stop.norm() <= limit) return stop;  // stiction
  // Sliding: eq. (1), f_f = -mu_f m g e_v. |v + h F/m| = h |stop| / m > 0 here.
  const Eigen::Vector2d free = v + h * applied / mass;
  return -limit * free.normalized();
}

double coulomb_moment(double inertia, double limit, double w, double applied, double h) {
  const double stop = -(applied + inertia * w / h);
  if (std::abs(stop) <= limit) return stop;
  return stop > 0 ? limit : -limit;
}

}  // namespace carry::sandbox
