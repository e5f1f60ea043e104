// SPDX-License-Identifier: BSD-3-Clause
// The CT volume the map renderer samples: a scalar grid (HU) with origin, spacing and a 3x3
// direction matrix, trilinear sampling and central-difference gradients (and, for the ray
// caster's isosurface shading, VoxelSampler::SobelIndexGradient).
//
// Geometry: world = Origin + Direction * (ijk .* Spacing) (VTK's and ITK's convention; patient
// LPS mm for the readers in IO/). Memory layout: i fastest, then j, then k (VTK's).
//
// Sampling convention (the GPU renderer's 3D texture samples the same trilinear field):
// - Continuous index q = (Direction * diag(Spacing))^-1 (world - Origin); voxel (i,j,k) sits at
//   q = (i,j,k). Trilinear interpolation of the 8 surrounding voxels; q is clamped to the grid
//   box [0, n-1] per axis, so sampling never reads outside the data.
// - Gradient (HU/mm, world axes): central differences of trilinear samples at q +- 1 along each
//   index axis (each clamped to the box), divided by 2, then taken to world axes with the chain
//   rule (grad_world = M^T grad_index with M = d q / d world).
// - NaN voxels give NaN samples; the ray caster treats a NaN sample as "not a crossing".
//
// Failure modes (tubemap::Error): a dimension below 2, non-positive or non-finite spacing,
// a non-finite origin, a singular or non-finite direction matrix, a null data pointer, a value
// array whose size is not the product of the dimensions.
#ifndef tubemapMapVolume_h
#define tubemapMapVolume_h

#include "tubemapTypes.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace tubemap
{
// Voxel types sampled without conversion (CT is usually int16 from DICOM, float from NIfTI).
enum class MapVoxelType
{
  Float32,
  Int16,
  UInt16
};

class MapVolume
{
public:
  MapVolume() = default;

  // A view of external voxel data (not copied: `data` must outlive this object and its copies).
  MapVolume(const std::array<int, 3>& dimensions, const Vec3& origin, const Vec3& spacing,
    const Eigen::Matrix3d& direction, const void* data, MapVoxelType type);

  // Owns a copy of float voxel values (size = product of the dimensions).
  MapVolume(const std::array<int, 3>& dimensions, const Vec3& origin, const Vec3& spacing,
    const Eigen::Matrix3d& direction, std::vector<float> values);

  bool Empty() const { return this->Voxels == nullptr; }
  const std::array<int, 3>& Dimensions() const { return this->Dims; }
  const Vec3& Origin() const { return this->Org; }
  const Vec3& Spacing() const { return this->Spc; }
  const Eigen::Matrix3d& Direction() const { return this->Dir; }
  MapVoxelType Type() const { return this->VoxelType; }
  const void* Data() const { return this->Voxels; }
  Index NumberOfVoxels() const
  {
    return static_cast<Index>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  }
  double MinSpacing() const { return this->Spc.minCoeff(); }

  // M with q = M (world - Origin): the linear part of world -> continuous index.
  const Eigen::Matrix3d& IndexFromWorld() const { return this->IndexFromWorldMatrix; }
  Vec3 WorldToIndex(const Vec3& world) const
  {
    return this->IndexFromWorldMatrix * (world - this->Org);
  }
  Vec3 IndexToWorld(const Vec3& q) const
  {
    return this->Org + this->Dir * q.cwiseProduct(this->Spc);
  }

  // True when the continuous index lies in the grid box, widened by `tolerance` voxels.
  bool ContainsIndex(const Vec3& q, double tolerance = 0.0) const;
  // True when the world point lies in the grid box widened by `toleranceMm` along every axis.
  bool Contains(const Vec3& world, double toleranceMm = 0.0) const;

  // The voxel value at integer indices (no bounds check beyond an assertion in debug builds).
  double Value(Index i, Index j, Index k) const;

  // Trilinear sample at a continuous index (clamped to the box), and at a world point.
  double SampleIndex(const Vec3& q) const;
  double Sample(const Vec3& world) const { return this->SampleIndex(this->WorldToIndex(world)); }

  // Gradient in HU/mm along the world axes, at a continuous index or a world point.
  Vec3 GradientIndex(const Vec3& q) const;
  Vec3 Gradient(const Vec3& world) const { return this->GradientIndex(this->WorldToIndex(world)); }

  // The world-space bounding box of the grid's 8 corner voxels.
  void WorldBounds(Vec3& lo, Vec3& hi) const;

private:
  void Initialize(const std::array<int, 3>& dimensions, const Vec3& origin, const Vec3& spacing,
    const Eigen::Matrix3d& direction);

  std::array<int, 3> Dims{ { 0, 0, 0 } };
  Vec3 Org = Vec3::Zero();
  Vec3 Spc = Vec3::Ones();
  Eigen::Matrix3d Dir = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d IndexFromWorldMatrix = Eigen::Matrix3d::Identity();
  const void* Voxels = nullptr;
  MapVoxelType VoxelType = MapVoxelType::Float32;
  std::shared_ptr<const std::vector<float>> Owned;
};

namespace rendering
{
// Trilinear sampling on a typed voxel array; shared by MapVolume and the ray caster's inner loop
// (which dispatches on the voxel type once per row instead of once per sample).
template <class T>
struct VoxelSampler
{
  const T* Data;
  Index NX, NY, NZ;
  Index SY, SZ; // strides of j and k
  double MaxX, MaxY, MaxZ;

  VoxelSampler(const T* data, const std::array<int, 3>& dims)
    : Data(data)
    , NX(dims[0])
    , NY(dims[1])
    , NZ(dims[2])
    , SY(dims[0])
    , SZ(static_cast<Index>(dims[0]) * dims[1])
    , MaxX(dims[0] - 1)
    , MaxY(dims[1] - 1)
    , MaxZ(dims[2] - 1)
  {
  }

  // Trilinear interpolation at continuous index (x, y, z), clamped to [0, n-1].
  double operator()(double x, double y, double z) const
  {
    x = x < 0.0 ? 0.0 : (x > this->MaxX ? this->MaxX : x);
    y = y < 0.0 ? 0.0 : (y > this->MaxY ? this->MaxY : y);
    z = z < 0.0 ? 0.0 : (z > this->MaxZ ? this->MaxZ : z);
    if (!(x == x) || !(y == y) || !(z == z))
    {
      return std::nan("");
    }
    Index i = static_cast<Index>(x);
    Index j = static_cast<Index>(y);
    Index k = static_cast<Index>(z);
    // The last voxel plane interpolates inside the last cell with weight 1.
    i = i > this->NX - 2 ? this->NX - 2 : i;
    j = j > this->NY - 2 ? this->NY - 2 : j;
    k = k > this->NZ - 2 ? this->NZ - 2 : k;
    const double fx = x - static_cast<double>(i);
    const double fy = y - static_cast<double>(j);
    const double fz = z - static_cast<double>(k);
    const T* p = this->Data + i + j * this->SY + k * this->SZ;
    const double c00 = p[0] + fx * (static_cast<double>(p[1]) - p[0]);
    const double c10 = p[this->SY] + fx * (static_cast<double>(p[this->SY + 1]) - p[this->SY]);
    const double c01 = p[this->SZ] + fx * (static_cast<double>(p[this->SZ + 1]) - p[this->SZ]);
    const double c11 = p[this->SZ + this->SY] +
      fx * (static_cast<double>(p[this->SZ + this->SY + 1]) - p[this->SZ + this->SY]);
    const double c0 = c00 + fy * (c10 - c00);
    const double c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
  }

  // Central differences of trilinear samples at +-1 voxel along each index axis (HU/voxel).
  Vec3 IndexGradient(double x, double y, double z) const
  {
    return Vec3(0.5 * ((*this)(x + 1.0, y, z) - (*this)(x - 1.0, y, z)),
      0.5 * ((*this)(x, y + 1.0, z) - (*this)(x, y - 1.0, z)),
      0.5 * ((*this)(x, y, z + 1.0) - (*this)(x, y, z - 1.0)));
  }

  // Sobel gradient (HU/voxel) of the trilinear samples on the 3 x 3 x 3 lattice at +-1 voxel
  // around (x, y, z): the central difference along each axis, weighted (1, 2, 1) / 4 along the
  // two others (27 samples). Only for isosurface shading (one per pixel): the cross smoothing
  // averages the trilinear field's voxel-scale ripple that the plain central difference passes
  // to the normal, which a specular highlight shows as rings.
  Vec3 SobelIndexGradient(double x, double y, double z) const
  {
    double f[3][3][3];
    for (int c = 0; c < 3; ++c)
      for (int b = 0; b < 3; ++b)
        for (int a = 0; a < 3; ++a)
          f[c][b][a] = (*this)(x + (a - 1), y + (b - 1), z + (c - 1));
    static constexpr double w[3] = { 0.25, 0.5, 0.25 };
    Vec3 g = Vec3::Zero();
    for (int u = 0; u < 3; ++u)
      for (int v = 0; v < 3; ++v)
      {
        const double wuv = w[u] * w[v];
        g[0] += wuv * (f[v][u][2] - f[v][u][0]);
        g[1] += wuv * (f[v][2][u] - f[v][0][u]);
        g[2] += wuv * (f[2][v][u] - f[0][v][u]);
      }
    return 0.5 * g;
  }
};
}
}

#endif
