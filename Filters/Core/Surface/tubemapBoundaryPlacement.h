// SPDX-License-Identifier: BSD-3-Clause
// Boundary position (paper section 4.4, eq. 4): the 2D polygon the sliced surface is mapped
// onto, a ribbon of the skeleton's radius around the 2D skeleton.
//
// For a cut-path vertex with skeleton parameter t (segment k = floor(t), alpha = t - k):
//   p0 = (1 - alpha) S_k + alpha S_k+1,   r = (1 - alpha) r_k f_k + alpha r_k+1 f_k+1,
//   p  = p0 + r d (side 0, M0)   or   p0 - r d (side 1, the duplicates),
// with d the UNIT left normal of the skeleton (the paper's d = (n_y, -n_x), n = p1 - p2, is
// the left normal of the segment, not normalised). Choice: d is interpolated between the unit
// vertex normals N_k, N_k+1 (central-difference tangents) and renormalised, instead of the
// segment's constant normal, so that the ribbon has no kinks at skeleton points (on a straight
// skeleton both are the same). Hole vertices (not on the path) are placed at equal intervals on
// the straight segment between the path vertices before and after them in loop order (the
// paper), which closes each end of the ribbon with a straight edge across the skeleton. That
// edge is made exactly straight in floating point (its ends and step on the grid below), so
// that the exact predicates of the target triangulation see collinear points, not a turn of
// round-off size whose sign a rotated or rescaled input would flip (issue 9).
// Grid: every polygon point is rounded to a binary grid of 2^-24 of the polygon's size (30 nm
// for a colon). The target triangulation's refinement makes discrete choices, so inputs that
// differ by round-off only (rotated, moved or rescaled: 1e-14 .. 2e-13 of the extent) got one
// other Steiner point on the real colon and maps 2.2e-3 of the extent apart; on the grid they
// are the same numbers (unless a coordinate lies within that round-off of a grid line, ~3e-6 per
// coordinate).
// Orientation: with SliceSurface's loop (side 0 traversed from the skeleton's start to its end)
// the polygon runs clockwise in the plane (SignedArea < 0). The 3D loop is counter-clockwise
// seen from outside, so the map is orientation-preserving for the surface seen from INSIDE the
// tube (the lumen, the way the map is rendered). MirrorSides = true puts side 0 at p0 - r d
// instead: the polygon is then counter-clockwise and the map keeps the outward orientation.
//
// Kinks. A ribbon cannot follow a skeleton that turns by nearly pi at one point (untangling
// can leave such spikes and curls) with cut-path vertices a few skeleton points apart. First,
// while some point turns by more than MaxTurningAngle (default pi / 3), all such points and
// their two neighbours on each side get one [1/4, 1/2, 1/4] smoothing step on a copy of the
// skeleton (the placement skeleton), at most 100 sweeps, each accepted only when that skeleton
// stays simple (KinkSmoothingSweeps).
//
// Simplicity. Where the ribbon of one section would overlap another, the radius is shrunk
// locally by a factor f_j in [MinShrinkFactor, 1] per skeleton point instead of hoping that
// smoothing removes the overlap:
//   1. room limits: f_j r_j <= Clearance x (local radius of curvature of the 2D skeleton), so
//      the inner side cannot fold; and for skeleton points j, k farther apart along the skeleton
//      than (pi / 2)(r_j + r_k) (other sections, not neighbours), f_j r_j + f_k r_k <=
//      Clearance x |S_j - S_k|, so their ribbons cannot meet;
//   2. the factors are made smooth without exceeding the limits (a running minimum over
//      +-w points, then a running mean over +-w points; w ~ half the median radius in skeleton
//      points, 2..25);
//   3. the polygon is built and tested with the exact grid-based test of
//      tubemapPolygonSimplicity.h; for every intersecting pair the factors of the skeleton
//      points under both segments (+-w) are multiplied by PassShrink (0.8), down to
//      MinShrinkFactor (0.005: a thinner ribbon only degenerates, its two sides touch);
//      a simple polygon is also tested for fold-backs, side vertices where it turns by more than
//      MaxBoundaryTurn (2 pi / 3; the corners at the holes turn by ~pi / 2 and are not side
//      vertices): a cusp or spike of no width, where a bend's inner offset is tighter than the
//      radius at the scale of a few cut-path vertices (the curvature room limit, measured at
//      the ribbon's scale, lets it through), on which the Ricci flow of the target domain
//      crowds the boundary to nothing (random phantom seeds 178 and 185). The factors under its
//      two segments are shrunk in the same way; fold-backs left after MaxPasses are kept in a
//      simple polygon and counted (FoldBacks);
//   4. where the factors under an intersection are all at MinShrinkFactor, shrinking cannot
//      help: the cut-path vertices are too sparse to follow a kink of the skeleton (their
//      chords cross even at zero radius). There, with SkeletonSmoothing (default), the points
//      of the skeleton used for placement (PlacementSkeleton, a copy) are smoothed locally
//      (three passes of [1/4, 1/2, 1/4] over the window), the paper's "smoothing applied to
//      remove intersections", accepted only when that skeleton stays simple;
//      MaxSkeletonDisplacement reports how far any point moved (kinks included; 0 when no
//      smoothing ran).
//   5. where the factors are at the floor and step 4 did not help either (a section closer to
//      another than the floor allows, or smoothing would tangle the skeleton), the floor is
//      halved, down to 1e-6 (FloorHalvings counts it): while the chords of the ribbon at zero
//      radius are simple, a thin enough ribbon is simple too. With the spacing of the skeleton
//      layout (tubemapSpacing.h) this is rare (2 of the 500 random chain skeletons of the test).
//   Steps 3-5 repeat, at most MaxPasses (200) times.
// Curvature room limit (step 1): the radius of curvature is measured at the scale of the ribbon
// (the net signed turning over windows of up to +-r around the point, divided by their arc
// length), so a kink or a zig-zag a few points long does not pinch the ribbon: the exact test of
// step 3 shrinks where it really overlaps.
// Width (RibbonWidthFactor k, ours; issue 21): the ribbon's half-width is k r instead of the
// paper's r (k = 1, the default, bit-identical to it). The paper's ribbon is 2r wide while the
// wall's circumference is 2 pi r, so the target domain's conformal modulus is about pi times
// the surface rectangle's and the composed map stretches the wall about 3:1 across the skeleton
// (a round polyp appears elongated along it); k = pi makes the ribbon as wide as the wall is
// round, the two moduli then agree and the map is nearly conformal. Every rule below (room
// limits, neighbours, window) sees k r as the radius; InputRadius stays the given radius. The
// skeleton layout's spacing has to leave room for the wider ribbon (SpacingOptions::
// RibbonWidthFactor, the same k), else it is shrunk here. For k > 1 (k = 1 is the paper's
// placement, bit-identical to before) three changes keep the wide ribbon from being shrunk away,
// each measured at k = pi (mean shrink factor, target / surface modulus, mean |mu|):
//   - bends: the curvature room limit of step 1 shrinks only the bend's INNER side (the side of
//     the net turning over the window that sets the limit; the outer side cannot fold), with its
//     own factors smoothed like f (phantom 0.85 -> 0.90, modulus ratio 0.88 -> 0.92);
//   - normals: the tangents are taken over +-h points (h ~ k r / 2 of arc) instead of central
//     differences, so the offset k r does not amplify the skeleton's point-scale wiggles into
//     fold-backs (phantom: shrink 0.93, ratio 1.00, mean |mu| 0.145);
//   - radius: k r is averaged over the same +-h points: the measured radius's point-scale
//     variation (haustra, a coarse mesh), k times larger, made notches and fold-backs that
//     step 3 shrank (real colon: shrink 0.73 -> 0.92, ratio 0.69 -> 0.95, mean |mu| 0.27 ->
//     0.18; h ~ k r / 4 gave 0.89, 0.90, 0.18).
// Radius is the mean of the two sides' half-widths and ShrinkFactor = Radius / (k InputRadius)
// (without the averaging of the radius; a local dip of the radius counts as shrink).
// Valid range [1, pi]; outside it (or not finite) tubemap::Error.
// Parameters: values within 1e-9 of the range outside [0, m - 1] (rounding of the
// correspondence) are clamped to it.
// Failure modes (tubemap::Error): a RibbonWidthFactor outside [1, pi], sizes that do not
// match, fewer than 2 skeleton points or 3 loop vertices, non-finite input, a radius <= 0, a parameter outside [0, m - 1], a 2D skeleton
// that itself self-intersects ("untangle it first"), or a polygon still not simple after
// MaxPasses (the message says when the cut path is too sparse for the skeleton's bends).
#ifndef tubemapBoundaryPlacement_h
#define tubemapBoundaryPlacement_h

#include "tubemapSkeletalCorrespondence.h"
#include "tubemapSurfaceSlicing.h"

#include <vector>

namespace tubemap
{
// The boundary loop as the placement sees it (independent of the mesh).
struct BoundaryLoopInput
{
  std::vector<Index> VertexIds;  // disk vertex ids, in loop order
  std::vector<double> Parameter; // fractional skeleton index per loop vertex
  std::vector<int> Side;         // 0: p0 + r d, 1: p0 - r d
  std::vector<char> OnPath;      // 1: placed by eq. 4; 0: hole vertex, placed between neighbours
};

// The loop of a sliced surface with its correspondence.
BoundaryLoopInput MakeBoundaryLoopInput(
  const SlicedSurface& sliced, const SkeletalCorrespondence& correspondence);

struct BoundaryOptions
{
  double RibbonWidthFactor = 1.0; // k: half-width k r, in [1, pi] (tubemapRibbonWidth.h)
  bool LimitRadius = true;      // step 1 (room limits); step 3 always runs
  double Clearance = 0.9;       // fraction of the available room used, (0, 1]
  int MaxPasses = 200;
  double PassShrink = 0.8;      // in (0, 1)
  double MinShrinkFactor = 0.005; // floor of the factors (lowered by step 5 where stuck)
  double MaxTurningAngle = 1.0471975511965976; // radians (pi / 3); >= pi disables
  double MaxBoundaryTurn = 2.0943951023931957;  // radians (2 pi / 3): fold-backs, step 3; >= pi disables
  bool SkeletonSmoothing = true; // step 4
  int Window = 0;               // w in skeleton points; <= 0 chooses it (see above)
  bool MirrorSides = false;     // side 0 at p0 - r d (counter-clockwise polygon)
};

struct BoundaryPolygon
{
  Polyline2 Points;             // one per loop vertex, same order as the loop
  std::vector<Index> VertexIds; // disk vertex ids (index into the sliced mesh's points)
  std::vector<double> InputRadius;  // per skeleton point, mm (the radius given)
  std::vector<double> Radius;       // the ribbon's (mean) half-width after shrinking, mm
  std::vector<double> ShrinkFactor; // Radius / (k InputRadius), in (0, 1]
  double MinShrinkFactor = 1.0;     // strongest local shrink (1 = none)
  double MeanShrinkFactor = 1.0;    // mean over skeleton points
  Index ShrunkPoints = 0;           // skeleton points with a factor < 1
  int Passes = 0;                   // step-3 passes that needed a further shrink
  int KinkSmoothingSweeps = 0;      // kink smoothing sweeps accepted
  int SkeletonSmoothingRounds = 0;  // step-4 local smoothings accepted
  int FloorHalvings = 0;            // step-5 floor halvings
  Index FoldBacks = 0;              // side vertices left turning by more than MaxBoundaryTurn (0 expected)
  double MaxSkeletonDisplacement = 0.0; // mm, largest move of a placement-skeleton point
  Polyline2 PlacementSkeleton;      // the skeleton the ribbon was built around
  double SignedArea = 0.0;          // mm^2, < 0 for SliceSurface's loop (clockwise)
  double GridQuantum = 0.0;         // mm, the grid every point is on (~2^-24 of the size)
};

BoundaryPolygon PlaceBoundary(const Polyline2& skeleton2D, const std::vector<double>& radius,
  const BoundaryLoopInput& loop, const BoundaryOptions& options = {});
}

#endif
