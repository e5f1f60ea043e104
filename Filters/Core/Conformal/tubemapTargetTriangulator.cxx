// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTargetTriangulator.h"

#include "tubemapError.h"
#include "tubemapPredicates2D.h"
#include "tubemapTargetBoxGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace tubemap
{
namespace target
{
void Triangulator::SetNeighbour(int t, int old, int now)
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

void Triangulator::Touch(int t)
{
  ++this->T[t].Stamp;
  for (int k = 0; k < 3; ++k)
  {
    this->VertexTri[this->T[t].V[k]] = t;
  }
}

void Triangulator::Flip(int t, int k)
{
  Tri& A = this->T[t];
  const int u = A.N[k];
  Tri& B = this->T[u];
  // A = (a, b, c) with a = V[k]; B contains c, b and d.
  const int a = A.V[k], b = A.V[(k + 1) % 3], c = A.V[(k + 2) % 3];
  const int jb = NeighbourIndex(B, t);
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

void Triangulator::Legalize(std::vector<std::pair<int, int>>& stack)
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
    const int jb = NeighbourIndex(B, t);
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

void Triangulator::InsertInTriangle(int t, int p, std::vector<std::pair<int, int>>& stack)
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

void Triangulator::InsertOnBoundaryEdge(int t, int k, int p, std::vector<std::pair<int, int>>& stack)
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

bool Triangulator::FindEdge(int a, int b, int& tOut, int& kOut) const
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

void Triangulator::InsertOnEdge(int t, int k, int p, std::vector<std::pair<int, int>>& stack)
{
  const int u = this->T[t].N[k];
  const Tri A = this->T[t];
  const Tri B = this->T[u];
  const int a = A.V[k], b = A.V[(k + 1) % 3], c = A.V[(k + 2) % 3];
  const int jb = NeighbourIndex(B, t);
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

Triangulator::WalkResult Triangulator::Locate(const Vec2& q, int& t, int& edge) const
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

double MinAngle(const Vec2& a, const Vec2& b, const Vec2& c, int* corner)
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

std::vector<std::array<int, 3>> ClipEars(
  const Polyline2& polygon, double area2, const Vec2& lo, const Vec2& hi, double meanEdge)
{
  const Index n = static_cast<Index>(polygon.size());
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
    BoxGrid g;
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
  return ears;
}

void ConnectEars(Triangulator& tr, const std::vector<std::array<int, 3>>& ears, Index n)
{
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
}

namespace
{
// Turns around vertex a from its triangle, across the edge (a, V[ia+1]) (forward) or (V[ia+2], a),
// to the triangle with the counter-clockwise edge a->b: its index and the index of the vertex
// opposite that edge. Forward stops when it comes back round.
bool SpinToEdge(const Triangulator& tr, int a, int b, bool forward, int& found, int& fk)
{
  int t = tr.VertexTri[a];
  for (int spin = 0; spin < 4096 && t >= 0; ++spin)
  {
    const Tri& A = tr.T[t];
    const int ia = Triangulator::Index3(A, a);
    if (A.V[(ia + 1) % 3] == b)
    {
      found = t;
      fk = (ia + 2) % 3;
      return true;
    }
    t = A.N[forward ? (ia + 2) % 3 : (ia + 1) % 3];
    if (forward && t == tr.VertexTri[a])
    {
      break;
    }
  }
  return false;
}
}

void FlipToDelaunay(Triangulator& tr, Index n)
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
  const std::size_t maxFlips =
    20 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n) + 1000;
  while (!edges.empty() && guard++ < maxFlips)
  {
    const auto [a, b] = edges.back();
    edges.pop_back();
    // Find the triangle with edge a->b (counter-clockwise) around a; round the other way too
    // for a boundary vertex.
    int found = -1, fk = -1;
    if (!SpinToEdge(tr, a, b, true, found, fk))
    {
      SpinToEdge(tr, a, b, false, found, fk);
    }
    if (found < 0 || tr.T[found].C[fk] || tr.T[found].N[fk] < 0)
    {
      continue;
    }
    const Tri& A = tr.T[found];
    const Tri& B = tr.T[A.N[fk]];
    const int d = B.V[Triangulator::NeighbourIndex(B, found)];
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
}
}
