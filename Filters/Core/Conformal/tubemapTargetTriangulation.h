// SPDX-License-Identifier: BSD-3-Clause
// Constrained Delaunay triangulation, with interior quality refinement, of the simple polygon that
// is the target domain S2 (paper section 5.1: "we use the 2D boundary samples as constraints and
// perform a constrained Delaunay triangulation").
//
// Contract: every polygon point is a mesh vertex with the same id (0 .. n-1, Steiner points
// appended); the mesh boundary is exactly the polygon, edge for edge: boundary edges are NEVER
// split, because the boundary vertices correspond one-to-one to the sliced surface's boundary
// loop. Triangles are counter-clockwise (positive area), whatever the polygon's orientation.
// Every interior edge is locally Delaunay (the opposite vertex is not strictly inside the
// circumcircle), so the mesh is the constrained Delaunay triangulation of its vertices.
//
// Method (choices where the paper only cites a CDT):
//  1. Validation: >= 3 points, finite, no repeated point, non-zero area, simple (segments binned
//     in a uniform grid, pairs tested with exact orientation predicates); errors name the
//     offending vertices or edges.
//  2. Ear clipping (exact orientation; an ear's closed triangle contains no other vertex, found
//     through a vertex grid), then Lawson flips with the exact incircle predicate.
//  3. Interior edges that join two polygon vertices (chords) are split at their midpoint
//     (SplitChords, default on): the Ricci flow of S2 needs every non-corner boundary vertex to
//     reach an angle of pi without a triangle whose three vertices lie on one straight side.
//  4. Refinement, Ruppert/Chew style but interior only: a bad triangle (min angle below
//     MinAngleDegrees, or longest edge above MaxEdgeLength) gets its circumcentre inserted when
//     the walk from the triangle reaches it without crossing the boundary and it lies outside
//     the diametral circle of every boundary edge. Otherwise, once per boundary edge e that
//     blocks it, the apex of the equilateral triangle erected inward on e is tried instead
//     (inside, encroaching nothing, at least |e|/2 from the vertices around it). A triangle
//     whose smallest angle is an input corner between two boundary edges is left alone. At most
//     MaxSteinerPoints points.
//
// Predicates (documented choice): orientation and incircle are Shewchuk-style adaptive: a
// double-precision evaluation with a forward error bound, and an exact evaluation with
// floating-point expansions (error-free two-sum / fma two-product) when the bound cannot decide.
// Exact for finite coordinates between about 1e-70 and 1e70 in magnitude (or 0).
//
// Quality reached (asserted by the tests with MinAngleDegrees = 20): every triangle two rings
// away from the boundary (no vertex shared with a triangle that touches a polygon vertex) has a
// minimum angle >= 20 degrees, on spiky random star polygons and on 1400 x 30 mm wiggly ribbons
// with 2000 boundary points (measured: >= 21 and >= 26 degrees). Next to the boundary the
// quality is bounded by the boundary itself, which is never split: sharp input corners,
// neighbouring boundary edges of very different lengths (the short ends of a ribbon with only
// two points across), or circumcentres inside a boundary edge's diametral lens leave some
// triangles below the bound (0.1 % of the triangles of the ribbon). BadTriangles counts them.
//
// Failure modes: tubemap::Error for fewer than 3 points, a non-finite or out-of-range coordinate,
// a repeated point, zero area, a polygon that is not simple (names the first pair of edges that
// meet), or invalid options; tubemap::Aborted when the progress callback asks to stop.
#ifndef tubemapTargetTriangulation_h
#define tubemapTargetTriangulation_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct TargetTriangulationOptions
{
  double MinAngleDegrees = 20.0; // quality target in [0, 34]; 0 = no angle refinement
  double MaxEdgeLength = 0.0;    // size target (same unit as the polygon); 0 = none
  bool SplitChords = true;       // split interior edges between two polygon vertices
  Index MaxSteinerPoints = 1000000;
};

struct TargetTriangulation
{
  TriMesh Mesh;                // z = 0; points 0 .. n-1 are the polygon's, in order
  Index BoundaryVertexCount = 0;
  Index SteinerPoints = 0;
  double MinAngleDegrees = 0;  // over all triangles
  double MinInteriorAngleDegrees = 0; // over triangles with no polygon vertex
  Index BadTriangles = 0;      // triangles still below MinAngleDegrees
  Index Flips = 0;
  int PolygonOrientation = 1;  // +1: the input polygon is counter-clockwise, -1 clockwise
  double Seconds = 0;
};

TargetTriangulation TriangulateTargetPolygon(const Polyline2& polygon,
  const TargetTriangulationOptions& options = {}, const ProgressCallback& progress = nullptr);
}

#endif
