// SPDX-License-Identifier: BSD-3-Clause
// Bad input gives a clear tubemap::Error (never a crash, a hang or a silent wrong answer).
#include "tubemapAutoView.h"
#include "tubemapLengthen.h"
#include "tubemapProjection.h"
#include "tubemapResample.h"
#include "tubemapSkeletonLayout.h"
#include "../../Common/Testing/tubemapTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace tubemap;
using testsupport::ErrorMessage;

namespace
{

#define EXPECT_ERROR_CONTAINS(expr, text)                                                          \
  do                                                                                               \
  {                                                                                                \
    const std::string msg_ = ErrorMessage([&] { (void)(expr); });                                       \
    EXPECT_NE(msg_.find(text), std::string::npos) << "message: " << msg_;                          \
  } while (0)

Polyline3 Curve(int n)
{
  Polyline3 p;
  for (int i = 0; i < n; ++i)
  {
    p.push_back(Vec3(i, 0.1 * i * i, 0.0));
  }
  return p;
}
}

TEST(SkeletonBadInput, TooFewPoints)
{
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(Curve(2)), "centerline has 2 points; at least 3 are needed");
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(Curve(1)), "centerline has 1 point;");
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(Polyline3{}), "centerline has 0 points");
  EXPECT_ERROR_CONTAINS(Resample(Skeleton3{}), "at least 3 are needed");
}

TEST(SkeletonBadInput, NonFiniteCoordinates)
{
  for (double bad : { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity() })
  {
    Polyline3 p = Curve(10);
    p[4].y() = bad;
    EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p), "centerline point 4 has a non-finite coordinate");
  }
  Polyline3 huge = Curve(5);
  huge[2].x() = 1e308;
  huge[3].x() = -1e308;
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(huge), "overflows");
}

TEST(SkeletonBadInput, RepeatedPointsAndZeroLength)
{
  Polyline3 same(5, Vec3(1, 2, 3));
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(same), "zero length");
  // Repeated consecutive points: the resampler skips them, lengthening (which needs a 3D
  // segment direction) refuses them with the indices.
  Polyline3 rep = Curve(6);
  rep[3] = rep[2];
  EXPECT_NO_THROW(ComputeSkeletonLayout(rep));
  const Skeleton3 s = MakeSkeleton3(rep);
  EXPECT_ERROR_CONTAINS(Lengthen(s, Project(s, SupineViewPlane())), "points 2 and 3 coincide");
}

TEST(SkeletonBadInput, RadiusAndOptions)
{
  const Polyline3 p = Curve(10);
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, std::vector<double>(9, 1.0)), "10 points but 9 radius values");
  std::vector<double> r(10, 1.0);
  r[7] = -1.0;
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, r), "radius at point 7 is -1");
  r[7] = std::nan("");
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, r), "radius at point 7");
  SkeletonLayoutOptions o;
  o.ResampleSpacing = 0.0;
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "spacing is 0");
  o.ResampleSpacing = 1e-12;
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "50 million");
}

TEST(SkeletonBadInput, ZeroOrParallelViewVectors)
{
  const Polyline3 p = Curve(10);
  SkeletonLayoutOptions o;
  o.View = ViewMode::Direction;
  o.ViewDirection = Vec3(0, 0, 0);
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "view direction is zero");
  o.ViewDirection = Vec3(0, std::nan(""), 1);
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "non-finite");
  o.View = ViewMode::RightUp;
  o.Right = Vec3(1, 1, 0);
  o.Up = Vec3(2, 2, 0);
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "parallel");
  o.Up = Vec3(0, 0, 0);
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "up vector is zero");
  o.View = ViewMode::Automatic;
  o.Auto.PreferredViewDirection = Vec3(0, 0, 0);
  EXPECT_ERROR_CONTAINS(ComputeSkeletonLayout(p, {}, o), "preferred view direction is zero");
  ViewPlane broken = SupineViewPlane();
  broken.Up = Vec3(0, 0, 2);
  EXPECT_ERROR_CONTAINS(Project(MakeSkeleton3(p), broken), "not orthonormal");
}

TEST(SkeletonBadInput, MismatchedStages)
{
  const Skeleton3 s = MakeSkeleton3(Curve(10));
  Skeleton2 proj = Project(s, SupineViewPlane());
  proj.Points.pop_back();
  EXPECT_ERROR_CONTAINS(Lengthen(s, proj), "the projection has 9 points but the 3D skeleton has 10");
}
