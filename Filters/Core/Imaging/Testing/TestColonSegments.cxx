// SPDX-License-Identifier: BSD-3-Clause
// The colon's air segments on an analytic U-shaped colon with two collapsed stretches: segments
// in colon order (not in head-feet order: the two collapses lie at the same height on the two
// legs), their intervals and the gaps against the known arc lengths, small pockets left out,
// air outside the label ignored, and the refusals.
#include "tubemapColonSegments.h"

#include "ColonTestScene.h"
#include "../../Common/Testing/tubemapTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace tubemap;
using namespace tubemap::colonscene;
using testsupport::ErrorMessage;

TEST(ColonSegments, CollapsedStretchesGiveSegmentsInColonOrder)
{
  // The second collapse is on leg B at the same height as the first on leg A.
  const std::vector<std::pair<double, double>> collapsed{ { 100.0, 130.0 }, { 400.0, 440.0 } };
  Colon c = MakeColon(collapsed, 1.5);
  // A 0.2 mL air pocket inside the first collapse (below the 1 mL minimum) and an air block
  // outside the label (the body's outside air), both to be left out.
  for (Index v = 0; v < c.Grid.VoxelCount(); ++v)
  {
    double s = 0.0, d = 0.0;
    const Index i = v % c.Grid.Dimensions[0];
    const Index j = (v / c.Grid.Dimensions[0]) % c.Grid.Dimensions[1];
    const Index k = v / (c.Grid.Dimensions[0] * c.Grid.Dimensions[1]);
    const Vec3 p = c.Grid.Point(i, j, k);
    Nearest(p, s, d);
    if (s > 112.0 && s < 118.0 && d < 3.0)
    {
      c.HU[v] = -1000.0f;
    }
    if (p.x() < -Half - R - 4.0)
    {
      c.HU[v] = -1000.0f;
    }
  }
  const ColonSegments r = FindColonSegments(c.HU.data(), c.Label.data(), c.Grid);
  std::printf("colon %.1f mm (true %.1f), %zu segments, %zu gaps, %lld small\n", r.ColonLength(),
    Total, r.Segments.size(), r.Gaps.size(), static_cast<long long>(r.SmallComponents));
  // The label's centerline runs tip to tip: its length is the axis minus about a radius at each
  // tip (it starts and ends on the caps' walls, see tubemapLumenCenterline.h) and no more.
  EXPECT_NEAR(r.ColonLength(), Total, 8.0);
  ASSERT_EQ(r.Segments.size(), 3u);
  EXPECT_EQ(r.SmallComponents, 1);
  const double want[3][2] = { { 0.0, 100.0 }, { 130.0, 400.0 }, { 440.0, Total } };
  for (int q = 0; q < 3; ++q)
  {
    const ColonSegment& seg = r.Segments[static_cast<std::size_t>(q)];
    const double a = TrueArcAt(r.Centerline, seg.StartArc), b = TrueArcAt(r.Centerline, seg.EndArc);
    std::printf("segment %d: %.1f - %.1f mm on the centerline, %.1f - %.1f on the axis (true "
                "%.1f - %.1f), %.1f mL\n", q, seg.StartArc, seg.EndArc, a, b, want[q][0],
      want[q][1], seg.Volume / 1000.0);
    // Within 5 mm (issue 24); the colon's two ends within the centerline's tip offset (it
    // starts and ends on the caps' walls, up to a radius from the axis end).
    EXPECT_NEAR(a, want[q][0], q == 0 ? 5.0 + R : 5.0);
    EXPECT_NEAR(b, want[q][1], q == 2 ? 5.0 + R : 5.0);
    double ss = 0.0, dd = 0.0;
    Nearest(seg.SeedPoint, ss, dd);
    EXPECT_LT(dd, R);
    EXPECT_GT(ss, want[q][0]);
    EXPECT_LT(ss, want[q][1]);
  }
  ASSERT_EQ(r.Gaps.size(), 2u);
  for (std::size_t q = 0; q < 2; ++q)
  {
    EXPECT_NEAR(TrueArcAt(r.Centerline, r.Gaps[q].StartArc), collapsed[q].first, 5.0);
    EXPECT_NEAR(TrueArcAt(r.Centerline, r.Gaps[q].EndArc), collapsed[q].second, 5.0);
  }
  EXPECT_EQ(r.LongestSegment(), 1);
  EXPECT_NEAR(r.AirLengthFraction(), (Total - 70.0) / Total, 0.03);
}

TEST(ColonSegments, OneSegmentWithoutCollapse)
{
  Colon c = MakeColon({}, 2.0);
  const ColonSegments r = FindColonSegments(c.HU.data(), c.Label.data(), c.Grid);
  ASSERT_EQ(r.Segments.size(), 1u);
  EXPECT_TRUE(r.Gaps.empty());
  EXPECT_GT(r.AirLengthFraction(), 0.97);
}

TEST(ColonSegments, Refusals)
{
  Colon c = MakeColon({}, 2.0);
  std::vector<std::uint8_t> none(c.Label.size(), 0);
  EXPECT_NE(ErrorMessage([&] { FindColonSegments(c.HU.data(), none.data(), c.Grid); })
              .find("colon label has no voxel"), std::string::npos);
  std::vector<float> tissue(c.HU.size(), 40.0f);
  EXPECT_NE(ErrorMessage([&] { FindColonSegments(tissue.data(), c.Label.data(), c.Grid); })
              .find("no air in the colon label"), std::string::npos);
  ColonSegmentsOptions bad;
  bad.MaxArcJump = 0.0;
  EXPECT_NE(ErrorMessage([&] { FindColonSegments(c.HU.data(), c.Label.data(), c.Grid, bad); })
              .find("MaxArcJump"), std::string::npos);
}

TEST(ColonSegments, ALabelInPiecesIsChainedByBridges)
{
  // The label misses [350, 365) on leg B (as where a CT slab or a segmentation breaks it) and
  // the lumen is collapsed over [340, 375): two label pieces, one bridge across the straight leg.
  Colon c = MakeColon({ { 340.0, 375.0 } }, 1.5);
  for (Index v = 0; v < c.Grid.VoxelCount(); ++v)
  {
    const Index i = v % c.Grid.Dimensions[0];
    const Index j = (v / c.Grid.Dimensions[0]) % c.Grid.Dimensions[1];
    const Index k = v / (c.Grid.Dimensions[0] * c.Grid.Dimensions[1]);
    double s = 0.0, d = 0.0;
    Nearest(c.Grid.Point(i, j, k), s, d);
    if (s >= 350.0 && s < 365.0)
    {
      c.Label[v] = 0;
    }
  }
  const ColonSegments r = FindColonSegments(c.HU.data(), c.Label.data(), c.Grid);
  EXPECT_EQ(r.LabelPieces, 2);
  ASSERT_EQ(r.Bridges.size(), 1u);
  // The bridge spans the missing 15 mm plus the two tips' offsets (about a radius each, as the
  // pieces' centerlines end on their caps' walls), within the colon's length.
  const double bs = TrueArcAt(r.Centerline, r.Bridges[0].first);
  const double be = TrueArcAt(r.Centerline, r.Bridges[0].second);
  std::printf("bridge %.1f - %.1f mm on the axis, colon %.1f mm (true %.1f)\n", bs, be,
    r.ColonLength(), Total);
  EXPECT_NEAR(bs, 350.0, R + 3.0);
  EXPECT_NEAR(be, 365.0, R + 3.0);
  EXPECT_NEAR(r.ColonLength(), Total, 2.0 * R + 8.0);
  ASSERT_EQ(r.Segments.size(), 2u);
  ASSERT_EQ(r.Gaps.size(), 1u);
  EXPECT_NEAR(TrueArcAt(r.Centerline, r.Gaps[0].StartArc), 340.0, 5.0);
  EXPECT_NEAR(TrueArcAt(r.Centerline, r.Gaps[0].EndArc), 375.0, 5.0);
}
