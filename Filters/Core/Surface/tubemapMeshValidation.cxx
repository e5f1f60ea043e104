// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMeshValidation.h"

#include "tubemapSurfaceOrientationFill.h"
#include "tubemapSurfaceUnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>

namespace tubemap
{
namespace
{
using surface::MinUnionFind; // tubemapSurfaceUnionFind.h

double TwiceArea(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return (b - a).cross(c - a).norm();
}
}

MeshValidation ValidateMesh(
  const TriMesh& mesh, const MeshValidationOptions& options, const ProgressCallback& progress)
{
  MeshValidation out;
  MeshReport& rep = out.Report;
  const Index np = static_cast<Index>(mesh.Points.size());
  const Index nt = static_cast<Index>(mesh.Triangles.size());
  rep.InputPoints = np;
  rep.InputTriangles = nt;
  ReportProgress(progress, 0.0);

  // 1. Non-finite points, bounding box of the finite ones.
  std::vector<char> finite(static_cast<std::size_t>(np), 1);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (Index i = 0; i < np; ++i)
  {
    const Vec3& p = mesh.Points[i];
    if (!p.allFinite())
    {
      finite[i] = 0;
      ++rep.NonFinitePoints;
      continue;
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  rep.BoundingBoxDiagonal = (np > rep.NonFinitePoints) ? (hi - lo).norm() : 0.0;

  // 2. Merge duplicate points: sweep along x within the tolerance.
  MinUnionFind points(np);
  if (options.MergeDuplicatePoints && np > 1)
  {
    const double tol = std::max(0.0, options.MergeTolerance) * rep.BoundingBoxDiagonal;
    rep.MergeDistance = tol;
    const double tol2 = tol * tol;
    std::vector<Index> order;
    order.reserve(static_cast<std::size_t>(np));
    for (Index i = 0; i < np; ++i)
    {
      if (finite[i])
      {
        order.push_back(i);
      }
    }
    // Lexicographic order; runs of equal x (and equal x, y) are skipped as a whole once their y
    // (z) is beyond the tolerance, so lattice-like meshes stay near-linear.
    auto key = [&](Index a) { return std::make_tuple(mesh.Points[a].x(), mesh.Points[a].y(), mesh.Points[a].z(), a); };
    std::sort(order.begin(), order.end(), [&](Index a, Index b) { return key(a) < key(b); });
    const std::size_t m = order.size();
    std::vector<std::size_t> endX(m), endXY(m);
    for (std::size_t k = m; k-- > 0;)
    {
      const Vec3& p = mesh.Points[order[k]];
      const bool sameX = k + 1 < m && mesh.Points[order[k + 1]].x() == p.x();
      const bool sameXY = sameX && mesh.Points[order[k + 1]].y() == p.y();
      endX[k] = sameX ? endX[k + 1] : k + 1;
      endXY[k] = sameXY ? endXY[k + 1] : k + 1;
    }
    for (std::size_t i = 0; i < m; ++i)
    {
      const Vec3& p = mesh.Points[order[i]];
      std::size_t j = i + 1;
      while (j < m)
      {
        const Vec3& q = mesh.Points[order[j]];
        if (q.x() - p.x() > tol)
        {
          break;
        }
        if (q.x() == p.x())
        {
          if (q.y() - p.y() > tol)
          {
            j = endX[j];
            continue;
          }
          if (q.y() == p.y() && q.z() - p.z() > tol)
          {
            j = endXY[j];
            continue;
          }
        }
        if ((q - p).squaredNorm() <= tol2)
        {
          points.Union(order[i], order[j]);
        }
        ++j;
      }
    }
    for (Index i = 0; i < np; ++i)
    {
      if (finite[i] && points.Find(i) != i)
      {
        ++rep.MergedPoints;
      }
    }
  }
  ReportProgress(progress, 0.15);

  // 3. Remap triangles, drop invalid and degenerate ones.
  std::vector<Triangle> tris;
  tris.reserve(static_cast<std::size_t>(nt));
  for (Index f = 0; f < nt; ++f)
  {
    Triangle t = mesh.Triangles[f];
    bool valid = true;
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= np)
      {
        valid = false;
      }
    }
    if (!valid)
    {
      ++rep.InvalidIndexTriangles;
      continue;
    }
    if (!finite[t[0]] || !finite[t[1]] || !finite[t[2]])
    {
      ++rep.NonFiniteTriangles;
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      t[k] = points.Find(t[k]);
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      if (options.DropDegenerateTriangles)
      {
        ++rep.RepeatedIndexTriangles;
        continue;
      }
    }
    else if (options.DropDegenerateTriangles)
    {
      const Vec3 &a = mesh.Points[t[0]], &b = mesh.Points[t[1]], &c = mesh.Points[t[2]];
      const double longest =
        std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
      if (TwiceArea(a, b, c) <= options.ZeroAreaTolerance * longest)
      {
        ++rep.ZeroAreaTriangles;
        continue;
      }
    }
    tris.push_back(t);
  }

  // 4. Exact duplicate triangles (same vertex set).
  if (options.DropDuplicateTriangles && !tris.empty())
  {
    std::vector<std::pair<std::array<Index, 3>, Index>> keys(tris.size());
    for (std::size_t f = 0; f < tris.size(); ++f)
    {
      std::array<Index, 3> k = { tris[f][0], tris[f][1], tris[f][2] };
      std::sort(k.begin(), k.end());
      keys[f] = { k, static_cast<Index>(f) };
    }
    std::sort(keys.begin(), keys.end());
    std::vector<char> drop(tris.size(), 0);
    for (std::size_t i = 1; i < keys.size(); ++i)
    {
      if (keys[i].first == keys[i - 1].first)
      {
        drop[keys[i].second] = 1; // keys sort by face index within a group: the first survives
        ++rep.DuplicateTriangles;
      }
    }
    if (rep.DuplicateTriangles > 0)
    {
      std::size_t w = 0;
      for (std::size_t f = 0; f < tris.size(); ++f)
      {
        if (!drop[f])
        {
          tris[w++] = tris[f];
        }
      }
      tris.resize(w);
    }
  }
  ReportProgress(progress, 0.3);

  // 5. Compact the points (input order kept).
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  for (const Triangle& t : tris)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  std::vector<Index> newIndex(static_cast<std::size_t>(np), -1);
  Index next = 0;
  for (Index i = 0; i < np; ++i)
  {
    if (!finite[i] || points.Find(i) != i)
    {
      continue;
    }
    if (used[i] || !options.RemoveUnreferencedPoints)
    {
      newIndex[i] = next++;
    }
    else
    {
      ++rep.UnreferencedPoints;
    }
  }
  out.PointMap.assign(static_cast<std::size_t>(np), -1);
  out.Mesh.Points.resize(static_cast<std::size_t>(next));
  for (Index i = 0; i < np; ++i)
  {
    if (finite[i])
    {
      out.PointMap[i] = newIndex[points.Find(i)];
    }
    if (newIndex[i] >= 0)
    {
      out.Mesh.Points[newIndex[i]] = mesh.Points[i];
    }
  }
  for (Triangle& t : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      t[k] = newIndex[t[k]];
    }
  }
  const Index nv = next;
  const Index nf = static_cast<Index>(tris.size());
  rep.Points = nv;
  rep.Triangles = nf;

  // 6. Edges: bucket the 3 nf face slots by their lower vertex, sort each bucket by the upper.
  // Slot s = 3 f + k is the edge tris[f][k] -> tris[f][(k + 1) % 3].
  auto slotFrom = [&](Index s) { return tris[s / 3][s % 3]; };
  auto slotTo = [&](Index s) { return tris[s / 3][(s % 3 + 1) % 3]; };
  std::vector<Index> start(static_cast<std::size_t>(nv) + 1, 0);
  for (Index s = 0; s < 3 * nf; ++s)
  {
    ++start[std::min(slotFrom(s), slotTo(s)) + 1];
  }
  for (Index v = 0; v < nv; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<Index> bucket(static_cast<std::size_t>(3 * nf));
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index s = 0; s < 3 * nf; ++s)
    {
      bucket[fill[std::min(slotFrom(s), slotTo(s))]++] = s;
    }
  }
  std::vector<Index> mate(static_cast<std::size_t>(3 * nf), -1);
  std::vector<char> slotBoundary(static_cast<std::size_t>(3 * nf), 0);
  std::vector<char> slotNonManifold(static_cast<std::size_t>(3 * nf), 0);
  MinUnionFind boundaryVerts(nv);
  std::vector<char> onBoundary(static_cast<std::size_t>(nv), 0);
  auto upper = [&](Index s) { return std::max(slotFrom(s), slotTo(s)); };
  for (Index v = 0; v < nv; ++v)
  {
    auto b = bucket.begin() + start[v], e = bucket.begin() + start[v + 1];
    std::sort(b, e, [&](Index x, Index y) {
      const Index ux = upper(x), uy = upper(y);
      return ux < uy || (ux == uy && x < y);
    });
    for (auto g = b; g != e;)
    {
      auto g1 = g;
      while (g1 != e && upper(*g1) == upper(*g))
      {
        ++g1;
      }
      const Index count = static_cast<Index>(g1 - g);
      ++rep.Edges;
      if (count == 1)
      {
        ++rep.BoundaryEdges;
        slotBoundary[*g] = 1;
        boundaryVerts.Union(v, upper(*g));
        onBoundary[v] = onBoundary[upper(*g)] = 1;
      }
      else if (count == 2)
      {
        mate[g[0]] = g[1];
        mate[g[1]] = g[0];
        if (slotFrom(g[0]) == slotFrom(g[1]))
        {
          ++rep.InconsistentEdges;
        }
      }
      else
      {
        ++rep.NonManifoldEdges;
        for (auto x = g; x != g1; ++x)
        {
          slotNonManifold[*x] = 1;
        }
      }
      g = g1;
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    if (onBoundary[v] && boundaryVerts.Find(v) == v)
    {
      ++rep.BoundaryLoops;
    }
  }
  ReportProgress(progress, 0.55);

  // 7. Fans: corners (3 f + k, at vertex tris[f][k]) joined across manifold edges.
  {
    MinUnionFind corners(3 * nf);
    auto cornerAt = [&](Index s, Index vertex) {
      const Index f = s / 3, k = s % 3;
      return tris[f][k] == vertex ? s : 3 * f + (k + 1) % 3;
    };
    for (Index s = 0; s < 3 * nf; ++s)
    {
      const Index m = mate[s];
      if (m > s)
      {
        const Index a = slotFrom(s), b = slotTo(s);
        corners.Union(cornerAt(s, a), cornerAt(m, a));
        corners.Union(cornerAt(s, b), cornerAt(m, b));
      }
    }
    std::vector<Index> firstFan(static_cast<std::size_t>(nv), -1);
    std::vector<char> bad(static_cast<std::size_t>(nv), 0);
    for (Index c = 0; c < 3 * nf; ++c)
    {
      const Index v = tris[c / 3][c % 3];
      const Index r = corners.Find(c);
      if (firstFan[v] < 0)
      {
        firstFan[v] = r;
      }
      else if (firstFan[v] != r && !bad[v])
      {
        bad[v] = 1;
        ++rep.NonManifoldVertices;
      }
    }
  }

  // 8. Orientation: flood fill faces through manifold edges.
  std::vector<char> flip(static_cast<std::size_t>(nf), 0);
  std::vector<Index> faceComponent(static_cast<std::size_t>(nf), -1);
  {
    std::vector<Index> stack;
    Index comp = 0;
    for (Index f0 = 0; f0 < nf; ++f0)
    {
      if (faceComponent[f0] >= 0)
      {
        continue;
      }
      std::vector<Index> members;
      bool closed = true;
      bool orientable = true;
      surface::FillOrientation(tris, mate, f0, flip, stack, members,
        [&](Index g) {
          if (faceComponent[g] >= 0)
          {
            return false;
          }
          faceComponent[g] = comp;
          return true;
        },
        [&] { closed = false; }, [&] { orientable = false; });
      if (!orientable)
      {
        rep.Orientable = false;
      }
      if (!orientable || !options.Reorient)
      {
        for (Index f : members)
        {
          flip[f] = 0;
        }
      }
      else if (closed)
      {
        double vol = 0.0;
        for (Index f : members)
        {
          const Vec3& a = out.Mesh.Points[tris[f][0]];
          Vec3 b = out.Mesh.Points[tris[f][1]], c = out.Mesh.Points[tris[f][2]];
          if (flip[f])
          {
            std::swap(b, c);
          }
          vol += a.dot(b.cross(c));
        }
        if (vol < 0.0)
        {
          for (Index f : members)
          {
            flip[f] = static_cast<char>(!flip[f]);
          }
        }
      }
      ++comp;
    }
  }
  for (Index f = 0; f < nf; ++f)
  {
    if (flip[f])
    {
      std::swap(tris[f][1], tris[f][2]);
      ++rep.FlippedTriangles;
    }
  }
  ReportProgress(progress, 0.8);

  // 9. Components (through shared vertices), Euler characteristic, genus, volume.
  {
    MinUnionFind verts(nv);
    for (const Triangle& t : tris)
    {
      verts.Union(t[0], t[1]);
      verts.Union(t[1], t[2]);
    }
    std::vector<char> ref(static_cast<std::size_t>(nv), 0);
    Index referenced = 0;
    for (const Triangle& t : tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (!ref[t[k]])
        {
          ref[t[k]] = 1;
          ++referenced;
        }
      }
    }
    for (Index v = 0; v < nv; ++v)
    {
      if (ref[v] && verts.Find(v) == v)
      {
        ++rep.Components;
      }
    }
    rep.EulerCharacteristic = referenced - rep.Edges + nf;
    if (rep.NonManifoldEdges == 0 && rep.NonManifoldVertices == 0 && rep.Orientable && nf > 0)
    {
      const Index twice = 2 * rep.Components - rep.EulerCharacteristic - rep.BoundaryLoops;
      rep.Genus = twice >= 0 && twice % 2 == 0 ? twice / 2 : -1;
    }
    double vol = 0.0;
    for (const Triangle& t : tris)
    {
      vol += out.Mesh.Points[t[0]].dot(out.Mesh.Points[t[1]].cross(out.Mesh.Points[t[2]]));
    }
    rep.SignedVolume = vol / 6.0;
  }
  out.Mesh.Triangles = std::move(tris);
  ReportProgress(progress, 1.0);
  return out;
}

std::string DescribeMeshProblems(const MeshReport& r, bool requireGenusZero)
{
  auto plural = [](Index n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  if (r.InputPoints == 0 || r.InputTriangles == 0)
  {
    return "mesh is empty (" + plural(r.InputPoints, "point", "points") + ", " +
      plural(r.InputTriangles, "triangle", "triangles") + ")";
  }
  if (r.NonFinitePoints > 0)
  {
    return "mesh has NaN coordinates (" + plural(r.NonFinitePoints, "point", "points") + ")";
  }
  if (r.InvalidIndexTriangles > 0)
  {
    return "mesh has " + plural(r.InvalidIndexTriangles, "triangle", "triangles") +
      " with an invalid point index";
  }
  if (r.Triangles == 0)
  {
    return "mesh is empty after dropping " +
      plural(r.InputTriangles, "degenerate triangle", "degenerate triangles");
  }
  if (r.NonManifoldEdges > 0)
  {
    return "non-manifold edges: " + std::to_string(r.NonManifoldEdges);
  }
  if (r.NonManifoldVertices > 0)
  {
    return "non-manifold vertices: " + std::to_string(r.NonManifoldVertices);
  }
  if (r.BoundaryLoops > 0)
  {
    return "open boundary with " + plural(r.BoundaryLoops, "loop", "loops") + " (" +
      plural(r.BoundaryEdges, "boundary edge", "boundary edges") + ")";
  }
  if (r.Components != 1)
  {
    return std::to_string(r.Components) + " components";
  }
  if (!r.Orientable)
  {
    return "mesh is not orientable";
  }
  if (r.Genus < 0)
  {
    return "mesh topology is invalid (Euler characteristic " +
      std::to_string(r.EulerCharacteristic) + ")";
  }
  if (requireGenusZero && r.Genus != 0)
  {
    return "genus " + std::to_string(r.Genus) + " (repair it first)";
  }
  return "";
}

void RequireUsableMesh(const MeshReport& report, bool requireGenusZero)
{
  const std::string problem = DescribeMeshProblems(report, requireGenusZero);
  if (!problem.empty())
  {
    throw Error(problem);
  }
}

std::string FormatMeshReport(const MeshReport& r)
{
  std::ostringstream s;
  s << r.Points << " points, " << r.Triangles << " triangles, " << r.Edges << " edges; "
    << "merged " << r.MergedPoints << ", dropped " << r.RepeatedIndexTriangles
    << " repeated-index + " << r.ZeroAreaTriangles << " zero-area + " << r.DuplicateTriangles
    << " duplicate + " << r.InvalidIndexTriangles << " invalid + " << r.NonFiniteTriangles
    << " non-finite triangles, removed " << r.UnreferencedPoints << " unreferenced points; "
    << r.NonFinitePoints << " NaN points; boundary " << r.BoundaryEdges << " edges in "
    << r.BoundaryLoops << " loops; non-manifold " << r.NonManifoldEdges << " edges, "
    << r.NonManifoldVertices << " vertices; " << r.InconsistentEdges
    << " inconsistent edges, " << r.FlippedTriangles << " flipped, "
    << (r.Orientable ? "orientable" : "non-orientable") << "; " << r.Components
    << " components, chi " << r.EulerCharacteristic << ", genus " << r.Genus << ", volume "
    << r.SignedVolume;
  return s.str();
}
}
