// SPDX-License-Identifier: BSD-3-Clause
// The camera field of section 5.3 (tubemapMapCameras.h): continuous over the map, on the
// centerline, set back from its ends, and refusing bad input.
#include "tubemapError.h"
#include "tubemapMapCameras.h"
#include "../../Common/Testing/tubemapTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

using namespace tubemap;
using testsupport::ErrorMessage;

namespace
{
// A cut-open tube in its rectangle map: (nx + 1) x (ny + 1) vertices on [0, w] x [0, h] (x along
// the tube), jittered inside, two triangles per cell; the boundary loop counter-clockwise.
struct RectangleMesh
{
  Polyline2 Positions;
  std::vector<Triangle> Triangles;
  std::vector<Index> Loop;
  std::vector<double> Parameter; // per vertex: s on the boundary, NaN inside
};

RectangleMesh Rectangle(int nx, int ny, double w, double h, double length, bool mirrored)
{
  RectangleMesh m;
  auto id = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const bool interior = i > 0 && i < nx && j > 0 && j < ny;
      const double dx = interior ? 0.3 * std::sin(3.1 * i + 1.7 * j) : 0.0;
      const double x = (i + dx) * w / nx;
      m.Positions.emplace_back(mirrored ? w - x : x, j * h / ny);
      // The correspondence of the two cut sides differs a little (as the smoothing along each
      // side of a real cut does), and is not exactly linear in x.
      double s = std::nan("");
      if (!interior)
      {
        const double u = static_cast<double>(i) / nx;
        s = length * (u + 0.01 * std::sin(M_PI * u) * (j == 0 ? 1.0 : -1.0));
      }
      m.Parameter.push_back(s);
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  for (int i = 0; i < nx; ++i)
    m.Loop.push_back(id(i, 0));
  for (int j = 0; j < ny; ++j)
    m.Loop.push_back(id(nx, j));
  for (int i = nx; i > 0; --i)
    m.Loop.push_back(id(i, ny));
  for (int j = ny; j > 0; --j)
    m.Loop.push_back(id(0, j));
  return m;
}

// A centerline of `length` mm: straight along z, then a quarter circle of radius `bend`.
Polyline3 BentLine(double length, double bend)
{
  Polyline3 c;
  const double straight = 0.5 * length;
  for (double s = 0; s <= length + 1e-9; s += 1.0)
  {
    if (s <= straight)
    {
      c.emplace_back(0, 0, s);
    }
    else
    {
      const double a = (s - straight) / bend;
      c.emplace_back(bend * (1 - std::cos(a)), 0, straight + bend * std::sin(a));
    }
  }
  return c;
}

std::set<std::pair<Index, Index>> Edges(const std::vector<Triangle>& triangles)
{
  std::set<std::pair<Index, Index>> e;
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      e.insert(std::minmax(t[k], t[(k + 1) % 3]));
    }
  }
  return e;
}

double DistanceToPolyline(const Polyline3& line, const Vec3& p)
{
  double best = 1e300;
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Vec3 d = line[i + 1] - line[i];
    const double t = std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (line[i] + t * d - p).norm());
  }
  return best;
}
}

TEST(MapCameras, FieldIsContinuousMonotoneAndOnTheCenterline)
{
  for (bool mirrored : { false, true })
  {
    const double w = 300.0, h = 90.0, length = 240.0;
    const RectangleMesh m = Rectangle(60, 12, w, h, length, mirrored);
    const Polyline3 line = BentLine(length, 40.0);
    MapCameraOptions o;
    o.StartSetback = 15.0;
    o.EndSetback = 12.0;
    const MapCameras c = AssignMapCameras(m.Positions, m.Loop, m.Parameter, line, o);
    ASSERT_EQ(c.Camera.size(), m.Positions.size());
    EXPECT_DOUBLE_EQ(c.StartSetback, 15.0);
    EXPECT_DOUBLE_EQ(c.EndSetback, 12.0);
    // Bound of the header: the camera moves at most as far as s does, and s = F(x) with F's
    // slope that of the boundary correspondence (length / w x (1 + 0.01 pi) at most here).
    const double slope = length / w * (1.0 + 0.01 * M_PI) * 1.0001;
    double worst = 0.0;
    for (const auto& e : Edges(m.Triangles))
    {
      const size_t a = static_cast<size_t>(e.first), b = static_cast<size_t>(e.second);
      const double dx = std::abs(m.Positions[a].x() - m.Positions[b].x());
      const double jump = (c.Camera[a] - c.Camera[b]).norm();
      EXPECT_LE(std::abs(c.SkeletonParameter[a] - c.SkeletonParameter[b]), slope * dx + 1e-9);
      EXPECT_LE(jump, slope * dx + 1e-9);
      worst = std::max(worst, jump);
    }
    // Edges span up to 8 mm of x (5 mm cells, jittered) at 0.8 mm of s per mm of x.
    EXPECT_LT(worst, 7.0);
    for (size_t v = 0; v < c.Camera.size(); ++v)
    {
      EXPECT_LT(DistanceToPolyline(line, c.Camera[v]), 1e-9);
      // Vertices across a ring (same x) share the camera.
      const double s = c.SkeletonParameter[v];
      EXPECT_GE(s, -1e-9);
      EXPECT_LE(s, length + 1e-9);
      // Set back from both ends: the camera is never closer to an end than the setback.
      EXPECT_GE((c.Camera[v] - line.front()).norm(), 15.0 - 1e-9);
      EXPECT_GE((c.Camera[v] - line.back()).norm(), 12.0 * 0.99);
    }
    // s follows x (increasing along the tube, whichever way x runs).
    for (size_t v = 0; v + 1 < m.Positions.size(); ++v)
    {
      const double dx = m.Positions[v + 1].x() - m.Positions[v].x();
      const double ds = c.SkeletonParameter[v + 1] - c.SkeletonParameter[v];
      if (std::abs(dx) > 1e-9 && (v + 1) % 61 != 0)
      {
        EXPECT_GE(ds * dx * (mirrored ? -1.0 : 1.0), -1e-12) << v;
      }
    }
    // Same x, same camera: the two ends of a column (bottom and top side of the cut).
    EXPECT_LT((c.Camera[30] - c.Camera[12 * 61 + 30]).norm(), 1e-9);
  }
}

TEST(MapCameras, SetbacksAreLimitedToAQuarterOfTheLength)
{
  const RectangleMesh m = Rectangle(20, 4, 100.0, 30.0, 40.0, false);
  MapCameraOptions o;
  o.StartSetback = 100.0;
  o.EndSetback = 100.0;
  const MapCameras c = AssignMapCameras(m.Positions, m.Loop, m.Parameter, BentLine(40.0, 30.0), o);
  // A quarter of the line's 40 mm (its bent part's chords are a little shorter than 1 mm).
  EXPECT_NEAR(c.StartSetback, 10.0, 1e-3);
  EXPECT_NEAR(c.EndSetback, 10.0, 1e-3);
  for (const Vec3& p : c.Camera)
  {
    EXPECT_TRUE(p.allFinite());
  }
}

TEST(MapCameras, BadInputIsRefused)
{
  const RectangleMesh m = Rectangle(10, 3, 100.0, 30.0, 50.0, false);
  const Polyline3 line = BentLine(50.0, 30.0);
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras({}, m.Loop, m.Parameter, line); }).find("needs"),
    std::string::npos);
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(m.Positions, m.Loop, m.Parameter, Polyline3(1)); })
              .find("centerline"),
    std::string::npos);
  std::vector<Index> badLoop = m.Loop;
  badLoop[2] = 100000;
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(m.Positions, badLoop, m.Parameter, line); })
              .find("out of range"),
    std::string::npos);
  std::vector<double> nanParameter = m.Parameter;
  nanParameter[static_cast<size_t>(m.Loop[3])] = std::nan("");
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(m.Positions, m.Loop, nanParameter, line); })
              .find("no skeleton parameter"),
    std::string::npos);
  Polyline2 nanPositions = m.Positions;
  nanPositions[7] = Vec2(std::nan(""), 0.0);
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(nanPositions, m.Loop, m.Parameter, line); })
              .find("vertex 7"),
    std::string::npos);
  Polyline2 flat = m.Positions;
  for (Vec2& p : flat)
  {
    p.x() = 5.0;
  }
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(flat, m.Loop, m.Parameter, line); }).find("degenerate"),
    std::string::npos);
  MapCameraOptions negative;
  negative.EndSetback = -1.0;
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(m.Positions, m.Loop, m.Parameter, line, negative); })
              .find("setbacks"),
    std::string::npos);
  MapCameraOptions badSmoothing;
  badSmoothing.SmoothingLength = std::nan("");
  EXPECT_NE(ErrorMessage([&] { AssignMapCameras(m.Positions, m.Loop, m.Parameter, line, badSmoothing); })
              .find("smoothing length"),
    std::string::npos);
}

TEST(MapCameras, EndSetbackIsTheLargestRadiusNearTheEnd)
{
  const Polyline3 line = BentLine(100.0, 40.0); // 101 points, 1 mm apart
  std::vector<double> radius(line.size(), 10.0);
  radius.front() = 2.0;  // a centerline ending where the lumen closes in
  radius[20] = 14.0;     // within 30 mm of the start
  radius[40] = 30.0;     // beyond it
  radius.back() = std::nan("");
  EXPECT_DOUBLE_EQ(CameraEndSetback(line, radius, true), 14.0);
  EXPECT_DOUBLE_EQ(CameraEndSetback(line, radius, false), 10.0);
  EXPECT_DOUBLE_EQ(CameraEndSetback(line, radius, true, 50.0), 30.0);
  EXPECT_DOUBLE_EQ(CameraEndSetback(line, {}, true), 0.0);
}

// The pipeline's camera step (ComputeMapCameraStep, what the one-step map and vtkTubeMapMapCameras
// run): the cameras are AssignMapCameras' with the setbacks of CameraEndSetback; the straight
// strip spans the centerline's length along x and twice the radius across y; a radius of another
// size than the centerline and a degenerate rectangle are refused.
TEST(MapCameras, PipelineStepIsTheCamerasWithTheRadiusSetbacksAndTheStrip)
{
  const RectangleMesh m = Rectangle(20, 4, 100.0, 30.0, 40.0, false);
  const Polyline3 line = BentLine(40.0, 30.0);
  const std::vector<double> radius(line.size(), 3.0);
  const MapCameraStep step = ComputeMapCameraStep(m.Positions, 100.0, 30.0, m.Loop, m.Parameter, line, radius);
  MapCameraOptions o;
  o.StartSetback = CameraEndSetback(line, radius, true);
  o.EndSetback = CameraEndSetback(line, radius, false);
  const MapCameras direct = AssignMapCameras(m.Positions, m.Loop, m.Parameter, line, o);
  EXPECT_EQ(step.Cameras.Camera, direct.Camera);
  EXPECT_EQ(step.Cameras.SkeletonParameter, direct.SkeletonParameter);
  EXPECT_NEAR(step.Cameras.StartSetback, 3.0, 1e-12);
  double length = 0.0;
  for (size_t i = 1; i < line.size(); ++i)
  {
    length += (line[i] - line[i - 1]).norm();
  }
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec2& p : step.Straight)
  {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  EXPECT_NEAR(xmin, 0.0, 1e-9);
  EXPECT_NEAR(xmax, length, 1e-9);
  EXPECT_NEAR(ymin, -3.0, 1e-9);
  EXPECT_NEAR(ymax, 3.0, 1e-9);
  const std::vector<double> shortRadius(line.size() - 1, 3.0);
  EXPECT_THROW(ComputeMapCameraStep(m.Positions, 100.0, 30.0, m.Loop, m.Parameter, line, shortRadius), Error);
  EXPECT_THROW(ComputeMapCameraStep(m.Positions, 0.0, 30.0, m.Loop, m.Parameter, line, radius), Error);
}
