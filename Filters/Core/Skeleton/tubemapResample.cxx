// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapResample.h"

#include "tubemapError.h"

#include <cmath>
#include <sstream>

namespace tubemap
{
Skeleton3 Resample(const Skeleton3& input, double spacing)
{
  ValidateSkeleton(input, "centerline");
  if (!std::isfinite(spacing) || !(spacing > 0.0))
  {
    std::ostringstream os;
    os << "resampling spacing is " << spacing << "; it must be finite and > 0";
    throw Error(os.str());
  }
  const Index n = static_cast<Index>(input.Points.size());
  std::vector<double> s(n, 0.0);
  for (Index i = 1; i < n; ++i)
  {
    s[i] = s[i - 1] + (input.Points[i] - input.Points[i - 1]).norm();
  }
  const double length = s.back();
  const double steps = std::round(length / spacing);
  constexpr double MaxPoints = 5e7;
  if (!(steps < MaxPoints))
  {
    std::ostringstream os;
    os << "resampling a " << length << " mm centerline at " << spacing
       << " mm would give more than 50 million points";
    throw Error(os.str());
  }
  const Index m = std::max<Index>(2, static_cast<Index>(steps));
  const double step = length / static_cast<double>(m);
  const bool hasRadius = !input.Radius.empty();

  Skeleton3 out;
  out.Points.resize(m + 1);
  out.OriginalIndex.resize(m + 1);
  if (hasRadius)
  {
    out.Radius.resize(m + 1);
  }
  Index j = 0; // current input segment [j, j+1]
  for (Index k = 0; k <= m; ++k)
  {
    if (k == m)
    {
      out.Points[k] = input.Points[n - 1];
      out.OriginalIndex[k] = input.OriginalIndex[n - 1];
      if (hasRadius)
      {
        out.Radius[k] = input.Radius[n - 1];
      }
      break;
    }
    const double target = step * static_cast<double>(k);
    // Advance to the segment that contains `target`, skipping zero-length ones.
    while (j + 1 < n - 1 && (s[j + 1] < target || s[j + 1] == s[j]))
    {
      ++j;
    }
    const double segLength = s[j + 1] - s[j];
    double t = segLength > 0.0 ? (target - s[j]) / segLength : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    out.Points[k] = (1.0 - t) * input.Points[j] + t * input.Points[j + 1];
    out.OriginalIndex[k] = (1.0 - t) * input.OriginalIndex[j] + t * input.OriginalIndex[j + 1];
    if (hasRadius)
    {
      out.Radius[k] = (1.0 - t) * input.Radius[j] + t * input.Radius[j + 1];
    }
  }
  out.ArcLength = CumulativeArcLength(out.Points);
  return out;
}
}
