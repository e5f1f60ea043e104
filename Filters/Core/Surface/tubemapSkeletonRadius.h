// SPDX-License-Identifier: BSD-3-Clause
// Radius along the skeleton (paper section 4.3), in mm, one value per skeleton point.
//
// Two estimators:
//   PaperCutPath (the paper's): for every skeleton point j, the weighted mean distance from
//     point j to the cut-path vertices whose correspondence lies in a segment containing j,
//     weight = 1 - |t_v - j| (linear in the fractional parameter t_v). It samples the surface
//     along one line only (the cut), so on a colon it follows the haustral folds the cut
//     happens to cross, and with a path coarser than the skeleton most points get no sample.
//   SlabMedian (default, more robust): every vertex of the closed surface is assigned to its
//     nearest skeleton point j (exact grid search; distances within 1e-9 tie and the smallest
//     j wins, so that round-off cannot decide); it counts when it lies in j's normal slab,
//     |(x - c_j) . T_j| <= SlabHalfWidth (default: the mean skeleton spacing), and contributes
//     its distance to the centerline's local axis, |(x - c_j) - ((x - c_j) . T_j) T_j|. The
//     radius at j is the median of those distances: all around the circumference, and robust
//     to the occasional vertex of a touching neighbour section.
// Both then interpolate points without samples linearly between the nearest sampled ones (ends:
// the nearest value), and apply SmoothingIterations (default 10) passes of the paper's
// smoothing: each interior point becomes the mean of itself and its two neighbours (ends fixed).
// Failure modes (tubemap::Error): fewer than 2 centerline points, a correspondence that does
// not match the sliced surface, or no skeleton point with a sample.
#ifndef tubemapSkeletonRadius_h
#define tubemapSkeletonRadius_h

#include "tubemapSkeletalCorrespondence.h"
#include "tubemapSurfaceSlicing.h"

#include <vector>

namespace tubemap
{
struct RadiusOptions
{
  enum class Estimator
  {
    SlabMedian,  // default
    PaperCutPath // the paper's section 4.3
  };
  Estimator Method = Estimator::SlabMedian;
  int SmoothingIterations = 10;
  double SlabHalfWidth = 0.0; // mm; <= 0: the mean skeleton spacing
};

struct SkeletonRadius
{
  std::vector<double> Radius; // mm, per skeleton point
  Index SampledPoints = 0;    // skeleton points with at least one sample
  Index InterpolatedPoints = 0;
  RadiusOptions::Estimator Method = RadiusOptions::Estimator::SlabMedian;
};

SkeletonRadius ComputeSkeletonRadius(const SlicedSurface& sliced,
  const SkeletalCorrespondence& correspondence, const Polyline3& centerline,
  const RadiusOptions& options = {});
}

#endif
