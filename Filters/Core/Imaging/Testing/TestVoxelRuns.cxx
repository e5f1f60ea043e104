// SPDX-License-Identifier: BSD-3-Clause
// Run-length sets and their components against a brute-force flood fill.
#include "tubemapVoxelRuns.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

using namespace tubemap;

namespace
{
std::vector<std::uint8_t> RandomMask(const std::array<Index, 3>& d, double density, unsigned seed)
{
  std::mt19937 rng(seed);
  std::bernoulli_distribution on(density);
  std::vector<std::uint8_t> m(static_cast<size_t>(d[0] * d[1] * d[2]));
  for (auto& v : m)
  {
    v = on(rng) ? 1 : 0;
  }
  return m;
}

// Component id per voxel (-1 background) by flood fill with the given connectivity.
std::vector<int> FloodLabels(const std::vector<std::uint8_t>& m, const std::array<Index, 3>& d,
  int connectivity, int* count)
{
  std::vector<int> label(m.size(), -1);
  int next = 0;
  std::vector<Index> stack;
  for (Index s = 0; s < static_cast<Index>(m.size()); ++s)
  {
    if (!m[static_cast<size_t>(s)] || label[static_cast<size_t>(s)] >= 0)
    {
      continue;
    }
    label[static_cast<size_t>(s)] = next;
    stack.push_back(s);
    while (!stack.empty())
    {
      const Index v = stack.back();
      stack.pop_back();
      const Index i = v % d[0], j = (v / d[0]) % d[1], k = v / (d[0] * d[1]);
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di)
          {
            const int nonzero = (di != 0) + (dj != 0) + (dk != 0);
            if (nonzero == 0 || (connectivity == 6 && nonzero > 1) ||
              (connectivity == 18 && nonzero > 2))
            {
              continue;
            }
            const Index a = i + di, b = j + dj, c = k + dk;
            if (a < 0 || b < 0 || c < 0 || a >= d[0] || b >= d[1] || c >= d[2])
            {
              continue;
            }
            const Index u = a + d[0] * (b + d[1] * c);
            if (m[static_cast<size_t>(u)] && label[static_cast<size_t>(u)] < 0)
            {
              label[static_cast<size_t>(u)] = next;
              stack.push_back(u);
            }
          }
    }
    ++next;
  }
  *count = next;
  return label;
}
}

TEST(VoxelRuns, RoundTripAndFind)
{
  const std::array<Index, 3> d{ { 23, 17, 11 } };
  const auto m = RandomMask(d, 0.45, 3);
  const VoxelRuns runs = ExtractRuns(d, [&](Index v) { return m[static_cast<size_t>(v)] != 0; }, 3);
  std::vector<std::uint8_t> back(m.size(), 0);
  PaintRuns(runs, nullptr, nullptr, back.data(), 1, 2);
  EXPECT_EQ(back, m);
  Index count = 0;
  for (auto v : m)
  {
    count += v;
  }
  EXPECT_EQ(runs.Voxels(), count);
  for (Index k = 0; k < d[2]; ++k)
    for (Index j = 0; j < d[1]; ++j)
      for (Index i = 0; i < d[0]; ++i)
      {
        const Index r = runs.Find(i, j, k);
        const bool on = m[static_cast<size_t>(i + d[0] * (j + d[1] * k))] != 0;
        ASSERT_EQ(r >= 0, on) << i << " " << j << " " << k;
        if (on)
        {
          EXPECT_LE(runs.Begin[static_cast<size_t>(r)], i);
          EXPECT_GT(runs.End[static_cast<size_t>(r)], i);
        }
      }
  EXPECT_EQ(runs.Find(-1, 0, 0), -1);
  EXPECT_EQ(runs.Find(0, 0, d[2]), -1);
}

TEST(VoxelRuns, ComponentsMatchFloodFill)
{
  const std::array<Index, 3> d{ { 19, 16, 13 } };
  for (int connectivity : { 6, 18, 26 })
  {
    for (double density : { 0.2, 0.3, 0.45 })
    {
      const auto m = RandomMask(d, density, static_cast<unsigned>(connectivity * 100 + density * 10));
      int expected = 0;
      const std::vector<int> flood = FloodLabels(m, d, connectivity, &expected);
      const VoxelRuns runs = ExtractRuns(d, [&](Index v) { return m[static_cast<size_t>(v)] != 0; });
      const RunComponents comps = LabelRuns(runs, connectivity);
      ASSERT_EQ(comps.Components, expected) << "connectivity " << connectivity << " density " << density;
      // The two labellings are the same partition: a bijection between labels.
      std::map<int, std::uint32_t> floodToRun;
      std::map<std::uint32_t, int> runToFlood;
      std::vector<Index> sizes(static_cast<size_t>(expected), 0);
      for (Index line = 0; line < runs.Lines(); ++line)
      {
        for (Index r = runs.LineStart[static_cast<size_t>(line)];
             r < runs.LineStart[static_cast<size_t>(line + 1)]; ++r)
        {
          for (Index i = runs.Begin[static_cast<size_t>(r)]; i < runs.End[static_cast<size_t>(r)]; ++i)
          {
            const int f = flood[static_cast<size_t>(d[0] * line + i)];
            const std::uint32_t c = comps.RunComponent[static_cast<size_t>(r)];
            auto a = floodToRun.emplace(f, c);
            auto b = runToFlood.emplace(c, f);
            ASSERT_EQ(a.first->second, c);
            ASSERT_EQ(b.first->second, f);
            ++sizes[static_cast<size_t>(f)];
          }
        }
      }
      for (const auto& fc : floodToRun)
      {
        EXPECT_EQ(comps.ComponentVoxels[fc.second], sizes[static_cast<size_t>(fc.first)]);
      }
    }
  }
}

TEST(VoxelRuns, RefusesUnknownConnectivity)
{
  const std::array<Index, 3> d{ { 4, 4, 4 } };
  const VoxelRuns runs = ExtractRuns(d, [](Index v) { return v % 3 == 0; });
  try
  {
    LabelRuns(runs, 8);
    FAIL() << "connectivity 8 accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("6, 18 or 26"), std::string::npos) << e.what();
  }
}

TEST(VoxelRuns, ThreadCountFollowsEnvironment)
{
  setenv("VTK_SMP_MAX_THREADS", "3", 1);
  EXPECT_EQ(ImagingThreadCount(), 3);
  unsetenv("VTK_SMP_MAX_THREADS");
  EXPECT_GE(ImagingThreadCount(), 1);
  // Exceptions in a worker reach the caller.
  EXPECT_THROW(ImagingParallelFor(
                 100, [](Index b, Index) { if (b > 0) throw Error("worker failed"); }, 4),
    Error);
}
