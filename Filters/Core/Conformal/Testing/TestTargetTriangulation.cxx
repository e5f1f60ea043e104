// SPDX-License-Identifier: BSD-3-Clause
// Constrained Delaunay triangulation of the target polygon: exactly the polygon, boundary never
// split, constrained Delaunay, the stated angle bound, speed on a colon-sized ribbon.
#include "tubemapConformalTestMeshes.h"
#include "tubemapDiskTopology.h"
#include "tubemapTargetTriangulation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>

using namespace tubemap;

namespace
{
constexpr double Pi = 3.14159265358979323846;

double PolygonArea(const Polyline2& p)
{
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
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
  const DiskTopology topo = BuildDiskTopology(m, "target mesh");
  EXPECT_EQ(static_cast<Index>(topo.BoundaryLoop.size()), n);
  std::vector<Index> loop(n);
  for (Index i = 0; i < n; ++i)
  {
    loop[i] = i;
  }
  EXPECT_NO_THROW(CheckBoundaryLoop(m, topo, loop, "target mesh"));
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
  EXPECT_LT(sec, 2.0); // "well under 1 s" in Release; generous for loaded CI machines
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
    try
    {
      TriangulateTargetPolygon(p);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0) }).find("at least 3"), std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1) }).find("not simple"),
    std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1) }).find("coincide"),
    std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0), Vec2(2, 0) }).find("not simple"), std::string::npos);
  EXPECT_NE(message({ Vec2(0, 0), Vec2(1, 0), Vec2(std::nan(""), 1) }).find("non-finite"),
    std::string::npos);
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(message({ Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(1, 0), Vec2(0, 2) }).find("not simple"),
    std::string::npos);
}
