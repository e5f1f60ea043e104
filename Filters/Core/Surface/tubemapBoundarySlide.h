// SPDX-License-Identifier: BSD-3-Clause
// The boundary matched to the surface's own conformal coordinate (ours, issue 21; not in the
// paper): a width factor for the ribbon and a bounded slide of the boundary correspondence.
//
// Why: the paper gives each cut-path vertex one skeleton position (section 4.2, by 3D nearness
// and arc length), and the harmonic map between the two rectangles (5.2) must then carry
// surface boundary vertex i from its place on D1 to polygon vertex i's place on D2. Along the
// strip those places drift apart where the surface's conformal coordinate and the target's
// disagree, and the map takes the drift up as a stretch along or across the skeleton (real
// colon at k = pi: mean |mu| 0.18 (20k faces), 0.20 (100k); the surface's own rectangle map
// has 0.05). Measured on the real colon, the drift is: (a) at the ends, the closed mesh's caps
// down to the one-face holes take a conformal length the ribbon's straight ends do not have
// (+35 .. +90 mm within the first few cm, more on the finer mesh, whose holes are smaller);
// (b) steps of up to 70 mm within a few cm at narrowings (haustral folds, a stricture), where
// the ribbon, whose radius is averaged over +-k r / 2 for k > 1, stays wide; (c) the two sides
// of D1 are sheared against those of D2 by up to 30 mm.
//
// Coordinates: s1_i = x of loop vertex i in D1 / W1 and s2_i = x of polygon vertex i in D2 /
// W2, both in [0, 1] along the strip; per side, T2 = the piecewise-linear map s2 -> t through
// that side's cut-path vertices (the target's coordinate as a function of the skeleton
// position; it barely depends on which positions sample the ribbon); the wanted slide of a
// vertex is delta_i = arc(T2(s1_i)) - arc(t_i), mm along the 3D centerline.
//
// ConformalWidthFactor (for (b)): per skeleton point j, the ratio of the surface's and the
// target's coordinate rates over +-WindowRadii r_j of arc, q_j = (ds1 / ds2), the geometric
// mean of the two sides; the factor is 1 / q_j, capped to [1 / MaxFactor, MaxFactor]. The
// ribbon's width times it makes the target's conformal length follow the surface's (a strip's
// conformal rate is inversely proportional to its width). The window of one circumference
// each way (2 pi) measured best on the real colon (pi: mean |mu| 0.124 / 0.183 on 20k / 100k,
// 2 pi: 0.111 / 0.141, 4 pi: 0.116 / 0.145, with the slide at one radius); where the factor
// widens, the placement still shrinks what does not fit the room the spacing made.
//
// SlideBoundaryParameters (for (a), (c) and what the width leaves): each cut-path vertex's
// skeleton parameter moves by at most B_i = MaxSlideRadii x the local radius of arc length.
// The drift left, rest = delta - slide, is chosen COMMON to both sides where they share their
// parameters (SliceSurface's duplicates do): a common rest is a translation along the strip,
// while different rests on the two sides shear it across its height (a circumference), which
// costs more; of the common rests the bound allows, [max_s(delta_s - B), min_s(delta_s + B)],
// the one nearest 0 (where that interval is empty, the mean of the two deltas, and each side's
// slide is then clamped to its bound). Unpaired sides: each rest is delta clamped to +-B.
// Measured on the real colon (20k / 100k, k = pi, B = r, no width factor): each side clamped
// on its own 0.138 / 0.194; common rest 0.140 / 0.165; the least-rate drift within the bound
// (a taut string through delta +- B) was worse, 0.159 / 0.169 (mean |mu| is an area mean: the
// distortion the bound cannot remove does better concentrated than spread along the strip).
// Order: the slid arc lengths are then clamped to [lo_i, hi_i], lo_i = max over the side's
// vertices j at or before i (by t) of arc(t_j) - B_j, hi_i = min over j at or after i of
// arc(t_j) + B_j (both contain arc(t_i) and are non-decreasing in t), made non-decreasing by a
// running maximum (which stays in [lo_i, hi_i]), and blended with the vertex's own position,
// a'_i = a_i + (1 - Keep) (that - a_i): a convex mix of a non-decreasing and a strictly
// increasing sequence, so the parameters stay STRICTLY increasing along each side wherever the
// input's were, and every slide is still at most B_i. The result's parameter is arc^-1(a'_i).
// The two ends of each side (its first and last cut-path vertices, the corners at the skeleton's
// ends) keep their parameters; hole vertices (not on the path) are not moved (the placement puts
// them between their neighbours). MaxSlideRadii = 0 returns the parameters unchanged.
//
// Failure modes (tubemap::Error): sizes that do not match, fewer than 2 skeleton points, a
// non-finite or negative MaxSlideRadii or Keep outside [0, 1), a window <= 0 or a MaxFactor
// < 1, non-finite coordinates, arc lengths that decrease, a radius that is not finite and > 0,
// a parameter outside [0, m - 1], a side with fewer than 2 cut-path vertices, or (width) a
// side whose coordinates do not increase along the skeleton.
#ifndef tubemapBoundarySlide_h
#define tubemapBoundarySlide_h

#include "tubemapBoundaryPlacement.h"

#include <vector>

namespace tubemap
{
struct BoundarySlideOptions
{
  double MaxSlideRadii = 0.0; // bound of each slide in local radii (0: no slide)
  double Keep = 0.1;          // fraction of the slide not taken, in [0, 1): keeps strict order
};

struct BoundarySlide
{
  std::vector<double> Parameter; // per loop vertex: the new fractional skeleton index
  double MaxSlide = 0.0;         // mm along the 3D centerline, over cut-path vertices
  double MeanSlide = 0.0;        // mm
  Index BoundedVertices = 0;     // cut-path vertices that did not get their whole delta
  // Mean over the cut-path vertices of |arc(T2(s1_i)) - arc(t)|, mm: the slide each vertex
  // would need (before, t = the input's) and what is left of it (after, t = the result's).
  double MeanDriftBefore = 0.0;
  double MeanDriftAfter = 0.0;
  // The ribbon's width factors the pipeline applied before the slide (1 when none).
  double MinWidthFactor = 1.0;
  double MaxWidthFactor = 1.0;
  // Set by the pipeline: 0 applied; 1 the slid polygon could not be placed, the width-matched
  // one is kept; 2 neither could, the paper's polygon is kept (its factors then 1).
  int Fallback = 0;
};

// loop: the placement's loop (its Parameter is what the placement that gave targetCoordinate
// used); surfaceCoordinate, targetCoordinate: per loop vertex, s1 and s2 (only cut-path vertices
// are read); skeletonArcLength: per skeleton point, mm along the 3D centerline
// (non-decreasing); skeletonRadius: per skeleton point, mm (the measured radius, not k r).
BoundarySlide SlideBoundaryParameters(const BoundaryLoopInput& loop,
  const std::vector<double>& surfaceCoordinate, const std::vector<double>& targetCoordinate,
  const std::vector<double>& skeletonArcLength, const std::vector<double>& skeletonRadius,
  const BoundarySlideOptions& options);

struct ConformalWidthOptions
{
  double WindowRadii = 6.283185307179586; // half-window in local radii (one circumference)
  double MaxFactor = 2.0;                 // factors in [1 / MaxFactor, MaxFactor]
};

// Per skeleton point, the factor for the ribbon's width (see above); the same inputs as
// SlideBoundaryParameters.
std::vector<double> ConformalWidthFactor(const BoundaryLoopInput& loop,
  const std::vector<double>& surfaceCoordinate, const std::vector<double>& targetCoordinate,
  const std::vector<double>& skeletonArcLength, const std::vector<double>& skeletonRadius,
  const ConformalWidthOptions& options = {});
}

#endif
