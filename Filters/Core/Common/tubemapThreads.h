// SPDX-License-Identifier: BSD-3-Clause
// The core's own worker threads (it has no VTK, so no vtkSMPTools): how many, and one run of a
// work loop on them. The work pulls its items itself (an atomic counter), so threads that finish
// early take more; it must not throw (an exception in a worker ends the process).
#ifndef tubemapThreads_h
#define tubemapThreads_h

#include <algorithm>
#include <thread>
#include <vector>

namespace tubemap
{
// `requested` when > 0, else the hardware's threads; within [1, 256].
inline int WorkerThreadCount(int requested)
{
  const int threads =
    requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, std::min(threads, 256));
}

// work() on `threads` threads, the calling one included; returns when all have returned.
template <class Work>
void RunOnThreads(int threads, const Work& work)
{
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(work);
  }
  work();
  for (std::thread& t : pool)
  {
    t.join();
  }
}
}

#endif
