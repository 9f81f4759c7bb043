// The ring's polygon and circle casts, which do the per-shape work once per shape, against
// Box2D's own b2Shape::RayCast: the same hit and the same fraction to the bit, on random
// shapes, poses, starts (outside, inside, on a side, on a vertex) and rays of every length;
// one ray at a time, and four at a time for a polygon.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "obstacles/ray_cast.h"

using namespace carry::obstacles;

namespace {

std::uint32_t bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

struct Tally {
  int rays = 0, hits = 0, misses = 0;
};

// One ray both ways; `max_fraction` as the ring passes it (its nearest hit so far).
template <class Ours>
void compare(const b2Shape& shape, const b2Transform& xf, const b2Vec2& p1, const b2Vec2& p2, float max_fraction,
             Ours&& ours, Tally& tally) {
  b2RayCastInput in;
  in.p1 = p1, in.p2 = p2, in.maxFraction = max_fraction;
  b2RayCastOutput theirs;
  const bool box2d_hit = shape.RayCast(&theirs, in, xf, 0);
  float fraction = -1.0f;
  const bool our_hit = ours(fraction);
  INFO("p1 " << p1.x << " " << p1.y << ", p2 " << p2.x << " " << p2.y << ", max " << max_fraction);
  REQUIRE(our_hit == box2d_hit);
  if (box2d_hit) REQUIRE(bits(fraction) == bits(theirs.fraction));
  ++tally.rays, box2d_hit ? ++tally.hits : ++tally.misses;
}

}  // namespace

TEST_CASE("obstacles: the ring's polygon and circle casts give Box2D's fractions to the bit", "[obstacles][sensing]") {
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-40.0f, 40.0f);
  Tally polygons, circles;
  for (int k = 0; k < 4000; ++k) {
    const b2Transform xf(b2Vec2(coord(rng), coord(rng)), b2Rot(6.2831853f * unit(rng)));
    b2PolygonShape poly;
    if (k % 2 == 0) {
      poly.SetAsBox(0.05f + 2.0f * unit(rng), 0.05f + 2.0f * unit(rng), b2Vec2(unit(rng) - 0.5f, unit(rng) - 0.5f),
                    unit(rng));
    } else {  // a convex polygon of 3-8 points on an ellipse
      const int count = 3 + k % 6;
      b2Vec2 points[b2_maxPolygonVertices];
      const float a = 0.1f + 2.0f * unit(rng), b = 0.1f + 2.0f * unit(rng);
      for (int v = 0; v < count; ++v) {
        const float t = 6.2831853f * (v + 0.3f * unit(rng)) / count;
        points[v].Set(a * std::cos(t), b * std::sin(t));
      }
      poly.Set(points, count);
    }
    b2CircleShape circle;
    circle.m_p.Set(unit(rng) - 0.5f, unit(rng) - 0.5f);
    circle.m_radius = 0.02f + 1.5f * unit(rng);
    const b2Vec2 centre = b2Mul(xf, poly.m_centroid);
    // The rays' start: near the shape, inside it, on a vertex, on a side, or far.
    b2Vec2 p1 = centre + b2Vec2(6.0f * unit(rng) - 3.0f, 6.0f * unit(rng) - 3.0f);
    if (k % 5 == 1) p1 = b2Mul(xf, poly.m_vertices[k % poly.m_count]);
    if (k % 5 == 2) p1 = b2Mul(xf, 0.5f * (poly.m_vertices[0] + poly.m_vertices[1]));
    if (k % 5 == 3) p1 = centre + b2Vec2(30.0f * unit(rng) - 15.0f, 30.0f * unit(rng) - 15.0f);
    const PolygonRays polygon_rays(poly, xf, p1);
    const CircleRays circle_rays(circle, xf, p1);
    for (int j = 0; j < 36; ++j) {
      const float angle = 6.2831853f * j / 36 + 0.01f * unit(rng), length = j % 9 == 0 ? 1e-3f : 0.1f + 8.0f * unit(rng);
      const b2Vec2 p2 = p1 + length * b2Vec2(std::cos(angle), std::sin(angle));
      const float max_fraction = j % 3 == 0 ? 1.0f : unit(rng);
      compare(poly, xf, p1, p2, max_fraction,
              [&](float& fraction) { return polygon_rays.cast(p2, max_fraction, fraction); }, polygons);
      const b2Vec2 r = p2 - p1;
      compare(circle, xf, p1, p2, max_fraction,
              [&](float& fraction) { return circle_rays.cast(r, b2Dot(r, r), max_fraction, fraction); }, circles);
    }
  }
  // Both outcomes were compared many times for each shape.
  CHECK(polygons.hits > 10000);
  CHECK(polygons.misses > 10000);
  CHECK(circles.hits > 5000);
  CHECK(circles.misses > 10000);
}

TEST_CASE("obstacles: four rays cast at a polygon at once keep Box2D's nearest fractions to the bit",
          "[obstacles][sensing]") {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-40.0f, 40.0f);
  int lanes = 0, kept = 0;
  for (int k = 0; k < 20000; ++k) {
    const b2Transform xf(b2Vec2(coord(rng), coord(rng)), b2Rot(6.2831853f * unit(rng)));
    b2PolygonShape poly;
    poly.SetAsBox(0.05f + 2.0f * unit(rng), 0.05f + 2.0f * unit(rng), b2Vec2(unit(rng) - 0.5f, unit(rng) - 0.5f),
                  unit(rng));
    b2Vec2 p1 = b2Mul(xf, poly.m_centroid) + b2Vec2(6.0f * unit(rng) - 3.0f, 6.0f * unit(rng) - 3.0f);
    if (k % 4 == 1) p1 = b2Mul(xf, poly.m_vertices[k % 4]);
    if (k % 4 == 2) p1 = b2Mul(xf, 0.5f * (poly.m_vertices[1] + poly.m_vertices[2]));
    // Four neighbouring rays of a ring, or four anywhere; nearest so far: none, or a hit somewhere.
    b2Vec2 reach[4];
    float nearest[4], before[4];
    const float range = 0.1f + 8.0f * unit(rng), first = 6.2831853f * unit(rng);
    for (int i = 0; i < 4; ++i) {
      const float angle = k % 3 == 0 ? 6.2831853f * unit(rng) : first + 0.087f * i;
      reach[i] = range * b2Vec2(std::cos(angle), std::sin(angle));
      nearest[i] = before[i] = unit(rng) < 0.3f ? 1.0f : unit(rng);
    }
    PolygonRays(poly, xf, p1).cast4(reach, nearest);
    for (int i = 0; i < 4; ++i) {
      b2RayCastInput in;
      in.p1 = p1, in.p2 = p1 + reach[i], in.maxFraction = before[i];
      b2RayCastOutput hit;
      float expected = before[i];
      if (poly.RayCast(&hit, in, xf, 0) && hit.fraction < before[i]) expected = hit.fraction, ++kept;
      INFO("k " << k << ", lane " << i);
      REQUIRE(bits(nearest[i]) == bits(expected));
      ++lanes;
    }
  }
  // Lanes that hit nearer, and lanes that missed, were both compared many times.
  CHECK(kept > 10000);
  CHECK(lanes - kept > 10000);
}
