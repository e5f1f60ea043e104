// SPDX-License-Identifier: BSD-3-Clause
// The prone scan of the phantom (issue 22): a valid phantom, a deformation within the stated
// bounds, and an exact correspondence (polyps to polyps, the wall to the wall).
#include "tubemapColonPhantom.h"
#include "tubemapConstants.h"
#include "tubemapPhantomTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace tubemap;
using namespace tubemap::phantomtest;

namespace
{
constexpr std::uint64_t kSeeds[] = { 1, 2, 3 };

ColonPhantom Supine(std::uint64_t seed)
{
  PhantomParameters p;
  p.Seed = seed;
  return ColonPhantom(p);
}
}

TEST(PhantomProne, IsAValidPhantom)
{
  for (std::uint64_t seed : kSeeds)
  {
    SCOPED_TRACE(seed);
    const ColonPhantom supine = Supine(seed);
    const ColonPhantom prone = supine.Prone();
    EXPECT_FALSE(supine.IsProne());
    EXPECT_TRUE(prone.IsProne());
    EXPECT_GT(prone.DeformationScale(), 0.0) << "the deformation was shrunk to nothing";
    // The centerline guarantees of every phantom (checked again, not only trusted).
    const PhantomCenterline& c = prone.CenterlineModel();
    EXPECT_GE(c.MinimumCurvatureRatio(), 1.03);
    EXPECT_GE(c.MinimumSeparationSlack(), 0.0);
    EXPECT_GE(c.SigmoidCrossings(), 1);
    for (double r : prone.Radius())
    {
      EXPECT_GE(r, 12.0);
      EXPECT_LE(r, 35.0);
    }
    // The surface: closed, manifold, oriented, genus 0, without self-intersections.
    const PhantomSurface s = prone.SurfaceWithAttributes();
    ExpectClosedGenus0(s.Mesh);
    EXPECT_TRUE(SelfIntersections(s.Mesh, 5).empty());
    // The volume's lumen boundary passes through the mesh (as for the supine phantom).
    double worst = 0.0;
    for (Index i = 0; i < s.BodyVertexCount; i += 37)
    {
      worst = std::max(worst, std::abs(prone.LumenDistance(s.Mesh.Points[i])));
    }
    EXPECT_LT(worst, 1e-6);
    // Polyps: same ids and sizes, each centre in soft tissue, each apex on the lumen surface.
    ASSERT_EQ(supine.Polyps().size(), prone.Polyps().size());
    for (std::size_t k = 0; k < prone.Polyps().size(); ++k)
    {
      const Polyp& p = prone.Polyps()[k];
      EXPECT_EQ(supine.Polyps()[k].Id, p.Id);
      EXPECT_EQ(supine.Polyps()[k].Diameter, p.Diameter);
      EXPECT_GT(prone.LumenDistance(p.Center), 0.0);
      EXPECT_NEAR(0.0, prone.LumenDistance(p.Apex), 1e-6);
      EXPECT_GT(prone.SampleHU(p.Center), 0.0);
    }
  }
}

TEST(PhantomProne, DeformationWithinTheStatedBounds)
{
  double largestDisplacement = 0.0, largestTwist = 0.0, largestStretch = 0.0;
  for (std::uint64_t seed : kSeeds)
  {
    SCOPED_TRACE(seed);
    const ColonPhantom supine = Supine(seed);
    const ColonPhantom prone = supine.Prone();
    const PhantomMaterialMap& map = prone.MaterialMap();
    const double L = supine.Length();
    EXPECT_DOUBLE_EQ(L, map.SupineLength());
    EXPECT_DOUBLE_EQ(prone.Length(), map.ProneLength());
    // Stretch ds'/ds, analytic and by finite differences, within [0.85, 1.15].
    EXPECT_GE(map.MinimumStretch(), 0.85);
    EXPECT_LE(map.MaximumStretch(), 1.15);
    const double h = 0.25;
    for (double s = 0.0; s + h <= L; s += h)
    {
      const double stretch = (map.ToProne(s + h) - map.ToProne(s)) / h;
      ASSERT_GE(stretch, 0.85) << "s " << s;
      ASSERT_LE(stretch, 1.15) << "s " << s;
      largestStretch = std::max(largestStretch, std::abs(stretch - 1.0));
      // ToSupine inverts ToProne.
      ASSERT_NEAR(s, map.ToSupine(map.ToProne(s)), 1e-9);
      const double tau = map.Twist(s);
      ASSERT_LE(std::abs(tau), 60.0 * Pi / 180.0 + 1e-12);
      largestTwist = std::max(largestTwist, std::abs(tau));
    }
    // Ends stay ends; the rectum is not twisted.
    EXPECT_EQ(0.0, map.ToProne(0.0));
    EXPECT_NEAR(prone.Length(), map.ToProne(L), 1e-9);
    EXPECT_EQ(0.0, map.Twist(0.0));
    // Displacement of the centerline at the knots (where material and control points meet),
    // and the radius change there.
    const auto& ks = supine.CenterlineModel().KnotArcLengths();
    const auto& kp = prone.CenterlineModel().KnotArcLengths();
    ASSERT_EQ(ks.size(), kp.size());
    for (std::size_t k = 0; k < ks.size(); ++k)
    {
      const double d = (prone.CenterlineModel().FrameAt(kp[k]).Origin -
        supine.CenterlineModel().FrameAt(ks[k]).Origin).norm();
      EXPECT_LE(d, 50.0 + 1e-6) << "knot " << k;
      largestDisplacement = std::max(largestDisplacement, d);
    }
    // The anatomical parts' ends are anchored; the radius at every material point changes by
    // at most 20 %.
    for (std::size_t k = 0; k < supine.Segments().size(); ++k)
    {
      EXPECT_NEAR(prone.Segments()[k].Begin, map.ToProne(supine.Segments()[k].Begin), 1e-9);
    }
    double lo = 2.0, hi = 0.0, moved = 0.0;
    for (double s = 0.0; s <= L; s += 1.0)
    {
      // The centerline point of each material cross-section moves by at most 50 mm too (the
      // knots' bound plus the slide along the path; measured <= 48.1 mm over seeds 1-50).
      moved = std::max(moved, (prone.CenterlineModel().FrameAt(map.ToProne(s)).Origin -
                                supine.CenterlineModel().FrameAt(s).Origin).norm());
      const double ratio = prone.CenterlineModel().RadiusAt(map.ToProne(s)) /
        supine.CenterlineModel().RadiusAt(s);
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
    }
    std::printf("seed %d: radius ratio %.3f..%.3f, stretch %.3f..%.3f, scales %.2f %.2f\n",
      static_cast<int>(seed), lo, hi, map.MinimumStretch(), map.MaximumStretch(),
      prone.DeformationScale(), prone.RadiusChangeScale());
    EXPECT_GE(lo, 0.8);
    EXPECT_LE(hi, 1.2);
    EXPECT_LE(moved, 50.0);
  }
  // Not a trivial deformation.
  EXPECT_GT(largestDisplacement, 15.0);
  EXPECT_GT(largestTwist, 15.0 * Pi / 180.0);
  EXPECT_GT(largestStretch, 0.03);
}

TEST(PhantomProne, CorrespondenceMapsPolypsAndTheWallExactly)
{
  for (std::uint64_t seed : kSeeds)
  {
    SCOPED_TRACE(seed);
    const ColonPhantom supine = Supine(seed);
    const ColonPhantom prone = supine.Prone();
    for (std::size_t k = 0; k < supine.Polyps().size(); ++k)
    {
      const Polyp& p = supine.Polyps()[k];
      const Polyp& q = prone.Polyps()[k];
      // The identity on the supine phantom itself.
      EXPECT_LT((supine.CorrespondingPoint(p.ArcLength, p.Angle) - p.Apex).norm(), 1e-9);
      EXPECT_LT((prone.CorrespondingPoint(p.ArcLength, p.Angle) - q.Apex).norm(), 1e-9);
      EXPECT_LT((prone.CorrespondingPoint(p.ArcLength, p.Angle, 0.5 * p.Height) - q.Center).norm(),
        1e-9);
      EXPECT_LT((prone.CorrespondingPoint(p.ArcLength, p.Angle, p.Height) - q.Base).norm(), 1e-9);
    }
    // Every supine surface vertex goes onto the prone lumen surface, polyp vertices onto the
    // same polyp, and neighbours stay neighbours (no tearing). The twist turns the short edges
    // of a bend's inner side towards its outer side, so an edge may grow up to about 3 times;
    // the longest edge grows by the stretch and radius change only.
    const PhantomSurface s = supine.SurfaceWithAttributes();
    const Polyline3 mapped = prone.CorrespondingSurfacePoints(s);
    ASSERT_EQ(s.Mesh.Points.size(), mapped.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < mapped.size(); ++i)
    {
      worst = std::max(worst, std::abs(prone.LumenDistance(mapped[i])));
    }
    EXPECT_LT(worst, 1e-6);
    double longest = 0.0, longestBefore = 0.0, longestAfter = 0.0;
    for (const Triangle& t : s.Mesh.Triangles)
    {
      for (int e = 0; e < 3; ++e)
      {
        const Index a = t[e], b = t[(e + 1) % 3];
        const double before = (s.Mesh.Points[a] - s.Mesh.Points[b]).norm();
        const double after = (mapped[a] - mapped[b]).norm();
        longest = std::max(longest, after / before);
        longestBefore = std::max(longestBefore, before);
        longestAfter = std::max(longestAfter, after);
      }
    }
    EXPECT_LT(longest, 4.0);
    EXPECT_LT(longestAfter, 1.5 * longestBefore);
    for (const Polyp& p : supine.Polyps())
    {
      // The apex vertex region: the prone wall at the mapped apex carries the same polyp id.
      const double sp = prone.MaterialMap().ToProne(p.ArcLength);
      const double tp = p.Angle + prone.MaterialMap().Twist(p.ArcLength);
      EXPECT_EQ(p.Id, prone.Wall().Evaluate(sp, std::cos(tp), std::sin(tp)).PolypId);
    }
  }
}

TEST(PhantomProne, DeterministicAndSupineUnchanged)
{
  const ColonPhantom supine = Supine(5);
  const PhantomSurface a = supine.Prone().SurfaceWithAttributes();
  const PhantomSurface b = supine.Prone().SurfaceWithAttributes();
  ASSERT_EQ(a.Mesh.Points.size(), b.Mesh.Points.size());
  for (std::size_t i = 0; i < a.Mesh.Points.size(); ++i)
  {
    ASSERT_EQ(a.Mesh.Points[i], b.Mesh.Points[i]);
  }
  const PhantomSurface s0 = Supine(5).SurfaceWithAttributes();
  const PhantomSurface s1 = supine.SurfaceWithAttributes();
  for (std::size_t i = 0; i < s0.Mesh.Points.size(); ++i)
  {
    ASSERT_EQ(s0.Mesh.Points[i], s1.Mesh.Points[i]);
  }
  EXPECT_THROW(supine.Prone().Prone(), Error);
  EXPECT_THROW(supine.CorrespondingSurfacePoints(s0), Error);
}
