#pragma once
// Static obstacle shapes: their definitions, geometry checks and outlines for drawing,
// in plain numbers (public: no Box2D here; their fixtures are obstacle_fixtures.h).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace carry::obstacles {

/// One obstacle: its shape's name (shape.h) and the fields its keys fill.
struct ObstacleDef {
  std::string shape = "circle";      ///< a name from shape_names(): box, circle, polygon, wall, ...
  Eigen::Vector2d center{0.0, 0.0};  ///< box and circle centre [m]
  Eigen::Vector2d size{1.0, 1.0};    ///< box full width and height [m], > 0
  double angle = 0.0;                ///< box rotation, counter-clockwise [rad]
  double radius = 0.5;               ///< circle radius [m], > 0
  std::vector<Eigen::Vector2d> points;  ///< polygon vertices, wall or polyline points [m]
};

/// Nothing thinner than a millimetre: a box side, a radius, a wall [m].
constexpr double kMinFeature = 1e-3;
/// The world's extent for obstacle coordinates [m]: Box2D works in float (ulp 8 mm there).
constexpr double kMaxCoordinate = 1e5;

/// "" when the geometry is valid, else what is wrong (coordinates, then the shape's check).
std::string geometry_error(const ObstacleDef& o);

/// The obstacle's outline in world coordinates: a closed polygon for areas (curves
/// approximated by `segments` vertices); the points for walls.
std::vector<Eigen::Vector2d> outline(const ObstacleDef& o, int segments = 32);
/// Whether the shape is an area (box, circle, polygon, ...) or walls (wall, polyline).
bool is_closed(const std::string& shape);

/// Whether p lies inside (or on) an area; false for walls.
bool contains(const ObstacleDef& o, const Eigen::Vector2d& p);

/// Axis-aligned bounds [lo, hi] of the obstacle: the shape's own, else its outline's.
void bounds(const ObstacleDef& o, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

}  // namespace carry::obstacles
