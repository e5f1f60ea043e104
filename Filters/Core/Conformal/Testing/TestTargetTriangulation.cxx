// SPDX-License-Identifier: BSD-3-Clause
// Constrained Delaunay triangulation of the target polygon: exactly the polygon, boundary never
// split, constrained Delaunay, no chord left, the stated angle bound away from input features,
// speed on a colon-sized ribbon and on the phantom's own target polygon. (The test polygons of
// the retired Filters/Core/Triangulation helper live here now: combs, spirals, kinked ribbons.)
#include "../../Common/Testing/tubemapLegacyVtkTriangles.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapColonPhantom.h"
#include "tubemapConformalTestMeshes.h"
#include "tubemapDiskTopology.h"
#include "tubemapMapBoundary.h"
#include "tubemapMeshValidation.h"
#include "tubemapMidlineJSON.h"
#include "tubemapSkeletonLayout.h"
#include "tubemapTargetTriangulation.h"
#include "tubemapTopologyRepair.h"
#include "tubemapConstants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <random>

using namespace tubemap;

namespace
{
double PolygonArea(const Polyline2& p)
{
  double a = 0; // relative to p[0]: exact enough far from the origin too
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec2 u = p[i] - p[0];
    const Vec2 v = p[(i + 1) % p.size()] - p[0];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * a;
}

double MinAngleDeg(const Vec3& a3, const Vec3& b3, const Vec3& c3)
{
  const Vec2 p[3] = { a3.head<2>(), b3.head<2>(), c3.head<2>() };
  double best = 180;
  for (int k = 0; k < 3; ++k)
  {
    const Vec2 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
    best = std::min(best,
      std::atan2(std::abs(e1.x() * e2.y() - e1.y() * e2.x()), e1.dot(e2)) * 180 / Pi);
  }
  return best;
}

// Checks everything the contract promises; returns the min angle over triangles with no
// polygon vertex.
double CheckTriangulation(const Polyline2& poly, const TargetTriangulation& r)
{
  const Index n = static_cast<Index>(poly.size());
  const TriMesh& m = r.Mesh;
  EXPECT_EQ(r.BoundaryVertexCount, n);
  for (Index i = 0; i < n; ++i)
  {
    EXPECT_EQ(m.Points[i].head<2>(), poly[i]) << "polygon vertex " << i << " moved";
  }
  // Positive triangles whose total area is the polygon's.
  double area = 0;
  for (const Triangle& t : m.Triangles)
  {
    const Vec3 e1 = m.Points[t[1]] - m.Points[t[0]], e2 = m.Points[t[2]] - m.Points[t[0]];
    const double a = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
    EXPECT_GT(a, 0.0);
    area += a;
  }
  const double polyArea = std::abs(PolygonArea(poly));
  EXPECT_NEAR(area, polyArea, 1e-9 * polyArea);
  // A disk whose boundary loop is exactly the polygon (every polygon edge is a mesh edge, no
  // boundary vertex added): with positive triangles and the same area, nothing lies outside.
  // With SplitBoundary the loop also holds the boundary Steiner points, each exactly on its
  // input edge at its parameter, in order of parameter between the edge's ends.
  const DiskTopology topo = BuildDiskTopology(m, "target mesh");
  std::vector<Index> loop(n);
  for (Index i = 0; i < n; ++i)
  {
    loop[i] = i;
  }
  if (r.BoundarySteinerPoints.empty())
  {
    EXPECT_EQ(r.BoundaryLoop, loop);
  }
  EXPECT_EQ(r.BoundaryLoop.size(), n + r.BoundarySteinerPoints.size());
  EXPECT_EQ(topo.BoundaryLoop.size(), r.BoundaryLoop.size());
  EXPECT_NO_THROW(CheckBoundaryLoop(m, topo, r.BoundaryLoop, "target mesh"));
  std::map<Index, std::pair<Index, double>> onEdge;
  for (const auto& b : r.BoundarySteinerPoints)
  {
    EXPECT_GE(b.Vertex, n);
    EXPECT_GT(b.Parameter, 0.0);
    EXPECT_LT(b.Parameter, 1.0);
    const Vec2 q = (1.0 - b.Parameter) * poly[b.Edge] + b.Parameter * poly[(b.Edge + 1) % n];
    EXPECT_EQ(m.Points[b.Vertex].head<2>(), q) << "boundary Steiner point " << b.Vertex;
    onEdge[b.Vertex] = { b.Edge, b.Parameter };
  }
  for (std::size_t k = 0; k < r.BoundaryLoop.size(); ++k)
  {
    const Index v = r.BoundaryLoop[k], w = r.BoundaryLoop[(k + 1) % r.BoundaryLoop.size()];
    if (v >= n && w >= n)
    {
      EXPECT_EQ(onEdge[v].first, onEdge[w].first);
      EXPECT_LT(onEdge[v].second, onEdge[w].second);
    }
    else if (v >= n)
    {
      EXPECT_EQ((onEdge[v].first + 1) % n, w);
    }
    else if (w >= n)
    {
      EXPECT_EQ(onEdge[w].first, v);
    }
    else
    {
      EXPECT_EQ((v + 1) % n, w);
    }
  }
  // Constrained Delaunay: every interior edge is locally Delaunay (long double, relative tol).
  Index nonDelaunay = 0;
  for (Index h = 0; h < 3 * static_cast<Index>(m.Triangles.size()); ++h)
  {
    const Index tw = topo.Twin[h];
    if (tw < h)
    {
      continue;
    }
    const Triangle& t = m.Triangles[h / 3];
    const Index d = m.Triangles[tw / 3][(tw % 3 + 2) % 3];
    using LD = long double;
    const Vec3 &a = m.Points[t[0]], &b = m.Points[t[1]], &c = m.Points[t[2]], &q = m.Points[d];
    const LD adx = a.x() - q.x(), ady = a.y() - q.y(), bdx = b.x() - q.x(), bdy = b.y() - q.y();
    const LD cdx = c.x() - q.x(), cdy = c.y() - q.y();
    const LD det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
      (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
    const LD scale = (adx * adx + ady * ady + bdx * bdx + bdy * bdy + cdx * cdx + cdy * cdy);
    if (det > 1e-12L * scale * scale)
    {
      ++nonDelaunay;
    }
  }
  EXPECT_EQ(nonDelaunay, 0);
  // Vertices within one edge of the boundary.
  std::vector<char> nearBoundary(m.Points.size(), 0);
  for (const Triangle& t : m.Triangles)
  {
    if (t[0] < n || t[1] < n || t[2] < n)
    {
      nearBoundary[t[0]] = nearBoundary[t[1]] = nearBoundary[t[2]] = 1;
    }
  }
  double minInterior = 180, minAway = 180;
  for (const Triangle& t : m.Triangles)
  {
    const double a = MinAngleDeg(m.Points[t[0]], m.Points[t[1]], m.Points[t[2]]);
    if (t[0] >= n && t[1] >= n && t[2] >= n)
    {
      minInterior = std::min(minInterior, a);
    }
    if (!nearBoundary[t[0]] && !nearBoundary[t[1]] && !nearBoundary[t[2]])
    {
      minAway = std::min(minAway, a);
    }
  }
  std::printf("  min angle %.2f, without polygon vertex %.2f, two rings from the boundary %.2f\n",
    r.MinAngleDegrees, minInterior, minAway);
  return minAway;
}

// No interior edge joins two boundary vertices (SplitChords' promise).
Index CountChords(const TargetTriangulation& r)
{
  std::vector<char> onBoundary(r.Mesh.Points.size(), 0);
  for (Index v : r.BoundaryLoop)
  {
    onBoundary[v] = 1;
  }
  const DiskTopology topo = BuildDiskTopology(r.Mesh);
  Index chords = 0;
  for (Index h = 0; h < 3 * static_cast<Index>(r.Mesh.Triangles.size()); ++h)
  {
    if (topo.Twin[h] > h && onBoundary[DiskTopology::Origin(r.Mesh, h)] &&
      onBoundary[DiskTopology::Target(r.Mesh, h)])
    {
      ++chords;
    }
  }
  return chords;
}

// The header's definition of the input features, recomputed by brute force (independently of
// the library's grids): returns the smallest angle over triangles with no vertex within 2 H_f
// of a feature vertex f, and checks the library's feature list and figures against it.
std::vector<char> ExemptVertices(const Polyline2& poly, const TargetTriangulation& r,
  const TargetTriangulationOptions& o)
{
  const Index n = static_cast<Index>(poly.size());
  const double orient = PolygonArea(poly) > 0 ? 1.0 : -1.0;
  std::vector<Index> features;
  std::vector<double> radius;
  for (Index i = 0; i < n; ++i)
  {
    const Index ip = (i + n - 1) % n, in = (i + 1) % n;
    const double l0 = (poly[i] - poly[ip]).norm(), l1 = (poly[in] - poly[i]).norm();
    const double h = std::max(l0, l1);
    const Vec2 e0 = poly[ip] - poly[i], e1 = poly[in] - poly[i];
    // Interior angle: turn from e1 to e0 counter-clockwise (for a counter-clockwise polygon).
    double a = std::atan2(orient * (e1.x() * e0.y() - e1.y() * e0.x()), e1.dot(e0));
    if (a < 0)
    {
      a += 2 * Pi;
    }
    bool feature = a * 180 / Pi < o.FeatureAngleDegrees || h > o.FeatureEdgeRatio * std::min(l0, l1);
    for (Index j = 0; j < n && !feature; ++j)
    {
      if (j == i || j == ip || j == in || (j + 1) % n == ip)
      {
        continue;
      }
      const Vec2 ab = poly[(j + 1) % n] - poly[j];
      const double t = std::clamp((poly[i] - poly[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      feature = (poly[j] + t * ab - poly[i]).norm() < o.FeatureNeckFactor * h;
    }
    if (feature)
    {
      features.push_back(i);
      radius.push_back(2 * h);
    }
  }
  EXPECT_EQ(features, r.FeatureVertices);
  const TriMesh& m = r.Mesh;
  std::vector<char> exempt(m.Points.size(), 0);
  for (std::size_t v = 0; v < m.Points.size(); ++v)
  {
    for (std::size_t k = 0; k < features.size() && !exempt[v]; ++k)
    {
      exempt[v] = (m.Points[v].head<2>() - poly[features[k]]).norm() <= radius[k];
    }
  }
  return exempt;
}

double MinAngleAwayFromFeatures(const Polyline2& poly, const TargetTriangulation& r,
  const TargetTriangulationOptions& o = {})
{
  const std::vector<char> exempt = ExemptVertices(poly, r, o);
  const TriMesh& m = r.Mesh;
  double best = 180;
  Index exemptTriangles = 0;
  for (const Triangle& t : m.Triangles)
  {
    if (exempt[t[0]] || exempt[t[1]] || exempt[t[2]])
    {
      ++exemptTriangles;
      continue;
    }
    best = std::min(best, MinAngleDeg(m.Points[t[0]], m.Points[t[1]], m.Points[t[2]]));
  }
  EXPECT_EQ(exemptTriangles, r.ExemptTriangles);
  EXPECT_NEAR(best, r.MinAngleAwayFromFeaturesDegrees, 1e-9);
  return best;
}

// Non-exempt triangles below `bound` that are NOT on an encroached fixed boundary edge, i.e. not
// a boundary edge ab (consecutive polygon vertices) whose third vertex sees ab under an angle in
// [90, 120) degrees: inside ab's diametral circle, outside its 120-degree lens (why those
// remain: the test PhantomTargetPolygon). Each encroached-edge triangle is printed.
Index BadTrianglesOffEncroachedEdges(const Polyline2& poly, const TargetTriangulation& r,
  const TargetTriangulationOptions& o, double bound, const char* name)
{
  const std::vector<char> exempt = ExemptVertices(poly, r, o);
  const Index n = static_cast<Index>(poly.size());
  const TriMesh& m = r.Mesh;
  Index other = 0;
  for (const Triangle& t : m.Triangles)
  {
    const double angle = MinAngleDeg(m.Points[t[0]], m.Points[t[1]], m.Points[t[2]]);
    if (exempt[t[0]] || exempt[t[1]] || exempt[t[2]] || angle >= bound)
    {
      continue;
    }
    bool encroached = false;
    for (int k = 0; k < 3 && !encroached; ++k)
    {
      const Index a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (a >= n || b >= n || (b != (a + 1) % n && a != (b + 1) % n))
      {
        continue;
      }
      const Vec2 ca = (m.Points[a] - m.Points[c]).head<2>(), cb = (m.Points[b] - m.Points[c]).head<2>();
      const double apex =
        std::atan2(std::abs(ca.x() * cb.y() - ca.y() * cb.x()), ca.dot(cb)) * 180 / Pi;
      encroached = apex >= 90.0 && apex < 120.0;
      if (encroached)
      {
        std::printf("%s: %.2f degrees on boundary edge %lld-%lld (%.2f mm), apex %lld at %.1f "
                    "degrees, %.2f mm from the nearer end\n",
          name, angle, static_cast<long long>(a), static_cast<long long>(b),
          (m.Points[a] - m.Points[b]).norm(), static_cast<long long>(c), apex,
          std::min(ca.norm(), cb.norm()));
      }
    }
    other += encroached ? 0 : 1;
  }
  return other;
}

// --- Test polygons (from the retired Triangulation helper's tests) ---------------------------

// A comb: a base bar with `teeth` thin vertical teeth, counter-clockwise.
Polyline2 Comb(int teeth, double toothWidth, double gap, double toothHeight)
{
  Polyline2 p;
  const double pitch = toothWidth + gap;
  const double width = teeth * pitch - gap;
  p.emplace_back(0, -5);
  p.emplace_back(width, -5);
  for (int t = teeth - 1; t >= 0; --t)
  {
    const double x0 = t * pitch, x1 = x0 + toothWidth;
    p.emplace_back(x1, toothHeight);
    p.emplace_back(x0, toothHeight);
    if (t > 0)
    {
      p.emplace_back(x0, 0);
      p.emplace_back(x0 - gap, 0);
    }
  }
  return p;
}

// A thick Archimedean spiral arm: `turns` turns, arm width `w`, points every ~step mm.
Polyline2 Spiral(double turns, double pitch, double w, double step)
{
  Polyline2 outer, inner;
  const double a0 = 2 * Pi; // start one turn out so the arm never meets the centre
  const double a1 = a0 + 2 * Pi * turns;
  for (double a = a0; a <= a1;)
  {
    const double r = pitch * a / (2 * Pi);
    outer.emplace_back((r + 0.5 * w) * std::cos(a), (r + 0.5 * w) * std::sin(a));
    inner.emplace_back((r - 0.5 * w) * std::cos(a), (r - 0.5 * w) * std::sin(a));
    a += step / r;
  }
  Polyline2 p = outer;
  p.insert(p.end(), inner.rbegin(), inner.rend());
  return p;
}

// A ribbon of the phantom's kind: length x width around a smooth random curve with one sharp
// bend (heading turns by bendDegrees over ~30 mm) where it narrows to 40 % (a near-pinch), n
// boundary points in all (sides and end caps), counter-clockwise.
Polyline2 Ribbon(double length, double width, int n, unsigned seed, double bendDegrees = 100.0)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double amp[3], lam[3], phase[3];
  for (int k = 0; k < 3; ++k)
  {
    amp[k] = 0.15 + 0.15 * u01(gen);
    lam[k] = 200.0 + 500.0 * u01(gen);
    phase[k] = 2 * Pi * u01(gen);
  }
  const double sBend = length * (0.4 + 0.2 * u01(gen));
  const double bend = bendDegrees * Pi / 180.0;
  const auto heading = [&](double s) {
    double h = 0.5 * bend * (1.0 + std::tanh((s - sBend) / 15.0));
    for (int k = 0; k < 3; ++k)
    {
      h += amp[k] * std::sin(2 * Pi * s / lam[k] + phase[k]);
    }
    return h;
  };
  const auto halfWidth = [&](double s) {
    const double d = (s - sBend) / 40.0;
    return 0.5 * width * (1.0 - 0.6 * std::exp(-d * d));
  };
  const double ds = 0.05;
  const int steps = static_cast<int>(std::ceil(length / ds));
  std::vector<Vec2> c(steps + 1);
  c[0] = Vec2(0, 0);
  for (int i = 0; i < steps; ++i)
  {
    const double h = heading((i + 0.5) * ds);
    c[i + 1] = c[i] + ds * Vec2(std::cos(h), std::sin(h));
  }
  const auto at = [&](double s, double side) {
    const double f = std::min(std::max(s / ds, 0.0), static_cast<double>(steps));
    const int i = std::min(static_cast<int>(f), steps - 1);
    const Vec2 pc = c[i] + (f - i) * (c[i + 1] - c[i]);
    const double h = heading(s);
    return Vec2(pc + side * halfWidth(s) * Vec2(-std::sin(h), std::cos(h)));
  };
  const double step = (2 * length + 2 * width) / n;
  const int cap = std::max(1, static_cast<int>(std::round(width / step)));
  const int side = (n - 2 * cap) / 2;
  const int side2 = n - 2 * cap - side;
  Polyline2 p;
  for (int k = 0; k < side; ++k)
  {
    p.push_back(at(length * k / side, -1.0));
  }
  for (int k = 0; k < cap; ++k)
  {
    p.push_back(at(length, -1.0 + 2.0 * k / cap));
  }
  for (int k = 0; k < side2; ++k)
  {
    p.push_back(at(length * (1.0 - static_cast<double>(k) / side2), 1.0));
  }
  for (int k = 0; k < cap; ++k)
  {
    p.push_back(at(0.0, 1.0 - 2.0 * k / cap));
  }
  return p;
}

// Pushes boundary point i of a counter-clockwise polygon outward by `height` (a spike).
void PushOutward(Polyline2& p, std::size_t i, double height)
{
  const std::size_t n = p.size();
  const Vec2 chord = p[(i + 1) % n] - p[(i + n - 1) % n];
  p[i] += height * Vec2(chord.y(), -chord.x()).normalized();
}

// Star-shaped around the origin with random radii in [rmin, rmax].
Polyline2 RandomStar(int n, double rmin, double rmax, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ur(rmin, rmax);
  Polyline2 p;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * Pi * k / n;
    const double r = ur(gen);
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// Splits every edge longer than maxEdge into equal pieces no longer than maxEdge.
Polyline2 Subdivide(const Polyline2& p, double maxEdge)
{
  Polyline2 out;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / maxEdge)));
    for (int j = 0; j < k; ++j)
    {
      out.push_back(a + (b - a) * (static_cast<double>(j) / k));
    }
  }
  return out;
}

// Everything the header promises, for one polygon: the contract, no chords, and the angle bound
// (20 degrees unless given) away from the input features. Returns the result.
TargetTriangulation CheckQuality(const Polyline2& poly, const char* name,
  TargetTriangulationOptions o = {}, double bound = 20.0, Index allowedBadAway = 0)
{
  const TargetTriangulation r = TriangulateTargetPolygon(poly, o);
  CheckTriangulation(poly, r);
  EXPECT_EQ(CountChords(r), 0) << name;
  const double away = MinAngleAwayFromFeatures(poly, r, o);
  std::printf("%s: %zu points, %zu triangles, %zu feature vertices, %lld exempt triangles, "
              "min angle %.2f over all, %.2f away from features, %.1f ms\n",
    name, poly.size(), r.Mesh.Triangles.size(), r.FeatureVertices.size(),
    static_cast<long long>(r.ExemptTriangles), r.MinAngleDegrees, away, 1e3 * r.Seconds);
  if (allowedBadAway == 0)
  {
    EXPECT_GE(away, bound) << name;
  }
  EXPECT_LE(r.BadTrianglesAwayFromFeatures, allowedBadAway) << name;
  return r;
}
}

TEST(ConformalTargetTriangulation, ColonSizedWigglyRibbon)
{
  // 1400 x 30 mm, 1000 points per long side (2004 in all), like the paper's target domain.
  const Polyline2 poly = conformal_test::WigglyRibbon(1400.0, 30.0, 1000, 7);
  TargetTriangulationOptions opt;
  opt.MaxEdgeLength = 3.0;
  const auto t0 = std::chrono::steady_clock::now();
  const TargetTriangulation r = TriangulateTargetPolygon(poly, opt);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double minInterior = CheckTriangulation(poly, r);
  std::printf("ribbon: %zu triangles, %lld Steiner points, min angle %.2f (two rings in %.2f), "
              "%lld below 20 deg, %.3f s\n",
    r.Mesh.Triangles.size(), static_cast<long long>(r.SteinerPoints), r.MinAngleDegrees,
    minInterior, static_cast<long long>(r.BadTriangles), sec);
  EXPECT_GE(minInterior, 20.0);
  EXPECT_LT(r.BadTriangles, static_cast<Index>(r.Mesh.Triangles.size() / 200));
  // Timing is printed only: speed is the benchmarks' job, not a unit test's (issue 20).
}

TEST(ConformalTargetTriangulation, RandomStarPolygons)
{
  for (std::uint32_t seed = 1; seed <= 20; ++seed)
  {
    const Polyline2 poly = conformal_test::RandomStarPolygon(100 + 20 * seed, seed);
    const TargetTriangulation r = TriangulateTargetPolygon(poly);
    const double minInterior = CheckTriangulation(poly, r);
    EXPECT_GE(minInterior, 20.0) << "seed " << seed;
  }
}

TEST(ConformalTargetTriangulation, ClockwisePolygonGivesCounterClockwiseTriangles)
{
  Polyline2 poly = conformal_test::WigglyRibbon(100.0, 10.0, 40, 3);
  std::reverse(poly.begin(), poly.end());
  const TargetTriangulation r = TriangulateTargetPolygon(poly);
  EXPECT_EQ(r.PolygonOrientation, -1);
  CheckTriangulation(poly, r);
}

TEST(ConformalTargetTriangulation, NoRefinementIsPlainConstrainedDelaunay)
{
  const Polyline2 poly = conformal_test::RandomStarPolygon(300, 99);
  TargetTriangulationOptions opt;
  opt.MinAngleDegrees = 0;
  opt.SplitChords = false;
  const TargetTriangulation r = TriangulateTargetPolygon(poly, opt);
  EXPECT_EQ(r.SteinerPoints, 0);
  EXPECT_EQ(r.Mesh.Triangles.size(), poly.size() - 2);
  CheckTriangulation(poly, r);
}

TEST(ConformalTargetTriangulation, ChordsAreSplit)
{
  // A convex polygon: without Steiner points every interior edge would be a chord.
  Polyline2 poly;
  for (int i = 0; i < 12; ++i)
  {
    poly.emplace_back(std::cos(2 * Pi * i / 12), std::sin(2 * Pi * i / 12));
  }
  TargetTriangulationOptions opt;
  opt.MinAngleDegrees = 0;
  const TargetTriangulation r = TriangulateTargetPolygon(poly, opt);
  CheckTriangulation(poly, r);
  const DiskTopology topo = BuildDiskTopology(r.Mesh);
  for (Index h = 0; h < 3 * static_cast<Index>(r.Mesh.Triangles.size()); ++h)
  {
    if (topo.Twin[h] >= 0)
    {
      EXPECT_FALSE(DiskTopology::Origin(r.Mesh, h) < 12 && DiskTopology::Target(r.Mesh, h) < 12)
        << "chord left between two polygon vertices";
    }
  }
}

TEST(ConformalTargetTriangulation, BadInputIsRefused)
{
  auto message = [](const Polyline2& p) {
    return testsupport::ErrorMessage([&] { TriangulateTargetPolygon(p); });
  };
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0) }).find("at least 3"), std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1) }).find("not simple"),
    std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1) }).find("coincide"),
    std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0), Vec2(2, 0) }).find("not simple"), std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0), Vec2(std::nan(""), 1) }).find("non-finite"),
    std::string::npos);
  TargetTriangulationOptions bad;
  bad.FeatureEdgeRatio = 0.5;
  EXPECT_THROW(TriangulateTargetPolygon({ Vec2(0, 0), Vec2(1, 0), Vec2(0, 1) }, bad), Error);
  bad = {};
  bad.FeatureNeckFactor = std::nan("");
  EXPECT_THROW(TriangulateTargetPolygon({ Vec2(0, 0), Vec2(1, 0), Vec2(0, 1) }, bad), Error);
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(message({ Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(1, 0), Vec2(0, 2) }).find("not simple"),
    std::string::npos);
}

TEST(ConformalTargetTriangulation, LongThinRibbonsReachTheBoundAwayFromFeatures)
{
  // 1400 mm ribbons 30 and 10 mm wide (vtkDelaunay2D fails on such polygons), with a bend that
  // narrows them to 40 %, and the pipeline's size bound (2 x the mean boundary edge).
  for (const auto& [width, seed] : { std::pair<double, unsigned>(30.0, 7u), { 10.0, 3u }, { 30.0, 2u } })
  {
    const Polyline2 p = Ribbon(1400.0, width, 2000, seed);
    TargetTriangulationOptions o;
    o.MaxEdgeLength = 2.0 * 2.0 * (1400.0 + width) / 2000;
    CheckQuality(p, width > 20 ? "ribbon 1400 x 30" : "ribbon 1400 x 10", o);
  }
}

TEST(ConformalTargetTriangulation, HigherBoundOnARibbon)
{
  TargetTriangulationOptions o;
  o.MinAngleDegrees = 28.0;
  CheckQuality(Ribbon(1400.0, 30.0, 2000, 2u), "ribbon, 28 degrees", o, 28.0);
}

TEST(ConformalTargetTriangulation, KinkedRibbonSpikesAreExemptFeatures)
{
  // Spikes of 2, 5 and 15 mm on 1.4 mm spacing: interior angles of about 70, 31 and 11 degrees.
  Polyline2 p = Ribbon(1400.0, 30.0, 2000, 9u);
  PushOutward(p, 300, 5.0);
  PushOutward(p, 700, 15.0);
  PushOutward(p, 1500, 2.0);
  const TargetTriangulation r = CheckQuality(p, "kinked ribbon");
  for (Index spike : { 300, 700 })
  {
    EXPECT_TRUE(std::find(r.FeatureVertices.begin(), r.FeatureVertices.end(), spike) !=
      r.FeatureVertices.end()) << "spike " << spike << " is a sharp input corner";
  }
  // The 11 degree spike forces an angle of at most 11 degrees: over all triangles the bound
  // cannot hold, and the result says so.
  EXPECT_LT(r.MinAngleDegrees, 12.0);
}

TEST(ConformalTargetTriangulation, CombsWithManyShortBoundaryEdges)
{
  // Teeth 2 mm wide with 1 mm gaps, 15 mm tall; raw (15 mm edges beside 1-2 mm ones: every
  // corner is a feature) and subdivided every 0.5 mm (corners of 90 and 270 degrees only).
  const Polyline2 raw = Comb(20, 2.0, 1.0, 15.0);
  CheckQuality(raw, "comb, raw");
  CheckQuality(Subdivide(raw, 0.5), "comb, 0.5 mm");
  TargetTriangulationOptions o;
  o.MinAngleDegrees = 28.0;
  CheckQuality(Subdivide(raw, 0.5), "comb, 0.5 mm, 28 degrees", o, 28.0);
}

TEST(ConformalTargetTriangulation, Spirals)
{
  // Raw: 5 mm end caps beside 1 mm side edges (features); subdivided caps.
  CheckQuality(Spiral(3.0, 12.0, 5.0, 1.0), "spiral, raw");
  CheckQuality(Subdivide(Spiral(3.0, 12.0, 5.0, 1.0), 2.0), "spiral, subdivided");
  CheckQuality(Spiral(6.0, 4.0, 2.5, 0.7), "tight spiral");
}

TEST(ConformalTargetTriangulation, RandomStarsAwayFromFeatures)
{
  for (unsigned seed = 1; seed <= 8; ++seed)
  {
    // Spiky stars: nearly every vertex is a feature (sharp or abrupt), the contract still holds.
    const std::string name = "random star " + std::to_string(seed);
    CheckQuality(conformal_test::RandomStarPolygon(100 + 20 * static_cast<int>(seed), seed), name.c_str());
    // Gentler stars sampled every <= 1 mm: few features, the bound holds away from them.
    const std::string gentle = "gentle star " + std::to_string(seed);
    CheckQuality(Subdivide(RandomStar(10 + 3 * static_cast<int>(seed), 12.0, 30.0, seed), 1.0), gentle.c_str());
  }
}

TEST(ConformalTargetTriangulation, FarFromOriginAndTinyScale)
{
  // Exact predicates decide the near-degenerate cases that a shift or a scale creates.
  Polyline2 far = Ribbon(400.0, 20.0, 600, 4u);
  for (Vec2& q : far)
  {
    q += Vec2(1e6, -2e6);
  }
  CheckQuality(far, "ribbon at 1e6 mm");
  Polyline2 tiny = Subdivide(Comb(3, 2.0, 1.0, 6.0), 0.5);
  for (Vec2& q : tiny)
  {
    q *= 1e-6;
  }
  CheckQuality(tiny, "comb at 1e-6 scale");
}

TEST(ConformalTargetTriangulation, ProgressIsMonotoneAndAbortStops)
{
  const Polyline2 p = Ribbon(1400.0, 30.0, 1000, 3u);
  double last = -1;
  bool monotone = true;
  TriangulateTargetPolygon(p, {}, [&](double f) {
    monotone = monotone && f >= last && f <= 1.0;
    last = f;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.0);
  EXPECT_THROW(TriangulateTargetPolygon(p, {}, [](double f) { return f < 0.05; }), Aborted);
}

namespace
{
// A phantom's S2 boundary, built as the pipeline builds it (paper 3 and 4.4); empty, with a
// test failure naming the stage, when an upstream part fails (issue 20: never a silent skip,
// even though the skeleton and surface parts have their own tests).
Polyline2 PhantomTargetPolygon(std::uint64_t seed)
{
  try
  {
    PhantomParameters p;
    p.Seed = seed;
    const ColonPhantom phantom(p);
    TriMesh closed = ValidateMesh(phantom.Surface()).Mesh;
    const TopologyRepair repair = RepairTopology(closed);
    if (repair.Changed)
    {
      closed = repair.Mesh;
    }
    const SkeletonLayoutResult layout = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius());
    return ComputeMapBoundary(closed, layout.Resampled.Points, layout.Final.Points).Boundary.Points;
  }
  catch (const Error& e)
  {
    ADD_FAILURE() << "the phantom's S2 boundary (seed " << seed << ") could not be built: " << e.what();
  }
  return {};
}

// The pipeline's options (20 degrees, size bound 2 x the mean boundary edge).
TargetTriangulationOptions PipelineOptions(const Polyline2& poly)
{
  double perimeter = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    perimeter += (poly[(i + 1) % poly.size()] - poly[i]).norm();
  }
  TargetTriangulationOptions o;
  o.MaxEdgeLength = 2.0 * perimeter / static_cast<double>(poly.size());
  return o;
}
}

TEST(ConformalTargetTriangulation, PhantomTargetPolygon)
{
  // The default phantom's S2 boundary with the pipeline's options.
  const Polyline2 poly = PhantomTargetPolygon(PhantomParameters().Seed);
  ASSERT_FALSE(poly.empty());
  TargetTriangulationOptions o = PipelineOptions(poly);
  double best = 1e9;
  TargetTriangulation r;
  for (int k = 0; k < 3; ++k)
  {
    // The bound, derived (issue 20; it replaces a 15-degree / 1-in-2000 allowance fitted to one
    // polygon). With the boundary fixed (SplitBoundary off, the pipeline's setting), once a
    // vertex c lies inside the diametral circle of a boundary edge ab (c sees ab under >= 90
    // degrees), the triangle on ab keeps an apex angle >= 90 whatever the interior refinement
    // inserts: a vertex that replaces c as the apex lies inside the circumcircle of abc on c's
    // side, so sees ab under a still larger angle, and no vertex is ever removed. The
    // refinement inserts nothing inside ab's 120-degree lens (header, step 3; asserted here
    // too), so the apex angle stays in [90, 120). The
    // two other angles then sum to 60-90 degrees and nothing in the rules keeps the smaller
    // above 20 (an apex near a or b makes it as small as that distance): such triangles have no
    // derivable floor. Every other non-exempt triangle must reach 20 degrees, and that is what
    // is asserted, with no count or floor for the encroached-edge ones (printed). Measured at
    // 1072a94 on phantom seeds 1-30: 44 such triangles, 0-5 a polygon, 16.2-19.6 degrees, apex
    // 110-119 degrees at 1.3-1.7 mm from a polygon vertex, on nearly straight stretches of 3-4.5
    // mm edges; none of any other kind. SplitBoundary removes them (below).
    r = CheckQuality(poly, "phantom S2", o, 20.0, static_cast<Index>(poly.size()));
    EXPECT_EQ(BadTrianglesOffEncroachedEdges(poly, r, o, 20.0, "phantom S2"), 0);
    best = std::min(best, r.Seconds);
  }
  std::printf("phantom S2: best of 3 %.1f ms, %lld Steiner points, %lld triangles below 20 "
              "degrees, %lld of them away from features\n",
    1e3 * best, static_cast<long long>(r.SteinerPoints), static_cast<long long>(r.BadTriangles),
    static_cast<long long>(r.BadTrianglesAwayFromFeatures));
  // Timing printed only (about 20-40 ms in Release on one core): speed is the benchmarks' job.
  // With boundary Steiner points (option): measured >= 20.0 degrees over all triangles where
  // the polygon has no corner below 60 degrees, and >= 20.0 away from the features where it has
  // (the spacing work in progress on 2026-12-14 made corners of 8.5, 33 and 35 degrees).
  o.SplitBoundary = true;
  const TargetTriangulation s = TriangulateTargetPolygon(poly, o);
  CheckTriangulation(poly, s);
  EXPECT_EQ(CountChords(s), 0);
  std::printf("phantom S2 with SplitBoundary: %zu boundary Steiner points, min angle %.2f over "
              "all, %lld below 20 degrees, %.1f ms\n",
    s.BoundarySteinerPoints.size(), s.MinAngleDegrees, static_cast<long long>(s.BadTriangles),
    1e3 * s.Seconds);
  EXPECT_GE(MinAngleAwayFromFeatures(poly, s, o), 20.0);
  EXPECT_EQ(s.BadTrianglesAwayFromFeatures, 0);
}

TEST(ConformalTargetTriangulation, PhantomSeedsBadTrianglesOnlyOnEncroachedEdges)
{
  // The default phantom (seed 1) has no encroached-edge triangle at present; seeds 2, 4 and 6
  // have 2, 4 and 1 (16.2-17.8 degrees at 1072a94), so the derived bound of
  // PhantomTargetPolygon is exercised where it matters.
  for (std::uint64_t seed : { 2, 4, 6 })
  {
    const Polyline2 poly = PhantomTargetPolygon(seed);
    ASSERT_FALSE(poly.empty());
    const TargetTriangulationOptions o = PipelineOptions(poly);
    const std::string name = "phantom seed " + std::to_string(seed) + " S2";
    const TargetTriangulation r = CheckQuality(poly, name.c_str(), o, 20.0, static_cast<Index>(poly.size()));
    EXPECT_EQ(BadTrianglesOffEncroachedEdges(poly, r, o, 20.0, name.c_str()), 0) << name;
  }
}

TEST(ConformalTargetTriangulation, SplitBoundaryReachesTheBoundOverAllTriangles)
{
  // Ruppert with boundary Steiner points (option, off by default): the bound holds over ALL
  // triangles where no input angle is below 60 degrees, and away from the sharper ones.
  TargetTriangulationOptions o;
  o.SplitBoundary = true;
  Polyline2 clockwise = Ribbon(300.0, 20.0, 400, 5u);
  std::reverse(clockwise.begin(), clockwise.end());
  const std::vector<std::pair<std::string, Polyline2>> polygons = {
    { "ribbon 1400 x 30", Ribbon(1400.0, 30.0, 2000, 7u) },
    { "ribbon 1400 x 10", Ribbon(1400.0, 10.0, 2000, 3u) }, { "raw comb", Comb(20, 2.0, 1.0, 15.0) },
    { "raw spiral", Spiral(3.0, 12.0, 5.0, 1.0) }, { "clockwise ribbon", clockwise }
  };
  for (const auto& [name, poly] : polygons)
  {
    const TargetTriangulation r = TriangulateTargetPolygon(poly, o);
    CheckTriangulation(poly, r);
    std::printf("split boundary, %s: %zu boundary Steiner points, min angle %.2f over all\n",
      name.c_str(), r.BoundarySteinerPoints.size(), r.MinAngleDegrees);
    EXPECT_GE(r.MinAngleDegrees, 20.0) << name;
    EXPECT_EQ(r.BadTriangles, 0) << name;
    EXPECT_EQ(CountChords(r), 0) << name;
  }
  Polyline2 kinked = Ribbon(1400.0, 30.0, 2000, 9u);
  PushOutward(kinked, 300, 5.0);
  PushOutward(kinked, 700, 15.0);
  const TargetTriangulation r = TriangulateTargetPolygon(kinked, o);
  CheckTriangulation(kinked, r);
  EXPECT_GE(MinAngleAwayFromFeatures(kinked, r, o), 20.0);
  // Refused options.
  o.MinBoundarySplitFraction = 0.0;
  EXPECT_THROW(TriangulateTargetPolygon(kinked, o), Error);
}

namespace
{
TriMesh ReadVtkTriangles(const std::string& path)
{
  TriMesh m;
  if (!test_support::ReadLegacyVtkTriangles(path, m))
  {
    throw Error("cannot read the triangles of " + path);
  }
  return m;
}

}

TEST(ConformalTargetTriangulation, RealColonTargetDomain)
{
  // The real GCA colon's S2 boundary (shared data), built by the skeleton and surface parts as
  // the retired Triangulation helper's test did: the contract, no chords, and the bound away
  // from the input features (its necks are features), default and with SplitBoundary.
  const std::string mesh = std::string(TUBEMAP_DATA_DIR) + "/gca-colon/large_intestine_20k.vtk";
  const std::string midlinePath = std::string(TUBEMAP_DATA_DIR) + "/gca-colon/large_intestine_path.json";
  if (!std::ifstream(mesh) || !std::ifstream(midlinePath))
  {
    GTEST_SKIP() << "shared data gca-colon/large_intestine_20k.vtk or its midline is absent";
  }
  Polyline2 s2;
  try
  {
    const TriMesh closed = RepairTopology(ValidateMesh(ReadVtkTriangles(mesh)).Mesh).Mesh;
    const Polyline3 midline = ReadMidlineJSON(midlinePath).Points;
    const Polyline3 centerline = ComputeSkeletonLayout(midline, {}).Resampled.Points;
    const SlicedSurface sliced = SliceSurface(closed, centerline);
    const SkeletalCorrespondence corr = ComputeSkeletalCorrespondence(sliced, centerline);
    const SkeletonRadius radius = ComputeSkeletonRadius(sliced, corr, centerline);
    const SkeletonLayoutResult layout =
      ComputeSkeletonLayout(midline, test_support::RadiusAtInputPoints(midline, radius.Radius));
    s2 = PlaceBoundary(layout.Final.Points, radius.Radius, MakeBoundaryLoopInput(sliced, corr)).Points;
  }
  catch (const Error& e)
  {
    FAIL() << "the real colon's S2 boundary could not be built: " << e.what();
  }
  ASSERT_GE(s2.size(), 100u);
  CheckQuality(s2, "real colon S2");
  TargetTriangulationOptions o;
  o.SplitBoundary = true;
  CheckQuality(s2, "real colon S2, SplitBoundary", o);
}

TEST(DiskTopology, DisconnectedMeshIsRefusedWithItsComponentCount)
{
  // Three separate triangles: the first face reaches only itself, the count finds all three.
  TriMesh m;
  for (int c = 0; c < 3; ++c)
  {
    const Index b = static_cast<Index>(m.Points.size());
    m.Points.emplace_back(10.0 * c, 0.0, 0.0);
    m.Points.emplace_back(10.0 * c + 1.0, 0.0, 0.0);
    m.Points.emplace_back(10.0 * c, 1.0, 0.0);
    m.Triangles.push_back({ b, b + 1, b + 2 });
  }
  try
  {
    BuildDiskTopology(m, "the disk");
    FAIL() << "a mesh of three components was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_STREQ(e.what(), "the disk has 3 connected components; a single disk is needed");
  }
}
