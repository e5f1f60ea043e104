// SPDX-License-Identifier: BSD-3-Clause
// The navigation link: exact nearest points and ray hits against brute force and analytic values
// on a cylinder, map <-> 3D round trips, points outside the map, bad input, and on the phantom's
// map the polyp round trip and the fly-through path.
#include "tubemapColonPhantom.h"
#include "tubemapContextPreservingMap.h"
#include "tubemapError.h"
#include "tubemapMapNavigation.h"
#include "tubemapNavigationTestMeshes.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapConstants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

using namespace tubemap;
using testsupport::ErrorMessage;

namespace
{
using navigation_test::Cylinder;
using navigation_test::Lcg;
using navigation_test::MakeCylinder;

double PointTriangleDistanceBrute(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  // Independent of the implementation: the plane projection if inside, else the nearest edge.
  const Vec3 n = (b - a).cross(c - a);
  double best = std::numeric_limits<double>::infinity();
  if (n.squaredNorm() > 0)
  {
    const Vec3 nn = n.normalized();
    const Vec3 q = p - nn.dot(p - a) * nn;
    const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
      (a - c).cross(q - c).dot(n) >= 0;
    if (inside)
      best = (q - p).norm();
  }
  const Vec3* v[3] = { &a, &b, &c };
  for (int e = 0; e < 3; ++e)
  {
    const Vec3& s = *v[e];
    const Vec3 d = *v[(e + 1) % 3] - s;
    const double u = std::clamp((p - s).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (s + u * d - p).norm());
  }
  return best;
}
}

TEST(MapNavigation, CylinderNearestPointsMatchBruteForce)
{
  const Cylinder c = MakeCylinder(40, 30, 10.0, 60.0);
  const MapNavigation nav(c.Map, c.Surface, c.Camera, c.Triangles);
  Lcg rnd;
  for (int q = 0; q < 400; ++q)
  {
    // Inside, on, and outside the tube, and beyond its ends.
    const Vec3 p(30 * rnd() - 15, 30 * rnd() - 15, 90 * rnd() - 15);
    double brute = std::numeric_limits<double>::infinity();
    for (const Triangle& t : c.Triangles)
    {
      brute = std::min(brute,
        PointTriangleDistanceBrute(p, c.Surface[static_cast<size_t>(t[0])],
          c.Surface[static_cast<size_t>(t[1])], c.Surface[static_cast<size_t>(t[2])]));
    }
    const MapNavigationHit h = nav.SurfaceToMap(p);
    ASSERT_TRUE(h.Valid);
    EXPECT_NEAR(h.Distance, brute, 1e-9) << "query " << q;
    EXPECT_NEAR((h.Surface - p).norm(), h.Distance, 1e-9);
    EXPECT_NEAR(h.Barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(h.Barycentric.minCoeff(), 0.0);
    // The camera is linear in z on this mesh.
    EXPECT_NEAR((h.Camera - Vec3(0, 0, h.Surface.z())).norm(), 0.0, 1e-9);
    // map -> 3D returns the same surface point (the unrolled map does not overlap itself).
    const MapNavigationHit back = nav.MapToSurface(h.Map);
    ASSERT_TRUE(back.Valid);
    EXPECT_EQ(back.Distance, 0.0);
    EXPECT_NEAR((back.Surface - h.Surface).norm(), 0.0, 1e-9) << "query " << q;
  }
}

TEST(MapNavigation, RaysFromTheAxisHitThePolygonalWall)
{
  const int nx = 36;
  const double R = 12.0;
  const Cylinder c = MakeCylinder(nx, 20, R, 40.0);
  const MapNavigation nav(c.Map, c.Surface, c.Camera, c.Triangles);
  for (int k = 0; k < 97; ++k)
  {
    const double theta = 2 * Pi * (k + 0.37) / 97;
    const Vec3 o(0, 0, 3.0 + 0.35 * k);
    const Vec3 d(std::cos(theta), std::sin(theta), 0.0);
    const MapNavigationHit h = nav.RayToMap(o, 5.0 * d); // direction need not be unit
    ASSERT_TRUE(h.Valid);
    // The wall between vertices i and i + 1 is the chord at distance R cos(pi / nx) from the axis.
    const double seg = std::floor(theta / (2 * Pi / nx));
    const double mid = (seg + 0.5) * 2 * Pi / nx;
    const double expected = R * std::cos(Pi / nx) / std::cos(theta - mid);
    EXPECT_NEAR(h.Distance, expected, 1e-9);
    EXPECT_NEAR((h.Surface - (o + expected * d)).norm(), 0.0, 1e-9);
    // In the unrolled map the hit lies at height z and at the arc position of the chord point.
    EXPECT_NEAR(h.Map.y(), o.z(), 1e-9);
    EXPECT_NEAR(h.Map.x(), R * 2 * Pi / nx * (seg + h.Barycentric[1] + (h.Triangle % 2 == 0 ? h.Barycentric[2] : 0.0)), 1e-6);
  }
  // A ray along the axis leaves through the open end: no hit.
  EXPECT_FALSE(nav.RayToMap(Vec3(0, 0, 5), Vec3(0, 0, 1)).Valid);
  // A ray from outside that points away: no hit; towards the tube: the outer wall.
  EXPECT_FALSE(nav.RayToMap(Vec3(50, 0, 5), Vec3(1, 0, 0)).Valid);
  const MapNavigationHit outer = nav.RayToMap(Vec3(50, 0, 5), Vec3(-1, 0, 0));
  ASSERT_TRUE(outer.Valid);
  EXPECT_NEAR(outer.Surface.x(), R, 1e-9);
}

TEST(MapNavigation, OutsideTheMapAndBadInput)
{
  const Cylinder c = MakeCylinder(24, 10, 5.0, 20.0);
  MapNavigationOptions o;
  o.MapSnapDistance = 1.0;
  o.MaxSurfaceDistance = 50.0;
  const MapNavigation nav(c.Map, c.Surface, c.Camera, c.Triangles, o);
  // Inside the map: the 3D point on the cylinder at that (theta, z) (to the chord's sagitta).
  const MapNavigationHit in = nav.MapToSurface(Vec2(5.0 * 1.0, 7.0));
  ASSERT_TRUE(in.Valid);
  EXPECT_NEAR(in.Surface.z(), 7.0, 1e-12);
  EXPECT_NEAR(std::atan2(in.Surface.y(), in.Surface.x()), 1.0, 0.02);
  // 0.5 mm below the map's lower edge: snapped onto the edge, distance 0.5.
  const MapNavigationHit snapped = nav.MapToSurface(Vec2(3.0, -0.5));
  ASSERT_TRUE(snapped.Valid);
  EXPECT_NEAR(snapped.Distance, 0.5, 1e-12);
  EXPECT_NEAR(snapped.Map.y(), 0.0, 1e-12);
  EXPECT_NEAR(snapped.Surface.z(), 0.0, 1e-12);
  // 3 mm outside (beyond the snap distance) and far outside: invalid, NaN outputs.
  for (const Vec2& q : { Vec2(3.0, -3.0), Vec2(-100.0, 5.0), Vec2(1e6, 1e6) })
  {
    const MapNavigationHit h = nav.MapToSurface(q);
    EXPECT_FALSE(h.Valid);
    EXPECT_EQ(h.Triangle, -1);
    EXPECT_TRUE(std::isnan(h.Surface.x()) && std::isnan(h.Camera.x()) && std::isnan(h.Distance));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(nav.MapToSurface(Vec2(nan, 1.0)).Valid);
  EXPECT_FALSE(nav.SurfaceToMap(Vec3(nan, 0, 0)).Valid);
  EXPECT_FALSE(nav.RayToMap(Vec3(0, 0, 5), Vec3::Zero()).Valid);
  EXPECT_FALSE(nav.RayToMap(Vec3(0, 0, 5), Vec3(nan, 0, 0)).Valid);
  // Farther than MaxSurfaceDistance from the surface.
  EXPECT_FALSE(nav.SurfaceToMap(Vec3(200, 0, 5)).Valid);
  EXPECT_TRUE(nav.SurfaceToMap(Vec3(40, 0, 5)).Valid);
  // Batches keep the order and report progress; a callback returning false aborts.
  Polyline3 pts{ Vec3(0, 0, 1), Vec3(nan, 0, 0), Vec3(0, 0, 19) };
  double last = -1;
  const auto hits = nav.SurfaceToMap(pts, [&](double f) {
    last = f;
    return true;
  });
  ASSERT_EQ(hits.size(), 3u);
  EXPECT_TRUE(hits[0].Valid && !hits[1].Valid && hits[2].Valid);
  EXPECT_NEAR(hits[2].Surface.z(), 19.0, 1e-9);
  EXPECT_EQ(last, 1.0);
  EXPECT_THROW(nav.SurfaceToMap(pts, [](double) { return false; }), Aborted);
  EXPECT_THROW(nav.RayToMap(pts, Polyline3(2, Vec3(1, 0, 0)), {}), Error);

  // Construction errors name the problem.
  EXPECT_NE(ErrorMessage([&] { MapNavigation(c.Map, c.Surface, c.Camera, {}); }).find("no triangle"),
    std::string::npos);
  Polyline3 shortCamera(c.Camera.begin(), c.Camera.end() - 1);
  EXPECT_NE(ErrorMessage([&] { MapNavigation(c.Map, c.Surface, shortCamera, c.Triangles); }).find("must match"),
    std::string::npos);
  std::vector<Triangle> bad = c.Triangles;
  bad[5][1] = 100000;
  EXPECT_NE(ErrorMessage([&] { MapNavigation(c.Map, c.Surface, c.Camera, bad); }).find("triangle 5"),
    std::string::npos);
  Polyline3 nanSurface = c.Surface;
  nanSurface[7].y() = nan;
  EXPECT_NE(ErrorMessage([&] { MapNavigation(c.Map, nanSurface, c.Camera, c.Triangles); }).find("point 7"),
    std::string::npos);
  MapNavigationOptions negative;
  negative.MapSnapDistance = -1;
  EXPECT_THROW(MapNavigation(c.Map, c.Surface, c.Camera, c.Triangles, negative), Error);
}

TEST(MapNavigation, ManyQueriesOnALargeMeshAreRight)
{
  // 50k triangles, 20k nearest-point and 20k map queries, every answer checked against the
  // cylinder's analytic values. (Only correctness here: the speed of these queries is measured
  // by Testing/Benchmarks/benchmark_navigation, not by a timed unit test.)
  const Cylinder c = MakeCylinder(200, 125, 20.0, 1000.0);
  const MapNavigation nav(c.Map, c.Surface, c.Camera, c.Triangles);
  Lcg rnd;
  Polyline3 pts;
  Polyline2 mp;
  std::vector<double> theta, height;
  for (int i = 0; i < 20000; ++i)
  {
    // Inside the tube, not on its axis (where every surface point is nearest), away from the
    // cut at theta = 0 and from the two ends.
    const double th = 0.01 + (2 * Pi - 0.02) * rnd(), z = 1 + 998 * rnd(), r = 1 + 18 * rnd();
    pts.emplace_back(r * std::cos(th), r * std::sin(th), z);
    mp.emplace_back(20 * th, z);
    theta.push_back(th);
    height.push_back(z);
  }
  const auto a = nav.SurfaceToMap(pts, {});
  const auto b = nav.MapToSurface(mp, {});
  ASSERT_EQ(a.size(), pts.size());
  ASSERT_EQ(b.size(), mp.size());
  // Exact values on the facet (a planar quad between angles phi -/+ delta, map linear along
  // its chord): the nearest point of a query at (r, theta, z) is its foot on the quad's plane.
  const double R = 20.0, delta = Pi / 200;
  int wrong = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double th = theta[i], r = (Vec2(pts[i].x(), pts[i].y())).norm();
    const double phi = (std::floor(th / (2 * delta)) + 0.5) * 2 * delta;
    const double mapX = R * phi + r * std::sin(th - phi) * delta / std::sin(delta);
    const double distance = R * std::cos(delta) - r * std::cos(th - phi);
    const double w = (th - phi + delta) / (2 * delta);
    const Vec3 p0(R * std::cos(phi - delta), R * std::sin(phi - delta), height[i]);
    const Vec3 p1(R * std::cos(phi + delta), R * std::sin(phi + delta), height[i]);
    const bool ok = a[i].Valid && b[i].Valid && std::abs(a[i].Map.x() - mapX) < 1e-6 &&
      std::abs(a[i].Map.y() - height[i]) < 1e-6 && std::abs(a[i].Distance - distance) < 1e-6 &&
      (b[i].Surface - ((1 - w) * p0 + w * p1)).norm() < 1e-6 && std::abs(b[i].Distance) < 1e-9;
    if (!ok && wrong < 3)
    {
      std::printf("query %zu: map (%.9g, %.9g) expected (%.9g, %.9g), distance %.9g expected "
                  "%.9g, surface error %.3g\n", i, a[i].Map.x(), a[i].Map.y(), mapX, height[i],
        a[i].Distance, distance, (b[i].Surface - ((1 - w) * p0 + w * p1)).norm());
    }
    wrong += ok ? 0 : 1;
  }
  EXPECT_EQ(wrong, 0) << "of " << a.size() << " query pairs";
}

TEST(PipelineNavigation, PhantomPolypsRoundTripAndTheFlyThroughIsConnected)
{
  PhantomParameters p;
  p.Seed = 2;
  p.RingSpacing = 4.0; // the coarse phantom of the pipeline test keeps this fast
  p.VerticesPerRing = 32;
  const ColonPhantom phantom(p);
  const ContextPreservingMapResult r =
    ComputeContextPreservingMap(phantom.Surface(), phantom.Centerline(), phantom.Radius());
  const TriMesh& sliced = r.Boundary.Sliced.Mesh;
  const MapNavigation nav(r.Map, sliced.Points, r.Camera, sliced.Triangles);

  // Polyp centres: 3D -> map -> 3D lands within 1 mm of the surface point they project to.
  ASSERT_EQ(phantom.Polyps().size(), 3u);
  for (const Polyp& polyp : phantom.Polyps())
  {
    const MapNavigationHit h = nav.SurfaceToMap(polyp.Center);
    ASSERT_TRUE(h.Valid);
    // The centre is inside the dome, H / 2 behind its apex; the coarse mesh cuts the dome a bit.
    EXPECT_LT(h.Distance, polyp.Height) << "polyp " << polyp.Id;
    const MapNavigationHit back = nav.MapToSurface(h.Map);
    ASSERT_TRUE(back.Valid) << "polyp " << polyp.Id;
    const double err = (back.Surface - h.Surface).norm();
    std::printf("polyp %d (%.0f mm): %.2f mm from the surface, map (%.1f, %.1f), round trip %.2e mm\n",
      polyp.Id, polyp.Diameter, h.Distance, h.Map.x(), h.Map.y(), err);
    EXPECT_LT(err, 1.0) << "polyp " << polyp.Id;
    // The camera of the map point is a point of the centerline (within its lumen).
    EXPECT_LT((back.Camera - polyp.Center).norm(), 40.0);
  }

  // Fly-through: from every centerline point (about 1 mm apart) a ray perpendicular to the
  // local tangent, pointing away from the seam (the cut the map was sliced along), so the path
  // runs down the middle of the map. Consecutive map points must stay close: a connected curve.
  const Polyline3& cl = phantom.Centerline();
  Polyline3 seam;
  for (size_t v = 0; v < sliced.Points.size(); ++v)
  {
    if (r.Boundary.Sliced.SideLabel[v] == 1)
      seam.push_back(sliced.Points[v]);
  }
  ASSERT_GT(seam.size(), 10u);
  Polyline3 origins, directions;
  for (size_t i = 1; i + 1 < cl.size(); ++i)
  {
    const Vec3 t = (cl[i + 1] - cl[i - 1]).normalized();
    double best = std::numeric_limits<double>::infinity();
    Vec3 s = cl[i];
    for (const Vec3& q : seam)
    {
      const double d = (q - cl[i]).squaredNorm();
      if (d < best)
      {
        best = d;
        s = q;
      }
    }
    Vec3 away = cl[i] - s;
    away -= away.dot(t) * t;
    origins.push_back(cl[i]);
    directions.push_back(away.normalized());
  }
  const auto hits = nav.RayToMap(origins, directions, {});
  size_t valid = 0;
  double maxStep = 0, sumStep = 0, maxJumpRatio = 0;
  size_t steps = 0, jumps = 0;
  for (size_t i = 0; i < hits.size(); ++i)
  {
    valid += hits[i].Valid ? 1 : 0;
    if (i > 0 && hits[i].Valid && hits[i - 1].Valid)
    {
      const double d = (hits[i].Map - hits[i - 1].Map).norm();
      const double d3 = (hits[i].Surface - hits[i - 1].Surface).norm();
      sumStep += d;
      ++steps;
      if (d3 < 5.0)
      {
        maxStep = std::max(maxStep, d); // the 3D path is continuous here
      }
      else
      {
        // Where a ray passes the rim of a haustral fold its hit jumps to the wall behind the
        // fold: a jump of the 3D path itself, which the map follows.
        ++jumps;
        maxJumpRatio = std::max(maxJumpRatio, d / d3);
        std::printf("  3D jump at step %zu: %.2f mm in 3D, %.2f mm on the map\n", i, d3, d);
      }
    }
  }
  // The same with nearest surface points (for the report: these jump around the circumference).
  const auto nearest = nav.SurfaceToMap(origins, {});
  double maxNearest = 0;
  for (size_t i = 1; i < nearest.size(); ++i)
  {
    maxNearest = std::max(maxNearest, (nearest[i].Map - nearest[i - 1].Map).norm());
  }
  std::printf("fly-through: %zu rays, %zu hit, map step mean %.2f mm, max %.2f mm where the 3D "
              "path is continuous (3D step < 5 mm); %zu 3D jumps (map/3D ratio up to %.2f); "
              "nearest-point path max step %.1f mm\n",
    hits.size(), valid, sumStep / static_cast<double>(std::max<size_t>(steps, 1)), maxStep, jumps,
    maxJumpRatio, maxNearest);
  EXPECT_EQ(valid, hits.size()); // every ray from inside the closed lumen hits the wall
  // Consecutive centerline points are about 1 mm apart; on the map the path moves about as much
  // (mean step), and where its 3D path is continuous it never jumps: every step below 8 mm
  // (measured 1.6 mm). The few 3D jumps (3 measured: rays passing a fold's rim) stay shorter
  // on the map than in 3D (ratio 0.42 measured).
  EXPECT_LT(maxStep, 8.0);
  EXPECT_LT(sumStep / static_cast<double>(steps), 2.0);
  EXPECT_LE(jumps, 5u);
  EXPECT_LT(maxJumpRatio, 1.0);
}
