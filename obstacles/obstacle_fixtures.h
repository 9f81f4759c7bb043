#pragma once
// Obstacles in Box2D: their fixtures, edge chains, collision categories and exact overlap
// tests. Private to carry's libraries (not installed): Box2D stays out of the public API.

#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "obstacles/obstacle.h"

namespace carry::obstacles {

/// Box2D edge shapes along the points (walls and polylines).
std::vector<std::unique_ptr<b2Shape>> edge_chain(const ObstacleDef& o);

/// Collision categories: the team collides with obstacles, range rays see only obstacles.
constexpr uint16 kTeamCategory = 0x0002;
constexpr uint16 kObstacleCategory = 0x0004;

/// Adds the obstacle's fixtures (one, or one per polyline segment) to `body`.
/// Each fixture's user data holds `index + 1`.
std::vector<b2Fixture*> add_fixtures(b2Body* body, const ObstacleDef& o, int index);

/// Whether the obstacle overlaps `shape` placed at `xf` (Box2D's exact test, b2TestOverlap).
bool overlaps(const ObstacleDef& o, const b2Shape& shape, const b2Transform& xf);

}  // namespace carry::obstacles
