// SPDX-License-Identifier: BSD-3-Clause
// The colon's course from the CT alone on the analytic U-shaped colon (ColonTestScene.h) with
// 1-3 collapsed stretches (tissue HU, no label): every segment found in colon order, each gap at
// its true arc interval within 5 mm (issue 24), a "stomach" air blob and the outside air left
// out, the crossings reported as bridges, and the refusals.
#include "tubemapColonCourse.h"

#include "ColonTestScene.h"
#include "../../Common/Testing/tubemapTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace tubemap;
using namespace tubemap::colonscene;
using testsupport::ErrorMessage;

namespace
{
using Stretches = std::vector<std::pair<double, double>>;

// Sets voxels of c's CT for which f(point) holds to hu.
template <class F>
void Paint(Colon& c, float hu, const F& f)
{
  const auto& d = c.Grid.Dimensions;
  for (Index k = 0; k < d[2]; ++k)
    for (Index j = 0; j < d[1]; ++j)
      for (Index i = 0; i < d[0]; ++i)
      {
        if (f(c.Grid.Point(i, j, k)))
        {
          c.HU[static_cast<std::size_t>(c.Grid.Linear(i, j, k))] = hu;
        }
      }
}

// Checks the course of c against the collapsed stretches: segments in order with the true
// intervals, one gap and one bridge per stretch within 5 mm of the truth.
void ExpectCourse(const ColonSegments& r, const Stretches& collapsed)
{
  std::printf("colon %.1f mm (true %.1f), %zu segments, %zu gaps, %zu bridges, %lld left out "
              "(%.1f mL), %lld small\n", r.ColonLength(), Total, r.Segments.size(), r.Gaps.size(),
    r.Bridges.size(), static_cast<long long>(r.LeftOutComponents), r.LeftOutVolume / 1000.0,
    static_cast<long long>(r.SmallComponents));
  ASSERT_EQ(r.Segments.size(), collapsed.size() + 1);
  ASSERT_EQ(r.Gaps.size(), collapsed.size());
  ASSERT_EQ(r.Bridges.size(), collapsed.size());
  // The chain runs from the rectum's flat end (z = 0) to leg B's (the tips on the end faces'
  // rims) through the crossings, which cut the bend's corner only.
  EXPECT_NEAR(r.ColonLength(), Total, 8.0);
  for (std::size_t q = 0; q < r.Segments.size(); ++q)
  {
    const ColonSegment& seg = r.Segments[q];
    const double want0 = q == 0 ? 0.0 : collapsed[q - 1].second;
    const double want1 = q == collapsed.size() ? Total : collapsed[q].first;
    const double a = TrueArcAt(r.Centerline, seg.StartArc), b = TrueArcAt(r.Centerline, seg.EndArc);
    std::printf("segment %zu: %.1f - %.1f on the axis (true %.1f - %.1f), %.1f mL\n", q, a, b,
      want0, want1, seg.Volume / 1000.0);
    EXPECT_NEAR(a, want0, 5.0);
    EXPECT_NEAR(b, want1, 5.0);
    double ss = 0.0, dd = 0.0;
    Nearest(seg.SeedPoint, ss, dd);
    EXPECT_LT(dd, R);
    EXPECT_GT(ss, want0);
    EXPECT_LT(ss, want1);
  }
  for (std::size_t q = 0; q < collapsed.size(); ++q)
  {
    const double a = TrueArcAt(r.Centerline, r.Gaps[q].StartArc);
    const double b = TrueArcAt(r.Centerline, r.Gaps[q].EndArc);
    std::printf("gap %zu: %.1f - %.1f on the axis (true %.1f - %.1f); bridge %.1f - %.1f\n", q, a, b,
      collapsed[q].first, collapsed[q].second, TrueArcAt(r.Centerline, r.Bridges[q].first),
      TrueArcAt(r.Centerline, r.Bridges[q].second));
    EXPECT_NEAR(a, collapsed[q].first, 5.0);
    EXPECT_NEAR(b, collapsed[q].second, 5.0);
    // The bridge is the crossing's tissue part: the gap, up to the faces' voxels (3 mm: a 2 mm
    // grid's face across the bend).
    EXPECT_NEAR(r.Bridges[q].first, r.Gaps[q].StartArc, 3.0);
    EXPECT_NEAR(r.Bridges[q].second, r.Gaps[q].EndArc, 3.0);
  }
}
}

TEST(ColonCourse, ThreeCollapsesAStomachAndOutsideAir)
{
  // One collapse on each leg at nearly the same height and one in the bend on top.
  const Stretches collapsed{ { 100.0, 130.0 }, { 250.0, 280.0 }, { 400.0, 440.0 } };
  Colon c = MakeColon(collapsed, 2.0);
  // The stomach: a 14 mL air ball between the legs, 25-30 mm from either leg's wall; the outside
  // air: a slab along the side of the volume (its lateral face).
  const Vec3 stomach(0.0, 0.0, 150.0);
  Paint(c, -1000.0f, [&](const Vec3& p) { return (p - stomach).norm() < 15.0; });
  Paint(c, -1000.0f, [&](const Vec3& p) { return p.x() < -Half - R - 4.0; });
  const ColonSegments r = FindColonCourse(c.HU.data(), c.Grid);
  ExpectCourse(r, collapsed);
  EXPECT_EQ(r.LeftOutComponents, 1);
  EXPECT_NEAR(r.LeftOutVolume / 1000.0, 4.0 / 3.0 * kPi * 15.0 * 15.0 * 15.0 / 1000.0, 1.5);
  EXPECT_EQ(r.LabelVoxels, 0);
  EXPECT_EQ(r.LabelPieces, 0);
}

TEST(ColonCourse, OneCollapseOnACoarseGridAcrossBone)
{
  // 2.5 mm voxels; a bone plate (700 HU) beside the collapse does not change the crossing, and
  // a 0.1 mL bubble inside the collapse is small, not a segment.
  const Stretches collapsed{ { 120.0, 160.0 } };
  Colon c = MakeColon(collapsed, 2.5);
  Paint(c, 700.0f, [&](const Vec3& p) { return p.x() > -Half + R + 3.0 && p.x() < -Half + R + 9.0 && p.z() < 190.0; });
  Paint(c, -1000.0f, [&](const Vec3& p) {
    return std::abs(p.x() + Half) < 2.6 && std::abs(p.y()) < 2.6 && std::abs(p.z() - 140.0) < 2.6;
  });
  const ColonSegments r = FindColonCourse(c.HU.data(), c.Grid);
  ExpectCourse(r, collapsed);
  EXPECT_EQ(r.LeftOutComponents, 0);
  EXPECT_EQ(r.SmallComponents, 1);
}

TEST(ColonCourse, ACollapseLongerThanTheReachEndsTheChain)
{
  // 60 mm of tissue against a 40 mm reach: the chain is the rectum's segment alone and the other
  // is left out.
  Colon c = MakeColon({ { 100.0, 160.0 } }, 2.5);
  ColonCourseOptions o;
  o.MaxBridgeLength = 40.0;
  const ColonSegments r = FindColonCourse(c.HU.data(), c.Grid, o);
  ASSERT_EQ(r.Segments.size(), 1u);
  EXPECT_TRUE(r.Bridges.empty());
  EXPECT_EQ(r.LeftOutComponents, 1);
  EXPECT_NEAR(TrueArcAt(r.Centerline, r.Centerline.Length), 100.0, 5.0);
}

TEST(ColonCourse, Refusals)
{
  Colon c = MakeColon({ { 100.0, 130.0 } }, 2.5);
  std::vector<float> tissue(c.HU.size(), 40.0f);
  EXPECT_NE(ErrorMessage([&] { FindColonCourse(tissue.data(), c.Grid); }).find("no voxel below -800 HU"),
    std::string::npos);
  // An uncollapsed colon: one segment over the whole course, no gap, no bridge.
  const Colon whole = MakeColon({}, 2.5);
  const ColonSegments one = FindColonCourse(whole.HU.data(), whole.Grid);
  ASSERT_EQ(one.Segments.size(), 1u);
  EXPECT_TRUE(one.Gaps.empty() && one.Bridges.empty());
  EXPECT_NEAR(one.Segments[0].Length(), one.ColonLength(), 1e-9);
  // Air only along a side of the volume: outside the body.
  Colon outside = MakeColon({}, 2.5);
  std::fill(outside.HU.begin(), outside.HU.end(), 40.0f);
  Paint(outside, -1000.0f, [&](const Vec3& p) { return p.x() < -Half - R - 4.0; });
  EXPECT_NE(ErrorMessage([&] { FindColonCourse(outside.HU.data(), outside.Grid); })
              .find("colon course: no air inside the body"),
    std::string::npos);
  ImagingGrid empty = c.Grid;
  empty.Dimensions = { { 0, 4, 4 } };
  EXPECT_NE(ErrorMessage([&] { FindColonCourse(c.HU.data(), empty); }).find("volume is empty"),
    std::string::npos);
  EXPECT_NE(ErrorMessage([&] { FindColonCourse(static_cast<const float*>(nullptr), c.Grid); })
              .find("colon course: no CT"),
    std::string::npos);
  ColonCourseOptions bad;
  bad.MaxBridgeLength = 0.0;
  EXPECT_NE(ErrorMessage([&] { FindColonCourse(c.HU.data(), c.Grid, bad); }).find("MaxBridgeLength"),
    std::string::npos);
  std::vector<float> nan(c.HU);
  nan[5] = std::nanf("");
  EXPECT_NE(ErrorMessage([&] { FindColonCourse(nan.data(), c.Grid); }).find("non-finite"),
    std::string::npos);
}
