// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapVoxelRuns.h"

#include <algorithm>
#include <sstream>

namespace tubemap
{
Index VoxelRuns::Voxels() const
{
  Index n = 0;
  for (size_t r = 0; r < this->Begin.size(); ++r)
  {
    n += this->End[r] - this->Begin[r];
  }
  return n;
}

Index VoxelRuns::Find(Index i, Index j, Index k) const
{
  if (i < 0 || j < 0 || k < 0 || i >= this->Dimensions[0] || j >= this->Dimensions[1] ||
    k >= this->Dimensions[2])
  {
    return -1;
  }
  const Index line = j + this->Dimensions[1] * k;
  const auto first = this->End.begin() + this->LineStart[static_cast<size_t>(line)];
  const auto last = this->End.begin() + this->LineStart[static_cast<size_t>(line + 1)];
  // First run whose End > i.
  const auto it = std::upper_bound(first, last, static_cast<std::int32_t>(i));
  if (it == last)
  {
    return -1;
  }
  const Index r = static_cast<Index>(it - this->End.begin());
  return this->Begin[static_cast<size_t>(r)] <= i ? r : -1;
}

namespace
{
struct UnionFind
{
  std::vector<std::uint32_t> Parent;
  explicit UnionFind(Index n)
    : Parent(static_cast<size_t>(n))
  {
    for (size_t i = 0; i < this->Parent.size(); ++i)
    {
      this->Parent[i] = static_cast<std::uint32_t>(i);
    }
  }
  std::uint32_t Root(std::uint32_t x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]]; // path halving
      x = this->Parent[x];
    }
    return x;
  }
  void Join(std::uint32_t a, std::uint32_t b)
  {
    a = this->Root(a);
    b = this->Root(b);
    if (a != b)
    {
      // The smaller index becomes the root: keeps the labelling deterministic.
      if (a < b)
      {
        this->Parent[b] = a;
      }
      else
      {
        this->Parent[a] = b;
      }
    }
  }
};

// Joins the overlapping runs of two scanlines; `widen` extends every run by that many voxels
// on both sides for the test (0 for face neighbours, 1 for i-diagonals).
void JoinLines(const VoxelRuns& runs, Index lineA, Index lineB, int widen, UnionFind& uf)
{
  Index a = runs.LineStart[static_cast<size_t>(lineA)];
  const Index aEnd = runs.LineStart[static_cast<size_t>(lineA + 1)];
  Index b = runs.LineStart[static_cast<size_t>(lineB)];
  const Index bEnd = runs.LineStart[static_cast<size_t>(lineB + 1)];
  while (a < aEnd && b < bEnd)
  {
    const std::int32_t ab = runs.Begin[static_cast<size_t>(a)];
    const std::int32_t ae = runs.End[static_cast<size_t>(a)];
    const std::int32_t bb = runs.Begin[static_cast<size_t>(b)];
    const std::int32_t be = runs.End[static_cast<size_t>(b)];
    if (ab < be + widen && bb < ae + widen)
    {
      uf.Join(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
    }
    // Advance the run that ends first (it cannot overlap anything further on the other line).
    if (ae < be)
    {
      ++a;
    }
    else
    {
      ++b;
    }
  }
}
}

RunComponents LabelRuns(const VoxelRuns& runs, int connectivity)
{
  if (connectivity != 6 && connectivity != 18 && connectivity != 26)
  {
    std::ostringstream msg;
    msg << "connectivity must be 6, 18 or 26 (got " << connectivity << ")";
    throw Error(msg.str());
  }
  if (runs.Count() >= static_cast<Index>(0xffffffffu))
  {
    throw Error("too many voxel runs to label (more than 2^32 - 1)");
  }
  RunComponents out;
  const Index n = runs.Count();
  UnionFind uf(n);
  const Index ny = runs.Dimensions[1], nz = runs.Dimensions[2];
  const int faceWiden = connectivity == 6 ? 0 : 1;     // (j-1, k) and (j, k-1)
  const bool diagonalLines = connectivity != 6;        // (j-1, k-1) and (j+1, k-1)
  const int diagonalWiden = connectivity == 26 ? 1 : 0;
  for (Index k = 0; k < nz; ++k)
  {
    for (Index j = 0; j < ny; ++j)
    {
      const Index line = j + ny * k;
      if (runs.LineStart[static_cast<size_t>(line)] == runs.LineStart[static_cast<size_t>(line + 1)])
      {
        continue;
      }
      // Runs within one scanline are disjoint and, with 6-connectivity, never touch; with 18
      // or 26, runs never touch either (they are maximal), so no join inside a line.
      if (j > 0)
      {
        JoinLines(runs, line, line - 1, faceWiden, uf);
      }
      if (k > 0)
      {
        JoinLines(runs, line, line - ny, faceWiden, uf);
        if (diagonalLines)
        {
          if (j > 0)
          {
            JoinLines(runs, line, line - ny - 1, diagonalWiden, uf);
          }
          if (j + 1 < ny)
          {
            JoinLines(runs, line, line - ny + 1, diagonalWiden, uf);
          }
        }
      }
    }
  }
  out.RunComponent.resize(static_cast<size_t>(n));
  std::vector<std::uint32_t> label(static_cast<size_t>(n), 0xffffffffu);
  for (Index r = 0; r < n; ++r)
  {
    const std::uint32_t root = uf.Root(static_cast<std::uint32_t>(r));
    if (label[root] == 0xffffffffu)
    {
      label[root] = static_cast<std::uint32_t>(out.Components++);
      out.ComponentVoxels.push_back(0);
    }
    const std::uint32_t c = label[root];
    out.RunComponent[static_cast<size_t>(r)] = c;
    out.ComponentVoxels[c] += runs.End[static_cast<size_t>(r)] - runs.Begin[static_cast<size_t>(r)];
  }
  return out;
}

void PaintRuns(const VoxelRuns& runs, const RunComponents* components,
  const std::vector<std::uint8_t>* selected, std::uint8_t* mask, std::uint8_t value, int threads)
{
  const Index nx = runs.Dimensions[0];
  ImagingParallelFor(
    runs.Lines(),
    [&](Index l0, Index l1) {
      for (Index line = l0; line < l1; ++line)
      {
        for (Index r = runs.LineStart[static_cast<size_t>(line)];
             r < runs.LineStart[static_cast<size_t>(line + 1)]; ++r)
        {
          if (components && selected &&
            !(*selected)[components->RunComponent[static_cast<size_t>(r)]])
          {
            continue;
          }
          std::uint8_t* row = mask + nx * line;
          std::fill(row + runs.Begin[static_cast<size_t>(r)], row + runs.End[static_cast<size_t>(r)],
            value);
        }
      }
    },
    threads);
}
}
