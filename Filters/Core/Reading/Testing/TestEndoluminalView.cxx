// SPDX-License-Identifier: BSD-3-Clause
// The endoluminal view through the CT (tubemapEndoluminalView.h) of a synthetic air tube: what
// each ray hits, the headlight shading, and the named errors.
#include "tubemapEndoluminalView.h"

#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace tubemap;
using namespace tubemap::reading;

namespace
{
// 1 mm voxels, 41 x 41 x 101, origin (-20, -20, 0): air (-1000 HU) inside radius 10 of the z
// axis, soft tissue (0 HU) outside.
MapVolume AirTube()
{
  const std::array<int, 3> dims = { 41, 41, 101 };
  std::vector<float> v(static_cast<size_t>(dims[0]) * dims[1] * dims[2]);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double x = i - 20.0, y = j - 20.0;
        v[(static_cast<size_t>(k) * dims[1] + j) * dims[0] + i] = std::hypot(x, y) < 10 ? -1000.f : 0.f;
      }
    }
  }
  return MapVolume(dims, Vec3(-20, -20, 0), Vec3(1, 1, 1), Eigen::Matrix3d::Identity(), std::move(v));
}

CameraFrame Camera(const Vec3& p, const Vec3& d, const Vec3& up, double fov)
{
  CameraFrame c;
  c.Position = p;
  c.Direction = d;
  c.Up = up;
  c.FieldOfViewDegrees = fov;
  return c;
}

const std::uint8_t* Pixel(const std::vector<std::uint8_t>& img, int n, int row, int col)
{
  return &img[(static_cast<size_t>(row) * n + col) * 4];
}
}

TEST(EndoluminalView, DownTheLumenTheFarEndIsDarkAndTheWallLit)
{
  const MapVolume ct = AirTube();
  EndoluminalViewOptions o;
  o.Size = 64;
  const auto img = RenderEndoluminalView(ct, Camera(Vec3(0, 0, 20), Vec3(0, 0, 1), Vec3(0, 1, 0), 90), o);
  ASSERT_EQ(img.size(), 64u * 64u * 4u);
  // The centre rays run along the axis out of the grid: no hit, black.
  EXPECT_EQ(Pixel(img, 64, 32, 32)[0], 0);
  EXPECT_EQ(Pixel(img, 64, 32, 32)[3], 255);
  // The edge rays (45 degrees off the axis) hit the wall about 14 mm away, more face-on than
  // rays nearer the axis: brighter.
  const int edge = Pixel(img, 64, 32, 0)[0], inner = Pixel(img, 64, 32, 22)[0];
  EXPECT_GT(edge, 0);
  EXPECT_GT(inner, 0);
  EXPECT_GT(edge, inner);
  // Symmetric about the axis (left / right, top / bottom).
  EXPECT_NEAR(Pixel(img, 64, 32, 0)[0], Pixel(img, 64, 32, 63)[0], 2);
  EXPECT_NEAR(Pixel(img, 64, 0, 32)[0], Pixel(img, 64, 63, 32)[0], 2);
}

TEST(EndoluminalView, FacingTheWallTheCentreIsBrightest)
{
  const MapVolume ct = AirTube();
  EndoluminalViewOptions o;
  o.Size = 33;
  const auto img = RenderEndoluminalView(ct, Camera(Vec3(0, 0, 50), Vec3(1, 0, 0), Vec3(0, 0, 1), 60), o);
  // Face-on at the centre: ambient + diffuse + specular saturates red.
  EXPECT_EQ(Pixel(img, 33, 16, 16)[0], 255);
  EXPECT_LT(Pixel(img, 33, 16, 0)[1], Pixel(img, 33, 16, 16)[1]);
  // Every ray hits (the wall is 10 mm away all around the view).
  for (size_t k = 0; k < img.size(); k += 4)
  {
    ASSERT_GT(img[k], 0) << "pixel " << k / 4;
  }
}

TEST(EndoluminalView, BadInputIsNamed)
{
  const MapVolume ct = AirTube();
  const CameraFrame c = Camera(Vec3(0, 0, 20), Vec3(0, 0, 1), Vec3(0, 1, 0), 90);
  auto fails = [](const std::function<void()>& fn, const char* phrase) {
    const std::string m = testsupport::ErrorMessage(fn);
    EXPECT_NE(m.find(phrase), std::string::npos) << phrase << ": " << m;
  };
  fails([&] { RenderEndoluminalView(MapVolume(), c); }, "no CT");
  EndoluminalViewOptions o;
  o.Size = 4;
  fails([&] { RenderEndoluminalView(ct, c, o); }, "size");
  o = {};
  o.MaxDepthMM = 0;
  fails([&] { RenderEndoluminalView(ct, c, o); }, "depth");
  CameraFrame bad = c;
  bad.Direction = Vec3(0, 0, 2);
  fails([&] { RenderEndoluminalView(ct, bad); }, "not unit");
  bad = c;
  bad.FieldOfViewDegrees = 180;
  fails([&] { RenderEndoluminalView(ct, bad); }, "field of view");
}
