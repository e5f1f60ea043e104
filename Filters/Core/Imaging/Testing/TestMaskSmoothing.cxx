// SPDX-License-Identifier: BSD-3-Clause
// Separable mask smoothing against a direct 3D Gaussian sum, on a box larger than the grid.
#include "tubemapMaskSmoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace tubemap;

namespace
{
// The largest difference between SmoothMask over `box` (from `lo`) and a direct 3D Gaussian sum
// of the same truncated, normalised kernel.
double WorstAgainstDirectSum(const std::vector<std::uint8_t>& m, const std::array<Index, 3>& d,
  const std::array<Index, 3>& lo, const std::array<Index, 3>& box, double sigma)
{
  std::vector<float> out(static_cast<size_t>(box[0] * box[1] * box[2]));
  SmoothMask(m.data(), d, lo, box, sigma, out.data(), 2);
  const Index r = sigma > 0 ? static_cast<Index>(std::ceil(3 * sigma)) : 0;
  double norm1 = 0.0;
  for (Index t = -r; t <= r; ++t)
  {
    norm1 += sigma > 0 ? std::exp(-0.5 * t * t / (sigma * sigma)) : 1.0;
  }
  double worst = 0.0;
  for (Index c = 0; c < box[2]; ++c)
    for (Index b = 0; b < box[1]; ++b)
      for (Index a = 0; a < box[0]; ++a)
      {
        double s = 0.0;
        for (Index z = -r; z <= r; ++z)
          for (Index y = -r; y <= r; ++y)
            for (Index x = -r; x <= r; ++x)
            {
              const Index i = lo[0] + a + x, j = lo[1] + b + y, k = lo[2] + c + z;
              if (i < 0 || j < 0 || k < 0 || i >= d[0] || j >= d[1] || k >= d[2] ||
                !m[static_cast<size_t>(i + d[0] * (j + d[1] * k))])
              {
                continue;
              }
              s += sigma > 0 ? std::exp(-0.5 * (x * x + y * y + z * z) / (sigma * sigma)) : 1.0;
            }
        s /= norm1 * norm1 * norm1;
        worst = std::max(worst, std::abs(s - out[static_cast<size_t>(a + box[0] * (b + box[1] * c))]));
      }
  return worst;
}
} // namespace

TEST(MaskSmoothing, MatchesDirectSumBeyondTheGrid)
{
  const std::array<Index, 3> d{ { 14, 11, 9 } };
  std::mt19937 rng(5);
  std::vector<std::uint8_t> m(static_cast<size_t>(d[0] * d[1] * d[2]));
  for (auto& v : m)
  {
    v = (rng() % 3 == 0) ? 1 : 0;
  }
  const std::array<Index, 3> lo{ { -4, -3, -5 } }, box{ { 22, 17, 19 } }; // past every side
  for (double sigma : { 0.0, 0.7, 1.3 })
  {
    EXPECT_LT(WorstAgainstDirectSum(m, d, lo, box, sigma), 1e-5) << "sigma " << sigma;
  }
  std::vector<float> out(8);
  EXPECT_THROW(SmoothMask(m.data(), d, lo, { { 2, 2, 2 } }, -1.0, out.data()), Error);
  EXPECT_THROW(SmoothMask(nullptr, d, lo, { { 2, 2, 2 } }, 1.0, out.data()), Error);
}

// A lumen-like mask: a solid ball with a ragged rim, so that many windows are all inside or all
// outside (the smoothing skips those, issue 21) next to mixed ones; a random mask has almost none.
TEST(MaskSmoothing, SkippedUniformWindowsMatchDirectSum)
{
  const std::array<Index, 3> d{ { 30, 26, 24 } };
  std::mt19937 rng(11);
  std::vector<std::uint8_t> m(static_cast<size_t>(d[0] * d[1] * d[2]));
  Index inside = 0;
  for (Index k = 0; k < d[2]; ++k)
    for (Index j = 0; j < d[1]; ++j)
      for (Index i = 0; i < d[0]; ++i)
      {
        const double x = i - 14.5, y = j - 12.0, z = k - 11.0;
        const double rr = std::sqrt(x * x + y * y + z * z) + 0.8 * (rng() % 1000) / 1000.0;
        const bool in = rr < 9.0;
        m[static_cast<size_t>(i + d[0] * (j + d[1] * k))] = in ? 1 : 0;
        inside += in ? 1 : 0;
      }
  ASSERT_GT(inside, 1500); // the ball's core has windows of radius 3 sigma wholly inside
  const std::array<Index, 3> lo{ { -3, -2, -4 } }, box{ { 36, 30, 32 } };
  for (double sigma : { 0.7, 1.0, 1.6 })
  {
    EXPECT_LT(WorstAgainstDirectSum(m, d, lo, box, sigma), 1e-5) << "sigma " << sigma;
  }
}
