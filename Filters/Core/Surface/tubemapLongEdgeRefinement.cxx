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

  std::unordered_map<std::uint64_t, std::vector<Index>> edgeFaces;
  edgeFaces.reserve(3 * mesh.Triangles.size() / 2 + 16);
  for (std::size_t f = 0; f < mesh.Triangles.size(); ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int i = 0; i < 3; ++i)
    {
      edgeFaces[Key(t[i], t[(i + 1) % 3])].push_back(static_cast<Index>(f));
    }
  }

  Polyline3& P = r.Mesh.Points;
  std::vector<Triangle>& T = r.Mesh.Triangles;
  const auto length = [&](Index a, Index b) { return (P[a] - P[b]).norm(); };
  std::priority_queue<Candidate> heap;
  for (const auto& e : edgeFaces)
  {
    const Index a = static_cast<Index>(e.first >> 32);
    const Index b = static_cast<Index>(e.first & 0xffffffffu);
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
    std::vector<Index>& fs = edgeFaces[Key(a, b)];
    std::replace(fs.begin(), fs.end(), from, to);
  };
  while (!heap.empty())
  {
    const Candidate c = heap.top();
    heap.pop();
    const auto it = edgeFaces.find(Key(c.A, c.B));
    if (it == edgeFaces.end())
    {
      continue; // split already
    }
    if (static_cast<double>(r.EdgesSplit) >= maxNew)
    {
      throw Error("long-edge refinement: more than " + std::to_string(static_cast<Index>(maxNew)) +
        " vertices added without reaching the edge-length bound");
    }
    const std::vector<Index> faces = it->second;
    edgeFaces.erase(it);
    const Index m = static_cast<Index>(P.size());
    P.push_back(0.5 * (P[c.A] + P[c.B]));
    ++r.EdgesSplit;
    for (const Index f : faces)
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
      edgeFaces[Key(p, m)].push_back(f);
      edgeFaces[Key(m, q)].push_back(g);
      std::vector<Index>& ms = edgeFaces[Key(m, s)];
      ms.push_back(f);
      ms.push_back(g);
      replaceFace(q, s, f, g);
      push(m, s);
    }
    push(c.A, m);
    push(m, c.B);
  }
  r.Changed = r.EdgesSplit > 0;
  double longest = 0.0;
  for (const auto& e : edgeFaces)
  {
    longest = std::max(longest,
      length(static_cast<Index>(e.first >> 32), static_cast<Index>(e.first & 0xffffffffu)));
  }
  r.LongestAfter = longest;
  return r;
}
}
