// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapLumenMask.h"

#include "tubemapHugePages.h"
#include "tubemapVoxelRuns.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

namespace tubemap
{
std::string LumenSegmentationReport::Summary() const
{
  std::ostringstream s;
  s << "air voxels " << this->AirVoxels << " in " << this->AirComponents << " components; outside air "
    << this->OutsideAirVoxels << " (" << this->OutsideAirComponents << " components); lungs "
    << this->LungVoxels << " (" << this->LungComponents << " components); tagged fluid "
    << this->FluidVoxels << "; candidates " << this->CandidateComponents << "; kept "
    << this->KeptComponentVoxels << (this->SeedUsed ? " (seed)" : " (largest)") << "; grown "
    << this->GrownVoxels << "; holes filled " << this->FilledVoxels << "; lumen "
    << this->LumenVoxels << " voxels, " << this->LumenVolume / 1000.0 << " mL";
  return s.str();
}

void DilateBits(std::uint8_t* mask, const std::array<Index, 3>& dims, int radius, int threads)
{
  if (radius <= 0)
  {
    return;
  }
  const Index n[3] = { dims[0], dims[1], dims[2] };
  const Index stride[3] = { 1, n[0], n[0] * n[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    const Index len = n[axis];
    const Index s = stride[axis];
    // Lines along `axis`: the other two axes enumerate them.
    const int a1 = axis == 0 ? 1 : 0;
    const int a2 = axis == 2 ? 1 : 2;
    const Index lines = n[a1] * n[a2];
    ImagingParallelFor(
      lines,
      [&](Index l0, Index l1) {
        std::vector<std::uint8_t> line(static_cast<size_t>(len));
        for (Index l = l0; l < l1; ++l)
        {
          const Index c1 = l % n[a1], c2 = l / n[a1];
          const Index base = c1 * stride[a1] + c2 * stride[a2];
          for (Index t = 0; t < len; ++t)
          {
            line[static_cast<size_t>(t)] = mask[base + t * s];
          }
          for (Index t = 0; t < len; ++t)
          {
            std::uint8_t v = 0;
            const Index lo = std::max<Index>(0, t - radius), hi = std::min<Index>(len - 1, t + radius);
            for (Index u = lo; u <= hi; ++u)
            {
              v |= line[static_cast<size_t>(u)];
            }
            mask[base + t * s] = v;
          }
        }
      },
      threads);
  }
}

void DilateByMargin(std::uint8_t* mask, const ImagingGrid& grid, double margin, int threads)
{
  const int radius = static_cast<int>(std::ceil(margin / grid.Spacing.maxCoeff() - 1e-9));
  if (radius > 0)
  {
    DilateBits(mask, grid.Dimensions, radius, threads);
  }
}

namespace
{
void CheckOptions(const LumenSegmentationOptions& o)
{
  if (!(o.RegionMargin >= 0.0 && o.RegionMargin <= 50.0))
  {
    throw Error("lumen segmentation: RegionMargin must be in [0, 50] mm");
  }
  auto finite = [](double v, const char* name) {
    if (!std::isfinite(v))
    {
      throw Error(std::string("lumen segmentation: ") + name + " is not finite");
    }
  };
  finite(o.AirThreshold, "AirThreshold");
  finite(o.LungMeanHU, "LungMeanHU");
  finite(o.FluidThreshold, "FluidThreshold");
  finite(o.GrowthThreshold, "GrowthThreshold");
  finite(o.SeedSearchRadius, "SeedSearchRadius");
  finite(o.MinLumenVolume, "MinLumenVolume");
  if (o.UseSeedPoint && !o.SeedPoint.allFinite())
  {
    throw Error("lumen segmentation: the seed point is not finite");
  }
  if (o.Connectivity != 6 && o.Connectivity != 18 && o.Connectivity != 26)
  {
    std::ostringstream msg;
    msg << "lumen segmentation: connectivity must be 6, 18 or 26 (got " << o.Connectivity << ")";
    throw Error(msg.str());
  }
  if (o.GrowthIterations < 0 || o.FluidBand < 0 || o.SeedSearchRadius < 0.0 || o.MinLumenVolume < 0.0)
  {
    throw Error("lumen segmentation: GrowthIterations, FluidBand, SeedSearchRadius and "
                "MinLumenVolume must not be negative");
  }
  if (o.GrowthIterations > 0 && o.GrowthThreshold < o.AirThreshold)
  {
    std::ostringstream msg;
    msg << "lumen segmentation: GrowthThreshold (" << o.GrowthThreshold
        << " HU) is below AirThreshold (" << o.AirThreshold << " HU)";
    throw Error(msg.str());
  }
  if (o.TaggedFluid && o.FluidThreshold <= o.AirThreshold)
  {
    std::ostringstream msg;
    msg << "lumen segmentation: FluidThreshold (" << o.FluidThreshold
        << " HU) must be above AirThreshold (" << o.AirThreshold << " HU)";
    throw Error(msg.str());
  }
}

struct Box
{
  Index Lo[3] = { std::numeric_limits<Index>::max(), std::numeric_limits<Index>::max(),
    std::numeric_limits<Index>::max() };
  Index Hi[3] = { -1, -1, -1 };
  bool Empty() const { return this->Hi[0] < this->Lo[0]; }
};

// Bounding box of the runs whose component is selected (all when components is null).
Box RunsBox(const VoxelRuns& runs, const RunComponents* comps, const std::vector<std::uint8_t>* sel)
{
  Box b;
  const Index ny = runs.Dimensions[1];
  for (Index line = 0; line < runs.Lines(); ++line)
  {
    for (Index r = runs.LineStart[static_cast<size_t>(line)];
         r < runs.LineStart[static_cast<size_t>(line + 1)]; ++r)
    {
      if (comps && sel && !(*sel)[comps->RunComponent[static_cast<size_t>(r)]])
      {
        continue;
      }
      const Index j = line % ny, k = line / ny;
      b.Lo[0] = std::min<Index>(b.Lo[0], runs.Begin[static_cast<size_t>(r)]);
      b.Hi[0] = std::max<Index>(b.Hi[0], runs.End[static_cast<size_t>(r)] - 1);
      b.Lo[1] = std::min(b.Lo[1], j);
      b.Hi[1] = std::max(b.Hi[1], j);
      b.Lo[2] = std::min(b.Lo[2], k);
      b.Hi[2] = std::max(b.Hi[2], k);
    }
  }
  return b;
}

template <class T>
BodyAir BodyAirImpl(const T* hu, const ImagingGrid& grid, const LumenSegmentationOptions& options,
  LumenSegmentationReport& report, const ProgressCallback& progress)
{
  grid.Validate();
  CheckOptions(options);
  if (!hu)
  {
    throw Error("lumen segmentation: the CT buffer is null");
  }
  const int threads = options.Threads > 0 ? options.Threads : ImagingThreadCount();
  const auto& dims = grid.Dimensions;
  const Index nx = dims[0], ny = dims[1], nz = dims[2];
  const Index nvox = grid.VoxelCount();
  ReportProgress(progress, 0.0);

  // --- Values: finite, and their range for the error messages. -------------------------------
  {
    std::atomic<Index> nonFinite{ 0 };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::mutex m;
    ImagingParallelFor(
      nz,
      [&](Index k0, Index k1) {
        Index bad = 0;
        double l = std::numeric_limits<double>::infinity(), h = -l;
        for (Index v = k0 * nx * ny; v < k1 * nx * ny; ++v)
        {
          const double x = static_cast<double>(hu[v]);
          if (!std::isfinite(x))
          {
            ++bad;
            continue;
          }
          l = std::min(l, x);
          h = std::max(h, x);
        }
        nonFinite += bad;
        std::lock_guard<std::mutex> lock(m);
        lo = std::min(lo, l);
        hi = std::max(hi, h);
      },
      threads);
    if (nonFinite > 0)
    {
      std::ostringstream msg;
      msg << "CT volume has " << nonFinite.load() << " non-finite voxels (NaN or Inf)";
      throw Error(msg.str());
    }
    if (!(lo < options.AirThreshold))
    {
      std::ostringstream msg;
      msg << "no lumen air: no voxel below " << options.AirThreshold << " HU (values from " << lo
          << " to " << hi << " HU; is the volume a CT in Hounsfield units?)";
      throw Error(msg.str());
    }
  }
  ReportProgress(progress, 0.05);

  // --- 1-2. Air and its components. -----------------------------------------------------------
  BodyAir out;
  std::vector<std::uint8_t>& region = out.Region;
  if (options.Region)
  {
    region.assign(options.Region, options.Region + nvox);
    DilateByMargin(region.data(), grid, options.RegionMargin, threads);
  }
  const std::uint8_t* roi = options.Region ? region.data() : nullptr;
  const float airThreshold = static_cast<float>(options.AirThreshold);
  out.Air = ExtractRuns(dims,
    [&](Index v) { return static_cast<float>(hu[v]) < airThreshold && (!roi || roi[v] != 0); },
    threads);
  const VoxelRuns& air = out.Air;
  ReportProgress(progress, 0.2);
  out.Components = LabelRuns(air, options.Connectivity);
  const RunComponents& airComps = out.Components;
  report.AirComponents = airComps.Components;
  for (Index c : airComps.ComponentVoxels)
  {
    report.AirVoxels += c;
  }
  ReportProgress(progress, 0.3);

  // --- 3-4. Outside air and lungs. ------------------------------------------------------------
  bool headAtZero = false;
  const int headAxis = grid.HeadFeetAxis(&headAtZero);
  report.HeadFeetAxis = headAxis;
  report.HeadAtIndexZero = headAtZero;
  const Index C = airComps.Components;
  std::vector<std::uint8_t> lateral(static_cast<size_t>(C), 0), head(static_cast<size_t>(C), 0);
  std::vector<double> sumHU(static_cast<size_t>(C), 0.0);
  {
    std::vector<double> runSum(static_cast<size_t>(air.Count()), 0.0);
    ImagingParallelFor(
      air.Lines(),
      [&](Index l0, Index l1) {
        for (Index line = l0; line < l1; ++line)
        {
          for (Index r = air.LineStart[static_cast<size_t>(line)];
               r < air.LineStart[static_cast<size_t>(line + 1)]; ++r)
          {
            double s = 0.0;
            for (Index i = air.Begin[static_cast<size_t>(r)]; i < air.End[static_cast<size_t>(r)]; ++i)
            {
              s += static_cast<double>(hu[nx * line + i]);
            }
            runSum[static_cast<size_t>(r)] = s;
          }
        }
      },
      threads);
    const Index n[3] = { nx, ny, nz };
    for (Index line = 0; line < air.Lines(); ++line)
    {
      const Index j = line % ny, k = line / ny;
      for (Index r = air.LineStart[static_cast<size_t>(line)];
           r < air.LineStart[static_cast<size_t>(line + 1)]; ++r)
      {
        const std::uint32_t c = airComps.RunComponent[static_cast<size_t>(r)];
        sumHU[c] += runSum[static_cast<size_t>(r)];
        const Index lo[3] = { air.Begin[static_cast<size_t>(r)], j, k };
        const Index hi[3] = { air.End[static_cast<size_t>(r)] - 1, j, k };
        for (int a = 0; a < 3; ++a)
        {
          const bool atLow = lo[a] == 0, atHigh = hi[a] == n[a] - 1;
          if (a == headAxis)
          {
            if (headAtZero ? atLow : atHigh)
            {
              head[c] = 1;
            }
          }
          else if (atLow || atHigh)
          {
            lateral[c] = 1;
          }
        }
      }
    }
  }
  std::vector<std::uint8_t>& candidate = out.Inside;
  candidate.assign(static_cast<size_t>(C), 1);
  out.Outside = lateral;
  for (Index c = 0; c < C; ++c)
  {
    const Index voxels = airComps.ComponentVoxels[static_cast<size_t>(c)];
    if (options.RemoveOutsideAir && lateral[static_cast<size_t>(c)])
    {
      candidate[static_cast<size_t>(c)] = 0;
      report.OutsideAirVoxels += voxels;
      ++report.OutsideAirComponents;
    }
    else if (options.RemoveLungs && head[static_cast<size_t>(c)] &&
      sumHU[static_cast<size_t>(c)] / static_cast<double>(voxels) > options.LungMeanHU)
    {
      candidate[static_cast<size_t>(c)] = 0;
      report.LungVoxels += voxels;
      ++report.LungComponents;
    }
  }
  if (report.OutsideAirVoxels + report.LungVoxels == report.AirVoxels)
  {
    std::ostringstream msg;
    msg << "no air inside the body: of the " << report.AirVoxels << " voxels below "
        << options.AirThreshold << " HU, " << report.OutsideAirVoxels
        << " are outside air (connected to the sides of the volume) and " << report.LungVoxels
        << " lung; no lumen is left";
    throw Error(msg.str());
  }
  return out;
}

template <class T>
std::vector<std::uint8_t> SegmentImpl(const T* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options, LumenSegmentationReport* reportOut,
  const ProgressCallback& progress)
{
  LumenSegmentationReport report;
  BodyAir body = BodyAirImpl(hu, grid, options, report, progress);
  const int threads = options.Threads > 0 ? options.Threads : ImagingThreadCount();
  const auto& dims = grid.Dimensions;
  const Index nx = dims[0], ny = dims[1], nz = dims[2];
  const Index nvox = grid.VoxelCount();
  const std::uint8_t* roi = options.Region ? body.Region.data() : nullptr;
  std::vector<std::uint8_t> mask = LargeVector(static_cast<size_t>(nvox), std::uint8_t(0));
  PaintRuns(body.Air, &body.Components, &body.Inside, mask.data(), 1, threads);
  body.Air = VoxelRuns();
  body.Components = RunComponents();
  ReportProgress(progress, 0.4);

  // --- 5. Tagged fluid. -------------------------------------------------------------------------
  if (options.TaggedFluid)
  {
    const float fluidThreshold = static_cast<float>(options.FluidThreshold);
    VoxelRuns fluid = ExtractRuns(dims,
      [&](Index v) { return static_cast<float>(hu[v]) > fluidThreshold && (!roi || roi[v] != 0); },
      threads);
    RunComponents fluidComps = LabelRuns(fluid, options.Connectivity);
    std::vector<std::uint8_t> work(mask);
    DilateBits(work.data(), dims, options.FluidBand, threads);
    std::vector<std::uint8_t> accepted(static_cast<size_t>(fluidComps.Components), 0);
    for (Index line = 0; line < fluid.Lines(); ++line)
    {
      for (Index r = fluid.LineStart[static_cast<size_t>(line)];
           r < fluid.LineStart[static_cast<size_t>(line + 1)]; ++r)
      {
        const std::uint32_t c = fluidComps.RunComponent[static_cast<size_t>(r)];
        if (accepted[c])
        {
          continue;
        }
        for (Index i = fluid.Begin[static_cast<size_t>(r)]; i < fluid.End[static_cast<size_t>(r)]; ++i)
        {
          if (work[static_cast<size_t>(nx * line + i)] & 1)
          {
            accepted[c] = 1;
            break;
          }
        }
      }
    }
    // Bit 0: air, bit 1: accepted fluid; dilated, both bits = the air / fluid interface band.
    std::copy(mask.begin(), mask.end(), work.begin());
    PaintRuns(fluid, &fluidComps, &accepted, work.data(), 2, threads);
    DilateBits(work.data(), dims, options.FluidBand, threads);
    std::vector<std::uint8_t> isFluid(static_cast<size_t>(nvox), 0);
    PaintRuns(fluid, &fluidComps, &accepted, isFluid.data(), 1, threads);
    std::atomic<Index> added{ 0 };
    ImagingParallelFor(
      nvox,
      [&](Index v0, Index v1) {
        Index a = 0;
        for (Index v = v0; v < v1; ++v)
        {
          if (!mask[static_cast<size_t>(v)] &&
            (isFluid[static_cast<size_t>(v)] || (work[static_cast<size_t>(v)] & 3) == 3))
          {
            mask[static_cast<size_t>(v)] = 1;
            ++a;
          }
        }
        added += a;
      },
      threads);
    report.FluidVoxels = added;
  }
  ReportProgress(progress, 0.5);

  // --- 6. Keep one component. -----------------------------------------------------------------
  {
    const std::uint8_t* m = mask.data();
    VoxelRuns lumen = ExtractRuns(dims, [m](Index v) { return m[v] != 0; }, threads);
    RunComponents comps = LabelRuns(lumen, options.Connectivity);
    report.CandidateComponents = comps.Components;
    Index keep = -1;
    if (options.UseSeedPoint)
    {
      const Vec3 ci = grid.ContinuousIndex(options.SeedPoint);
      const Index si = static_cast<Index>(std::llround(ci[0]));
      const Index sj = static_cast<Index>(std::llround(ci[1]));
      const Index sk = static_cast<Index>(std::llround(ci[2]));
      const Index r = lumen.Find(si, sj, sk);
      if (r >= 0)
      {
        keep = comps.RunComponent[static_cast<size_t>(r)];
      }
      else
      {
        // The nearest lumen voxel within the search radius.
        double best = options.SeedSearchRadius * options.SeedSearchRadius;
        Index ext[3];
        for (int a = 0; a < 3; ++a)
        {
          ext[a] = static_cast<Index>(std::ceil(options.SeedSearchRadius / grid.Spacing[a])) + 1;
        }
        const Index c0[3] = { si, sj, sk };
        for (Index k = std::max<Index>(0, c0[2] - ext[2]); k <= std::min(nz - 1, c0[2] + ext[2]); ++k)
        {
          for (Index j = std::max<Index>(0, c0[1] - ext[1]); j <= std::min(ny - 1, c0[1] + ext[1]);
               ++j)
          {
            for (Index i = std::max<Index>(0, c0[0] - ext[0]);
                 i <= std::min(nx - 1, c0[0] + ext[0]); ++i)
            {
              if (!m[grid.Linear(i, j, k)])
              {
                continue;
              }
              const double d2 = (grid.Point(i, j, k) - options.SeedPoint).squaredNorm();
              if (d2 <= best)
              {
                best = d2;
                keep = comps.RunComponent[static_cast<size_t>(lumen.Find(i, j, k))];
              }
            }
          }
        }
      }
      if (keep < 0)
      {
        std::ostringstream msg;
        msg << "seed point (" << options.SeedPoint[0] << ", " << options.SeedPoint[1] << ", "
            << options.SeedPoint[2] << ") mm is not in lumen air nor within "
            << options.SeedSearchRadius
            << " mm of it (after removing the outside air and the lungs)";
        throw Error(msg.str());
      }
      report.SeedUsed = true;
    }
    else
    {
      keep = static_cast<Index>(
        std::max_element(comps.ComponentVoxels.begin(), comps.ComponentVoxels.end()) -
        comps.ComponentVoxels.begin());
      const double volume = static_cast<double>(comps.ComponentVoxels[static_cast<size_t>(keep)]) *
        grid.Spacing.prod() * std::abs(grid.Direction.determinant());
      if (volume < options.MinLumenVolume)
      {
        std::ostringstream msg;
        msg << "no lumen air: the largest air component inside the body is " << volume / 1000.0
            << " mL (" << comps.ComponentVoxels[static_cast<size_t>(keep)]
            << " voxels), less than MinLumenVolume (" << options.MinLumenVolume / 1000.0
            << " mL); give a seed point to keep it anyway";
        throw Error(msg.str());
      }
    }
    report.KeptComponentVoxels = comps.ComponentVoxels[static_cast<size_t>(keep)];
    for (Index c = 0; c < comps.Components; ++c)
    {
      if (c != keep)
      {
        report.RunnerUpComponentVoxels =
          std::max(report.RunnerUpComponentVoxels, comps.ComponentVoxels[static_cast<size_t>(c)]);
      }
    }
    std::vector<std::uint8_t> selected(static_cast<size_t>(comps.Components), 0);
    selected[static_cast<size_t>(keep)] = 1;
    std::fill(mask.begin(), mask.end(), 0);
    PaintRuns(lumen, &comps, &selected, mask.data(), 1, threads);
  }
  ReportProgress(progress, 0.65);

  // --- 7. Partial-volume growth. --------------------------------------------------------------
  const std::uint8_t* cm = mask.data();
  Box box = RunsBox(ExtractRuns(dims, [cm](Index v) { return cm[v] != 0; }, threads), nullptr, nullptr);
  const float growThreshold = static_cast<float>(options.GrowthThreshold);
  for (int pass = 0; pass < options.GrowthIterations; ++pass)
  {
    for (int a = 0; a < 3; ++a)
    {
      box.Lo[a] = std::max<Index>(0, box.Lo[a] - 1);
      box.Hi[a] = std::min<Index>(dims[static_cast<size_t>(a)] - 1, box.Hi[a] + 1);
    }
    std::vector<std::vector<Index>> found(static_cast<size_t>(threads));
    std::atomic<int> slot{ 0 };
    ImagingParallelFor(
      box.Hi[2] - box.Lo[2] + 1,
      [&](Index t0, Index t1) {
        std::vector<Index>& out = found[static_cast<size_t>(slot++)];
        for (Index k = box.Lo[2] + t0; k < box.Lo[2] + t1; ++k)
        {
          for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
          {
            for (Index i = box.Lo[0]; i <= box.Hi[0]; ++i)
            {
              const Index v = grid.Linear(i, j, k);
              if (cm[v] || !(static_cast<float>(hu[v]) < growThreshold))
              {
                continue;
              }
              if ((i > 0 && cm[v - 1]) || (i + 1 < nx && cm[v + 1]) || (j > 0 && cm[v - nx]) ||
                (j + 1 < ny && cm[v + nx]) || (k > 0 && cm[v - nx * ny]) ||
                (k + 1 < nz && cm[v + nx * ny]))
              {
                out.push_back(v);
              }
            }
          }
        }
      },
      threads);
    Index grown = 0;
    for (const auto& list : found)
    {
      for (Index v : list)
      {
        mask[static_cast<size_t>(v)] = 1;
      }
      grown += static_cast<Index>(list.size());
    }
    report.GrownVoxels += grown;
    if (grown == 0)
    {
      break;
    }
    ReportProgress(progress, 0.65 + 0.2 * (pass + 1) / options.GrowthIterations);
  }
  ReportProgress(progress, 0.85);

  // --- 8. Fill enclosed background pockets. ----------------------------------------------------
  if (options.FillHoles)
  {
    for (int a = 0; a < 3; ++a)
    {
      box.Lo[a] = std::max<Index>(0, box.Lo[a] - 1);
      box.Hi[a] = std::min<Index>(dims[static_cast<size_t>(a)] - 1, box.Hi[a] + 1);
    }
    const std::array<Index, 3> sub{ { box.Hi[0] - box.Lo[0] + 1, box.Hi[1] - box.Lo[1] + 1,
      box.Hi[2] - box.Lo[2] + 1 } };
    VoxelRuns bg = ExtractRunsInBox(dims, { { box.Lo[0], box.Lo[1], box.Lo[2] } }, sub,
      [cm](Index v) { return cm[v] == 0; }, threads);
    RunComponents bgComps = LabelRuns(bg, 6);
    std::vector<std::uint8_t> hole(static_cast<size_t>(bgComps.Components), 1);
    for (Index line = 0; line < bg.Lines(); ++line)
    {
      const Index j = line % sub[1], k = line / sub[1];
      const bool borderLine = j == 0 || k == 0 || j == sub[1] - 1 || k == sub[2] - 1;
      for (Index r = bg.LineStart[static_cast<size_t>(line)];
           r < bg.LineStart[static_cast<size_t>(line + 1)]; ++r)
      {
        if (borderLine || bg.Begin[static_cast<size_t>(r)] == 0 ||
          bg.End[static_cast<size_t>(r)] == sub[0])
        {
          hole[bgComps.RunComponent[static_cast<size_t>(r)]] = 0;
        }
      }
    }
    for (Index line = 0; line < bg.Lines(); ++line)
    {
      const Index j = line % sub[1], k = line / sub[1];
      for (Index r = bg.LineStart[static_cast<size_t>(line)];
           r < bg.LineStart[static_cast<size_t>(line + 1)]; ++r)
      {
        if (!hole[bgComps.RunComponent[static_cast<size_t>(r)]])
        {
          continue;
        }
        for (Index i = bg.Begin[static_cast<size_t>(r)]; i < bg.End[static_cast<size_t>(r)]; ++i)
        {
          mask[static_cast<size_t>(grid.Linear(i + box.Lo[0], j + box.Lo[1], k + box.Lo[2]))] = 1;
          ++report.FilledVoxels;
        }
      }
    }
  }

  Index lumenVoxels = 0;
  for (std::uint8_t v : mask)
  {
    lumenVoxels += v;
  }
  report.LumenVoxels = lumenVoxels;
  report.LumenVolume = static_cast<double>(lumenVoxels) * grid.Spacing.prod() *
    std::abs(grid.Direction.determinant());
  if (reportOut)
  {
    *reportOut = report;
  }
  ReportProgress(progress, 1.0);
  return mask;
}
}

template <class T>
BodyAir FindBodyAir(const T* hu, const ImagingGrid& grid, const LumenSegmentationOptions& options,
  LumenSegmentationReport& report, const ProgressCallback& progress)
{
  return BodyAirImpl(hu, grid, options, report, progress);
}
template BodyAir FindBodyAir(const float*, const ImagingGrid&, const LumenSegmentationOptions&,
  LumenSegmentationReport&, const ProgressCallback&);
template BodyAir FindBodyAir(const std::int16_t*, const ImagingGrid&,
  const LumenSegmentationOptions&, LumenSegmentationReport&, const ProgressCallback&);
template BodyAir FindBodyAir(const double*, const ImagingGrid&, const LumenSegmentationOptions&,
  LumenSegmentationReport&, const ProgressCallback&);

std::vector<std::uint8_t> SegmentLumen(const float* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options, LumenSegmentationReport* report,
  const ProgressCallback& progress)
{
  return SegmentImpl(hu, grid, options, report, progress);
}

std::vector<std::uint8_t> SegmentLumen(const std::int16_t* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options, LumenSegmentationReport* report,
  const ProgressCallback& progress)
{
  return SegmentImpl(hu, grid, options, report, progress);
}

std::vector<std::uint8_t> SegmentLumen(const double* hu, const ImagingGrid& grid,
  const LumenSegmentationOptions& options, LumenSegmentationReport* report,
  const ProgressCallback& progress)
{
  return SegmentImpl(hu, grid, options, report, progress);
}
}
