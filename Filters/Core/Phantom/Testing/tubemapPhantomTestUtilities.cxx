// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomTestUtilities.h"

#include "tubemapColonPhantom.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace tubemap
{
namespace phantomtest
{
const ColonPhantom& DefaultPhantom()
{
  static const ColonPhantom phantom;
  return phantom;
}

namespace
{
struct HalfEdge
{
  Index A, B; // A < B
  Index Face;
  int Dir; // +1: the face goes A -> B
  bool operator<(const HalfEdge& o) const
  {
    return std::tie(A, B, Face) < std::tie(o.A, o.B, o.Face);
  }
};

Index Find(std::vector<Index>& parent, Index x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}

void ExpectClosedGenus0(const TriMesh& mesh)
{
  const MeshTopology t = AnalyzeTopology(mesh);
  EXPECT_EQ(0, t.BoundaryEdges);
  EXPECT_EQ(0, t.NonManifoldEdges);
  EXPECT_EQ(0, t.NonManifoldVertices);
  EXPECT_EQ(0, t.InconsistentEdges);
  EXPECT_EQ(0, t.DegenerateFaces);
  EXPECT_EQ(0, t.UnusedVertices);
  EXPECT_EQ(1, t.Components);
  EXPECT_EQ(2, t.EulerCharacteristic());
  EXPECT_EQ(2 * t.Edges, 3 * t.Faces);
  EXPECT_GT(SignedVolume(mesh), 0.0);
}

MeshTopology AnalyzeTopology(const TriMesh& mesh)
{
  MeshTopology t;
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  t.Faces = nf;
  std::vector<char> used(nv, 0);
  std::vector<HalfEdge> edges;
  edges.reserve(3 * nf);
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& tri = mesh.Triangles[f];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      ++t.DegenerateFaces;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Index a = tri[k], b = tri[(k + 1) % 3];
      used[a] = 1;
      edges.push_back({ std::min(a, b), std::max(a, b), f, a < b ? 1 : -1 });
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    (used[v] ? t.Vertices : t.UnusedVertices) += 1;
  }
  std::sort(edges.begin(), edges.end());
  std::vector<Index> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while (j < edges.size() && edges[j].A == edges[i].A && edges[j].B == edges[i].B)
    {
      ++j;
    }
    const std::size_t n = j - i;
    ++t.Edges;
    if (n == 1)
    {
      ++t.BoundaryEdges;
    }
    else if (n > 2)
    {
      ++t.NonManifoldEdges;
    }
    else if (edges[i].Dir == edges[i + 1].Dir)
    {
      ++t.InconsistentEdges;
    }
    const Index first = edges[i].Face;
    for (auto it = edges.begin() + static_cast<std::ptrdiff_t>(i) + 1;
         it != edges.begin() + static_cast<std::ptrdiff_t>(j); ++it)
    {
      const Index a = Find(parent, first), b = Find(parent, it->Face);
      if (a != b)
      {
        parent[a] = b;
      }
    }
    i = j;
  }
  for (Index f = 0; f < nf; ++f)
  {
    if (Find(parent, f) == f)
    {
      ++t.Components;
    }
  }
  // Vertex fans: the link of each vertex (the edge opposite it in each incident triangle) must be
  // one closed cycle.
  std::vector<Index> start(nv + 1, 0);
  for (const Triangle& tri : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[tri[k] + 1];
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<std::pair<Index, Index>> link(start[nv]);
  std::vector<Index> fill(start.begin(), start.end() - 1);
  for (const Triangle& tri : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      link[fill[tri[k]]++] = { tri[(k + 1) % 3], tri[(k + 2) % 3] };
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    const Index b = start[v], e = start[v + 1];
    if (b == e)
    {
      continue;
    }
    // Follow the oriented link u -> w from the first entry; a closed fan returns after exactly
    // e - b steps having visited every entry once.
    std::unordered_map<Index, Index> next;
    bool ok = true;
    for (Index q = b; q < e; ++q)
    {
      if (!next.emplace(link[q].first, link[q].second).second)
      {
        ok = false;
      }
    }
    if (ok)
    {
      Index cur = link[b].first;
      Index steps = 0;
      do
      {
        auto it = next.find(cur);
        if (it == next.end())
        {
          ok = false;
          break;
        }
        cur = it->second;
        ++steps;
      } while (cur != link[b].first && steps <= e - b);
      ok = ok && steps == e - b;
    }
    if (!ok)
    {
      ++t.NonManifoldVertices;
    }
  }
  return t;
}

double SignedVolume(const TriMesh& mesh)
{
  double v = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    v += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]]));
  }
  return v / 6.0;
}

double WindingNumber(const TriMesh& mesh, const Vec3& p)
{
  double sum = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    const Vec3 a = mesh.Points[t[0]] - p;
    const Vec3 b = mesh.Points[t[1]] - p;
    const Vec3 c = mesh.Points[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum / (4.0 * 3.14159265358979323846);
}

namespace
{
// Does segment p + t (q - p), t in [t0, t1], meet triangle (a, b, c)? Non-parallel case only.
bool SegmentHitsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
  const Vec3& c, double t0, double t1)
{
  const Vec3 d = q - p;
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  const double scale = d.norm() * e1.norm() * e2.norm();
  if (std::abs(det) <= 1e-12 * scale)
  {
    return false;
  }
  const double inv = 1.0 / det;
  const Vec3 s = p - a;
  const double u = s.dot(h) * inv;
  if (u < -1e-12 || u > 1.0 + 1e-12)
  {
    return false;
  }
  const Vec3 qv = s.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < -1e-12 || u + v > 1.0 + 1e-12)
  {
    return false;
  }
  const double t = e2.dot(qv) * inv;
  return t >= t0 && t <= t1;
}

bool TrianglesIntersect(const TriMesh& m, Index i, Index j)
{
  const Triangle& A = m.Triangles[i];
  const Triangle& B = m.Triangles[j];
  int shared = 0;
  for (int x = 0; x < 3; ++x)
  {
    for (int y = 0; y < 3; ++y)
    {
      shared += A[x] == B[y];
    }
  }
  const Vec3* pa[3] = { &m.Points[A[0]], &m.Points[A[1]], &m.Points[A[2]] };
  const Vec3* pb[3] = { &m.Points[B[0]], &m.Points[B[1]], &m.Points[B[2]] };
  if (shared >= 2)
  {
    // Neighbours across an edge intersect only when folded onto each other.
    const Vec3 na = (*pa[1] - *pa[0]).cross(*pa[2] - *pa[0]).normalized();
    const Vec3 nb = (*pb[1] - *pb[0]).cross(*pb[2] - *pb[0]).normalized();
    return na.dot(nb) < -0.95;
  }
  if (shared == 1)
  {
    // Both contain the shared vertex O, and their intersection is convex: it is more than O iff
    // some direction from O lies strictly inside both triangles' corner wedges at O.
    int ia = 0, ib = 0;
    for (int x = 0; x < 3; ++x)
    {
      for (int y = 0; y < 3; ++y)
      {
        if (A[x] == B[y])
        {
          ia = x;
          ib = y;
        }
      }
    }
    const Vec3& o = *pa[ia];
    const Vec3 a1 = *pa[(ia + 1) % 3] - o, a2 = *pa[(ia + 2) % 3] - o;
    const Vec3 b1 = *pb[(ib + 1) % 3] - o, b2 = *pb[(ib + 2) % 3] - o;
    const Vec3 na = a1.cross(a2).normalized();
    const Vec3 nb = b1.cross(b2).normalized();
    // Strictly inside the wedge (p1, p2) with normal n (p1 x p2 along n).
    auto inWedge = [](const Vec3& p1, const Vec3& p2, const Vec3& n, const Vec3& x) {
      const double tol = 1e-9 * x.norm();
      return p1.normalized().cross(x).dot(n) > tol && x.cross(p2.normalized()).dot(n) > tol;
    };
    const Vec3 d = na.cross(nb);
    if (d.norm() > 1e-9)
    {
      for (double sign : { 1.0, -1.0 })
      {
        const Vec3 dir = sign * d.normalized();
        if (inWedge(a1, a2, na, dir) && inWedge(b1, b2, nb, dir))
        {
          return true;
        }
      }
      return false;
    }
    // Coplanar: the wedges overlap iff an edge or the bisector of one is inside the other.
    const Vec3 n = na;
    const Vec3 ma = a1.normalized() + a2.normalized();
    const Vec3 mb = b1.normalized() + b2.normalized();
    const double orientB = nb.dot(n) > 0.0 ? 1.0 : -1.0;
    return inWedge(a1, a2, n, b1) || inWedge(a1, a2, n, b2) || inWedge(a1, a2, n, mb) ||
      inWedge(b1, b2, orientB * n, a1) || inWedge(b1, b2, orientB * n, a2) ||
      inWedge(b1, b2, orientB * n, ma);
  }
  auto edgesAgainst = [&](const Vec3* const* pe, const Vec3* const* pf) {
    for (int k = 0; k < 3; ++k)
    {
      if (SegmentHitsTriangle(*pe[k], *pe[(k + 1) % 3], *pf[0], *pf[1], *pf[2], 0.0, 1.0))
      {
        return true;
      }
    }
    return false;
  };
  return edgesAgainst(pa, pb) || edgesAgainst(pb, pa);
}
}

std::vector<std::pair<Index, Index>> SelfIntersections(const TriMesh& mesh, Index maxPairs)
{
  std::vector<std::pair<Index, Index>> out;
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  if (nf == 0)
  {
    return out;
  }
  std::vector<Vec3> lo(nf), hi(nf);
  double edgeSum = 0.0;
  Vec3 glo = mesh.Points[mesh.Triangles[0][0]], ghi = glo;
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    lo[f] = mesh.Points[t[0]].cwiseMin(mesh.Points[t[1]]).cwiseMin(mesh.Points[t[2]]);
    hi[f] = mesh.Points[t[0]].cwiseMax(mesh.Points[t[1]]).cwiseMax(mesh.Points[t[2]]);
    edgeSum += (mesh.Points[t[1]] - mesh.Points[t[0]]).norm();
    glo = glo.cwiseMin(lo[f]);
    ghi = ghi.cwiseMax(hi[f]);
  }
  const double cell = std::max(1e-6, 2.0 * edgeSum / static_cast<double>(nf));
  Index n[3];
  for (int a = 0; a < 3; ++a)
  {
    n[a] = static_cast<Index>((ghi[a] - glo[a]) / cell) + 1;
  }
  auto cellOf = [&](const Vec3& p, int a) {
    return std::min<Index>(n[a] - 1, std::max<Index>(0, static_cast<Index>((p[a] - glo[a]) / cell)));
  };
  std::unordered_map<Index, std::vector<Index>> grid;
  for (Index f = 0; f < nf; ++f)
  {
    for (Index z = cellOf(lo[f], 2); z <= cellOf(hi[f], 2); ++z)
      for (Index y = cellOf(lo[f], 1); y <= cellOf(hi[f], 1); ++y)
        for (Index x = cellOf(lo[f], 0); x <= cellOf(hi[f], 0); ++x)
        {
          grid[x + n[0] * (y + n[1] * z)].push_back(f);
        }
  }
  for (const auto& entry : grid)
  {
    const std::vector<Index>& list = entry.second;
    for (std::size_t p = 0; p < list.size(); ++p)
    {
      for (std::size_t q = p + 1; q < list.size(); ++q)
      {
        const Index i = list[p], j = list[q];
        const Vec3 ilo = lo[i].cwiseMax(lo[j]);
        const Vec3 ihi = hi[i].cwiseMin(hi[j]);
        if ((ihi - ilo).minCoeff() < 0.0)
        {
          continue;
        }
        // Test each pair once: in the cell holding the low corner of the boxes' overlap.
        const Index home = cellOf(ilo, 0) + n[0] * (cellOf(ilo, 1) + n[1] * cellOf(ilo, 2));
        if (home != entry.first)
        {
          continue;
        }
        if (TrianglesIntersect(mesh, i, j))
        {
          out.emplace_back(std::min(i, j), std::max(i, j));
          if (static_cast<Index>(out.size()) >= maxPairs)
          {
            return out;
          }
        }
      }
    }
  }
  return out;
}

double Trilinear(const std::vector<float>& v, const Index dims[3], const Vec3& ijk)
{
  Index i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double x = std::min(std::max(ijk[a], 0.0), static_cast<double>(dims[a] - 1));
    i0[a] = std::min<Index>(dims[a] - 2, static_cast<Index>(std::floor(x)));
    i0[a] = std::max<Index>(0, i0[a]);
    f[a] = x - static_cast<double>(i0[a]);
  }
  auto at = [&](Index i, Index j, Index k) {
    return static_cast<double>(v[i + dims[0] * (j + dims[1] * k)]);
  };
  double r = 0.0;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
      {
        const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
        if (w != 0.0)
        {
          r += w * at(i0[0] + dx, i0[1] + dy, i0[2] + dz);
        }
      }
  return r;
}
}
}
