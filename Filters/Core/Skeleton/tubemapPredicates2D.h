// SPDX-License-Identifier: BSD-3-Clause
// Robust 2D geometric predicates: orientation, in-circle, segment intersection, distances.
// The one copy for the whole core (skeleton, surface and conformal parts).
//
// Orient2D is exact in sign: a floating-point filter (Shewchuk's error bound A) decides the easy
// cases, and the rest are evaluated exactly with error-free transformations (two-sum and
// fma-based two-product) and an expansion sum. Exactness assumes the inputs are finite and that
// no intermediate product underflows or overflows (coordinates between about 1e-140 and 1e140
// in magnitude, or exactly 0); millimetre-scale data is far inside that range.
// Every intersection test of the skeleton layout is built on Orient2D, so "zero intersections"
// means zero with exact arithmetic, not up to a tolerance.
#ifndef tubemapPredicates2D_h
#define tubemapPredicates2D_h

#include "tubemapTypes.h"

namespace tubemap
{
// Twice the signed area of triangle (a, b, c): > 0 when c lies to the left of the directed
// line a->b (counter-clockwise), < 0 to the right, exactly 0 when the three are collinear.
// The sign is exact; the magnitude is a close approximation.
double Orient2D(const Vec2& a, const Vec2& b, const Vec2& c);

// Sign of Orient2D: +1, 0 or -1.
int Orient2DSign(const Vec2& a, const Vec2& b, const Vec2& c);

// In-circle test: > 0 when d lies strictly inside the circle through a, b, c (counter-clockwise),
// < 0 outside, exactly 0 on it. Exact in sign (error bound, then expansion arithmetic); used by
// the constrained Delaunay triangulation of the target polygon.
double InCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// True when the closed segments [a,b] and [c,d] share at least one point (crossing, touching at
// an end point, or collinear overlap). Degenerate segments (a == b) are treated as points.
bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// For two consecutive segments [a,b] and [b,c] that share the vertex b: true when they overlap
// in more than that vertex, i.e. the path folds back onto itself (a, b, c collinear and a and
// c on the same side of b). Zero-length segments never fold back.
bool AdjacentSegmentsOverlap(const Vec2& a, const Vec2& b, const Vec2& c);

// Where [a,b] and [c,d] meet, for segments known to intersect: the point and its parameters
// along each (point = a + ta (b - a) = c + tc (d - c), ta and tc clamped to [0, 1]). For a
// collinear overlap it returns the middle of the overlap. Computed in floating point (the
// decision that they intersect is the exact one above).
struct SegmentMeeting
{
  Vec2 Point;
  double ParamA = 0.0;
  double ParamB = 0.0;
};
SegmentMeeting SegmentIntersectionPoint(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Euclidean distance from p to the closed segment [a,b], and the parameter of the closest point.
double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b, double* param = nullptr);

// Reflection of p through the line through a and b (a != b).
Vec2 ReflectThroughLine(const Vec2& p, const Vec2& a, const Vec2& b);
}

#endif
