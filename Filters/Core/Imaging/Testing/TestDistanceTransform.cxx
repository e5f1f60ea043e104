// SPDX-License-Identifier: BSD-3-Clause
// The exact Euclidean distance transform against brute force.
#include "tubemapDistanceTransform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace tubemap;

namespace
{
// Brute force: distance (mm) from each foreground voxel to the nearest background voxel,
// including the virtual background just outside the grid.
std::vector<double> BruteForce(const std::vector<std::uint8_t>& m, const std::array<Index, 3>& d,
  const Vec3& s)
{
  std::vector<double> out(m.size(), 0.0);
  for (Index v = 0; v < static_cast<Index>(m.size()); ++v)
  {
    if (!m[static_cast<size_t>(v)])
    {
      continue;
    }
    const Index i = v % d[0], j = (v / d[0]) % d[1], k = v / (d[0] * d[1]);
    double best = std::numeric_limits<double>::infinity();
    for (Index c = -1; c <= d[2]; ++c)
      for (Index b = -1; b <= d[1]; ++b)
        for (Index a = -1; a <= d[0]; ++a)
        {
          const bool outside = a < 0 || b < 0 || c < 0 || a >= d[0] || b >= d[1] || c >= d[2];
          if (!outside && m[static_cast<size_t>(a + d[0] * (b + d[1] * c))])
          {
            continue;
          }
          const double dx = (a - i) * s[0], dy = (b - j) * s[1], dz = (c - k) * s[2];
          best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
        }
    out[static_cast<size_t>(v)] = best;
  }
  return out;
}
}

TEST(DistanceTransform, ExactAgainstBruteForce)
{
  const std::array<Index, 3> d{ { 21, 18, 15 } };
  const Vec3 s(0.7, 1.1, 1.6);
  std::mt19937 rng(11);
  // Blobs (a few random balls) so that distances grow beyond one voxel.
  std::vector<std::uint8_t> m(static_cast<size_t>(d[0] * d[1] * d[2]), 0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int ball = 0; ball < 5; ++ball)
  {
    const Vec3 c(u(rng) * d[0] * s[0], u(rng) * d[1] * s[1], u(rng) * d[2] * s[2]);
    const double r = 2.0 + 5.0 * u(rng);
    for (Index k = 0; k < d[2]; ++k)
      for (Index j = 0; j < d[1]; ++j)
        for (Index i = 0; i < d[0]; ++i)
        {
          if ((Vec3(i * s[0], j * s[1], k * s[2]) - c).norm() < r)
          {
            m[static_cast<size_t>(i + d[0] * (j + d[1] * k))] = 1;
          }
        }
  }
  // Some isolated noise voxels too.
  for (int n = 0; n < 60; ++n)
  {
    m[static_cast<size_t>(rng() % m.size())] ^= 1;
  }
  const std::vector<double> expected = BruteForce(m, d, s);
  for (int threads : { 1, 3 })
  {
    const std::vector<float> got = DistanceToBackground(m.data(), d, s, threads);
    double worst = 0.0;
    for (size_t v = 0; v < m.size(); ++v)
    {
      worst = std::max(worst, std::abs(static_cast<double>(got[v]) - expected[v]));
    }
    EXPECT_LT(worst, 1e-4) << threads << " threads";
  }
}

TEST(DistanceTransform, FullVolumeMeasuresToTheBorder)
{
  // Every voxel foreground: the distance is to the virtual background just outside the grid.
  const std::array<Index, 3> d{ { 9, 7, 5 } };
  std::vector<std::uint8_t> m(static_cast<size_t>(9 * 7 * 5), 1);
  const std::vector<float> got = DistanceToBackground(m.data(), d, Vec3(1.0, 1.0, 2.0));
  // Centre voxel (4, 3, 2): 5 voxels to x borders (5 mm), 4 to y (4 mm), 3 to z (6 mm).
  EXPECT_NEAR(got[static_cast<size_t>(4 + 9 * (3 + 7 * 2))], 4.0f, 1e-6);
  EXPECT_NEAR(got[0], 1.0f, 1e-6);
}

TEST(DistanceTransform, RefusesBadInput)
{
  const std::array<Index, 3> d{ { 2, 2, 2 } };
  std::vector<std::uint8_t> m(8, 1);
  EXPECT_THROW(DistanceToBackground(nullptr, d, Vec3::Ones()), Error);
  EXPECT_THROW(DistanceToBackground(m.data(), d, Vec3(1.0, 0.0, 1.0)), Error);
  EXPECT_THROW(DistanceToBackground(m.data(), { { 0, 2, 2 } }, Vec3::Ones()), Error);
}
