// SPDX-License-Identifier: BSD-3-Clause
// Gaussian smoothing of a binary mask into a float field on a box, for contouring at 0.5
// (VTK-free, ITK-free).
//
// out (boxDims, i fastest) holds, at box voxel (a, b, c), the Gaussian-weighted mean (standard
// deviation `sigma` voxels, truncated at ceil(3 sigma), weights normalized) of the mask around
// grid voxel lo + (a, b, c). The box may extend beyond the grid: voxels outside the grid read 0,
// so the 0.5 contour of a mask that touches the volume's edge is closed there. sigma = 0 copies
// the mask as 0 / 1.
//
// Separable, three passes; rows and 16-column blocks that hold no foreground are skipped, so the
// cost follows the lumen's extent rather than the box's (0.4 s for the 100-million-voxel box of
// the phantom colon at 0.74 mm on 2 threads, where vtkImageGaussianSmooth takes about 7 s).
// Failure modes (tubemap::Error): a null buffer, an empty box, a negative or non-finite sigma.
// Why not ITK's (Discrete or Recursive) Gaussian filters: they smooth every voxel of a whole
// image, where this skips what holds no foreground and writes only the box; and ITK 5.2 cannot
// be compiled beside the core's Eigen (a copy across a bridge). The timing above is against
// VTK's filter; ITK's was not timed.
#ifndef tubemapMaskSmoothing_h
#define tubemapMaskSmoothing_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <array>
#include <cstdint>

namespace tubemap
{
void SmoothMask(const std::uint8_t* mask, const std::array<Index, 3>& dims,
  const std::array<Index, 3>& lo, const std::array<Index, 3>& boxDims, double sigma, float* out,
  int threads = 0);
}

#endif
