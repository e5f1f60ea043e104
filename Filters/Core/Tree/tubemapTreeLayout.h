// SPDX-License-Identifier: BSD-3-Clause
// The 2D layout of a centerline tree (issue 25): the single tube's skeleton steps (paper
// section 3) per segment, then the segments placed around their junctions without crossings.
//
//   1. PROJECTION and LENGTHENING per segment (tubemapProjection.h, tubemapLengthen.h): every
//      segment keeps its projected directions and takes its 3D chord lengths. Each segment is
//      then translated so that it starts where its parent ends, i.e. each child subtree is
//      carried rigidly; this equals lengthening every root-to-end path as one tube, so the
//      junction angles are the projected ones.
//   2. Each segment that crosses ITSELF is untangled as a single tube (tubemapUntangle.h) and
//      scaled about its first point back to its 3D length (a similarity keeps it simple).
//   3. PLACEMENT, parents first (breadth first): a segment is tested against every segment
//      placed before it (exact predicates, tubemapPredicates2D.h). Rules: segments that share
//      a node (parent and child, siblings, two segments at the root) may meet only in that
//      node: their two edges at the node must not overlap beyond it, no other pair of their
//      edges may touch; beyond 3 x Clearance of arc length from the shared node they must also
//      be Clearance apart. Segments that share no node must not touch and must be Clearance
//      apart. A segment that fails is rotated, with its whole subtree, about its start node by
//      the smallest angle that passes (AngleStep, +, -, 2 AngleStep, ... up to 180 degrees);
//      if no angle passes, its turning angles are shrunk (x 0.5, then 0: a straight segment;
//      chord lengths kept) and the rotations tried again. If even the straight segment finds
//      no angle (its parent's end lies deep in a coil), the whole placement starts again with
//      EVERY segment's turning angles multiplied by a global factor 0.7, 0.5, 0.35, 0.2, 0.1, 0
//      (GlobalUnbend reports the one used; junction angles are not scaled).
//      Step 3 stops at a work budget (WorkBudget), which bounds the time on any input.
//   4. FALLBACK when the placement fails at every global factor or hits the budget: the FAN layout,
//      provably free of intersections. Every segment s owns an angular interval I_s narrower than
//      pi (0.9 pi at most); the children of s share I_s in disjoint sub-intervals (in proportion to
//      their branch ends, in their cyclic order of step 1, with gaps of 10 %). Each segment's
//      turning angles are scaled down just enough that all its edge directions lie in I_s (scale
//      min(1, |I_s| / range of its cumulative turning), centred in I_s): a segment whose edge
//      directions span less than pi is monotone along the middle direction, so it is simple. By
//      induction the subtree of s lies in the closed convex cone start_s + cone(I_s) (a cone with
//      its apex inside another and directions inside the other's lies inside it); sibling cones
//      meet only in their apex; s itself lies in end_s - cone(I_s), which meets its children's
//      cones end_s + cone(I_c) only in end_s because I_s is narrower than pi. The fan keeps the
//      lengths, the cyclic order and part of the shapes; Clearance is not guaranteed there
//      (MinClearance reports what it reached). Not needed by the 2000 random trees of the test and
//      benchmark, nor by the benchmark's 1000 at Clearance 2 mm; forced in a test (ForceFan).
// The result is checked with the same exact test over all pairs of segments; a remaining
// intersection throws tubemap::Error (not reached in the tests).
//
// Lengths: every 2D segment has its 3D segment's length (to rounding: relative ~1e-15), and
// one point per 3D point; the chords equal the 3D ones except where untangling (step 2)
// changed them. Junction angles are measured between the parent's direction into the node
// and the child's direction out of it, each the chord over min(AngleArc, half the segment)
// of arc length; at the root the reference is the reverse of its first segment's direction.
#ifndef tubemapTreeLayout_h
#define tubemapTreeLayout_h

#include "tubemapCenterlineTree.h"
#include "tubemapPatientOrientation.h"
#include "tubemapSkeletonTypes.h"
#include "tubemapUntangle.h"

#include <vector>

namespace tubemap
{
struct TreeLayoutOptions
{
  ViewPlane View = SupineViewPlane();
  double Clearance = 0.0;               // mm, >= 0 (see step 3)
  double AngleStep = 0.04363323129985824; // radians (2.5 degrees), in (0, pi/2]
  double AngleArc = 5.0;                // mm, > 0: arc over which branch directions are taken
  UntangleOptions Untangle;             // for the segments that cross themselves
  bool ForceFan = false;                // use the fan layout directly (tests)
  // Bound on step 3's work (edge pairs tested, summed over all tries and global factors);
  // past it the fan is used. 0: automatic, 64000 n + 2e8 for n points (about 1-2 s).
  Index WorkBudget = 0;
};

struct TreeJunctionAngle
{
  Index Node = 0;          // the junction
  Index Segment = 0;       // the child segment whose angle this is
  double Angle3D = 0.0;    // radians, in [0, pi]
  double Angle2DBefore = 0.0; // after lengthening (= the projection's)
  double Angle2DAfter = 0.0;  // in the final layout
};

struct TreeLayoutReport
{
  Index LengthenedIntersections = 0; // pairs of crossing edges after step 1 (all segments)
  Index SegmentsUntangled = 0;   // segments that crossed themselves (step 2)
  Index Rotated = 0;             // segments placed at a non-zero rotation
  Index Straightened = 0;        // segments whose turning angles were shrunk on their own
                                 // (step 3's x 0.5 or 0, beyond the global factor)
  double GlobalUnbend = 1.0;     // the factor every turning angle was multiplied by (step 3)
  bool Fan = false;              // the fallback was used
  bool HitWorkBudget = false;    // step 3 stopped at the work budget (then Fan is true)
  Index PlacementWork = 0;       // edge pairs tested by step 3
  double MinClearance = 0.0;     // mm, least distance between segments sharing no node
                                 // (infinity when every pair shares one)
  std::vector<TreeJunctionAngle> Angles; // one per child segment of every junction
  double MeanAngleChange = 0.0;  // mean |Angle2DAfter - Angle2DBefore| (radians)
  double MeanAngleChange3D = 0.0; // mean |Angle2DAfter - Angle3D|
};

struct TreeLayout
{
  // One per tree segment, in the tree's order, with as many points: Points, ArcLength (2D,
  // from the segment's start), Radius (copied), OriginalIndex (point index in the segment).
  std::vector<Skeleton2> Segments;
  std::vector<Vec2, Eigen::aligned_allocator<Vec2>> Nodes; // 2D node positions
};

// Throws tubemap::Error for an invalid tree (ValidateCenterlineTree), view plane or option.
TreeLayout ComputeTreeLayout(const CenterlineTree& tree, const TreeLayoutOptions& options = {},
  TreeLayoutReport* report = nullptr);

// Angle in [0, pi] between the parent's direction into the node and the child's out of it, as
// documented above, for any per-segment polylines laid out like the tree (2D or 3D).
double JunctionAngle2D(const CenterlineTree& tree, const std::vector<Polyline2>& segments,
  Index child, double angleArc);
double JunctionAngle3D(const CenterlineTree& tree, Index child, double angleArc);
}

#endif
