// SPDX-License-Identifier: BSD-3-Clause
// The whole chain on the real colon midline (GCA-Models EdinGCA_3D_00090), supine view.
#include "tubemapMidlineJSON.h"
#include "tubemapSkeletonLayout.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace tubemap;

namespace
{
bool Exists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

// The bound on the Procrustes distance between the final skeleton and the projection; the
// measured figure is printed (see the report).
constexpr double ProcrustesBound = 0.15;
}

TEST(SkeletonLayout, RealColonMidlineSupine)
{
  const std::string path = skeltest::DataFile("gca-colon/large_intestine_path.json");
  if (!Exists(path))
  {
    GTEST_SKIP() << "real data not found: " << path;
  }
  const Midline m = ReadMidlineJSON(path);
  ASSERT_EQ(m.Points.size(), 1375u);
  for (double r : { 0.0, 8.0 })
  {
    SkeletonLayoutOptions o;
    std::vector<double> radius;
    if (r > 0.0)
    {
      radius.assign(m.Points.size(), r);
    }
    const SkeletonLayoutResult res = ComputeSkeletonLayout(m.Points, radius, o);
    EXPECT_EQ(res.IntersectionsAfter, 0);
    EXPECT_EQ(res.Untangling.FinalIntersections, 0);
    EXPECT_EQ(res.Untangling.UnbendFactor, 1.0);
    EXPECT_NEAR(res.Length2D, res.Length3D, 1e-9 * res.Length3D);
    EXPECT_NEAR(res.Length3D, 1391.5, 1.0); // the README's length, less resampling corners
    // Without radius only smoothing shortens the chain (0.3 %). With r = 8 mm the spacing's
    // separation to 1.15 (r_i + r_j) smooths bends and compresses stretches (4.5 % measured);
    // the restoration scales it back exactly (see tubemapSpacing.h, "Cost of the choice").
    EXPECT_LT(std::abs(res.LengthChangeBeforeRestore), r > 0.0 ? 0.06 : 0.02);
    if (r > 0.0)
    {
      // Sections apart by the spacing's goal (less what the final smoothing takes back).
      EXPECT_GE(MinPointSeparation(res.Final, 0.0, o.Spacing.NeighbourArcFactor), 1.1);
    }
    const double d = skeltest::ProcrustesDistance(res.Final.Points, res.Projected.Points);
    const double dl = skeltest::ProcrustesDistance(res.Lengthened.Points, res.Projected.Points);
    EXPECT_LT(d, ProcrustesBound);
    std::printf("colon, supine, radius %.0f mm: %zu points, length 3D %.2f mm, projected %.2f mm, "
                "intersections projected %lld / lengthened %lld / final %lld, %lld iterations "
                "(%lld abutments, %lld loops, %lld crossings), %lld fallbacks, length change "
                "before restore %+.3f %%, clearance %.3f, violations %lld, Procrustes "
                "final-vs-projection %.4f (lengthened-vs-projection %.4f), %.3f s\n",
      r, res.Final.Points.size(), res.Length3D, res.LengthProjected,
      static_cast<long long>(res.IntersectionsProjected),
      static_cast<long long>(res.IntersectionsBefore),
      static_cast<long long>(res.IntersectionsAfter), static_cast<long long>(res.Iterations),
      static_cast<long long>(res.Untangling.Abutments), static_cast<long long>(res.Untangling.Loops),
      static_cast<long long>(res.Untangling.Crossings), static_cast<long long>(res.Fallbacks),
      100.0 * res.LengthChangeBeforeRestore, res.MinClearance,
      static_cast<long long>(res.RadiusSegmentViolations), d, dl, res.Seconds);
    // Every stage carries arc length and the original index.
    for (const Skeleton2* s : { &res.Projected, &res.Lengthened, &res.Untangled, &res.Smoothed,
           &res.Spaced, &res.Final })
    {
      ASSERT_EQ(s->ArcLength.size(), s->Points.size());
      ASSERT_EQ(s->OriginalIndex.size(), s->Points.size());
      EXPECT_EQ(s->OriginalIndex.front(), 0.0);
      EXPECT_EQ(s->OriginalIndex.back(), 1374.0);
    }
    if (r > 0.0)
    {
      EXPECT_TRUE(res.SpacingApplied);
      EXPECT_EQ(res.Final.Radius.size(), res.Final.Points.size());
    }
  }
}

TEST(SkeletonLayout, ViewModesAndProgress)
{
  skeltest::Random rng(77);
  const Polyline3 c = skeltest::RandomSmoothCurve(rng, 5, 200.0, 600);
  SkeletonLayoutOptions o;
  int calls = 0;
  double last = -1.0;
  bool monotone = true;
  auto progress = [&](double f) {
    ++calls;
    monotone = monotone && f >= last - 1e-12;
    last = f;
    return true;
  };
  for (ViewMode mode : { ViewMode::Supine, ViewMode::RightUp, ViewMode::Direction, ViewMode::Automatic })
  {
    o.View = mode;
    o.Right = Vec3(0, 1, 0);
    o.Up = Vec3(0, 0, 1);
    o.ViewDirection = Vec3(1, 1, 0);
    o.Auto.Directions = 60;
    calls = 0;
    last = -1.0;
    const SkeletonLayoutResult res = ComputeSkeletonLayout(c, {}, o, progress);
    EXPECT_EQ(res.IntersectionsAfter, 0);
    EXPECT_GT(calls, 2);
    EXPECT_TRUE(monotone);
    EXPECT_EQ(last, 1.0);
    if (mode == ViewMode::RightUp)
    {
      EXPECT_NEAR((res.Plane.Right - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
    }
    if (mode == ViewMode::Automatic)
    {
      const ViewScore supine = ScoreView(res.Resampled, SupineViewPlane(), o.Auto.DefaultRadius);
      EXPECT_FALSE(supine < res.AutoViewScore);
    }
  }
  // Aborting.
  EXPECT_THROW(ComputeSkeletonLayout(c, {}, o, [](double f) { return f < 0.5; }), Aborted);
}
