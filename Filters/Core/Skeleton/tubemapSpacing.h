// SPDX-License-Identifier: BSD-3-Clause
// Spacing (paper section 3.4): move skeleton points perpendicular to the skeleton so that the
// radius segment of every point, from p - n s r to p + n s r (n the unit normal, r the radius,
// s = RadiusScale), crosses no other, non-neighbouring, section of the skeleton.
//
// Neighbours. Segment j is a neighbour of point i when the 2D arc length between point i and
// the nearer end of segment j is at most NeighbourArcFactor * (r_i + r_j) (r_j the larger
// radius of the segment's ends). With the default factor pi/2 and equal radii this is half a
// turn of a circle of radius r: a bend whose curvature radius is at least r leaves the two
// legs 2r apart, so only genuinely separate sections are pushed.
//
// Each pass:
//   1. for every point, the radius segment lengthened by the safety Margin (half-length
//      (1 + Margin) s r, so that the result is strictly free rather than just touching) is
//      tested (exactly) against the non-neighbouring segments near it; the nearest hit on
//      each side (signed offset t along n) gives the wanted displacement along n:
//      (1 + Margin) s r - |t| away from a hit on one side, or to the middle of the two hits
//      when both sides are hit. Half of it is taken (the other section pushes back too),
//      capped at MaxStep;
//   2. neighbours are nudged with a linear falloff over Falloff points on each side: a point
//      moves by the weighted sum of the pushes around it, divided by their total weight where
//      that exceeds 1, so the skeleton bends smoothly instead of forming spikes;
//   3. the moves are applied one point at a time; a move that would create an intersection, or
//      stretch or shrink one of the point's segments by more than MaxStretch relative to its
//      length before spacing, is retried at half and otherwise undone (so no new intersection
//      can occur and the layout cannot run away).
// Passes repeat until no radius segment is hit (deficit below Tolerance), no move was made, or
// MaxPasses. The chain smooths afterwards (tubemapSmooth.h).
//
// Clearance (reported): for point i and a non-neighbouring segment j, distance(p_i, segment j)
// / (r_i + r(j)), r(j) interpolated at the closest point; MinClearance is the minimum over all
// such pairs. 1 means the tubes of radius r just touch; the paper's criterion (radius segments
// free) needs about 0.5. Values are computed up to ClearanceCap (2): pairs farther apart than
// 2 (r_i + r_max) are not searched, and a result equal to the cap means "at least 2". Points
// with r_i + r(j) = 0 are ignored; with no radius at all MinClearance is +infinity.
#ifndef tubemapSpacing_h
#define tubemapSpacing_h

#include "tubemapError.h"
#include "tubemapSkeletonTypes.h"

namespace tubemap
{
struct SpacingOptions
{
  double RadiusScale = 1.0;   // s: half-length of the radius segment in radii
  double DefaultRadius = 0.0; // mm, used when the skeleton has no radii (0: nothing to space)
  double NeighbourArcFactor = 1.5707963267948966; // pi/2
  int MaxPasses = 200;
  double Margin = 0.05;       // relative safety margin on the radius segment
  double MaxStep = 0.5;       // mm, largest move of a point in one pass
  double MaxStretch = 1.0;    // segments stay within [1/(1+x), 1+x] of their length
  int Falloff = 4;            // points nudged on each side
  double Tolerance = 1e-3;    // mm, deficits below this are ignored
};

struct SpacingReport
{
  int Passes = 0;
  Index MovesApplied = 0;
  Index MovesUndone = 0;        // refused because they would have created an intersection
  Index ViolationsBefore = 0;   // points whose radius segment hits a non-neighbouring section
  Index ViolationsAfter = 0;
  double MinClearanceBefore = 0.0;
  double MinClearanceAfter = 0.0;
  double LengthBefore = 0.0;
  double LengthAfter = 0.0;
};

constexpr double ClearanceCap = 2.0;

// OriginalIndex and Radius are copied, ArcLength recomputed. Throws tubemap::Error for an
// invalid skeleton or options; tubemap::Aborted when `progress` says stop.
Skeleton2 Space(const Skeleton2& input, const SpacingOptions& options = {},
  SpacingReport* report = nullptr, const ProgressCallback& progress = {});

// MinClearance as defined above (radius: the skeleton's, else defaultRadius). `where`, when
// given, receives the point index of the minimum (-1 if none).
double MinClearance(const Skeleton2& skeleton, double defaultRadius = 0.0,
  double neighbourArcFactor = 1.5707963267948966, Index* where = nullptr);

// Number of points whose radius segment (half-length radiusScale * r) meets a
// non-neighbouring segment.
Index RadiusSegmentViolations(const Skeleton2& skeleton, double radiusScale = 1.0,
  double defaultRadius = 0.0, double neighbourArcFactor = 1.5707963267948966);
}

#endif
