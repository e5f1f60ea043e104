// SPDX-License-Identifier: BSD-3-Clause
// The boundary ribbon's half-width in radii (issue 21): k r around the 2D skeleton, k from the
// paper's 1 to pi (the ribbon then as wide as half the wall's circumference, and the target
// domain's conformal modulus about the surface rectangle's). Shared by the boundary placement
// (tubemapBoundaryPlacement.h), the skeleton layout's spacing (tubemapSpacing.h), which leaves
// room for it, and the one-call map (tubemapContextPreservingMap.h).
#ifndef tubemapRibbonWidth_h
#define tubemapRibbonWidth_h

#include "tubemapConstants.h"
#include "tubemapError.h"

#include <sstream>

namespace tubemap
{
constexpr double RibbonWidthFactorMin = 1.0;
constexpr double RibbonWidthFactorMax = Pi;

// Throws tubemap::Error naming `what` for a factor outside [1, pi] or not finite.
inline void CheckRibbonWidthFactor(double k, const char* what)
{
  if (!(k >= RibbonWidthFactorMin && k <= RibbonWidthFactorMax))
  {
    std::ostringstream s;
    s << what << ": ribbon width factor must be in [1, pi] (the ribbon's half-width in radii), got "
      << k;
    throw Error(s.str());
  }
}
}

#endif
