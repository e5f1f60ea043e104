// SPDX-License-Identifier: BSD-3-Clause
// Exact Euclidean distance transform of a binary volume (VTK-free, ITK-free).
//
// For every foreground voxel (mask != 0) the distance in mm from its centre to the centre of the
// nearest background voxel, with anisotropic spacing; 0 on background. Voxels outside the grid
// count as background, so a lumen cut by the edge of the volume gets distances to that edge
// (the centerline stays inside the scanned part). The direction matrix is taken as orthonormal
// (distances are measured in the voxel axes scaled by the spacing), which holds for CT series
// (an oblique gantry tilt is a rotation).
//
// Method: Felzenszwalb & Huttenlocher's separable squared distance (a 1D two-pass scan along i,
// then the lower envelope of parabolas along j and k), exact for the Euclidean metric; the j and k
// passes work on blocks of 16 neighbouring columns so that every cache line read is used.
// Threads: the lines of each pass are shared among `threads` std::threads (ImagingThreadCount()
// when 0). Cost O(voxels) per pass; about 0.4 s per 10^8 voxels per pass on one core.
// Failure modes (tubemap::Error): a null mask, an empty grid, a non-positive spacing;
// tubemap::Aborted from the progress callback.
// Why not ITK's SignedMaurerDistanceMapImageFilter (also exact and linear): ITK 5.2 cannot be
// compiled beside the core's Eigen (top-level CMakeLists.txt), so it would mean copying the mask
// into an itk::Image and the result back across a bridge unit, with ITK's threads, progress and
// abort instead of the caller's. The figures above are this code's; ITK's filter was not timed.
#ifndef tubemapDistanceTransform_h
#define tubemapDistanceTransform_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tubemap
{
// Distances (mm, float) in the mask's voxel order.
std::vector<float> DistanceToBackground(const std::uint8_t* mask, const std::array<Index, 3>& dims,
  const Vec3& spacing, int threads = 0, const ProgressCallback& progress = {});
}

#endif
