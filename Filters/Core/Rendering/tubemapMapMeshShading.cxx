// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapMeshShading.h"

#include "tubemapError.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace tubemap
{
namespace
{
void Check(const Polyline3& positions, const std::vector<Triangle>& triangles)
{
  const Index n = static_cast<Index>(positions.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (Index v : triangles[t])
    {
      if (v < 0 || v >= n)
      {
        std::ostringstream msg;
        msg << "triangle " << t << " refers to point " << v << "; there are " << n
            << " 3D positions";
        throw Error(msg.str());
      }
      if (!positions[static_cast<std::size_t>(v)].allFinite())
      {
        std::ostringstream msg;
        msg << "the 3D position of point " << v << " is not finite";
        throw Error(msg.str());
      }
    }
  }
}

std::uint64_t CellKey(std::int64_t x, std::int64_t y, std::int64_t z)
{
  // 21 bits per axis (wrapping is harmless: keys only group candidates, distances decide).
  const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
  return (std::uint64_t(x) & m) | ((std::uint64_t(y) & m) << 21) | ((std::uint64_t(z) & m) << 42);
}

std::uint64_t EdgeKey(Index a, Index b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (std::uint64_t(a) << 32) ^ std::uint64_t(b);
}
}

std::vector<Index> WeldPoints(
  const Polyline3& positions, const std::vector<Triangle>& triangles, double tolerance)
{
  Check(positions, triangles);
  const std::size_t n = positions.size();
  std::vector<Index> rep(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    rep[i] = static_cast<Index>(i);
  }
  std::vector<char> used(n, 0);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Triangle& t : triangles)
  {
    for (Index v : t)
    {
      used[static_cast<std::size_t>(v)] = 1;
      lo = lo.cwiseMin(positions[static_cast<std::size_t>(v)]);
      hi = hi.cwiseMax(positions[static_cast<std::size_t>(v)]);
    }
  }
  if (triangles.empty())
  {
    return rep;
  }
  double tol = tolerance;
  if (!(tol >= 0.0))
  {
    tol = 1e-6 * (hi - lo).norm();
  }
  tol = std::max(tol, 1e-12);
  const double cell = 2.0 * tol;
  std::unordered_map<std::uint64_t, std::vector<Index>> grid;
  grid.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!used[i])
    {
      continue;
    }
    const Vec3& p = positions[i];
    const std::int64_t cx = static_cast<std::int64_t>(std::floor((p[0] - lo[0]) / cell));
    const std::int64_t cy = static_cast<std::int64_t>(std::floor((p[1] - lo[1]) / cell));
    const std::int64_t cz = static_cast<std::int64_t>(std::floor((p[2] - lo[2]) / cell));
    // Only the neighbour cells that the ball of radius tol around p reaches (2 of 3 per axis
    // but rarely 3): the others hold no point within tol, so the first one found, in the same
    // cell order, is the same. The margin covers rounding. A third of the hash look-ups: the
    // weld was most of the mesh shading's set-up, done once per rendered map (issue 21).
    int from[3], to[3];
    const std::int64_t c[3] = { cx, cy, cz };
    for (int d = 0; d < 3; ++d)
    {
      const double reach = 1.01 * tol;
      from[d] = static_cast<std::int64_t>(std::floor((p[d] - reach - lo[d]) / cell)) < c[d] ? -1 : 0;
      to[d] = static_cast<std::int64_t>(std::floor((p[d] + reach - lo[d]) / cell)) > c[d] ? 1 : 0;
    }
    Index found = -1;
    for (int dz = from[2]; dz <= to[2] && found < 0; ++dz)
    {
      for (int dy = from[1]; dy <= to[1] && found < 0; ++dy)
      {
        for (int dx = from[0]; dx <= to[0] && found < 0; ++dx)
        {
          auto it = grid.find(CellKey(cx + dx, cy + dy, cz + dz));
          if (it == grid.end())
          {
            continue;
          }
          for (Index j : it->second)
          {
            if ((positions[static_cast<std::size_t>(j)] - p).norm() <= tol)
            {
              found = j;
              break;
            }
          }
        }
      }
    }
    if (found >= 0)
    {
      rep[i] = found;
    }
    else
    {
      grid[CellKey(cx, cy, cz)].push_back(static_cast<Index>(i));
    }
  }
  return rep;
}

Polyline3 MapVertexNormals(
  const Polyline3& positions, const std::vector<Triangle>& triangles, double tolerance)
{
  const std::vector<Index> rep = WeldPoints(positions, triangles, tolerance);
  Polyline3 normals(positions.size(), Vec3::Zero());
  for (const Triangle& t : triangles)
  {
    const Vec3& a = positions[static_cast<std::size_t>(t[0])];
    const Vec3& b = positions[static_cast<std::size_t>(t[1])];
    const Vec3& c = positions[static_cast<std::size_t>(t[2])];
    const Vec3 n = (b - a).cross(c - a); // length = twice the area: area weighting
    for (Index v : t)
    {
      normals[static_cast<std::size_t>(rep[static_cast<std::size_t>(v)])] += n;
    }
  }
  // rep[i] <= i, so a representative is normalised before the points that refer to it.
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    const Vec3 s = normals[static_cast<std::size_t>(rep[i])];
    const double len = s.norm();
    normals[i] = len > 0.0 ? Vec3(s / len) : Vec3(Vec3::Zero());
  }
  return normals;
}

std::vector<double> MapMeanCurvature(const Polyline3& positions, const Polyline3& cameras,
  const std::vector<Triangle>& triangles, double tolerance)
{
  if (cameras.size() != positions.size())
  {
    std::ostringstream msg;
    msg << "there are " << cameras.size() << " camera positions for " << positions.size()
        << " points";
    throw Error(msg.str());
  }
  const std::vector<Index> rep = WeldPoints(positions, triangles, tolerance);
  const std::size_t n = positions.size();
  Polyline3 lap(n, Vec3::Zero());
  std::vector<double> area(n, 0.0);
  std::unordered_map<std::uint64_t, int> edgeUse;
  edgeUse.reserve(triangles.size() * 3);
  for (const Triangle& t : triangles)
  {
    Index w[3];
    for (int k = 0; k < 3; ++k)
    {
      w[k] = rep[static_cast<std::size_t>(t[k])];
    }
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2])
    {
      continue; // collapsed by the weld
    }
    const Vec3 p[3] = { positions[static_cast<std::size_t>(w[0])],
      positions[static_cast<std::size_t>(w[1])], positions[static_cast<std::size_t>(w[2])] };
    const double a2 = (p[1] - p[0]).cross(p[2] - p[0]).norm();
    if (!(a2 > 0.0))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int i = (k + 1) % 3, j = (k + 2) % 3; // edge (i, j) opposite corner k
      const Vec3 u = p[i] - p[k], v = p[j] - p[k];
      const double cot = u.dot(v) / a2;
      const Vec3 d = p[j] - p[i];
      lap[static_cast<std::size_t>(w[i])] += 0.5 * cot * d;
      lap[static_cast<std::size_t>(w[j])] -= 0.5 * cot * d;
      area[static_cast<std::size_t>(w[k])] += a2 / 6.0;
      ++edgeUse[EdgeKey(w[i], w[j])];
    }
  }
  std::vector<char> boundary(n, 0);
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = rep[static_cast<std::size_t>(t[k])];
      const Index b = rep[static_cast<std::size_t>(t[(k + 1) % 3])];
      if (a == b)
      {
        continue;
      }
      auto it = edgeUse.find(EdgeKey(a, b));
      if (it == edgeUse.end() || it->second == 1)
      {
        boundary[static_cast<std::size_t>(a)] = boundary[static_cast<std::size_t>(b)] = 1;
      }
    }
  }
  std::vector<double> h(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (rep[i] != static_cast<Index>(i) || boundary[i] || !(area[i] > 0.0))
    {
      continue;
    }
    const Vec3 c = cameras[i] - positions[i];
    const double len = c.norm();
    if (!(len > 0.0) || !c.allFinite())
    {
      continue;
    }
    const Vec3 k = lap[i] / area[i];
    h[i] = -0.5 * k.dot(c / len);
  }
  // Boundary points: the mean of their interior neighbours.
  std::vector<double> sum(n, 0.0);
  std::vector<int> cnt(n, 0);
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::size_t a = static_cast<std::size_t>(rep[static_cast<std::size_t>(t[k])]);
      for (int m = 1; m < 3; ++m)
      {
        const std::size_t b =
          static_cast<std::size_t>(rep[static_cast<std::size_t>(t[(k + m) % 3])]);
        if (boundary[a] && !boundary[b] && a != b)
        {
          sum[a] += h[b];
          ++cnt[a];
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (boundary[i] && rep[i] == static_cast<Index>(i))
    {
      h[i] = cnt[i] > 0 ? sum[i] / cnt[i] : 0.0;
    }
  }
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    out[i] = h[static_cast<std::size_t>(rep[i])];
  }
  return out;
}
}
