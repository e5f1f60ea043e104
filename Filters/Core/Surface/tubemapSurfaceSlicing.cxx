// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSurfaceSlicing.h"

#include "tubemapSurfaceHalfEdges.h"
#include "tubemapPointGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <sstream>
#include <string>

namespace tubemap
{
namespace
{
using surface::HalfEdges;

// Edge weights of the shortest-path search: every Euclidean edge length rounded to an integer
// multiple of a quantum (a power of two near 2^-30 of the mean edge length). Path lengths are
// then exact integer sums, so paths made of the same edge lengths in another order (a regular
// mesh has many: its rings) tie exactly instead of by round-off, and ShortestPaths breaks ties
// by vertex ids. The cut then depends on the mesh's connectivity and geometry only, not on its
// position, orientation or unit: a rotated or rescaled copy gets the same cut (unless two paths
// differ by about the quantum, 1e-9 of an edge).
struct EdgeWeights
{
  double InverseQuantum = 1.0;

  EdgeWeights(const TriMesh& mesh)
  {
    double sum = 0.0;
    std::size_t count = 0;
    for (const Triangle& t : mesh.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        sum += (mesh.Points[t[(k + 1) % 3]] - mesh.Points[t[k]]).norm();
        ++count;
      }
    }
    const double mean = count > 0 ? sum / static_cast<double>(count) : 1.0;
    if (!(mean > 0.0) || !std::isfinite(mean))
    {
      return;
    }
    int e = 0;
    std::frexp(mean, &e); // mean in [2^(e-1), 2^e)
    e -= 30;
    // Keep every path length (at most the sum of all edges) far below 2^62 quanta.
    while (std::ldexp(sum, -e) > 4e18)
    {
      ++e;
    }
    this->InverseQuantum = std::ldexp(1.0, -e);
  }

  std::int64_t operator()(const Vec3& a, const Vec3& b) const
  {
    // At least 1, so that a predecessor on a shortest path is always settled first.
    return std::max<std::int64_t>(1, std::llround((b - a).norm() * this->InverseQuantum));
  }
};

// Dijkstra over mesh edges from `source` with the integer weights above; stops at `target`
// when it is >= 0, otherwise runs to completion. Returns the distances (in quanta; -1 for an
// unreached vertex); parent receives the predecessor of every settled vertex: among the
// predecessors on shortest paths the one with the smallest id, which does not depend on the
// order in which the heap settles equal distances.
std::vector<std::int64_t> ShortestPaths(const TriMesh& mesh, const HalfEdges& he, Index source,
  Index target, std::vector<Index>& parent)
{
  const std::size_t nv = mesh.Points.size();
  const EdgeWeights weight(mesh);
  constexpr std::int64_t unreached = std::numeric_limits<std::int64_t>::max();
  std::vector<std::int64_t> dist(nv, unreached);
  std::vector<char> settled(nv, 0);
  parent.assign(nv, -1);
  using Item = std::pair<std::int64_t, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  dist[source] = 0;
  heap.push({ 0, source });
  while (!heap.empty())
  {
    const auto [d, u] = heap.top();
    heap.pop();
    if (settled[u])
    {
      continue;
    }
    settled[u] = 1;
    if (u == target)
    {
      break;
    }
    const Vec3& pu = mesh.Points[u];
    for (const Index* o = he.OutBegin(u); o != he.OutEnd(u); ++o)
    {
      const Index v = he.Target(*o);
      if (settled[v])
      {
        continue;
      }
      const std::int64_t nd = d + weight(pu, mesh.Points[v]);
      if (nd < dist[v])
      {
        dist[v] = nd;
        parent[v] = u;
        heap.push({ nd, v });
      }
      else if (nd == dist[v] && u < parent[v])
      {
        parent[v] = u;
      }
    }
  }
  for (std::int64_t& d : dist)
  {
    if (d == unreached)
    {
      d = -1;
    }
  }
  return dist;
}

// Outgoing half-edges of v counter-clockwise, starting with `first`.
std::vector<Index> Fan(const HalfEdges& he, Index first)
{
  std::vector<Index> fan;
  Index h = first;
  do
  {
    fan.push_back(h);
    h = he.RotateCCW(h);
  } while (h != first && h >= 0 && static_cast<Index>(fan.size()) <= he.Valence(he.Origin(first)));
  return fan;
}
}

SlicedSurface SliceSurface(const TriMesh& closedMesh, const Polyline3& centerline,
  const SlicingOptions& options, const ProgressCallback& progress)
{
  ReportProgress(progress, 0.0);
  const HalfEdges he(closedMesh);
  const Index genus = surface::CheckClosedSurface(closedMesh, he, "mesh");
  if (genus != 0)
  {
    throw Error("mesh has genus " + std::to_string(genus) +
      " (repair it first): slicing needs a genus-0 surface");
  }
  const Index nv = static_cast<Index>(closedMesh.Points.size());
  const Index nf = static_cast<Index>(closedMesh.Triangles.size());
  {
    double vol = 0.0;
    for (const Triangle& t : closedMesh.Triangles)
    {
      vol += closedMesh.Points[t[0]].dot(
        closedMesh.Points[t[1]].cross(closedMesh.Points[t[2]]));
    }
    if (!(vol > 0.0))
    {
      throw Error("mesh is oriented inward (signed volume " + std::to_string(vol / 6.0) +
        "): reorient it outward (ValidateMesh does)");
    }
  }
  if (centerline.size() < 2)
  {
    throw Error("centerline has " + std::to_string(centerline.size()) +
      " points; at least 2 are needed");
  }
  for (std::size_t i = 0; i < centerline.size(); ++i)
  {
    if (!centerline[i].allFinite())
    {
      throw Error("centerline point " + std::to_string(i) + " is not finite");
    }
  }

  // 1. End vertices, and the check that the centerline is near the surface at all.
  const PointGrid grid(closedMesh.Points);
  Vec3 lo = closedMesh.Points[0], hi = closedMesh.Points[0];
  for (const Vec3& p : closedMesh.Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diag = (hi - lo).norm();
  const double limit = options.MaxCenterlineDistance * diag;
  for (std::size_t i = 0; i < centerline.size(); ++i)
  {
    double d = 0.0;
    grid.Nearest(centerline[i], &d);
    if (d > limit)
    {
      std::ostringstream s;
      s << "centerline point " << i << " is " << d << " from the surface, more than "
        << options.MaxCenterlineDistance << " of the mesh size (" << diag
        << "): is the centerline in the mesh's frame and unit?";
      throw Error(s.str());
    }
  }
  // Ties (a ring of vertices around the end point) go to the smallest vertex id.
  const Index source = grid.NearestStable(centerline.front());
  Index target = grid.NearestStable(centerline.back());
  ReportProgress(progress, 0.2);

  // 2. Shortest path.
  std::vector<Index> parent;
  if (options.Target == SlicingOptions::TargetRule::FarthestFromSource)
  {
    const std::vector<std::int64_t> dist = ShortestPaths(closedMesh, he, source, -1, parent);
    target = static_cast<Index>(std::max_element(dist.begin(), dist.end()) - dist.begin());
  }
  else
  {
    if (source == target)
    {
      throw Error("both centerline ends are nearest to mesh vertex " + std::to_string(source) +
        ": the centerline is too short for this surface");
    }
    ShortestPaths(closedMesh, he, source, target, parent);
  }
  if (source == target)
  {
    throw Error("the cut path would start and end at vertex " + std::to_string(source));
  }
  std::vector<Index> path;
  for (Index v = target; v >= 0; v = parent[v])
  {
    path.push_back(v);
  }
  std::reverse(path.begin(), path.end());
  if (path.front() != source)
  {
    throw Error("no surface path from vertex " + std::to_string(source) + " to vertex " +
      std::to_string(target));
  }
  const Index n = static_cast<Index>(path.size());
  if (n < 3)
  {
    throw Error("cut path has " + std::to_string(n) +
      " vertices; at least 3 are needed (the centerline ends are too close on the surface)");
  }
  ReportProgress(progress, 0.5);

  // 3. Holes: the face of each end's fan in the middle between the two faces at the path edge.
  std::vector<char> onPath(static_cast<std::size_t>(nv), 0);
  for (Index v : path)
  {
    onPath[v] = 1;
  }
  auto chooseHole = [&](const std::vector<Index>& fan, Index self,
                      const std::array<Index, 3>* avoid) -> Index {
    const Index m = static_cast<Index>(fan.size());
    std::vector<Index> order;
    for (Index j = 1; j + 1 < m; ++j)
    {
      order.push_back(j);
    }
    std::stable_sort(order.begin(), order.end(),
      [&](Index a, Index b) { return std::abs(2 * a - m) < std::abs(2 * b - m); });
    for (Index j : order)
    {
      const Triangle& t = closedMesh.Triangles[HalfEdges::Face(fan[j])];
      bool ok = true;
      for (Index v : t)
      {
        if (v != self && onPath[v])
        {
          ok = false;
        }
        if (avoid)
        {
          for (Index w : *avoid)
          {
            if (v == w)
            {
              ok = false;
            }
          }
        }
      }
      if (ok)
      {
        return j;
      }
    }
    return -1;
  };
  const std::vector<Index> fanS = Fan(he, he.Find(source, path[1]));
  const std::vector<Index> fanT = Fan(he, he.Find(target, path[n - 2]));
  const Index js = chooseHole(fanS, source, nullptr);
  if (js < 0)
  {
    throw Error("no face at the cut path's start vertex " + std::to_string(source) +
      " can be removed without touching the path");
  }
  const Index faceS = HalfEdges::Face(fanS[js]);
  const std::array<Index, 3> holeS = closedMesh.Triangles[faceS];
  const Index jt = chooseHole(fanT, target, &holeS);
  if (jt < 0)
  {
    throw Error("no face at the cut path's end vertex " + std::to_string(target) +
      " can be removed without touching the path or the other hole");
  }
  const Index faceT = HalfEdges::Face(fanT[jt]);

  // 4. Cut: right-side faces of every path vertex use its duplicate.
  std::vector<Triangle> tris = closedMesh.Triangles;
  auto substitute = [&](Index f, Index from, Index to) {
    for (Index& v : tris[f])
    {
      if (v == from)
      {
        v = to;
      }
    }
  };
  for (Index j = js + 1; j < static_cast<Index>(fanS.size()); ++j)
  {
    substitute(HalfEdges::Face(fanS[j]), source, nv);
  }
  for (Index j = 0; j < jt; ++j)
  {
    substitute(HalfEdges::Face(fanT[j]), target, nv + n - 1);
  }
  for (Index i = 1; i + 1 < n; ++i)
  {
    const Index p = path[i];
    const Index stop = he.Find(p, path[i + 1]);
    Index h = he.Find(p, path[i - 1]);
    Index guard = 0;
    while (h != stop)
    {
      if (h < 0 || ++guard > he.Valence(p))
      {
        throw Error("internal: fan walk failed at cut path vertex " + std::to_string(p));
      }
      substitute(HalfEdges::Face(h), p, nv + i);
      h = he.RotateCCW(h);
    }
  }
  SlicedSurface out;
  out.ClosedMeshPoints = nv;
  out.CutPath = path;
  out.RemovedFaces = { faceS, faceT };
  out.Mesh.Points = closedMesh.Points;
  out.Mesh.Points.reserve(static_cast<std::size_t>(nv + n));
  for (Index i = 0; i < n; ++i)
  {
    out.Mesh.Points.push_back(closedMesh.Points[path[i]]);
    out.CutPathDuplicate.push_back(nv + i);
  }
  for (Index i = 0; i + 1 < n; ++i)
  {
    out.CutLength += (closedMesh.Points[path[i + 1]] - closedMesh.Points[path[i]]).norm();
  }
  out.Mesh.Triangles.reserve(static_cast<std::size_t>(nf - 2));
  for (Index f = 0; f < nf; ++f)
  {
    if (f != faceS && f != faceT)
    {
      out.Mesh.Triangles.push_back(tris[f]);
    }
  }
  const Index total = nv + n;
  out.OriginalVertexId.resize(static_cast<std::size_t>(total));
  out.SideLabel.assign(static_cast<std::size_t>(total), 0);
  out.CornerId.assign(static_cast<std::size_t>(total), -1);
  for (Index v = 0; v < nv; ++v)
  {
    out.OriginalVertexId[v] = v;
  }
  for (Index i = 0; i < n; ++i)
  {
    out.OriginalVertexId[nv + i] = path[i];
    out.SideLabel[nv + i] = 1;
  }
  out.Corners = { source, target, nv + n - 1, nv };
  for (int c = 0; c < 4; ++c)
  {
    out.CornerId[out.Corners[c]] = c;
  }
  ReportProgress(progress, 0.8);

  // Check the result: consistent connectivity, one boundary loop of the expected shape, chi 1.
  const HalfEdges disk(out.Mesh);
  const Index nb = disk.NumberOfBoundaryHalfEdges();
  out.EulerCharacteristic = total - (disk.NumberOfHalfEdges() + nb) / 2 +
    static_cast<Index>(out.Mesh.Triangles.size());
  auto outgoingBoundary = [&](Index v) {
    for (const Index* o = disk.OutBegin(v); o != disk.OutEnd(v); ++o)
    {
      if (disk.Twin(*o) < 0)
      {
        return *o;
      }
    }
    return Index(-1);
  };
  Index v = source;
  do
  {
    out.BoundaryLoop.push_back(v);
    const Index h = outgoingBoundary(v);
    if (h < 0 || static_cast<Index>(out.BoundaryLoop.size()) > nb)
    {
      throw Error("internal: the sliced boundary is not a simple loop");
    }
    v = disk.Target(h);
  } while (v != source);
  out.BoundaryLoops = static_cast<Index>(out.BoundaryLoop.size()) == nb ? 1 : 2;
  const std::vector<Index>& loop = out.BoundaryLoop;
  const bool shaped = static_cast<Index>(loop.size()) == 2 * n + 4 && loop[n - 1] == target &&
    loop[n + 2] == nv + n - 1 && loop[2 * n + 1] == nv;
  if (out.BoundaryLoops != 1 || out.EulerCharacteristic != 1 || !shaped)
  {
    throw Error("internal: slicing produced " + std::to_string(out.BoundaryLoops) +
      " boundary loops and Euler characteristic " + std::to_string(out.EulerCharacteristic) +
      " instead of one loop of " + std::to_string(2 * n + 4) + " vertices and 1");
  }
  ReportProgress(progress, 1.0);
  return out;
}
}
