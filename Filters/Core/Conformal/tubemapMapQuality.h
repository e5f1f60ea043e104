// SPDX-License-Identifier: BSD-3-Clause
// Quality of a flattening: per triangle, the conformal distortion sigma1 / sigma2 of the affine
// map from the 3D triangle to its 2D image (1 for a similarity) and the log area ratio
// log((A2 / sum A2) / (A3 / sum A3)) (0 where areas are preserved up to the global scale);
// totals: folded (flipped or degenerate) triangles, area-weighted mean and maximum distortion,
// mean |mu| (Beltrami coefficient).
//
// Array names for VTK output: tubemap::ArrayNames::ConformalDistortion, LogAreaRatio.
#ifndef tubemapMapQuality_h
#define tubemapMapQuality_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct MapQuality
{
  std::vector<double> Distortion;   // per triangle, >= 1; +inf for a degenerate image
  std::vector<double> LogAreaRatio; // per triangle; -inf for a degenerate image
  Index FlippedTriangles = 0;       // image orientation differs from the expected one, or zero area
  Index DegenerateSurfaceTriangles = 0; // zero 3D area: no distortion defined (NaN), not counted
  double MeanDistortion = 0;        // weighted by 3D area, over unflipped triangles
  // The Beltrami coefficient's modulus |mu| = (K - 1) / (K + 1), K = sigma1 / sigma2 (0 for a
  // similarity, 1/2 for a 3:1 stretch), mean weighted by 3D area over unflipped triangles.
  double MeanAbsBeltrami = 0;
  double MaxDistortion = 0;         // over unflipped triangles
  double MeanAbsLogAreaRatio = 0;   // weighted by 3D area, over unflipped triangles
};

// surface: the 3D mesh; map: one 2D position per surface vertex. orientationSign: the expected
// image orientation (+1 counter-clockwise, -1 clockwise, 0 = the sign of the total signed area).
// Throws tubemap::Error when sizes differ or an index is out of range.
MapQuality ComputeMapQuality(const TriMesh& surface, const Polyline2& map, int orientationSign = 0);
}

#endif
