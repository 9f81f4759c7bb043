#pragma once
// Box2D 2.4.1's ray casts against a polygon and a circle, with the work that depends only
// on the shape and the rays' common start done once per shape instead of once per ray. A
// ring casts many rays from one point at each shape, so this is most of a scan's cost. The
// arithmetic is Box2D's own, operation for operation in float (b2PolygonShape::RayCast,
// b2CircleShape::RayCast), so every fraction is bit-identical to Box2D's
// (tests/obstacles/test_ray_cast.cpp); only the hit's normal, which a range reading does
// not use, is not computed. A polygon also takes four neighbouring rays at once (SSE2 lanes,
// each doing one scalar cast's float operations; its early returns become a mask): a robot's
// ring sees its own payload in half its rays.

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace carry::obstacles {

/// Rays from `p1` (world) at one polygon: construct once, then cast each ray's far end.
class PolygonRays {
 public:
  PolygonRays(const b2PolygonShape& poly, const b2Transform& xf, const b2Vec2& p1)
      : poly_(poly), xf_(xf), start_(p1), p1_(b2MulT(xf.q, p1 - xf.p)) {
    for (int i = 0; i < poly.m_count; ++i) numerator_[i] = b2Dot(poly.m_normals[i], poly.m_vertices[i] - p1_);
  }

  /// The fraction of p1 -> `p2` at which the ray enters the polygon, if it does so before
  /// `max_fraction`: b2PolygonShape::RayCast's `lower`.
  bool cast(const b2Vec2& p2, float max_fraction, float& fraction) const {
    const b2Vec2 d = b2MulT(xf_.q, p2 - xf_.p) - p1_;
    float lower = 0.0f, upper = max_fraction;
    int index = -1;
    for (int i = 0; i < poly_.m_count; ++i) {
      const float numerator = numerator_[i], denominator = b2Dot(poly_.m_normals[i], d);
      if (denominator == 0.0f) {
        if (numerator < 0.0f) return false;
      } else if (denominator < 0.0f && numerator < lower * denominator) {
        lower = numerator / denominator, index = i;  // the segment enters this half-plane
      } else if (denominator > 0.0f && numerator < upper * denominator) {
        upper = numerator / denominator;  // the segment leaves it
      }
      if (upper < lower) return false;
    }
    if (index < 0) return false;
    fraction = lower;
    return true;
  }

  /// cast(), keeping a hit nearer than `nearest` in it.
  void cast_one(const b2Vec2& p2, float& nearest) const {
    float fraction;
    if (cast(p2, nearest, fraction) && fraction < nearest) nearest = fraction;
  }

  /// The rays first..first+count-1 of a ring of n (wrapping round from the last to the
  /// first), ray j from p1 to p1 + reach[j]: a hit nearer than nearest[j] (a fraction of the
  /// ray) becomes nearest[j]. Four at a time where they lie in a row.
  void cast_span(const b2Vec2* reach, int n, int first, int count, float* nearest) const {
    const int end = first + count;
    for (const auto& [from, to] : {std::pair{first, std::min(end, n)}, std::pair{0, std::max(0, end - n)}}) {
      int j = from;
      for (; j + 4 <= to; j += 4) cast4(reach + j, nearest + j);
      for (; j < to; ++j) cast_one(start_ + reach[j], nearest[j]);
    }
  }

  /// Four rays, from p1 to p1 + reach[i], nearest so far nearest[i]: cast_one() in four lanes.
  void cast4(const b2Vec2* reach, float* nearest) const {
#if defined(__SSE2__)
    const __m128 a = _mm_loadu_ps(&reach[0].x), b = _mm_loadu_ps(&reach[2].x);
    const __m128 x = _mm_add_ps(_mm_set1_ps(start_.x), _mm_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0)));
    const __m128 y = _mm_add_ps(_mm_set1_ps(start_.y), _mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1)));
    const __m128 near = _mm_loadu_ps(nearest), zero = _mm_setzero_ps();
    const __m128 tx = _mm_sub_ps(x, _mm_set1_ps(xf_.p.x)), ty = _mm_sub_ps(y, _mm_set1_ps(xf_.p.y));
    const __m128 c = _mm_set1_ps(xf_.q.c), s = _mm_set1_ps(xf_.q.s), ms = _mm_set1_ps(-xf_.q.s);
    const __m128 dx = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(c, tx), _mm_mul_ps(s, ty)), _mm_set1_ps(p1_.x));
    const __m128 dy = _mm_sub_ps(_mm_add_ps(_mm_mul_ps(ms, tx), _mm_mul_ps(c, ty)), _mm_set1_ps(p1_.y));
    __m128 lower = zero, upper = near, entered = zero, out = zero;
    for (int i = 0; i < poly_.m_count; ++i) {
      const __m128 num = _mm_set1_ps(numerator_[i]);
      const __m128 den = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(poly_.m_normals[i].x), dx),
                                    _mm_mul_ps(_mm_set1_ps(poly_.m_normals[i].y), dy));
      out = _mm_or_ps(out, _mm_and_ps(_mm_cmpeq_ps(den, zero), _mm_cmplt_ps(num, zero)));
      const __m128 enter = _mm_and_ps(_mm_cmplt_ps(den, zero), _mm_cmplt_ps(num, _mm_mul_ps(lower, den)));
      const __m128 leave = _mm_and_ps(_mm_cmpgt_ps(den, zero), _mm_cmplt_ps(num, _mm_mul_ps(upper, den)));
      const __m128 q = _mm_div_ps(num, den);
      lower = _mm_or_ps(_mm_and_ps(enter, q), _mm_andnot_ps(enter, lower));
      upper = _mm_or_ps(_mm_and_ps(leave, q), _mm_andnot_ps(leave, upper));
      entered = _mm_or_ps(entered, enter);
      out = _mm_or_ps(out, _mm_cmplt_ps(upper, lower));
    }
    const __m128 keep = _mm_and_ps(_mm_andnot_ps(out, entered), _mm_cmplt_ps(lower, near));
    _mm_storeu_ps(nearest, _mm_or_ps(_mm_and_ps(keep, lower), _mm_andnot_ps(keep, near)));
#else
    for (int i = 0; i < 4; ++i) cast_one(start_ + reach[i], nearest[i]);
#endif
  }

 private:
  const b2PolygonShape& poly_;
  const b2Transform& xf_;
  b2Vec2 start_;                            // the rays' start, world frame
  b2Vec2 p1_;                               // the rays' start, in the polygon's frame
  float numerator_[b2_maxPolygonVertices];  // each side's distance from p1_, along its normal
};

/// Rays from `p1` (world) at one circle.
class CircleRays {
 public:
  CircleRays(const b2CircleShape& circle, const b2Transform& xf, const b2Vec2& p1)
      : s_(p1 - (xf.p + b2Mul(xf.q, circle.m_p))), b_(b2Dot(s_, s_) - circle.m_radius * circle.m_radius) {}

  /// `r` is the ray's p2 - p1 and `rr` its b2Dot(r, r): b2CircleShape::RayCast's fraction.
  bool cast(const b2Vec2& r, float rr, float max_fraction, float& fraction) const {
    const float c = b2Dot(s_, r), sigma = c * c - rr * b_;
    if (sigma < 0.0f || rr < b2_epsilon) return false;
    const float a = -(c + std::sqrt(sigma));
    if (!(0.0f <= a && a <= max_fraction * rr)) return false;
    fraction = a / rr;
    return true;
  }

 private:
  b2Vec2 s_;  // from the centre to the rays' start
  float b_;   // |s|^2 - radius^2
};

}  // namespace carry::obstacles
