// SPDX-License-Identifier: BSD-3-Clause
// Test meshes of the Reading part: an open tube along z whose radius is a function of z (a
// straight colon, with folds where the radius dips), and camera paths along its axis.
#ifndef tubemapReadingTestMeshes_h
#define tubemapReadingTestMeshes_h

#include "tubemapFlyThrough.h"
#include "tubemapTypes.h"

#include <cmath>
#include <functional>

namespace tubemap
{
namespace readingtest
{
// Rings at z = z0 + k (z1 - z0) / rings (k = 0..rings) of `perRing` vertices at radius(z),
// quads split into two triangles; open at both ends. Ring k, vertex j has index k * perRing + j.
inline TriMesh Tube(double z0, double z1, int rings, int perRing, const std::function<double(double)>& radius)
{
  TriMesh m;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k <= rings; ++k)
  {
    const double z = z0 + (z1 - z0) * k / rings;
    const double r = radius(z);
    for (int j = 0; j < perRing; ++j)
    {
      const double a = 2 * pi * j / perRing;
      m.Points.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  for (int k = 0; k < rings; ++k)
  {
    for (int j = 0; j < perRing; ++j)
    {
      const Index a = Index(k) * perRing + j, b = Index(k) * perRing + (j + 1) % perRing;
      const Index c = a + perRing, d = b + perRing;
      m.Triangles.push_back({ a, b, d });
      m.Triangles.push_back({ a, d, c });
    }
  }
  return m;
}

// Cameras on the z axis at z = from, from + step, ... (to included when on the grid), looking
// along +z (or -z when `forward` is false), up +y.
inline reading::CameraPath AxisPath(double from, double to, double step, double fov, bool forward = true)
{
  reading::CameraPath p;
  p.Antegrade = forward;
  for (double z = from; z <= to + 1e-9; z += step)
  {
    reading::CameraFrame f;
    f.Position = Vec3(0, 0, z);
    f.Direction = Vec3(0, 0, forward ? 1.0 : -1.0);
    f.Up = Vec3(0, 1, 0);
    f.FieldOfViewDegrees = fov;
    f.ArcLength = z;
    p.Frames.push_back(f);
  }
  return p;
}
}
}

#endif
