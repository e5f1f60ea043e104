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

  // Pass 1 (i), from the mask: rows outside the grid or without foreground are 0.
  ImagingParallelFor(
    by * bz,
    [&](Index l0, Index l1) {
      std::vector<float> row(static_cast<size_t>(bx + 2 * radius));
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
        for (Index a = 0; a < bx; ++a)
        {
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
    const Index len = axis == 1 ? by : bz;
    const Index stride = axis == 1 ? bx : bx * by;
    const Index others = axis == 1 ? bz : by;
    const Index otherStride = axis == 1 ? bx * by : bx;
    ImagingParallelFor(
      others * blocks,
      [&](Index w0, Index w1) {
        std::vector<float> in(static_cast<size_t>((len + 2 * radius) * B));
        for (Index item = w0; item < w1; ++item)
        {
          const Index o = item / blocks;
          const Index i0 = (item % blocks) * B;
          const Index width = std::min(B, bx - i0);
          float* base = out + o * otherStride + i0;
          std::fill(in.begin(), in.end(), 0.0f);
          bool any = false;
          for (Index t = 0; t < len; ++t)
          {
            const float* src = base + t * stride;
            float* dst = in.data() + (t + radius) * B;
            for (Index b = 0; b < width; ++b)
            {
              dst[b] = src[b];
              any = any || src[b] != 0.0f;
            }
          }
          if (!any)
          {
            continue;
          }
          for (Index t = 0; t < len; ++t)
          {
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
