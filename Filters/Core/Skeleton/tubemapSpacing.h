// SPDX-License-Identifier: BSD-3-Clause
// Spacing (paper section 3.4): move the skeleton's sections apart so that the tubes around
// them (radius r per point) have room in the plane, without ever creating a self-intersection.
//
// The paper asks only that the radius segment of every point, from p - n r to p + n r (n the
// unit normal), crosses no other section. That leaves two sections as close as max(r_i, r_j):
// the ribbons of the boundary placement (4.4, r on each side) then overlap and have to be
// pinched. We therefore space in two stages.
//
// Neighbours. Points i and j are neighbours (never pushed apart) when their arc-length distance
// |s_i - s_j| (along the INPUT skeleton) is at most NeighbourArcFactor * (r_i + r_j). With the
// default factor pi/2 and equal radii this is half a turn of a circle of radius r: a bend whose
// curvature radius is at least about 1.1 r keeps the legs Clearance * 2r apart, so bends are
// left alone and only genuinely separate sections are pushed. This is the same rule as the
// boundary placement's "other sections" room limit (tubemapBoundaryPlacement.h).
//
// Stage 1, separation (ours; Clearance > 0). Goal: every non-neighbouring pair of POINTS at
// distance >= Clearance * (r_i + r_j). Default Clearance 1.15: the boundary placement uses 0.9 of
// the room, so it needs 1 / 0.9 = 1.11; the rest is a margin for the smoothing that follows.
// Iterative relaxation, each pass:
//   1. all non-neighbouring pairs closer than the goal are found with a uniform point grid (cell
//      = Clearance * 2 x the median radius; near-linear, not quadratic); each pair pushes both
//      points apart along the line joining them by half its deficit, projected on each point's
//      normal (tangential pushes only stretch or fold the chain); a point takes the
//      deficit-weighted mean of its pushes;
//   2. falloff: every push is spread over the points within +-F_i = FalloffRadii x r_i / (mean
//      segment) points (2..400) with a raised-cosine weight, so a section moves as a whole (a
//      smooth bulge 2.5 radii wide on each side, whose curvature stays below 1 / r) instead of
//      forming a dent; where pushes overlap, the sum is scaled by min(1, largest push / sum of
//      the weighted push magnitudes) (equal pushes: divided by the sum of the weights past 1;
//      continuous when a point starts or stops being pushed);
//   3. the move field is smoothed along the chain (FieldSmoothing [1/4, 1/2, 1/4] steps) and
//      capped at SeparationStep x the mean segment length;
//   4. moves are applied one point at a time; a move that would create an intersection (exact
//      test, tubemapSelfIntersections.h) is retried at half and otherwise undone;
//   5. bending: up to BendingIterations sweeps of a Laplacian step 0.25 at the points whose
//      radius of curvature is below Clearance x r (the boundary's curvature room limit needs
//      r / 0.9) or which turn by more than 90 degrees, each move checked;
//   6. length: LengthSweeps Gauss-Seidel sweeps of the segment-length constraints, one-sided:
//      a segment longer than its input length (by more than 1e-4) is pulled back, both ends
//      moving, checked; a shorter one is left alone (a string, not a rod). Only one sweep by
//      default: more force the length back into compressed places as zig-zags, which the
//      chain's smoothing then removes anyway (measured: more shrink of the boundary, same
//      length).
// Invariance (issue 9): the rules above are scale-free, and the relaxation does not amplify
// round-off, so a rotated, translated or rescaled skeleton (radii alike) is spaced alike to
// round-off (phantom: 3e-14 of the extent after 77 passes; the test's hairpin and serpentine
// 1e-14). Before, the length sweep also pushed compressed segments apart: a compressed stretch
// then buckles one way or the other as round-off decides, and a 40 degree rotation of the input
// grew from 1e-14 to 1e-3 of the extent within 20 passes (the map then differed by 1e-2). The
// move field was normalised by the summed weights of the pushing points, which jumps when a
// point starts to push; it is now continuous there. The bending rule is an on/off threshold,
// but a full step overshoots it (the turn drops by a quarter or more), so points are not left
// near it; a weight ramping in with the excess was tried: continuous, but a ramp over 0.05-0.3
// of the excess amplified round-off by ~5 per pass, and over 1.0 the real colon's boundary
// shrank to 0.80 (target triangulation 6 degrees).
// Passes repeat until the worst relative deficit 1 - d / (Clearance (r_i + r_j)) is below
// SeparationTolerance, it has not improved by 1 % for 25 passes (stuck: the goal is impossible
// there, or blocked by the intersection check), or SeparationPasses. Where the goal cannot be
// met, the boundary placement's local shrink remains the safety net.
// Cost of the choice: separating sections shortens the chain (bends smoothed, compressed
// stretches), typically 4-6 % on the phantom and the colon at r = 8 mm; the chain restores the
// total length exactly by a uniform scaling (tubemapSkeletonLayout.h), so the local scale of
// the 2D skeleton then differs from the 3D one by that much (MaxSegmentStretch reports the worst
// segment before that scaling).
//
// Stage 2 (the paper's criterion, always run): for every point, the radius segment lengthened
// by the safety Margin (half-length (1 + Margin) s r, s = RadiusScale) is tested exactly against
// the non-neighbouring segments; the nearest hit on each side gives the wanted displacement
// along n (half taken, the other section pushes back too, capped at MaxStep mean segment
// lengths, falloff over
// Falloff points, moves checked for intersections and for stretching a segment beyond
// MaxStretch of its length). After stage 1 with Clearance >= 1 it normally has nothing to do.
//
// Ribbon width (RibbonWidthFactor k, issue 21): the boundary placement's ribbon is k r wide on
// each side (tubemapBoundaryPlacement.h), so every rule above takes k r_i as the radius (goal
// distance Clearance k (r_i + r_j), neighbours within NeighbourArcFactor k (r_i + r_j), falloff
// FalloffRadii k r_i, stage 2's radius segments); the output's Radius stays the input's. k = 1
// (default) is the paper's ribbon, bit-identical to before; range [1, pi], else tubemap::Error.
// The report's clearances and separations are then in units of k (r_i + r_j).
//
// Spacing never creates an intersection: every point move is checked exactly.
//
// Clearance (reported): for point i and a non-neighbouring segment j, distance(p_i, segment j)
// / (r_i + r(j)), r(j) interpolated at the closest point; MinClearance is the minimum over all
// such pairs (neighbours here by the CURRENT 2D arc length). 1 means the tubes just touch.
// Values are computed up to ClearanceCap (2): pairs farther apart than 2 (r_i + r_max) are not
// searched, and a result equal to the cap means "at least 2". Points with r_i + r(j) = 0 are
// ignored; with no radius at all MinClearance is +infinity. MinPointSeparation is the same with
// point-to-point distances (what stage 1 and the boundary placement use).
#ifndef tubemapSpacing_h
#define tubemapSpacing_h

#include "tubemapError.h"
#include "tubemapSkeletonTypes.h"

namespace tubemap
{
struct SpacingOptions
{
  double RadiusScale = 1.0;   // s: half-length of the radius segment in radii (stage 2)
  double DefaultRadius = 0.0; // mm, used when the skeleton has no radii (0: nothing to space)
  double NeighbourArcFactor = 1.5707963267948966; // pi/2
  double RibbonWidthFactor = 1.0; // k: radii taken k times, in [1, pi] (see above)

  // Stage 1 (separation).
  double Clearance = 1.15;         // goal distance in units of r_i + r_j; 0 skips stage 1
  int SeparationPasses = 1000;     // at most
  double SeparationStep = 0.5;     // largest move per pass, in mean segment lengths
  double SeparationTolerance = 0.002; // relative deficit 1 - d / (Clearance (r_i + r_j))
  double FalloffRadii = 2.5;        // falloff half-width in radii (step 2)
  int FieldSmoothing = 4;          // smoothing steps of the move field (step 3)
  bool Bending = true;             // step 5
  int BendingIterations = 12;      // Laplacian sweeps per pass (step 5)
  int LengthSweeps = 1;            // constraint sweeps per pass (step 6)

  // Stage 2 (radius segments).
  int MaxPasses = 200;
  double Margin = 0.05;       // relative safety margin on the radius segment
  double MaxStep = 0.5;       // largest move of a point in one pass, in mean segment lengths
  double MaxStretch = 1.0;    // segments stay within [1/(1+x), 1+x] of their length
  int Falloff = 4;            // points nudged on each side
  double Tolerance = 1e-3;    // deficits below this are ignored, in mean segment lengths
};

struct SpacingReport
{
  int Passes = 0;               // stage 2
  Index MovesApplied = 0;       // both stages
  Index MovesUndone = 0;        // refused because they would have created an intersection
  Index ViolationsBefore = 0;   // points whose radius segment hits a non-neighbouring section
  Index ViolationsAfter = 0;
  double MinClearanceBefore = 0.0;
  double MinClearanceAfter = 0.0;
  double LengthBefore = 0.0;
  double LengthAfter = 0.0;
  // Stage 1.
  int SeparationPasses = 0;
  double SeparationBefore = 0.0; // MinPointSeparation of the input (capped at ClearanceCap)
  double SeparationAfter = 0.0;
  Index ClosePairsBefore = 0;    // non-neighbouring point pairs closer than the goal
  Index ClosePairsAfter = 0;
  double MaxSegmentStretch = 0.0; // max |l / l_input - 1| over segments after spacing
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

// Minimum over non-neighbouring point pairs of |p_i - p_j| / (r_i + r_j), capped at
// ClearanceCap (+infinity without radius). `closePairs`, when given, receives the number of
// such pairs with a ratio below `goal`.
double MinPointSeparation(const Skeleton2& skeleton, double defaultRadius = 0.0,
  double neighbourArcFactor = 1.5707963267948966, double goal = 1.0,
  Index* closePairs = nullptr);

// Number of points whose radius segment (half-length radiusScale * r) meets a
// non-neighbouring segment.
Index RadiusSegmentViolations(const Skeleton2& skeleton, double radiusScale = 1.0,
  double defaultRadius = 0.0, double neighbourArcFactor = 1.5707963267948966);
}

#endif
