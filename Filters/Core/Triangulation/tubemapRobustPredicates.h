// SPDX-License-Identifier: BSD-3-Clause
// Exact-sign orientation and incircle predicates for the 2D triangulator (paper section 5.1).
//
// Each predicate first evaluates its determinant in double precision and returns it when a
// forward error bound (Shewchuk's "A" bounds) proves the sign. Otherwise it recomputes the
// determinant exactly as a floating-point expansion (error-free two-sum / fma two-product,
// zero-eliminating expansion sums) from the raw input coordinates and returns a value with the
// exact sign (the most significant component of the expansion).
//
// Exactness assumes finite coordinates whose magnitudes lie between about 1e-70 and 1e70
// (or are 0): the incircle expansion squares products of differences, so larger values
// overflow and smaller ones lose bits to underflow. TriangulatePolygon checks this range.
#ifndef tubemapRobustPredicates_h
#define tubemapRobustPredicates_h

#include "tubemapTypes.h"

namespace tubemap
{
namespace predicates
{
// > 0 when a, b, c are counter-clockwise (c left of a -> b), < 0 clockwise, 0 collinear.
// The sign is exact; the magnitude is about twice the triangle area.
double Orient2D(const Vec2& a, const Vec2& b, const Vec2& c);

// > 0 when d lies strictly inside the circle through a, b, c (a, b, c counter-clockwise),
// < 0 outside, 0 on it. The sign is exact (reversed when a, b, c are clockwise).
double InCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
}
}

#endif
