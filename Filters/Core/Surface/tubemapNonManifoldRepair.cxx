// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapNonManifoldRepair.h"

#include "tubemapSurfaceOrientationFill.h"
#include "tubemapSurfaceUnionFind.h"
#include "tubemapConstants.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace tubemap
{
namespace
{
using UnionFind = surface::MinUnionFind; // tubemapSurfaceUnionFind.h

// Slot s = 3 f + k is the directed edge Triangles[f][k] -> Triangles[f][(k + 1) % 3].
Index From(const std::vector<Triangle>& t, Index s)
{
  return t[s / 3][s % 3];
}
Index To(const std::vector<Triangle>& t, Index s)
{
  return t[s / 3][(s % 3 + 1) % 3];
}
// The corner of slot s's face at vertex v.
Index CornerAt(const std::vector<Triangle>& t, Index s, Index v)
{
  const Index f = s / 3;
  for (int k = 0; k < 3; ++k)
  {
    if (t[f][k] == v)
    {
      return 3 * f + k;
    }
  }
  return -1;
}

// Undirected edges of the live faces, each with the slots of its faces.
struct EdgeTable
{
  std::vector<Index> Start; // edge e's slots: Slots[Start[e] .. Start[e + 1])
  std::vector<Index> Slots;
  Index Size() const { return static_cast<Index>(this->Start.size()) - 1; }
  Index Faces(Index e) const { return this->Start[e + 1] - this->Start[e]; }
  Index Slot(Index e, Index i) const { return this->Slots[this->Start[e] + i]; }
};

EdgeTable BuildEdges(const std::vector<Triangle>& tris, const std::vector<char>& alive)
{
  std::vector<std::pair<std::pair<Index, Index>, Index>> keys;
  keys.reserve(3 * tris.size());
  for (Index f = 0; f < static_cast<Index>(tris.size()); ++f)
  {
    if (!alive[f])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Index s = 3 * f + k, a = From(tris, s), b = To(tris, s);
      keys.push_back({ { std::min(a, b), std::max(a, b) }, s });
    }
  }
  std::sort(keys.begin(), keys.end());
  EdgeTable e;
  e.Slots.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (i == 0 || keys[i].first != keys[i - 1].first)
    {
      e.Start.push_back(static_cast<Index>(i));
    }
    e.Slots.push_back(keys[i].second);
  }
  e.Start.push_back(static_cast<Index>(keys.size()));
  return e;
}

// Mates across the two-face edges (-1 elsewhere).
std::vector<Index> ManifoldMates(const EdgeTable& e, std::size_t faces)
{
  std::vector<Index> mate(3 * faces, -1);
  for (Index i = 0; i < e.Size(); ++i)
  {
    if (e.Faces(i) == 2)
    {
      mate[e.Slot(i, 0)] = e.Slot(i, 1);
      mate[e.Slot(i, 1)] = e.Slot(i, 0);
    }
  }
  return mate;
}

// Corners joined across mated slots: a vertex's fans are the groups of its corners.
UnionFind Fans(const std::vector<Triangle>& tris, const std::vector<Index>& mate)
{
  UnionFind corners(static_cast<Index>(3 * tris.size()));
  for (Index s = 0; s < static_cast<Index>(mate.size()); ++s)
  {
    const Index m = mate[s];
    if (m > s)
    {
      for (const Index v : { From(tris, s), To(tris, s) })
      {
        corners.Union(CornerAt(tris, s, v), CornerAt(tris, m, v));
      }
    }
  }
  return corners;
}

// Per vertex, the number of fans among the live faces' corners.
std::vector<Index> FanCounts(const std::vector<Triangle>& tris, const std::vector<char>& alive,
  UnionFind& fans, Index nv)
{
  std::vector<Index> count(static_cast<std::size_t>(nv), 0);
  std::vector<std::vector<Index>> roots(static_cast<std::size_t>(nv));
  for (Index c = 0; c < static_cast<Index>(3 * tris.size()); ++c)
  {
    if (alive[c / 3])
    {
      roots[tris[c / 3][c % 3]].push_back(fans.Find(c));
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    std::vector<Index>& r = roots[v];
    std::sort(r.begin(), r.end());
    count[v] = static_cast<Index>(std::unique(r.begin(), r.end()) - r.begin());
  }
  return count;
}

Vec3 Normal(const TriMesh& m, const Triangle& t)
{
  return (m.Points[t[1]] - m.Points[t[0]]).cross(m.Points[t[2]] - m.Points[t[0]]);
}

std::string EdgeName(Index a, Index b)
{
  return "between points " + std::to_string(a) + " and " + std::to_string(b);
}
}

Index NonManifoldDefectLimit(Index edges, const NonManifoldRepairOptions& options)
{
  const Index byFraction = static_cast<Index>(std::floor(options.MaxDefectFraction * edges));
  return std::max<Index>(1, std::min(options.MaxDefects, byFraction));
}

bool NeedsNonManifoldRepair(const MeshReport& r)
{
  return (r.NonManifoldEdges > 0 || r.NonManifoldVertices > 0) && r.InputPoints > 0 &&
    r.InputTriangles > 0 && r.NonFinitePoints == 0 && r.InvalidIndexTriangles == 0 &&
    r.Triangles > 0;
}

NonManifoldRepair RepairNonManifold(const TriMesh& mesh, const NonManifoldRepairOptions& options)
{
  NonManifoldRepair out;
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    const bool inRange = std::all_of(t.begin(), t.end(), [nv](Index i) { return i >= 0 && i < nv; });
    if (!inRange || t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      throw Error("non-manifold repair: triangle " + std::to_string(f) +
        " has an invalid or repeated point index (validate the mesh first)");
    }
  }
  std::vector<Triangle> tris = mesh.Triangles;
  std::vector<char> alive(static_cast<std::size_t>(nf), 1);
  EdgeTable edges = BuildEdges(tris, alive);
  std::vector<Index> mate = ManifoldMates(edges, tris.size());
  out.Edges = edges.Size();

  // 1. Count the defects the way ValidateMesh does.
  std::vector<char> onBadEdge(static_cast<std::size_t>(nv), 0);
  for (Index e = 0; e < edges.Size(); ++e)
  {
    if (edges.Faces(e) > 2)
    {
      ++out.NonManifoldEdges;
      const Index s = edges.Slot(e, 0);
      onBadEdge[From(tris, s)] = onBadEdge[To(tris, s)] = 1;
    }
  }
  {
    UnionFind fans = Fans(tris, mate);
    const std::vector<Index> count = FanCounts(tris, alive, fans, nv);
    for (Index v = 0; v < nv; ++v)
    {
      if (count[v] > 1)
      {
        ++out.NonManifoldVertices;
        out.LoneNonManifoldVertices += onBadEdge[v] ? 0 : 1;
      }
    }
  }
  if (out.NonManifoldEdges == 0 && out.NonManifoldVertices == 0)
  {
    out.Mesh = mesh;
    return out;
  }
  const Index limit = NonManifoldDefectLimit(out.Edges, options);
  const std::string beyond = " are repaired as isolated defects; this mesh needs re-meshing)";
  if (out.NonManifoldEdges > limit)
  {
    throw Error("non-manifold edges: " + std::to_string(out.NonManifoldEdges) + " of " +
      std::to_string(out.Edges) + " (at most " + std::to_string(limit) + beyond);
  }
  if (out.LoneNonManifoldVertices > limit)
  {
    throw Error("non-manifold vertices: " + std::to_string(out.LoneNonManifoldVertices) +
      " away from non-manifold edges (at most " + std::to_string(limit) + beyond);
  }

  // 2. Sheets (faces joined through two-face edges). A small one with an open boundary that
  // hangs on a non-manifold edge is a fin: no closed wall goes through it.
  {
    UnionFind sheets(nf);
    for (Index s = 0; s < 3 * nf; ++s)
    {
      if (mate[s] > s)
      {
        sheets.Union(s / 3, mate[s] / 3);
      }
    }
    std::vector<Index> size(static_cast<std::size_t>(nf), 0);
    std::vector<char> open(static_cast<std::size_t>(nf), 0), hangs(static_cast<std::size_t>(nf), 0);
    for (Index f = 0; f < nf; ++f)
    {
      ++size[sheets.Find(f)];
    }
    for (Index e = 0; e < edges.Size(); ++e)
    {
      for (Index i = 0; i < edges.Faces(e); ++i)
      {
        const Index root = sheets.Find(edges.Slot(e, i) / 3);
        if (edges.Faces(e) == 1)
        {
          open[root] = 1;
        }
        else if (edges.Faces(e) > 2)
        {
          hangs[root] = 1;
        }
      }
    }
    const Index largest = static_cast<Index>(std::max_element(size.begin(), size.end()) - size.begin());
    for (Index root = 0; root < nf; ++root)
    {
      if (size[root] > 0 && root != largest && open[root] && hangs[root] &&
        size[root] <= options.MaxFinFaces)
      {
        ++out.FinsRemoved;
        out.FinTrianglesRemoved += size[root];
      }
    }
    if (out.FinsRemoved > 0)
    {
      for (Index f = 0; f < nf; ++f)
      {
        const Index root = sheets.Find(f);
        if (root != largest && open[root] && hangs[root] && size[root] <= options.MaxFinFaces)
        {
          alive[f] = 0;
        }
      }
    }
  }

  // 3. Orient every sheet consistently and, where its volume is defined, outward (positive
  // signed volume), so that the faces around a shared edge can be paired by the solid they
  // bound.
  edges = BuildEdges(tris, alive);
  mate = ManifoldMates(edges, tris.size());
  {
    std::vector<char> flip(static_cast<std::size_t>(nf), 0), seen(static_cast<std::size_t>(nf), 0);
    std::vector<Index> stack, members;
    std::vector<std::pair<std::pair<Index, Index>, int>> border; // edge, +1 / -1 per direction
    for (Index f0 = 0; f0 < nf; ++f0)
    {
      if (!alive[f0] || seen[f0])
      {
        continue;
      }
      members.clear();
      surface::FillOrientation(tris, mate, f0, flip, stack, members,
        [&](Index g) {
          if (seen[g])
          {
            return false;
          }
          seen[g] = 1;
          return true;
        },
        [] {}, [] { throw Error("non-manifold repair: the mesh is not orientable"); });
      // The volume is defined only when the sheet's border (its faces' edges without a mate)
      // cancels out, as along an edge where two walls touch; a sheet bounded by a loop of such
      // edges, or open, keeps the input's orientation of its first face.
      border.clear();
      double volume = 0.0;
      for (const Index f : members)
      {
        const Triangle& t = tris[f];
        const double v = mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]]));
        volume += flip[f] ? -v : v;
        for (int k = 0; k < 3; ++k)
        {
          const Index s = 3 * f + k, a = From(tris, s), b = To(tris, s);
          if (mate[s] < 0)
          {
            border.push_back({ { std::min(a, b), std::max(a, b) }, ((a < b) != (flip[f] != 0)) ? 1 : -1 });
          }
        }
      }
      std::sort(border.begin(), border.end());
      bool cancels = true;
      for (std::size_t i = 0; i < border.size() && cancels;)
      {
        int sum = 0;
        std::size_t j = i;
        for (; j < border.size() && border[j].first == border[i].first; ++j)
        {
          sum += border[j].second;
        }
        cancels = sum == 0;
        i = j;
      }
      if (cancels && volume < 0.0)
      {
        for (const Index f : members)
        {
          flip[f] = static_cast<char>(!flip[f]);
        }
      }
    }
    bool flipped = false;
    for (Index f = 0; f < nf; ++f)
    {
      if (flip[f])
      {
        std::swap(tris[f][1], tris[f][2]);
        flipped = true;
      }
    }
    if (flipped) // slots changed meaning
    {
      edges = BuildEdges(tris, alive);
      mate = ManifoldMates(edges, tris.size());
    }
  }

  // 4. Pair the faces around each remaining non-manifold edge: sorted by angle around it, a
  // face whose counter-clockwise side is inside its solid goes with the next face.
  for (Index e = 0; e < edges.Size(); ++e)
  {
    const Index k = edges.Faces(e);
    if (k <= 2)
    {
      continue;
    }
    const Index s0 = edges.Slot(e, 0);
    const Index a = std::min(From(tris, s0), To(tris, s0)), b = std::max(From(tris, s0), To(tris, s0));
    if (k % 2 == 1)
    {
      throw Error("non-manifold edge " + EdgeName(a, b) + " has " + std::to_string(k) +
        " faces and is not a dangling fin");
    }
    const Vec3 d = (mesh.Points[b] - mesh.Points[a]).normalized();
    struct Around
    {
      double Angle;
      Index Slot;
      bool InsideCCW;
    };
    std::vector<Around> around;
    Vec3 e1 = Vec3::Zero(), e2 = Vec3::Zero();
    for (Index i = 0; i < k; ++i)
    {
      const Index s = edges.Slot(e, i);
      const Triangle& t = tris[s / 3];
      const Index c = t[0] != a && t[0] != b ? t[0] : (t[1] != a && t[1] != b ? t[1] : t[2]);
      Vec3 u = mesh.Points[c] - mesh.Points[a];
      u = (u - u.dot(d) * d).normalized();
      if (i == 0)
      {
        e1 = u;
        e2 = d.cross(e1);
      }
      const double angle = std::atan2(u.dot(e2), u.dot(e1));
      around.push_back({ angle < 0.0 ? angle + 2.0 * Pi : angle, s,
        Normal(mesh, t).dot(d.cross(u)) < 0.0 });
    }
    std::sort(around.begin(), around.end(),
      [](const Around& x, const Around& y) { return x.Angle < y.Angle; });
    std::vector<char> paired(static_cast<std::size_t>(k), 0);
    Index pairs = 0;
    for (Index i = 0; i < k; ++i)
    {
      const Index j = (i + 1) % k;
      if (!around[i].InsideCCW || paired[i] || paired[j] || around[j].InsideCCW ||
        From(tris, around[i].Slot) == From(tris, around[j].Slot))
      {
        continue;
      }
      paired[i] = paired[j] = 1;
      mate[around[i].Slot] = around[j].Slot;
      mate[around[j].Slot] = around[i].Slot;
      ++pairs;
    }
    if (2 * pairs != k)
    {
      throw Error("non-manifold edge " + EdgeName(a, b) + ": its " + std::to_string(k) +
        " faces do not pair into separate walls");
    }
    ++out.EdgesSplit;
  }

  // 5. One copy of each vertex per fan (fans now also joined across the pairs); the copies are
  // moved apart into their own walls.
  TriMesh result;
  result.Points = mesh.Points;
  std::vector<Index> splitVertex; // vertex id of each moved copy
  std::vector<Vec3, Eigen::aligned_allocator<Vec3>> moved;
  {
    const std::vector<Triangle> oriented = tris; // tris gets the copies' ids below
    UnionFind fans = Fans(oriented, mate);
    std::vector<std::vector<Index>> corners(static_cast<std::size_t>(nv));
    for (Index c = 0; c < 3 * nf; ++c)
    {
      if (alive[c / 3])
      {
        corners[oriented[c / 3][c % 3]].push_back(c);
      }
    }
    for (Index v = 0; v < nv; ++v)
    {
      std::vector<Index>& list = corners[v];
      std::sort(list.begin(), list.end(),
        [&](Index x, Index y) { return std::make_pair(fans.Find(x), x) < std::make_pair(fans.Find(y), y); });
      Index groups = 0;
      for (std::size_t i = 0; i < list.size(); ++i)
      {
        groups += (i == 0 || fans.Find(list[i]) != fans.Find(list[i - 1])) ? 1 : 0;
      }
      if (groups < 2)
      {
        continue;
      }
      ++out.VerticesSplit;
      out.VerticesAdded += groups - 1;
      // The group holding v's first corner keeps the id; each group moves toward the mean of
      // its faces' other vertices (original positions).
      Index first = list.empty() ? -1 : *std::min_element(list.begin(), list.end());
      for (std::size_t i = 0; i < list.size();)
      {
        std::size_t j = i;
        bool keeps = false;
        Vec3 sum = Vec3::Zero();
        Index n = 0;
        while (j < list.size() && fans.Find(list[j]) == fans.Find(list[i]))
        {
          keeps = keeps || list[j] == first;
          for (const Index w : oriented[list[j] / 3])
          {
            if (w != v)
            {
              sum += mesh.Points[w];
              ++n;
            }
          }
          ++j;
        }
        Index id = v;
        if (!keeps)
        {
          id = static_cast<Index>(result.Points.size());
          result.Points.push_back(mesh.Points[v]);
        }
        for (std::size_t q = i; q < j; ++q)
        {
          tris[list[q] / 3][list[q] % 3] = id;
        }
        const double t = std::clamp(options.Separation, 0.0, 0.9);
        splitVertex.push_back(id);
        moved.push_back(mesh.Points[v] + t * (sum / static_cast<double>(n) - mesh.Points[v]));
        i = j;
      }
    }
  }
  for (std::size_t i = 0; i < splitVertex.size(); ++i)
  {
    result.Points[splitVertex[i]] = moved[i];
  }

  // 6. Drop the points only removed fins used (order kept).
  std::vector<char> used(result.Points.size(), 0);
  for (Index f = 0; f < nf; ++f)
  {
    if (alive[f])
    {
      for (const Index v : tris[f])
      {
        used[v] = 1;
      }
    }
  }
  std::vector<Index> newId(result.Points.size(), -1);
  Index next = 0;
  for (std::size_t v = 0; v < result.Points.size(); ++v)
  {
    if (used[v])
    {
      result.Points[next] = result.Points[v];
      newId[v] = next++;
    }
    else
    {
      ++out.PointsRemoved;
    }
  }
  result.Points.resize(static_cast<std::size_t>(next));
  for (Index f = 0; f < nf; ++f)
  {
    if (alive[f])
    {
      result.Triangles.push_back({ newId[tris[f][0]], newId[tris[f][1]], newId[tris[f][2]] });
    }
  }

  // 7. The result must be edge- and vertex-manifold as validation sees it (with its merging
  // of duplicate points).
  const MeshReport check = ValidateMesh(result).Report;
  if (check.NonManifoldEdges > 0 || check.NonManifoldVertices > 0)
  {
    throw Error("non-manifold repair left " + std::to_string(check.NonManifoldEdges) +
      " non-manifold edges and " + std::to_string(check.NonManifoldVertices) +
      " non-manifold vertices (of " + std::to_string(out.NonManifoldEdges) + " and " +
      std::to_string(out.NonManifoldVertices) + ")");
  }
  out.Mesh = std::move(result);
  out.Changed = true;
  return out;
}

std::string FormatNonManifoldRepair(const NonManifoldRepair& r)
{
  auto plural = [](Index n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  return plural(r.NonManifoldEdges, "non-manifold edge", "non-manifold edges") + ", " +
    plural(r.NonManifoldVertices, "non-manifold vertex", "non-manifold vertices") + ": " +
    plural(r.FinTrianglesRemoved, "fin triangle", "fin triangles") + " removed, " +
    plural(r.EdgesSplit, "edge", "edges") + " and " +
    plural(r.VerticesSplit, "vertex", "vertices") + " split";
}
}
