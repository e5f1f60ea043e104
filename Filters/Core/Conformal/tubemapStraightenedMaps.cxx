// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapStraightenedMaps.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
Polyline2 RadiusStraightenedMap(const Polyline2& rectangle, double width, double height,
  const std::vector<double>& skeletonArcLength, const std::vector<double>& skeletonRadius)
{
  const std::size_t n = skeletonArcLength.size();
  if (n < 2 || skeletonRadius.size() != n)
  {
    throw Error("straightened map: " + std::to_string(n) + " arc lengths and " +
      std::to_string(skeletonRadius.size()) + " radii; at least 2 of each, as many radii as arc lengths");
  }
  if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height))
  {
    throw Error("straightened map: the rectangle's width and height must be positive");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!std::isfinite(skeletonArcLength[i]) || (i > 0 && !(skeletonArcLength[i] > skeletonArcLength[i - 1])))
    {
      throw Error("straightened map: skeleton arc lengths must be finite and increasing (sample " +
        std::to_string(i) + ")");
    }
    if (!(skeletonRadius[i] > 0) || !std::isfinite(skeletonRadius[i]))
    {
      throw Error("straightened map: skeleton radius " + std::to_string(i) + " is not positive");
    }
  }
  const double s0 = skeletonArcLength.front(), s1 = skeletonArcLength.back();
  Polyline2 out(rectangle.size());
  for (std::size_t v = 0; v < rectangle.size(); ++v)
  {
    const Vec2& p = rectangle[v];
    if (!p.allFinite())
    {
      throw Error("straightened map: rectangle position " + std::to_string(v) + " is not finite");
    }
    const double s = s0 + std::clamp(p.x() / width, 0.0, 1.0) * (s1 - s0);
    const auto it = std::upper_bound(skeletonArcLength.begin(), skeletonArcLength.end(), s);
    const std::size_t i = std::min<std::size_t>(
      std::max<std::ptrdiff_t>(it - skeletonArcLength.begin(), 1) - 1, n - 2);
    const double f = (s - skeletonArcLength[i]) / (skeletonArcLength[i + 1] - skeletonArcLength[i]);
    const double r = (1 - f) * skeletonRadius[i] + f * skeletonRadius[i + 1];
    out[v] = Vec2(s, (2.0 * p.y() / height - 1.0) * r);
  }
  return out;
}
}
