// SPDX-License-Identifier: BSD-3-Clause
// Plain data types shared by every part of the VTK-free geometry core.
#ifndef tubemapTypes_h
#define tubemapTypes_h

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products are used everywhere; keep them defined

#include <array>
#include <cstdint>
#include <vector>

namespace tubemap
{
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Index = std::int64_t;
using Triangle = std::array<Index, 3>;

// A polyline in 2D or 3D, points in order along the curve (no implicit closing segment).
using Polyline2 = std::vector<Vec2, Eigen::aligned_allocator<Vec2>>;
using Polyline3 = std::vector<Vec3, Eigen::aligned_allocator<Vec3>>;

// An indexed triangle mesh; points are 3D (2D meshes keep z = 0).
struct TriMesh
{
  Polyline3 Points;
  std::vector<Triangle> Triangles;
};
}

#endif
