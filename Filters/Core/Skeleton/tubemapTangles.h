// SPDX-License-Identifier: BSD-3-Clause
// The intersection list of paper section 3.3 and its three patterns (abutment, loop,
// crossing), with the paper's correction for each. The untangling loop is tubemapUntangle.h.
//
// The list. Every self-intersection (tubemapSelfIntersections.h) between non-adjacent segments
// A < B is entered twice, once for each time the path meets it: at (segment A, ParamA) and at
// (segment B, ParamB). Entries are sorted in path order: by segment, then parameter along it,
// then the other segment. Intersections of ADJACENT segments (the path folds back, a 180 degree
// turn) are not entered; each is reported as an abutment of its shared vertex (below).
//
// Patterns, for two consecutive entries e = list[k] and f = list[k+1] (X = e's intersection,
// Y = f's):
//   - Loop: X == Y, i.e. the path goes from segment A round to segment B without meeting any
//     other intersection. Region: points A+1 .. B. Reflection line: from the intersection point
//     through the loop's median point, p[(A+1+B)/2].
//   - Abutment: X != Y share exactly one segment S, and their other segments are consecutive
//     (c-1 and c): the point c pokes through S (its two neighbours are on the other side). The
//     offending point c is moved to the average of its two neighbours.
//   - Crossing: anything else. Region: the points of the path strictly between e and f, and
//     those strictly between the other entries of X and Y (on the second strand), each point
//     once. Reflection line: through the two intersection points.
// An event is Degenerate (not applicable) when its reflection line is shorter than 1e-12 of
// the polyline's extent, or its region is empty.
//
// Correction choice (paper): the first abutment in list order, else the first loop, else the
// first crossing (non-degenerate ones only).
//
// Length. Reflection keeps the lengths of the segments inside a region, but the two segments
// joining a region to the unmoved rest get shorter (the triangle inequality), and averaging
// shortens the offending point's two segments. ApplyCorrection therefore has two variants:
//   - lengthPreserving = false: the paper's operations exactly as described;
//   - lengthPreserving = true: after a reflection each boundary point of a reflected run is
//     moved to the nearer of the two positions that give both of its segments their length
//     from before the correction (intersection of two circles about its neighbours; when they
//     do not meet the point stays where the reflection put it), and an abutment's offending
//     point is mirrored through the line of its two neighbours instead of averaged (the other
//     solution of the same two circles, on the far side of the chord). Both keep every segment
//     length exactly, but may leave or re-create an intersection the plain operation removes;
//     the untangler tries both (tubemapUntangle.h).
// RetractAbutment is a third way to fix an abutment that keeps most of the length: the point
// is pulled from its position towards its neighbours' midpoint only until it is back on their
// side of the poked segment's line (80 % of the way to that line).
#ifndef tubemapTangles_h
#define tubemapTangles_h

#include "tubemapSelfIntersections.h"

#include <array>
#include <vector>

namespace tubemap
{
enum class TangleType
{
  Abutment = 0,
  Loop = 1,
  Crossing = 2
};
const char* TangleTypeName(TangleType type);

struct Encounter
{
  Index Segment = 0;      // the segment the path is on
  double Param = 0.0;     // where along it
  Index Other = 0;        // the segment it meets
  Index Intersection = 0; // index into the intersection vector
};

// The path-ordered list (each non-adjacent intersection twice).
std::vector<Encounter> BuildEncounterList(const std::vector<SelfIntersection>& intersections);

struct TangleEvent
{
  TangleType Type = TangleType::Crossing;
  Index ListPosition = -1; // k: formed by list entries k and k+1 (-1 for a fold-back)
  Index First = -1;        // intersection indices (equal for a loop)
  Index Second = -1;
  Index OffendingPoint = -1; // abutment only
  Index PokedSegment = -1;   // abutment only: the segment the point pokes through (-1: fold-back)
  // Loop and crossing: the points reflected, as inclusive index ranges [first, last],
  // ascending and separated by at least one point. Region() lists them one by one.
  std::vector<std::array<Index, 2>> Runs;
  std::vector<Index> Region() const;
  Index RegionSize() const;
  Vec2 AxisFrom = Vec2::Zero(); // loop and crossing: the reflection line
  Vec2 AxisTo = Vec2::Zero();
  bool Degenerate = false;
};

// Every pattern of the list, in list order; fold-back abutments first.
std::vector<TangleEvent> ClassifyIntersections(
  const Polyline2& points, const std::vector<SelfIntersection>& intersections);

// The paper's choice among `events` (see above). Returns the index into events, or -1.
Index SelectCorrection(const std::vector<TangleEvent>& events);

// Applies the correction of `event` to `points`; returns the indices of the points moved
// (ascending). Throws tubemap::Error for an out-of-range event.
std::vector<Index> ApplyCorrection(
  Polyline2& points, const TangleEvent& event, bool lengthPreserving = false);

// See above. Returns false (and changes nothing) for a fold-back or when the point is not
// across the poked segment's line from its neighbours' midpoint.
bool RetractAbutment(Polyline2& points, const TangleEvent& event);

// Moves point i to the nearer solution of |q - p[i-1]| = l1, |q - p[i+1]| = l2. Returns false
// (and leaves it) when i is an end point or the circles do not meet.
bool RepairJoint(Polyline2& points, Index i, double l1, double l2);
}

#endif
