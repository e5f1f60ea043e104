// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapTestScene.h"

#include "tubemapConstants.h"
#include "tubemapError.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

namespace tubemap
{
namespace
{
inline double Sigmoid(double x)
{
  if (x > 40.0)
  {
    return 1.0;
  }
  if (x < -40.0)
  {
    return 0.0;
  }
  return 1.0 / (1.0 + std::exp(-x));
}

std::uint64_t Mix(std::uint64_t x)
{
  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double Uniform(std::uint64_t key)
{
  return static_cast<double>(Mix(key) >> 11) * (1.0 / 9007199254740992.0); // [0, 1)
}

void Validate(const MapTestSceneOptions& o)
{
  if (!(o.Radius > 0.0) || !(o.Length > 0.0) || !(o.WallThickness > 0.0) || !(o.Sigma > 0.0))
  {
    throw Error("the test scene needs a positive radius, length, wall thickness and edge width");
  }
  if (o.BendRadius != 0.0)
  {
    if (!(o.BendRadius > o.Radius + o.WallThickness))
    {
      throw Error("the test scene's bend radius must exceed the tube radius plus the wall");
    }
    if (o.Length / o.BendRadius > Pi)
    {
      throw Error("the test scene's arc may span at most 180 degrees (Length <= pi BendRadius)");
    }
  }
  if (o.AxialSegments < 0 || o.AngularSegments < 0 || !(o.Jitter >= 0.0 && o.Jitter <= 0.4))
  {
    throw Error("the test scene's segment counts must be >= 0 and its jitter in [0, 0.4]");
  }
  if (!(o.Spacing.minCoeff() > 0.0) || !o.Spacing.allFinite())
  {
    throw Error("the test scene's voxel spacing must be positive");
  }
  if (!(o.Direction.transpose() * o.Direction).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
  {
    throw Error("the test scene's direction matrix must be orthonormal");
  }
  for (const MapTestPolyp& p : o.Polyps)
  {
    if (!(p.ArcLength >= 0.0 && p.ArcLength <= o.Length) || !(p.Diameter > 0.0) ||
      !std::isfinite(p.Angle))
    {
      throw Error("a test scene polyp lies outside the tube or has a non-positive diameter");
    }
  }
}

// Distance from p to the axis extended by straight lines beyond its ends.
double AxisDistance(const MapTestSceneOptions& o, const Vec3& p)
{
  if (o.BendRadius == 0.0)
  {
    return std::hypot(p[0], p[1]);
  }
  const double rb = o.BendRadius;
  const double phi = std::atan2(p[2], rb - p[0]);
  const double phiEnd = o.Length / rb;
  if (phi >= 0.0 && phi <= phiEnd)
  {
    const Vec3 a(rb * (1.0 - std::cos(phi)), 0.0, rb * std::sin(phi));
    return (p - a).norm();
  }
  Vec3 a, t, e1;
  MapTestSceneFrame(o, phi < 0.0 ? 0.0 : o.Length, a, t, e1);
  const Vec3 d = p - a;
  return (d - d.dot(t) * t).norm();
}
}

void MapTestSceneFrame(
  const MapTestSceneOptions& o, double s, Vec3& point, Vec3& tangent, Vec3& e1)
{
  if (o.BendRadius == 0.0)
  {
    point = Vec3(0.0, 0.0, s);
    tangent = Vec3(0.0, 0.0, 1.0);
    e1 = Vec3(1.0, 0.0, 0.0);
    return;
  }
  const double phi = s / o.BendRadius;
  point = Vec3(o.BendRadius * (1.0 - std::cos(phi)), 0.0, o.BendRadius * std::sin(phi));
  tangent = Vec3(std::sin(phi), 0.0, std::cos(phi));
  e1 = Vec3(std::cos(phi), 0.0, -std::sin(phi));
}

double MapTestSceneValue(const MapTestSceneOptions& o, const Vec3& p)
{
  const double r = AxisDistance(o, p);
  double tissue = Sigmoid((r - o.Radius) / o.Sigma);
  for (const MapTestPolyp& pol : o.Polyps)
  {
    Vec3 a, t, e1;
    MapTestSceneFrame(o, pol.ArcLength, a, t, e1);
    const Vec3 e2(0.0, 1.0, 0.0);
    const Vec3 centre = a + o.Radius * (std::cos(pol.Angle) * e1 + std::sin(pol.Angle) * e2);
    const double x = (0.5 * pol.Diameter - (p - centre).norm()) / o.Sigma;
    if (x > -40.0)
    {
      tissue = std::max(tissue, Sigmoid(x));
    }
  }
  return o.Lumen + (o.Wall - o.Lumen) * tissue +
    (o.Fat - o.Wall) * Sigmoid((r - o.Radius - o.WallThickness) / o.Sigma);
}

void MapTestSceneGrid(const MapTestSceneOptions& o, std::array<int, 3>& dims, Vec3& origin)
{
  Validate(o);
  // The grid: the tube's bounding box in the grid's frame (columns of Direction), plus Margin.
  const Eigen::Matrix3d& D = o.Direction;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const double reach = o.Radius + o.WallThickness + o.Margin;
  for (int i = 0; i <= 64; ++i)
  {
    Vec3 a, t, e1;
    MapTestSceneFrame(o, o.Length * i / 64.0, a, t, e1);
    for (int c = 0; c < 8; ++c)
    {
      const Vec3 corner = a + reach * Vec3((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
      const Vec3 g = D.transpose() * corner;
      lo = lo.cwiseMin(g);
      hi = hi.cwiseMax(g);
    }
  }
  dims = o.Dimensions;
  Vec3 start = lo;
  for (int ax = 0; ax < 3; ++ax)
  {
    if (dims[ax] <= 0)
    {
      dims[ax] = static_cast<int>(std::ceil((hi[ax] - lo[ax]) / o.Spacing[ax])) + 1;
    }
    else
    {
      start[ax] = 0.5 * (lo[ax] + hi[ax]) - 0.5 * (dims[ax] - 1) * o.Spacing[ax];
    }
    if (dims[ax] < 2)
    {
      throw Error("the test scene's volume needs at least 2 samples per axis");
    }
  }
  const double nvox = double(dims[0]) * dims[1] * dims[2];
  if (nvox > double(1 << 30))
  {
    throw Error("the test scene's volume would have over 2^30 voxels");
  }
  origin = D * start;
}

MapVolume MapTestScene::Volume() const
{
  return MapVolume(this->Dimensions, this->Origin, this->Spacing, this->Direction,
    static_cast<const void*>(this->Voxels.data()), MapVoxelType::Float32);
}

MapTestScene MakeMapTestScene(const MapTestSceneOptions& o)
{
  Validate(o);
  MapTestScene scene;
  const int na = o.AxialSegments > 0 ? o.AxialSegments
                                     : std::max(2, static_cast<int>(std::ceil(o.Length)));
  const int nt = o.AngularSegments > 0
    ? o.AngularSegments
    : std::max(8, static_cast<int>(std::ceil(2.0 * Pi * o.Radius)));
  const Vec3 e2(0.0, 1.0, 0.0);

  // The unrolled mesh.
  MapRenderInput& m = scene.Map;
  for (int i = 0; i <= na; ++i)
  {
    for (int j = 0; j <= nt; ++j)
    {
      double fi = i, fj = j;
      if (o.Jitter > 0.0 && i > 0 && i < na && j > 0 && j < nt)
      {
        const std::uint64_t key = (std::uint64_t(o.Seed) << 40) ^ (std::uint64_t(i) << 20) ^ j;
        fi += o.Jitter * (2.0 * Uniform(key) - 1.0);
        fj += o.Jitter * (2.0 * Uniform(key ^ 0x5555555555ULL) - 1.0);
      }
      const double s = o.Length * fi / na;
      const double theta = 2.0 * Pi * fj / nt;
      Vec3 a, t, e1;
      MapTestSceneFrame(o, s, a, t, e1);
      m.Map.Points.emplace_back(s, o.Radius * theta, 0.0);
      m.Position3D.push_back(a + o.Radius * (std::cos(theta) * e1 + std::sin(theta) * e2));
      m.CameraPosition.push_back(a);
    }
  }
  for (int i = 0; i < na; ++i)
  {
    for (int j = 0; j < nt; ++j)
    {
      const Index a = static_cast<Index>(i) * (nt + 1) + j;
      const Index b = a + (nt + 1), c = b + 1, d = a + 1;
      m.Map.Triangles.push_back({ a, b, c });
      m.Map.Triangles.push_back({ a, c, d });
    }
  }
  for (const MapTestPolyp& p : o.Polyps)
  {
    Vec3 a, t, e1;
    MapTestSceneFrame(o, p.ArcLength, a, t, e1);
    scene.PolypCentres.push_back(a + o.Radius * (std::cos(p.Angle) * e1 + std::sin(p.Angle) * e2));
    scene.PolypMapPositions.emplace_back(p.ArcLength, o.Radius * p.Angle);
  }
  if (!o.MakeVolume)
  {
    return scene;
  }

  MapTestSceneGrid(o, scene.Dimensions, scene.Origin);
  const std::array<int, 3> dims = scene.Dimensions;
  const Eigen::Matrix3d& D = o.Direction;
  const double nvox = double(dims[0]) * dims[1] * dims[2];
  scene.Spacing = o.Spacing;
  scene.Direction = D;
  scene.Voxels.assign(static_cast<std::size_t>(nvox), 0.0f);
  const std::size_t nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]);
  auto fill = [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const Vec3 p = scene.Origin + D * Vec3(i * o.Spacing[0], j * o.Spacing[1], k * o.Spacing[2]);
          double v = MapTestSceneValue(o, p);
          const std::size_t id = static_cast<std::size_t>(i) + nx * (j + ny * static_cast<std::size_t>(k));
          if (o.NoiseAmplitude > 0.0)
          {
            v += o.NoiseAmplitude * (2.0 * Uniform((std::uint64_t(o.Seed) << 48) ^ id) - 1.0);
          }
          scene.Voxels[id] = static_cast<float>(v);
        }
      }
    }
  };
  const int threads = static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    const int k0 = dims[2] * t / threads, k1 = dims[2] * (t + 1) / threads;
    pool.emplace_back(fill, k0, k1);
  }
  for (std::thread& t : pool)
  {
    t.join();
  }
  return scene;
}
}
