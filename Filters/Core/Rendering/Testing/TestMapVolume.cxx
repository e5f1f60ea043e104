// SPDX-License-Identifier: BSD-3-Clause
// The renderer's volume sampling and transfer functions.
#include "tubemapError.h"
#include "tubemapMapTransferFunction.h"
#include "tubemapMapVolume.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

namespace
{
Eigen::Matrix3d Rotation()
{
  return (Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()) *
    Eigen::AngleAxisd(-0.3, Vec3(0, 1, 0)))
    .toRotationMatrix();
}

// A volume holding the linear function f(p) = 7 + b . p on a rotated, anisotropic grid.
MapVolume LinearVolume(const Vec3& b, std::vector<float>& storage)
{
  const std::array<int, 3> dims{ { 9, 7, 5 } };
  const Vec3 origin(10.0, -4.0, 3.0), spacing(0.7, 1.1, 2.3);
  const Eigen::Matrix3d dir = Rotation();
  storage.assign(9 * 7 * 5, 0.0f);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 9; ++i)
      {
        const Vec3 p = origin + dir * Vec3(i, j, k).cwiseProduct(spacing);
        storage[i + 9 * (j + 7 * k)] = static_cast<float>(7.0 + b.dot(p));
      }
  return MapVolume(dims, origin, spacing, dir, storage.data(), MapVoxelType::Float32);
}
}

TEST(MapVolume, TrilinearIsExactOnLinearFunctionsOnARotatedAnisotropicGrid)
{
  const Vec3 b(3.0, -2.0, 0.5);
  std::vector<float> storage;
  const MapVolume v = LinearVolume(b, storage);
  for (int n = 0; n < 200; ++n)
  {
    // Inside [1, n-2] so that the +-1 voxel differences are not clamped at the border.
    const Vec3 q(1.0 + 6.0 * ((n * 37) % 100) / 100.0, 1.0 + 4.0 * ((n * 53) % 100) / 100.0,
      1.0 + 2.0 * ((n * 71) % 100) / 100.0);
    const Vec3 p = v.IndexToWorld(q);
    EXPECT_LT((v.WorldToIndex(p) - q).norm(), 1e-12);
    EXPECT_NEAR(v.Sample(p), 7.0 + b.dot(p), 1e-4);
    // Central differences of a linear function are exact: the world gradient is b.
    EXPECT_LT((v.Gradient(p) - b).norm(), 1e-4);
  }
}

TEST(MapVolume, SamplingClampsToTheGridBox)
{
  const Vec3 b(1.0, 0.0, 0.0);
  std::vector<float> storage;
  const MapVolume v = LinearVolume(b, storage);
  EXPECT_DOUBLE_EQ(v.SampleIndex(Vec3(-5, 0, 0)), v.Value(0, 0, 0));
  EXPECT_DOUBLE_EQ(v.SampleIndex(Vec3(8, 6, 4)), v.Value(8, 6, 4));
  EXPECT_DOUBLE_EQ(v.SampleIndex(Vec3(100, 100, 100)), v.Value(8, 6, 4));
  EXPECT_TRUE(v.ContainsIndex(Vec3(8, 6, 4)));
  EXPECT_FALSE(v.ContainsIndex(Vec3(8.01, 6, 4)));
  EXPECT_TRUE(v.ContainsIndex(Vec3(8.5, 6, 4), 1.0));
}

TEST(MapVolume, Int16AndUInt16SampleLikeFloat)
{
  const std::array<int, 3> dims{ { 3, 3, 3 } };
  std::vector<std::int16_t> s(27);
  std::vector<std::uint16_t> u(27);
  std::vector<float> f(27);
  for (int i = 0; i < 27; ++i)
  {
    s[i] = static_cast<std::int16_t>(i * 37 - 500);
    u[i] = static_cast<std::uint16_t>(i * 37 + 500);
    f[i] = static_cast<float>(s[i]);
  }
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  MapVolume vs(dims, Vec3::Zero(), Vec3::Ones(), I, s.data(), MapVoxelType::Int16);
  MapVolume vu(dims, Vec3::Zero(), Vec3::Ones(), I, u.data(), MapVoxelType::UInt16);
  MapVolume vf(dims, Vec3::Zero(), Vec3::Ones(), I, f);
  const Vec3 q(0.3, 1.7, 1.2);
  EXPECT_NEAR(vs.Sample(q), vf.Sample(q), 1e-9);
  EXPECT_NEAR(vu.Sample(q), vf.Sample(q) + 1000.0, 1e-9);
  EXPECT_LT((vs.Gradient(q) - vf.Gradient(q)).norm(), 1e-9);
}

TEST(MapVolume, RefusesBadGrids)
{
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  std::vector<float> data(8, 0.0f);
  auto message = [&](std::array<int, 3> dims, Vec3 spacing, Eigen::Matrix3d dir,
                   std::vector<float> values) -> std::string {
    try
    {
      MapVolume v(dims, Vec3::Zero(), spacing, dir, std::move(values));
    }
    catch (const Error& e)
    {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({ { 1, 2, 4 } }, Vec3::Ones(), I, data).find("1 sample(s) along i"),
    std::string::npos);
  EXPECT_NE(message({ { 2, 2, 2 } }, Vec3(1, 0, 1), I, data).find("spacing along j is 0"),
    std::string::npos);
  Eigen::Matrix3d singular = I;
  singular.col(2) = singular.col(0);
  EXPECT_NE(message({ { 2, 2, 2 } }, Vec3::Ones(), singular, data).find("singular"),
    std::string::npos);
  EXPECT_NE(message({ { 2, 2, 3 } }, Vec3::Ones(), I, data).find("need 12"), std::string::npos);
  Eigen::Matrix3d nan = I;
  nan(1, 1) = std::nan("");
  EXPECT_NE(message({ { 2, 2, 2 } }, Vec3::Ones(), nan, data).find("non-finite"),
    std::string::npos);
  EXPECT_THROW(MapVolume({ { 2, 2, 2 } }, Vec3::Zero(), Vec3::Ones(), I, nullptr,
                 MapVoxelType::Float32),
    Error);
}

TEST(MapVolume, NaNVoxelsGiveNaNSamplesNotCrashes)
{
  std::vector<float> data(8, 1.0f);
  data[0] = std::nanf("");
  MapVolume v({ { 2, 2, 2 } }, Vec3::Zero(), Vec3::Ones(), Eigen::Matrix3d::Identity(), data);
  EXPECT_TRUE(std::isnan(v.Sample(Vec3(0.5, 0.5, 0.5))));
  EXPECT_TRUE(std::isnan(v.Sample(Vec3(std::nan(""), 0.5, 0.5))));
}

TEST(MapTransferFunction, PiecewiseLinearClampedAndTabulated)
{
  const MapTransferFunction c =
    MapTransferFunction::Color({ { 100.0, 0.0, 0.0, 1.0 }, { -100.0, 1.0, 0.5, 0.0 } });
  double v[3];
  c.Evaluate(0.0, v);
  EXPECT_NEAR(v[0], 0.5, 1e-12);
  EXPECT_NEAR(v[1], 0.25, 1e-12);
  EXPECT_NEAR(v[2], 0.5, 1e-12);
  c.Evaluate(-1000.0, v);
  EXPECT_EQ(v[0], 1.0);
  c.Evaluate(1000.0, v);
  EXPECT_EQ(v[2], 1.0);
  const MapTransferFunction o = MapTransferFunction::Opacity({ { -600.0, 0.0 }, { -400.0, 0.8 } });
  double a;
  o.Evaluate(-500.0, &a);
  EXPECT_NEAR(a, 0.4, 1e-12);
  // The table interpolates linearly between entries: exact on a linear function.
  const rendering::TransferTable t(o, 4096);
  float e[4];
  for (double x : { -700.0, -600.0, -543.21, -500.0, -401.0, -300.0 })
  {
    o.Evaluate(x, &a);
    t.Lookup(x, e);
    EXPECT_NEAR(e[3], a, 1e-6) << x;
  }
  // A step (two nodes at one x) becomes a one-entry ramp.
  const MapTransferFunction step =
    MapTransferFunction::Opacity({ { 0.0, 0.0 }, { 0.0, 1.0 }, { 10.0, 1.0 }, { -10.0, 0.0 } });
  step.Evaluate(-0.001, &a);
  EXPECT_EQ(a, 0.0);
  step.Evaluate(0.001, &a);
  EXPECT_EQ(a, 1.0);
}

TEST(MapTransferFunction, RefusesBadNodes)
{
  EXPECT_THROW(MapTransferFunction::Opacity({ { 0.0, 1.5 } }), Error);
  EXPECT_THROW(MapTransferFunction::Opacity({ { std::nan(""), 0.5 } }), Error);
  EXPECT_THROW(MapTransferFunction::Color({ { 0.0, -0.1, 0.0, 0.0 } }), Error);
  EXPECT_THROW(MapTransferFunction::Opacity({ { 0.0, 0.5 } }).Table(1), Error);
}
