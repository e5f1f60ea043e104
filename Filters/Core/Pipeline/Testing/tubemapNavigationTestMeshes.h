// SPDX-License-Identifier: BSD-3-Clause
// Test and benchmark support (header only) for the map navigation: a sliced cylinder whose map,
// surface and cameras are known in closed form, and a deterministic random number generator.
#ifndef tubemapNavigationTestMeshes_h
#define tubemapNavigationTestMeshes_h

#include "tubemapTypes.h"
#include "tubemapConstants.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace tubemap
{
namespace navigation_test
{
// A cylinder of radius R and height h sliced along theta = 0: nx + 1 vertices per ring (the last
// duplicates the first in 3D), ny + 1 rings. Map (R theta, z); camera (0, 0, z).
struct Cylinder
{
  Polyline2 Map;
  Polyline3 Surface, Camera;
  std::vector<Triangle> Triangles;
};

inline Cylinder MakeCylinder(int nx, int ny, double R, double h)
{
  Cylinder c;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const double theta = 2 * Pi * i / nx, z = h * j / ny;
      c.Map.emplace_back(R * theta, z);
      c.Surface.emplace_back(R * std::cos(theta), R * std::sin(theta), z);
      c.Camera.emplace_back(0.0, 0.0, z);
    }
  }
  auto id = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      c.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      c.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return c;
}

// Deterministic uniform numbers in [0, 1) (a 64-bit LCG, the same sequence on every platform).
struct Lcg
{
  std::uint64_t s = 12345;
  double operator()()
  {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};
}
}

#endif
