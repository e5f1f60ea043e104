// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapNavigation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace tubemap
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Inf = std::numeric_limits<double>::infinity();

// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5), as
// barycentric weights of a, b, c. Degenerate triangles fall through to their edges and vertices.
Vec3 ClosestBarycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return Vec3(1, 0, 0);
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return Vec3(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return Vec3(1 - v, v, 0);
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return Vec3(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return Vec3(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return Vec3(0, 1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) // a degenerate triangle whose regions did not catch p: its nearest edge
  {
    const Vec3* v[3] = { &a, &b, &c };
    double best = Inf;
    Vec3 bary(1, 0, 0);
    for (int e = 0; e < 3; ++e)
    {
      const Vec3& s = *v[e];
      const Vec3& t = *v[(e + 1) % 3];
      const Vec3 d = t - s;
      const double len2 = d.squaredNorm();
      const double u = len2 > 0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (s + u * d - p).squaredNorm();
      if (dist < best)
      {
        best = dist;
        bary.setZero();
        bary[e] = 1 - u;
        bary[(e + 1) % 3] = u;
      }
    }
    return bary;
  }
  const double v = vb / sum, w = vc / sum;
  return Vec3(1 - v - w, v, w);
}

// Squared distance from p to the box [lo, hi] (0 inside).
double BoxDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

struct Grid3
{
  Vec3 Lo = Vec3::Zero();
  double H = 1;
  std::array<Index, 3> N{ 1, 1, 1 };
  std::vector<Index> Start; // CSR over cells
  std::vector<Index> Items;

  Index CellIndex(Index i, Index j, Index k) const { return (k * N[1] + j) * N[0] + i; }
  Index Coord(double x, int a) const
  {
    const double c = std::floor((x - Lo[a]) / H);
    if (!(c > 0))
      return 0;
    return std::min<Index>(static_cast<Index>(c), N[a] - 1);
  }
};

// Bins boxes [lo_t, hi_t] into a uniform grid of cell size h (enlarged so that the cell count
// stays below maxCells).
template <int D>
void BuildGrid(const std::vector<Eigen::Matrix<double, D, 1>, Eigen::aligned_allocator<Eigen::Matrix<double, D, 1>>>& boxLo,
  const std::vector<Eigen::Matrix<double, D, 1>, Eigen::aligned_allocator<Eigen::Matrix<double, D, 1>>>& boxHi,
  double h, double maxCells, Grid3& g)
{
  using V = Eigen::Matrix<double, D, 1>;
  V lo = V::Constant(Inf), hi = V::Constant(-Inf);
  for (size_t t = 0; t < boxLo.size(); ++t)
  {
    lo = lo.cwiseMin(boxLo[t]);
    hi = hi.cwiseMax(boxHi[t]);
  }
  const V extent = (hi - lo).cwiseMax(V::Constant(1e-9));
  if (!(h > 0) || !std::isfinite(h))
  {
    h = extent.maxCoeff();
  }
  for (;;)
  {
    double cells = 1;
    for (int a = 0; a < D; ++a)
      cells *= std::floor(extent[a] / h) + 1;
    if (cells <= maxCells)
      break;
    h *= 1.25;
  }
  g.H = h;
  g.Lo.setZero();
  g.N = { 1, 1, 1 };
  for (int a = 0; a < D; ++a)
  {
    g.Lo[a] = lo[a];
    g.N[a] = static_cast<Index>(std::floor(extent[a] / h)) + 1;
  }
  const Index cellCount = g.N[0] * g.N[1] * g.N[2];
  g.Start.assign(static_cast<size_t>(cellCount + 1), 0);
  auto range = [&](size_t t, std::array<Index, 3>& a0, std::array<Index, 3>& a1) {
    a0 = { 0, 0, 0 };
    a1 = { 0, 0, 0 };
    for (int a = 0; a < D; ++a)
    {
      a0[a] = g.Coord(boxLo[t][a], a);
      a1[a] = g.Coord(boxHi[t][a], a);
    }
  };
  std::array<Index, 3> a0, a1;
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
    {
      for (Index c = 0; c < cellCount; ++c)
        g.Start[static_cast<size_t>(c + 1)] += g.Start[static_cast<size_t>(c)];
      g.Items.resize(static_cast<size_t>(g.Start.back()));
    }
    std::vector<Index> fill;
    if (pass == 1)
      fill.assign(g.Start.begin(), g.Start.end() - 1);
    for (size_t t = 0; t < boxLo.size(); ++t)
    {
      range(t, a0, a1);
      for (Index k = a0[2]; k <= a1[2]; ++k)
        for (Index j = a0[1]; j <= a1[1]; ++j)
          for (Index i = a0[0]; i <= a1[0]; ++i)
          {
            const Index c = g.CellIndex(i, j, k);
            if (pass == 0)
              ++g.Start[static_cast<size_t>(c + 1)];
            else
              g.Items[static_cast<size_t>(fill[static_cast<size_t>(c)]++)] = static_cast<Index>(t);
          }
    }
  }
}

std::string Name(const char* what, size_t i)
{
  std::ostringstream s;
  s << what << " " << i;
  return s.str();
}

// The batch form of a query: query(i) for i in [0, n), progress every 4096 queries.
template <class Query>
std::vector<MapNavigationHit> Batch(size_t n, const ProgressCallback& progress, Query&& query)
{
  std::vector<MapNavigationHit> out(n);
  for (size_t i = 0; i < n; ++i)
  {
    if (i % 4096 == 0)
      ReportProgress(progress, static_cast<double>(i) / static_cast<double>(n));
    out[i] = query(i);
  }
  ReportProgress(progress, 1.0);
  return out;
}
}

struct MapNavigation::Impl
{
  Polyline2 Map;
  Polyline3 Surface, Camera;
  std::vector<Triangle> Triangles;
  MapNavigationOptions Options;
  Polyline3 BoxLo, BoxHi; // per triangle 3D bounding box
  Grid3 G3; // 3D surface triangles
  Grid3 G2; // 2D map triangles (z extent 1 cell)

  void Fill(MapNavigationHit& hit, Index t, const Vec3& bary) const
  {
    const Triangle& tri = Triangles[static_cast<size_t>(t)];
    hit.Valid = true;
    hit.Triangle = t;
    hit.Barycentric = bary;
    hit.Map = Vec2::Zero();
    hit.Surface = Vec3::Zero();
    hit.Camera = Vec3::Zero();
    for (int k = 0; k < 3; ++k)
    {
      const size_t v = static_cast<size_t>(tri[static_cast<size_t>(k)]);
      hit.Map += bary[k] * Map[v];
      hit.Surface += bary[k] * Surface[v];
      hit.Camera += bary[k] * Camera[v];
    }
  }

  Vec3 MapPoint3(size_t v) const { return Vec3(Map[v].x(), Map[v].y(), 0.0); }
};

MapNavigation::MapNavigation(const Polyline2& map, const Polyline3& surface,
  const Polyline3& camera, const std::vector<Triangle>& triangles,
  const MapNavigationOptions& options)
  : P(std::make_unique<Impl>())
{
  if (triangles.empty())
    throw Error("navigation: the map mesh has no triangle");
  if (map.size() != surface.size() || camera.size() != surface.size())
  {
    std::ostringstream s;
    s << "navigation: the map has " << map.size() << " points but " << surface.size()
      << " 3D positions and " << camera.size() << " cameras (all three must match)";
    throw Error(s.str());
  }
  if (!(options.MapSnapDistance >= 0) || !(options.MaxSurfaceDistance > 0))
    throw Error("navigation: MapSnapDistance must be >= 0 and MaxSurfaceDistance > 0");
  const Index n = static_cast<Index>(map.size());
  for (size_t v = 0; v < map.size(); ++v)
  {
    if (!map[v].allFinite())
      throw Error("navigation: map position of " + Name("point", v) + " is not finite");
    if (!surface[v].allFinite())
      throw Error("navigation: 3D position of " + Name("point", v) + " is not finite");
    if (!camera[v].allFinite())
      throw Error("navigation: camera of " + Name("point", v) + " is not finite");
  }
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (Index v : triangles[t])
    {
      if (v < 0 || v >= n)
        throw Error("navigation: " + Name("triangle", t) + " refers to a point out of range");
    }
  }
  P->Map = map;
  P->Surface = surface;
  P->Camera = camera;
  P->Triangles = triangles;
  P->Options = options;

  const size_t T = triangles.size();
  Polyline3 lo3(T), hi3(T);
  Polyline2 lo2(T), hi2(T);
  double edge3 = 0, edge2 = 0;
  for (size_t t = 0; t < T; ++t)
  {
    const Triangle& tri = triangles[t];
    const Vec3& a = surface[static_cast<size_t>(tri[0])];
    const Vec3& b = surface[static_cast<size_t>(tri[1])];
    const Vec3& c = surface[static_cast<size_t>(tri[2])];
    lo3[t] = a.cwiseMin(b).cwiseMin(c);
    hi3[t] = a.cwiseMax(b).cwiseMax(c);
    edge3 += (b - a).norm() + (c - b).norm() + (a - c).norm();
    const Vec2& p = map[static_cast<size_t>(tri[0])];
    const Vec2& q = map[static_cast<size_t>(tri[1])];
    const Vec2& r = map[static_cast<size_t>(tri[2])];
    lo2[t] = p.cwiseMin(q).cwiseMin(r);
    hi2[t] = p.cwiseMax(q).cwiseMax(r);
    edge2 += (q - p).norm() + (r - q).norm() + (p - r).norm();
  }
  edge3 /= 3.0 * static_cast<double>(T);
  edge2 /= 3.0 * static_cast<double>(T);
  // About one to a few triangles per occupied cell; the cell count is capped so that a mesh with
  // a few huge triangles far apart cannot allocate an enormous empty grid.
  const double maxCells = std::max(4096.0, 8.0 * static_cast<double>(T));
  BuildGrid<3>(lo3, hi3, 2.0 * edge3, maxCells, P->G3);
  BuildGrid<2>(lo2, hi2, 2.0 * edge2, maxCells, P->G2);
  P->BoxLo = std::move(lo3);
  P->BoxHi = std::move(hi3);
}

MapNavigation::~MapNavigation() = default;
MapNavigation::MapNavigation(MapNavigation&&) noexcept = default;
MapNavigation& MapNavigation::operator=(MapNavigation&&) noexcept = default;

Index MapNavigation::NumberOfTriangles() const
{
  return static_cast<Index>(P->Triangles.size());
}

const MapNavigationOptions& MapNavigation::Options() const
{
  return P->Options;
}

MapNavigationHit MapNavigation::SurfaceToMap(const Vec3& p) const
{
  MapNavigationHit hit;
  if (!p.allFinite())
    return hit;
  const Impl& I = *P;
  const Grid3& g = I.G3;
  const std::array<Index, 3> c{ g.Coord(p.x(), 0), g.Coord(p.y(), 1), g.Coord(p.z(), 2) };
  double best = Inf;
  Index bestT = -1;
  Vec3 bestBary = Vec3::Zero();
  const double maxD = I.Options.MaxSurfaceDistance;
  for (Index k = 0;; ++k)
  {
    // Shell k: the cells at Chebyshev distance exactly k from c.
    const Index i0 = std::max<Index>(0, c[0] - k), i1 = std::min(g.N[0] - 1, c[0] + k);
    const Index j0 = std::max<Index>(0, c[1] - k), j1 = std::min(g.N[1] - 1, c[1] + k);
    const Index k0 = std::max<Index>(0, c[2] - k), k1 = std::min(g.N[2] - 1, c[2] + k);
    for (Index z = k0; z <= k1; ++z)
      for (Index y = j0; y <= j1; ++y)
      {
        const bool faceZY = std::abs(z - c[2]) == k || std::abs(y - c[1]) == k;
        for (Index x = i0; x <= i1; ++x)
        {
          if (!faceZY && std::abs(x - c[0]) != k)
          {
            // Interior of the shell's x range: jump to its far face.
            if (x < c[0] + k)
              x = std::max(x, c[0] + k - 1);
            continue;
          }
          // Cells and triangles whose boxes are farther than the best so far cannot win.
          const Vec3 cellLo = g.Lo + g.H * Vec3(static_cast<double>(x), static_cast<double>(y),
            static_cast<double>(z));
          if (BoxDistance2(p, cellLo, cellLo + Vec3::Constant(g.H)) > best)
            continue;
          const Index cell = g.CellIndex(x, y, z);
          for (Index s = g.Start[static_cast<size_t>(cell)]; s < g.Start[static_cast<size_t>(cell + 1)]; ++s)
          {
            const Index t = g.Items[static_cast<size_t>(s)];
            if (BoxDistance2(p, I.BoxLo[static_cast<size_t>(t)], I.BoxHi[static_cast<size_t>(t)]) > best)
              continue;
            const Triangle& tri = I.Triangles[static_cast<size_t>(t)];
            const Vec3& a = I.Surface[static_cast<size_t>(tri[0])];
            const Vec3& b = I.Surface[static_cast<size_t>(tri[1])];
            const Vec3& cc = I.Surface[static_cast<size_t>(tri[2])];
            const Vec3 bary = ClosestBarycentric(p, a, b, cc);
            const double d = (bary[0] * a + bary[1] * b + bary[2] * cc - p).squaredNorm();
            if (d < best || (d == best && t < bestT))
            {
              best = d;
              bestT = t;
              bestBary = bary;
            }
          }
        }
      }
    // Every triangle not seen yet lies in cells outside the block [c - k, c + k]: a lower bound
    // on its distance is the distance from p to the nearest unexplored half-space.
    double bound = Inf;
    for (int a = 0; a < 3; ++a)
    {
      if (c[a] - k > 0)
        bound = std::min(bound, std::max(0.0, p[a] - (g.Lo[a] + static_cast<double>(c[a] - k) * g.H)));
      if (c[a] + k < g.N[a] - 1)
        bound = std::min(bound, std::max(0.0, g.Lo[a] + static_cast<double>(c[a] + k + 1) * g.H - p[a]));
    }
    if (bound == Inf || best <= bound * bound || bound > maxD)
      break;
  }
  if (bestT < 0 || std::sqrt(best) > maxD)
    return hit;
  I.Fill(hit, bestT, bestBary);
  hit.Distance = std::sqrt(best);
  return hit;
}

MapNavigationHit MapNavigation::RayToMap(const Vec3& origin, const Vec3& direction) const
{
  MapNavigationHit hit;
  const double len = direction.norm();
  if (!origin.allFinite() || !direction.allFinite() || !(len > 0))
    return hit;
  const Impl& I = *P;
  const Grid3& g = I.G3;
  const Vec3 d = direction / len;
  // Clip the ray to the grid box [Lo, Lo + N h] (slab test).
  double tEnter = 0, tExit = std::min(I.Options.MaxSurfaceDistance, 1e300);
  for (int a = 0; a < 3; ++a)
  {
    const double lo = g.Lo[a], hi = g.Lo[a] + static_cast<double>(g.N[a]) * g.H;
    if (d[a] == 0)
    {
      if (origin[a] < lo || origin[a] > hi)
        return hit;
      continue;
    }
    double t0 = (lo - origin[a]) / d[a], t1 = (hi - origin[a]) / d[a];
    if (t0 > t1)
      std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (tEnter > tExit)
    return hit;
  // Amanatides-Woo traversal from the entry point.
  const Vec3 start = origin + tEnter * d;
  std::array<Index, 3> cell{ g.Coord(start.x(), 0), g.Coord(start.y(), 1), g.Coord(start.z(), 2) };
  std::array<Index, 3> step{ 0, 0, 0 };
  Vec3 tMax, tDelta;
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] > 0)
    {
      step[a] = 1;
      tMax[a] = (g.Lo[a] + static_cast<double>(cell[a] + 1) * g.H - origin[a]) / d[a];
      tDelta[a] = g.H / d[a];
    }
    else if (d[a] < 0)
    {
      step[a] = -1;
      tMax[a] = (g.Lo[a] + static_cast<double>(cell[a]) * g.H - origin[a]) / d[a];
      tDelta[a] = -g.H / d[a];
    }
    else
    {
      tMax[a] = Inf;
      tDelta[a] = Inf;
    }
  }
  double bestT = Inf;
  Index bestTri = -1;
  Vec3 bestBary = Vec3::Zero();
  const double eps = 1e-12;
  for (;;)
  {
    const Index ci = g.CellIndex(cell[0], cell[1], cell[2]);
    for (Index s = g.Start[static_cast<size_t>(ci)]; s < g.Start[static_cast<size_t>(ci + 1)]; ++s)
    {
      const Index t = g.Items[static_cast<size_t>(s)];
      const Triangle& tri = I.Triangles[static_cast<size_t>(t)];
      const Vec3& a = I.Surface[static_cast<size_t>(tri[0])];
      const Vec3& b = I.Surface[static_cast<size_t>(tri[1])];
      const Vec3& c = I.Surface[static_cast<size_t>(tri[2])];
      // Moller-Trumbore, both orientations, edges inclusive.
      const Vec3 e1 = b - a, e2 = c - a;
      const Vec3 pv = d.cross(e2);
      const double det = e1.dot(pv);
      if (std::abs(det) < 1e-300)
        continue;
      const double inv = 1.0 / det;
      const Vec3 tv = origin - a;
      const double u = tv.dot(pv) * inv;
      if (u < -eps || u > 1 + eps)
        continue;
      const Vec3 qv = tv.cross(e1);
      const double v = d.dot(qv) * inv;
      if (v < -eps || u + v > 1 + eps)
        continue;
      const double tt = e2.dot(qv) * inv;
      if (tt <= 0 || tt > I.Options.MaxSurfaceDistance)
        continue;
      if (tt < bestT || (tt == bestT && t < bestTri))
      {
        bestT = tt;
        bestTri = t;
        bestBary = Vec3(1 - u - v, u, v);
      }
    }
    const int a = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    // A hit closer than the exit of this cell cannot be beaten by later cells.
    if (bestT <= tMax[a] || tMax[a] > tExit)
      break;
    cell[a] += step[a];
    if (cell[a] < 0 || cell[a] >= g.N[a])
      break;
    tMax[a] += tDelta[a];
  }
  if (bestTri < 0)
    return hit;
  bestBary = bestBary.cwiseMax(0.0);
  bestBary /= bestBary.sum();
  I.Fill(hit, bestTri, bestBary);
  hit.Distance = bestT;
  return hit;
}

MapNavigationHit MapNavigation::MapToSurface(const Vec2& q) const
{
  MapNavigationHit hit;
  if (!q.allFinite())
    return hit;
  const Impl& I = *P;
  const Grid3& g = I.G2;
  auto inGrid = [&](int a, double x) {
    return x >= g.Lo[a] - I.Options.MapSnapDistance &&
      x <= g.Lo[a] + static_cast<double>(g.N[a]) * g.H + I.Options.MapSnapDistance;
  };
  if (!inGrid(0, q.x()) || !inGrid(1, q.y()))
    return hit;
  // Containment in the cell of q.
  {
    const Index ci = g.CellIndex(g.Coord(q.x(), 0), g.Coord(q.y(), 1), 0);
    double bestMin = -Inf;
    Index bestT = -1;
    Vec3 bestBary = Vec3::Zero();
    for (Index s = g.Start[static_cast<size_t>(ci)]; s < g.Start[static_cast<size_t>(ci + 1)]; ++s)
    {
      const Index t = g.Items[static_cast<size_t>(s)];
      const Triangle& tri = I.Triangles[static_cast<size_t>(t)];
      const Vec2& a = I.Map[static_cast<size_t>(tri[0])];
      const Vec2& b = I.Map[static_cast<size_t>(tri[1])];
      const Vec2& c = I.Map[static_cast<size_t>(tri[2])];
      const Vec2 e1 = b - a, e2 = c - a, w = q - a;
      const double det = e1.x() * e2.y() - e1.y() * e2.x();
      if (!(std::abs(det) > 1e-300))
        continue; // a degenerate map triangle: only the snapping below can pick it
      const double u = (w.x() * e2.y() - w.y() * e2.x()) / det;
      const double v = (e1.x() * w.y() - e1.y() * w.x()) / det;
      const Vec3 bary(1 - u - v, u, v);
      const double m = bary.minCoeff();
      if (m >= -1e-12 && (m > bestMin || (m == bestMin && t < bestT)))
      {
        bestMin = m;
        bestT = t;
        bestBary = bary.cwiseMax(0.0) / bary.cwiseMax(0.0).sum();
      }
    }
    if (bestT >= 0)
    {
      I.Fill(hit, bestT, bestBary);
      hit.Distance = 0;
      return hit;
    }
  }
  const double snap = I.Options.MapSnapDistance;
  if (!(snap > 0))
    return hit;
  // Outside every triangle: the nearest map point within snap, from the cells the snap square
  // overlaps.
  const Index x0 = g.Coord(q.x() - snap, 0), x1 = g.Coord(q.x() + snap, 0);
  const Index y0 = g.Coord(q.y() - snap, 1), y1 = g.Coord(q.y() + snap, 1);
  const Vec3 p(q.x(), q.y(), 0.0);
  double best = Inf;
  Index bestT = -1;
  Vec3 bestBary = Vec3::Zero();
  for (Index y = y0; y <= y1; ++y)
    for (Index x = x0; x <= x1; ++x)
    {
      const Index ci = g.CellIndex(x, y, 0);
      for (Index s = g.Start[static_cast<size_t>(ci)]; s < g.Start[static_cast<size_t>(ci + 1)]; ++s)
      {
        const Index t = g.Items[static_cast<size_t>(s)];
        const Triangle& tri = I.Triangles[static_cast<size_t>(t)];
        const Vec3 a = I.MapPoint3(static_cast<size_t>(tri[0]));
        const Vec3 b = I.MapPoint3(static_cast<size_t>(tri[1]));
        const Vec3 c = I.MapPoint3(static_cast<size_t>(tri[2]));
        const Vec3 bary = ClosestBarycentric(p, a, b, c);
        const double dist = (bary[0] * a + bary[1] * b + bary[2] * c - p).squaredNorm();
        if (dist < best || (dist == best && t < bestT))
        {
          best = dist;
          bestT = t;
          bestBary = bary;
        }
      }
    }
  if (bestT < 0 || std::sqrt(best) > snap)
    return hit;
  I.Fill(hit, bestT, bestBary);
  hit.Distance = std::sqrt(best);
  return hit;
}

std::vector<MapNavigationHit> MapNavigation::SurfaceToMap(
  const Polyline3& points, const ProgressCallback& progress) const
{
  return Batch(points.size(), progress, [&](size_t i) { return SurfaceToMap(points[i]); });
}

std::vector<MapNavigationHit> MapNavigation::RayToMap(
  const Polyline3& origins, const Polyline3& directions, const ProgressCallback& progress) const
{
  if (origins.size() != directions.size())
  {
    std::ostringstream s;
    s << "navigation: " << origins.size() << " ray origins but " << directions.size()
      << " directions";
    throw Error(s.str());
  }
  return Batch(
    origins.size(), progress, [&](size_t i) { return RayToMap(origins[i], directions[i]); });
}

std::vector<MapNavigationHit> MapNavigation::MapToSurface(
  const Polyline2& points, const ProgressCallback& progress) const
{
  return Batch(points.size(), progress, [&](size_t i) { return MapToSurface(points[i]); });
}
}
