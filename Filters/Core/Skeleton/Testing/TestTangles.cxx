// SPDX-License-Identifier: BSD-3-Clause
// Hand-made examples of the three intersection types of paper 3.3: classification and the
// correction of each.
#include "tubemapTangles.h"
#include "tubemapUntangle.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

namespace
{
// Appends points from a to b (exclusive of a) every `step`.
void Line(Polyline2& p, const Vec2& b, double step)
{
  const Vec2 a = p.back();
  const int k = std::max(1, static_cast<int>(std::round((b - a).norm() / step)));
  for (int i = 1; i <= k; ++i)
  {
    p.push_back(a + (b - a) * (static_cast<double>(i) / k));
  }
}

std::vector<TangleEvent> Events(const Polyline2& p)
{
  return ClassifyIntersections(p, FindSelfIntersections(p));
}

double MaxSegmentChange(const Polyline2& a, const Polyline2& b)
{
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < a.size(); ++k)
  {
    worst = std::max(worst, std::abs((a[k + 1] - a[k]).norm() - (b[k + 1] - b[k]).norm()));
  }
  return worst;
}
}

TEST(SkeletonTangles, AbutmentIsClassifiedAndAveraged)
{
  // A straight strand along y = 0, then a parallel one back at y = 1 whose point 14 pokes
  // through segment 7 of the first strand (both of its segments cross that one segment).
  Polyline2 p;
  for (int x = 0; x <= 10; ++x)
  {
    p.push_back(Vec2(x, 0));
  }
  p.push_back(Vec2(10, 1));
  p.push_back(Vec2(9, 1));
  p.push_back(Vec2(7.8, 1));
  p.push_back(Vec2(7.5, -0.3)); // point 14
  p.push_back(Vec2(7.2, 1));
  Line(p, Vec2(0, 1), 1.0);
  const auto xs = FindSelfIntersections(p);
  ASSERT_EQ(xs.size(), 2u);
  EXPECT_EQ(xs[0].SegmentA, 7);
  EXPECT_EQ(xs[1].SegmentA, 7);
  const auto events = ClassifyIntersections(p, xs);
  const Index chosen = SelectCorrection(events);
  ASSERT_GE(chosen, 0);
  EXPECT_EQ(events[chosen].Type, TangleType::Abutment);
  EXPECT_EQ(events[chosen].OffendingPoint, 14);
  EXPECT_EQ(events[chosen].ListPosition, 0); // the first consecutive pair already is one
  ApplyCorrection(p, events[chosen]);
  EXPECT_NEAR((p[14] - Vec2(7.5, 1)).norm(), 0.0, 1e-15);
  EXPECT_EQ(CountSelfIntersections(p), 0);
}

TEST(SkeletonTangles, FoldBackIsAnAbutmentOfItsVertex)
{
  // The path turns back by 180 degrees at point 2: segments 1 and 2 overlap.
  Polyline2 p = { Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1.5, 0) };
  const auto events = Events(p);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Type, TangleType::Abutment);
  EXPECT_EQ(events[0].OffendingPoint, 2);
  EXPECT_EQ(events[0].ListPosition, -1);
  ApplyCorrection(p, events[0]);
  EXPECT_EQ(p[2], Vec2(1.25, 0));
  EXPECT_EQ(CountSelfIntersections(p), 0);
  // Followed by more points, the fold's far end also touches segment 1 (a second, ordinary
  // intersection); the fold-back abutment still comes first and fixes both.
  Polyline2 q = { Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1.5, 0), Vec2(1.5, 1) };
  const auto e2 = Events(q);
  ASSERT_EQ(e2.size(), 2u);
  EXPECT_EQ(e2[SelectCorrection(e2)].OffendingPoint, 2);
  ApplyCorrection(q, e2[SelectCorrection(e2)]);
  EXPECT_EQ(CountSelfIntersections(q), 0);
}

TEST(SkeletonTangles, LoopIsClassifiedAndReflected)
{
  // A curl: right along y = 0, up and round, back down through the first strand at (3, 0).
  Polyline2 p = { Vec2(0, 0) };
  Line(p, Vec2(4, 0), 0.5);
  Line(p, Vec2(5, 1), 0.5);
  Line(p, Vec2(4, 2), 0.5);
  Line(p, Vec2(3.2, 1.1), 0.5);
  Line(p, Vec2(3.2, -0.9), 0.5); // crosses y = 0 at x = 3.2, between samples
  Line(p, Vec2(5, -2), 0.5);
  Line(p, Vec2(8, -2), 0.5);
  const auto xs = FindSelfIntersections(p);
  ASSERT_EQ(xs.size(), 1u);
  const auto events = ClassifyIntersections(p, xs);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].Type, TangleType::Loop);
  EXPECT_EQ(events[0].First, events[0].Second);
  EXPECT_EQ(events[0].Region().front(), xs[0].SegmentA + 1);
  EXPECT_EQ(events[0].Region().back(), xs[0].SegmentB);
  EXPECT_NEAR((events[0].AxisFrom - Vec2(3.2, 0)).norm(), 0.0, 1e-12);
  // The paper's correction (pure reflection) removes it.
  Polyline2 q = p;
  ApplyCorrection(q, events[0], false);
  EXPECT_EQ(CountSelfIntersections(q), 0);
  // With the joint repair the segment lengths are all kept.
  Polyline2 r = p;
  ApplyCorrection(r, events[0], true);
  EXPECT_LT(MaxSegmentChange(p, r), 1e-12);
  UntangleReport rep;
  const Skeleton2 u = Untangle(MakeSkeleton2(p), {}, &rep);
  EXPECT_EQ(rep.FinalIntersections, 0);
  EXPECT_GE(rep.Loops, 1);
  EXPECT_LT(MaxSegmentChange(p, u.Points), 1e-12); // loops only: lengths exact
}

TEST(SkeletonTangles, CrossingIsClassifiedAndReflected)
{
  // Two strands: y = 0 going right, then y = 1 coming back left with a smooth dip to y = -1
  // between x = 3 and x = 7, crossing the first strand twice.
  Polyline2 p = { Vec2(0, 0) };
  Line(p, Vec2(10, 0), 0.25);
  Line(p, Vec2(10, 1), 0.25);
  for (double x = 9.75; x >= -1e-9; x -= 0.25)
  {
    // Zeros at x = 4.1 and 6.1, away from the samples.
    const double y = (x > 3.1 && x < 7.1) ? std::cos((x - 3.1) * 3.14159265358979 / 2) : 1.0;
    p.push_back(Vec2(x, y));
  }
  const auto xs = FindSelfIntersections(p);
  ASSERT_EQ(xs.size(), 2u);
  const auto events = ClassifyIntersections(p, xs);
  // List order: the two crossings on strand 1, then on strand 2. The first pair is a
  // crossing, the middle pair (the way round via x = 10) a loop, the last a crossing.
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].Type, TangleType::Crossing);
  EXPECT_EQ(events[1].Type, TangleType::Loop);
  EXPECT_EQ(events[2].Type, TangleType::Crossing);
  // The paper picks the loop (higher priority); the crossing correction on its own: the
  // points of both strands between the two intersections are reflected through the line
  // through them (here y = 0), which lifts the dip above the first strand.
  EXPECT_EQ(events[SelectCorrection(events)].Type, TangleType::Loop);
  const TangleEvent& c = events[0];
  EXPECT_NEAR(std::abs(c.AxisFrom.y()) + std::abs(c.AxisTo.y()), 0.0, 1e-12);
  Polyline2 q = p;
  ApplyCorrection(q, c, false);
  EXPECT_EQ(CountSelfIntersections(q), 0);
  for (Index i : c.Region())
  {
    EXPECT_GE(q[i].y(), -1e-12);
  }
  // With the joint repair the lengths are kept (the repaired joints may touch strand 1
  // again; the untangling loop then continues).
  Polyline2 r = p;
  ApplyCorrection(r, c, true);
  EXPECT_LT(MaxSegmentChange(p, r), 1e-12);
  UntangleReport rep;
  Untangle(MakeSkeleton2(p), {}, &rep);
  EXPECT_EQ(rep.FinalIntersections, 0);
}

TEST(SkeletonTangles, CrossingChosenWhenNoLoopOrAbutmentExists)
{
  // A figure of two strands crossing twice where both ends of the lens are closed by further
  // crossings: a path that weaves twice through a straight strand. Every consecutive pair is
  // then a crossing (no loop: the path between the two visits of any intersection meets
  // another one).
  Polyline2 p = { Vec2(0, 0) };
  Line(p, Vec2(20, 0), 0.5); // strand 1
  Line(p, Vec2(20, 6), 0.5);
  Line(p, Vec2(-2, 6), 0.5);
  // strand 2 comes down at x = -2 and weaves along y = 0 from left to right as a sine.
  Line(p, Vec2(-2, 0.0), 0.5);
  for (double x = -1.75; x <= 18.0 + 1e-9; x += 0.25)
  {
    p.push_back(Vec2(x, 2.0 * std::sin((x - 0.1) * 3.14159265358979 / 4.0)));
  }
  Line(p, Vec2(18.3, -4), 0.5);
  const auto xs = FindSelfIntersections(p);
  ASSERT_GE(xs.size(), 4u);
  const auto events = ClassifyIntersections(p, xs);
  for (const auto& e : events)
  {
    EXPECT_NE(e.Type, TangleType::Abutment);
  }
  UntangleReport rep;
  const Skeleton2 u = Untangle(MakeSkeleton2(p), {}, &rep);
  EXPECT_EQ(rep.FinalIntersections, 0);
  std::printf("weave: %zu intersections, %lld corrections (%lld loops, %lld crossings)\n",
    xs.size(), static_cast<long long>(rep.Iterations), static_cast<long long>(rep.Loops),
    static_cast<long long>(rep.Crossings));
}

TEST(SkeletonTangles, RepairJointKeepsBothLengths)
{
  Polyline2 p = { Vec2(0, 0), Vec2(0.3, 0.2), Vec2(2, 0) };
  ASSERT_TRUE(RepairJoint(p, 1, 1.2, 1.1));
  EXPECT_NEAR((p[1] - p[0]).norm(), 1.2, 1e-12);
  EXPECT_NEAR((p[2] - p[1]).norm(), 1.1, 1e-12);
  EXPECT_GT(p[1].y(), 0.0); // the nearer of the two solutions
  EXPECT_FALSE(RepairJoint(p, 1, 0.5, 0.5)); // too short to reach
  EXPECT_FALSE(RepairJoint(p, 0, 1.0, 1.0)); // an end point
}
