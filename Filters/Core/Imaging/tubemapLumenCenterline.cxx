// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapLumenCenterline.h"

#include "tubemapDistanceTransform.h"
#include "tubemapHugePages.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

namespace tubemap
{
std::string LumenCenterline::Summary() const
{
  std::ostringstream s;
  s << this->Points.size() << " points, " << this->Length << " mm; lumen " << this->LumenVoxels
    << " voxels, component " << this->ComponentVoxels << "; deepest " << this->MaxDistance
    << " mm; voxel path " << this->VoxelPath.size() << " voxels";
  return s.str();
}

namespace
{
std::vector<double> ArcLengths(const Polyline3& p)
{
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i)
  {
    s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  }
  return s;
}

// n + 1 points at arc lengths L i / n.
Polyline3 ResampleUniform(const Polyline3& p, const std::vector<double>& s, Index n)
{
  Polyline3 out;
  out.reserve(static_cast<size_t>(n + 1));
  const double L = s.back();
  size_t seg = 0;
  for (Index i = 0; i <= n; ++i)
  {
    const double t = (i == n) ? L : L * static_cast<double>(i) / static_cast<double>(n);
    while (seg + 2 < s.size() && s[seg + 1] < t)
    {
      ++seg;
    }
    const double len = s[seg + 1] - s[seg];
    const double f = len > 0.0 ? std::min(1.0, std::max(0.0, (t - s[seg]) / len)) : 0.0;
    out.push_back(p[seg] + f * (p[seg + 1] - p[seg]));
  }
  out.front() = p.front();
  out.back() = p.back();
  return out;
}
}

Polyline3 SmoothAndResample(const Polyline3& path, double sigma, double spacing)
{
  if (path.size() < 2)
  {
    std::ostringstream msg;
    msg << "centerline path has " << path.size() << " point(s); at least 2 are needed";
    throw Error(msg.str());
  }
  if (!(spacing > 0.0) || !std::isfinite(spacing) || !(sigma >= 0.0) || !std::isfinite(sigma))
  {
    throw Error("centerline smoothing: spacing must be > 0 and sigma >= 0 (both finite)");
  }
  for (const Vec3& p : path)
  {
    if (!p.allFinite())
    {
      throw Error("centerline path has a non-finite point");
    }
  }
  std::vector<double> s = ArcLengths(path);
  if (!(s.back() > 0.0))
  {
    throw Error("centerline path has zero length");
  }
  Polyline3 smooth;
  if (sigma > 0.0)
  {
    const double step = std::min(spacing, sigma) / 4.0;
    const Index m = std::max<Index>(2, static_cast<Index>(std::ceil(s.back() / step)));
    const Polyline3 fine = ResampleUniform(path, s, m);
    const double h = s.back() / static_cast<double>(m);
    const double sig = sigma / h;
    const Index radius = std::min<Index>(m, static_cast<Index>(std::ceil(3.0 * sig)));
    std::vector<double> w(static_cast<size_t>(radius + 1));
    for (Index r = 0; r <= radius; ++r)
    {
      w[static_cast<size_t>(r)] = std::exp(-0.5 * static_cast<double>(r * r) / (sig * sig));
    }
    // Odd reflection about the end points: x(-t) = 2 x(0) - x(t), x(m + t) = 2 x(m) - x(m - t).
    auto at = [&](Index i) -> Vec3 {
      if (i < 0)
      {
        return 2.0 * fine.front() - fine[static_cast<size_t>(std::min(m, -i))];
      }
      if (i > m)
      {
        return 2.0 * fine.back() - fine[static_cast<size_t>(std::max<Index>(0, 2 * m - i))];
      }
      return fine[static_cast<size_t>(i)];
    };
    smooth.resize(fine.size());
    for (Index i = 0; i <= m; ++i)
    {
      Vec3 acc = w[0] * fine[static_cast<size_t>(i)];
      double total = w[0];
      for (Index r = 1; r <= radius; ++r)
      {
        acc += w[static_cast<size_t>(r)] * (at(i - r) + at(i + r));
        total += 2.0 * w[static_cast<size_t>(r)];
      }
      smooth[static_cast<size_t>(i)] = acc / total;
    }
    // The odd reflection keeps the ends analytically; make it exact in floating point too.
    smooth.front() = fine.front();
    smooth.back() = fine.back();
  }
  else
  {
    smooth = path;
  }
  s = ArcLengths(smooth);
  const Index n = std::max<Index>(1, static_cast<Index>(std::llround(s.back() / spacing)));
  return ResampleUniform(smooth, s, n);
}

LumenCenterline ExtractLumenCenterline(const std::uint8_t* mask, const ImagingGrid& grid,
  const CenterlineOptions& options, const ProgressCallback& progress)
{
  grid.Validate();
  if (!mask)
  {
    throw Error("centerline extraction: the mask buffer is null");
  }
  if (!(options.PenaltyExponent > 0.0 && options.PenaltyExponent <= 16.0))
  {
    std::ostringstream msg;
    msg << "centerline extraction: PenaltyExponent must be in (0, 16] (got "
        << options.PenaltyExponent << ")";
    throw Error(msg.str());
  }
  if (!(options.SmoothingSigma >= 0.0) || !std::isfinite(options.SmoothingSigma) ||
    !(options.PointSpacing > 0.0) || !std::isfinite(options.PointSpacing) ||
    !(options.EndpointSearchRadius >= 0.0) || !std::isfinite(options.EndpointSearchRadius))
  {
    throw Error("centerline extraction: SmoothingSigma and EndpointSearchRadius must be >= 0 and "
                "PointSpacing > 0 (all finite)");
  }
  if (options.UseGivenEndpoints && (!options.StartPoint.allFinite() || !options.EndPoint.allFinite()))
  {
    throw Error("centerline extraction: the start or end point is not finite");
  }
  const int threads = options.Threads > 0 ? options.Threads : ImagingThreadCount();
  const Index nx = grid.Dimensions[0], ny = grid.Dimensions[1], nz = grid.Dimensions[2];
  ReportProgress(progress, 0.0);
  std::ostringstream timing;
  auto last = std::chrono::steady_clock::now();
  auto lap = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    timing << (timing.tellp() > 0 ? ", " : "") << name << " "
           << std::chrono::duration<double>(now - last).count() << " s";
    last = now;
  };

  // --- Bounding box of the lumen. ---------------------------------------------------------------
  Index lo[3] = { nx, ny, nz }, hi[3] = { -1, -1, -1 };
  Index lumenVoxels = 0;
  {
    std::mutex m;
    ImagingParallelFor(
      nz,
      [&](Index k0, Index k1) {
        Index l[3] = { nx, ny, nz }, h[3] = { -1, -1, -1 };
        Index count = 0;
        for (Index k = k0; k < k1; ++k)
        {
          for (Index j = 0; j < ny; ++j)
          {
            const std::uint8_t* row = mask + nx * (j + ny * k);
            for (Index i = 0; i < nx; ++i)
            {
              if (row[i])
              {
                ++count;
                l[0] = std::min(l[0], i);
                h[0] = std::max(h[0], i);
                l[1] = std::min(l[1], j);
                h[1] = std::max(h[1], j);
                l[2] = std::min(l[2], k);
                h[2] = std::max(h[2], k);
              }
            }
          }
        }
        std::lock_guard<std::mutex> lock(m);
        lumenVoxels += count;
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::min(lo[a], l[a]);
          hi[a] = std::max(hi[a], h[a]);
        }
      },
      threads);
  }
  if (lumenVoxels == 0)
  {
    throw Error("mask has no foreground voxel (no lumen)");
  }
  if (lumenVoxels < 2)
  {
    throw Error("mask has a single foreground voxel; a centerline needs a lumen of several voxels");
  }

  // --- Padded crop: one background voxel on every side. -----------------------------------------
  const std::array<Index, 3> cd{ { hi[0] - lo[0] + 3, hi[1] - lo[1] + 3, hi[2] - lo[2] + 3 } };
  const Index cx = cd[0], cxy = cd[0] * cd[1];
  const Index cn = cxy * cd[2];
  std::vector<std::uint8_t> in = LargeVector(static_cast<size_t>(cn), std::uint8_t(0));
  ImagingParallelFor(
    hi[2] - lo[2] + 1,
    [&](Index t0, Index t1) {
      for (Index k = lo[2] + t0; k < lo[2] + t1; ++k)
      {
        for (Index j = lo[1]; j <= hi[1]; ++j)
        {
          const std::uint8_t* src = mask + grid.Linear(lo[0], j, k);
          std::uint8_t* dst = in.data() + 1 + cx * ((j - lo[1] + 1) + cd[1] * (k - lo[2] + 1));
          for (Index i = 0; i <= hi[0] - lo[0]; ++i)
          {
            dst[i] = src[i] ? 1 : 0;
          }
        }
      }
    },
    threads);
  lap("crop");
  auto cropIndex = [&](Index v, Index& i, Index& j, Index& k) {
    i = v % cx;
    j = (v / cx) % cd[1];
    k = v / cxy;
  };
  auto worldOf = [&](Index v) {
    Index i, j, k;
    cropIndex(v, i, j, k);
    return grid.Point(i - 1 + lo[0], j - 1 + lo[1], k - 1 + lo[2]);
  };

  // --- 1. Distance from boundary, turned into the penalty P = (Dmax / D)^p in place. ------------
  std::vector<float> pen = DistanceToBackground(in.data(), cd, grid.Spacing, threads,
    [&](double f) { return !progress || progress(0.3 * f); });
  double dmax = 0.0;
  Index deepest = -1;
  for (Index v = 0; v < cn; ++v)
  {
    if (pen[static_cast<size_t>(v)] > dmax)
    {
      dmax = pen[static_cast<size_t>(v)];
      deepest = v;
    }
  }
  const double p = options.PenaltyExponent;
  ImagingParallelFor(
    cn,
    [&](Index v0, Index v1) {
      for (Index v = v0; v < v1; ++v)
      {
        const float d = pen[static_cast<size_t>(v)];
        pen[static_cast<size_t>(v)] = in[static_cast<size_t>(v)]
          ? static_cast<float>(std::pow(dmax / static_cast<double>(d), p))
          : std::numeric_limits<float>::infinity();
      }
    },
    threads);
  auto depthAt = [&](Index v) -> double {
    const float q = pen[static_cast<size_t>(v)];
    return std::isfinite(q) ? dmax * std::pow(static_cast<double>(q), -1.0 / p) : 0.0;
  };
  lap("distance map");
  ReportProgress(progress, 0.32);

  // 26 neighbours: offsets and step lengths (mm).
  Index offset[26];
  double stepLength[26];
  {
    int n = 0;
    for (int dk = -1; dk <= 1; ++dk)
    {
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          if (di == 0 && dj == 0 && dk == 0)
          {
            continue;
          }
          offset[n] = di + cx * dj + cxy * dk;
          stepLength[n] = (grid.Direction *
            Vec3(di * grid.Spacing[0], dj * grid.Spacing[1], dk * grid.Spacing[2]))
                            .norm();
          ++n;
        }
      }
    }
  }

  std::vector<float> dist = LargeVector(static_cast<size_t>(cn), std::numeric_limits<float>::infinity());
  // Single-source shortest paths over the 26-connected lumen from `root`: a step costs its length
  // (penalized = false: the geodesic distance of the end-point sweep) or its length times the
  // mean penalty of its two voxels. Stops once `target` (>= 0) is settled; otherwise runs over the
  // whole component. Returns the settled voxel with the largest distance (the farthest) and the
  // number settled. dist holds the distances afterwards.
  //
  // Every step costs at least stepMin (P >= 1), so with buckets stepMin wide no voxel of a bucket
  // can improve another of the same bucket: Dial's bucket queue settles them exactly, in O(1) per
  // operation, with a circular array of ceil(max step cost / width) + 2 buckets. Very large
  // penalty ranges (high exponents) fall back to a binary heap.
  double stepMin = stepLength[0], stepMax = stepLength[0];
  for (int n = 1; n < 26; ++n)
  {
    stepMin = std::min(stepMin, stepLength[n]);
    stepMax = std::max(stepMax, stepLength[n]);
  }
  float penMax = 1.0f;
  for (Index v = 0; v < cn; ++v)
  {
    if (in[static_cast<size_t>(v)])
    {
      penMax = std::max(penMax, pen[static_cast<size_t>(v)]);
    }
  }
  auto shortest = [&](Index root, bool penalized, Index target, Index& settled, double p0,
                    double p1) -> Index {
    using Entry = std::pair<float, std::uint32_t>;
    std::fill(dist.begin(), dist.end(), std::numeric_limits<float>::infinity());
    settled = 0;
    Index farthest = root;
    float farthestDist = 0.0f;
    bool found = false;
    // Settles u (its distance is final) and relaxes its 26 neighbours; push(v, d) queues them.
    auto settle = [&](Index u, auto&& push) {
      const float du = dist[static_cast<size_t>(u)];
      if (du > farthestDist)
      {
        farthestDist = du;
        farthest = u;
      }
      if ((++settled & 0xffff) == 0)
      {
        ReportProgress(progress,
          p0 + (p1 - p0) * std::min(1.0, static_cast<double>(settled) / static_cast<double>(lumenVoxels)));
      }
      const double pu = pen[static_cast<size_t>(u)];
      for (int n = 0; n < 26; ++n)
      {
        const Index v = u + offset[n];
        if (!in[static_cast<size_t>(v)])
        {
          continue;
        }
        const double w = penalized
          ? stepLength[n] * 0.5 * (pu + static_cast<double>(pen[static_cast<size_t>(v)]))
          : stepLength[n];
        const float nd = du + static_cast<float>(w);
        if (nd < dist[static_cast<size_t>(v)])
        {
          dist[static_cast<size_t>(v)] = nd;
          push(v, nd);
        }
      }
    };
    dist[static_cast<size_t>(root)] = 0.0f;
    const double width = stepMin;
    const double buckets =
      std::ceil(stepMax * (penalized ? static_cast<double>(penMax) : 1.0) / width) + 2.0;
    if (buckets <= static_cast<double>(1 << 22))
    {
      const size_t nb = static_cast<size_t>(buckets);
      std::vector<std::vector<Entry>> ring(nb);
      Index queued = 1;
      ring[0].emplace_back(0.0f, static_cast<std::uint32_t>(root));
      for (std::uint64_t current = 0; queued > 0 && !found; ++current)
      {
        std::vector<Entry>& bucket = ring[current % nb];
        // The bucket may grow while it is processed (rounding can put a relaxed voxel back in
        // the current bucket); an index loop sees those entries too.
        for (size_t e = 0; e < bucket.size(); ++e)
        {
          const Entry entry = bucket[e];
          --queued;
          const Index u = entry.second;
          if (entry.first > dist[static_cast<size_t>(u)])
          {
            continue; // stale
          }
          if (u == target)
          {
            found = true;
            break;
          }
          settle(u, [&](Index v, float d) {
            const std::uint64_t slot = std::max<std::uint64_t>(
              current, static_cast<std::uint64_t>(static_cast<double>(d) / width));
            ring[slot % nb].emplace_back(d, static_cast<std::uint32_t>(v));
            ++queued;
          });
        }
        bucket.clear();
      }
    }
    else
    {
      std::vector<Entry> heap;
      heap.reserve(1 << 16);
      auto greater = [](const Entry& x, const Entry& y) { return x.first > y.first; };
      heap.emplace_back(0.0f, static_cast<std::uint32_t>(root));
      while (!heap.empty())
      {
        std::pop_heap(heap.begin(), heap.end(), greater);
        const Entry top = heap.back();
        heap.pop_back();
        const Index u = top.second;
        if (top.first > dist[static_cast<size_t>(u)])
        {
          continue; // stale entry
        }
        if (u == target)
        {
          found = true;
          break;
        }
        settle(u, [&](Index v, float d) {
          heap.emplace_back(d, static_cast<std::uint32_t>(v));
          std::push_heap(heap.begin(), heap.end(), greater);
        });
      }
    }
    if (target >= 0 && !found)
    {
      throw Error("start and end points are not connected through the lumen");
    }
    return farthest;
  };

  // Nearest lumen voxel (crop index) to a world point within the search radius, or -1.
  auto nearestLumen = [&](const Vec3& world) -> Index {
    const Vec3 ci = grid.ContinuousIndex(world);
    Index best = -1;
    double bestD2 = options.EndpointSearchRadius * options.EndpointSearchRadius;
    Index c[3], e[3];
    for (int a = 0; a < 3; ++a)
    {
      c[a] = static_cast<Index>(std::llround(ci[a])) - lo[a] + 1;
      e[a] = static_cast<Index>(std::ceil(options.EndpointSearchRadius / grid.Spacing[a])) + 1;
    }
    for (Index k = std::max<Index>(1, c[2] - e[2]); k <= std::min(cd[2] - 2, c[2] + e[2]); ++k)
    {
      for (Index j = std::max<Index>(1, c[1] - e[1]); j <= std::min(cd[1] - 2, c[1] + e[1]); ++j)
      {
        for (Index i = std::max<Index>(1, c[0] - e[0]); i <= std::min(cd[0] - 2, c[0] + e[0]); ++i)
        {
          const Index v = i + cx * j + cxy * k;
          if (!in[static_cast<size_t>(v)])
          {
            continue;
          }
          const double d2 = (worldOf(v) - world).squaredNorm();
          if (d2 <= bestD2)
          {
            bestD2 = d2;
            best = v;
          }
        }
      }
    }
    return best;
  };

  // --- 2. End points. -----------------------------------------------------------------------------
  LumenCenterline out;
  out.LumenVoxels = lumenVoxels;
  out.MaxDistance = dmax;
  Index a = -1, b = -1;
  if (options.UseGivenEndpoints)
  {
    a = nearestLumen(options.StartPoint);
    b = nearestLumen(options.EndPoint);
    for (int e = 0; e < 2; ++e)
    {
      if ((e == 0 ? a : b) < 0)
      {
        const Vec3& q = e == 0 ? options.StartPoint : options.EndPoint;
        std::ostringstream msg;
        msg << (e == 0 ? "start" : "end") << " point (" << q[0] << ", " << q[1] << ", " << q[2]
            << ") mm is not within " << options.EndpointSearchRadius << " mm of the lumen";
        throw Error(msg.str());
      }
    }
    if (a == b)
    {
      throw Error("start and end points fall on the same lumen voxel");
    }
  }
  else
  {
    Index reached = 0;
    a = shortest(deepest, false, -1, reached, 0.32, 0.38);
    b = shortest(a, false, -1, reached, 0.38, 0.45);
    out.ComponentVoxels = reached;
    // Orientation: start at the end nearer the feet (lower world z; for a colon the rectum), so
    // the same anatomy gives the same direction whatever the patient position.
    if (worldOf(b)[2] < worldOf(a)[2])
    {
      std::swap(a, b);
    }
    lap("end points");
    ReportProgress(progress, 0.45);
    if (a == b || reached < 2)
    {
      throw Error("the lumen component is a single voxel; no centerline");
    }
  }

  // --- 3. Penalized Dijkstra from A until B is settled. -----------------------------------------
  {
    Index settled = 0;
    shortest(a, true, b, settled, 0.45, 0.95);
  }
  lap("minimal path");
  ReportProgress(progress, 0.95);

  // Back-track from B along the steepest predecessor (the one minimizing dist(v) + w(v, u)).
  std::vector<Index> voxels{ b };
  {
    Index u = b;
    const Index guard = cn;
    while (u != a)
    {
      Index best = -1;
      double bestValue = std::numeric_limits<double>::infinity();
      const double pu = pen[static_cast<size_t>(u)];
      for (int n = 0; n < 26; ++n)
      {
        const Index v = u - offset[n];
        const float dv = dist[static_cast<size_t>(v)];
        if (!in[static_cast<size_t>(v)] || !(dv < dist[static_cast<size_t>(u)]))
        {
          continue;
        }
        const double value = static_cast<double>(dv) +
          stepLength[n] * 0.5 * (pu + static_cast<double>(pen[static_cast<size_t>(v)]));
        if (value < bestValue)
        {
          bestValue = value;
          best = v;
        }
      }
      if (best < 0 || static_cast<Index>(voxels.size()) > guard)
      {
        throw Error("centerline extraction: back-tracking the minimal path failed");
      }
      u = best;
      voxels.push_back(u);
    }
  }
  std::reverse(voxels.begin(), voxels.end()); // from A to B
  out.VoxelPath.reserve(voxels.size());
  for (Index v : voxels)
  {
    out.VoxelPath.push_back(worldOf(v));
  }
  out.Start = out.VoxelPath.front();
  out.End = out.VoxelPath.back();

  // --- 4. Smoothing and resampling; 5. radius. --------------------------------------------------
  out.Points = SmoothAndResample(out.VoxelPath, options.SmoothingSigma, options.PointSpacing);
  out.ArcLength = ArcLengths(out.Points);
  out.Length = out.ArcLength.back();
  out.Radius.resize(out.Points.size());
  for (size_t q = 0; q < out.Points.size(); ++q)
  {
    Vec3 ci = grid.ContinuousIndex(out.Points[q]);
    for (int ax = 0; ax < 3; ++ax)
    {
      ci[ax] = std::min(std::max(ci[ax] - static_cast<double>(lo[ax]) + 1.0, 0.0),
        static_cast<double>(cd[static_cast<size_t>(ax)] - 1) - 1e-9);
    }
    const Index i0 = static_cast<Index>(ci[0]), j0 = static_cast<Index>(ci[1]),
                k0 = static_cast<Index>(ci[2]);
    const double fx = ci[0] - static_cast<double>(i0), fy = ci[1] - static_cast<double>(j0),
                 fz = ci[2] - static_cast<double>(k0);
    double d = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const Index di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
      const Index ii = std::min(i0 + di, cd[0] - 1), jj = std::min(j0 + dj, cd[1] - 1),
                  kk = std::min(k0 + dk, cd[2] - 1);
      const double wgt = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy) * (dk ? fz : 1 - fz);
      d += wgt * depthAt(ii + cx * jj + cxy * kk);
    }
    out.Radius[q] = d;
  }
  lap("smoothing and radius");
  out.Timing = timing.str();
  ReportProgress(progress, 1.0);
  return out;
}
}
