// SPDX-License-Identifier: BSD-3-Clause
// Constrained Delaunay triangulation, with interior quality refinement, of the simple polygon that
// is the target domain S2 (paper section 5.1: "we use the 2D boundary samples as constraints and
// perform a constrained Delaunay triangulation").
//
// Contract: every polygon point is a mesh vertex with the same id (0 .. n-1, Steiner points
// appended); by default the mesh boundary is exactly the polygon, edge for edge: boundary edges
// are NOT split, because the boundary vertices correspond one-to-one to the sliced surface's
// boundary loop. With Options.SplitBoundary (off by default) boundary edges may carry Steiner
// points; Result.BoundaryLoop and Result.BoundarySteinerPoints then say where (input edge and
// parameter), so that a consumer can place them on D1 by interpolation (see the option). Triangles are counter-clockwise (positive area), whatever the polygon's orientation.
// Every interior edge is locally Delaunay (the opposite vertex is not strictly inside the
// circumcircle), so the mesh is the constrained Delaunay triangulation of its vertices.
//
// Method (choices where the paper only cites a CDT):
//  1. Validation: >= 3 points, finite, no repeated point, non-zero area, simple (segments binned
//     in a uniform grid, pairs tested with exact orientation predicates); errors name the
//     offending vertices or edges.
//  2. Ear clipping (exact orientation; an ear's closed triangle contains no other vertex, found
//     through a vertex grid), then Lawson flips with the exact incircle predicate.
//  3. Refinement, Ruppert/Chew style but interior only (the boundary is never split), first in
//     first out: a bad triangle (min angle below MinAngleDegrees, or an interior edge longer than
//     its size limit) gets its circumcentre inserted when the walk from the triangle reaches it
//     without crossing the boundary and it lies outside the 120-degree diametral lens of every
//     boundary edge. Otherwise off-centres between the shortest edge's midpoint and the
//     circumcentre (0.6, 0.4 of the way) are tried, then, once per boundary edge e that blocks
//     it, the apex of the equilateral triangle erected inward on e (inside, encroaching
//     nothing, at least |e|/2 from the vertices around it). A triangle whose smallest angle is
//     an input corner between two boundary edges is left alone. Size limit of a triangle:
//     max(MaxEdgeLength, the longer boundary edge at each of its polygon vertices), because no
//     triangle at a boundary edge can be smaller than that edge (trying made slivers). At most
//     MaxSteinerPoints refinement points.
//  4. Chords (interior edges between two polygon vertices) are split at their midpoints
//     (SplitChords, default on) AFTER the refinement, then the refinement runs again, up to 8
//     rounds (then the last chords are split without refinement): the Ricci flow of S2 needs
//     every non-corner boundary vertex to reach an angle of pi without a triangle whose three
//     vertices lie on one straight side. (Splitting them first, as before, put the midpoints of
//     chords across flat ears within a fraction of a millimetre of the boundary: those were the
//     phantom's 1.5 degree slivers.)
//
//  5. SplitBoundary (option): Ruppert's rule on the boundary as well: first every boundary
//     subsegment whose triangle's apex lies strictly inside its diametral circle is split, then
//     a bad triangle whose circumcentre lies strictly inside subsegments' diametral circles
//     splits those subsegments instead of inserting it; after each round of chord splits the
//     subsegments that the midpoints encroach are split too. Chords are split as in 4, so no
//     interior edge joins two boundary vertices (boundary Steiner points included). Measured
//     on the phantom S2 (4 polygons, 1474-1550 points, no corner below 60 degrees): >= 20.0
//     degrees over ALL triangles, none bad, 183-469 boundary Steiner points, 21-27 ms; on a
//     later polygon with corners of 8.5, 33 and 35 degrees: 3.4 over all, 20.0 away from the
//     features, 80-100 ms. 1400 mm ribbons, raw combs (90/270 degree corners, 15 mm edges
//     beside 1 mm ones), raw spirals: >= 20.0 over all triangles.
//
// Input features and the bound (documented choice; the boundary is fixed, so some bad angles
// are forced by the input). A polygon vertex v with longer incident edge H_v is a FEATURE when
//  - its interior angle is below FeatureAngleDegrees (60; Ruppert's condition), or
//  - its two edges differ in length by more than FeatureEdgeRatio (3), or
//  - a boundary edge not incident to v or its two neighbours passes closer than
//    FeatureNeckFactor x H_v (0.5): a neck, where the two sides nearly touch.
// Triangles with a vertex within 2 H_f of a feature vertex f are EXEMPT. Over the other
// triangles the tests assert a minimum angle >= MinAngleDegrees (20, and 28 on a ribbon and a
// comb). Measured (Release, one core), default options: phantom S2 (1474-1550 points) 20.0-20.1
// degrees away from features with the skeleton at commit 9e0f166 (seeds 1-3), 0.7-4.3 over
// all (15 % of the triangles exempt), 13-40 ms; with the skeleton spacing work in progress on
// 2026-12-14 one triangle of 17.0-17.3 degrees beside a 5.6 mm boundary edge between ~2 mm
// edges (ratio just under FeatureEdgeRatio) is below the bound away from the features, and
// with the spacing of commit b4b5ed3 two triangles (16.2 degrees; 3.9 over all, 11-13 ms),
// where SplitBoundary gives 20.0 over all triangles in 15 ms;
// 1400 x 30 / 1400 x 10 mm ribbons with 2000 points and a narrowing bend, no feature: 21.9 /
// 25.6 degrees over all triangles; 0.5 mm combs 21.3; spirals >= 20.3 away (15.9 over all);
// ribbon with 11/31 degree spikes 20.0 away, 5.6 over all. Result.MinAngleDegrees is over all
// triangles, Result.MinAngleAwayFromFeaturesDegrees over the non-exempt ones.
//
// Predicates (documented choice): orientation and incircle are Shewchuk-style adaptive: a
// double-precision evaluation with a forward error bound, and an exact evaluation with
// floating-point expansions (error-free two-sum / fma two-product) when the bound cannot decide.
// Exact for finite coordinates between about 1e-70 and 1e70 in magnitude (or 0).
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
  // Steiner points ON the boundary (off by default: today's consumer, MapSurfaceToTarget, needs
  // the boundary one to one with the surface's loop). When on, Ruppert's rule applies to the
  // boundary: a subsegment whose diametral circle strictly contains the apex of its triangle, or
  // the circumcentre of a bad triangle, is split at its parameter midpoint, the point computed
  // as (1 - t) polygon[i] + t polygon[i + 1] of its input edge i; never below
  // MinBoundarySplitFraction of the input edge (so small input angles cannot cascade).
  bool SplitBoundary = false;
  double MinBoundarySplitFraction = 1.0 / 64.0; // in (0, 0.5]
  // Input features that exempt the triangles near them from the angle bound (see above).
  double FeatureAngleDegrees = 60.0; // polygon corners sharper than this
  double FeatureEdgeRatio = 3.0;     // neighbouring boundary edges differing more than this
  double FeatureNeckFactor = 0.5;    // another boundary edge closer than this x H_v
};

struct TargetTriangulation
{
  TriMesh Mesh;                // z = 0; points 0 .. n-1 are the polygon's, in order
  Index BoundaryVertexCount = 0;
  Index SteinerPoints = 0;     // all points added (interior and, with SplitBoundary, boundary)
  double MinAngleDegrees = 0;  // over all triangles
  double MinInteriorAngleDegrees = 0; // over triangles with no polygon vertex
  Index BadTriangles = 0;      // triangles still below MinAngleDegrees
  // The mesh's boundary loop in the input polygon's order: polygon vertex i, then the boundary
  // Steiner points on edge (i, i + 1) by increasing parameter, then i + 1, ... (just 0 .. n-1
  // unless SplitBoundary).
  std::vector<Index> BoundaryLoop;
  struct BoundarySteiner
  {
    Index Vertex;     // mesh vertex id (>= n)
    Index Edge;       // input edge i, from polygon[i] to polygon[(i + 1) % n]
    double Parameter; // t in (0, 1): the point is (1 - t) polygon[i] + t polygon[i + 1]
  };
  std::vector<BoundarySteiner> BoundarySteinerPoints; // in insertion order (SplitBoundary)
  std::vector<Index> FeatureVertices;  // polygon vertices that are input features
  Index ExemptTriangles = 0;           // triangles within 2 H_f of a feature vertex f
  double MinAngleAwayFromFeaturesDegrees = 0; // over the other triangles (180 if none)
  Index BadTrianglesAwayFromFeatures = 0;     // those of them below MinAngleDegrees
  Index Flips = 0;
  int PolygonOrientation = 1;  // +1: the input polygon is counter-clockwise, -1 clockwise
  double Seconds = 0;
};

TargetTriangulation TriangulateTargetPolygon(const Polyline2& polygon,
  const TargetTriangulationOptions& options = {}, const ProgressCallback& progress = nullptr);
}

#endif
