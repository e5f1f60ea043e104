// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapConformalTestMeshes.h"

#include "tubemapDiskTopology.h"
#include "tubemapError.h"
#include "tubemapConstants.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <random>

namespace tubemap
{
namespace conformal_test
{
namespace
{
SlicedDisk CutSurfaceOfRevolution(int around, int rings, const std::function<double(double)>& radius,
  const std::function<double(double)>& z)
{
  if (around < 3 || rings < 2)
  {
    throw Error("cut surface: at least 3 vertices around and 2 rings are needed");
  }
  SlicedDisk d;
  const int n = around;
  const int m = rings;
  auto id = [n](int k, int j) { return static_cast<Index>(j) * (n + 1) + k; };
  for (int j = 0; j < m; ++j)
  {
    const double t = static_cast<double>(j) / (m - 1);
    for (int k = 0; k <= n; ++k)
    {
      const double phi = 2.0 * Pi * (k % n) / n;
      d.Mesh.Points.emplace_back(radius(t) * std::cos(phi), radius(t) * std::sin(phi), z(t));
    }
  }
  for (int j = 0; j + 1 < m; ++j)
  {
    for (int k = 0; k < n; ++k)
    {
      d.Mesh.Triangles.push_back({ id(k, j), id(k + 1, j), id(k + 1, j + 1) });
      d.Mesh.Triangles.push_back({ id(k, j), id(k + 1, j + 1), id(k, j + 1) });
    }
  }
  // Counter-clockwise in the (k, j) parameter plane, starting at (n, 0) up the cut copy k = n.
  for (int j = 0; j < m - 1; ++j)
  {
    d.Loop.push_back(id(n, j));
    d.LoopSide.push_back(0);
    d.LoopParameter.push_back(static_cast<double>(j) / (m - 1));
  }
  for (int k = n; k > 0; --k)
  {
    d.Loop.push_back(id(k, m - 1));
    d.LoopSide.push_back(1);
    d.LoopParameter.push_back(static_cast<double>(n - k) / n);
  }
  for (int j = m - 1; j > 0; --j)
  {
    d.Loop.push_back(id(0, j));
    d.LoopSide.push_back(2);
    d.LoopParameter.push_back(static_cast<double>(j) / (m - 1));
  }
  for (int k = 0; k < n; ++k)
  {
    d.Loop.push_back(id(k, 0));
    d.LoopSide.push_back(3);
    d.LoopParameter.push_back(static_cast<double>(k) / n);
  }
  d.Corners = { id(n, 0), id(n, m - 1), id(0, m - 1), id(0, 0) };
  return d;
}

struct Frame
{
  Vec3 C, T, N, B;
};

// Smooth random 3D centerline with rotation-minimizing frames.
std::vector<Frame> Centerline(const TubeShape& s, int samples, std::mt19937& rng)
{
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double ay[3], az[3], py[3], pz[3];
  for (int k = 0; k < 3; ++k)
  {
    ay[k] = (U(rng) - 0.5) / (k + 1);
    az[k] = (U(rng) - 0.5) / (k + 1);
    py[k] = 2 * Pi * U(rng);
    pz[k] = 2 * Pi * U(rng);
  }
  auto point = [&](double t) {
    Vec3 p(s.Length * t, 0, 0);
    for (int k = 0; k < 3; ++k)
    {
      p.y() += s.Bend * s.Length * ay[k] * std::sin(Pi * (k + 1) * t + py[k]);
      p.z() += s.Bend * s.Length * az[k] * std::sin(Pi * (k + 1) * t + pz[k]);
    }
    return p;
  };
  std::vector<Frame> f(samples);
  for (int i = 0; i < samples; ++i)
  {
    const double t = static_cast<double>(i) / (samples - 1);
    const double h = 1e-5;
    f[i].C = point(t);
    f[i].T = (point(t + h) - point(t - h)).normalized();
  }
  Vec3 n = f[0].T.unitOrthogonal();
  for (int i = 0; i < samples; ++i)
  {
    n = (n - n.dot(f[i].T) * f[i].T).normalized();
    f[i].N = n;
    f[i].B = f[i].T.cross(n);
  }
  return f;
}
}

SlicedDisk CutCylinder(int around, int rings, double radius, double length)
{
  return CutSurfaceOfRevolution(
    around, rings, [radius](double) { return radius; }, [length](double t) { return length * t; });
}

SlicedDisk CutFrustum(int around, int rings, double r1, double r2, double height)
{
  return CutSurfaceOfRevolution(
    around, rings, [=](double t) { return r1 + (r2 - r1) * t; },
    [height](double t) { return height * t; });
}

TriMesh CappedTube(const TubeShape& shape, int around, int rings, int capRings, bool gradedCaps)
{
  std::mt19937 rng(shape.Seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const std::vector<Frame> frames = Centerline(shape, rings, rng);
  const double pa = 2 * Pi * U(rng), pb = 2 * Pi * U(rng), pc = 2 * Pi * U(rng);
  const double fa = 1.0 + 2.0 * U(rng);
  auto radius = [&](double t, double phi) {
    double r = 1.0 +
      shape.RadiusVariation *
        (0.5 * std::sin(2 * Pi * fa * t + pa) + 0.3 * std::cos(phi + 2 * Pi * t + pb) +
          0.2 * std::sin(2 * phi + pc));
    r += shape.Folds * std::cos(2 * Pi * 12.0 * t);
    return shape.Radius * std::max(r, 0.3);
  };
  TriMesh mesh;
  mesh.Points.push_back(Vec3::Zero()); // pole 0
  mesh.Points.push_back(Vec3::Zero()); // pole 1
  std::vector<std::vector<Index>> ringIds;
  auto addRing = [&](const Frame& f, double t, double axial, double scale) {
    std::vector<Index> ids;
    for (int k = 0; k < around; ++k)
    {
      const double phi = 2 * Pi * k / around;
      const double r = radius(t, phi);
      const Vec3 p = f.C + axial * r * f.T + scale * r * (std::cos(phi) * f.N + std::sin(phi) * f.B);
      ids.push_back(static_cast<Index>(mesh.Points.size()));
      mesh.Points.push_back(p);
    }
    ringIds.push_back(ids);
  };
  auto capAngle = [&](int i) {
    // Angle from the pole, i = 1 .. capRings (capRings is next to the tube).
    if (gradedCaps)
    {
      return 0.5 * Pi * std::pow(0.6, capRings + 1 - i);
    }
    return 0.5 * Pi * i / (capRings + 1.0);
  };
  for (int i = 1; i <= capRings; ++i)
  {
    const double a = capAngle(i);
    addRing(frames.front(), 0.0, -std::cos(a), std::sin(a));
  }
  for (int j = 0; j < rings; ++j)
  {
    addRing(frames[j], static_cast<double>(j) / (rings - 1), 0.0, 1.0);
  }
  for (int i = capRings; i >= 1; --i)
  {
    const double a = capAngle(i);
    addRing(frames.back(), 1.0, std::cos(a), std::sin(a));
  }
  double r0 = 0, r1 = 0;
  for (int k = 0; k < around; ++k)
  {
    r0 += radius(0.0, 2 * Pi * k / around) / around;
    r1 += radius(1.0, 2 * Pi * k / around) / around;
  }
  mesh.Points[0] = frames.front().C - r0 * frames.front().T;
  mesh.Points[1] = frames.back().C + r1 * frames.back().T;
  for (std::size_t r = 0; r + 1 < ringIds.size(); ++r)
  {
    const auto& a = ringIds[r];
    const auto& b = ringIds[r + 1];
    for (int k = 0; k < around; ++k)
    {
      const int k1 = (k + 1) % around;
      mesh.Triangles.push_back({ a[k], a[k1], b[k1] });
      mesh.Triangles.push_back({ a[k], b[k1], b[k] });
    }
  }
  for (int k = 0; k < around; ++k)
  {
    const int k1 = (k + 1) % around;
    mesh.Triangles.push_back({ ringIds.front()[k1], ringIds.front()[k], 0 });
    mesh.Triangles.push_back({ ringIds.back()[k], ringIds.back()[k1], 1 });
  }
  return mesh;
}

SlicedDisk SliceAlongShortestPath(const TriMesh& closed, Index start, Index end)
{
  const Index nv = static_cast<Index>(closed.Points.size());
  // Dijkstra on the edge graph.
  std::vector<std::vector<std::pair<Index, double>>> adj(nv);
  for (const Triangle& t : closed.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = t[k], b = t[(k + 1) % 3];
      if (a < b)
      {
        const double w = (closed.Points[a] - closed.Points[b]).norm();
        adj[a].push_back({ b, w });
        adj[b].push_back({ a, w });
      }
    }
  }
  std::vector<double> dist(nv, 1e300);
  std::vector<Index> parent(nv, -1);
  using QE = std::pair<double, Index>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE>> pq;
  dist[start] = 0;
  pq.push({ 0.0, start });
  while (!pq.empty())
  {
    const auto [d, v] = pq.top();
    pq.pop();
    if (d > dist[v])
    {
      continue;
    }
    for (const auto& [w, len] : adj[v])
    {
      if (d + len < dist[w])
      {
        dist[w] = d + len;
        parent[w] = v;
        pq.push({ dist[w], w });
      }
    }
  }
  std::vector<Index> path;
  for (Index v = end; v >= 0; v = parent[v])
  {
    path.push_back(v);
  }
  std::reverse(path.begin(), path.end());
  if (path.front() != start || path.size() < 3)
  {
    throw Error("slice: no path of at least 3 vertices");
  }
  const Index m = static_cast<Index>(path.size());
  std::vector<char> onPath(nv, 0);
  for (Index v : path)
  {
    onPath[v] = 1;
  }

  // Remove one face at each end: it contains the end vertex and no other path vertex.
  std::vector<Triangle> faces = closed.Triangles;
  auto removeFaceAt = [&](Index v) {
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const Triangle& t = faces[f];
      int hits = 0;
      bool has = false;
      for (int k = 0; k < 3; ++k)
      {
        hits += onPath[t[k]];
        has = has || t[k] == v;
      }
      if (has && hits == 1)
      {
        faces.erase(faces.begin() + f);
        return;
      }
    }
    throw Error("slice: no face to remove at vertex " + std::to_string(v));
  };
  removeFaceAt(path.front());
  removeFaceAt(path.back());

  std::map<std::pair<Index, Index>, Index> he;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      he[{ faces[f][k], faces[f][(k + 1) % 3] }] = static_cast<Index>(3 * f + k);
    }
  }
  auto origin = [&](Index h) { return faces[h / 3][h % 3]; };
  auto target = [&](Index h) { return faces[h / 3][(h % 3 + 1) % 3]; };
  auto next = [](Index h) { return 3 * (h / 3) + (h % 3 + 1) % 3; };
  auto prev = [](Index h) { return 3 * (h / 3) + (h % 3 + 2) % 3; };
  auto find = [&](Index a, Index b) -> Index {
    auto it = he.find({ a, b });
    return it == he.end() ? -1 : it->second;
  };

  std::vector<std::vector<Index>> leftFaces(m);
  for (Index i = 0; i < m; ++i)
  {
    const Index p = path[i];
    std::size_t guard = 0;
    if (i + 1 < m)
    {
      Index h = find(p, path[i + 1]);
      while (h >= 0 && guard++ < faces.size())
      {
        leftFaces[i].push_back(h / 3);
        const Index pr = prev(h);
        if (i > 0 && origin(pr) == path[i - 1])
        {
          break;
        }
        h = find(p, origin(pr));
      }
    }
    else
    {
      Index h = next(find(path[i - 1], p));
      while (h >= 0 && guard++ < faces.size())
      {
        leftFaces[i].push_back(h / 3);
        const Index t = find(target(h), p);
        h = t >= 0 ? next(t) : -1;
      }
    }
  }
  SlicedDisk d;
  d.Mesh.Points = closed.Points;
  std::vector<Index> dup(m);
  for (Index i = 0; i < m; ++i)
  {
    dup[i] = static_cast<Index>(d.Mesh.Points.size());
    d.Mesh.Points.push_back(closed.Points[path[i]]);
    for (Index f : leftFaces[i])
    {
      for (int k = 0; k < 3; ++k)
      {
        if (faces[f][k] == path[i])
        {
          faces[f][k] = dup[i];
        }
      }
    }
  }
  (void)target;
  d.Mesh.Triangles = faces;
  const DiskTopology topo = BuildDiskTopology(d.Mesh, "sliced test tube");
  std::vector<Index> loop = topo.BoundaryLoop;
  const Index nb = static_cast<Index>(loop.size());
  auto posOf = [&](Index v) {
    return static_cast<Index>(std::find(loop.begin(), loop.end(), v) - loop.begin());
  };
  // Next corner after p0 along the loop decides where side 0 starts.
  const Index a = path.front(), b = path.back(), a2 = dup.front(), b2 = dup.back();
  Index best = nb, nextCorner = -1;
  for (Index c : { a2, b, b2 })
  {
    const Index off = ((posOf(c) - posOf(a)) % nb + nb) % nb;
    if (off < best)
    {
      best = off;
      nextCorner = c;
    }
  }
  if (nextCorner == b)
  {
    d.Corners = { a, b, b2, a2 };
  }
  else
  {
    d.Corners = { a2, b2, b, a };
  }
  std::rotate(loop.begin(), loop.begin() + posOf(d.Corners[0]), loop.end());
  d.Loop = loop;
  // Sides and parameters.
  std::vector<double> pathArc(m, 0.0);
  for (Index i = 1; i < m; ++i)
  {
    pathArc[i] = pathArc[i - 1] + (closed.Points[path[i]] - closed.Points[path[i - 1]]).norm();
  }
  std::map<Index, double> arcOf;
  for (Index i = 0; i < m; ++i)
  {
    arcOf[path[i]] = pathArc[i] / pathArc.back();
    arcOf[dup[i]] = pathArc[i] / pathArc.back();
  }
  int side = -1;
  std::vector<Index> cpos;
  for (Index c : d.Corners)
  {
    cpos.push_back(posOf(c));
  }
  d.LoopSide.resize(nb);
  d.LoopParameter.resize(nb);
  for (int s = 0; s < 4; ++s)
  {
    const Index k0 = cpos[s];
    const Index k1 = s == 3 ? nb : cpos[s + 1];
    double total = 0.0;
    for (Index k = k0; k < k1; ++k)
    {
      total += (d.Mesh.Points[loop[(k + 1) % nb]] - d.Mesh.Points[loop[k]]).norm();
    }
    double acc = 0.0;
    for (Index k = k0; k < k1; ++k)
    {
      d.LoopSide[k] = s;
      d.LoopParameter[k] = (s == 0 || s == 2) ? arcOf.at(loop[k]) : acc / total;
      acc += (d.Mesh.Points[loop[(k + 1) % nb]] - d.Mesh.Points[loop[k]]).norm();
    }
  }
  (void)side;
  return d;
}

namespace
{
struct Skeleton2
{
  std::vector<Vec2> P, N;
  std::vector<double> S;
  Vec2 At(double s, Vec2* normal) const
  {
    const double L = this->S.back();
    const double x = std::clamp(s, 0.0, L) / L * (this->S.size() - 1);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), this->S.size() - 2);
    const double f = x - i;
    if (normal)
    {
      *normal = ((1 - f) * this->N[i] + f * this->N[i + 1]).normalized();
    }
    return (1 - f) * this->P[i] + f * this->P[i + 1];
  }
};

Skeleton2 RandomSkeleton(double length, double maxTurn, double maxHalfWidth, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double a[3], p[3], sum = 0.0, slope = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    a[k] = (U(rng) - 0.5) * 2.0;
    p[k] = 2 * Pi * U(rng);
    sum += std::abs(a[k]);
    slope += std::abs(a[k]) * 2 * Pi * (k + 1) / length;
  }
  // Keep the curvature radius above twice the half-width (offset curves stay regular).
  double turn = maxTurn;
  if (turn / sum * slope * maxHalfWidth > 0.5)
  {
    turn = 0.5 * sum / (slope * maxHalfWidth);
  }
  const int samples = 4001;
  Skeleton2 sk;
  Vec2 pos(0, 0);
  for (int i = 0; i < samples; ++i)
  {
    const double s = length * i / (samples - 1);
    double th = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      th += turn / sum * a[k] * std::sin(2 * Pi * (k + 1) * s / length + p[k]);
    }
    if (i > 0)
    {
      const double ds = length / (samples - 1);
      const Vec2 dir(std::cos(th), std::sin(th));
      pos += ds * dir;
    }
    sk.P.push_back(pos);
    sk.N.push_back(Vec2(-std::sin(th), std::cos(th)));
    sk.S.push_back(s);
  }
  return sk;
}
}

Polyline2 RibbonPolygon(const SlicedDisk& disk, double length, double halfWidth, double maxTurn,
  std::uint32_t seed, double widthVariation, double waves)
{
  const Skeleton2 sk = RandomSkeleton(
    length, maxTurn, 1.3 * halfWidth * std::max(1.0, (1.0 + widthVariation) / 1.25), seed);
  std::mt19937 rng(seed * 7 + 3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double ph = 2 * Pi * U(rng);
  auto width = [&](double s) {
    return halfWidth * (1.0 + widthVariation * std::sin(2 * Pi * waves * s / length + ph));
  };
  auto sidePoint = [&](double frac, double sign) {
    Vec2 n;
    const double s = frac * length;
    const Vec2 c = sk.At(s, &n);
    return Vec2(c + sign * width(s) * n);
  };
  const Vec2 corner[4] = { sidePoint(0, -1), sidePoint(1, -1), sidePoint(1, 1), sidePoint(0, 1) };
  Polyline2 poly(disk.Loop.size());
  for (std::size_t k = 0; k < disk.Loop.size(); ++k)
  {
    const int s = disk.LoopSide[k];
    const double t = disk.LoopParameter[k];
    if (s == 0)
    {
      poly[k] = sidePoint(t, -1);
    }
    else if (s == 2)
    {
      poly[k] = sidePoint(t, 1);
    }
    else
    {
      poly[k] = (1 - t) * corner[s] + t * corner[(s + 1) % 4];
    }
  }
  return poly;
}

Polyline2 WigglyRibbon(double length, double width, int perSide, std::uint32_t seed)
{
  const Skeleton2 sk = RandomSkeleton(length, 0.6, 0.65 * width, seed);
  std::mt19937 rng(seed * 11 + 5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double ph = 2 * Pi * U(rng);
  auto hw = [&](double s) { return 0.5 * width * (1.0 + 0.2 * std::sin(2 * Pi * 3 * s / length + ph)); };
  Polyline2 poly;
  auto side = [&](double s, double sign) {
    Vec2 n;
    const Vec2 c = sk.At(s, &n);
    return Vec2(c + sign * hw(s) * n);
  };
  for (int i = 0; i < perSide; ++i)
  {
    poly.push_back(side(length * i / (perSide - 1), -1));
  }
  for (int i = 1; i <= 2; ++i)
  {
    poly.push_back((1 - i / 3.0) * side(length, -1) + (i / 3.0) * side(length, 1));
  }
  for (int i = perSide - 1; i >= 0; --i)
  {
    poly.push_back(side(length * i / (perSide - 1), 1));
  }
  for (int i = 1; i <= 2; ++i)
  {
    poly.push_back((1 - i / 3.0) * side(0, 1) + (i / 3.0) * side(0, -1));
  }
  return poly;
}

Polyline2 RandomStarPolygon(int n, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<double> ang(n);
  for (int i = 0; i < n; ++i)
  {
    ang[i] = 2 * Pi * (i + 0.8 * U(rng)) / n;
  }
  Polyline2 poly;
  for (int i = 0; i < n; ++i)
  {
    const double r = 0.2 + 0.8 * U(rng);
    poly.emplace_back(r * std::cos(ang[i]), r * std::sin(ang[i]));
  }
  return poly;
}

SlicedDisk RandomSlicedTube(std::uint32_t seed, int around, int rings)
{
  return SliceAlongShortestPath(
    CappedTube(DeformedTube(12.0, 1.0, 0.25, 0.35, 0.12, seed), around, rings, 4), 0, 1);
}
}
}
