// SPDX-License-Identifier: BSD-3-Clause
// A minimal fork-join loop for the conformal part: splits [0, n) into one contiguous chunk per
// thread (std::thread). Used for the per-triangle loops of the Ricci flow (angles, energies,
// Delaunay tests), which are independent and memory-bound; below MinimumWork items, or with one
// thread, it runs inline (thread start-up would cost more than it saves).
#ifndef tubemapConformalThreads_h
#define tubemapConformalThreads_h

#include "tubemapTypes.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace tubemap
{
namespace conformal_threads
{
constexpr Index MinimumWork = 20000;
constexpr int MaxChunks = 64; // callers may keep per-chunk results in arrays of this size

// threads <= 0: std::thread::hardware_concurrency(). f(begin, end, chunk) is called once per
// chunk, chunk in [0, min(threads, MaxChunks)); returns the number of chunks used.
template <class F>
int ParallelChunks(Index n, int threads, F&& f)
{
  int t = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  t = std::min(t, MaxChunks);
  if (n < MinimumWork || t <= 1)
  {
    f(Index(0), n, 0);
    return 1;
  }
  t = static_cast<int>(std::min<Index>(t, n / (MinimumWork / 2) + 1));
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (int c = 1; c < t; ++c)
  {
    pool.emplace_back([&f, n, t, c] { f(n * c / t, n * (c + 1) / t, c); });
  }
  f(Index(0), n / t, 0);
  for (std::thread& th : pool)
  {
    th.join();
  }
  return t;
}
}
}

#endif
