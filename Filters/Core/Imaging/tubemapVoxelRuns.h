// SPDX-License-Identifier: BSD-3-Clause
// Run-length voxel sets and their connected components (VTK-free, ITK-free).
//
// A set of voxels is stored as runs along the fastest (i) axis: for every scanline (j, k) the
// sorted, disjoint half-open intervals [Begin, End) of its voxels. Memory is proportional to the
// number of runs, not of voxels (a 512 x 512 x 400 CT with its outside air and a colon has a few
// million runs), which keeps the labelling of a 10^8-voxel volume at a few tens of MB and makes
// it cache friendly: components are a union-find over runs, where two runs of neighbouring
// scanlines are joined when they overlap (6-connectivity), or overlap after widening by one voxel
// (the i-diagonals of 18- and 26-connectivity). Runs are extracted in parallel over slices.
// Why not ITK's ConnectedComponentImageFilter: it writes a label image with one integer per
// voxel (400 MB at 32 bits for 10^8 voxels, against the few tens of MB of runs above), and ITK
// 5.2 cannot be compiled beside the core's Eigen, so it would also need a copy across a bridge.
#ifndef tubemapVoxelRuns_h
#define tubemapVoxelRuns_h

#include "tubemapImagingGrid.h"

#include <array>
#include <cstdint>
#include <thread>
#include <vector>

namespace tubemap
{
struct VoxelRuns
{
  std::array<Index, 3> Dimensions{ { 0, 0, 0 } };
  // Runs of scanline (j, k) are [LineStart[j + ny k], LineStart[j + ny k + 1]).
  std::vector<Index> LineStart;
  std::vector<std::int32_t> Begin; // first i of the run
  std::vector<std::int32_t> End;   // one past its last i

  Index Count() const { return static_cast<Index>(this->Begin.size()); }
  Index Lines() const { return this->Dimensions[1] * this->Dimensions[2]; }
  Index Voxels() const;
  // The run holding voxel (i, j, k), or -1.
  Index Find(Index i, Index j, Index k) const;
};

// Runs of the voxels v (linear index, i fastest) of a dims grid for which inside(v) is true.
// `inside` is called concurrently from several threads.
template <class Inside>
VoxelRuns ExtractRuns(const std::array<Index, 3>& dims, const Inside& inside, int threads = 0);

// The same over the box [lo, lo + boxDims) of a grid of `dims`: the runs are indexed in the box
// (voxel (0, 0, 0) of the runs is voxel lo of the grid), inside() gets grid linear indices.
template <class Inside>
VoxelRuns ExtractRunsInBox(const std::array<Index, 3>& dims, const std::array<Index, 3>& lo,
  const std::array<Index, 3>& boxDims, const Inside& inside, int threads = 0);

// Connected components of the runs. connectivity: 6 (faces), 18 (faces and edges) or 26 (faces,
// edges and corners); anything else throws tubemap::Error.
struct RunComponents
{
  Index Components = 0;
  std::vector<std::uint32_t> RunComponent; // per run, in [0, Components)
  std::vector<Index> ComponentVoxels;      // per component
};
RunComponents LabelRuns(const VoxelRuns& runs, int connectivity);

// Writes `value` into mask[v] for every voxel of the runs whose component is selected
// (selected[component] != 0; every run when `components` is null).
void PaintRuns(const VoxelRuns& runs, const RunComponents* components,
  const std::vector<std::uint8_t>* selected, std::uint8_t* mask, std::uint8_t value,
  int threads = 0);

// ---------------------------------------------------------------------------------------------
template <class Inside>
VoxelRuns ExtractRuns(const std::array<Index, 3>& dims, const Inside& inside, int threads)
{
  return ExtractRunsInBox(dims, { { 0, 0, 0 } }, dims, inside, threads);
}

template <class Inside>
VoxelRuns ExtractRunsInBox(const std::array<Index, 3>& dims, const std::array<Index, 3>& lo,
  const std::array<Index, 3>& boxDims, const Inside& inside, int threads)
{
  VoxelRuns runs;
  runs.Dimensions = boxDims;
  const Index nx = boxDims[0], ny = boxDims[1], nz = boxDims[2];
  const Index lines = ny * nz;
  runs.LineStart.assign(static_cast<size_t>(lines + 1), 0);
  if (threads <= 0)
  {
    threads = ImagingThreadCount();
  }
  threads = static_cast<int>(std::max<Index>(1, std::min<Index>(threads, nz)));
  struct Part
  {
    std::vector<std::int32_t> B, E;
  };
  std::vector<Part> parts(static_cast<size_t>(threads));
  std::vector<Index>& lineStart = runs.LineStart;
  ImagingParallelFor(
    threads,
    [&](Index t0, Index t1) {
      for (Index t = t0; t < t1; ++t)
      {
        Part& part = parts[static_cast<size_t>(t)];
        const Index k0 = nz * t / threads, k1 = nz * (t + 1) / threads;
        for (Index k = k0; k < k1; ++k)
        {
          for (Index j = 0; j < ny; ++j)
          {
            const Index line = j + ny * k;
            const Index base = lo[0] + dims[0] * ((j + lo[1]) + dims[1] * (k + lo[2]));
            Index count = 0;
            Index i = 0;
            while (i < nx)
            {
              while (i < nx && !inside(base + i))
              {
                ++i;
              }
              if (i >= nx)
              {
                break;
              }
              const Index b = i;
              while (i < nx && inside(base + i))
              {
                ++i;
              }
              part.B.push_back(static_cast<std::int32_t>(b));
              part.E.push_back(static_cast<std::int32_t>(i));
              ++count;
            }
            lineStart[static_cast<size_t>(line + 1)] = count; // counts for now
          }
        }
      }
    },
    threads);
  for (Index l = 0; l < lines; ++l)
  {
    lineStart[static_cast<size_t>(l + 1)] += lineStart[static_cast<size_t>(l)];
  }
  runs.Begin.reserve(static_cast<size_t>(lineStart.back()));
  runs.End.reserve(static_cast<size_t>(lineStart.back()));
  for (Part& part : parts)
  {
    runs.Begin.insert(runs.Begin.end(), part.B.begin(), part.B.end());
    runs.End.insert(runs.End.end(), part.E.begin(), part.E.end());
    part = Part();
  }
  return runs;
}
}

#endif
