// SPDX-License-Identifier: BSD-3-Clause
// The fly-through cameras (tubemapFlyThrough.h): positions on the centerline, bounded turning,
// no roll, both directions, clearance against the wall, and the named errors.
#include "tubemapFlyThrough.h"

#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapError.h"
#include "tubemapReadingTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace tubemap;
using namespace tubemap::reading;

namespace
{
constexpr double Pi = 3.14159265358979323846;

double Angle(const Vec3& a, const Vec3& b)
{
  return std::acos(std::max(-1.0, std::min(1.0, a.dot(b))));
}

// Distance from p to the polyline.
double DistanceToPolyline(const Vec3& p, const Polyline3& line)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < line.size(); ++i)
  {
    const Vec3 d = line[i] - line[i - 1];
    const double t = std::max(0.0, std::min(1.0, (p - line[i - 1]).dot(d) / d.squaredNorm()));
    best = std::min(best, (p - (line[i - 1] + t * d)).norm());
  }
  return best;
}

// An L: 100 mm along x, a right-angle corner, 100 mm along y (in the z = 0 plane).
Polyline3 LShape()
{
  Polyline3 c;
  for (int i = 0; i <= 100; ++i)
  {
    c.emplace_back(i, 0, 0);
  }
  for (int i = 1; i <= 100; ++i)
  {
    c.emplace_back(100, i, 0);
  }
  return c;
}
}

TEST(FlyThrough, StraightCenterlineLooksAlongItWithoutRoll)
{
  Polyline3 c;
  for (int i = 0; i <= 50; ++i)
  {
    c.emplace_back(0, 0, 2.0 * i);
  }
  FlyThroughOptions o;
  o.UpHint = Vec3(0, 1, 0);
  const FlyThrough f = ComputeFlyThrough(c, nullptr, o);
  ASSERT_EQ(f.Antegrade.Frames.size(), 101u); // 100 mm at 1 mm
  ASSERT_EQ(f.Retrograde.Frames.size(), 101u);
  for (const CameraFrame& k : f.Antegrade.Frames)
  {
    EXPECT_NEAR(k.Direction.z(), 1.0, 1e-12);
    EXPECT_NEAR(k.Up.y(), 1.0, 1e-12);
    EXPECT_NEAR(k.Position.x(), 0.0, 1e-12);
    EXPECT_NEAR(k.Position.z(), k.ArcLength, 1e-9);
    EXPECT_EQ(k.FieldOfViewDegrees, 90.0);
    EXPECT_TRUE(std::isnan(k.Clearance));
  }
  for (const CameraFrame& k : f.Retrograde.Frames)
  {
    EXPECT_NEAR(k.Direction.z(), -1.0, 1e-12);
    EXPECT_NEAR(k.Position.z(), k.ArcLength, 1e-9); // arc length from the centerline's first point
  }
  EXPECT_NEAR(f.Retrograde.Frames.front().Position.z(), 100.0, 1e-12);
  EXPECT_FALSE(f.Retrograde.Antegrade);
  EXPECT_TRUE(f.Antegrade.Antegrade);
}

TEST(FlyThrough, CornerTurnIsBoundedPerMillimetreAndFramesStayOrthonormal)
{
  const Polyline3 c = LShape();
  for (double bound : { 1.0, 3.0, 10.0 })
  {
    FlyThroughOptions o;
    o.MaxTurnDegreesPerMM = bound;
    o.StepMM = 0.5;
    o.UpHint = Vec3(0, 0, 1);
    const FlyThrough f = ComputeFlyThrough(c, nullptr, o);
    for (const CameraPath* p : { &f.Antegrade, &f.Retrograde })
    {
      double total = 0;
      for (size_t i = 0; i < p->Frames.size(); ++i)
      {
        const CameraFrame& k = p->Frames[i];
        EXPECT_NEAR(k.Direction.norm(), 1.0, 1e-9);
        EXPECT_NEAR(k.Up.norm(), 1.0, 1e-9);
        EXPECT_NEAR(k.Up.dot(k.Direction), 0.0, 1e-9);
        // A planar path turning about z: the up (z) is transported unchanged, no roll.
        EXPECT_NEAR(k.Up.z(), 1.0, 1e-9) << "frame " << i;
        EXPECT_LT(DistanceToPolyline(k.Position, c), 1e-9) << "positions are on the centerline";
        if (i > 0)
        {
          const double step = (k.Position - p->Frames[i - 1].Position).norm();
          EXPECT_LE(step, 0.5 + 1e-9);
          const double turn = Angle(k.Direction, p->Frames[i - 1].Direction) * 180 / Pi;
          EXPECT_LE(turn, bound * 0.5 * (1 + 1e-9)) << "frame " << i << " bound " << bound;
          total += turn;
        }
      }
      // It does turn the whole corner.
      EXPECT_NEAR(total, 90.0, 1e-6) << bound;
      EXPECT_NEAR(Angle(p->Frames.back().Direction, p->Antegrade ? Vec3(0, 1, 0) : Vec3(-1, 0, 0)), 0.0, 1e-9);
      EXPECT_LE(p->MaxTurnDegreesPerMM, bound * (1 + 1e-9));
      EXPECT_GT(p->MaxTurnDegreesPerMM, 0.5 * bound); // the corner saturates the bound
    }
  }
}

TEST(FlyThrough, ClearanceIsMeasuredAndEndsAtTheWallAreTrimmed)
{
  // A tube of radius 10 for z in [0, 100] (64-gon rings); the axis, 3 mm beyond each open end
  // (where the rim is over 10 mm away): the clearance inside is the polygon's apothem.
  const TriMesh wall = readingtest::Tube(0, 100, 100, 64, [](double) { return 10.0; });
  Polyline3 c = { Vec3(0, 0, -3), Vec3(0, 0, 103) };
  const FlyThrough f = ComputeFlyThrough(c, &wall, {});
  const double apothem = 10.0 * std::cos(Pi / 64);
  for (const CameraFrame& k : f.Antegrade.Frames)
  {
    if (k.Position.z() >= 0 && k.Position.z() <= 100)
    {
      EXPECT_NEAR(k.Clearance, apothem, 1e-9);
    }
  }
  EXPECT_NEAR(f.Antegrade.MinClearance, apothem, 1e-9);
  EXPECT_EQ(f.Antegrade.TrimmedFrames, 0); // outside the ends the rim is still 10 mm away
  EXPECT_EQ(f.Antegrade.ClearanceViolations, 0);

  // A centerline that runs into the wall at its end: the last cameras are within 1 mm of it.
  Polyline3 bent = { Vec3(0, 0, 50), Vec3(9.6, 0, 50) };
  FlyThroughOptions o;
  o.StepMM = 0.1;
  const CameraPath p = ComputeCameraPath(bent, &wall, o);
  EXPECT_GT(p.TrimmedFrames, 0);
  for (const CameraFrame& k : p.Frames)
  {
    EXPECT_GE(k.Clearance, 1.0);
  }
  EXPECT_GE(p.MinClearance, 1.0);
}

TEST(FlyThrough, BadInputIsNamed)
{
  const Polyline3 c = LShape();
  auto fails = [&](const Polyline3& line, FlyThroughOptions o, const char* phrase) {
    const std::string m = testsupport::ErrorMessage([&] { ComputeFlyThrough(line, nullptr, o); });
    EXPECT_NE(m.find(phrase), std::string::npos) << phrase << ": " << m;
  };
  FlyThroughOptions o;
  fails(Polyline3{ Vec3(0, 0, 0) }, o, "at least 2");
  fails(Polyline3{ Vec3(0, 0, 0), Vec3(0, 0, std::nan("")) }, o, "not finite");
  fails(Polyline3{ Vec3(0, 0, 0), Vec3(0, 0, 0.5) }, o, "shorter than the step");
  // One bad option at a time, each from the defaults.
  const std::vector<std::pair<std::function<void(FlyThroughOptions&)>, const char*>> badOptions = {
    { [](FlyThroughOptions& b) { b.FieldOfViewDegrees = 180; }, "field of view" },
    { [](FlyThroughOptions& b) { b.FieldOfViewDegrees = 0; }, "field of view" },
    { [](FlyThroughOptions& b) { b.StepMM = 0; }, "step" },
    { [](FlyThroughOptions& b) { b.MaxTurnDegreesPerMM = 0; }, "maximum turn" },
    { [](FlyThroughOptions& b) { b.UpHint = Vec3::Zero(); }, "up hint" },
  };
  for (const auto& bad : badOptions)
  {
    FlyThroughOptions b;
    bad.first(b);
    fails(c, b, bad.second);
  }
  // A centerline lying on the wall (along a line of ring vertices): no camera is 1 mm away.
  const TriMesh wall = readingtest::Tube(0, 100, 100, 64, [](double) { return 10.0; });
  const std::string m = testsupport::ErrorMessage(
    [&] { ComputeCameraPath(Polyline3{ Vec3(10, 0, 10), Vec3(10, 0, 90) }, &wall, {}); });
  EXPECT_NE(m.find("within"), std::string::npos) << "a centerline on the wall: " << m;
}
