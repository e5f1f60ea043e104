// SPDX-License-Identifier: BSD-3-Clause
// Skeletal correspondence (paper section 4.2): a position along the skeleton for every boundary
// vertex of the sliced surface.
//
// The paper's algorithm, on the cut path's vertices (the originals; duplicates copy them):
//   1. every skeleton point picks its nearest cut-path vertex (3D, exact grid search; distances
//      within 1e-9 tie and the smallest path index wins, so that round-off cannot decide);
//   2. every path vertex that was picked takes the mean index of the points that picked it;
//   3. the first and last path vertices are fixed to the first and last skeleton positions;
//   4. path vertices without a correspondence are interpolated linearly (by arc length along
//      the path) between their nearest neighbours that have one;
//   5. SmoothingIterations (default 10) Jacobi passes set every interior vertex to the mean of
//      its two neighbours (the ends stay fixed); more on fine meshes, see SmoothingLength.
// Where the paper is vague: a skeleton point can pick a path vertex of another section of a
// twisted structure, which would make the correspondence run backwards. Before step 4 the
// picked vertices are reduced to their largest consistent subset: the heaviest (weight = number
// of skeleton points that picked it) chain strictly increasing in both path order and skeleton
// position (weighted longest increasing subsequence, O(n log n)); the others count as
// unpicked (RejectedMatches). Linear interpolation between increasing anchors and averaging an
// increasing sequence both keep it strictly increasing, so the result is strictly monotone
// along the path (checked).
// Hole vertices (boundary vertices that are not on the path) are interpolated along the
// boundary loop between the two path vertices (corners) around them; since both corners of a
// hole share the path end's position, the source hole gets 0 and the target hole gets the end.
// Parameters are fractional skeleton indices in [0, m - 1] (m skeleton points), and arc length
// in mm along the 3D centerline (linear within a segment).
// Failure modes (tubemap::Error): centerline with fewer than 2 points or non-finite points, a
// SlicedSurface without a cut path.
#ifndef tubemapSkeletalCorrespondence_h
#define tubemapSkeletalCorrespondence_h

#include "tubemapSurfaceSlicing.h"

#include <vector>

namespace tubemap
{
struct CorrespondenceOptions
{
  int SmoothingIterations = 10;
  // Step 5 runs at least (L / h)^2 passes, L = SmoothingSkeletonSegments mean skeleton
  // segments and h the mean cut-path edge, so that the correspondence is smoothed over about L
  // of the path (the diffusion's standard deviation) at any mesh resolution; in skeleton
  // segments (4 mm with the layout's 1 mm resampling) so that it does not depend on the unit.
  // 10 passes alone smooth over ~3 path vertices: 13 mm on the 20k-face colon but 1.4 mm on the
  // 1.6M-face phantom, whose correspondence then stalled over 15 vertices at the inner side of
  // a tight bend and jumped 12 mm in the next 5, a shear the maps could not follow (6 flipped
  // triangles). 0: SmoothingIterations only.
  double SmoothingSkeletonSegments = 4.0;
};

struct SkeletalCorrespondence
{
  std::vector<double> PathParameter;  // per cut-path vertex: fractional skeleton index
  std::vector<double> PathArcLength;  // per cut-path vertex: mm along the 3D centerline
  // Per disk vertex: fractional skeleton index / arc length (mm) for boundary vertices, NaN for
  // interior vertices.
  std::vector<double> VertexParameter;
  std::vector<double> VertexArcLength;
  Index PickedPathVertices = 0; // path vertices picked by at least one skeleton point
  Index RejectedMatches = 0;    // picked vertices dropped as out of order
  double SkeletonLength = 0.0;  // mm, 3D centerline
};

SkeletalCorrespondence ComputeSkeletalCorrespondence(const SlicedSurface& sliced,
  const Polyline3& centerline, const CorrespondenceOptions& options = {});

namespace surface
{
// Cumulative arc length (mm) of a polyline, one value per point, starting at 0.
std::vector<double> CumulativeArcLength(const Polyline3& line);

// Arc length at fractional index t (clamped to [0, size - 1]) given the cumulative arc length.
double ArcLengthAt(const std::vector<double>& cumulative, double t);
}
}

#endif
