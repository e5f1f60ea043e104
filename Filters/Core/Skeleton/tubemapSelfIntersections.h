// SPDX-License-Identifier: BSD-3-Clause
// Self-intersections of a 2D polyline: exact (see tubemapPredicates2D.h), grid-accelerated
// (near-linear for curves with roughly even sampling), reusable by every part of the core.
//
// Definitions. Segment i joins point i and point i+1; a closed polyline also has segment n-1
// from the last point back to the first. A self-intersection is a pair of segments (i, j),
// i < j, that share a point:
//   - non-adjacent segments (|i - j| >= 2, cyclically for a closed polyline) that cross, touch
//     (an end point on the other segment) or overlap collinearly;
//   - adjacent segments that overlap in more than their shared vertex (the path folds back on
//     itself: a 180 degree turn).
// Each such pair counts once. A curve passing exactly through a vertex of another strand meets
// both segments of that vertex and so counts twice. Zero-length segments are points: they
// count when they lie on a non-adjacent segment.
//
// Failure modes: a non-finite coordinate throws tubemap::Error. Fewer than 2 points (or, for a
// closed polyline, fewer than 3) have no segments to intersect and give zero.
#ifndef tubemapSelfIntersections_h
#define tubemapSelfIntersections_h

#include "tubemapSegmentGrid.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct SelfIntersection
{
  Index SegmentA = 0; // the lower segment index
  Index SegmentB = 0; // the higher one
  Vec2 Point = Vec2::Zero(); // where they meet (middle of the overlap for collinear ones)
  double ParamA = 0.0; // Point = p[A] + ParamA (p[A+1] - p[A]), in [0, 1]
  double ParamB = 0.0; // same along segment B
};

// All self-intersections, sorted by (SegmentA, SegmentB).
std::vector<SelfIntersection> FindSelfIntersections(const Polyline2& points, bool closed = false);

// Their number (same definition), without building the list.
Index CountSelfIntersections(const Polyline2& points, bool closed = false);

// True when there is at least one (stops at the first).
bool HasSelfIntersections(const Polyline2& points, bool closed = false);

// Whether segments s and t (indices of an open polyline with n points, or closed) meet by the
// definition above. Brute force building block, also used by the tests.
bool PolylineSegmentsIntersect(const Polyline2& points, Index s, Index t, bool closed = false);

// Local queries for algorithms that move points of an OPEN polyline one at a time. `grid` must
// hold the current segments of `points` (built from them and updated after every move).

// Appends to `hits` every segment t that meets segment s (non-adjacent ones, and adjacent ones
// that fold back), with the current positions.
void SegmentIntersections(
  const Polyline2& points, const SegmentGrid& grid, Index s, std::vector<Index>& hits);

// True when moving point k to q would make one of its (one or two) segments meet another
// segment by the definition above. Segments that already met before the move count too, so
// on an intersection-free polyline "false" means the move keeps it intersection-free.
bool PointMoveCreatesIntersection(
  const Polyline2& points, const SegmentGrid& grid, Index k, const Vec2& q);
}

#endif
