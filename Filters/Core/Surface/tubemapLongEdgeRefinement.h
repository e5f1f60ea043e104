// SPDX-License-Identifier: BSD-3-Clause
// Refinement of long edges before the conformal map (an input-conditioning step ahead of paper
// section 4; the surface's shape is unchanged).
//
// Why: decimators that collapse along the flat direction of a tube (vtkDecimatePro) leave
// needles 16-20 times the median edge long, with angles of 0.2 and 177 degrees. The discrete
// conformal map phi1 is piecewise linear on them, so it is badly wrong there (local conformal
// distortion up to 4,000 on the S tube of test_render_smooth_wall: a vertex shifted 13 mm along
// the tube in the map), and the map's cameras, interpolated over such triangles, run back and
// forth: the rendered wall showed 96 brightness steps per million pixel pairs. Splitting the
// long edges takes that to 27 (factor 4) or 0 (factor 2.2), and the map is valid where it had a
// crushed triangle.
//
// Method: every edge longer than MaxEdgeFactor x the median edge length is bisected at its
// midpoint, longest first (a max-heap; each split also halves the two triangles beside the edge,
// which keeps the mesh conforming and closed), until no edge is longer. The new vertices lie on
// the input's own triangles, so the surface is the same point set; they are appended after the
// input's vertices, whose ids and positions are kept, and the triangles keep their orientation.
// A mesh without such edges is returned unchanged (Changed false, identical bits): the phantom
// (longest edge 1.8 x the median), the real 20k and 100k colons (3.2 and 4.4 x: 2 edges of the
// 100k are split) and the surfaces TubeMap extracts from CT (<= 3.6 x) are not touched
// otherwise.
//
// Input: a closed or open edge-manifold triangle mesh (edges with more than two faces are split
// for each of them, which keeps such a mesh as it was topologically). Cost: O(n log n).
// Failure modes (tubemap::Error): a non-finite point, an index out of range, MaxEdgeFactor not
// > 1, or more than MaxNewVertexFactor x the input's vertices added (cannot happen for a
// finite factor > 1 on finite input; a guard against a runaway).
#ifndef tubemapLongEdgeRefinement_h
#define tubemapLongEdgeRefinement_h

#include "tubemapTypes.h"

namespace tubemap
{
struct LongEdgeRefinementOptions
{
  double MaxEdgeFactor = 4.0;       // split edges longer than this x the median edge length
  double MaxNewVertexFactor = 10.0; // guard: at most this x the input's vertex count added
};

struct LongEdgeRefinement
{
  TriMesh Mesh;             // the refined mesh (the input when nothing was split)
  bool Changed = false;
  Index EdgesSplit = 0;     // bisections (each adds one vertex and two triangles)
  Index LongEdgesBefore = 0; // input edges longer than the threshold
  double MedianEdgeLength = 0.0; // of the input, mesh units
  double Threshold = 0.0;   // MaxEdgeFactor x MedianEdgeLength
  double LongestBefore = 0.0; // the input's longest edge
  double LongestAfter = 0.0;
};

LongEdgeRefinement RefineLongEdges(
  const TriMesh& mesh, const LongEdgeRefinementOptions& options = {});
}

#endif
