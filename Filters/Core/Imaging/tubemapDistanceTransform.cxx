// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapDistanceTransform.h"

#include "tubemapHugePages.h"
#include "tubemapImagingGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tubemap
{
namespace
{
// Lower envelope of the parabolas w (p - q)^2 + f[q] over the sites q = 0..n-1 plus two
// virtual background sites (f = 0) at q = -1 and q = n. f is read with stride fs, the result
// written to out with stride os. v, z: scratch of n + 3 entries.
void Envelope(const float* f, Index fs, Index n, double w, float* out, Index os,
  std::vector<Index>& v, std::vector<double>& z)
{
  auto value = [&](Index q) -> double {
    return (q < 0 || q >= n) ? 0.0 : static_cast<double>(f[q * fs]);
  };
  Index k = 0;
  v[0] = -1;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (Index q = 0; q <= n; ++q)
  {
    const double fq = value(q) + w * static_cast<double>(q) * static_cast<double>(q);
    double s = 0.0;
    while (true)
    {
      const Index r = v[static_cast<size_t>(k)];
      const double fr = value(r) + w * static_cast<double>(r) * static_cast<double>(r);
      s = (fq - fr) / (2.0 * w * static_cast<double>(q - r));
      if (s <= z[static_cast<size_t>(k)])
      {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v[static_cast<size_t>(k)] = q;
    z[static_cast<size_t>(k)] = s;
    z[static_cast<size_t>(k + 1)] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (Index p = 0; p < n; ++p)
  {
    while (z[static_cast<size_t>(k + 1)] < static_cast<double>(p))
    {
      ++k;
    }
    const Index q = v[static_cast<size_t>(k)];
    const double d = static_cast<double>(p - q);
    out[p * os] = static_cast<float>(w * d * d + value(q));
  }
}
}

std::vector<float> DistanceToBackground(const std::uint8_t* mask, const std::array<Index, 3>& dims,
  const Vec3& spacing, int threads, const ProgressCallback& progress)
{
  if (!mask)
  {
    throw Error("distance transform: the mask buffer is null");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (dims[static_cast<size_t>(a)] <= 0)
    {
      throw Error("distance transform: the mask is empty");
    }
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
    {
      throw Error("distance transform: the spacing must be positive and finite");
    }
  }
  if (threads <= 0)
  {
    threads = ImagingThreadCount();
  }
  const Index nx = dims[0], ny = dims[1], nz = dims[2];
  std::vector<float> g = LargeVector(static_cast<size_t>(nx * ny * nz), 0.0f);
  ReportProgress(progress, 0.0);

  // Pass 1 (i): distance in voxels to the nearest background voxel of the row.
  const double wx = spacing[0] * spacing[0];
  ImagingParallelFor(
    ny * nz,
    [&](Index l0, Index l1) {
      for (Index line = l0; line < l1; ++line)
      {
        const std::uint8_t* m = mask + nx * line;
        float* out = g.data() + nx * line;
        Index last = -1; // last background index seen (virtual background at -1)
        for (Index i = 0; i < nx; ++i)
        {
          if (!m[i])
          {
            last = i;
            out[i] = 0.0f;
          }
          else
          {
            out[i] = static_cast<float>(i - last);
          }
        }
        last = nx; // virtual background at nx
        for (Index i = nx - 1; i >= 0; --i)
        {
          if (!m[i])
          {
            last = i;
          }
          else
          {
            const double d = std::min<double>(out[i], static_cast<double>(last - i));
            out[i] = static_cast<float>(d * d * wx);
          }
        }
      }
    },
    threads);
  ReportProgress(progress, 0.3);

  // Passes 2 (j) and 3 (k): lower envelopes on blocks of 16 columns.
  constexpr Index B = 16;
  const Index blocks = (nx + B - 1) / B;
  for (int axis = 1; axis <= 2; ++axis)
  {
    const ImagingLinePass pass = LinePassAlong(axis, nx, ny, nz);
    const Index len = pass.Length, stride = pass.Stride, others = pass.Lines,
                otherStride = pass.LineStride;
    const double w = spacing[axis] * spacing[axis];
    ImagingParallelFor(
      others * blocks,
      [&](Index w0, Index w1) {
        std::vector<float> in(static_cast<size_t>(len * B)), out(static_cast<size_t>(len * B));
        std::vector<Index> v(static_cast<size_t>(len + 3));
        std::vector<double> z(static_cast<size_t>(len + 3));
        for (Index item = w0; item < w1; ++item)
        {
          const Index o = item / blocks;
          const Index i0 = (item % blocks) * B;
          const Index width = std::min(B, nx - i0);
          float* base = g.data() + o * otherStride + i0;
          bool any = false;
          for (Index t = 0; t < len; ++t)
          {
            const float* row = base + t * stride;
            for (Index b = 0; b < width; ++b)
            {
              in[static_cast<size_t>(t * B + b)] = row[b];
              any = any || row[b] != 0.0f;
            }
          }
          if (!any)
          {
            continue; // no foreground in these columns: they stay 0
          }
          for (Index b = 0; b < width; ++b)
          {
            Envelope(in.data() + b, B, len, w, out.data() + b, B, v, z);
          }
          for (Index t = 0; t < len; ++t)
          {
            float* row = base + t * stride;
            for (Index b = 0; b < width; ++b)
            {
              row[b] = out[static_cast<size_t>(t * B + b)];
            }
          }
        }
      },
      threads);
    ReportProgress(progress, axis == 1 ? 0.65 : 0.95);
  }

  // Square roots; background voxels are 0 by construction (a background site is at distance 0).
  ImagingParallelFor(
    nx * ny * nz,
    [&](Index v0, Index v1) {
      for (Index v = v0; v < v1; ++v)
      {
        g[static_cast<size_t>(v)] = mask[v] ? std::sqrt(g[static_cast<size_t>(v)]) : 0.0f;
      }
    },
    threads);
  ReportProgress(progress, 1.0);
  return g;
}
}
