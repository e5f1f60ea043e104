// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMaskSmoothing.h"

#include "tubemapImagingGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tubemap
{
void SmoothMask(const std::uint8_t* mask, const std::array<Index, 3>& dims,
  const std::array<Index, 3>& lo, const std::array<Index, 3>& boxDims, double sigma, float* out,
  int threads)
{
  if (!mask || !out)
  {
    throw Error("mask smoothing: null buffer");
  }
  if (boxDims[0] <= 0 || boxDims[1] <= 0 || boxDims[2] <= 0)
  {
    throw Error("mask smoothing: empty box");
  }
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
  {
    throw Error("mask smoothing: sigma must be >= 0 and finite");
  }
  const Index bx = boxDims[0], by = boxDims[1], bz = boxDims[2];
  const Index radius = sigma > 0.0 ? static_cast<Index>(std::ceil(3.0 * sigma)) : 0;
  std::vector<float> w(static_cast<size_t>(2 * radius + 1), 1.0f);
  if (radius > 0)
  {
    double total = 0.0;
    std::vector<double> wd(w.size());
    for (Index t = -radius; t <= radius; ++t)
    {
      wd[static_cast<size_t>(t + radius)] = std::exp(-0.5 * static_cast<double>(t * t) / (sigma * sigma));
      total += wd[static_cast<size_t>(t + radius)];
    }
    for (size_t t = 0; t < w.size(); ++t)
    {
      w[t] = static_cast<float>(wd[t] / total);
    }
  }

  // A window of equal values v sums to the same float wherever it lies: the sums of all-zero
  // and all-inside windows are computed once, in the loops' own order (so the results are the
  // same bits), and the loops skip such windows. Most of the lumen's bounding box is one or the
  // other; only a band of 2 radius around the wall is summed.
  auto windowSum = [&](float v) {
    float s = 0.0f;
    for (Index t = 0; t <= 2 * radius; ++t)
    {
      s += w[static_cast<size_t>(t)] * v;
    }
    return s;
  };
  const float inside1 = windowSum(1.0f);       // pass 1 inside the lumen
  const float inside2 = windowSum(inside1);    // pass 2 on pass 1's inside
  const float inside3 = windowSum(inside2);    // pass 3 on pass 2's inside
  const Index window = 2 * radius + 1;

  // Pass 1 (i), from the mask: rows outside the grid or without foreground are 0.
  ImagingParallelFor(
    by * bz,
    [&](Index l0, Index l1) {
      std::vector<float> row(static_cast<size_t>(bx + 2 * radius));
      std::vector<Index> ones(static_cast<size_t>(bx + 2 * radius + 1)); // prefix counts
      for (Index line = l0; line < l1; ++line)
      {
        float* dst = out + bx * line;
        const Index j = lo[1] + line % by, k = lo[2] + line / by;
        bool any = false;
        std::fill(row.begin(), row.end(), 0.0f);
        if (j >= 0 && k >= 0 && j < dims[1] && k < dims[2])
        {
          const std::uint8_t* src = mask + dims[0] * (j + dims[1] * k);
          for (Index a = 0; a < bx + 2 * radius; ++a)
          {
            const Index i = lo[0] + a - radius;
            if (i >= 0 && i < dims[0] && src[i])
            {
              row[static_cast<size_t>(a)] = 1.0f;
              any = true;
            }
          }
        }
        if (!any)
        {
          std::fill(dst, dst + bx, 0.0f);
          continue;
        }
        ones[0] = 0;
        for (Index a = 0; a < bx + 2 * radius; ++a)
        {
          ones[static_cast<size_t>(a + 1)] = ones[static_cast<size_t>(a)] + (row[static_cast<size_t>(a)] != 0.0f ? 1 : 0);
        }
        for (Index a = 0; a < bx; ++a)
        {
          const Index n1 = ones[static_cast<size_t>(a + window)] - ones[static_cast<size_t>(a)];
          if (n1 == 0 || n1 == window)
          {
            dst[a] = n1 == 0 ? 0.0f : inside1;
            continue;
          }
          float s = 0.0f;
          for (Index t = 0; t <= 2 * radius; ++t)
          {
            s += w[static_cast<size_t>(t)] * row[static_cast<size_t>(a + t)];
          }
          dst[a] = s;
        }
      }
    },
    threads);
  if (radius == 0)
  {
    return;
  }

  // Passes 2 (j) and 3 (k) in place, on blocks of 16 columns; all-zero blocks are skipped.
  constexpr Index B = 16;
  const Index blocks = (bx + B - 1) / B;
  for (int axis = 1; axis <= 2; ++axis)
  {
    const ImagingLinePass pass = LinePassAlong(axis, bx, by, bz);
    const Index len = pass.Length, stride = pass.Stride, others = pass.Lines,
                otherStride = pass.LineStride;
    const float insideIn = axis == 1 ? inside1 : inside2;
    const float insideOut = axis == 1 ? inside2 : inside3;
    ImagingParallelFor(
      others * blocks,
      [&](Index w0, Index w1) {
        std::vector<float> in(static_cast<size_t>((len + 2 * radius) * B));
        // Prefix counts of the rows of the block that are all zero and all inside.
        std::vector<Index> zeros(static_cast<size_t>(len + 2 * radius + 1)),
          insides(static_cast<size_t>(len + 2 * radius + 1));
        for (Index item = w0; item < w1; ++item)
        {
          const Index o = item / blocks;
          const Index i0 = (item % blocks) * B;
          const Index width = std::min(B, bx - i0);
          float* base = out + o * otherStride + i0;
          std::fill(in.begin(), in.end(), 0.0f);
          bool any = false;
          for (Index r = 0; r <= radius; ++r)
          {
            zeros[static_cast<size_t>(r + 1)] = r + 1; // the zero padding before the line
            insides[static_cast<size_t>(r + 1)] = 0;
          }
          zeros[0] = insides[0] = 0;
          for (Index t = 0; t < len; ++t)
          {
            const float* src = base + t * stride;
            float* dst = in.data() + (t + radius) * B;
            bool zero = true, inside = true;
            for (Index b = 0; b < width; ++b)
            {
              dst[b] = src[b];
              zero = zero && src[b] == 0.0f;
              inside = inside && src[b] == insideIn;
            }
            any = any || !zero;
            const size_t q = static_cast<size_t>(t + radius + 1);
            zeros[q] = zeros[q - 1] + (zero ? 1 : 0);
            insides[q] = insides[q - 1] + (inside ? 1 : 0);
          }
          if (!any)
          {
            continue;
          }
          for (Index t = len + radius; t < len + 2 * radius; ++t)
          {
            const size_t q = static_cast<size_t>(t + 1);
            zeros[q] = zeros[q - 1] + 1; // the zero padding after the line
            insides[q] = insides[q - 1];
          }
          for (Index t = 0; t < len; ++t)
          {
            const size_t t0 = static_cast<size_t>(t), t1 = static_cast<size_t>(t + window);
            if (zeros[t1] - zeros[t0] == window)
            {
              continue; // all zero: the value in place is already 0
            }
            if (insides[t1] - insides[t0] == window)
            {
              float* dst = base + t * stride;
              std::fill(dst, dst + width, insideOut);
              continue;
            }
            float acc[B] = {};
            for (Index u = 0; u <= 2 * radius; ++u)
            {
              const float wu = w[static_cast<size_t>(u)];
              const float* src = in.data() + (t + u) * B;
              for (Index b = 0; b < B; ++b)
              {
                acc[b] += wu * src[b];
              }
            }
            float* dst = base + t * stride;
            for (Index b = 0; b < width; ++b)
            {
              dst[b] = acc[b];
            }
          }
        }
      },
      threads);
  }
}
}
