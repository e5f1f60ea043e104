// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapConstrainedDelaunay.h"

#include "tubemapRobustPredicates.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <sstream>
#include <utility>

namespace tubemap
{
namespace
{
using predicates::InCircle;
using predicates::Orient2D;

constexpr double Pi = 3.14159265358979323846;

std::string Str(double v)
{
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Validation.

// Whether the closed segments [a, b] and [c, d] share a point (exact).
bool ClosedSegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  const double o1 = Orient2D(a, b, c), o2 = Orient2D(a, b, d);
  if ((o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0))
  {
    return false;
  }
  const double o3 = Orient2D(c, d, a), o4 = Orient2D(c, d, b);
  if ((o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0))
  {
    return false;
  }
  if (o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0)
  {
    // Collinear: they meet when their bounding boxes overlap (exact comparisons).
    return std::max(std::min(a.x(), b.x()), std::min(c.x(), d.x())) <=
      std::min(std::max(a.x(), b.x()), std::max(c.x(), d.x())) &&
      std::max(std::min(a.y(), b.y()), std::min(c.y(), d.y())) <=
      std::min(std::max(a.y(), b.y()), std::max(c.y(), d.y()));
  }
  return true;
}

// Segments i = (p[i], p[i+1]) are binned into grid cells along their length (column by column,
// O(length / cell) cells each); pairs sharing a cell are tested exactly. Throws on the first
// intersecting pair.
void CheckSimple(const Polyline2& p)
{
  const Index n = static_cast<Index>(p.size());
  Vec2 lo = p[0], hi = p[0];
  double total = 0.0;
  for (Index i = 0; i < n; ++i)
  {
    lo = lo.cwiseMin(p[i]);
    hi = hi.cwiseMax(p[i]);
    total += (p[(i + 1) % n] - p[i]).norm();
  }
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  // Cell: the mean segment length, but no more than about 4096 cells per axis.
  const double h = std::max(total / static_cast<double>(n), extent / 4096.0);
  const auto cx = [&](double x) { return static_cast<std::int64_t>(std::floor((x - lo.x()) / h)); };
  const auto cy = [&](double y) { return static_cast<std::int64_t>(std::floor((y - lo.y()) / h)); };
  const std::int64_t ny = cy(hi.y()) + 2;
  std::vector<std::pair<std::int64_t, Index>> cells;
  cells.reserve(static_cast<std::size_t>(4 * n));
  for (Index i = 0; i < n; ++i)
  {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % n];
    const std::int64_t x0 = cx(std::min(a.x(), b.x())), x1 = cx(std::max(a.x(), b.x()));
    const double pad = 1e-7 * h; // conservative against rounding of the slab end points
    for (std::int64_t ix = x0; ix <= x1; ++ix)
    {
      double ylo, yhi;
      if (x0 == x1 || b.x() == a.x())
      {
        ylo = std::min(a.y(), b.y());
        yhi = std::max(a.y(), b.y());
      }
      else
      {
        const double xs = std::max(std::min(a.x(), b.x()), lo.x() + ix * h);
        const double xe = std::min(std::max(a.x(), b.x()), lo.x() + (ix + 1) * h);
        const double t0 = (xs - a.x()) / (b.x() - a.x()), t1 = (xe - a.x()) / (b.x() - a.x());
        const double y0 = a.y() + t0 * (b.y() - a.y()), y1 = a.y() + t1 * (b.y() - a.y());
        ylo = std::max(std::min(y0, y1) - pad, std::min(a.y(), b.y()));
        yhi = std::min(std::max(y0, y1) + pad, std::max(a.y(), b.y()));
      }
      for (std::int64_t iy = cy(ylo); iy <= cy(yhi); ++iy)
      {
        cells.emplace_back(ix * ny + iy, i);
      }
    }
  }
  std::sort(cells.begin(), cells.end());
  for (std::size_t s = 0; s < cells.size();)
  {
    std::size_t e = s;
    while (e < cells.size() && cells[e].first == cells[s].first)
    {
      ++e;
    }
    for (std::size_t u = s; u < e; ++u)
    {
      for (std::size_t w = u + 1; w < e; ++w)
      {
        Index i = cells[u].second, j = cells[w].second;
        if (i == j)
        {
          continue;
        }
        if (i > j)
        {
          std::swap(i, j);
        }
        const Vec2& a = p[i];
        const Vec2& b = p[(i + 1) % n];
        const Vec2& c = p[j];
        const Vec2& d = p[(j + 1) % n];
        bool bad = false;
        if (j == i + 1 || (i == 0 && j == n - 1))
        {
          // Neighbours share one vertex s; they must not fold back onto each other.
          const Vec2& sv = (j == i + 1) ? b : a;
          const Vec2& u1 = (j == i + 1) ? a : b;
          const Vec2& w1 = (j == i + 1) ? d : c;
          if (n == 3)
          {
            bad = Orient2D(p[0], p[1], p[2]) == 0;
          }
          else
          {
            bad = Orient2D(u1, sv, w1) == 0 && (u1 - sv).dot(w1 - sv) > 0;
          }
        }
        else
        {
          bad = ClosedSegmentsMeet(a, b, c, d);
        }
        if (bad)
        {
          throw Error("polygon is not simple: edge " + std::to_string(i) + " (points " +
            std::to_string(i) + "-" + std::to_string((i + 1) % n) + ") and edge " +
            std::to_string(j) + " (points " + std::to_string(j) + "-" +
            std::to_string((j + 1) % n) + ") intersect");
        }
      }
    }
    s = e;
  }
}

void ValidatePolygon(const Polyline2& p)
{
  const Index n = static_cast<Index>(p.size());
  if (n < 3)
  {
    throw Error("polygon has " + std::to_string(n) + " points; at least 3 are needed");
  }
  for (Index i = 0; i < n; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      const double v = p[i][k];
      if (!std::isfinite(v))
      {
        throw Error("polygon point " + std::to_string(i) + " is not finite (NaN or Inf)");
      }
      const double m = std::fabs(v);
      if (m > 1e70 || (m != 0.0 && m < 1e-70))
      {
        throw Error("polygon point " + std::to_string(i) + " has coordinate " + Str(v) +
          " outside [1e-70, 1e70] in magnitude, where the exact predicates are exact");
      }
    }
  }
  for (Index i = 0; i < n; ++i)
  {
    const Index j = (i + 1) % n;
    if (p[i] == p[j])
    {
      throw Error("polygon has repeated consecutive points " + std::to_string(i) + " and " +
        std::to_string(j) + (j == 0 ? " (do not repeat the first point at the end)" : ""));
    }
  }
  bool collinear = true;
  for (Index i = 2; i < n && collinear; ++i)
  {
    collinear = Orient2D(p[0], p[1], p[i]) == 0;
  }
  if (collinear)
  {
    throw Error("polygon has zero area (all its points are collinear)");
  }
  CheckSimple(p);
}

// ---------------------------------------------------------------------------------------------
// The triangulation: triangles with neighbours; edge i of a triangle is opposite vertex i,
// joining v[i+1] and v[i+2]; n[i] = -1 marks a polygon (boundary, constrained) edge.
struct Tri
{
  std::array<Index, 3> v;
  std::array<Index, 3> n;
};

inline int Next(int i)
{
  return i == 2 ? 0 : i + 1;
}
inline int Prev(int i)
{
  return i == 0 ? 2 : i - 1;
}

class Mesh
{
public:
  Polyline2 P;
  std::vector<Tri> T;
  Index Flips = 0;
  std::vector<Index> Touched; // triangles created or changed since the last clear
  std::uint32_t Rng = 12345u;

  int IndexOf(Index t, Index vtx) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (T[t].v[k] == vtx)
      {
        return k;
      }
    }
    return -1;
  }

  int NeighborIndex(Index u, Index t) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (T[u].n[k] == t)
      {
        return k;
      }
    }
    return -1;
  }

  void ReplaceNeighbor(Index u, Index oldT, Index newT)
  {
    if (u < 0)
    {
      return;
    }
    const int k = NeighborIndex(u, oldT);
    if (k >= 0)
    {
      T[u].n[k] = newT;
    }
  }

  // Whether edge i of t is locally Delaunay (or a boundary edge).
  bool LocallyDelaunay(Index t, int i) const
  {
    const Index u = T[t].n[i];
    if (u < 0)
    {
      return true;
    }
    const int j = NeighborIndex(u, t);
    const Tri& a = T[t];
    return InCircle(P[a.v[0]], P[a.v[1]], P[a.v[2]], P[T[u].v[j]]) <= 0;
  }

  // Flips edge i of t. t = (a, b, c) with a = v[i]; the neighbour u holds d across (b, c).
  // Afterwards t = (a, b, d) and u = (a, d, c), a at index 0 in both. Returns false (and
  // changes nothing) when the quadrilateral is not strictly convex.
  bool Flip(Index t, int i, Index& uOut)
  {
    const Index u = T[t].n[i];
    const int j = NeighborIndex(u, t);
    const Index a = T[t].v[i], b = T[t].v[Next(i)], c = T[t].v[Prev(i)];
    const Index d = T[u].v[j];
    if (Orient2D(P[a], P[b], P[d]) <= 0 || Orient2D(P[a], P[d], P[c]) <= 0)
    {
      return false;
    }
    const Index nCA = T[t].n[Next(i)], nAB = T[t].n[Prev(i)];
    const Index nBD = T[u].n[Next(j)], nDC = T[u].n[Prev(j)];
    T[t].v = { a, b, d };
    T[t].n = { nBD, u, nAB };
    T[u].v = { a, d, c };
    T[u].n = { nDC, nCA, t };
    ReplaceNeighbor(nBD, u, t);
    ReplaceNeighbor(nCA, t, u);
    ++Flips;
    Touched.push_back(t);
    Touched.push_back(u);
    uOut = u;
    return true;
  }

  // Lawson flips over a queue of edges (triangle, directed edge a -> b) until all are locally
  // Delaunay; flipped edges queue their quadrilateral's four outer edges.
  void LawsonAll()
  {
    std::vector<std::array<Index, 3>> stack;
    stack.reserve(T.size() * 3);
    for (Index t = 0; t < static_cast<Index>(T.size()); ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        if (T[t].n[i] > t)
        {
          stack.push_back({ t, T[t].v[Next(i)], T[t].v[Prev(i)] });
        }
      }
    }
    while (!stack.empty())
    {
      const auto e = stack.back();
      stack.pop_back();
      const Index t = e[0];
      int i = -1;
      for (int k = 0; k < 3; ++k)
      {
        if (T[t].v[Next(k)] == e[1] && T[t].v[Prev(k)] == e[2])
        {
          i = k;
        }
      }
      if (i < 0 || T[t].n[i] < 0 || LocallyDelaunay(t, i))
      {
        continue;
      }
      Index u;
      if (!Flip(t, i, u))
      {
        continue;
      }
      // t = (a, b, d): outer edges 0 (b, d) and 2 (a, b); u = (a, d, c): 0 (d, c), 1 (c, a).
      stack.push_back({ t, T[t].v[1], T[t].v[2] });
      stack.push_back({ t, T[t].v[0], T[t].v[1] });
      stack.push_back({ u, T[u].v[1], T[u].v[2] });
      stack.push_back({ u, T[u].v[2], T[u].v[0] });
    }
  }

  // Restores the Delaunay property around the new vertex p: each queued triangle holds p
  // and its edge opposite p is tested.
  void LegalizeAround(Index p, std::vector<Index>& stack)
  {
    while (!stack.empty())
    {
      const Index t = stack.back();
      stack.pop_back();
      const int k = IndexOf(t, p);
      if (k < 0 || T[t].n[k] < 0 || LocallyDelaunay(t, k))
      {
        continue;
      }
      Index u;
      if (Flip(t, k, u))
      {
        stack.push_back(t);
        stack.push_back(u);
      }
    }
  }

  enum class Where
  {
    Inside,
    OnEdge,
    OnVertex,
    Blocked, // the walk met a boundary edge with p beyond it
    Failed
  };
  struct Location
  {
    Where where = Where::Failed;
    Index tri = -1;
    int edge = -1;
  };

  // Visibility walk from triangle `start` towards p, never crossing a boundary edge.
  Location Locate(Index start, const Vec2& p)
  {
    Location loc;
    Index t = start;
    const Index limit = 4 * static_cast<Index>(T.size()) + 100;
    for (Index step = 0; step < limit; ++step)
    {
      Rng = Rng * 1664525u + 1013904223u;
      const int r = static_cast<int>((Rng >> 16) % 3u);
      double o[3];
      bool moved = false;
      for (int s = 0; s < 3; ++s)
      {
        const int i = (r + s) % 3;
        o[i] = Orient2D(P[T[t].v[Next(i)]], P[T[t].v[Prev(i)]], p);
        if (o[i] < 0)
        {
          if (T[t].n[i] < 0)
          {
            loc.where = Where::Blocked;
            loc.tri = t;
            loc.edge = i;
            return loc;
          }
          t = T[t].n[i];
          moved = true;
          break;
        }
      }
      if (moved)
      {
        continue;
      }
      int zeros = 0, ze = -1;
      for (int i = 0; i < 3; ++i)
      {
        if (o[i] == 0)
        {
          ++zeros;
          ze = i;
        }
      }
      loc.tri = t;
      loc.where = zeros == 0 ? Where::Inside : (zeros == 1 ? Where::OnEdge : Where::OnVertex);
      loc.edge = ze;
      return loc;
    }
    return loc;
  }

  // Inserts point p (index pi in P) strictly inside triangle t, then legalizes.
  void InsertInside(Index t, Index pi)
  {
    const Index a = T[t].v[0], b = T[t].v[1], c = T[t].v[2];
    const Index na = T[t].n[0], nb = T[t].n[1], nc = T[t].n[2];
    const Index t1 = static_cast<Index>(T.size()), t2 = t1 + 1;
    T.resize(T.size() + 2);
    T[t] = { { a, b, pi }, { t1, t2, nc } };
    T[t1] = { { b, c, pi }, { t2, t, na } };
    T[t2] = { { c, a, pi }, { t, t1, nb } };
    ReplaceNeighbor(na, t, t1);
    ReplaceNeighbor(nb, t, t2);
    Touched.insert(Touched.end(), { t, t1, t2 });
    std::vector<Index> stack{ t, t1, t2 };
    LegalizeAround(pi, stack);
  }

  // Inserts point p (index pi) on the interior edge i of t, then legalizes.
  void InsertOnEdge(Index t, int i, Index pi)
  {
    const Index u = T[t].n[i];
    const int j = NeighborIndex(u, t);
    const Index a = T[t].v[i], b = T[t].v[Next(i)], c = T[t].v[Prev(i)];
    const Index d = T[u].v[j];
    const Index nCA = T[t].n[Next(i)], nAB = T[t].n[Prev(i)];
    const Index nBD = T[u].n[Next(j)], nDC = T[u].n[Prev(j)];
    const Index t1 = static_cast<Index>(T.size()), t3 = t1 + 1;
    T.resize(T.size() + 2);
    T[t] = { { a, b, pi }, { t3, t1, nAB } };
    T[t1] = { { a, pi, c }, { u, nCA, t } };
    T[u] = { { d, c, pi }, { t1, t3, nDC } };
    T[t3] = { { d, pi, b }, { t, nBD, u } };
    ReplaceNeighbor(nCA, t, t1);
    ReplaceNeighbor(nBD, u, t3);
    Touched.insert(Touched.end(), { t, t1, u, t3 });
    std::vector<Index> stack{ t, t1, u, t3 };
    LegalizeAround(pi, stack);
  }
};

// Ear clipping of the polygon in counter-clockwise order `order` (indices into P).
void EarClip(Mesh& m, const std::vector<Index>& order, const ProgressCallback& progress)
{
  const Index n = static_cast<Index>(order.size());
  const Polyline2& P = m.P;
  std::vector<Index> prev(n), next(n);
  for (Index k = 0; k < n; ++k)
  {
    prev[k] = (k + n - 1) % n;
    next[k] = (k + 1) % n;
  }
  std::vector<char> alive(n, 1);

  // Vertex grid over the bounding box, about 2 vertices per cell.
  Vec2 lo = P[order[0]], hi = P[order[0]];
  for (Index k = 0; k < n; ++k)
  {
    lo = lo.cwiseMin(P[order[k]]);
    hi = hi.cwiseMax(P[order[k]]);
  }
  const double w = std::max(hi.x() - lo.x(), 1e-300), hgt = std::max(hi.y() - lo.y(), 1e-300);
  double cell = std::sqrt(w * hgt / (0.5 * static_cast<double>(n)));
  cell = std::max({ cell, w / 2048.0, hgt / 2048.0 });
  const Index gx = static_cast<Index>(w / cell) + 1, gy = static_cast<Index>(hgt / cell) + 1;
  const auto cellX = [&](double x) {
    return std::min(gx - 1, std::max<Index>(0, static_cast<Index>((x - lo.x()) / cell)));
  };
  const auto cellY = [&](double y) {
    return std::min(gy - 1, std::max<Index>(0, static_cast<Index>((y - lo.y()) / cell)));
  };
  std::vector<Index> start(gx * gy + 1, 0), items(n);
  for (Index k = 0; k < n; ++k)
  {
    ++start[cellX(P[order[k]].x()) * gy + cellY(P[order[k]].y()) + 1];
  }
  for (Index c = 0; c < gx * gy; ++c)
  {
    start[c + 1] += start[c];
  }
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index k = 0; k < n; ++k)
    {
      items[fill[cellX(P[order[k]].x()) * gy + cellY(P[order[k]].y())]++] = k;
    }
  }

  const auto isEar = [&](Index k) {
    const Index pk = prev[k], nk = next[k];
    const Vec2& a = P[order[pk]];
    const Vec2& b = P[order[k]];
    const Vec2& c = P[order[nk]];
    if (Orient2D(a, b, c) <= 0)
    {
      return false;
    }
    const double x0 = std::min({ a.x(), b.x(), c.x() }), x1 = std::max({ a.x(), b.x(), c.x() });
    const double y0 = std::min({ a.y(), b.y(), c.y() }), y1 = std::max({ a.y(), b.y(), c.y() });
    for (Index ix = cellX(x0); ix <= cellX(x1); ++ix)
    {
      for (Index iy = cellY(y0); iy <= cellY(y1); ++iy)
      {
        const Index cidx = ix * gy + iy;
        for (Index s = start[cidx]; s < start[cidx + 1]; ++s)
        {
          const Index q = items[s];
          if (!alive[q] || q == pk || q == k || q == nk)
          {
            continue;
          }
          const Vec2& v = P[order[q]];
          if (v.x() < x0 || v.x() > x1 || v.y() < y0 || v.y() > y1)
          {
            continue;
          }
          if (Orient2D(a, b, v) >= 0 && Orient2D(b, c, v) >= 0 && Orient2D(c, a, v) >= 0)
          {
            return false;
          }
        }
      }
    }
    return true;
  };

  // Best-shaped ears first (largest smallest angle): the result is close to Delaunay, so the
  // Lawson flips that follow stay few (a plain cyclic scan builds fans that need O(n^2) flips).
  const auto earKey = [&](Index k) {
    const Vec2& a = P[order[prev[k]]];
    const Vec2& b = P[order[k]];
    const Vec2& c = P[order[next[k]]];
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return cross * std::min({ la, lb, lc }) / (la * lb * lc); // sin of the smallest angle
  };
  std::vector<std::uint32_t> version(n, 0);
  std::vector<std::pair<double, std::pair<Index, std::uint32_t>>> heap;
  const auto push = [&](Index k) {
    ++version[k];
    if (isEar(k))
    {
      heap.push_back({ earKey(k), { k, version[k] } });
      std::push_heap(heap.begin(), heap.end());
    }
  };
  m.T.reserve(static_cast<std::size_t>(3 * n));
  for (Index k = 0; k < n; ++k)
  {
    push(k);
  }
  Index remaining = n, cur = 0;
  bool rescanned = false;
  while (remaining > 3)
  {
    if (heap.empty())
    {
      // Removing a vertex can turn a vertex with unchanged neighbours into an ear; rescan.
      if (rescanned)
      {
        throw Error("internal error: ear clipping found no ear among " +
          std::to_string(remaining) + " remaining vertices");
      }
      rescanned = true;
      for (Index k = 0; k < n; ++k)
      {
        if (alive[k])
        {
          push(k);
        }
      }
      continue;
    }
    std::pop_heap(heap.begin(), heap.end());
    const auto [k, ver] = heap.back().second;
    heap.pop_back();
    if (!alive[k] || version[k] != ver)
    {
      continue;
    }
    rescanned = false;
    const Index pk = prev[k], nk = next[k];
    m.T.push_back({ { order[pk], order[k], order[nk] }, { -1, -1, -1 } });
    alive[k] = 0;
    next[pk] = nk;
    prev[nk] = pk;
    --remaining;
    cur = nk;
    push(pk);
    push(nk);
    if ((remaining & 1023) == 0)
    {
      ReportProgress(progress, 0.1 * (1.0 - static_cast<double>(remaining) / n));
    }
  }
  const Index pk = prev[cur], nk = next[cur];
  if (Orient2D(P[order[pk]], P[order[cur]], P[order[nk]]) <= 0)
  {
    throw Error("internal error: ear clipping left a degenerate last triangle");
  }
  m.T.push_back({ { order[pk], order[cur], order[nk] }, { -1, -1, -1 } });
}

// Fills the neighbour links of a triangle soup over points 0..np-1.
void LinkNeighbors(Mesh& m, Index np)
{
  std::vector<std::pair<std::uint64_t, Index>> edges;
  edges.reserve(m.T.size() * 3);
  for (Index t = 0; t < static_cast<Index>(m.T.size()); ++t)
  {
    for (int i = 0; i < 3; ++i)
    {
      const Index a = m.T[t].v[Next(i)], b = m.T[t].v[Prev(i)];
      const std::uint64_t key =
        static_cast<std::uint64_t>(std::min(a, b)) * static_cast<std::uint64_t>(np) +
        static_cast<std::uint64_t>(std::max(a, b));
      edges.emplace_back(key, 3 * t + i);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t s = 0; s < edges.size();)
  {
    std::size_t e = s;
    while (e < edges.size() && edges[e].first == edges[s].first)
    {
      ++e;
    }
    if (e - s > 2)
    {
      throw Error("internal error: an edge is shared by more than two triangles");
    }
    if (e - s == 2)
    {
      const Index x = edges[s].second, y = edges[s + 1].second;
      m.T[x / 3].n[x % 3] = y / 3;
      m.T[y / 3].n[y % 3] = x / 3;
    }
    s = e;
  }
}

// Static grid of the polygon edges' diametral disks, for exact-enough encroachment queries.
class SegmentGrid
{
public:
  SegmentGrid(const Polyline2& p, Index n)
    : P(p)
    , N(n)
  {
    Lo = P[0];
    Vec2 hi = P[0];
    double total = 0.0;
    for (Index i = 0; i < n; ++i)
    {
      Lo = Lo.cwiseMin(P[i]);
      hi = hi.cwiseMax(P[i]);
      total += (P[(i + 1) % n] - P[i]).norm();
    }
    const double w = hi.x() - Lo.x(), h = hi.y() - Lo.y();
    Cell = std::max({ 2.0 * total / n, std::sqrt(w * h / (8.0 * n)), w / 4096.0, h / 4096.0 });
    // Queries are Steiner candidates inside the polygon, hence inside its bounding box: the
    // grid covers the box only and each disk is clipped to it (at most about 8 n cells).
    GX = static_cast<Index>(w / Cell) + 1;
    GY = static_cast<Index>(h / Cell) + 1;
    std::vector<std::pair<Index, Index>> pairs;
    for (Index i = 0; i < n; ++i)
    {
      const Vec2 c = 0.5 * (P[i] + P[(i + 1) % n]);
      const double r = 0.5 * (P[(i + 1) % n] - P[i]).norm();
      const Index x0 = std::max<Index>(0, CX(c.x() - r)), x1 = std::min(GX - 1, CX(c.x() + r));
      const Index y0 = std::max<Index>(0, CY(c.y() - r)), y1 = std::min(GY - 1, CY(c.y() + r));
      for (Index ix = x0; ix <= x1; ++ix)
      {
        for (Index iy = y0; iy <= y1; ++iy)
        {
          pairs.emplace_back(ix * GY + iy, i);
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    Start.assign(GX * GY + 1, 0);
    Items.resize(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
      ++Start[pairs[k].first + 1];
      Items[k] = pairs[k].second;
    }
    for (Index c = 0; c < GX * GY; ++c)
    {
      Start[c + 1] += Start[c];
    }
  }

  // An edge that q encroaches, or -1: q lies strictly inside the edge's diametral circle and
  // the triangle (edge, q) would have an angle below minBaseAngle (radians) at one of the
  // edge's end points, i.e. q is too close to the edge to be connected to it.
  Index Encroached(const Vec2& q, double minBaseAngle) const
  {
    const Index ix = CX(q.x()), iy = CY(q.y());
    if (ix < 0 || iy < 0 || ix >= GX || iy >= GY)
    {
      return -1; // outside the polygon's bounding box: not a candidate anyway
    }
    const double tanMin = std::tan(minBaseAngle);
    const Index c = ix * GY + iy;
    for (Index s = Start[c]; s < Start[c + 1]; ++s)
    {
      const Index i = Items[s];
      const Vec2& a = P[i];
      const Vec2& b = P[(i + 1) % N];
      if ((q - a).dot(q - b) >= 0)
      {
        continue;
      }
      // Inside the circle the base angles are acute; tan(angle at a) = |cross| / dot.
      const Vec2 e = b - a;
      const double cross = std::fabs(e.x() * (q - a).y() - e.y() * (q - a).x());
      const double da = e.dot(q - a), db = -e.dot(q - b);
      if (cross < tanMin * da || cross < tanMin * db)
      {
        return i;
      }
    }
    return -1;
  }

private:
  Index CX(double x) const { return static_cast<Index>(std::floor((x - Lo.x()) / Cell)); }
  Index CY(double y) const { return static_cast<Index>(std::floor((y - Lo.y()) / Cell)); }
  const Polyline2& P;
  Index N;
  Vec2 Lo;
  double Cell = 1.0;
  Index GX = 1, GY = 1;
  std::vector<Index> Start, Items;
};

// sin of the smallest angle, the index of the vertex holding it, and the area.
struct Shape
{
  double SinMin;
  int MinVertex;
  double Area;
};

Shape TriangleShape(const Polyline2& P, const Tri& t)
{
  const Vec2& a = P[t.v[0]];
  const Vec2& b = P[t.v[1]];
  const Vec2& c = P[t.v[2]];
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  // sin(smallest angle) = 2 * area * shortest / (la * lb * lc) (law of sines).
  int k = 0;
  double shortest = la;
  if (lb < shortest)
  {
    shortest = lb;
    k = 1;
  }
  if (lc < shortest)
  {
    shortest = lc;
    k = 2;
  }
  const double prod = la * lb * lc;
  return { prod > 0 ? 2.0 * area * shortest / prod : 0.0, k, area };
}

double MinAngleDegreesOf(const Polyline2& P, const Tri& t)
{
  double best = 180.0;
  for (int k = 0; k < 3; ++k)
  {
    const Vec2 u = P[t.v[Next(k)]] - P[t.v[k]];
    const Vec2 w = P[t.v[Prev(k)]] - P[t.v[k]];
    const double ang = std::atan2(std::fabs(u.x() * w.y() - u.y() * w.x()), u.dot(w));
    best = std::min(best, ang * 180.0 / Pi);
  }
  return best;
}

bool Circumcenter(const Polyline2& P, const Tri& t, Vec2& out)
{
  const Vec2& a = P[t.v[0]];
  const Vec2 b = P[t.v[1]] - a, c = P[t.v[2]] - a;
  const double d = 2.0 * (b.x() * c.y() - b.y() * c.x());
  if (!(d > 0))
  {
    return false;
  }
  const double b2 = b.squaredNorm(), c2 = c.squaredNorm();
  out = a + Vec2((c.y() * b2 - b.y() * c2) / d, (b.x() * c2 - c.x() * b2) / d);
  return std::isfinite(out.x()) && std::isfinite(out.y());
}

void Refine(Mesh& m, Index n, bool ccw, const TriangulationOptions& opt, const ProgressCallback& progress,
  TriangulationResult& res)
{
  const double sinBound = std::sin(opt.MinAngleDegrees * Pi / 180.0);
  const bool areaBound = opt.MaxArea > 0;
  SegmentGrid segs(m.P, n);
  // Points may sit inside a boundary edge's diametral circle when the triangle they would form
  // with the edge is good (the edge cannot be split, so strict Ruppert encroachment would
  // leave too many bad triangles); never closer than the 20-degree (or the bound's) lens.
  const double encroachAngle = std::max(opt.MinAngleDegrees, 20.0) * Pi / 180.0;
  std::vector<char> apexUsed(n, 0);
  std::vector<std::uint32_t> version(m.T.size(), 0);
  std::deque<std::pair<Index, std::uint32_t>> queue;

  const auto isBadAngle = [&](const Shape& s) { return s.SinMin < sinBound; };
  const auto consider = [&](Index t) {
    if (t >= static_cast<Index>(version.size()))
    {
      version.resize(m.T.size(), 0);
    }
    ++version[t];
    const Shape s = TriangleShape(m.P, m.T[t]);
    if (isBadAngle(s) || (areaBound && s.Area > opt.MaxArea))
    {
      queue.emplace_back(t, version[t]);
    }
  };
  for (Index t = 0; t < static_cast<Index>(m.T.size()); ++t)
  {
    consider(t);
  }
  const auto segmentOf = [&](Index a, Index b) -> Index {
    if (b == (a + 1) % n)
    {
      return a;
    }
    return b; // a == b + 1 (mod n)
  };
  // Nearest distance from q to the vertices of the Delaunay cavity of q (triangles whose
  // circumcircle holds q, reached without crossing the boundary), starting at t.
  std::vector<Index> cavityStack;
  std::vector<Index> cavity;
  const auto nearestInCavity = [&](Index t, const Vec2& q) {
    double best = std::numeric_limits<double>::infinity();
    cavity.clear();
    cavityStack.assign(1, t);
    while (!cavityStack.empty() && cavity.size() < 256)
    {
      const Index u = cavityStack.back();
      cavityStack.pop_back();
      if (std::find(cavity.begin(), cavity.end(), u) != cavity.end())
      {
        continue;
      }
      cavity.push_back(u);
      const Tri& tr = m.T[u];
      for (int k = 0; k < 3; ++k)
      {
        best = std::min(best, (m.P[tr.v[k]] - q).norm());
        const Index w = tr.n[k];
        if (w >= 0 && InCircle(m.P[m.T[w].v[0]], m.P[m.T[w].v[1]], m.P[m.T[w].v[2]], q) > 0)
        {
          cavityStack.push_back(w);
        }
      }
    }
    return best;
  };
  const auto insertAt = [&](const Mesh::Location& loc, const Vec2& q) {
    m.P.push_back(q);
    const Index pi = static_cast<Index>(m.P.size()) - 1;
    m.Touched.clear();
    if (loc.where == Mesh::Where::Inside)
    {
      m.InsertInside(loc.tri, pi);
    }
    else
    {
      m.InsertOnEdge(loc.tri, loc.edge, pi);
    }
    ++res.SteinerPoints;
    for (Index t : m.Touched)
    {
      consider(t);
    }
  };
  // A location is usable for insertion when strictly inside a triangle or on an interior edge.
  const auto usable = [&](const Mesh::Location& loc) {
    return loc.where == Mesh::Where::Inside ||
      (loc.where == Mesh::Where::OnEdge && m.T[loc.tri].n[loc.edge] >= 0);
  };

  double reported = 0.2;
  while (!queue.empty() && res.SteinerPoints < opt.MaxSteinerPoints)
  {
    const auto [t, ver] = queue.front();
    queue.pop_front();
    if (version[t] != ver)
    {
      continue;
    }
    ++res.Iterations;
    if ((res.Iterations & 1023) == 0)
    {
      // The queue can grow faster than it drains: report the running maximum.
      const double done = static_cast<double>(res.Iterations);
      reported = std::max(reported, 0.2 + 0.75 * done / (done + static_cast<double>(queue.size())));
      ReportProgress(progress, reported);
    }
    const Tri tri = m.T[t];
    const Shape s = TriangleShape(m.P, tri);
    const bool badArea = areaBound && s.Area > opt.MaxArea;
    // The smallest angle sits between two boundary edges: a sharp input corner, leave it.
    if (!badArea && tri.n[Next(s.MinVertex)] < 0 && tri.n[Prev(s.MinVertex)] < 0)
    {
      continue;
    }
    Vec2 c;
    if (!Circumcenter(m.P, tri, c))
    {
      continue;
    }
    Mesh::Location loc = m.Locate(t, c);
    Index seg = -1;
    if (loc.where == Mesh::Where::Failed || loc.where == Mesh::Where::OnVertex)
    {
      continue;
    }
    if (loc.where == Mesh::Where::Blocked ||
      (loc.where == Mesh::Where::OnEdge && m.T[loc.tri].n[loc.edge] < 0))
    {
      const Tri& bt = m.T[loc.tri];
      seg = segmentOf(bt.v[Next(loc.edge)], bt.v[Prev(loc.edge)]);
    }
    else
    {
      seg = segs.Encroached(c, encroachAngle);
    }
    if (seg < 0)
    {
      insertAt(loc, c);
      continue;
    }
    // Fallback (the boundary may not be split): the inward equilateral apex of the edge.
    if (apexUsed[seg])
    {
      continue;
    }
    apexUsed[seg] = 1;
    const Vec2& a = m.P[seg];
    const Vec2& b = m.P[(seg + 1) % n];
    const double len = (b - a).norm();
    // The interior lies left of a -> b when the polygon runs counter-clockwise in id order.
    Vec2 inward(-(b - a).y(), (b - a).x());
    inward *= (ccw ? 1.0 : -1.0) / len;
    const Vec2 q = 0.5 * (a + b) + (0.5 * std::sqrt(3.0) * len) * inward;
    loc = m.Locate(t, q);
    if (!usable(loc) || segs.Encroached(q, encroachAngle) >= 0 || nearestInCavity(loc.tri, q) < 0.5 * len)
    {
      continue;
    }
    insertAt(loc, q);
  }
}
}

TriangulationResult TriangulatePolygon(
  const Polyline2& polygon, const TriangulationOptions& options, const ProgressCallback& progress)
{
  const auto t0 = std::chrono::steady_clock::now();
  if (!(options.MinAngleDegrees >= 0.0 && options.MinAngleDegrees <= 40.0))
  {
    throw Error("TriangulationOptions.MinAngleDegrees is " + Str(options.MinAngleDegrees) +
      "; it must lie in [0, 40] degrees");
  }
  if (!(options.MaxArea >= 0.0) || std::isinf(options.MaxArea))
  {
    throw Error("TriangulationOptions.MaxArea is " + Str(options.MaxArea) +
      "; it must be finite and >= 0 (0: no area limit)");
  }
  if (options.MaxSteinerPoints < 0)
  {
    throw Error("TriangulationOptions.MaxSteinerPoints is negative");
  }
  ReportProgress(progress, 0.0);
  ValidatePolygon(polygon);
  const Index n = static_cast<Index>(polygon.size());

  // Orientation, exactly: the lexicographically smallest vertex is strictly convex.
  Index lowest = 0;
  for (Index i = 1; i < n; ++i)
  {
    if (polygon[i].x() < polygon[lowest].x() ||
      (polygon[i].x() == polygon[lowest].x() && polygon[i].y() < polygon[lowest].y()))
    {
      lowest = i;
    }
  }
  const bool ccw =
    Orient2D(polygon[(lowest + n - 1) % n], polygon[lowest], polygon[(lowest + 1) % n]) > 0;
  std::vector<Index> order(n);
  for (Index k = 0; k < n; ++k)
  {
    order[k] = ccw ? k : n - 1 - k;
  }

  Mesh m;
  m.P = polygon;
  EarClip(m, order, progress);
  LinkNeighbors(m, n);
  ReportProgress(progress, 0.1);
  m.LawsonAll();
  ReportProgress(progress, 0.2);

  TriangulationResult res;
  if (options.Refine && (options.MinAngleDegrees > 0.0 || options.MaxArea > 0.0))
  {
    Refine(m, n, ccw, options, progress, res);
  }
  res.Flips = m.Flips;
  res.Points = std::move(m.P);
  res.Triangles.reserve(m.T.size());
  res.MinAngleDegrees = 180.0;
  for (const Tri& t : m.T)
  {
    res.Triangles.push_back(t.v);
    res.MinAngleDegrees = std::min(res.MinAngleDegrees, MinAngleDegreesOf(res.Points, t));
  }
  res.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ReportProgress(progress, 1.0);
  return res;
}
}
