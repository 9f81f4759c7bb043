#pragma once
// Geometry of a route: a polyline of the centre of mass.

#include <Eigen/Core>
#include <vector>

namespace carry::sandbox {

/// Distance from p to the polyline [m]; infinity for an empty one.
double distance_to_polyline(const std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p);

}  // namespace carry::sandbox
