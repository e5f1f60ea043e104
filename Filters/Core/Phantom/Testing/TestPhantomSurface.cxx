// SPDX-License-Identifier: BSD-3-Clause
// The phantom's lumen surface: closed, manifold, oriented, genus 0, no self-intersections, the
// centerline inside, polyps as inward bumps, folds, resolution and speed.
#include "tubemapColonPhantom.h"
#include "tubemapPhantomTestUtilities.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>

using namespace tubemap;
using namespace tubemap::phantomtest;

namespace
{
const PhantomSurface& DefaultSurface()
{
  static const PhantomSurface surface = DefaultPhantom().SurfaceWithAttributes();
  return surface;
}
}

TEST(PhantomSurface, DefaultMeshIsClosedManifoldGenus0)
{
  const TriMesh& mesh = DefaultSurface().Mesh;
  EXPECT_GE(mesh.Triangles.size(), 50000u);
  EXPECT_LE(mesh.Triangles.size(), 80000u);
  ExpectClosedGenus0(mesh);
  // Enclosed volume close to that of the tube: sum of pi r^2 ds, folds and polyps only remove.
  const ColonPhantom& ph = DefaultPhantom();
  double tube = 0.0;
  for (double r : ph.Radius())
  {
    tube += 3.14159265358979 * r * r * (ph.Length() / static_cast<double>(ph.Radius().size() - 1));
  }
  const double v = SignedVolume(mesh);
  EXPECT_LT(v, 1.05 * tube);
  EXPECT_GT(v, 0.8 * tube);
}

TEST(PhantomSurface, OtherSeedsAndResolutionsAreClosedGenus0)
{
  for (std::uint64_t seed : { 2, 3, 17 })
  {
    PhantomParameters p;
    p.Seed = seed;
    p.RingSpacing = seed == 3 ? 3.5 : 1.5;
    p.VerticesPerRing = seed == 3 ? 20 : 64;
    SCOPED_TRACE("seed " + std::to_string(seed));
    const ColonPhantom ph(p);
    const PhantomSurface s = ph.SurfaceWithAttributes();
    ExpectClosedGenus0(s.Mesh);
    EXPECT_EQ(p.VerticesPerRing, s.VerticesPerRing);
    EXPECT_EQ(std::llround(ph.Length() / p.RingSpacing) + 1, s.RingCount);
    EXPECT_EQ(s.RingCount * s.VerticesPerRing, s.BodyVertexCount);
  }
}

TEST(PhantomSurface, NormalsPointAwayFromTheAxis)
{
  const PhantomSurface& s = DefaultSurface();
  const ColonPhantom& ph = DefaultPhantom();
  Index inward = 0;
  for (std::size_t f = 0; f < s.Mesh.Triangles.size(); ++f)
  {
    const Triangle& t = s.Mesh.Triangles[f];
    const Vec3& a = s.Mesh.Points[t[0]];
    const Vec3& b = s.Mesh.Points[t[1]];
    const Vec3& c = s.Mesh.Points[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    const double arc = (s.VertexArcLength[t[0]] + s.VertexArcLength[t[1]] + s.VertexArcLength[t[2]]) / 3.0;
    // The axis point: the frame origin for body triangles, the end point for cap triangles.
    const Vec3 axis = ph.CenterlineModel().FrameAt(arc).Origin;
    if (n.dot((a + b + c) / 3.0 - axis) <= 0.0)
    {
      ++inward;
    }
  }
  EXPECT_EQ(0, inward);
}

TEST(PhantomSurface, NoSelfIntersections)
{
  for (std::uint64_t seed : { 1, 2, 3, 4 })
  {
    const PhantomSurface s = seed == 1 ? DefaultSurface() : [&] {
      PhantomParameters p;
      p.Seed = seed;
      return ColonPhantom(p).SurfaceWithAttributes();
    }();
    const auto pairs = SelfIntersections(s.Mesh, 10);
    EXPECT_TRUE(pairs.empty()) << "seed " << seed << ": " << pairs.size()
                               << " intersecting pairs, first " << (pairs.empty() ? -1 : pairs[0].first)
                               << " / " << (pairs.empty() ? -1 : pairs[0].second);
  }
}

TEST(PhantomSurface, SelfIntersectionCheckFindsIntersections)
{
  // The checker itself: push one body vertex through the opposite wall.
  PhantomSurface s = DefaultSurface();
  const Index k = s.RingCount / 2, V = s.VerticesPerRing;
  const Index v = k * V;
  const Index opposite = k * V + V / 2;
  s.Mesh.Points[v] = s.Mesh.Points[opposite] + 0.3 * (s.Mesh.Points[opposite] - s.Mesh.Points[v]);
  EXPECT_FALSE(SelfIntersections(s.Mesh, 5).empty());

  // Two crossing triangles, two disjoint ones, two sharing a vertex (fanned out or folded).
  TriMesh m;
  m.Points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.2, 0.2, -1), Vec3(0.3, 0.2, 1),
    Vec3(0.2, 0.3, 1) };
  m.Triangles = { { 0, 1, 2 }, { 3, 4, 5 } };
  EXPECT_EQ(1u, SelfIntersections(m).size());
  m.Points[3].z() = 0.5;
  EXPECT_TRUE(SelfIntersections(m).empty());
  TriMesh fan;
  fan.Points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0.1), Vec3(0, -1, 0.1) };
  fan.Triangles = { { 0, 1, 2 }, { 0, 3, 4 } };
  EXPECT_TRUE(SelfIntersections(fan).empty());
  fan.Points[3] = Vec3(1, 0.5, 0.2);
  fan.Points[4] = Vec3(0.5, 1, -0.2);
  EXPECT_EQ(1u, SelfIntersections(fan).size());
}

TEST(PhantomSurface, CenterlineIsInside)
{
  const ColonPhantom& ph = DefaultPhantom();
  const TriMesh& mesh = DefaultSurface().Mesh;
  const auto& pts = ph.Centerline();
  const PhantomCenterline& c = ph.CenterlineModel();
  for (std::size_t i = 0; i < pts.size(); i += 37)
  {
    EXPECT_NEAR(1.0, WindingNumber(mesh, pts[i]), 1e-6) << "centerline point " << i;
    // Just outside the wall: outside the mesh.
    const PhantomFrame f = c.FrameAt(ph.CenterlineArcLength()[i]);
    const Vec3 out = pts[i] + (ph.Radius()[i] + 1.0) * f.Normal;
    EXPECT_NEAR(0.0, WindingNumber(mesh, out), 1e-6) << "outside point " << i;
  }
  EXPECT_NEAR(1.0, WindingNumber(mesh, pts.back()), 1e-6);
  EXPECT_NEAR(1.0, WindingNumber(mesh, pts.front()), 1e-6);
}

TEST(PhantomSurface, DeterministicForSeed)
{
  const PhantomSurface a = DefaultPhantom().SurfaceWithAttributes();
  const PhantomSurface& b = DefaultSurface();
  ASSERT_EQ(a.Mesh.Points.size(), b.Mesh.Points.size());
  EXPECT_EQ(0, std::memcmp(a.Mesh.Points.data(), b.Mesh.Points.data(), a.Mesh.Points.size() * sizeof(Vec3)));
  EXPECT_TRUE(a.Mesh.Triangles == b.Mesh.Triangles);
  PhantomParameters p;
  p.Seed = 2;
  const TriMesh c = ColonPhantom(p).Surface();
  EXPECT_TRUE(c.Points.size() != a.Mesh.Points.size() ||
    std::memcmp(a.Mesh.Points.data(), c.Points.data(), c.Points.size() * sizeof(Vec3)) != 0);
}

TEST(PhantomSurface, PolypsAreInwardBumps)
{
  const ColonPhantom& ph = DefaultPhantom();
  PhantomParameters p = ph.Parameters();
  p.PolypDiameters.clear();
  const ColonPhantom plain(p);
  const PhantomSurface& s = DefaultSurface();
  const PhantomSurface t = plain.SurfaceWithAttributes();
  ASSERT_EQ(s.Mesh.Points.size(), t.Mesh.Points.size());
  ASSERT_TRUE(s.Mesh.Triangles == t.Mesh.Triangles);
  ASSERT_EQ(3u, ph.Polyps().size());
  std::vector<double> maxInward(ph.Polyps().size(), 0.0);
  std::vector<int> count(ph.Polyps().size(), 0);
  for (std::size_t v = 0; v < s.Mesh.Points.size(); ++v)
  {
    const Vec3 axis = ph.CenterlineModel().FrameAt(s.VertexArcLength[v]).Origin;
    const double rs = (s.Mesh.Points[v] - axis).norm();
    const double rt = (t.Mesh.Points[v] - axis).norm();
    const int id = s.VertexPolypId[v];
    if (id < 0)
    {
      // Untouched away from the polyps.
      ASSERT_TRUE(s.Mesh.Points[v] == t.Mesh.Points[v]) << v;
      continue;
    }
    ++count[id];
    // Moved straight towards the axis.
    const Vec3 d = t.Mesh.Points[v] - s.Mesh.Points[v];
    EXPECT_LE(rs, rt);
    EXPECT_GT(d.normalized().dot((t.Mesh.Points[v] - axis).normalized()), 0.999999);
    maxInward[id] = std::max(maxInward[id], rt - rs);
  }
  for (const Polyp& q : ph.Polyps())
  {
    SCOPED_TRACE("polyp " + std::to_string(q.Id));
    EXPECT_GT(count[q.Id], 3);
    EXPECT_GT(maxInward[q.Id], 0.6 * q.Height);
    EXPECT_LE(maxInward[q.Id], q.Height + 1e-9);
    EXPECT_NEAR(q.Height, 0.5 * q.Diameter, 1e-12);
    // The recorded geometry: centre halfway between base and apex, on one radial line.
    EXPECT_LT((q.Center - 0.5 * (q.Base + q.Apex)).norm(), 1e-9);
    EXPECT_NEAR((q.Base - q.Apex).norm(), q.Height, 1e-9);
    // The apex lies on the lumen surface: the nearest mesh vertex is within the mesh resolution.
    double nearest = 1e300;
    for (const Vec3& x : s.Mesh.Points)
    {
      nearest = std::min(nearest, (x - q.Apex).norm());
    }
    EXPECT_LT(nearest, 3.0);
  }
  // Positions: away from the ends and from each other.
  for (const Polyp& q : ph.Polyps())
  {
    EXPECT_GE(q.ArcLength, 50.0);
    EXPECT_LE(q.ArcLength, ph.Length() - 50.0);
    for (const Polyp& r : ph.Polyps())
    {
      if (r.Id != q.Id)
      {
        EXPECT_GE(std::abs(r.ArcLength - q.ArcLength), 30.0);
      }
    }
  }
}

TEST(PhantomSurface, HaustralFoldsButNoneInTheRectum)
{
  const ColonPhantom& ph = DefaultPhantom();
  const PhantomSurface& s = DefaultSurface();
  const double rectumEnd = ph.CenterlineModel().Segment("rectum").End;
  ASSERT_GE(ph.Folds().size(), 20u);
  for (std::size_t k = 0; k < ph.Folds().size(); ++k)
  {
    EXPECT_GT(ph.Folds()[k].ArcLength, rectumEnd);
    if (k > 0)
    {
      const double gap = ph.Folds()[k].ArcLength - ph.Folds()[k - 1].ArcLength;
      EXPECT_GE(gap, 30.0);
      EXPECT_LE(gap, 50.0);
    }
  }
  double deepest = 0.0;
  for (Index v = 0; v < s.BodyVertexCount; ++v)
  {
    const double arc = s.VertexArcLength[v];
    const PhantomFrame f = ph.CenterlineModel().FrameAt(arc);
    const double r = (s.Mesh.Points[v] - f.Origin).norm();
    const double R = ph.CenterlineModel().RadiusAt(arc);
    if (arc < rectumEnd - 1e-9 && s.VertexPolypId[v] < 0)
    {
      ASSERT_NEAR(r, R, 1e-9) << "rectum vertex " << v;
    }
    EXPECT_LE(r, R + 1e-9);
    deepest = std::max(deepest, 1.0 - r / R);
  }
  EXPECT_GT(deepest, 0.1);
  EXPECT_LT(deepest, 0.5);
}

TEST(PhantomSurface, VertexAttributes)
{
  const ColonPhantom& ph = DefaultPhantom();
  const PhantomSurface& s = DefaultSurface();
  const std::size_t n = s.Mesh.Points.size();
  ASSERT_EQ(n, s.VertexPolypId.size());
  ASSERT_EQ(n, s.VertexArcLength.size());
  ASSERT_EQ(n, s.VertexAngle.size());
  for (Index k = 0; k + 1 < s.RingCount; ++k)
  {
    ASSERT_LT(s.VertexArcLength[k * s.VerticesPerRing], s.VertexArcLength[(k + 1) * s.VerticesPerRing]);
  }
  EXPECT_EQ(0.0, s.VertexArcLength[0]);
  EXPECT_EQ(ph.Length(), s.VertexArcLength[s.BodyVertexCount - 1]);
  double lo = 1e300, hi = -1e300;
  for (std::size_t v = static_cast<std::size_t>(s.BodyVertexCount); v < n; ++v)
  {
    lo = std::min(lo, s.VertexArcLength[v]);
    hi = std::max(hi, s.VertexArcLength[v]);
  }
  EXPECT_NEAR(lo, -ph.Radius().front(), 1e-9);
  EXPECT_NEAR(hi, ph.Length() + ph.Radius().back(), 1e-9);
  // Every body vertex sits at r(s, theta) in the frame.
  for (Index v = 0; v < s.BodyVertexCount; v += 101)
  {
    const PhantomFrame f = ph.CenterlineModel().FrameAt(s.VertexArcLength[v]);
    const double r = ph.Wall().Radius(s.VertexArcLength[v], s.VertexAngle[v]);
    const Vec3 expected = f.Origin +
      r * (std::cos(s.VertexAngle[v]) * f.Normal + std::sin(s.VertexAngle[v]) * f.Binormal);
    EXPECT_LT((expected - s.Mesh.Points[v]).norm(), 1e-9);
  }
}

TEST(PhantomSurface, FineMeshIsFast)
{
  const ColonPhantom& ph = DefaultPhantom();
  const auto t0 = std::chrono::steady_clock::now();
  const PhantomSurface s = ph.SurfaceWithAttributes(0.5, 192);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(s.Mesh.Triangles.size(), 1000000u);
  const MeshTopology t = AnalyzeTopology(s.Mesh);
  EXPECT_EQ(2, t.EulerCharacteristic());
  EXPECT_EQ(0, t.BoundaryEdges);
  EXPECT_EQ(0, t.InconsistentEdges);
  // Timing printed only: speed is the benchmarks' job (tubemapPhantomBenchmark).
  std::cout << "[ timing ] 0.5 mm x 192 surface: " << s.Mesh.Triangles.size() << " triangles in "
            << seconds << " s" << std::endl;
}

TEST(PhantomSurface, ProgressAndAbort)
{
  const ColonPhantom& ph = DefaultPhantom();
  double last = -1.0;
  bool monotone = true;
  ph.Surface([&](double f) {
    monotone = monotone && f >= last && f >= 0.0 && f <= 1.0;
    last = f;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(1.0, last);
  EXPECT_THROW(ph.Surface([](double f) { return f < 0.3; }), Aborted);
}
