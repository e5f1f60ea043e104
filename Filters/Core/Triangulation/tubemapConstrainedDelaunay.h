// SPDX-License-Identifier: BSD-3-Clause
// Constrained Delaunay triangulation with quality refinement of a simple polygon: the target
// domain S2 of the context preserving map (paper section 5.1: "we use the 2D boundary samples
// as constraints and perform a constrained Delaunay triangulation").
//
// Input: a simple polygon, clockwise or counter-clockwise, first point NOT repeated at the end.
// Output: a triangulation of exactly that polygon. Every input point is a mesh vertex with the
// same id, the boundary of the mesh is exactly the input polygon edge by edge (the boundary is
// NEVER split: its vertices correspond one-to-one to the 3D surface's boundary), triangles are
// counter-clockwise with positive area, and the mesh is constrained Delaunay (no vertex
// strictly inside the circumcircle of a triangle across an interior edge). Interior (Steiner)
// points are appended after the input points.
//
// Method (choices where the paper says only "constrained Delaunay triangulation [13]"):
//  1. Validation: >= 3 points, finite, coordinates within 1e-70..1e70 in magnitude (or 0) so
//     the exact predicates stay exact, no two consecutive points equal (nor last == first),
//     not all points collinear (zero area), and simplicity (grid-binned segment pairs, exact
//     orientation; the message names the first intersecting pair). The orientation comes
//     exactly from the lexicographically lowest vertex.
//  2. Ear clipping of the polygon in counter-clockwise order, best-shaped ear first (a heap;
//     exact orientation; an ear contains no other vertex in its closed triangle, checked
//     through a vertex grid), then
//     Lawson flips with the exact incircle predicate until every interior edge is locally
//     Delaunay, which makes the triangulation constrained Delaunay. Polygon edges are never
//     flipped (they are the only constraints and the only boundary edges).
//  3. Refinement (Options.Refine), Ruppert/Chew-style but interior only: bad triangles (min
//     angle < MinAngleDegrees, or area > MaxArea when MaxArea > 0) are processed first in,
//     first out. A bad triangle gets its circumcentre inserted (visibility walk from the
//     triangle, then a 1-to-3 or 2-to-4 split and Lawson flips) when the circumcentre is
//     reachable from the triangle without crossing the boundary and does not encroach a
//     boundary edge. Because the boundary may not be split, "encroach" is relaxed from
//     Ruppert's diametral circle: a point q encroaches edge e when q is strictly inside e's
//     diametral circle AND the triangle (e, q) would have an angle below
//     max(MinAngleDegrees, 20) degrees at an end of e (q too close to e to be connected to it);
//     points inside the circle that would make a good triangle with e are allowed (tested
//     exactly enough in double precision against every edge through a static grid of the
//     diametral disks). An encroaching or blocked circumcentre is replaced, once per boundary
//     edge e, by the apex of the equilateral triangle erected inward on e, when that apex is
//     inside, encroaches nothing and is at least |e| / 2 from every vertex of its Delaunay
//     cavity; otherwise the triangle is left as it is. Triangles whose smallest angle lies
//     between two boundary edges (a sharp input corner) are refined only for area. At most
//     MaxSteinerPoints points are inserted.
//
// Quality reached (asserted by the tests with MinAngleDegrees = 20, and 30 on a ribbon and a
// comb): the bound holds for every triangle that has no vertex within h / sin(theta / 2) of an
// input vertex with interior angle theta < 60 degrees (h: that vertex's longer boundary edge),
// PROVIDED the boundary is sampled no coarser than the local width of the polygon and
// neighbouring boundary edges have similar lengths (squares, L shapes, 300-gons, combs with
// 0.5 mm sampling, spirals, random stars sampled every 1 mm, 1400 x 10 and 1400 x 30 mm
// wiggly ribbons with 2000 points, a ribbon with 11, 31 and 70 degree spikes). Elsewhere the
// fixed boundary can make good triangles impossible (a 2 x 15 mm comb tooth with only its four
// corners; a 5 mm edge beside 1 mm edges; a neck where the two sides of the ribbon come closer
// than half a boundary spacing) and the minimum angle is whatever remains. On the real GCA
// colon's S2 boundaries (566 and 1198 points, edges 0.05-14 mm, necks down to 0.14 mm where
// the boundary placement shrank the ribbon) 58 of 1034 and 69 of 2668 triangles stay below
// 20 degrees (minimum 0.12 and 2.07 degrees), all within 2 h of a neck vertex (a boundary
// vertex closer than h / 2 to a boundary edge 3 or more steps away); see TestRealColonDomain.
// Result.MinAngleDegrees reports the smallest angle over all triangles. Bounds up to 32 degrees
// were reached on the ribbon; at 34 degrees the refinement ran to MaxSteinerPoints.
//
// Speed (Release, one core, see Triangulation/README.md and tubemapTriangulationBenchmark):
// 2000-point 1400 x 30 mm ribbon about 10 ms with refinement, 4000 points about 40 ms. The
// initial Lawson flips grow like n (w / h)^2 (w: ribbon width, h: boundary spacing), which
// dominates at 4000 points (about 180k flips).
//
// Failure modes: throws tubemap::Error for fewer than 3 points, non-finite or out-of-range
// coordinates, repeated consecutive points, zero area, a polygon that is not simple (names the
// first pair of intersecting edges), invalid options (MinAngleDegrees outside [0, 40], NaN or
// negative MaxArea, negative MaxSteinerPoints); tubemap::Aborted when the progress callback
// asks to stop.
#ifndef tubemapConstrainedDelaunay_h
#define tubemapConstrainedDelaunay_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct TriangulationOptions
{
  bool Refine = true;             // insert interior Steiner points for quality
  double MinAngleDegrees = 20.0;  // refinement target, degrees, in [0, 40]; 0: angle ignored
  double MaxArea = 0.0;           // mm^2; triangles larger than this are refined; 0: no limit
  Index MaxSteinerPoints = 200000; // refinement stops after inserting this many points
};

struct TriangulationResult
{
  Polyline2 Points;                // the input points first (same order and ids), then Steiner points
  std::vector<Triangle> Triangles; // counter-clockwise, positive area
  double MinAngleDegrees = 0.0;    // smallest angle over all triangles, degrees
  Index SteinerPoints = 0;         // interior points inserted
  Index Iterations = 0;            // bad triangles examined by the refinement
  Index Flips = 0;                 // Lawson flips, initial CDT and refinement together
  double Seconds = 0.0;            // wall-clock time of the whole call
};

// Triangulates the simple polygon (see the file comment). Progress is reported in [0, 1].
TriangulationResult TriangulatePolygon(const Polyline2& polygon,
  const TriangulationOptions& options = {}, const ProgressCallback& progress = {});
}

#endif
