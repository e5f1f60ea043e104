// SPDX-License-Identifier: BSD-3-Clause
// The voxel grid of a CT volume or a mask, and the small helpers the imaging algorithms share
// (thread count, parallel loops). VTK-free and ITK-free (plain C++17 + Eigen).
//
// Voxel (i, j, k) has its centre at   Origin + Direction * (Spacing[0] i, Spacing[1] j, Spacing[2] k)
// in world coordinates (DICOM patient LPS, mm: +x patient's left, +y posterior, +z head), the
// convention of vtkImageData with a direction matrix and of itk::Image. Buffers are ordered
// with i fastest: index = i + Dimensions[0] * (j + Dimensions[1] * k).
#ifndef tubemapImagingGrid_h
#define tubemapImagingGrid_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <Eigen/Core>

#include <array>
#include <vector>
#include <cstdint>
#include <functional>

namespace tubemap
{
struct ImagingGrid
{
  std::array<Index, 3> Dimensions{ { 0, 0, 0 } };
  Vec3 Origin = Vec3::Zero();
  Vec3 Spacing = Vec3::Ones(); // mm, > 0
  Eigen::Matrix3d Direction = Eigen::Matrix3d::Identity(); // columns: i, j, k axes in world

  Index VoxelCount() const { return Dimensions[0] * Dimensions[1] * Dimensions[2]; }
  Index Linear(Index i, Index j, Index k) const
  {
    return i + Dimensions[0] * (j + Dimensions[1] * k);
  }
  // World position of a (possibly fractional) voxel index.
  Vec3 Point(const Vec3& ijk) const { return Origin + Direction * Spacing.cwiseProduct(ijk); }
  Vec3 Point(Index i, Index j, Index k) const
  {
    return Point(Vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)));
  }
  // Fractional voxel index of a world point (inverse of Point).
  Vec3 ContinuousIndex(const Vec3& world) const;

  // Throws tubemap::Error for an empty grid ("volume is empty (0 voxels)"), more than 2^32 - 2
  // voxels (the algorithms index voxels with 32 bits), a non-positive or non-finite spacing, a
  // non-finite origin or a singular / non-finite direction matrix.
  void Validate() const;

  // The voxel axis (0, 1, 2) whose direction is closest to the patient's head-feet axis (world
  // z), and whether index 0 of that axis is the head end (false: the last index is).
  int HeadFeetAxis(bool* headAtZero = nullptr) const;
};

// Worker threads the imaging algorithms use: VTK_SMP_MAX_THREADS when set to a positive number
// (the rule vtkSMPTools follows), otherwise std::thread::hardware_concurrency() (at least 1).
int ImagingThreadCount();

// Runs body(begin, end) over [0, count) split into contiguous chunks on up to `threads`
// std::threads (ImagingThreadCount() when threads <= 0). The first exception thrown by a chunk is
// rethrown in the caller after every thread has joined.
void ImagingParallelFor(
  Index count, const std::function<void(Index, Index)>& body, int threads = 0);

// The lines of an nx x ny x nz voxel block along axis 1 (j) or 2 (k), as the separable passes
// (distance transform, mask smoothing) walk them: Length voxels Stride apart, Lines of them
// LineStride apart (the other axis; the i axis is split into column blocks by the caller).
struct ImagingLinePass
{
  Index Length, Stride, Lines, LineStride;
};
inline ImagingLinePass LinePassAlong(int axis, Index nx, Index ny, Index nz)
{
  return axis == 1 ? ImagingLinePass{ ny, nx, nz, nx * ny } : ImagingLinePass{ nz, nx * ny, ny, nx };
}

// A mask on grid `from` sampled onto grid `to` (nearest voxel, in world coordinates; outside
// `from`: 0), so that a label given on another grid than the CT (TotalSegmentator's 3 mm grid
// beside a finer CT) can be used. Returns the mask itself when the grids are the same.
std::vector<std::uint8_t> ResampleMaskNearest(const std::uint8_t* mask, const ImagingGrid& from,
  const ImagingGrid& to);
}

#endif
