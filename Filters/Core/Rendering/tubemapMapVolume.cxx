// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapVolume.h"

#include "tubemapError.h"

#include <Eigen/LU>

#include <cassert>
#include <limits>
#include <sstream>

namespace tubemap
{
namespace
{
template <class F>
auto Dispatch(MapVoxelType type, const void* data, const std::array<int, 3>& dims, F&& f)
{
  switch (type)
  {
    case MapVoxelType::Int16:
      return f(rendering::VoxelSampler<std::int16_t>(static_cast<const std::int16_t*>(data), dims));
    case MapVoxelType::UInt16:
      return f(
        rendering::VoxelSampler<std::uint16_t>(static_cast<const std::uint16_t*>(data), dims));
    case MapVoxelType::Float32:
    default:
      return f(rendering::VoxelSampler<float>(static_cast<const float*>(data), dims));
  }
}
}

MapVolume::MapVolume(const std::array<int, 3>& dimensions, const Vec3& origin,
  const Vec3& spacing, const Eigen::Matrix3d& direction, const void* data, MapVoxelType type)
{
  if (!data)
  {
    throw Error("the volume has no voxel data (null pointer)");
  }
  this->Initialize(dimensions, origin, spacing, direction);
  this->Voxels = data;
  this->VoxelType = type;
}

MapVolume::MapVolume(const std::array<int, 3>& dimensions, const Vec3& origin,
  const Vec3& spacing, const Eigen::Matrix3d& direction, std::vector<float> values)
{
  this->Initialize(dimensions, origin, spacing, direction);
  if (static_cast<Index>(values.size()) != this->NumberOfVoxels())
  {
    std::ostringstream msg;
    msg << "the volume has " << values.size() << " values; its dimensions " << dimensions[0]
        << " x " << dimensions[1] << " x " << dimensions[2] << " need " << this->NumberOfVoxels();
    throw Error(msg.str());
  }
  auto owned = std::make_shared<const std::vector<float>>(std::move(values));
  this->Voxels = owned->data();
  this->Owned = std::move(owned);
  this->VoxelType = MapVoxelType::Float32;
}

void MapVolume::Initialize(const std::array<int, 3>& dimensions, const Vec3& origin,
  const Vec3& spacing, const Eigen::Matrix3d& direction)
{
  static const char* axis = "ijk";
  for (int a = 0; a < 3; ++a)
  {
    if (dimensions[a] < 2)
    {
      std::ostringstream msg;
      msg << "the volume has " << dimensions[a] << " sample(s) along " << axis[a]
          << "; at least 2 per axis are needed for trilinear sampling";
      throw Error(msg.str());
    }
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
    {
      std::ostringstream msg;
      msg << "the volume spacing along " << axis[a] << " is " << spacing[a]
          << "; it must be positive and finite";
      throw Error(msg.str());
    }
  }
  if (!origin.allFinite())
  {
    throw Error("the volume origin has a non-finite coordinate");
  }
  if (!direction.allFinite())
  {
    throw Error("the volume direction matrix has a non-finite entry");
  }
  const Eigen::Matrix3d scaled = direction * spacing.asDiagonal();
  const double det = scaled.determinant();
  const double scale = spacing.prod() * direction.colwise().norm().prod();
  if (!(std::abs(det) > 1e-9 * scale) || scale == 0.0)
  {
    throw Error("the volume direction matrix is singular");
  }
  this->Dims = dimensions;
  this->Org = origin;
  this->Spc = spacing;
  this->Dir = direction;
  this->IndexFromWorldMatrix = scaled.inverse();
}

bool MapVolume::ContainsIndex(const Vec3& q, double tolerance) const
{
  for (int a = 0; a < 3; ++a)
  {
    if (!(q[a] >= -tolerance && q[a] <= this->Dims[a] - 1 + tolerance))
    {
      return false;
    }
  }
  return true;
}

bool MapVolume::Contains(const Vec3& world, double toleranceMm) const
{
  const Vec3 q = this->WorldToIndex(world);
  for (int a = 0; a < 3; ++a)
  {
    const double tol = toleranceMm / this->Spc[a];
    if (!(q[a] >= -tol && q[a] <= this->Dims[a] - 1 + tol))
    {
      return false;
    }
  }
  return true;
}

double MapVolume::Value(Index i, Index j, Index k) const
{
  assert(this->Voxels && i >= 0 && j >= 0 && k >= 0 && i < this->Dims[0] && j < this->Dims[1] &&
    k < this->Dims[2]);
  const Index id = i + this->Dims[0] * (j + static_cast<Index>(this->Dims[1]) * k);
  switch (this->VoxelType)
  {
    case MapVoxelType::Int16:
      return static_cast<const std::int16_t*>(this->Voxels)[id];
    case MapVoxelType::UInt16:
      return static_cast<const std::uint16_t*>(this->Voxels)[id];
    case MapVoxelType::Float32:
    default:
      return static_cast<const float*>(this->Voxels)[id];
  }
}

double MapVolume::SampleIndex(const Vec3& q) const
{
  if (!this->Voxels)
  {
    throw Error("sampling an empty volume");
  }
  return Dispatch(this->VoxelType, this->Voxels, this->Dims,
    [&](const auto& s) { return s(q[0], q[1], q[2]); });
}

Vec3 MapVolume::GradientIndex(const Vec3& q) const
{
  if (!this->Voxels)
  {
    throw Error("sampling an empty volume");
  }
  const Vec3 g = Dispatch(this->VoxelType, this->Voxels, this->Dims,
    [&](const auto& s) { return s.IndexGradient(q[0], q[1], q[2]); });
  return this->IndexFromWorldMatrix.transpose() * g;
}

void MapVolume::WorldBounds(Vec3& lo, Vec3& hi) const
{
  lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (int c = 0; c < 8; ++c)
  {
    const Vec3 q((c & 1) ? this->Dims[0] - 1 : 0, (c & 2) ? this->Dims[1] - 1 : 0,
      (c & 4) ? this->Dims[2] - 1 : 0);
    const Vec3 p = this->IndexToWorld(q);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}
}
