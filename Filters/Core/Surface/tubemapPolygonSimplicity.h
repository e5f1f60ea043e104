// SPDX-License-Identifier: BSD-3-Clause
// Exact self-intersection test for 2D polygons and polylines, used to prove that the boundary
// polygon of the map (paper section 4.4) is simple and that the 2D skeleton is untangled.
//
// Segment i joins point i and point i + 1 (closed: segment n - 1 joins n - 1 and 0). A pair of
// segments counts as intersecting when
//   - they are not neighbours and share any point (crossing, touching, collinear overlap), or
//   - they are neighbours and overlap beyond their shared vertex (the outline folds back);
// a zero-length segment is counted in DegenerateSegments and makes the outline non-simple.
// Decisions and speed are those of FindSelfIntersections (tubemapSelfIntersections.h), which
// this calls: exact predicates (tubemapPredicates2D.h), segments binned in a grid. Non-finite
// points make the outline non-simple (counted as degenerate segments; no pairs are tested).
// Pairs holds the first maxPairs intersecting pairs in (i, j) order.
#ifndef tubemapPolygonSimplicity_h
#define tubemapPolygonSimplicity_h

#include "tubemapTypes.h"

#include <utility>
#include <vector>

namespace tubemap
{
struct SelfIntersections
{
  Index Count = 0;                           // intersecting segment pairs
  Index DegenerateSegments = 0;              // zero-length or non-finite segments
  std::vector<std::pair<Index, Index>> Pairs; // (i, j), i < j, at most maxPairs of them
  bool Simple() const { return Count == 0 && DegenerateSegments == 0; }
};

// Finds the intersecting segment pairs of `points` as a closed polygon (closed = true) or an
// open polyline. maxPairs < 0 keeps every pair in Pairs; Count is always the full count.
SelfIntersections FindPolygonSelfIntersections(
  const Polyline2& points, bool closed = true, Index maxPairs = -1);

// True when the closed polygon is simple (at least 3 points, no intersection as above).
bool IsSimplePolygon(const Polyline2& polygon);

// Twice the signed area of a closed polygon (> 0 counter-clockwise).
double PolygonSignedArea2(const Polyline2& polygon);
}

#endif
