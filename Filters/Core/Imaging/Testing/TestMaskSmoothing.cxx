// SPDX-License-Identifier: BSD-3-Clause
// Separable mask smoothing against a direct 3D Gaussian sum, on a box larger than the grid.
#include "tubemapMaskSmoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace tubemap;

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
    EXPECT_LT(worst, 1e-5) << "sigma " << sigma;
  }
  std::vector<float> out(8);
  EXPECT_THROW(SmoothMask(m.data(), d, lo, { { 2, 2, 2 } }, -1.0, out.data()), Error);
  EXPECT_THROW(SmoothMask(nullptr, d, lo, { { 2, 2, 2 } }, 1.0, out.data()), Error);
}
