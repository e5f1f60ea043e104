// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTopologyRepair.h"

#include "tubemapSurfaceHalfEdges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <queue>
#include <string>

namespace tubemap
{
namespace
{
using surface::HalfEdges;
using Mask = std::uint64_t;

// Edges of a closed mesh: one id per half-edge pair.
struct EdgeTable
{
  std::vector<Index> Of;      // per half-edge
  std::vector<Index> Half;    // per edge: one of its half-edges
  std::vector<double> Length; // per edge
};

// Edge lengths are rounded to integer multiples of a power of two near 2^-30 of the mean edge
// length, so every sum of them (distances, cycle lengths) is exact and independent of the order
// of addition: the same cycle found from two roots has the same length, equal-length
// alternatives tie exactly and the search order (by vertex id) decides, not round-off. A rotated
// or rescaled copy of the mesh then gets the same cycle and the same cap (issue 9: the real
// colon's handle was capped differently, and its map moved by 0.025 of the extent).
EdgeTable BuildEdges(const TriMesh& mesh, const HalfEdges& he)
{
  EdgeTable t;
  const Index nh = he.NumberOfHalfEdges();
  t.Of.assign(static_cast<std::size_t>(nh), -1);
  double sum = 0.0;
  for (Index h = 0; h < nh; ++h)
  {
    const Index tw = he.Twin(h);
    if (h < tw)
    {
      const Index e = static_cast<Index>(t.Half.size());
      t.Of[h] = t.Of[tw] = e;
      t.Half.push_back(h);
      t.Length.push_back((mesh.Points[he.Target(h)] - mesh.Points[he.Origin(h)]).norm());
      sum += t.Length.back();
    }
  }
  const double mean = t.Length.empty() ? 0.0 : sum / static_cast<double>(t.Length.size());
  if (mean > 0.0 && std::isfinite(mean))
  {
    int ex = 0;
    std::frexp(mean, &ex);
    // Sums stay exact below 2^53 quanta: about 8 million mean edges, far more than any cycle.
    const double quantum = std::ldexp(1.0, ex - 30);
    for (double& l : t.Length)
    {
      l = quantum * std::max(1.0, std::round(l / quantum));
    }
  }
  return t;
}

// Step 1 of the header: one bit per cocycle on every edge, and the roots to search from.
struct Cocycles
{
  std::vector<Mask> Bits; // per edge
  std::vector<Index> Roots;
  Index Leftover = 0; // 2 g
};

Cocycles BuildCocycles(const TriMesh& mesh, const HalfEdges& he, const EdgeTable& edges)
{
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index ne = static_cast<Index>(edges.Half.size());
  // Dual breadth-first tree from face 0.
  std::vector<Index> parentEdge(static_cast<std::size_t>(nf), -2);
  std::vector<char> inDualTree(static_cast<std::size_t>(ne), 0);
  std::vector<Index> queue;
  queue.reserve(static_cast<std::size_t>(nf));
  parentEdge[0] = -1;
  queue.push_back(0);
  for (std::size_t q = 0; q < queue.size(); ++q)
  {
    const Index f = queue[q];
    for (int k = 0; k < 3; ++k)
    {
      const Index h = 3 * f + k;
      const Index g = HalfEdges::Face(he.Twin(h));
      if (parentEdge[g] == -2)
      {
        parentEdge[g] = edges.Of[h];
        inDualTree[edges.Of[h]] = 1;
        queue.push_back(g);
      }
    }
  }
  // Primal spanning tree of the remaining edges (union-find).
  std::vector<Index> uf(static_cast<std::size_t>(nv));
  std::iota(uf.begin(), uf.end(), Index(0));
  auto find = [&](Index x) {
    while (uf[x] != x)
    {
      uf[x] = uf[uf[x]];
      x = uf[x];
    }
    return x;
  };
  std::vector<Index> leftover;
  for (Index e = 0; e < ne; ++e)
  {
    if (inDualTree[e])
    {
      continue;
    }
    const Index h = edges.Half[e];
    const Index a = find(he.Origin(h)), b = find(he.Target(h));
    if (a != b)
    {
      uf[a] = b;
    }
    else
    {
      leftover.push_back(e);
    }
  }
  Cocycles c;
  c.Leftover = static_cast<Index>(leftover.size());
  c.Bits.assign(static_cast<std::size_t>(ne), 0);
  // Cocycle i: leftover edge i plus the dual tree paths from its two faces to the root
  // (the common part cancels, mod 2). Beyond 64 cocycles the extra ones are ignored: any
  // cycle found is still non-separating, it may only not be the shortest (documented).
  std::vector<char> isRoot(static_cast<std::size_t>(nv), 0);
  std::vector<Index> touched;
  const std::size_t used = std::min<std::size_t>(leftover.size(), 64);
  for (std::size_t i = 0; i < used; ++i)
  {
    const Mask bit = Mask(1) << i;
    const Index e = leftover[i];
    c.Bits[e] ^= bit;
    touched.push_back(e);
    const Index h = edges.Half[e];
    for (Index f : { HalfEdges::Face(h), HalfEdges::Face(he.Twin(h)) })
    {
      while (parentEdge[f] >= 0)
      {
        const Index pe = parentEdge[f];
        c.Bits[pe] ^= bit;
        touched.push_back(pe);
        const Index ph = edges.Half[pe];
        const Index f1 = HalfEdges::Face(ph), f2 = HalfEdges::Face(he.Twin(ph));
        f = (f1 == f) ? f2 : f1;
      }
    }
  }
  // Roots in cocycle order, so that an even subsample is spread along the cocycles.
  for (Index e : touched)
  {
    if (c.Bits[e] == 0)
    {
      continue;
    }
    const Index h = edges.Half[e];
    for (Index v : { he.Origin(h), he.Target(h) })
    {
      if (!isRoot[v])
      {
        isRoot[v] = 1;
        c.Roots.push_back(v);
      }
    }
  }
  return c;
}

// Step 2: bounded Dijkstra searches; scratch arrays are reused between roots.
class CycleSearch
{
public:
  CycleSearch(const TriMesh& mesh, const HalfEdges& he, const EdgeTable& edges,
    const std::vector<Mask>& bits)
    : Mesh(mesh)
    , He(he)
    , Edges(edges)
    , Bits(bits)
  {
    const std::size_t nv = mesh.Points.size();
    this->Dist.assign(nv, std::numeric_limits<double>::infinity());
    this->Class.assign(nv, 0);
    this->Parent.assign(nv, -1);
    this->Settled.assign(nv, 0);
    this->Mark.assign(nv, 0);
  }

  double BestLength = std::numeric_limits<double>::infinity();
  std::vector<Index> BestCycle;

  void Search(Index root)
  {
    using Item = std::pair<double, Index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    this->Touched.clear();
    this->Dist[root] = 0.0;
    this->Class[root] = 0;
    this->Parent[root] = -1;
    this->Touched.push_back(root);
    heap.push({ 0.0, root });
    while (!heap.empty())
    {
      const auto [d, u] = heap.top();
      heap.pop();
      if (this->Settled[u])
      {
        continue;
      }
      // A cycle through the root shorter than the best lies within half of it.
      if (2.0 * d >= this->BestLength)
      {
        break;
      }
      this->Settled[u] = 1;
      for (const Index* o = this->He.OutBegin(u); o != this->He.OutEnd(u); ++o)
      {
        const Index v = this->He.Target(*o);
        const Index e = this->Edges.Of[*o];
        const double w = this->Edges.Length[e];
        if (this->Settled[v])
        {
          const double len = d + w + this->Dist[v];
          if (len < this->BestLength && (this->Class[u] ^ this->Bits[e] ^ this->Class[v]) != 0)
          {
            this->Record(u, v, len);
          }
          continue;
        }
        const double nd = d + w;
        if (nd < this->Dist[v])
        {
          if (std::isinf(this->Dist[v]))
          {
            this->Touched.push_back(v);
          }
          this->Dist[v] = nd;
          this->Parent[v] = u;
          this->Class[v] = this->Class[u] ^ this->Bits[e];
          heap.push({ nd, v });
        }
      }
    }
    for (Index v : this->Touched)
    {
      this->Dist[v] = std::numeric_limits<double>::infinity();
      this->Settled[v] = 0;
    }
  }

private:
  // The closed walk root -> u, u -> v, v -> root minus its common prefix: a simple cycle with
  // the same (nonzero) class, no longer than len.
  void Record(Index u, Index v, double len)
  {
    std::vector<Index> up;
    for (Index x = u; x >= 0; x = this->Parent[x])
    {
      up.push_back(x);
      this->Mark[x] = 1;
    }
    std::vector<Index> vp;
    Index lca = v;
    while (!this->Mark[lca])
    {
      vp.push_back(lca);
      lca = this->Parent[lca];
    }
    for (Index x : up)
    {
      this->Mark[x] = 0;
    }
    std::vector<Index> cycle;
    // up = u ... lca ... root; keep u ... lca, reversed.
    auto it = std::find(up.begin(), up.end(), lca);
    cycle.assign(std::make_reverse_iterator(it + 1), up.rend());
    cycle.insert(cycle.end(), vp.begin(), vp.end());
    // The cycle's own length (len less the common prefix twice): exact with the quantised
    // edge lengths.
    this->BestLength = len - 2.0 * this->Dist[lca];
    this->BestCycle = std::move(cycle);
  }

  const TriMesh& Mesh;
  const HalfEdges& He;
  const EdgeTable& Edges;
  const std::vector<Mask>& Bits;
  std::vector<double> Dist;
  std::vector<Mask> Class;
  std::vector<Index> Parent;
  std::vector<char> Settled;
  std::vector<char> Mark;
  std::vector<Index> Touched;
};

std::vector<Index> FindCycle(const TriMesh& mesh, const HalfEdges& he, double* length,
  Index* roots, const ProgressCallback& progress, double p0, double p1)
{
  const EdgeTable edges = BuildEdges(mesh, he);
  const Cocycles cocycles = BuildCocycles(mesh, he, edges);
  if (cocycles.Leftover == 0)
  {
    throw Error("mesh has genus 0: it has no non-separating cycle");
  }
  CycleSearch search(mesh, he, edges, cocycles.Bits);
  const std::vector<Index>& r = cocycles.Roots;
  std::vector<char> done(r.size(), 0);
  const std::size_t firstRound = std::min<std::size_t>(16, r.size());
  for (std::size_t i = 0; i < firstRound; ++i)
  {
    const std::size_t k = i * r.size() / firstRound;
    search.Search(r[k]);
    done[k] = 1;
  }
  for (std::size_t k = 0; k < r.size(); ++k)
  {
    if (!done[k])
    {
      search.Search(r[k]);
    }
    if ((k & 255) == 0)
    {
      ReportProgress(progress, p0 + (p1 - p0) * static_cast<double>(k) / r.size());
    }
  }
  if (search.BestCycle.size() < 3)
  {
    throw Error("no non-separating cycle found although the genus is " +
      std::to_string(cocycles.Leftover / 2));
  }
  if (length)
  {
    // The true length (the search compared quantised ones).
    const std::vector<Index>& c = search.BestCycle;
    *length = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
      *length += (mesh.Points[c[(i + 1) % c.size()]] - mesh.Points[c[i]]).norm();
    }
  }
  if (roots)
  {
    *roots = static_cast<Index>(r.size());
  }
  return search.BestCycle;
}

// Caps a hole: `loop` lists its rim vertices so that the cap's faces must contain the
// half-edges loop[i] -> loop[i + 1]. Appends points and faces; returns the interior vertices.
std::vector<Index> CapHole(TriMesh& mesh, std::vector<Index> loop)
{
  std::vector<Index> interior;
  while (loop.size() > 6)
  {
    const std::size_t n = loop.size();
    const std::size_t m = (n + 1) / 2;
    Vec3 centroid = Vec3::Zero();
    for (Index v : loop)
    {
      centroid += mesh.Points[v];
    }
    centroid /= static_cast<double>(n);
    // Inner ring: points sampled along the rim, moved toward the centroid. The number of rings
    // still to come sets how far (about log2(n / 6) rings in all).
    const double rings = std::max(1.0, std::log2(static_cast<double>(n) / 6.0) + 1.0);
    const double t = 1.0 / (rings + 1.0);
    std::vector<Index> inner(m);
    for (std::size_t j = 0; j < m; ++j)
    {
      const double s = static_cast<double>(j) * n / m;
      const std::size_t i0 = static_cast<std::size_t>(s) % n;
      const double a = s - std::floor(s);
      const Vec3 rim = (1.0 - a) * mesh.Points[loop[i0]] + a * mesh.Points[loop[(i0 + 1) % n]];
      inner[j] = static_cast<Index>(mesh.Points.size());
      mesh.Points.push_back((1.0 - t) * rim + t * centroid);
      interior.push_back(inner[j]);
    }
    // Zip the strip: advance on the outer or inner loop, whichever is behind in parameter.
    std::size_t i = 0, j = 0;
    while (i < n || j < m)
    {
      const double si = static_cast<double>(i + 1) / n;
      const double sj = static_cast<double>(j + 1) / m;
      if (j >= m || (i < n && si <= sj))
      {
        mesh.Triangles.push_back({ loop[i % n], loop[(i + 1) % n], inner[j % m] });
        ++i;
      }
      else
      {
        mesh.Triangles.push_back({ loop[i % n], inner[(j + 1) % m], inner[j % m] });
        ++j;
      }
    }
    loop = std::move(inner);
  }
  Vec3 centroid = Vec3::Zero();
  for (Index v : loop)
  {
    centroid += mesh.Points[v];
  }
  centroid /= static_cast<double>(loop.size());
  const Index c = static_cast<Index>(mesh.Points.size());
  mesh.Points.push_back(centroid);
  interior.push_back(c);
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    mesh.Triangles.push_back({ loop[i], loop[(i + 1) % loop.size()], c });
  }
  return interior;
}

HandleRepair CutAndCap(TriMesh& mesh, const HalfEdges& he, const std::vector<Index>& cycle,
  const TopologyRepairOptions& options)
{
  HandleRepair rep;
  rep.Loop = cycle;
  rep.LoopVertices = static_cast<Index>(cycle.size());
  const std::size_t k = cycle.size();
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  for (std::size_t i = 0; i < k; ++i)
  {
    rep.LoopLength += (mesh.Points[cycle[(i + 1) % k]] - mesh.Points[cycle[i]]).norm();
  }
  // Faces on the right of the cycle at each vertex (from the previous vertex counter-clockwise
  // to the next one) get the duplicate; the others keep the original.
  std::vector<std::vector<Index>> leftFaces(k), rightFaces(k);
  std::vector<char> touchedFace(static_cast<std::size_t>(nf), 0);
  std::vector<Index> affected;
  std::vector<Triangle> tris = mesh.Triangles;
  for (std::size_t i = 0; i < k; ++i)
  {
    const Index p = cycle[i], a = cycle[(i + k - 1) % k], b = cycle[(i + 1) % k];
    const Index dup = nv + static_cast<Index>(i);
    const Index start = he.Find(p, a);
    const Index stop = he.Find(p, b);
    if (start < 0 || stop < 0)
    {
      throw Error("internal: handle cycle is not a closed edge path");
    }
    Index h = start;
    Index guard = 0;
    bool right = true;
    do
    {
      if (h == stop)
      {
        right = false;
      }
      const Index f = HalfEdges::Face(h);
      if (right)
      {
        rightFaces[i].push_back(f);
        Triangle& t = tris[f];
        for (int c = 0; c < 3; ++c)
        {
          if (t[c] == p)
          {
            t[c] = dup;
          }
        }
      }
      else
      {
        leftFaces[i].push_back(f);
      }
      if (!touchedFace[f])
      {
        touchedFace[f] = 1;
        affected.push_back(f);
      }
      h = he.RotateCCW(h);
    } while (h != start && h >= 0 && ++guard <= he.Valence(p));
    if (rightFaces[i].empty() || leftFaces[i].empty())
    {
      throw Error("internal: handle cycle does not split the fan of vertex " + std::to_string(p));
    }
  }
  rep.AreaModified = surface::FacesArea(mesh, affected);

  // Pull the two rims apart (Jacobi: all moves use the positions before the pull).
  mesh.Points.resize(static_cast<std::size_t>(nv) + k);
  for (std::size_t i = 0; i < k; ++i)
  {
    mesh.Points[nv + i] = mesh.Points[cycle[i]];
  }
  std::vector<char> onRim(static_cast<std::size_t>(nv) + k, 0);
  for (std::size_t i = 0; i < k; ++i)
  {
    onRim[cycle[i]] = onRim[nv + i] = 1;
  }
  const double t = std::clamp(options.RimSeparation, 0.0, 0.9);
  std::vector<Vec3> moved(2 * k);
  for (std::size_t i = 0; i < k; ++i)
  {
    for (int side = 0; side < 2; ++side)
    {
      const Index self = side == 0 ? cycle[i] : nv + static_cast<Index>(i);
      const std::vector<Index>& faces = side == 0 ? leftFaces[i] : rightFaces[i];
      Vec3 sum = Vec3::Zero();
      int count = 0;
      for (Index f : faces)
      {
        for (Index v : tris[f])
        {
          if (v != self && !onRim[v])
          {
            sum += mesh.Points[v];
            ++count;
          }
        }
      }
      const Vec3& p = mesh.Points[self];
      moved[2 * i + side] = count > 0 ? Vec3((1.0 - t) * p + t * (sum / count)) : p;
      if (count > 0 && t > 0.0)
      {
        ++rep.VerticesMoved;
      }
    }
  }
  for (std::size_t i = 0; i < k; ++i)
  {
    mesh.Points[cycle[i]] = moved[2 * i];
    mesh.Points[nv + i] = moved[2 * i + 1];
  }
  mesh.Triangles = std::move(tris);

  // Caps. The left side's faces contain cycle[i] -> cycle[i + 1], so its cap needs the reverse
  // direction; the right side's faces contain the reverse, so its cap follows the cycle.
  const Index facesBefore = static_cast<Index>(mesh.Triangles.size());
  const Index pointsBefore = static_cast<Index>(mesh.Points.size());
  std::vector<Index> leftLoop(cycle.rbegin(), cycle.rend());
  std::vector<Index> rightLoop(k);
  for (std::size_t i = 0; i < k; ++i)
  {
    rightLoop[i] = nv + static_cast<Index>(i);
  }
  std::vector<Index> interior = CapHole(mesh, leftLoop);
  const std::vector<Index> interior2 = CapHole(mesh, rightLoop);
  interior.insert(interior.end(), interior2.begin(), interior2.end());
  const Index capFaces = static_cast<Index>(mesh.Triangles.size()) - facesBefore;

  // Laplacian smoothing of the cap interior (rims fixed).
  if (options.CapSmoothingIterations > 0)
  {
    const Index np = static_cast<Index>(mesh.Points.size());
    std::vector<std::vector<Index>> nbr(static_cast<std::size_t>(np - pointsBefore));
    for (Index f = facesBefore; f < static_cast<Index>(mesh.Triangles.size()); ++f)
    {
      const Triangle& tri = mesh.Triangles[f];
      for (int c = 0; c < 3; ++c)
      {
        if (tri[c] >= pointsBefore)
        {
          nbr[tri[c] - pointsBefore].push_back(tri[(c + 1) % 3]);
          nbr[tri[c] - pointsBefore].push_back(tri[(c + 2) % 3]);
        }
      }
    }
    for (int it = 0; it < options.CapSmoothingIterations; ++it)
    {
      std::vector<Vec3> next(nbr.size());
      for (std::size_t v = 0; v < nbr.size(); ++v)
      {
        Vec3 s = Vec3::Zero();
        for (Index w : nbr[v])
        {
          s += mesh.Points[w];
        }
        next[v] = nbr[v].empty() ? mesh.Points[pointsBefore + v] : Vec3(s / nbr[v].size());
      }
      for (std::size_t v = 0; v < nbr.size(); ++v)
      {
        mesh.Points[pointsBefore + v] = next[v];
      }
    }
  }
  std::vector<Index> capList(static_cast<std::size_t>(capFaces));
  std::iota(capList.begin(), capList.end(), facesBefore);
  rep.CapArea = surface::FacesArea(mesh, capList);
  rep.AreaAffected = rep.AreaModified + rep.CapArea;
  rep.FacesAdded = capFaces;
  rep.VerticesAdded = static_cast<Index>(mesh.Points.size()) - nv;
  return rep;
}
}

Index ClosedSurfaceGenus(const TriMesh& mesh)
{
  const HalfEdges he(mesh);
  return surface::CheckClosedSurface(mesh, he, "mesh");
}

std::vector<Index> ShortestNonSeparatingCycle(
  const TriMesh& mesh, double* length, Index* rootsSearched)
{
  const HalfEdges he(mesh);
  const Index genus = surface::CheckClosedSurface(mesh, he, "mesh");
  if (genus == 0)
  {
    throw Error("mesh has genus 0: it has no non-separating cycle");
  }
  return FindCycle(mesh, he, length, rootsSearched, {}, 0.0, 1.0);
}

TopologyRepair RepairTopology(
  const TriMesh& mesh, const TopologyRepairOptions& options, const ProgressCallback& progress)
{
  TopologyRepair result;
  ReportProgress(progress, 0.0);
  Index genus = 0;
  {
    const HalfEdges he(mesh);
    genus = surface::CheckClosedSurface(mesh, he, "mesh");
  }
  result.GenusBefore = genus;
  result.Mesh = mesh;
  if (genus == 0)
  {
    result.GenusAfter = 0;
    ReportProgress(progress, 1.0);
    return result;
  }
  if (genus > options.MaxHandles)
  {
    throw Error("mesh has genus " + std::to_string(genus) + ", more than the " +
      std::to_string(options.MaxHandles) + " handles the repair accepts");
  }
  const Index total = genus;
  while (genus > 0)
  {
    const double p0 = static_cast<double>(total - genus) / total;
    const double p1 = p0 + 0.9 / total;
    const HalfEdges he(result.Mesh);
    double length = 0.0;
    Index roots = 0;
    const std::vector<Index> cycle =
      FindCycle(result.Mesh, he, &length, &roots, progress, p0, p1);
    HandleRepair rep = CutAndCap(result.Mesh, he, cycle, options);
    rep.RootsSearched = roots;
    const HalfEdges he2(result.Mesh);
    const Index after = surface::CheckClosedSurface(result.Mesh, he2, "repaired mesh");
    if (after != genus - 1)
    {
      throw Error("cutting handle " + std::to_string(result.Handles.size() + 1) +
        " (loop of " + std::to_string(cycle.size()) + " vertices) changed the genus from " +
        std::to_string(genus) + " to " + std::to_string(after));
    }
    genus = after;
    result.Handles.push_back(std::move(rep));
    result.Changed = true;
  }
  result.GenusAfter = genus;
  ReportProgress(progress, 1.0);
  return result;
}
}
