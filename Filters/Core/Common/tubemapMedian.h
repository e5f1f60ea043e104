// SPDX-License-Identifier: BSD-3-Clause
// The median the core's robust figures use (typical radius, segment and neighbour distances):
// the upper middle element for an even count (no averaging), 0 for none.
#ifndef tubemapMedian_h
#define tubemapMedian_h

#include <algorithm>
#include <vector>

namespace tubemap
{
inline double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return 0.0;
  }
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(m), v.end());
  return v[m];
}
}

#endif
