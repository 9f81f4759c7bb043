#pragma once
// The payload's rectangular perimeter, parametrized by arc length s from the
// corner (-w/2, -h/2), counter-clockwise. Used to place robots.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace carry::sandbox {

double perimeter_length(const Eigen::Vector2d& size);
/// The point at arc length s (taken modulo the perimeter) in the payload frame.
Eigen::Vector2d perimeter_point(const Eigen::Vector2d& size, double s);
/// Distance from p (payload frame) to the nearest point of the perimeter.
double distance_to_perimeter(const Eigen::Vector2d& size, const Eigen::Vector2d& p);

/// n points spaced evenly by arc length, the first at s = offset.
std::vector<Eigen::Vector2d> even_placement(const Eigen::Vector2d& size, int n, double offset);
/// n points at arc lengths drawn uniformly from the seed.
std::vector<Eigen::Vector2d> random_placement(const Eigen::Vector2d& size, int n,
                                              std::uint64_t seed);

}  // namespace carry::sandbox
