// SPDX-License-Identifier: BSD-3-Clause
// Does the centerline belong to the surface? A check run before the map (paper sections 3-4
// assume a skeleton inside the tube, from one end to the other). Without it a centerline of
// another patient, one in other units or another frame, one that leaves through the wall or one
// that covers only part of the tube is mapped anyway: the slicing, correspondence and boundary
// then produce a silently wrong map, a misleading error from a later stage, or no end at all.
//
// CheckCenterlineUnits(mesh, centerline) compares the two bounding boxes: a centerline whose
// diagonal is more than MaxExtentRatio times its surface's, or less than 1/500 of it, is refused,
// and named as a unit mismatch when the ratio is within 25 % of 10, 25.4 or 1000 (cm, inch, m
// against mm; a smaller centerline only for 1000: a short one is left to the coverage check).
//
// CheckCenterlineFit(closedMesh, centerline) samples the centerline every Step (default: its
// length / 4000, at most 1 mm) and measures, independently of the later stages:
//   - inside: each sample is inside the closed surface when rays along +x, +y and +z cross the
//     surface an odd number of times (majority of the three; the rays' feet are moved by 1e-9 of
//     the mesh's extent in an irrational direction, so a ray practically never meets an edge or
//     a vertex exactly, and the vote absorbs the rare one that does);
//   - wall distance: the distance to the nearest surface vertex (an upper bound of the distance
//     to the wall, within one edge length);
//   - outside length: samples outside by more than OutsideTolerance x the median wall distance of
//     the inside samples (the tube's typical radius; tolerates a centerline that grazes the wall
//     in a tight bend, a jitter of a few mm or an offset of half the radius);
//   - coverage: how far the tube reaches past each end of the centerline: the largest outward
//     extent (along the end tangent) of the surface vertices whose nearest sample is the end
//     sample, less the typical radius (an end cap reaches one radius past a centerline that stops
//     at the cap's centre); a straight-line extent, so less than the missing arc where the tube
//     bends (the check errs towards accepting); coverage = length / (length + both overhangs);
//   - order: the median length of the input's segments against the median distance of each
//     input point to its nearest other point; far apart (> MaxSegmentToNeighbour) means the
//     points are not in order along the curve.
// Trimming: when the samples outside are only end tails (a centerline run on past the caps, or
// extracted up to the image border) of together at most MaxTrimFraction of the length, they are
// not refused but reported in TrimStart / TrimEnd (mm from each end), the rest is checked as the
// centerline, and the pipeline maps with TrimCenterline's result (the CLI reports the trim).
// Retraced ends: an end that turns back into the tube it came along (a cusp, which a
// skeletonization leaves at a blunt end: the map folds there) is trimmed back to the turning
// point, found as the run of end samples within half a typical radius of samples more than
// one radius away along the curve (so retraces longer than half a radius are found; RetracedStart /
// RetracedEnd, included in TrimStart /
// TrimEnd); more than MaxTrimFraction trimmed in all is refused.
// Refusal rules (Problem non-empty; the pipeline throws it): the points are out of order;
// OutsideFraction > MaxOutsideFraction (without a trim); Coverage < MinCoverage. The likely cause is named when it
// is visible: a centerline that fits when mirrored in x and y (RAS against LPS coordinates), most
// of it outside (another patient or frame), out of order, too short.
// Cost: O(n log n) in the mesh and samples; 0.03 s for the 100k-face colon and its 1,375-point
// midline (Release, 2 cores).
#ifndef tubemapCenterlineFit_h
#define tubemapCenterlineFit_h

#include "tubemapPolylineOrder.h"
#include "tubemapTypes.h"

#include <string>
#include <vector>

namespace tubemap
{
struct CenterlineFitOptions
{
  double Step = 0;                    // mm between samples; 0: length / 4000, at most 1 mm
  double OutsideTolerance = 0.25;     // x the median wall distance (typical radius)
  double MaxOutsideFraction = 0.05;   // of the centerline's length, outside the surface
  double MinCoverage = 0.8;           // centerline length / (length + overhangs)
  double MaxSegmentToNeighbour = MaxSegmentToNeighbourRatio; // tubemapPolylineOrder.h
  double MaxExtentRatio = 5.0;        // CheckCenterlineUnits: bounding-box diagonals' ratio
  double MaxRadiusRatio = 4.0;        // CheckRadiusUnits: median radius / typical radius, or back
  double MaxTrimFraction = 0.25;      // of the length: end tails outside that may be trimmed
};

struct CenterlineFit
{
  double Length = 0;              // of the centerline, mm
  Index Samples = 0;
  double InsideFraction = 0;      // of the samples
  double OutsideLength = 0;       // mm outside by more than the tolerance
  double OutsideFraction = 0;     // OutsideLength / Length
  double MaxOutsideDistance = 0;  // mm, the largest wall distance of an outside sample
  double OutsideFrom = -1, OutsideTo = -1; // arc-length range (mm) of the outside samples
  double TrimStart = 0, TrimEnd = 0; // mm to trim at each end (outside tails and retraced ends)
  double RetracedStart = 0, RetracedEnd = 0; // mm of that which turn back on themselves
  double TypicalRadius = 0;       // median wall distance of the inside samples, mm
  double OverhangStart = 0;       // mm of tube past the first point
  double OverhangEnd = 0;         // mm of tube past the last point
  double Coverage = 1;            // Length / (Length + OverhangStart + OverhangEnd)
  double SegmentToNeighbour = 1;  // median segment / median nearest-neighbour distance
  bool FitsMirrored = false;      // (-x, -y, z) would fit (RAS against LPS)
  std::string Problem;            // empty: the centerline fits
};

// Empty when the extents agree; otherwise the message naming the mismatch.
std::string CheckCenterlineUnits(
  const TriMesh& mesh, const Polyline3& centerline, const CenterlineFitOptions& options = {});

// A radius array given with the centerline (VMTK's MaximumInscribedSphereRadius, a phantom's
// Radius) against the surface: its median over the positive finite values against the fit's
// TypicalRadius (the median wall distance). An inscribed radius is at most the wall distance and
// rarely below half of it, so a ratio beyond MaxRadiusRatio either way is an array in other units
// than the points (points scaled to metres, the array left in mm: the spacing and the ribbon
// would use radii 1000 times the tube's and fold the map); named as a unit factor when within
// 25 % of 10, 25.4 or 1000. Empty when it agrees, or when there is no radius or no typical radius.
std::string CheckRadiusUnits(const std::vector<double>& radius, double typicalRadius,
  const CenterlineFitOptions& options = {});

// closedMesh: closed, consistently oriented (validated); centerline: >= 2 points.
CenterlineFit CheckCenterlineFit(const TriMesh& closedMesh, const Polyline3& centerline,
  const CenterlineFitOptions& options = {});
}

namespace tubemap
{
// Rough centerlines (a voxel skeleton's staircase, a jittered or noisy trace): the zigzag inflates
// the arc length (the map's length and every skeleton position along it) and folds the map.
// A centerline is rough when 10 binomial smoothing passes ((p[i-1] + 2 p[i] + p[i+1]) / 4, ends
// fixed) shorten it by more than RoughLengthExcess; it is then smoothed by such passes until one
// shortens it by less than 0.2 % (at most MaxPasses). A smooth centerline, however curved, loses
// far less than that (0.01 % for the real colon's midline) and is returned unchanged.
struct CenterlineSmoothing
{
  int Passes = 0;             // 0: not rough, unchanged
  double LengthBefore = 0;    // mm
  double LengthAfter = 0;     // mm
};
CenterlineSmoothing SmoothRoughCenterline(Polyline3& centerline, double roughLengthExcess = 0.1,
  int maxPasses = 200);

// The part of `centerline` between arc lengths from and to (mm from its first point), ends
// interpolated; `radius` (one per point, or empty) is trimmed alike.
Polyline3 TrimCenterline(const Polyline3& centerline, std::vector<double>& radius, double from,
  double to);

// The centerline step of the pipeline (ComputeContextPreservingMap and vtkTubeMapCenterlineFit
// run it): with checkUnits, CheckCenterlineUnits first; then CheckCenterlineFit, whose problem
// throws tubemap::Error("centerline: " + problem), and CheckRadiusUnits (always: the ratio does
// not depend on the frame), whose problem throws alike; end tails outside the surface trimmed
// (TrimCenterline, the radius alike; fewer than 3 points left throws); and a rough centerline
// smoothed (SmoothRoughCenterline) unless the smoothed one fits worse. Changed says whether
// Points differ from the input (trimmed or smoothed).
struct FittedCenterline
{
  Polyline3 Points;
  std::vector<double> Radius; // one per point, or empty as given
  CenterlineFit Fit;
  CenterlineSmoothing Smoothing;
  bool Changed = false;
};
FittedCenterline FitCenterlineToSurface(const TriMesh& closedMesh, const Polyline3& centerline,
  const std::vector<double>& radius, bool checkUnits = true);
}

#endif
