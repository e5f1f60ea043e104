// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapColonSegments.h"

#include "tubemapLumenMask.h"
#include "tubemapPointGrid.h"
#include "tubemapVoxelRuns.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tubemap
{
double ColonSegments::AirLengthFraction() const
{
  const double length = this->ColonLength();
  if (!(length > 0.0))
  {
    return 0.0;
  }
  // The union of the intervals (the gaps list only those of at least MinGap).
  std::vector<std::pair<double, double>> iv;
  for (const ColonSegment& s : this->Segments)
  {
    iv.emplace_back(s.StartArc, s.EndArc);
  }
  std::sort(iv.begin(), iv.end());
  double sum = 0.0, lo = 0.0, hi = -1.0;
  for (const auto& p : iv)
  {
    if (p.first > hi)
    {
      sum += std::max(0.0, hi - lo);
      lo = p.first;
      hi = p.second;
    }
    else
    {
      hi = std::max(hi, p.second);
    }
  }
  sum += std::max(0.0, hi - lo);
  return std::min(1.0, sum / length);
}

Index ColonSegments::LongestSegment() const
{
  Index best = -1;
  for (Index i = 0; i < static_cast<Index>(this->Segments.size()); ++i)
  {
    if (best < 0 || this->Segments[i].Length() > this->Segments[best].Length())
    {
      best = i;
    }
  }
  return best;
}

namespace
{
void CheckOptions(const ColonSegmentsOptions& o)
{
  if (!std::isfinite(o.AirThreshold))
  {
    throw Error("colon segments: AirThreshold must be finite");
  }
  if (!(o.LabelMargin >= 0.0 && o.LabelMargin <= 50.0))
  {
    throw Error("colon segments: LabelMargin must be in [0, 50] mm");
  }
  RequireAtLeast(o.MinSegmentVolume, 0.0, "colon segments", "MinSegmentVolume");
  RequireAbove(o.MaxArcJump, 0.0, "colon segments", "MaxArcJump");
  RequireAtLeast(o.MinGap, 0.0, "colon segments", "MinGap");
}

// The pieces' centerlines as one polyline: the piece with the lowest tip (world z: the feet, the
// rectum) first, from that tip; then, from the current end, the unused piece with the nearest
// tip, from that tip, joined by a straight bridge sampled at about 1 mm (its radius interpolated
// between the two tips). `bridges` receives the bridges' arc intervals.
LumenCenterline ChainPieces(std::vector<LumenCenterline>& pieces,
  std::vector<std::pair<double, double>>& bridges)
{
  auto reverse = [](LumenCenterline& c) {
    std::reverse(c.Points.begin(), c.Points.end());
    std::reverse(c.Radius.begin(), c.Radius.end());
  };
  std::size_t first = 0;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t q = 0; q < pieces.size(); ++q)
  {
    for (const Vec3* tip : { &pieces[q].Points.front(), &pieces[q].Points.back() })
    {
      if (tip->z() < lowest)
      {
        lowest = tip->z();
        first = q;
      }
    }
  }
  if (pieces[first].Points.back().z() < pieces[first].Points.front().z())
  {
    reverse(pieces[first]);
  }
  LumenCenterline out = pieces[first];
  std::vector<char> used(pieces.size(), 0);
  used[first] = 1;
  for (std::size_t step = 1; step < pieces.size(); ++step)
  {
    const Vec3 end = out.Points.back();
    std::size_t best = 0;
    bool flip = false;
    double bestD = std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < pieces.size(); ++q)
    {
      if (used[q])
      {
        continue;
      }
      const double df = (pieces[q].Points.front() - end).norm();
      const double db = (pieces[q].Points.back() - end).norm();
      if (std::min(df, db) < bestD)
      {
        bestD = std::min(df, db);
        best = q;
        flip = db < df;
      }
    }
    used[best] = 1;
    if (flip)
    {
      reverse(pieces[best]);
    }
    const LumenCenterline& next = pieces[best];
    const int k = std::max(1, static_cast<int>(std::ceil(bestD)));
    const double r0 = out.Radius.back(), r1 = next.Radius.front();
    const std::size_t from = out.Points.size() - 1; // the bridge runs from this point ...
    for (int i = 1; i < k; ++i)
    {
      const double t = static_cast<double>(i) / k;
      out.Points.push_back((1.0 - t) * end + t * next.Points.front());
      out.Radius.push_back((1.0 - t) * r0 + t * r1);
    }
    const std::size_t to = out.Points.size(); // ... to the next piece's first point
    out.Points.insert(out.Points.end(), next.Points.begin(), next.Points.end());
    out.Radius.insert(out.Radius.end(), next.Radius.begin(), next.Radius.end());
    bridges.emplace_back(static_cast<double>(from), static_cast<double>(to)); // arcs below
    out.LumenVoxels += next.LumenVoxels;
  }
  out.ArcLength.assign(out.Points.size(), 0.0);
  for (std::size_t i = 1; i < out.Points.size(); ++i)
  {
    out.ArcLength[i] = out.ArcLength[i - 1] + (out.Points[i] - out.Points[i - 1]).norm();
  }
  out.Length = out.ArcLength.back();
  for (auto& b : bridges)
  {
    b.first = out.ArcLength[static_cast<std::size_t>(b.first)];
    b.second = out.ArcLength[static_cast<std::size_t>(b.second)];
  }
  out.Start = out.Points.front();
  out.End = out.Points.back();
  return out;
}

// The longest contiguous stretch of sorted arc lengths (no jump above maxJump), by samples.
std::pair<double, double> MainStretch(std::vector<float>& v, double maxJump)
{
  std::sort(v.begin(), v.end());
  std::size_t bestBegin = 0, bestEnd = 1, begin = 0;
  for (std::size_t q = 1; q <= v.size(); ++q)
  {
    if (q == v.size() || v[q] - v[q - 1] > maxJump)
    {
      if (q - begin > bestEnd - bestBegin)
      {
        bestBegin = begin;
        bestEnd = q;
      }
      begin = q;
    }
  }
  return { v[bestBegin], v[bestEnd - 1] };
}
}

void ProjectColonSegments(const VoxelRuns& air, const RunComponents& comps,
  const std::vector<Index>& segmentOf, const ImagingGrid& grid, double maxArcJump,
  ColonSegments& out, const ProgressCallback& progress)
{
  const std::array<Index, 3>& dims = grid.Dimensions;
  const Polyline3& cl = out.Centerline.Points;
  const std::vector<double>& arc = out.Centerline.ArcLength;
  // 3. Arc lengths of the segments' voxels: samples about every 1.5 mm along each axis are
  // enough for the quantiles, and keep the nearest-point queries to a few per cubic
  // centimetre on fine CTs.
  int stride[3];
  for (int a = 0; a < 3; ++a)
  {
    stride[a] = std::max(1, static_cast<int>(std::floor(1.5 / grid.Spacing[a])));
  }
  const PointGrid nearest(cl);
  std::vector<std::vector<float>> arcs(out.Segments.size());
  std::vector<std::vector<Vec3, Eigen::aligned_allocator<Vec3>>> where(out.Segments.size());
  // A seed must stay in its component whatever the segmentation's later steps do at the edges:
  // prefer voxels off the grid's faces whose 6 neighbours are colon air too.
  std::vector<std::vector<char>> interior(out.Segments.size());
  auto isAir = [&](Index i, Index j, Index k) { return air.Find(i, j, k) >= 0; };
  auto isInterior = [&](Index i, Index j, Index k) {
    if (i <= 0 || j <= 0 || k <= 0 || i >= dims[0] - 1 || j >= dims[1] - 1 || k >= dims[2] - 1)
    {
      return false;
    }
    return isAir(i - 1, j, k) && isAir(i + 1, j, k) && isAir(i, j - 1, k) && isAir(i, j + 1, k) &&
      isAir(i, j, k - 1) && isAir(i, j, k + 1);
  };
  const Index ny = dims[1];
  for (Index line = 0; line < air.Lines(); ++line)
  {
    const Index j = line % ny, k = line / ny;
    if (j % stride[1] != 0 || k % stride[2] != 0)
    {
      continue;
    }
    for (Index r = air.LineStart[line]; r < air.LineStart[line + 1]; ++r)
    {
      const Index s = segmentOf[comps.RunComponent[static_cast<std::size_t>(r)]];
      if (s < 0)
      {
        continue;
      }
      for (Index i = air.Begin[r]; i < air.End[r]; ++i)
      {
        if (i % stride[0] != 0 && i != air.Begin[r])
        {
          continue;
        }
        const Vec3 p = grid.Point(i, j, k);
        arcs[s].push_back(static_cast<float>(arc[nearest.Nearest(p)]));
        where[s].push_back(p);
        interior[s].push_back(isInterior(i, j, k) ? 1 : 0);
      }
    }
    if ((line & 1023) == 0)
    {
      ReportProgress(progress, 0.85 * static_cast<double>(line) / air.Lines());
    }
  }
  for (std::size_t s = 0; s < out.Segments.size(); ++s)
  {
    ColonSegment& seg = out.Segments[s];
    if (arcs[s].empty())
    {
      // Every voxel between the sampled lines (a thin pocket): its first voxel stands for it.
      for (Index line = 0; line < air.Lines() && arcs[s].empty(); ++line)
      {
        for (Index r = air.LineStart[line]; r < air.LineStart[line + 1]; ++r)
        {
          if (segmentOf[comps.RunComponent[static_cast<std::size_t>(r)]] == static_cast<Index>(s))
          {
            const Vec3 p = grid.Point(air.Begin[r], line % ny, line / ny);
            arcs[s].push_back(static_cast<float>(arc[nearest.Nearest(p)]));
            where[s].push_back(p);
            interior[s].push_back(0);
            break;
          }
        }
      }
    }
    std::vector<float> sorted = arcs[s];
    const std::pair<double, double> stretch = MainStretch(sorted, maxArcJump);
    seg.StartArc = stretch.first;
    seg.EndArc = stretch.second;
    const double middle = 0.5 * (seg.StartArc + seg.EndArc);
    std::size_t best = 0;
    for (std::size_t q = 1; q < arcs[s].size(); ++q)
    {
      const bool better = interior[s][q] != interior[s][best]
        ? interior[s][q] > interior[s][best]
        : std::abs(arcs[s][q] - middle) < std::abs(arcs[s][best] - middle);
      if (better)
      {
        best = q;
      }
    }
    seg.SeedPoint = where[s][best];
  }
  ReportProgress(progress, 1.0);
}

void OrderColonSegments(ColonSegments& out, double minGap)
{
  std::stable_sort(out.Segments.begin(), out.Segments.end(),
    [](const ColonSegment& a, const ColonSegment& b) {
      return a.StartArc + a.EndArc < b.StartArc + b.EndArc;
    });

  // 4. Gaps: the uncovered parts of [0, L].
  std::vector<std::pair<double, double>> iv;
  for (const ColonSegment& s : out.Segments)
  {
    iv.emplace_back(s.StartArc, s.EndArc);
  }
  std::sort(iv.begin(), iv.end());
  double reach = 0.0;
  for (const auto& p : iv)
  {
    if (p.first - reach >= minGap)
    {
      out.Gaps.push_back({ reach, p.first });
    }
    reach = std::max(reach, p.second);
  }
  if (out.ColonLength() - reach >= minGap)
  {
    out.Gaps.push_back({ reach, out.ColonLength() });
  }
}

void PlaceColonSegments(const VoxelRuns& air, const RunComponents& comps,
  const std::vector<Index>& segmentOf, const ImagingGrid& grid, double maxArcJump, double minGap,
  ColonSegments& out, const ProgressCallback& progress)
{
  ProjectColonSegments(air, comps, segmentOf, grid, maxArcJump, out, progress);
  OrderColonSegments(out, minGap);
}

template <class T>
ColonSegments FindImpl(const T* hu, const std::uint8_t* colon, const ImagingGrid& grid,
  const ColonSegmentsOptions& options, const ProgressCallback& progress)
{
  grid.Validate();
  CheckOptions(options);
  if (!hu || !colon)
  {
    throw Error("colon segments: no CT or no colon label");
  }
  const std::array<Index, 3>& dims = grid.Dimensions;
  const Index n = grid.VoxelCount();
  ColonSegments out;
  for (Index v = 0; v < n; ++v)
  {
    out.LabelVoxels += colon[v] != 0;
  }
  if (out.LabelVoxels == 0)
  {
    throw Error("colon label has no voxel");
  }

  // 1. The label's centerline (rectum first).
  CenterlineOptions co;
  co.Threads = options.Threads;
  auto sub = [&](double a, double b) -> ProgressCallback {
    if (!progress)
    {
      return {};
    }
    return [&progress, a, b](double f) { return progress(a + (b - a) * f); };
  };
  std::vector<std::uint8_t> label(static_cast<std::size_t>(n));
  for (Index v = 0; v < n; ++v)
  {
    label[v] = colon[v] != 0 ? 1 : 0;
  }
  // A label can come in pieces (a CT slab that cuts the colon, a segmentation's breaks): each
  // piece of at least MinLabelPieceVolume gets its own centerline, and the pieces are chained
  // rectum first, each to the unused piece with the nearest tip, by straight bridges (see the
  // header).
  const double voxelVolume = grid.Spacing.prod() * std::abs(grid.Direction.determinant());
  {
    const std::uint8_t* lm = label.data();
    const VoxelRuns runs = ExtractRuns(dims, [lm](Index v) { return lm[v] != 0; }, options.Threads);
    const RunComponents pieces = LabelRuns(runs, 26);
    std::vector<Index> order;
    for (Index c = 0; c < pieces.Components; ++c)
    {
      if (static_cast<double>(pieces.ComponentVoxels[c]) * voxelVolume >= options.MinLabelPieceVolume)
      {
        order.push_back(c);
      }
    }
    if (order.empty())
    {
      std::ostringstream msg;
      msg << "colon label: no piece of at least " << options.MinLabelPieceVolume / 1000.0
          << " mL (" << pieces.Components << " pieces, " << out.LabelVoxels << " voxels)";
      throw Error(msg.str());
    }
    std::vector<LumenCenterline> lines;
    std::vector<std::uint8_t> one(static_cast<std::size_t>(n));
    std::vector<std::uint8_t> selected(static_cast<std::size_t>(pieces.Components), 0);
    for (std::size_t q = 0; q < order.size(); ++q)
    {
      std::fill(selected.begin(), selected.end(), 0);
      selected[static_cast<std::size_t>(order[q])] = 1;
      std::fill(one.begin(), one.end(), 0);
      PaintRuns(runs, &pieces, &selected, one.data(), 1, options.Threads);
      try
      {
        lines.push_back(ExtractLumenCenterline(one.data(), grid, co,
          sub(0.6 * q / order.size(), 0.6 * (q + 1) / order.size())));
      }
      catch (const Aborted&)
      {
        throw;
      }
      catch (const Error& e)
      {
        throw Error(std::string("colon label: no centerline through it (") + e.what() + ")");
      }
    }
    out.LabelPieces = static_cast<Index>(lines.size());
    out.Centerline = ChainPieces(lines, out.Bridges);
  }

  // 2. Air within the margin of the label, in components.
  DilateByMargin(label.data(), grid, options.LabelMargin, options.Threads);
  const double threshold = options.AirThreshold;
  const std::uint8_t* m = label.data();
  const VoxelRuns air = ExtractRuns(dims,
    [m, hu, threshold](Index v) { return m[v] != 0 && static_cast<double>(hu[v]) < threshold; },
    options.Threads);
  const RunComponents comps = LabelRuns(air, options.Connectivity);
  ReportProgress(progress, 0.7);
  std::vector<Index> segmentOf(static_cast<std::size_t>(comps.Components), -1);
  for (Index c = 0; c < comps.Components; ++c)
  {
    const double volume = static_cast<double>(comps.ComponentVoxels[c]) * voxelVolume;
    if (volume >= options.MinSegmentVolume)
    {
      segmentOf[c] = static_cast<Index>(out.Segments.size());
      ColonSegment s;
      s.Voxels = comps.ComponentVoxels[c];
      s.Volume = volume;
      out.Segments.push_back(s);
    }
    else
    {
      ++out.SmallComponents;
    }
  }
  if (out.Segments.empty())
  {
    std::ostringstream msg;
    msg << "no air in the colon label: " << comps.Components << " air components below "
        << options.AirThreshold << " HU within " << options.LabelMargin
        << " mm of the label, none of at least " << options.MinSegmentVolume / 1000.0 << " mL";
    throw Error(msg.str());
  }

  PlaceColonSegments(air, comps, segmentOf, grid, options.MaxArcJump, options.MinGap, out,
    sub(0.7, 1.0));
  ReportProgress(progress, 1.0);
  return out;
}

ColonSegments FindColonSegments(const float* hu, const std::uint8_t* colon, const ImagingGrid& grid,
  const ColonSegmentsOptions& options, const ProgressCallback& progress)
{
  return FindImpl(hu, colon, grid, options, progress);
}

ColonSegments FindColonSegments(const std::int16_t* hu, const std::uint8_t* colon,
  const ImagingGrid& grid, const ColonSegmentsOptions& options, const ProgressCallback& progress)
{
  return FindImpl(hu, colon, grid, options, progress);
}

ColonSegments FindColonSegments(const double* hu, const std::uint8_t* colon,
  const ImagingGrid& grid, const ColonSegmentsOptions& options, const ProgressCallback& progress)
{
  return FindImpl(hu, colon, grid, options, progress);
}

}
