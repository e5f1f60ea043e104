// SPDX-License-Identifier: BSD-3-Clause
// Centerline of a tubular lumen mask: a penalized minimal voxel path between the lumen's two
// ends, smoothed and resampled, with the local radius (VTK-free, ITK-free;
// vtkTubeMapCenterlineExtraction wraps it).
//
// Method:
//   1. D = distance from boundary (DFB): the exact Euclidean distance, mm, from each lumen voxel
//      centre to the nearest non-lumen voxel centre (tubemapDistanceTransform.h; outside the grid
//      counts as non-lumen). Computed on the lumen's bounding box padded by one voxel.
//   2. End points. Automatic (default): the double geodesic sweep. A shortest-path search over
//      the 26-connected lumen (steps of their Euclidean length) from the deepest voxel (largest D)
//      finds the farthest voxel A; a second search from A finds the farthest voxel B. A and B are
//      the two tips of the tube (for the colon: the rectum and the cecum; Euclidean steps rather
//      than a breadth-first hop count, whose chessboard metric would move the tips over the caps
//      with the grid's orientation). The path runs from the one nearer the feet (lower
//      world z: the rectum, as in the phantom) to the other. The search works on the component
//      of the deepest voxel, so other components are ignored. Given: StartPoint and EndPoint
//      (world mm) are moved to the nearest lumen voxel within EndpointSearchRadius (default
//      10 mm).
//   3. Minimal path from A to B: Dijkstra over the 26-connected lumen voxels, a step u -> v
//      costing  |u - v|_mm * (P(u) + P(v)) / 2,  P = (Dmax / D)^PenaltyExponent
//      (Bitter et al.'s penalized distance in its scale-free form: the relative penalty of
//      leaving the middle of a section of radius R by d is (R / (R - d))^p whatever R, so narrow
//      and wide parts are centred alike; Dmax only normalises). With p >= 1 the axis of a bent
//      tube (bend radius >= R) is the cheapest route, so the path follows the medial ridge
//      instead of cutting corners. Default p = 3: on the phantom at 1.5 / 1.0 mm the mean
//      distance to the true centerline is 0.55 / 0.36 mm with p = 1, 0.41 / 0.28 with p = 2,
//      0.39 / 0.26 with p = 3 and no better with p = 4.
//      The queue: every step costs at least the smallest voxel step (P >= 1), so Dial's bucket
//      queue with buckets of that width settles the voxels exactly in O(1) per operation (2.5x
//      faster than a binary heap on the 5-million-voxel phantom lumen); when the penalty range
//      would need more than 2^22 buckets (large exponents) a binary heap is used instead. The
//      path is traced back from B through the predecessor minimizing dist + step cost, so no
//      parent array is stored.
//   4. The voxel path in world coordinates (the grid's direction matrix applied), resampled at
//      a quarter of the smallest spacing, smoothed with a Gaussian of SmoothingSigma mm (default
//      2 mm) along the arc length (odd reflection at the ends, so the end points stay), and
//      resampled at PointSpacing (default 1 mm): the n = round(L / PointSpacing) segments are all
//      L / n long (the phantom's convention), so the spacing is within half a step of 1 mm.
//   5. Radius at each point: D trilinearly interpolated there. D measures to the centre of the
//      nearest outside voxel, up to half a voxel beyond the wall, while interpolating across the
//      ridge of D loses about as much; on analytic tubes (radius 6 mm) the median error is below
//      0.1 mm on isotropic 0.8-1 mm grids and about 0.4 mm on a rotated 0.8 x 0.9 x 1.1 mm grid
//      (TestLumenCenterline). ArcLength: mm from the first point.
// The path starts and ends on the wall at the tips (A and B are lumen voxels next to the wall),
// so its first and last ~radius millimetres run from the tip into the middle.
//
// Failure modes (tubemap::Error): an invalid grid, a null mask, a mask with no foreground voxel
// ("mask has no foreground voxel (no lumen)"), a lumen too small for a path (one voxel), given end
// points that are not finite, not within EndpointSearchRadius of the lumen, or in two different
// components ("start and end points are not connected through the lumen"), invalid options
// (PenaltyExponent not in (0, 16], negative SmoothingSigma, PointSpacing <= 0).
// tubemap::Aborted when the progress callback asks to stop.
//
// Cost: the distance transform O(box voxels) and three bucket-queue Dijkstra runs O(lumen
// voxels); 3 s for the 5-million-voxel lumen of a 474 x 342 x 632 phantom CT on
// 2 threads (distance map 1.0, end points 0.5, minimal path 1.3). Memory: two floats and one byte per voxel of the
// lumen's bounding box.
#ifndef tubemapLumenCenterline_h
#define tubemapLumenCenterline_h

#include "tubemapImagingGrid.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tubemap
{
struct CenterlineOptions
{
  bool UseGivenEndpoints = false;
  Vec3 StartPoint = Vec3::Zero(); // world mm
  Vec3 EndPoint = Vec3::Zero();   // world mm
  double EndpointSearchRadius = 10.0; // mm
  double PenaltyExponent = 3.0;
  double SmoothingSigma = 2.0; // mm, 0 = no smoothing
  double PointSpacing = 1.0;   // mm
  int Threads = 0;             // 0: ImagingThreadCount()
};

struct LumenCenterline
{
  Polyline3 Points;               // world mm, from A (the lower end when automatic) to B
  std::vector<double> Radius;     // mm
  std::vector<double> ArcLength;  // mm
  Polyline3 VoxelPath;            // the unsmoothed voxel path, world mm
  Vec3 Start = Vec3::Zero();      // world position of voxel A
  Vec3 End = Vec3::Zero();        // world position of voxel B
  double Length = 0.0;            // mm, of Points
  double MaxDistance = 0.0;       // mm, largest D in the lumen
  Index LumenVoxels = 0;          // foreground voxels of the mask
  Index ComponentVoxels = 0;      // voxels reached from A (automatic end points; 0 otherwise)
  std::string Timing;             // seconds per step, one line
  std::string Summary() const;
};

LumenCenterline ExtractLumenCenterline(const std::uint8_t* mask, const ImagingGrid& grid,
  const CenterlineOptions& options = {}, const ProgressCallback& progress = {});

// Gaussian smoothing (sigma mm) and resampling (spacing mm) of a polyline as in steps 4 above;
// exposed for the tests. Throws tubemap::Error for fewer than 2 points or a zero length.
Polyline3 SmoothAndResample(const Polyline3& path, double sigma, double spacing);
}

#endif
