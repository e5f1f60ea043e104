// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapLongEdgeRefinement.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tubemap
{
namespace
{
std::uint64_t Key(Index a, Index b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

struct Candidate
{
  double Length;
  Index A, B;
  bool operator<(const Candidate& o) const
  {
    // Longest first; ties by ids so that the order (and the result) is deterministic.
    if (this->Length != o.Length)
    {
      return this->Length < o.Length;
    }
    return Key(this->A, this->B) > Key(o.A, o.B);
  }
};
}

LongEdgeRefinement RefineLongEdges(const TriMesh& mesh, const LongEdgeRefinementOptions& options)
{
  if (!(options.MaxEdgeFactor > 1.0) || !std::isfinite(options.MaxEdgeFactor))
  {
    throw Error("long-edge refinement: MaxEdgeFactor must be a finite number > 1");
  }
  const Index n = static_cast<Index>(mesh.Points.size());
  if (n >= (Index(1) << 31))
  {
    throw Error("long-edge refinement: too many points");
  }
  for (const Vec3& p : mesh.Points)
  {
    if (!p.allFinite())
    {
      throw Error("long-edge refinement: a point has a non-finite coordinate");
    }
  }
  LongEdgeRefinement r;
  r.Mesh = mesh;
  // The edges' lengths from a sorted key list: most meshes have no long edge, and the edge-face
  // map below (an allocation per edge) cost seconds on a 1.6M-face mesh for the median alone.
  std::vector<std::uint64_t> keys;
  keys.reserve(3 * mesh.Triangles.size());
  for (std::size_t f = 0; f < mesh.Triangles.size(); ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int i = 0; i < 3; ++i)
    {
      if (t[i] < 0 || t[i] >= n)
      {
        throw Error("long-edge refinement: triangle " + std::to_string(f) +
          " refers to a point outside the mesh");
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      keys.push_back(Key(t[i], t[(i + 1) % 3]));
    }
  }
  if (keys.empty())
  {
    return r;
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<double> lengths;
  lengths.reserve(keys.size());
  for (const std::uint64_t k : keys)
  {
    const Index a = static_cast<Index>(k >> 32);
    const Index b = static_cast<Index>(k & 0xffffffffu);
    lengths.push_back((mesh.Points[a] - mesh.Points[b]).norm());
  }
  keys = std::vector<std::uint64_t>();
  // The largest and the median are values, whatever the order of the edges.
  r.LongestBefore = *std::max_element(lengths.begin(), lengths.end());
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  r.MedianEdgeLength = lengths[lengths.size() / 2];
  r.Threshold = options.MaxEdgeFactor * r.MedianEdgeLength;
  r.LongestAfter = r.LongestBefore;
  if (!(r.LongestBefore > r.Threshold))
  {
    return r;
  }
  lengths = std::vector<double>();

  // Each edge's faces, in face order, from a sorted (edge, face) list; an edge's list is copied
  // into `local` when a split first touches it (a map entry per edge of the whole mesh took
  // 0.07 s on the 97k-face colon, which has 2 long edges). A dead entry: an edge split already.
  struct EdgeFace
  {
    std::uint64_t Edge;
    Index Face;
    bool operator<(const EdgeFace& o) const
    {
      return this->Edge != o.Edge ? this->Edge < o.Edge : this->Face < o.Face;
    }
  };
  std::vector<EdgeFace> pairs;
  pairs.reserve(3 * mesh.Triangles.size());
  for (std::size_t f = 0; f < mesh.Triangles.size(); ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int i = 0; i < 3; ++i)
    {
      pairs.push_back({ Key(t[i], t[(i + 1) % 3]), static_cast<Index>(f) });
    }
  }
  std::sort(pairs.begin(), pairs.end());
  struct Faces
  {
    bool Alive = true;
    std::vector<Index> List;
  };
  std::unordered_map<std::uint64_t, Faces> local;
  // The faces of edge k (created empty when `create` and the edge is new); null: no such edge.
  const auto faces = [&](std::uint64_t k, bool create) -> Faces* {
    auto it = local.find(k);
    if (it == local.end())
    {
      const auto lo = std::lower_bound(pairs.begin(), pairs.end(), EdgeFace{ k, 0 });
      if ((lo == pairs.end() || lo->Edge != k) && !create)
      {
        return nullptr;
      }
      it = local.emplace(k, Faces()).first;
      for (auto p = lo; p != pairs.end() && p->Edge == k; ++p)
      {
        it->second.List.push_back(p->Face);
      }
    }
    if (create)
    {
      it->second.Alive = true; // (a split edge is never made again: its faces are gone)
    }
    return it->second.Alive ? &it->second : nullptr;
  };

  Polyline3& P = r.Mesh.Points;
  std::vector<Triangle>& T = r.Mesh.Triangles;
  const auto length = [&](Index a, Index b) { return (P[a] - P[b]).norm(); };
  std::priority_queue<Candidate> heap;
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    if (i > 0 && pairs[i].Edge == pairs[i - 1].Edge)
    {
      continue;
    }
    const Index a = static_cast<Index>(pairs[i].Edge >> 32);
    const Index b = static_cast<Index>(pairs[i].Edge & 0xffffffffu);
    const double l = length(a, b);
    if (l > r.Threshold)
    {
      heap.push({ l, a, b });
      ++r.LongEdgesBefore;
    }
  }
  const double maxNew = options.MaxNewVertexFactor * static_cast<double>(std::max<Index>(n, 1));
  const auto push = [&](Index a, Index b) {
    const double l = length(a, b);
    if (l > r.Threshold)
    {
      heap.push({ l, a, b });
    }
  };
  const auto replaceFace = [&](Index a, Index b, Index from, Index to) {
    std::vector<Index>& fs = faces(Key(a, b), true)->List;
    std::replace(fs.begin(), fs.end(), from, to);
  };
  while (!heap.empty())
  {
    const Candidate c = heap.top();
    heap.pop();
    Faces* split = faces(Key(c.A, c.B), false);
    if (!split)
    {
      continue; // split already
    }
    if (static_cast<double>(r.EdgesSplit) >= maxNew)
    {
      throw Error("long-edge refinement: more than " + std::to_string(static_cast<Index>(maxNew)) +
        " vertices added without reaching the edge-length bound");
    }
    const std::vector<Index> around = std::move(split->List);
    split->List.clear();
    split->Alive = false;
    const Index m = static_cast<Index>(P.size());
    P.push_back(0.5 * (P[c.A] + P[c.B]));
    ++r.EdgesSplit;
    for (const Index f : around)
    {
      // Rotate f to (p, q, s) with (p, q) the split edge in f's own order.
      Triangle t = T[static_cast<std::size_t>(f)];
      while (!((t[0] == c.A && t[1] == c.B) || (t[0] == c.B && t[1] == c.A)))
      {
        std::rotate(t.begin(), t.begin() + 1, t.end());
      }
      const Index p = t[0], q = t[1], s = t[2];
      const Index g = static_cast<Index>(T.size());
      T[static_cast<std::size_t>(f)] = { p, m, s };
      T.push_back({ m, q, s });
      faces(Key(p, m), true)->List.push_back(f);
      faces(Key(m, q), true)->List.push_back(g);
      std::vector<Index>& ms = faces(Key(m, s), true)->List;
      ms.push_back(f);
      ms.push_back(g);
      replaceFace(q, s, f, g);
      push(m, s);
    }
    push(c.A, m);
    push(m, c.B);
  }
  r.Changed = r.EdgesSplit > 0;
  // The longest edge left: the input's edges not split, and the new ones.
  double longest = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    const std::uint64_t k = pairs[i].Edge;
    if ((i > 0 && k == pairs[i - 1].Edge) || local.count(k))
    {
      continue;
    }
    longest = std::max(longest, length(static_cast<Index>(k >> 32), static_cast<Index>(k & 0xffffffffu)));
  }
  for (const auto& e : local)
  {
    if (e.second.Alive)
    {
      longest = std::max(longest,
        length(static_cast<Index>(e.first >> 32), static_cast<Index>(e.first & 0xffffffffu)));
    }
  }
  r.LongestAfter = longest;
  return r;
}
}
