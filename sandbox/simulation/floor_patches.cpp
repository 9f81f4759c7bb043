#include "sandbox/simulation/floor_patches.h"

namespace carry::sandbox {

SupportPoints::SupportPoints(const FloorDef& floor, const PayloadDef& payload,
                             const std::vector<Eigen::Vector2d>& attach, const std::vector<double>& robot_masses)
    : floor_(floor) {
  const int nx = floor.support_grid.x(), ny = floor.support_grid.y();
  const double cell = payload.mass / (nx * ny);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      points_.push_back({Eigen::Vector2d(((i + 0.5) / nx - 0.5) * payload.size.x(),
                                         ((j + 0.5) / ny - 0.5) * payload.size.y()),
                         cell});
  for (std::size_t k = 0; k < attach.size(); ++k)
    if (robot_masses[k] > 0.0) points_.push_back({attach[k], robot_masses[k]});
  for (const auto& p : points_) mass_ += p.mass;
}

PatchFriction SupportPoints::evaluate(const Eigen::Vector2d& com, const Eigen::Matrix2d& rotation,
                                      const Eigen::Vector2d& com_local, const Eigen::Vector2d& v, double w) const {
  PatchFriction out;
  double weight_mu = 0.0;  // sum mu_f,j m_j
  Eigen::Vector2d moment_mu = Eigen::Vector2d::Zero();
  for (const auto& p : points_) {
    const Eigen::Vector2d r = rotation * (p.local - com_local);
    double mu_f = floor_.mu_f, mu_v = floor_.mu_v;
    for (const auto& patch : floor_.patches)  // the last patch that holds the point counts
      if (obstacles::contains(patch.region, com + r)) mu_f = patch.mu_f, mu_v = patch.mu_v;
    weight_mu += mu_f * p.mass;
    moment_mu += mu_f * p.mass * r;
    if (mu_v != floor_.mu_v) {
      const Eigen::Vector2d vj = v + w * Eigen::Vector2d(-r.y(), r.x());
      const Eigen::Vector2d f = -(mu_v - floor_.mu_v) * (p.mass / mass_) * vj;
      out.viscous_force += f;
      out.viscous_moment += r.x() * f.y() - r.y() * f.x();
    }
  }
  out.coulomb_limit = weight_mu * floor_.g;
  if (weight_mu > 0.0) out.coulomb_arm = moment_mu / weight_mu;
  return out;
}

}  // namespace carry::sandbox
