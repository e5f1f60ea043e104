// SPDX-License-Identifier: BSD-3-Clause
// The surface mapping of paper section 5: f = phi2^-1 o h o phi1 : S1 -> S2.
//
//   S1 (sliced 3D surface, a disk with 4 corners)  --phi1 (Ricci flow)-->  D1 (rectangle)
//   S2 (target polygon, triangulated by a CDT)     --phi2 (Ricci flow)-->  D2 (rectangle)
//
// Which mesh is deformed (documented choice, as in the paper's "we map the rectangle D2 ... to
// the rectangle D1 ... to get D2'"): the triangulation of S2. Its D2 positions are moved by a
// harmonic map with mean-value weights (computed on D2, so positive: Floater's theorem makes it a
// bijection onto the convex rectangle D1) whose Dirichlet boundary puts target polygon vertex k
// at the D1 position of surface boundary vertex loop[k] (the known boundary correspondence).
// The result D2' is a triangulation of D1's rectangle.
//
// Boundary Steiner points of S2 (documented choice; Options.Triangulation.SplitBoundary, ON by
// default here): the CDT of S2 may split polygon edges (Ruppert on the boundary), because
// with the boundary kept edge for edge the minimum angle over all triangles was only 3.9
// degrees on the default phantom's S2 (8.8 on the real colon), 20 only away from input
// features; with the splits it is >= 20 over all triangles. The polygon's vertices keep ids
// 0 .. n-1 and stay one to one with the surface's loop; each boundary Steiner point lies at
// parameter t of polygon edge k. In phi2 it is an ordinary boundary vertex (curvature 0: it
// lies on a straight side, the corners are polygon vertices). In h it is fixed at
// (1 - t) D1(loop[k]) + t D1(loop[k + 1]) (k + 1 wrapping): both ends lie on one side of D1's
// rectangle, so it does too (the side's constant coordinate is copied exactly) and D1's
// boundary stays convex and in order, which keeps Floater's theorem. Every surface boundary
// vertex still goes exactly to its polygon vertex; along polygon edge k, phi2^-1 o h is the
// linear map between the edge's ends. SplitBoundary = false gives the previous behaviour
// (target boundary = the polygon, edge for edge). Then every surface vertex is located in
// D2' (grid point location) and its barycentric coordinates there are applied to the S2
// positions of that triangle's vertices: f(v) = phi2^-1(h(phi1(v))). Surface boundary vertices
// go exactly to their polygon vertices.
//
// Orientation: the surface's triangles come out counter-clockwise in f when the boundary loop
// runs with the surface on its left and the polygon is counter-clockwise (or both the other way);
// otherwise f mirrors the surface and its triangles are clockwise. OrientationSign gives the
// expected sign; folded triangles are those whose signed area has the other sign (or is zero).
//
// Folds: phi2^-1 o h is a piecewise-linear bijection of D1 onto S2 (D2' and the CDT are both
// fold-free), but f is straight on S1's triangles, so a surface triangle that straddles
// several D2' triangles where that map bends strongly can fold (on the phantom: where the
// boundary placement pinched the ribbon; with a refined target CDT the folds barely change,
// 429 -> 393 for 15k -> 220k target triangles, so refinement is not the remedy). Folds are
// repaired in two stages, boundary fixed: (1) the local kernel repair (tubemapFoldRepair.h),
// (2) for what it leaves, the regularized untangling of growing patches around the folds
// (tubemapFoldUntangling.h; reference shape of a triangle = its D1 edges mapped by the affine
// piece of phi2^-1 o h at its centroid). A Tutte / mean-value re-embedding of S1 onto S2 is no
// guarantee because S2 is not convex (Floater's theorem needs a convex boundary). Zero folds
// is therefore checked, not proven: the result counts them before and after each stage, and
// FoldedBoundaryTriangles names the case no repair can fix (a triangle whose three vertices are
// polygon vertices oriented the wrong way). ThrowOnFolds (default on) makes a fold that
// survives repair an error rather than a silently wrong map.
//
// Failure modes (tubemap::Error): everything RicciFlowToRectangle and TriangulateTargetPolygon
// refuse (not a disk, bad loop or corners, NaN coordinates, a non-simple polygon, no
// convergence), a polygon whose size differs from the boundary loop's (the boundary
// correspondence must be one to one), a target boundary loop that is not the polygon's
// vertices in order with their edges' Steiner points between them, or a split polygon edge
// whose ends phi1 did not put on one side of D1 (both guaranteed by the parts that produce
// them, checked because the correspondence depends on them), and folds left after repair
// when ThrowOnFolds is set.
#ifndef tubemapSurfaceToTarget_h
#define tubemapSurfaceToTarget_h

#include "tubemapError.h"
#include "tubemapFoldUntangling.h"
#include "tubemapMapQuality.h"
#include "tubemapRicciFlow.h"
#include "tubemapSparseSolver.h"
#include "tubemapStageMemory.h"
#include "tubemapTargetTriangulation.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
// The triangulation options MapSurfaceToTarget uses by default: TriangulateTargetPolygon's
// defaults (20 degrees) with SplitBoundary on (see above).
inline TargetTriangulationOptions SurfaceToTargetTriangulationDefaults()
{
  TargetTriangulationOptions o;
  o.SplitBoundary = true;
  return o;
}

struct SurfaceToTargetOptions
{
  RicciFlowOptions SurfaceFlow; // phi1
  RicciFlowOptions TargetFlow;  // phi2
  // Of S2; MaxEdgeLength 0 = TargetEdgeFactor x mean boundary edge length of the polygon.
  // SplitBoundary is ON by default here (Steiner points on the polygon's edges, placed on D1 by
  // interpolation, see above); set Triangulation.SplitBoundary = false to keep the boundary
  // edge for edge.
  TargetTriangulationOptions Triangulation = SurfaceToTargetTriangulationDefaults();
  double TargetEdgeFactor = 2.0;
  bool RepairFolds = true;
  FoldUntangleOptions Untangling; // patches for folds the local repair leaves (tubemapFoldUntangling.h)
  bool ThrowOnFolds = true;
  SparseSolverFactory HarmonicSolver; // general (LU-type) solver for h; empty = MakeLUSolver()
  // MapSurfaceToTarget: S2 and phi2 (they need the polygon only) on a second thread while phi1
  // runs, the same result (issue 21: 0.07 s of the colon's 0.5 s flows overlap). Their progress
  // is then reported after phi1's, and phi1's memory figures include theirs.
  bool ConcurrentTarget = false;
};

struct SurfaceToTargetMap
{
  // Per surface (S1) vertex.
  Polyline2 Positions;          // f: the map into S2's plane
  Polyline2 RectanglePositions; // phi1: D1, [0, W1] x [0, H1] (the paper's Figure 9)

  // The target domain.
  TargetTriangulation Target;          // the CDT of S2 (points 0 .. n-1 are the polygon's,
                                       // then Steiner points; Target.BoundaryLoop is its
                                       // boundary, Target.BoundarySteinerPoints the split edges)
  Polyline2 TargetRectanglePositions;  // phi2: D2 per target mesh vertex
  Polyline2 DeformedTargetPositions;   // D2' per target mesh vertex (inside D1's rectangle)

  RicciFlowResult SurfaceFlow; // statistics of phi1 (its UV moved to RectanglePositions)
  RicciFlowResult TargetFlow;  // statistics of phi2 (its UV moved to TargetRectanglePositions)
  double SurfaceModulus = 0;   // H / W of D1 (paper Figure 10a)
  double TargetModulus = 0;    // H / W of D2 (paper Figure 10b)

  int OrientationSign = 1;     // expected orientation of surface triangles in f
  Index DeformedTargetFolds = 0; // folded triangles of D2' (0 by Floater's theorem)
  Index FoldedTrianglesBeforeRepair = 0;
  Index FoldedTriangles = 0;   // after repair
  Index RepairedVertices = 0;
  Index FoldedAfterLocalRepair = 0; // before the untangling
  // Not folded but below Untangling.DegenerateRelativeArea x the mean area (a region phi1
  // crushed); the untangling inflates them.
  Index DegenerateTrianglesBeforeRepair = 0;
  Index DegenerateTriangles = 0; // after repair
  int UntanglingPatches = 0;   // patch optimisations (0 when the local repair sufficed)
  int UntanglingRings = 0;     // largest patch, in rings around the folds
  Index FoldedBoundaryTriangles = 0; // left folded with all 3 vertices on the polygon (no
                                     // straight-line map with this boundary can unfold them)
  // Ear vertices moved off the polygon: a boundary vertex whose only triangle is (previous, it,
  // next) on the loop, placed where the polygon turns the wrong way, folds that triangle with
  // all three vertices fixed. It is moved to the chord's midpoint plus 0.1 chord length to the
  // side that orients the ear correctly, when the two new boundary segments cross no other; the
  // map's outline then differs from the target polygon there (sweep seed 167: 1 vertex, 0.1 mm).
  Index EarVerticesMoved = 0;
  Index PointsOutside = 0;     // surface vertices located outside D2' (round-off)
  double MaxOutsideDistance = 0;
  MapQuality Quality;          // of f against the 3D surface

  struct StageSeconds
  {
    double SurfaceFlow = 0, Triangulation = 0, TargetFlow = 0, Harmonic = 0, Locate = 0,
           Repair = 0, Quality = 0, Total = 0;
  } Seconds;
  struct StageMemoryMiB // resident memory of the same sub-stages (tubemapStageMemory.h)
  {
    StageMemory SurfaceFlow, Triangulation, TargetFlow, Harmonic, Locate, Repair, Quality;
  } Memory;
};

// The steps of section 5, each on plain data (the VTK step filters of Filters/Conformal wrap
// them one to one; MapSurfaceToTarget below is exactly their chain, so a pipeline of the step
// filters and the one-step filter compute the same map bit for bit):
//
//   1. phi1 = RicciFlowToRectangle(S1, loop, corners, SurfaceFlow)      (tubemapRicciFlow.h)
//   2. S2   = TriangulateTargetDomain(polygon, options)
//   3. phi2 = RicciFlowOfTarget(S2, TargetCornerPositions(loop, corners), TargetFlow)
//   4. D2'  = DeformTargetOntoRectangle(S2, phi2, D1 of the loop vertices, ...)
//   5. f    = ComposeSurfaceMap(S1, loop, polygon, phi1, S2, D2', sign1 * sign2, options)

// Step 2: the refined constrained Delaunay triangulation of the target polygon S2, with
// options.Triangulation and, when its MaxEdgeLength is 0, TargetEdgeFactor x the polygon's mean
// edge length. Throws what TriangulateTargetPolygon throws.
TargetTriangulation TriangulateTargetDomain(const Polyline2& targetPolygon,
  const SurfaceToTargetOptions& options = {}, const ProgressCallback& progress = nullptr);

// The corners of S2 for step 3: the loop positions of S1's corners (polygon vertex k is
// loop[k]). Throws when the corners are not four distinct loop vertices in loop order.
std::vector<Index> TargetCornerPositions(
  const std::vector<Index>& boundaryLoop, const std::vector<Index>& corners);

// Step 3: phi2, the Ricci flow of S2 onto its rectangle D2 (corners: TargetCornerPositions).
// Checks first that the target's boundary loop runs through the polygon vertices 0 .. n-1 in
// order with only the boundary Steiner points of each edge between them (n = polygonVertices).
// options.Name "surface" (the default) is renamed "target mesh" for the error messages.
RicciFlowResult RicciFlowOfTarget(const TargetTriangulation& target, Index polygonVertices,
  const std::vector<Index>& cornerPositions, const RicciFlowOptions& options = {},
  const ProgressCallback& progress = nullptr);

struct DeformedTarget
{
  Polyline2 Positions; // D2' per target vertex, inside D1's rectangle
  Index Folds = 0;     // folded triangles of D2' after the local repair (0 by Floater)
};

// Step 4: h^-1, S2's mesh moved from D2 (targetRectangle, per target vertex) onto D1's
// rectangle by the mean-value harmonic map: polygon vertex k is fixed at
// surfaceBoundaryRectangle[k] (= phi1(loop[k])), each boundary Steiner point at its parameter
// on the D1 segment of its edge. targetOrientationSign: phi2's OrientationSign. Throws when a
// split edge's ends do not lie on one side of D1 or the sizes disagree.
DeformedTarget DeformTargetOntoRectangle(const TargetTriangulation& target,
  const Polyline2& targetRectangle, int targetOrientationSign,
  const Polyline2& surfaceBoundaryRectangle, const SparseSolverFactory& solver = {});

struct SurfaceComposition
{
  Polyline2 Positions; // f per surface vertex
  int OrientationSign = 1;
  Index FoldedTrianglesBeforeRepair = 0, FoldedTriangles = 0, RepairedVertices = 0;
  Index FoldedAfterLocalRepair = 0;
  Index DegenerateTrianglesBeforeRepair = 0, DegenerateTriangles = 0; // see SurfaceToTargetMap
  int UntanglingPatches = 0, UntanglingRings = 0;
  Index FoldedBoundaryTriangles = 0;
  Index EarVerticesMoved = 0; // see SurfaceToTargetMap
  Index PointsOutside = 0;
  double MaxOutsideDistance = 0;
  MapQuality Quality;
  double LocateSeconds = 0, RepairSeconds = 0, QualitySeconds = 0;
  StageMemory LocateMemory, RepairMemory, QualityMemory;
};

// Step 5: f = phi2^-1 o h o phi1. Each surface vertex's D1 position (surfaceRectangle) is
// located in D2' (deformedTarget on targetMesh's triangles) and mapped by its barycentric
// coordinates to S2's plane (targetMesh's points); boundary vertex loop[k] goes to
// targetPolygon[k]. Folds are then repaired (RepairFolds, Untangling) and counted; with
// ThrowOnFolds a fold left is an error. orientationSign: phi1's sign x phi2's.
SurfaceComposition ComposeSurfaceMap(const TriMesh& surface,
  const std::vector<Index>& boundaryLoop, const Polyline2& targetPolygon,
  const Polyline2& surfaceRectangle, const TriMesh& targetMesh, const Polyline2& deformedTarget,
  int orientationSign, const SurfaceToTargetOptions& options = {});

// surface: S1; boundaryLoop: its boundary vertices in order; corners: 4 of them in loop order
// (see tubemapRicciFlow.h for which side is which); targetPolygon: S2's boundary, vertex k
// corresponding to boundaryLoop[k] (so the polygon's corners are the loop positions of the
// corners). progress receives fractions in [0, 1]. Returns the map f per surface vertex and the
// intermediate maps, counts and timings above.
SurfaceToTargetMap MapSurfaceToTarget(const TriMesh& surface, const std::vector<Index>& boundaryLoop,
  const std::vector<Index>& corners, const Polyline2& targetPolygon,
  const SurfaceToTargetOptions& options = {}, const ProgressCallback& progress = nullptr);
}

#endif
