// SPDX-License-Identifier: BSD-3-Clause
// Straightened maps for comparison with the context preserving map (paper section 6).
//
// Figure 9, the straight map, is the rectangle D1 itself (RicciFlowResult::UV, or
// SurfaceToTargetMap::RectanglePositions). Figure 12 is a straight strip whose width follows the
// radius: RadiusStraightenedMap sends a D1 position (x, y) in [0, W] x [0, H] to
//   x' = s0 + (x / W) (s1 - s0)              (arc length along the skeleton, s0..s1 its range)
//   y' = (2 y / H - 1) r(x')                 (between -r and +r, r interpolated linearly)
// so the bottom side (side 0) lies at -r and the top side at +r. Documented choice: D1's x is
// mapped to arc length linearly; the paper does not say more.
#ifndef tubemapStraightenedMaps_h
#define tubemapStraightenedMaps_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
// rectangle: D1 positions; width, height: D1's size; skeletonArcLength: increasing arc lengths of
// the skeleton samples (mm); skeletonRadius: the radius at each sample (mm, > 0). Throws
// tubemap::Error on size mismatches, fewer than 2 samples, non-increasing or non-finite arc
// lengths, non-positive radii, or a non-positive width or height.
Polyline2 RadiusStraightenedMap(const Polyline2& rectangle, double width, double height,
  const std::vector<double>& skeletonArcLength, const std::vector<double>& skeletonRadius);
}

#endif
