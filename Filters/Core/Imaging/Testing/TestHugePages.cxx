// SPDX-License-Identifier: BSD-3-Clause
// The huge-page hint changes no contents: LargeVector is n copies of its value at every size
// (below, at and above the 4 MiB where the hint starts), and AdviseHugePages accepts null,
// small, unaligned and already-written buffers without touching them.
#include "tubemapHugePages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>

using namespace tubemap;

TEST(HugePages, LargeVectorHoldsNCopiesAtEverySize)
{
  for (std::size_t n : { std::size_t(0), std::size_t(1), std::size_t(1000), std::size_t(4) << 20,
         (std::size_t(6) << 20) + 7 })
  {
    const std::vector<std::uint8_t> bytes = LargeVector(n, std::uint8_t(3));
    ASSERT_EQ(bytes.size(), n);
    EXPECT_EQ(std::count(bytes.begin(), bytes.end(), std::uint8_t(3)), static_cast<std::ptrdiff_t>(n));
    const std::vector<float> floats = LargeVector(n / 4, std::numeric_limits<float>::infinity());
    ASSERT_EQ(floats.size(), n / 4);
    EXPECT_TRUE(std::all_of(floats.begin(), floats.end(), [](float x) { return x == std::numeric_limits<float>::infinity(); }));
  }
}

TEST(HugePages, AdviceKeepsWrittenContents)
{
  AdviseHugePages(nullptr, 1 << 30); // null: nothing to advise
  std::vector<std::uint32_t> v(std::size_t(3) << 20);
  std::iota(v.begin(), v.end(), 0u);
  AdviseHugePages(v.data(), 16);                                           // small
  AdviseHugePages(reinterpret_cast<char*>(v.data()) + 1, v.size() * 4 - 1); // unaligned, written
  for (std::size_t i = 0; i < v.size(); i += 4099)
  {
    ASSERT_EQ(v[i], static_cast<std::uint32_t>(i));
  }
  EXPECT_EQ(v.back(), static_cast<std::uint32_t>(v.size() - 1));
}
