#pragma once
// Static obstacle shapes: their definitions, geometry checks, outlines for
// drawing and overlap tests, and their Box2D fixtures.

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace carry::obstacles {

enum class Shape {
  Box,       ///< center, size (full width, height), angle
  Circle,    ///< center, radius
  Polygon,   ///< convex, counter-clockwise or clockwise vertices (3 to 8, Box2D's limit)
  Wall,      ///< a segment: points[0] to points[1]
  Polyline,  ///< connected walls through points (at least 2)
};

struct ObstacleDef {
  Shape shape = Shape::Circle;
  Eigen::Vector2d center{0.0, 0.0};  ///< box and circle centre [m]
  Eigen::Vector2d size{1.0, 1.0};    ///< box full width and height [m], > 0
  double angle = 0.0;                ///< box rotation, counter-clockwise [rad]
  double radius = 0.5;               ///< circle radius [m], > 0
  std::vector<Eigen::Vector2d> points;  ///< polygon vertices, wall or polyline points [m]
};

/// The name a scenario file uses for the shape: "box", "circle", ...
const char* shape_name(Shape s);

/// "" when the geometry is valid, else what is wrong (degenerate polygon, size <= 0, ...).
std::string geometry_error(const ObstacleDef& o);

/// The obstacle's outline in world coordinates: a closed polygon for box, circle
/// (approximated by `segments` vertices) and polygon; the points for walls.
std::vector<Eigen::Vector2d> outline(const ObstacleDef& o, int segments = 32);
/// Whether the outline is closed (box, circle, polygon) or open (wall, polyline).
bool is_closed(Shape s);

/// Whether p lies inside (or on) a closed shape (box, circle, convex polygon); false for walls.
bool contains(const ObstacleDef& o, const Eigen::Vector2d& p);

/// Axis-aligned bounds [lo, hi] of the obstacle.
void bounds(const ObstacleDef& o, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

/// Collision categories: the team collides with obstacles, range rays see only obstacles.
/// The world's extent for obstacle coordinates [m]: Box2D works in float (ulp 8 mm there).
constexpr double kMaxCoordinate = 1e5;

constexpr uint16 kTeamCategory = 0x0002;
constexpr uint16 kObstacleCategory = 0x0004;

/// Adds the obstacle's fixtures (one, or one per polyline segment) to `body`.
/// Each fixture's user data holds `index + 1`.
std::vector<b2Fixture*> add_fixtures(b2Body* body, const ObstacleDef& o, int index);

/// Whether the obstacle overlaps `shape` placed at `xf` (Box2D's exact test, b2TestOverlap).
bool overlaps(const ObstacleDef& o, const b2Shape& shape, const b2Transform& xf);

}  // namespace carry::obstacles
