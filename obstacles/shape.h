#pragma once
// Obstacle shapes as one table of traits: each shape is one file in obstacles/shapes/ that
// defines `ShapeTraits NAME_shape()`, its scenario-file name, keys, checks, Box2D fixtures,
// outline and inside test. The loader, the writer, the world, the renderer and the window's
// edits all go through these traits; CMake lists the files (obstacles/CMakeLists.txt), so
// adding a shape is its file and its test.

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace carry::obstacles {

struct ObstacleDef;

/// Where a file key's value lives in an ObstacleDef.
enum class ShapeField {
  Center,  ///< `center` [x, y] [m]
  Size,    ///< full width and height [m]
  Angle,   ///< `angle` [rad], or `angle_deg`
  Radius,  ///< [m]
  Points,  ///< a list of [x, y] (a polygon's vertices, a polyline's points) [m]
  From,    ///< points[0] [m]
  To,      ///< points[1] [m]
};

struct ShapeKey {
  std::string key;   ///< as written in a file: center, size, vertices, from, ...
  ShapeField field;
  bool required = true;  ///< false: the ObstacleDef's default (center 0, angle 0)
};

struct ShapeTraits {
  std::string name;            ///< the file's `type`
  std::vector<ShapeKey> keys;  ///< in the order files are written
  bool closed = true;          ///< an area (box, circle, ...) rather than walls
  /// "" when the geometry is valid, else what is wrong; coordinates are checked before.
  std::function<std::string(const ObstacleDef&)> check;
  /// The Box2D shapes, world coordinates (a static body at the origin).
  std::function<std::vector<std::unique_ptr<b2Shape>>(const ObstacleDef&)> fixtures;
  /// The outline, world coordinates: closed polygon (curves by `segments` vertices) or the points.
  std::function<std::vector<Eigen::Vector2d>(const ObstacleDef&, int segments)> outline;
  /// Whether a point lies inside (or on); false for open shapes.
  std::function<bool(const ObstacleDef&, const Eigen::Vector2d&)> contains;
  /// Exact axis-aligned bounds [lo, hi]; unset: those of the outline.
  std::function<void(const ObstacleDef&, Eigen::Vector2d& lo, Eigen::Vector2d& hi)> bounds;
  /// A valid one of about a metre near the origin: what the window adds, what the shape tests
  /// (tests/obstacles/test_shapes.cpp) run every shape's traits on.
  std::function<ObstacleDef()> example;
};

/// The traits of shape `name`; throws std::invalid_argument for an unknown name.
const ShapeTraits& shape_traits(const std::string& name);
/// Every shape, by name.
std::vector<std::string> shape_names();

/// Float as Box2D takes it.
inline b2Vec2 to_b2(const Eigen::Vector2d& v) { return b2Vec2(float(v.x()), float(v.y())); }

}  // namespace carry::obstacles
