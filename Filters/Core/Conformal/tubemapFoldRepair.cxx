// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapFoldRepair.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
double SignedArea(const Polyline2& pos, const Triangle& t)
{
  const Vec2 a = pos[t[1]] - pos[t[0]];
  const Vec2 b = pos[t[2]] - pos[t[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

Index CountFoldedTriangles(const std::vector<Triangle>& triangles, const Polyline2& pos,
  int orientationSign, std::vector<char>* folded)
{
  Index count = 0;
  if (folded)
  {
    folded->assign(triangles.size(), 0);
  }
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const double a = orientationSign * SignedArea(pos, triangles[f]);
    if (!(a > 0.0))
    {
      ++count;
      if (folded)
      {
        (*folded)[f] = 1;
      }
    }
  }
  return count;
}

namespace
{
// Clips a convex polygon by the half-plane {x : n . x >= c}.
void ClipHalfPlane(std::vector<Vec2>& poly, const Vec2& n, double c)
{
  std::vector<Vec2> out;
  out.reserve(poly.size() + 2);
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i)
  {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % m];
    const double dp = n.dot(p) - c;
    const double dq = n.dot(q) - c;
    if (dp >= 0)
    {
      out.push_back(p);
    }
    if ((dp >= 0) != (dq >= 0))
    {
      const double s = dp / (dp - dq);
      out.push_back(p + s * (q - p));
    }
  }
  poly.swap(out);
}

// Area centroid of a convex polygon (falls back to the vertex mean for tiny polygons).
bool PolygonCentroid(const std::vector<Vec2>& poly, Vec2& centroid, double& area)
{
  if (poly.size() < 3)
  {
    return false;
  }
  double a = 0.0;
  Vec2 c(0, 0);
  const Vec2 o = poly[0];
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
  {
    const Vec2 p = poly[i] - o, q = poly[i + 1] - o;
    const double t = 0.5 * (p.x() * q.y() - p.y() * q.x());
    a += t;
    c += t * (p + q) / 3.0;
  }
  if (!(a > 0.0))
  {
    return false;
  }
  centroid = o + c / a;
  area = a;
  return true;
}
}

FoldRepairResult RepairFoldsLocally(const std::vector<Triangle>& triangles, Polyline2& pos,
  const std::vector<char>& fixed, int orientationSign, int maxPasses)
{
  FoldRepairResult result;
  const Index nv = static_cast<Index>(pos.size());
  if (static_cast<Index>(fixed.size()) != nv)
  {
    throw Error("fold repair: " + std::to_string(fixed.size()) + " fixed flags for " +
      std::to_string(nv) + " vertices");
  }
  std::vector<char> folded;
  result.FoldedBefore = CountFoldedTriangles(triangles, pos, orientationSign, &folded);
  result.FoldedAfter = result.FoldedBefore;
  if (result.FoldedBefore == 0)
  {
    return result;
  }
  // Vertex -> triangles.
  std::vector<Index> start(nv + 1, 0);
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[t[k] + 1];
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<Index> vf(start.back());
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < triangles.size(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        vf[fill[triangles[f][k]]++] = static_cast<Index>(f);
      }
    }
  }
  std::vector<char> active(nv, 0), moved(nv, 0);
  std::vector<Index> activeList;
  auto activate = [&](Index v) {
    if (!fixed[v] && !active[v])
    {
      active[v] = 1;
      activeList.push_back(v);
    }
  };
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    if (folded[f])
    {
      for (int k = 0; k < 3; ++k)
      {
        activate(triangles[f][k]);
      }
    }
  }
  auto starFolded = [&](Index v) {
    for (Index s = start[v]; s < start[v + 1]; ++s)
    {
      if (!(orientationSign * SignedArea(pos, triangles[vf[s]]) > 0.0))
      {
        return true;
      }
    }
    return false;
  };

  std::vector<Vec2> poly;
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    result.Passes = pass + 1;
    const std::vector<Index> list = activeList;
    for (Index v : list)
    {
      if (!starFolded(v))
      {
        continue;
      }
      // Kernel of the star: for each triangle (v, a, b), v must be on the correct side of ab.
      Vec2 lo = pos[v], hi = pos[v];
      for (Index s = start[v]; s < start[v + 1]; ++s)
      {
        for (int k = 0; k < 3; ++k)
        {
          lo = lo.cwiseMin(pos[triangles[vf[s]][k]]);
          hi = hi.cwiseMax(pos[triangles[vf[s]][k]]);
        }
      }
      const Vec2 pad = (hi - lo) + Vec2(1e-12, 1e-12);
      lo -= pad;
      hi += pad;
      poly = { lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y()) };
      for (Index s = start[v]; s < start[v + 1] && poly.size() >= 3; ++s)
      {
        const Triangle& t = triangles[vf[s]];
        int k = 0;
        while (t[k] != v)
        {
          ++k;
        }
        const Vec2 a = pos[t[(k + 1) % 3]];
        const Vec2 b = pos[t[(k + 2) % 3]];
        // orientationSign * cross(b - a, x - a) > 0  <=>  n . x >= n . a with n = s * perp.
        const Vec2 e = b - a;
        const Vec2 n = orientationSign * Vec2(-e.y(), e.x());
        ClipHalfPlane(poly, n, n.dot(a));
      }
      Vec2 c;
      double area;
      bool ok = PolygonCentroid(poly, c, area);
      if (ok)
      {
        const Vec2 old = pos[v];
        pos[v] = c;
        if (starFolded(v))
        {
          pos[v] = old;
          ok = false;
        }
        else
        {
          moved[v] = 1;
        }
      }
      if (!ok)
      {
        // Empty kernel: the neighbours are tangled too. Move v to the mean of its neighbours
        // (a Laplacian step: repeated, these converge to a Tutte embedding of the region, which
        // breaks dead-locks where two vertices each block the other) and let them move too.
        Vec2 mean(0, 0);
        double count = 0;
        for (Index s = start[v]; s < start[v + 1]; ++s)
        {
          for (int k = 0; k < 3; ++k)
          {
            const Index w = triangles[vf[s]][k];
            activate(w);
            if (w != v)
            {
              mean += pos[w];
              count += 1;
            }
          }
        }
        if (count > 0)
        {
          pos[v] = mean / count;
          moved[v] = 1;
        }
      }
    }
    result.FoldedAfter = CountFoldedTriangles(triangles, pos, orientationSign, &folded);
    if (result.FoldedAfter == 0)
    {
      break;
    }
    for (std::size_t f = 0; f < triangles.size(); ++f)
    {
      if (folded[f])
      {
        for (int k = 0; k < 3; ++k)
        {
          activate(triangles[f][k]);
        }
      }
    }
  }
  result.MovedVertices = std::count(moved.begin(), moved.end(), 1);
  return result;
}
}
