// SPDX-License-Identifier: BSD-3-Clause
// Transparent huge pages for the imaging chain's voxel buffers (VTK-free, ITK-free, Eigen-free:
// the ITK translation units of IO/ include it too).
//
// Why: a 512 x 512 x 400 CT is 420 MB of floats, and every stage allocates buffers of that order
// (masks, distance maps, Dijkstra arrays, the smoothed field) that it then touches page by page.
// On a virtual machine each 4 KiB first-touch fault is expensive: with the kernel's default
// "madvise" policy, page faults were about a fifth of the CPU time of the CT -> mesh ->
// centerline chain on the 102-million-voxel phantom (perf). Backing such buffers with 2 MiB pages
// takes 512 times fewer faults. The contents and results are unchanged: this is a hint only.
//
// AdviseHugePages(data, bytes): asks for huge pages on the 2 MiB-aligned part of a buffer that
// has not been touched yet (freshly allocated; pages already touched keep their small pages). A
// no-op for buffers under 4 MiB, on systems without madvise(MADV_HUGEPAGE), or when the kernel
// refuses (THP "never").
// LargeVector<T>(n, value): a std::vector of n copies of value, allocated, advised, then filled.
#ifndef tubemapHugePages_h
#define tubemapHugePages_h

#include <cstddef>
#include <vector>

namespace tubemap
{
void AdviseHugePages(void* data, std::size_t bytes);

template <class T>
std::vector<T> LargeVector(std::size_t n, const T& value)
{
  std::vector<T> v;
  v.reserve(n); // allocated, not yet touched (operator new of a large block maps fresh pages)
  AdviseHugePages(v.data(), n * sizeof(T));
  v.assign(n, value);
  return v;
}
}

#endif
