// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTargetTriangulation.h"

#include "tubemapPredicates2D.h"
#include "tubemapSelfIntersections.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace tubemap
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// A uniform grid of cells over a bounding box (cell lists in CSR form, built once).
class Grid
{
public:
  void Init(const Vec2& lo, const Vec2& hi, double cell, Index expectedItems)
  {
    this->Lo = lo;
    const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-300, 1e-300));
    // Keep the cell count near the item count for long thin domains.
    double h = cell > 0 ? cell : std::max(ext.x(), ext.y());
    const double maxCells = std::max<double>(16.0, 4.0 * expectedItems);
    while ((ext.x() / h + 1) * (ext.y() / h + 1) > maxCells)
    {
      h *= 1.5;
    }
    this->H = h;
    this->Nx = static_cast<int>(ext.x() / h) + 1;
    this->Ny = static_cast<int>(ext.y() / h) + 1;
    this->Count.assign(static_cast<std::size_t>(this->Nx) * this->Ny + 1, 0);
  }
  int CellX(double x) const
  {
    return std::clamp(static_cast<int>((x - this->Lo.x()) / this->H), 0, this->Nx - 1);
  }
  int CellY(double y) const
  {
    return std::clamp(static_cast<int>((y - this->Lo.y()) / this->H), 0, this->Ny - 1);
  }
  // Two passes: Count() for every item box, then Finish(), then Fill() for every item box.
  template <class F>
  void ForCells(const Vec2& lo, const Vec2& hi, F&& f) const
  {
    const int x0 = this->CellX(lo.x()), x1 = this->CellX(hi.x());
    const int y0 = this->CellY(lo.y()), y1 = this->CellY(hi.y());
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        f(static_cast<std::size_t>(y) * this->Nx + x);
      }
    }
  }
  void CountBox(const Vec2& lo, const Vec2& hi)
  {
    this->ForCells(lo, hi, [this](std::size_t c) { ++this->Count[c + 1]; });
  }
  void Finish()
  {
    for (std::size_t c = 1; c < this->Count.size(); ++c)
    {
      this->Count[c] += this->Count[c - 1];
    }
    this->Items.resize(this->Count.back());
    this->Fill.assign(this->Count.begin(), this->Count.end() - 1);
  }
  void FillBox(const Vec2& lo, const Vec2& hi, Index item)
  {
    this->ForCells(lo, hi, [this, item](std::size_t c) { this->Items[this->Fill[c]++] = item; });
  }
  template <class F>
  void Query(const Vec2& lo, const Vec2& hi, F&& f) const
  {
    this->ForCells(lo, hi, [this, &f](std::size_t c) {
      for (Index k = this->Count[c]; k < this->Count[c + 1]; ++k)
      {
        f(this->Items[k]);
      }
    });
  }

private:
  Vec2 Lo;
  double H = 1;
  int Nx = 1, Ny = 1;
  std::vector<Index> Count, Fill, Items;
};

// ---------------------------------------------------------------------------------------------
struct Tri
{
  std::array<int, 3> V;  // counter-clockwise
  std::array<int, 3> N;  // neighbour across the edge opposite V[k], -1 on the boundary
  std::array<char, 3> C; // edge opposite V[k] is a boundary (constrained) edge
  int Stamp = 0;
};

class Triangulator
{
public:
  Polyline2 P;
  Index NBoundary = 0;
  std::vector<Tri> T;
  std::vector<int> VertexTri; // one triangle per vertex
  Index Flips = 0;

  static int Index3(const Tri& t, int v)
  {
    return t.V[0] == v ? 0 : (t.V[1] == v ? 1 : 2);
  }
  void SetNeighbour(int t, int old, int now)
  {
    if (t < 0)
    {
      return;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (this->T[t].N[k] == old)
      {
        this->T[t].N[k] = now;
        return;
      }
    }
  }
  void Touch(int t)
  {
    ++this->T[t].Stamp;
    for (int k = 0; k < 3; ++k)
    {
      this->VertexTri[this->T[t].V[k]] = t;
    }
  }

  // Flips the edge opposite V[k] of triangle t. The quad must be strictly convex.
  void Flip(int t, int k)
  {
    Tri& A = this->T[t];
    const int u = A.N[k];
    Tri& B = this->T[u];
    // A = (a, b, c) with a = V[k]; B contains c, b and d.
    const int a = A.V[k], b = A.V[(k + 1) % 3], c = A.V[(k + 2) % 3];
    int jb = 0;
    for (int m = 0; m < 3; ++m)
    {
      if (B.N[m] == t)
      {
        jb = m;
      }
    }
    const int d = B.V[jb];
    // Neighbours and flags of the four outer edges.
    const int nCA = A.N[(k + 1) % 3];
    const char cCA = A.C[(k + 1) % 3];
    const int nAB = A.N[(k + 2) % 3];
    const char cAB = A.C[(k + 2) % 3];
    // In B = (d, c, b) (rotated so d is at jb): edge opposite c is (b, d), opposite b is (d, c).
    const int ic = Index3(B, c), ib = Index3(B, b);
    const int nBD = B.N[ic];
    const char cBD = B.C[ic];
    const int nDC = B.N[ib];
    const char cDC = B.C[ib];
    // t' = (a, b, d), u' = (d, c, a).
    A.V = { a, b, d };
    A.N = { nBD, u, nAB };
    A.C = { cBD, 0, cAB };
    B.V = { d, c, a };
    B.N = { nCA, t, nDC };
    B.C = { cCA, 0, cDC };
    this->SetNeighbour(nBD, u, t);
    this->SetNeighbour(nCA, t, u);
    this->Touch(t);
    this->Touch(u);
    ++this->Flips;
  }

  // Restores local Delaunay around vertex p (Lawson), starting from the edges opposite p.
  void Legalize(std::vector<std::pair<int, int>>& stack)
  {
    while (!stack.empty())
    {
      const auto [t, p] = stack.back();
      stack.pop_back();
      const Tri& A = this->T[t];
      const int k = Index3(A, p);
      if (A.V[k] != p || A.N[k] < 0 || A.C[k])
      {
        continue;
      }
      const Tri& B = this->T[A.N[k]];
      int jb = 0;
      for (int m = 0; m < 3; ++m)
      {
        if (B.N[m] == t)
        {
          jb = m;
        }
      }
      const int d = B.V[jb];
      if (InCircle(this->P[A.V[0]], this->P[A.V[1]], this->P[A.V[2]], this->P[d]) > 0.0)
      {
        const int u = A.N[k];
        this->Flip(t, k);
        stack.push_back({ t, p });
        stack.push_back({ u, p });
      }
    }
  }

  // Inserts point index p strictly inside triangle t.
  void InsertInTriangle(int t, int p, std::vector<std::pair<int, int>>& stack)
  {
    const Tri old = this->T[t];
    const int a = old.V[0], b = old.V[1], c = old.V[2];
    const int t1 = static_cast<int>(this->T.size());
    const int t2 = t1 + 1;
    this->T.resize(this->T.size() + 2);
    // t0 = (a, b, p), t1 = (b, c, p), t2 = (c, a, p).
    this->T[t].V = { a, b, p };
    this->T[t].N = { t1, t2, old.N[2] };
    this->T[t].C = { 0, 0, old.C[2] };
    this->T[t1].V = { b, c, p };
    this->T[t1].N = { t2, t, old.N[0] };
    this->T[t1].C = { 0, 0, old.C[0] };
    this->T[t2].V = { c, a, p };
    this->T[t2].N = { t, t1, old.N[1] };
    this->T[t2].C = { 0, 0, old.C[1] };
    this->SetNeighbour(old.N[0], t, t1);
    this->SetNeighbour(old.N[1], t, t2);
    for (int x : { t, t1, t2 })
    {
      this->Touch(x);
      stack.push_back({ x, p });
    }
    this->Legalize(stack);
  }

  // Inserts point p on the boundary edge opposite V[k] of triangle t (SplitBoundary): t becomes
  // (a, b, p) and a new triangle (a, p, c), both with a boundary edge.
  void InsertOnBoundaryEdge(int t, int k, int p, std::vector<std::pair<int, int>>& stack)
  {
    const Tri A = this->T[t];
    const int a = A.V[k], b = A.V[(k + 1) % 3], c = A.V[(k + 2) % 3];
    const int nAB = A.N[(k + 2) % 3], nCA = A.N[(k + 1) % 3];
    const char cAB = A.C[(k + 2) % 3], cCA = A.C[(k + 1) % 3];
    const int t1 = static_cast<int>(this->T.size());
    this->T.resize(this->T.size() + 1);
    this->T[t].V = { a, b, p };
    this->T[t].N = { -1, t1, nAB };
    this->T[t].C = { 1, 0, cAB };
    this->T[t1].V = { a, p, c };
    this->T[t1].N = { -1, nCA, t };
    this->T[t1].C = { 1, cCA, 0 };
    this->SetNeighbour(nCA, t, t1);
    for (int x : { t, t1 })
    {
      this->Touch(x);
      stack.push_back({ x, p });
    }
    this->Legalize(stack);
  }

  // The triangle t and index k such that the edge opposite V[k] joins a and b (either
  // direction); false when no triangle around a has it.
  bool FindEdge(int a, int b, int& tOut, int& kOut) const
  {
    for (int dir = 0; dir < 2; ++dir)
    {
      int t = this->VertexTri[a];
      for (int spin = 0; spin < 100000 && t >= 0; ++spin)
      {
        const Tri& A = this->T[t];
        const int ia = Index3(A, a);
        if (A.V[(ia + 1) % 3] == b)
        {
          tOut = t;
          kOut = (ia + 2) % 3;
          return true;
        }
        if (A.V[(ia + 2) % 3] == b)
        {
          tOut = t;
          kOut = (ia + 1) % 3;
          return true;
        }
        t = dir == 0 ? A.N[(ia + 2) % 3] : A.N[(ia + 1) % 3];
        if (t == this->VertexTri[a])
        {
          break;
        }
      }
    }
    return false;
  }

  // Inserts point p on the (non-constrained) edge opposite V[k] of triangle t.
  void InsertOnEdge(int t, int k, int p, std::vector<std::pair<int, int>>& stack)
  {
    const int u = this->T[t].N[k];
    const Tri A = this->T[t];
    const Tri B = this->T[u];
    const int a = A.V[k], b = A.V[(k + 1) % 3], c = A.V[(k + 2) % 3];
    int jb = 0;
    for (int m = 0; m < 3; ++m)
    {
      if (B.N[m] == t)
      {
        jb = m;
      }
    }
    const int d = B.V[jb];
    const int nAB = A.N[(k + 2) % 3], nCA = A.N[(k + 1) % 3];
    const char cAB = A.C[(k + 2) % 3], cCA = A.C[(k + 1) % 3];
    const int ic = Index3(B, c), ib = Index3(B, b);
    const int nBD = B.N[ic], nDC = B.N[ib];
    const char cBD = B.C[ic], cDC = B.C[ib];
    const int t1 = static_cast<int>(this->T.size());
    const int u1 = t1 + 1;
    this->T.resize(this->T.size() + 2);
    // t0 = (a, b, p), t1 = (a, p, c), u0 = (d, c, p), u1 = (d, p, b).
    this->T[t].V = { a, b, p };
    this->T[t].N = { u1, t1, nAB };
    this->T[t].C = { 0, 0, cAB };
    this->T[t1].V = { a, p, c };
    this->T[t1].N = { u, nCA, t };
    this->T[t1].C = { 0, cCA, 0 };
    this->T[u].V = { d, c, p };
    this->T[u].N = { t1, u1, nDC };
    this->T[u].C = { 0, 0, cDC };
    this->T[u1].V = { d, p, b };
    this->T[u1].N = { t, nBD, u };
    this->T[u1].C = { 0, cBD, 0 };
    this->SetNeighbour(nCA, t, t1);
    this->SetNeighbour(nBD, u, u1);
    for (int x : { t, t1, u, u1 })
    {
      this->Touch(x);
      stack.push_back({ x, p });
    }
    this->Legalize(stack);
  }

  enum class WalkResult
  {
    Inside,
    OnEdge,
    OnVertex,
    Blocked
  };
  // Walks from triangle t towards point q; stops at a boundary edge (Blocked).
  WalkResult Locate(const Vec2& q, int& t, int& edge) const
  {
    unsigned rotate = static_cast<unsigned>(t) * 2654435761u;
    const std::size_t maxSteps = 4 * this->T.size() + 100;
    for (std::size_t step = 0; step < maxSteps; ++step)
    {
      const Tri& A = this->T[t];
      int next = -1;
      rotate = rotate * 1664525u + 1013904223u;
      const int r = static_cast<int>((rotate >> 16) % 3);
      int zeros = 0, zeroEdge = -1;
      bool blocked = false;
      for (int i = 0; i < 3; ++i)
      {
        const int k = (i + r) % 3;
        const double o = Orient2D(this->P[A.V[(k + 1) % 3]], this->P[A.V[(k + 2) % 3]], q);
        if (o < 0.0)
        {
          if (A.N[k] < 0 || A.C[k])
          {
            blocked = true;
            continue;
          }
          next = A.N[k];
          break;
        }
        if (o == 0.0)
        {
          ++zeros;
          zeroEdge = k;
        }
      }
      if (next >= 0)
      {
        t = next;
        continue;
      }
      if (blocked)
      {
        return WalkResult::Blocked;
      }
      if (zeros >= 2)
      {
        return WalkResult::OnVertex;
      }
      if (zeros == 1)
      {
        edge = zeroEdge;
        return WalkResult::OnEdge;
      }
      return WalkResult::Inside;
    }
    return WalkResult::Blocked;
  }
};

double MinAngle(const Vec2& a, const Vec2& b, const Vec2& c, int* corner = nullptr)
{
  const Vec2 p[3] = { a, b, c };
  double best = Pi;
  for (int k = 0; k < 3; ++k)
  {
    const Vec2 e1 = p[(k + 1) % 3] - p[k];
    const Vec2 e2 = p[(k + 2) % 3] - p[k];
    const double ang =
      std::atan2(std::abs(e1.x() * e2.y() - e1.y() * e2.x()), e1.dot(e2));
    if (ang < best)
    {
      best = ang;
      if (corner)
      {
        *corner = k;
      }
    }
  }
  return best;
}

Vec2 Circumcenter(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const Vec2 ba = b - a, ca = c - a;
  const double d = 2.0 * (ba.x() * ca.y() - ba.y() * ca.x());
  const double b2 = ba.squaredNorm(), c2 = ca.squaredNorm();
  return a + Vec2((ca.y() * b2 - ba.y() * c2) / d, (ba.x() * c2 - ca.x() * b2) / d);
}

}

TargetTriangulation TriangulateTargetPolygon(
  const Polyline2& polygon, const TargetTriangulationOptions& options, const ProgressCallback& progress)
{
  const auto tStart = std::chrono::steady_clock::now();
  TargetTriangulation result;
  const Index n = static_cast<Index>(polygon.size());
  if (n < 3)
  {
    throw Error("target polygon has " + std::to_string(n) + " points; at least 3 are needed");
  }
  if (!(options.MinAngleDegrees >= 0.0 && options.MinAngleDegrees <= 34.0) ||
    !(options.MaxEdgeLength >= 0.0) || options.MaxSteinerPoints < 0)
  {
    throw Error("target triangulation: MinAngleDegrees must be in [0, 34], MaxEdgeLength >= 0 "
                "and MaxSteinerPoints >= 0");
  }
  if (options.SplitBoundary &&
    !(options.MinBoundarySplitFraction > 0.0 && options.MinBoundarySplitFraction <= 0.5))
  {
    throw Error("target triangulation: MinBoundarySplitFraction must be in (0, 0.5]");
  }
  if (!(options.FeatureAngleDegrees >= 0.0 && options.FeatureAngleDegrees <= 180.0) ||
    !(options.FeatureEdgeRatio >= 1.0) || !(options.FeatureNeckFactor >= 0.0 && options.FeatureNeckFactor < 1e3))
  {
    throw Error("target triangulation: FeatureAngleDegrees must be in [0, 180], FeatureEdgeRatio "
                ">= 1 and FeatureNeckFactor in [0, 1000)");
  }
  Vec2 lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Vec2 hi = -lo;
  for (Index i = 0; i < n; ++i)
  {
    const Vec2& p = polygon[i];
    if (!p.allFinite())
    {
      throw Error("target polygon point " + std::to_string(i) + " has a non-finite coordinate");
    }
    for (int k = 0; k < 2; ++k)
    {
      const double a = std::abs(p[k]);
      if (a != 0.0 && (a < 1e-70 || a > 1e70))
      {
        throw Error("target polygon point " + std::to_string(i) +
          " has a coordinate outside 1e-70 .. 1e70 in magnitude (the exact predicates need it)");
      }
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Repeated points.
  {
    std::vector<Index> order(n);
    for (Index i = 0; i < n; ++i)
    {
      order[i] = i;
    }
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
      return polygon[a].x() < polygon[b].x() ||
        (polygon[a].x() == polygon[b].x() && polygon[a].y() < polygon[b].y());
    });
    for (Index i = 1; i < n; ++i)
    {
      if (polygon[order[i]] == polygon[order[i - 1]])
      {
        throw Error("target polygon points " + std::to_string(std::min(order[i], order[i - 1])) +
          " and " + std::to_string(std::max(order[i], order[i - 1])) + " coincide");
      }
    }
  }
  double area2 = 0.0, perimeter = 0.0;
  for (Index i = 0; i < n; ++i)
  {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    area2 += a.x() * b.y() - a.y() * b.x();
    perimeter += (b - a).norm();
  }
  const double meanEdge = perimeter / n;

  // Simplicity (exact; the first meeting pair in (lower, higher) segment order is named).
  {
    const std::vector<SelfIntersection> meets = FindSelfIntersections(polygon, true);
    if (!meets.empty())
    {
      const Index i = meets.front().SegmentA, bad = meets.front().SegmentB;
      std::ostringstream msg;
      msg << "target polygon is not simple: edge " << i << "-" << (i + 1) % n << " meets edge "
          << bad << "-" << (bad + 1) % n;
      throw Error(msg.str());
    }
  }
  if (area2 == 0.0)
  {
    throw Error("target polygon has zero area");
  }
  result.PolygonOrientation = area2 > 0 ? 1 : -1;
  ReportProgress(progress, 0.05);

  Triangulator tr;
  tr.P = polygon;
  tr.NBoundary = n;

  // Ear clipping in counter-clockwise order.
  std::vector<std::array<int, 3>> ears;
  ears.reserve(n - 2);
  {
    std::vector<int> ccw(n);
    for (Index i = 0; i < n; ++i)
    {
      ccw[i] = static_cast<int>(area2 > 0 ? i : n - 1 - i);
    }
    std::vector<int> prev(n), next(n);
    for (Index k = 0; k < n; ++k)
    {
      prev[ccw[k]] = ccw[(k + n - 1) % n];
      next[ccw[k]] = ccw[(k + 1) % n];
    }
    std::vector<char> removed(n, 0);
    Grid g;
    g.Init(lo, hi, meanEdge, n);
    for (Index i = 0; i < n; ++i)
    {
      g.CountBox(polygon[i], polygon[i]);
    }
    g.Finish();
    for (Index i = 0; i < n; ++i)
    {
      g.FillBox(polygon[i], polygon[i], i);
    }
    auto isEar = [&](int v) {
      const int a = prev[v], c = next[v];
      const Vec2 &pa = polygon[a], &pb = polygon[v], &pc = polygon[c];
      if (!(Orient2D(pa, pb, pc) > 0.0))
      {
        return false;
      }
      bool blocked = false;
      g.Query(pa.cwiseMin(pb).cwiseMin(pc), pa.cwiseMax(pb).cwiseMax(pc), [&](Index w) {
        if (blocked || removed[w] || w == a || w == v || w == c)
        {
          return;
        }
        const Vec2& q = polygon[w];
        if (Orient2D(pa, pb, q) >= 0 && Orient2D(pb, pc, q) >= 0 &&
          Orient2D(pc, pa, q) >= 0)
        {
          blocked = true;
        }
      });
      return !blocked;
    };
    std::vector<int> queue(ccw.begin(), ccw.end());
    std::vector<char> queued(n, 1);
    Index remaining = n;
    std::size_t head = 0;
    while (remaining > 3)
    {
      if (head == queue.size())
      {
        // Every queued vertex failed: a removal elsewhere may have unblocked some. Rescan.
        queue.clear();
        head = 0;
        for (Index i = 0; i < n; ++i)
        {
          if (!removed[i])
          {
            queue.push_back(static_cast<int>(i));
            queued[i] = 1;
          }
        }
        bool any = false;
        for (int v : queue)
        {
          if (isEar(v))
          {
            any = true;
            break;
          }
        }
        if (!any)
        {
          throw Error("target triangulation: ear clipping found no ear (polygon not simple?)");
        }
      }
      const int v = queue[head++];
      queued[v] = 0;
      if (removed[v] || !isEar(v))
      {
        continue;
      }
      const int a = prev[v], c = next[v];
      ears.push_back({ a, v, c });
      removed[v] = 1;
      --remaining;
      next[a] = c;
      prev[c] = a;
      for (int w : { a, c })
      {
        if (!queued[w])
        {
          queue.push_back(w);
          queued[w] = 1;
        }
      }
      if (queue.size() > 8 * static_cast<std::size_t>(n) && head > queue.size() / 2)
      {
        queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(head));
        head = 0;
      }
    }
    for (Index i = 0; i < n; ++i)
    {
      if (!removed[i])
      {
        ears.push_back({ prev[i], static_cast<int>(i), next[i] });
        break;
      }
    }
  }
  ReportProgress(progress, 0.15);

  // Adjacency.
  tr.T.resize(ears.size());
  tr.VertexTri.assign(n, -1);
  {
    std::unordered_map<std::uint64_t, std::pair<int, int>> edgeOwner;
    edgeOwner.reserve(ears.size() * 4);
    auto key = [n](int a, int b) { return static_cast<std::uint64_t>(a) * n + b; };
    for (std::size_t t = 0; t < ears.size(); ++t)
    {
      Tri& T = tr.T[t];
      T.V = ears[t];
      T.N = { -1, -1, -1 };
      T.C = { 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
      {
        const int a = T.V[(k + 1) % 3], b = T.V[(k + 2) % 3];
        edgeOwner[key(a, b)] = { static_cast<int>(t), k };
        tr.VertexTri[T.V[k]] = static_cast<int>(t);
      }
    }
    for (std::size_t t = 0; t < ears.size(); ++t)
    {
      Tri& T = tr.T[t];
      for (int k = 0; k < 3; ++k)
      {
        const int a = T.V[(k + 1) % 3], b = T.V[(k + 2) % 3];
        auto it = edgeOwner.find(key(b, a));
        if (it != edgeOwner.end())
        {
          T.N[k] = it->second.first;
        }
        else
        {
          T.C[k] = 1; // a polygon edge
        }
      }
    }
  }

  // Lawson flips to the constrained Delaunay triangulation.
  {
    std::vector<std::pair<int, int>> stack;
    for (std::size_t t = 0; t < tr.T.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (!tr.T[t].C[k] && tr.T[t].N[k] > static_cast<int>(t))
        {
          stack.push_back({ static_cast<int>(t), k });
        }
      }
    }
    // Edge stack in (triangle, edge) form, revalidated by vertex pair after flips.
    std::vector<std::array<int, 2>> edges;
    for (const auto& [t, k] : stack)
    {
      edges.push_back({ tr.T[t].V[(k + 1) % 3], tr.T[t].V[(k + 2) % 3] });
    }
    std::size_t guard = 0;
    const std::size_t maxFlips = 20 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n) + 1000;
    while (!edges.empty() && guard++ < maxFlips)
    {
      const auto [a, b] = edges.back();
      edges.pop_back();
      // Find the triangle with edge a->b (counter-clockwise) around a.
      int t = tr.VertexTri[a];
      int found = -1, fk = -1;
      for (int spin = 0; spin < 4096 && t >= 0; ++spin)
      {
        const Tri& A = tr.T[t];
        const int ia = Triangulator::Index3(A, a);
        if (A.V[(ia + 1) % 3] == b)
        {
          found = t;
          fk = (ia + 2) % 3;
          break;
        }
        // Rotate around a: the neighbour across the edge (a, V[ia+1]) (opposite V[ia+2]).
        t = A.N[(ia + 2) % 3];
        if (t == tr.VertexTri[a])
        {
          break;
        }
      }
      if (found < 0)
      {
        // Boundary vertex: rotate the other way.
        t = tr.VertexTri[a];
        for (int spin = 0; spin < 4096 && t >= 0; ++spin)
        {
          const Tri& A = tr.T[t];
          const int ia = Triangulator::Index3(A, a);
          if (A.V[(ia + 1) % 3] == b)
          {
            found = t;
            fk = (ia + 2) % 3;
            break;
          }
          t = A.N[(ia + 1) % 3];
        }
      }
      if (found < 0 || tr.T[found].C[fk] || tr.T[found].N[fk] < 0)
      {
        continue;
      }
      const Tri& A = tr.T[found];
      const Tri& B = tr.T[A.N[fk]];
      int jb = 0;
      for (int m = 0; m < 3; ++m)
      {
        if (B.N[m] == found)
        {
          jb = m;
        }
      }
      const int d = B.V[jb];
      if (InCircle(tr.P[A.V[0]], tr.P[A.V[1]], tr.P[A.V[2]], tr.P[d]) > 0.0)
      {
        const int c = A.V[fk];
        tr.Flip(found, fk);
        // The four outer edges of the quad a-d-b-c may now be non-Delaunay.
        edges.push_back({ a, d });
        edges.push_back({ d, b });
        edges.push_back({ b, c });
        edges.push_back({ c, a });
      }
    }
  }
  ReportProgress(progress, 0.3);

  // Boundary edges binned by their diametral circles (encroachment tests).
  Grid boundaryGrid;
  std::vector<double> boundaryLength(n);
  {
    boundaryGrid.Init(lo, hi, 2.0 * meanEdge, n);
    for (Index i = 0; i < n; ++i)
    {
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[(i + 1) % n];
      const Vec2 m = 0.5 * (a + b);
      const double r = 0.5 * (b - a).norm();
      boundaryLength[i] = 2 * r;
      boundaryGrid.CountBox(m - Vec2(r, r), m + Vec2(r, r));
    }
    boundaryGrid.Finish();
    for (Index i = 0; i < n; ++i)
    {
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[(i + 1) % n];
      const Vec2 m = 0.5 * (a + b);
      const double r = 0.5 * (b - a).norm();
      boundaryGrid.FillBox(m - Vec2(r, r), m + Vec2(r, r), i);
    }
  }
  // First boundary edge whose diametral lens (120 degrees) strictly contains q, or -1.
  auto encroached = [&](const Vec2& q) {
    Index hit = -1;
    boundaryGrid.Query(q, q, [&](Index i) {
      if (hit >= 0)
      {
        return;
      }
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[(i + 1) % n];
      // Diametral lens (Chew, Shewchuk): q sees the edge under more than 120 degrees.
      const Vec2 qa = a - q, qb = b - q;
      if (qa.dot(qb) < -0.5 * qa.norm() * qb.norm())
      {
        hit = i;
      }
    });
    return hit;
  };

  std::vector<std::pair<int, int>> stack;
  auto insertAt = [&](int start, const Vec2& q, bool allowEdge) -> bool {
    int t = start, e = -1;
    const auto w = tr.Locate(q, t, e);
    if (w == Triangulator::WalkResult::Blocked || w == Triangulator::WalkResult::OnVertex)
    {
      return false;
    }
    if (w == Triangulator::WalkResult::OnEdge && (tr.T[t].C[e] || !allowEdge))
    {
      return false;
    }
    const int p = static_cast<int>(tr.P.size());
    tr.P.push_back(q);
    tr.VertexTri.push_back(t);
    if (w == Triangulator::WalkResult::OnEdge)
    {
      tr.InsertOnEdge(t, e, p, stack);
    }
    else
    {
      tr.InsertInTriangle(t, p, stack);
    }
    return true;
  };

  // Boundary subsegments (SplitBoundary): per input edge i, the boundary vertices on it by
  // increasing parameter (0: polygon[i], 1: polygon[i + 1]); boundary Steiner vertices record
  // their edge and parameter.
  struct OnEdge
  {
    double T;
    int V;
  };
  std::vector<std::vector<OnEdge>> sub;
  if (options.SplitBoundary)
  {
    sub.resize(n);
    for (Index i = 0; i < n; ++i)
    {
      sub[i] = { { 0.0, static_cast<int>(i) }, { 1.0, static_cast<int>((i + 1) % n) } };
    }
  }
  std::vector<char> boundaryFlag(n, 1);
  std::vector<Index> vertexEdge(n, -1); // input edge of a boundary Steiner vertex
  auto isBoundaryVertex = [&](int v) {
    return static_cast<std::size_t>(v) < boundaryFlag.size() && boundaryFlag[v];
  };
  auto markInterior = [&]() {
    boundaryFlag.resize(tr.P.size(), 0);
    vertexEdge.resize(tr.P.size(), -1);
  };
  // Chords (interior edges between two boundary vertices) split at their midpoints. Done after
  // the quality refinement (which removes most chords on its own), so that midpoints of chords
  // between nearly collinear boundary vertices (flat ears) do not seed slivers; refinement then
  // runs again on the triangles around the midpoints.
  auto splitChords = [&]() {
    Index count = 0;
    for (std::size_t t = 0; t < tr.T.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Tri A = tr.T[t];
        const int a = A.V[(k + 1) % 3], b = A.V[(k + 2) % 3];
        if (!A.C[k] && A.N[k] >= 0 && isBoundaryVertex(a) && isBoundaryVertex(b))
        {
          // The midpoint lies on this edge: insert it there directly, then look at the
          // (changed) triangle t again from its first edge.
          const int p = static_cast<int>(tr.P.size());
          tr.P.push_back(0.5 * (tr.P[a] + tr.P[b])); // a or b may be a boundary Steiner point
          tr.VertexTri.push_back(static_cast<int>(t));
          tr.InsertOnEdge(static_cast<int>(t), k, p, stack);
          markInterior();
          ++count;
          k = -1;
        }
      }
    }
    return count;
  };
  // Refinement.
  const double minAngle = options.MinAngleDegrees * Pi / 180.0;
  const double maxEdge2 = options.MaxEdgeLength > 0 ? options.MaxEdgeLength * options.MaxEdgeLength
                                                     : std::numeric_limits<double>::infinity();
  std::vector<double> vertexH(n); // longer boundary edge at each polygon vertex
  for (Index i = 0; i < n; ++i)
  {
    vertexH[i] = std::max(boundaryLength[i], boundaryLength[(i + n - 1) % n]);
  }
  auto isBad = [&](int t) {
    const Tri& A = tr.T[t];
    const Vec2 &a = tr.P[A.V[0]], &b = tr.P[A.V[1]], &c = tr.P[A.V[2]];
    // Size: the longest edge that refinement can shorten (boundary edges are never split).
    const double l2[3] = { (c - b).squaredNorm(), (a - c).squaredNorm(), (b - a).squaredNorm() };
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      if (!A.C[k] || options.SplitBoundary)
      {
        longest = std::max(longest, l2[k]);
      }
    }
    // Next to a long boundary edge no triangle can be small: the size bound there is the
    // longest boundary edge at one of the triangle's polygon vertices (else the refinement
    // would keep trying to shrink triangles it cannot shrink, and seed slivers doing it).
    double limit2 = maxEdge2;
    for (int k = 0; k < 3; ++k)
    {
      if (A.V[k] < n && !options.SplitBoundary)
      {
        limit2 = std::max(limit2, vertexH[A.V[k]] * vertexH[A.V[k]]);
      }
    }
    if (longest > limit2)
    {
      return true;
    }
    if (minAngle <= 0.0)
    {
      return false;
    }
    int corner = 0;
    if (MinAngle(a, b, c, &corner) >= minAngle)
    {
      return false;
    }
    // The smallest angle between two boundary edges is an input corner: leave it.
    return !(A.C[(corner + 1) % 3] && A.C[(corner + 2) % 3]);
  };
  std::vector<char> apexTried(n, 0);
  std::vector<std::pair<int, int>> queue; // (triangle, stamp)
  for (std::size_t t = 0; t < tr.T.size(); ++t)
  {
    queue.push_back({ static_cast<int>(t), tr.T[t].Stamp });
  }
  std::size_t head = 0;
  Index steiner = static_cast<Index>(tr.P.size()) - n;
  std::size_t lastTriangleCount = tr.T.size();
  // Queues the triangles around vertex p (both ways round: p may be on the boundary).
  auto queueAround = [&](int p) {
    for (int dir = 0; dir < 2; ++dir)
    {
      int s = tr.VertexTri[p];
      for (int spin = 0; spin < 256 && s >= 0; ++spin)
      {
        queue.push_back({ s, tr.T[s].Stamp });
        const Tri& S = tr.T[s];
        const int ip = Triangulator::Index3(S, p);
        s = dir == 0 ? S.N[(ip + 2) % 3] : S.N[(ip + 1) % 3];
        if (s == tr.VertexTri[p])
        {
          break;
        }
      }
    }
  };
  // SplitBoundary: splits subsegment j of input edge i at its parameter midpoint (a point of the
  // input edge itself, computed from its ends). Refused below MinBoundarySplitFraction of the
  // input edge, so that small input angles cannot make it cascade.
  auto splitSubsegment = [&](Index i, std::size_t j) -> bool {
    std::vector<OnEdge>& se = sub[i];
    const double tm = 0.5 * (se[j].T + se[j + 1].T);
    if (se[j + 1].T - se[j].T < 2.0 * options.MinBoundarySplitFraction)
    {
      return false;
    }
    int t = -1, k = -1;
    if (!tr.FindEdge(se[j].V, se[j + 1].V, t, k) || !tr.T[t].C[k] || tr.T[t].N[k] >= 0)
    {
      return false;
    }
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const int p = static_cast<int>(tr.P.size());
    tr.P.push_back((1.0 - tm) * a + tm * b);
    tr.VertexTri.push_back(t);
    markInterior();
    boundaryFlag[p] = 1;
    vertexEdge[p] = i;
    tr.InsertOnBoundaryEdge(t, k, p, stack);
    se.insert(se.begin() + static_cast<std::ptrdiff_t>(j + 1), OnEdge{ tm, p });
    result.BoundarySteinerPoints.push_back({ p, i, tm });
    queueAround(p);
    return true;
  };
  // The input edge and subsegment of the boundary edge (u, v).
  auto subsegmentOf = [&](int u, int v, Index& i, std::size_t& j) -> bool {
    if (u >= n)
    {
      i = vertexEdge[u];
    }
    else if (v >= n)
    {
      i = vertexEdge[v];
    }
    else
    {
      i = (u + 1) % n == v ? u : v;
    }
    if (i < 0)
    {
      return false;
    }
    const std::vector<OnEdge>& se = sub[i];
    for (j = 0; j + 1 < se.size(); ++j)
    {
      if ((se[j].V == u && se[j + 1].V == v) || (se[j].V == v && se[j + 1].V == u))
      {
        return true;
      }
    }
    return false;
  };
  // Splits every subsegment whose diametral circle strictly contains q; returns how many.
  auto splitEncroachedBy = [&](const Vec2& q) {
    std::vector<std::pair<Index, std::size_t>> hits;
    boundaryGrid.Query(q, q, [&](Index i) {
      const std::vector<OnEdge>& se = sub[i];
      for (std::size_t j = 0; j + 1 < se.size(); ++j)
      {
        if ((tr.P[se[j].V] - q).dot(tr.P[se[j + 1].V] - q) < 0.0)
        {
          hits.push_back({ i, j });
        }
      }
    });
    // Later subsegments of an edge first, so that earlier indices stay valid.
    std::sort(hits.begin(), hits.end(), [](const auto& x, const auto& y) {
      return x.first < y.first || (x.first == y.first && x.second > y.second);
    });
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
    Index count = 0;
    for (const auto& [i, j] : hits)
    {
      count += splitSubsegment(i, j) ? 1 : 0;
    }
    return count;
  };
  // Splits the subsegments whose own triangle's apex lies in their diametral circle (Ruppert's
  // encroachment in a constrained Delaunay triangulation), until none is left.
  auto splitEncroachedSubsegments = [&]() {
    Index count = 0;
    for (int pass = 0; pass < 64; ++pass)
    {
      Index now = 0;
      for (std::size_t t = 0; t < tr.T.size(); ++t)
      {
        for (int k = 0; k < 3; ++k)
        {
          const Tri& A = tr.T[t];
          if (!A.C[k])
          {
            continue;
          }
          const int u = A.V[(k + 1) % 3], v = A.V[(k + 2) % 3];
          if ((tr.P[u] - tr.P[A.V[k]]).dot(tr.P[v] - tr.P[A.V[k]]) >= 0.0)
          {
            continue;
          }
          Index i = -1;
          std::size_t j = 0;
          if (subsegmentOf(u, v, i, j) && splitSubsegment(i, j))
          {
            ++now;
          }
        }
      }
      count += now;
      if (now == 0)
      {
        break;
      }
    }
    return count;
  };
  if (options.SplitBoundary)
  {
    steiner += splitEncroachedSubsegments();
    queue.clear();
    head = 0;
    for (std::size_t t = 0; t < tr.T.size(); ++t)
    {
      queue.push_back({ static_cast<int>(t), tr.T[t].Stamp });
    }
    lastTriangleCount = tr.T.size();
  }
  ReportProgress(progress, 0.35);
  double progressSoFar = 0.35;
  for (int round = 0;; ++round)
  {
  while (head < queue.size() && steiner < options.MaxSteinerPoints)
  {
    const auto [t, stamp] = queue[head++];
    if ((head & 4095) == 0)
    {
      // Monotone across the rounds (the queue restarts after each chord split).
      progressSoFar = std::max(progressSoFar,
        0.35 + 0.6 * std::min(1.0, static_cast<double>(head) / (queue.size() + 1)));
      ReportProgress(progress, progressSoFar);
    }
    if (tr.T[t].Stamp != stamp || !isBad(t))
    {
      continue;
    }
    const Tri& A = tr.T[t];
    const Vec2 cc = Circumcenter(tr.P[A.V[0]], tr.P[A.V[1]], tr.P[A.V[2]]);
    bool inserted = false;
    if (options.SplitBoundary && cc.allFinite())
    {
      // Ruppert: a circumcentre that encroaches boundary subsegments splits them instead.
      const Index split = splitEncroachedBy(cc);
      if (split > 0)
      {
        steiner += split;
        for (std::size_t k = lastTriangleCount; k < tr.T.size(); ++k)
        {
          queue.push_back({ static_cast<int>(k), tr.T[k].Stamp });
        }
        lastTriangleCount = tr.T.size();
        queue.push_back({ t, tr.T[t].Stamp });
        continue;
      }
    }
    const Index enc = cc.allFinite() && !options.SplitBoundary ? encroached(cc) : -1;
    if (cc.allFinite() && enc < 0)
    {
      inserted = insertAt(t, cc, true);
    }
    if (!inserted && cc.allFinite())
    {
      // The circumcentre encroaches (or is blocked): try points between the midpoint of the
      // shortest edge and the circumcentre, off-centre style, that encroach nothing and stay
      // at least 0.3 x the shortest edge from the vertices around them.
      const Tri& B = tr.T[t];
      int ks = 0;
      double shortest = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        const double l = (tr.P[B.V[(k + 1) % 3]] - tr.P[B.V[(k + 2) % 3]]).norm();
        if (l < shortest)
        {
          shortest = l;
          ks = k;
        }
      }
      const Vec2 mid = 0.5 * (tr.P[B.V[(ks + 1) % 3]] + tr.P[B.V[(ks + 2) % 3]]);
      for (double f : { 0.6, 0.4 })
      {
        const Vec2 q = mid + f * (cc - mid);
        if (encroached(q) >= 0)
        {
          continue;
        }
        int s2 = t, e2 = -1;
        if (tr.Locate(q, s2, e2) != Triangulator::WalkResult::Inside)
        {
          continue;
        }
        bool farEnough = true;
        for (int k = 0; k < 3; ++k)
        {
          farEnough = farEnough && (tr.P[tr.T[s2].V[k]] - q).norm() >= 0.3 * shortest;
        }
        if (farEnough && insertAt(s2, q, false))
        {
          inserted = true;
          break;
        }
      }
    }
    if (!inserted)
    {
      // Try the apex of the equilateral triangle on the boundary edge that blocks it.
      Index e = enc;
      if (e < 0)
      {
        for (int k = 0; k < 3 && e < 0; ++k)
        {
          const Tri& B = tr.T[t];
          if (B.C[k])
          {
            const int a = B.V[(k + 1) % 3], b = B.V[(k + 2) % 3];
            if (a < n && b < n) // not a subsegment of a split edge
            {
              e = (b == (a + 1) % n) ? a : b;
            }
          }
        }
      }
      if (e >= 0 && !apexTried[e])
      {
        apexTried[e] = 1;
        // The polygon interior is on the left of e in counter-clockwise order.
        const Vec2& a = polygon[e];
        const Vec2& b = polygon[(e + 1) % n];
        Vec2 normal(-(b - a).y(), (b - a).x());
        if (area2 < 0)
        {
          normal = -normal;
        }
        const double len = (b - a).norm();
        const Vec2 apex = 0.5 * (a + b) + (0.5 * std::sqrt(3.0)) * normal;
        if (encroached(apex) < 0)
        {
          int s = t, ee = -1;
          const auto w = tr.Locate(apex, s, ee);
          bool farEnough = w == Triangulator::WalkResult::Inside;
          if (farEnough)
          {
            const Tri& S = tr.T[s];
            for (int k = 0; k < 3; ++k)
            {
              farEnough = farEnough && (tr.P[S.V[k]] - apex).norm() >= 0.5 * len;
            }
          }
          if (farEnough)
          {
            inserted = insertAt(s, apex, false);
          }
        }
      }
    }
    if (inserted)
    {
      ++steiner;
      for (std::size_t k = lastTriangleCount; k < tr.T.size(); ++k)
      {
        queue.push_back({ static_cast<int>(k), tr.T[k].Stamp });
      }
      lastTriangleCount = tr.T.size();
      // Reused slots were touched too: requeue the triangles around the new point.
      const int p = static_cast<int>(tr.P.size()) - 1;
      int s = tr.VertexTri[p];
      for (int spin = 0; spin < 64 && s >= 0; ++spin)
      {
        queue.push_back({ s, tr.T[s].Stamp });
        const Tri& S = tr.T[s];
        const int ip = Triangulator::Index3(S, p);
        s = S.N[(ip + 2) % 3];
        if (s == tr.VertexTri[p])
        {
          break;
        }
      }
      if (queue.size() > 4 * tr.T.size() + 1024 && head > queue.size() / 2)
      {
        queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(head));
        head = 0;
      }
    }
  }
  // Chords left by the refinement (or made by its flips) are split, then the triangles are
  // refined again; a few rounds suffice (the count printed by the tests is 0 after round 2).
  if (!options.SplitChords)
  {
    break;
  }
  Index split = splitChords();
  if (options.SplitBoundary && split > 0)
  {
    split += splitEncroachedSubsegments(); // subsegments the new midpoints encroach
  }
  steiner += split;
  if (split == 0)
  {
    break;
  }
  if (round >= 8)
  {
    while (splitChords() > 0)
    {
    }
    break;
  }
  queue.clear();
  head = 0;
  for (std::size_t t = 0; t < tr.T.size(); ++t)
  {
    queue.push_back({ static_cast<int>(t), tr.T[t].Stamp });
  }
  lastTriangleCount = tr.T.size();
  }
  // Output.
  result.BoundaryLoop.reserve(n + result.BoundarySteinerPoints.size());
  for (Index i = 0; i < n; ++i)
  {
    result.BoundaryLoop.push_back(i);
    if (options.SplitBoundary)
    {
      for (std::size_t j = 1; j + 1 < sub[i].size(); ++j)
      {
        result.BoundaryLoop.push_back(sub[i][j].V);
      }
    }
  }
  result.BoundaryVertexCount = n;
  result.SteinerPoints = static_cast<Index>(tr.P.size()) - n;
  result.Flips = tr.Flips;
  result.Mesh.Points.resize(tr.P.size());
  for (std::size_t i = 0; i < tr.P.size(); ++i)
  {
    result.Mesh.Points[i] = Vec3(tr.P[i].x(), tr.P[i].y(), 0.0);
  }
  result.Mesh.Triangles.resize(tr.T.size());
  double minAll = Pi, minInterior = Pi;
  Index bad = 0;
  for (std::size_t t = 0; t < tr.T.size(); ++t)
  {
    const Tri& A = tr.T[t];
    result.Mesh.Triangles[t] = { A.V[0], A.V[1], A.V[2] };
    const double ang = MinAngle(tr.P[A.V[0]], tr.P[A.V[1]], tr.P[A.V[2]]);
    minAll = std::min(minAll, ang);
    if (A.V[0] >= n && A.V[1] >= n && A.V[2] >= n)
    {
      minInterior = std::min(minInterior, ang);
    }
    if (ang < minAngle)
    {
      ++bad;
    }
  }
  // Input features (see the header): sharp corners, abrupt changes of boundary edge length and
  // necks; triangles with a vertex within 2 H_f of a feature vertex f are exempt from the bound.
  {
    const double sharp = options.FeatureAngleDegrees * Pi / 180.0;
    std::vector<double> radius(n, 0.0);
    for (Index i = 0; i < n; ++i)
    {
      const Index ip = (i + n - 1) % n, in = (i + 1) % n;
      const double l0 = boundaryLength[ip], l1 = boundaryLength[i];
      // Interior angle at i (the interior is on the left of the counter-clockwise polygon).
      Vec2 e0 = polygon[ip] - polygon[i], e1 = polygon[in] - polygon[i];
      if (area2 < 0)
      {
        std::swap(e0, e1);
      }
      double interior = std::atan2(e1.x() * e0.y() - e1.y() * e0.x(), e1.dot(e0));
      if (interior < 0)
      {
        interior += 2 * Pi;
      }
      bool feature = interior < sharp || std::max(l0, l1) > options.FeatureEdgeRatio * std::min(l0, l1);
      if (!feature)
      {
        // Neck: a boundary edge not touching i or its neighbours closer than NeckFactor x H_i.
        const double r = options.FeatureNeckFactor * vertexH[i];
        const Vec2& q = polygon[i];
        boundaryGrid.Query(q - Vec2(r, r), q + Vec2(r, r), [&](Index j) {
          if (feature || j == i || j == ip || j == in || (j + 1) % n == ip)
          {
            return;
          }
          const Vec2& a = polygon[j];
          const Vec2 ab = polygon[(j + 1) % n] - a;
          const double s = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
          feature = (a + s * ab - q).norm() < r;
        });
      }
      if (feature)
      {
        radius[i] = 2.0 * vertexH[i];
        result.FeatureVertices.push_back(i);
      }
    }
    std::vector<char> exemptVertex(tr.P.size(), 0);
    if (!result.FeatureVertices.empty())
    {
      Grid fg;
      fg.Init(lo, hi, 2.0 * meanEdge, static_cast<Index>(result.FeatureVertices.size()));
      for (Index f : result.FeatureVertices)
      {
        const Vec2 r(radius[f], radius[f]);
        fg.CountBox(polygon[f] - r, polygon[f] + r);
      }
      fg.Finish();
      for (Index f : result.FeatureVertices)
      {
        const Vec2 r(radius[f], radius[f]);
        fg.FillBox(polygon[f] - r, polygon[f] + r, f);
      }
      for (std::size_t v = 0; v < tr.P.size(); ++v)
      {
        const Vec2& q = tr.P[v];
        fg.Query(q, q, [&](Index f) {
          if ((tr.P[v] - polygon[f]).norm() <= radius[f])
          {
            exemptVertex[v] = 1;
          }
        });
      }
    }
    double minAway = Pi;
    for (const Tri& A : tr.T)
    {
      if (exemptVertex[A.V[0]] || exemptVertex[A.V[1]] || exemptVertex[A.V[2]])
      {
        ++result.ExemptTriangles;
        continue;
      }
      const double ang = MinAngle(tr.P[A.V[0]], tr.P[A.V[1]], tr.P[A.V[2]]);
      minAway = std::min(minAway, ang);
      if (ang < minAngle)
      {
        ++result.BadTrianglesAwayFromFeatures;
      }
    }
    result.MinAngleAwayFromFeaturesDegrees = minAway * 180.0 / Pi;
  }
  result.MinAngleDegrees = minAll * 180.0 / Pi;
  result.MinInteriorAngleDegrees = minInterior * 180.0 / Pi;
  result.BadTriangles = bad;
  result.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count();
  ReportProgress(progress, 1.0);
  return result;
}
}
