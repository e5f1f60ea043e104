// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapAutoView.h"
#include "tubemapLengthen.h"
#include "tubemapProjection.h"
#include "tubemapResample.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace tubemap;

TEST(SkeletonResample, EqualSpacingRadiusAndOriginalIndex)
{
  // A straight line sampled unevenly, with a linear radius: the resampled points must be equally
  // spaced, the radius and the fractional original index interpolated exactly.
  Polyline3 p = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.5, 0, 0), Vec3(10, 0, 0), Vec3(10.25, 0, 0) };
  std::vector<double> r = { 1.0, 2.0, 2.5, 11.0, 11.25 }; // r = 1 + x
  const Skeleton3 in = MakeSkeleton3(p, r);
  const Skeleton3 out = Resample(in, 1.0);
  ASSERT_EQ(out.Points.size(), 11u); // round(10.25) = 10 steps of 1.025
  for (std::size_t i = 0; i < out.Points.size(); ++i)
  {
    const double x = 1.025 * static_cast<double>(i);
    EXPECT_NEAR(out.Points[i].x(), x, 1e-12);
    EXPECT_NEAR(out.Radius[i], 1.0 + x, 1e-12);
    EXPECT_NEAR(out.ArcLength[i], x, 1e-12);
    // Fractional index: position within the input segment containing x.
    const double xs[] = { 0, 1, 1.5, 10, 10.25 };
    int j = 0;
    while (j < 3 && x > xs[j + 1])
    {
      ++j;
    }
    EXPECT_NEAR(out.OriginalIndex[i], j + (x - xs[j]) / (xs[j + 1] - xs[j]), 1e-9);
  }
  EXPECT_EQ(out.Points.back(), p.back());
  // Repeated points are skipped, not refused.
  Polyline3 rep = { Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 5), Vec3(0, 0, 5), Vec3(0, 0, 10) };
  const Skeleton3 out2 = Resample(MakeSkeleton3(rep), 1.0);
  ASSERT_EQ(out2.Points.size(), 11u);
  for (std::size_t i = 1; i < out2.Points.size(); ++i)
  {
    EXPECT_NEAR((out2.Points[i] - out2.Points[i - 1]).norm(), 1.0, 1e-12);
  }
}

TEST(SkeletonProjection, ViewPlanes)
{
  const ViewPlane s = SupineViewPlane();
  EXPECT_EQ(s.Right, Vec3(1, 0, 0));
  EXPECT_EQ(s.Up, Vec3(0, 0, 1));
  EXPECT_EQ(s.Normal, Vec3(0, -1, 0)); // the viewer is anterior (-y in LPS), looking along +y
  // The patient's left (+x) appears on the viewer's right, the head (+z) at the top.
  const Polyline2 q = ProjectPoints({ Vec3(10, 5, 0), Vec3(0, 5, 20) }, s);
  EXPECT_EQ(q[0], Vec2(10, 0));
  EXPECT_EQ(q[1], Vec2(0, 20));

  const ViewPlane m = MakeViewPlane(Vec3(2, 0, 0), Vec3(1, 3, 0));
  EXPECT_NEAR((m.Right - Vec3(1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.Up - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.Normal - Vec3(0, 0, 1)).norm(), 0, 1e-15);
  EXPECT_THROW(MakeViewPlane(Vec3(0, 0, 0), Vec3(0, 0, 1)), Error);
  EXPECT_THROW(MakeViewPlane(Vec3(1, 0, 0), Vec3(0, 0, 0)), Error);
  EXPECT_THROW(MakeViewPlane(Vec3(1, 0, 0), Vec3(-3, 0, 0)), Error);
  EXPECT_THROW(MakeViewPlane(Vec3(1, 0, 0), Vec3(0, NAN, 1)), Error);

  // A view direction: the normal points back at the viewer, up follows the hint.
  const ViewPlane d = ViewPlaneFromDirection(Vec3(0, 2, 0));
  EXPECT_NEAR((d.Right - s.Right).norm(), 0, 1e-15); // looking along +y = the supine view
  EXPECT_NEAR((d.Up - s.Up).norm(), 0, 1e-15);
  EXPECT_NEAR((d.Normal - s.Normal).norm(), 0, 1e-15);
  const ViewPlane top = ViewPlaneFromDirection(Vec3(0, 0, -1)); // hint parallel: fallback
  EXPECT_NO_THROW(ValidateViewPlane(top));
  EXPECT_NEAR(top.Normal.dot(Vec3(0, 0, 1)), 1.0, 1e-15);
  const ViewPlane tilted = ViewPlaneFromDirection(Vec3(1, 1, 1), Vec3(0, 0, 5));
  EXPECT_NO_THROW(ValidateViewPlane(tilted));
  EXPECT_GT(tilted.Up.z(), 0.0);
  EXPECT_NEAR(tilted.Up.dot(Vec3(1, 1, 1)), 0.0, 1e-15);
  EXPECT_THROW(ViewPlaneFromDirection(Vec3(0, 0, 0)), Error);
  EXPECT_THROW(ViewPlaneFromDirection(Vec3(INFINITY, 0, 0)), Error);
  EXPECT_THROW(ViewPlaneFromDirection(Vec3(1, 0, 0), Vec3(0, 0, 0)), Error);
}

TEST(SkeletonProjection, PlanarCurveUnchangedByProjectionAndLengthening)
{
  // A planar spiral in a tilted plane, seen along the plane's normal: projection is an
  // isometry and lengthening must give the projection back.
  const Eigen::Matrix3d rot =
    (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(-0.3, Vec3::UnitX()))
      .toRotationMatrix();
  Polyline3 c;
  std::vector<double> u, v;
  for (int i = 0; i < 600; ++i)
  {
    const double t = 0.02 * i;
    const double x = (5.0 + 3.0 * t) * std::cos(t), y = (5.0 + 3.0 * t) * std::sin(t);
    c.push_back(rot * Vec3(x, y, 0.0) + Vec3(10, -20, 30));
    u.push_back(x);
    v.push_back(y);
  }
  const ViewPlane plane = MakeViewPlane(rot.col(0), rot.col(1));
  const Skeleton3 s3 = MakeSkeleton3(c);
  const Skeleton2 proj = Project(s3, plane);
  const Vec2 offset = Vec2(plane.Right.dot(Vec3(10, -20, 30)), plane.Up.dot(Vec3(10, -20, 30)));
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    EXPECT_NEAR((proj.Points[i] - offset - Vec2(u[i], v[i])).norm(), 0.0, 1e-9);
  }
  const Skeleton2 len = Lengthen(s3, proj);
  double worst = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    worst = std::max(worst, (len.Points[i] - proj.Points[i]).norm());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(len.OriginalIndex, proj.OriginalIndex);
}

TEST(SkeletonLengthen, KeepsEveryLengthAndTurningAngleOnRandomCurves)
{
  skeltest::Random rng(5);
  for (int trial = 0; trial < 200; ++trial)
  {
    const Polyline3 raw = skeltest::RandomSmoothCurve(rng, rng.Int(2, 8), rng.Uniform(50, 500), 400);
    const Skeleton3 s3 = Resample(MakeSkeleton3(raw), rng.Uniform(0.5, 2.0));
    const ViewPlane plane = ViewPlaneFromDirection(Vec3(rng.Normal(), rng.Normal(), rng.Normal()));
    const Skeleton2 proj = Project(s3, plane);
    LengthenReport rep;
    const Skeleton2 len = Lengthen(s3, proj, &rep);
    ASSERT_EQ(len.Points.size(), s3.Points.size());
    const double l3 = PolylineLength(s3.Points), l2 = PolylineLength(len.Points);
    ASSERT_LE(std::abs(l2 - l3) / l3, 1e-9) << "trial " << trial;
    const std::vector<double> a0 = TurningAngles(proj.Points), a1 = TurningAngles(len.Points);
    for (std::size_t k = 0; k + 1 < s3.Points.size(); ++k)
    {
      const double d3 = (s3.Points[k + 1] - s3.Points[k]).norm();
      const double d2 = (len.Points[k + 1] - len.Points[k]).norm();
      ASSERT_LE(std::abs(d2 - d3) / d3, 1e-9) << "trial " << trial << " segment " << k;
      ASSERT_NEAR(a1[k], a0[k], 1e-9) << "trial " << trial << " point " << k;
    }
    EXPECT_NEAR(len.ArcLength.back(), s3.ArcLength.back(), 1e-9 * l3);
  }
}

TEST(SkeletonLengthen, DegenerateProjectedSegmentsReuseTheDirection)
{
  // A centerline with a straight part along the view direction (+y): those projected segments
  // have zero length and take the previous direction, so the lengthened curve runs straight on.
  Polyline3 c = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(2, 2, 0),
    Vec3(2, 2, 1) };
  const Skeleton3 s3 = MakeSkeleton3(c);
  const Skeleton2 proj = Project(s3, SupineViewPlane());
  LengthenReport rep;
  const Skeleton2 len = Lengthen(s3, proj, &rep);
  EXPECT_EQ(rep.DegenerateSegments, 2);
  const Vec2 expected[] = { Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0), Vec2(4, 0), Vec2(4, 1) };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR((len.Points[i] - expected[i]).norm(), 0.0, 1e-15) << i;
  }
  // Seen end-on, a straight centerline is all degenerate: a straight line along +x.
  Polyline3 line = { Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 3, 0) };
  const Skeleton3 l3 = MakeSkeleton3(line);
  const Skeleton2 l2 = Lengthen(l3, Project(l3, SupineViewPlane()));
  EXPECT_NEAR((l2.Points[2] - Vec2(3, 0)).norm(), 0.0, 1e-15);
}

TEST(SkeletonAutoView, FindsTheViewThatUntanglesAPlanarCurve)
{
  // A planar spiral tilted in 3D projects without any intersection only near its own normal.
  const Eigen::Matrix3d rot =
    Eigen::AngleAxisd(1.1, Vec3(1, -1, 0.5).normalized()).toRotationMatrix();
  Polyline3 c;
  for (int i = 0; i < 1200; ++i)
  {
    const double t = 0.01 * i;
    const double r = 20.0 + 6.0 * t;
    c.push_back(rot * Vec3(r * std::cos(t), r * std::sin(t), 0.0));
  }
  const Skeleton3 s3 = Resample(MakeSkeleton3(c), 1.0);
  // Seen along the plane (edge-on) the spiral overlaps itself heavily.
  const Vec3 normal = rot.col(2);
  // Arms 6 * 2 pi = 37.7 mm apart, radius 17 mm: the tubes overlap once the view is tilted
  // by more than acos(34 / 37.7) = 26 degrees from the normal.
  AutoViewOptions o;
  o.DefaultRadius = 17.0;
  const AutoViewResult best = FindBestViewPlane(s3, o);
  EXPECT_EQ(best.Score.Intersections, 0);
  EXPECT_EQ(best.Score.Overlap, 0.0);
  EXPECT_GT(std::abs(best.ViewDirection.dot(normal)), std::cos(2.0 * 3.14159265 / 180.0)); // the least foreshortened view
  EXPECT_GE(best.ViewDirection.dot(o.PreferredViewDirection), 0.0);
  EXPECT_NO_THROW(ValidateViewPlane(best.Plane));
  // The score it reports is the score of the plane it returns.
  const ViewScore again = ScoreView(s3, best.Plane, o.DefaultRadius);
  EXPECT_EQ(again.Intersections, best.Score.Intersections);
  EXPECT_NEAR(again.Overlap, best.Score.Overlap, 1e-9);
  EXPECT_NEAR(again.ProjectedLength, best.Score.ProjectedLength, 1e-9);
  // It is no worse than the supine view.
  EXPECT_FALSE(ScoreView(s3, SupineViewPlane(), o.DefaultRadius) < best.Score);
  std::printf("auto view: %lld evaluations, intersections %lld, overlap %.3f mm, angle to normal %.2f deg\n",
    static_cast<long long>(best.Evaluations), static_cast<long long>(best.Score.Intersections),
    best.Score.Overlap, std::acos(std::min(1.0, std::abs(best.ViewDirection.dot(normal)))) * 180 / 3.14159265);
}
