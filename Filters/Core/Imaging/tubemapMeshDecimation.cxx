// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMeshDecimation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

namespace tubemap
{
std::string DecimationReport::Summary() const
{
  std::ostringstream s;
  s << this->InputFaces << " -> " << this->OutputFaces << " faces, " << this->Collapses
    << " collapses, refused " << this->RefusedTopology << " (topology) + "
    << this->RefusedGeometry << " (flip/sliver)"
    << (this->ReachedTarget ? "" : ", target not reached (no collapsible edge left)");
  return s.str();
}

namespace
{
// Symmetric 4 x 4 quadric: (A, b, c) with error(x) = x'Ax + 2 b'x + c.
struct Quadric
{
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, b0 = 0, b1 = 0, b2 = 0, c = 0;
  void AddPlane(const Vec3& n, double d, double w)
  {
    a00 += w * n[0] * n[0];
    a01 += w * n[0] * n[1];
    a02 += w * n[0] * n[2];
    a11 += w * n[1] * n[1];
    a12 += w * n[1] * n[2];
    a22 += w * n[2] * n[2];
    b0 += w * n[0] * d;
    b1 += w * n[1] * d;
    b2 += w * n[2] * d;
    c += w * d * d;
  }
  Quadric& operator+=(const Quadric& q)
  {
    a00 += q.a00;
    a01 += q.a01;
    a02 += q.a02;
    a11 += q.a11;
    a12 += q.a12;
    a22 += q.a22;
    b0 += q.b0;
    b1 += q.b1;
    b2 += q.b2;
    c += q.c;
    return *this;
  }
  double Error(const Vec3& x) const
  {
    return a00 * x[0] * x[0] + 2 * a01 * x[0] * x[1] + 2 * a02 * x[0] * x[2] + a11 * x[1] * x[1] +
      2 * a12 * x[1] * x[2] + a22 * x[2] * x[2] + 2 * (b0 * x[0] + b1 * x[1] + b2 * x[2]) + c;
  }
};

double Quality(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double area2 = ((b - a).cross(c - a)).norm(); // twice the area
  const double s = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return s > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / s : 0.0; // 4 sqrt(3) area / sum
}

// 16-byte queue entry. The stamps only order the queue (a stale entry that slips through after a
// 16-bit wrap is re-checked like any other: topology and geometry are tested at pop time).
struct Candidate
{
  float Cost;
  std::int32_t U, V;
  std::uint16_t StampU, StampV;
};

// The queue of candidate collapses: buckets on a logarithmic cost scale (64 per octave, so costs
// in one bucket differ by less than 1.1 %), each a FIFO vector, with a bitmap of the non-empty
// buckets. Push and pop are O(1) and touch one cache line, where a binary heap of the
// millions of entries of a large contour spends most of the decimation's time in cache misses.
// The order is greedy up to that 1.1 %; zero costs share the first bucket.
class CostBuckets
{
public:
  CostBuckets()
    : Buckets(static_cast<size_t>(NumBuckets))
    , NonEmpty(static_cast<size_t>((NumBuckets + 63) / 64), 0)
  {
  }
  bool Empty() const { return this->Count == 0; }
  void Push(const Candidate& c)
  {
    const size_t b = Index(c.Cost);
    this->Buckets[b].Items.push_back(c);
    this->NonEmpty[b / 64] |= std::uint64_t(1) << (b % 64);
    ++this->Count;
  }
  Candidate Pop() // requires !Empty()
  {
    size_t w = 0;
    while (this->NonEmpty[w] == 0)
    {
      ++w;
    }
    const size_t b = 64 * w + static_cast<size_t>(__builtin_ctzll(this->NonEmpty[w]));
    // First in, first out within a bucket: ties (regular meshes) are then taken in the order
    // they were found instead of piling up around the latest collapse.
    Bucket& bucket = this->Buckets[b];
    this->Last = &bucket;
    const Candidate c = bucket.Items[bucket.Head++];
    if (bucket.Head == bucket.Items.size())
    {
      bucket.Items.clear();
      bucket.Head = 0;
      this->NonEmpty[w] &= ~(std::uint64_t(1) << (b % 64));
    }
    else if (bucket.Head >= 4096 && 2 * bucket.Head >= bucket.Items.size())
    {
      // Drop the consumed front of a bucket that never empties (amortized O(1)).
      bucket.Items.erase(bucket.Items.begin(), bucket.Items.begin() + static_cast<std::ptrdiff_t>(bucket.Head));
      bucket.Head = 0;
    }
    --this->Count;
    return c;
  }
  // The entry `k` places behind the next one of the bucket popped last, or null: most pops come
  // from that bucket, so its entries can be prefetched before they are popped.
  const Candidate* Ahead(size_t k) const
  {
    if (!this->Last || this->Last->Head + k >= this->Last->Items.size())
    {
      return nullptr;
    }
    return &this->Last->Items[this->Last->Head + k];
  }

private:
  static constexpr int PerOctave = 64;
  static constexpr int MinExponent = -70; // costs from 2^-70 to 2^26 (mm^2 x area weights)
  static constexpr int NumBuckets = 96 * PerOctave + 1;
  static size_t Index(float cost)
  {
    if (!(cost > 0.0f))
    {
      return 0;
    }
    const double l = (std::log2(static_cast<double>(cost)) - MinExponent) * PerOctave;
    if (!(l > 0.0))
    {
      return 0;
    }
    return static_cast<size_t>(std::min<double>(l, NumBuckets - 1));
  }
  struct Bucket
  {
    std::vector<Candidate> Items;
    size_t Head = 0;
  };
  std::vector<Bucket> Buckets;
  std::vector<std::uint64_t> NonEmpty; // one bit per bucket
  size_t Count = 0;
  const Bucket* Last = nullptr;
};

// What the queue's stale test and the retries read of a vertex, together: one cache line
// instead of three arrays (most of the millions of popped entries are stale, each tested on
// two random vertices).
struct VertexState
{
  std::uint16_t Stamp = 0;
  std::uint8_t Alive = 1;
  std::uint8_t Refused = 0; // has a refused edge
  std::uint8_t Boundary = 0;
};
}

TriMesh LargestComponent(const TriMesh& mesh, Index* pieces)
{
  const Index n = static_cast<Index>(mesh.Points.size());
  std::vector<Index> parent(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    parent[static_cast<size_t>(i)] = i;
  }
  auto root = [&](Index x) {
    while (parent[static_cast<size_t>(x)] != x)
    {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  for (const Triangle& t : mesh.Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (t[static_cast<size_t>(c)] < 0 || t[static_cast<size_t>(c)] >= n)
      {
        throw Error("mesh has a triangle index outside its points");
      }
    }
    for (int c = 1; c < 3; ++c)
    {
      const Index a = root(t[0]), b = root(t[static_cast<size_t>(c)]);
      if (a != b)
      {
        parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  }
  std::vector<Index> faces(static_cast<size_t>(n), 0);
  Index count = 0;
  for (const Triangle& t : mesh.Triangles)
  {
    if (faces[static_cast<size_t>(root(t[0]))]++ == 0)
    {
      ++count;
    }
  }
  if (pieces)
  {
    *pieces = count;
  }
  if (count <= 1)
  {
    return mesh;
  }
  const Index best = static_cast<Index>(std::max_element(faces.begin(), faces.end()) - faces.begin());
  TriMesh out;
  std::vector<Index> map(static_cast<size_t>(n), -1);
  for (const Triangle& t : mesh.Triangles)
  {
    if (root(t[0]) != best)
    {
      continue;
    }
    Triangle nt;
    for (int c = 0; c < 3; ++c)
    {
      Index& m = map[static_cast<size_t>(t[static_cast<size_t>(c)])];
      if (m < 0)
      {
        m = static_cast<Index>(out.Points.size());
        out.Points.push_back(mesh.Points[static_cast<size_t>(t[static_cast<size_t>(c)])]);
      }
      nt[static_cast<size_t>(c)] = m;
    }
    out.Triangles.push_back(nt);
  }
  return out;
}

TriMesh DecimateMesh(const TriMesh& mesh, const DecimationOptions& options,
  DecimationReport* reportOut, const ProgressCallback& progress)
{
  if (options.TargetFaces < 4)
  {
    throw Error("decimation: TargetFaces must be at least 4");
  }
  if (!(options.MinTriangleQuality >= 0.0 && options.MinTriangleQuality < 1.0) ||
    !(options.MaxNormalTurn > 0.0 && options.MaxNormalTurn <= 180.0))
  {
    throw Error("decimation: MinTriangleQuality must be in [0, 1) and MaxNormalTurn in (0, 180]");
  }
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  if (nv >= std::numeric_limits<std::int32_t>::max() || nf >= std::numeric_limits<std::int32_t>::max())
  {
    throw Error("decimation: the mesh has more than 2^31 points or faces");
  }
  for (const Vec3& p : mesh.Points)
  {
    if (!p.allFinite())
    {
      throw Error("decimation: the mesh has a non-finite point");
    }
  }
  DecimationReport report;
  report.InputFaces = nf;
  std::vector<Vec3> P(mesh.Points.begin(), mesh.Points.end());
  std::vector<std::array<std::int32_t, 3>> F(static_cast<size_t>(nf));
  std::vector<std::vector<std::int32_t>> vf(static_cast<size_t>(nv));
  {
    // Each list sized once (a few growths per vertex were millions of allocations).
    std::vector<std::int32_t> degree(static_cast<size_t>(nv), 0);
    for (const Triangle& t : mesh.Triangles)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Index v = t[static_cast<size_t>(c)];
        if (v >= 0 && v < nv)
        {
          ++degree[static_cast<size_t>(v)];
        }
      }
    }
    for (Index v = 0; v < nv; ++v)
    {
      vf[static_cast<size_t>(v)].reserve(static_cast<size_t>(degree[static_cast<size_t>(v)]));
    }
  }
  for (Index f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index v = mesh.Triangles[static_cast<size_t>(f)][static_cast<size_t>(c)];
      if (v < 0 || v >= nv)
      {
        throw Error("decimation: a triangle index is outside the points");
      }
      F[static_cast<size_t>(f)][static_cast<size_t>(c)] = static_cast<std::int32_t>(v);
      vf[static_cast<size_t>(v)].push_back(static_cast<std::int32_t>(f));
    }
  }
  std::vector<std::uint8_t> faceAlive(static_cast<size_t>(nf), 1);
  std::vector<VertexState> state(static_cast<size_t>(nv));
  std::vector<Quadric> Q(static_cast<size_t>(nv));
  for (Index f = 0; f < nf; ++f)
  {
    const auto& t = F[static_cast<size_t>(f)];
    const Vec3 n2 = (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]);
    const double len = n2.norm();
    if (len <= 0.0)
    {
      continue;
    }
    const Vec3 n = n2 / len;
    const double d = -n.dot(P[t[0]]);
    for (int c = 0; c < 3; ++c)
    {
      Q[t[static_cast<size_t>(c)]].AddPlane(n, d, 0.5 * len);
    }
  }

  const double cosTurn = std::cos(options.MaxNormalTurn * M_PI / 180.0);
  // Scratch for the neighbourhood checks.
  std::vector<std::int32_t> nbU, nbV, common;

  // The other vertices of v's faces, sorted, each as often as it occurs.
  auto aroundSorted = [&](std::int32_t v, std::vector<std::int32_t>& out) {
    out.clear();
    for (std::int32_t f : vf[static_cast<size_t>(v)])
    {
      for (std::int32_t w : F[static_cast<size_t>(f)])
      {
        if (w != v)
        {
          out.push_back(w);
        }
      }
    }
    std::sort(out.begin(), out.end());
  };
  auto neighbours = [&](std::int32_t v, std::vector<std::int32_t>& out) {
    aroundSorted(v, out);
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  // A vertex is on a boundary when some edge around it has one face: each neighbour then
  // appears once instead of twice in its faces.
  std::vector<std::int32_t> seen;
  auto onBoundary = [&](std::int32_t v) {
    aroundSorted(v, seen);
    for (size_t i = 0; i < seen.size();)
    {
      size_t j = i;
      while (j < seen.size() && seen[j] == seen[i])
      {
        ++j;
      }
      if (j - i != 2)
      {
        return true;
      }
      i = j;
    }
    return false;
  };
  for (Index v = 0; v < nv; ++v)
  {
    state[static_cast<size_t>(v)].Boundary = onBoundary(static_cast<std::int32_t>(v)) ? 1 : 0;
  }

  auto placement = [&](std::int32_t u, std::int32_t v, Vec3& x) -> double {
    Quadric q = Q[static_cast<size_t>(u)];
    q += Q[static_cast<size_t>(v)];
    const Vec3 a = P[static_cast<size_t>(u)], b = P[static_cast<size_t>(v)];
    const Vec3 mid = 0.5 * (a + b);
    // Solve A x = -b by the adjugate; refuse nearly singular systems (flat or cylindrical
    // neighbourhoods), relative to the scale of A.
    const double c00 = q.a11 * q.a22 - q.a12 * q.a12, c01 = q.a02 * q.a12 - q.a01 * q.a22,
                 c02 = q.a01 * q.a12 - q.a02 * q.a11, c11 = q.a00 * q.a22 - q.a02 * q.a02,
                 c12 = q.a01 * q.a02 - q.a00 * q.a12, c22 = q.a00 * q.a11 - q.a01 * q.a01;
    const double det = q.a00 * c00 + q.a01 * c01 + q.a02 * c02;
    const double scale = std::abs(q.a00) + std::abs(q.a11) + std::abs(q.a22);
    bool ok = false;
    if (scale > 0.0 && std::abs(det) > 1e-9 * scale * scale * scale)
    {
      x = Vec3(-(c00 * q.b0 + c01 * q.b1 + c02 * q.b2), -(c01 * q.b0 + c11 * q.b1 + c12 * q.b2),
            -(c02 * q.b0 + c12 * q.b1 + c22 * q.b2)) /
        det;
      ok = x.allFinite() && (x - mid).norm() <= (b - a).norm();
    }
    if (!ok)
    {
      x = mid;
      double best = q.Error(mid);
      for (const Vec3& c : { a, b })
      {
        const double e = q.Error(c);
        if (e < best)
        {
          best = e;
          x = c;
        }
      }
    }
    return std::max(0.0, q.Error(x));
  };

  CostBuckets heap;
  auto push = [&](std::int32_t u, std::int32_t v) {
    const VertexState& su = state[static_cast<size_t>(u)];
    const VertexState& sv = state[static_cast<size_t>(v)];
    if (su.Boundary || sv.Boundary)
    {
      return;
    }
    Vec3 x;
    const Candidate c{ static_cast<float>(placement(u, v, x)), u, v, su.Stamp, sv.Stamp };
    heap.Push(c);
  };
  for (Index f = 0; f < nf; ++f)
  {
    const auto& t = F[static_cast<size_t>(f)];
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t a = t[static_cast<size_t>(c)], b = t[static_cast<size_t>((c + 1) % 3)];
      if (a < b) // each interior edge is seen twice (once each way): push it once
      {
        push(a, b);
      }
    }
  }
  ReportProgress(progress, 0.1);

  Index faces = nf;
  const Index toRemove = std::max<Index>(1, nf - options.TargetFaces);
  Index sinceProgress = 0;
  while (faces > options.TargetFaces && !heap.Empty())
  {
    const Candidate cand = heap.Pop();
    // Prefetches (the loop is bound by cache misses): the vertex states of an entry 16 pops
    // ahead, and, 4 pops ahead, the face list and the geometry of an entry that looks current.
    if (const Candidate* far = heap.Ahead(16))
    {
      __builtin_prefetch(&state[static_cast<size_t>(far->U)]);
      __builtin_prefetch(&state[static_cast<size_t>(far->V)]);
      __builtin_prefetch(&vf[static_cast<size_t>(far->U)]);
    }
    if (const Candidate* near = heap.Ahead(4))
    {
      const VertexState& nu = state[static_cast<size_t>(near->U)];
      if (nu.Alive && nu.Stamp == near->StampU)
      {
        __builtin_prefetch(vf[static_cast<size_t>(near->U)].data());
        __builtin_prefetch(&P[static_cast<size_t>(near->U)]);
        __builtin_prefetch(&P[static_cast<size_t>(near->V)]);
        __builtin_prefetch(&Q[static_cast<size_t>(near->U)]);
        __builtin_prefetch(&Q[static_cast<size_t>(near->V)]);
      }
    }
    const std::int32_t u = cand.U, v = cand.V;
    const VertexState& su = state[static_cast<size_t>(u)];
    const VertexState& sv = state[static_cast<size_t>(v)];
    if (!su.Alive || !sv.Alive || su.Stamp != cand.StampU || sv.Stamp != cand.StampV)
    {
      continue; // stale
    }
    // Faces of the edge and the opposite vertices.
    std::int32_t edgeFaces[2] = { -1, -1 };
    int nEdge = 0;
    for (std::int32_t f : vf[static_cast<size_t>(u)])
    {
      const auto& t = F[static_cast<size_t>(f)];
      if (t[0] == v || t[1] == v || t[2] == v)
      {
        if (nEdge < 2)
        {
          edgeFaces[nEdge] = f;
        }
        ++nEdge;
      }
    }
    if (nEdge != 2)
    {
      ++report.RefusedTopology;
      continue;
    }
    std::int32_t opposite[2];
    for (int e = 0; e < 2; ++e)
    {
      for (std::int32_t w : F[static_cast<size_t>(edgeFaces[e])])
      {
        if (w != u && w != v)
        {
          opposite[e] = w;
        }
      }
    }
    // Link condition.
    neighbours(u, nbU);
    neighbours(v, nbV);
    common.clear();
    std::set_intersection(nbU.begin(), nbU.end(), nbV.begin(), nbV.end(), std::back_inserter(common));
    bool topologyOk = common.size() == 2 &&
      ((common[0] == opposite[0] && common[1] == opposite[1]) ||
        (common[0] == opposite[1] && common[1] == opposite[0]));
    for (int e = 0; e < 2 && topologyOk; ++e)
    {
      if (vf[static_cast<size_t>(opposite[e])].size() <= 3)
      {
        topologyOk = false; // it would keep only two edges
      }
    }
    if (!topologyOk)
    {
      ++report.RefusedTopology;
      state[static_cast<size_t>(u)].Refused = state[static_cast<size_t>(v)].Refused = 1;
      continue;
    }
    // Geometry: no flip around both end points, and no new sliver: the worst quality of the
    // faces after the collapse must reach MinTriangleQuality, or at least not fall below the
    // worst quality of the faces before it (the edge's own faces included), so collapses that
    // clean up the contour's slivers stay allowed.
    Vec3 x;
    const double cost = placement(u, v, x);
    bool geometryOk = true;
    double worstBefore = 1.0, worstAfter = 1.0;
    for (std::int32_t w : { u, v })
    {
      for (std::int32_t f : vf[static_cast<size_t>(w)])
      {
        const auto& t = F[static_cast<size_t>(f)];
        Vec3 before[3], after[3];
        for (int c = 0; c < 3; ++c)
        {
          before[c] = P[static_cast<size_t>(t[static_cast<size_t>(c)])];
          after[c] = (t[static_cast<size_t>(c)] == u || t[static_cast<size_t>(c)] == v) ? x : before[c];
        }
        if (f == edgeFaces[0] || f == edgeFaces[1])
        {
          continue; // removed by the collapse
        }
        const Vec3 n0 = (before[1] - before[0]).cross(before[2] - before[0]);
        const Vec3 n1 = (after[1] - after[0]).cross(after[2] - after[0]);
        const double l0 = n0.norm(), l1 = n1.norm();
        if (l1 <= 0.0 || (l0 > 0.0 && n0.dot(n1) < cosTurn * l0 * l1))
        {
          geometryOk = false;
          break;
        }
        worstAfter = std::min(worstAfter, Quality(after[0], after[1], after[2]));
      }
      if (!geometryOk)
      {
        break;
      }
    }
    if (geometryOk && worstAfter < options.MinTriangleQuality)
    {
      // The quality before is needed only now (rarely): the same faces, in the same order.
      for (std::int32_t w : { u, v })
      {
        for (std::int32_t f : vf[static_cast<size_t>(w)])
        {
          const auto& t = F[static_cast<size_t>(f)];
          worstBefore = std::min(worstBefore,
            Quality(P[static_cast<size_t>(t[0])], P[static_cast<size_t>(t[1])], P[static_cast<size_t>(t[2])]));
        }
      }
      geometryOk = !(worstAfter < worstBefore);
    }
    if (!geometryOk)
    {
      ++report.RefusedGeometry;
      state[static_cast<size_t>(u)].Refused = state[static_cast<size_t>(v)].Refused = 1;
      continue;
    }

    // Collapse v into u.
    for (int e = 0; e < 2; ++e)
    {
      const std::int32_t f = edgeFaces[e];
      faceAlive[static_cast<size_t>(f)] = 0;
      for (std::int32_t w : F[static_cast<size_t>(f)])
      {
        auto& list = vf[static_cast<size_t>(w)];
        list.erase(std::remove(list.begin(), list.end(), f), list.end());
      }
    }
    for (std::int32_t f : vf[static_cast<size_t>(v)])
    {
      for (std::int32_t& w : F[static_cast<size_t>(f)])
      {
        if (w == v)
        {
          w = u;
        }
      }
      vf[static_cast<size_t>(u)].push_back(f);
    }
    vf[static_cast<size_t>(v)].clear();
    vf[static_cast<size_t>(v)].shrink_to_fit();
    state[static_cast<size_t>(v)].Alive = 0;
    P[static_cast<size_t>(u)] = x;
    Q[static_cast<size_t>(u)] += Q[static_cast<size_t>(v)];
    ++state[static_cast<size_t>(u)].Stamp;
    faces -= 2;
    ++report.Collapses;
    report.MaxQuadricError = std::max(report.MaxQuadricError, cost);
    // The edges around u changed cost (u moved, its quadric grew): queue them again. Edges
    // refused earlier next to the change may have become collapsible: retry those too.
    neighbours(u, nbU);
    for (std::int32_t w : nbU)
    {
      push(std::min(u, w), std::max(u, w));
    }
    for (std::int32_t w : nbU)
    {
      if (state[static_cast<size_t>(w)].Refused)
      {
        state[static_cast<size_t>(w)].Refused = 0;
        neighbours(w, nbV);
        for (std::int32_t z : nbV)
        {
          if (z != u)
          {
            push(std::min(w, z), std::max(w, z));
          }
        }
      }
    }
    if (++sinceProgress >= 4096)
    {
      sinceProgress = 0;
      ReportProgress(progress,
        0.1 + 0.85 * std::min(1.0, static_cast<double>(nf - faces) / static_cast<double>(toRemove)));
    }
  }
  report.ReachedTarget = faces <= options.TargetFaces;

  // Compact.
  TriMesh out;
  std::vector<Index> map(static_cast<size_t>(nv), -1);
  out.Triangles.reserve(static_cast<size_t>(faces));
  for (Index f = 0; f < nf; ++f)
  {
    if (!faceAlive[static_cast<size_t>(f)])
    {
      continue;
    }
    Triangle t;
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t w = F[static_cast<size_t>(f)][static_cast<size_t>(c)];
      Index& m = map[static_cast<size_t>(w)];
      if (m < 0)
      {
        m = static_cast<Index>(out.Points.size());
        out.Points.push_back(P[static_cast<size_t>(w)]);
      }
      t[static_cast<size_t>(c)] = m;
    }
    out.Triangles.push_back(t);
  }
  report.OutputFaces = static_cast<Index>(out.Triangles.size());
  if (reportOut)
  {
    *reportOut = report;
  }
  ReportProgress(progress, 1.0);
  return out;
}
}
