// SPDX-License-Identifier: BSD-3-Clause
// Discrete Ricci flow of a triangulated disk onto a rectangle (paper section 5.1: phi1: S1 -> D1
// and phi2: S2 -> D2).
//
// Input triangulation (documented choice): the input is first made intrinsically Delaunay by
// isometric (Euclidean) flips, so the discrete conformal class does not depend on how the surface
// was triangulated. Ptolemy flips of a non-Delaunay input would change the metric by O(1) per
// quad; on a sheared quad mesh that biased the modulus by 0.2 % at every resolution (measured
// against the cotangent capacity, tubemapQuadrilateralModulus.h).
//
// Metric (documented choice): Luo's vertex-scaling discrete conformal metric,
// l_ij = exp((u_i + u_j) / 2) l0_ij, whose energy is convex with the cotangent Laplacian as Hessian
// (Bobenko, Pinkall, Springborn 2015); during the flow the triangulation is kept intrinsically
// Delaunay by Ptolemy flips (Gillespie, Springborn, Crane 2021; see
// tubemapIntrinsicTriangulation.h). Degeneracy is handled three ways: (1) a triangle whose lengths
// violate the triangle inequality gets angles (pi, 0, 0), the convex C^1 extension of the energy;
// (2) boundary edges, which cannot be flipped, are split (exactly, in the base metric) when their
// opposite angle is near pi close to convergence, and the flow continues; (3) the Newton system is
// damped (Levenberg-Marquardt, mu * (diag + 1e-3 mean diag)) and the step capped at 2 in u when a
// full step fails, because degenerate triangles make the Hessian nearly singular.
// Newton's method: a full step is taken when it halves the maximum curvature error; otherwise a
// backtracking (Armijo) line search on the energy decides (once the predicted decrease is below
// the energy's round-off, the maximum curvature error decides instead). The symbolic
// factorization is reused between steps: the pattern keeps every vertex pair seen so far and is
// analysed again only when a flip creates a new pair or a split adds a vertex (the AMD ordering
// is kept too, see tubemapSparseSolver.h). Inexact Newton (ReuseFactorization, default on): every
// undamped step is first solved by conjugate gradients on the current Hessian preconditioned by
// the last factorization (the Hessian changes little between steps, or in a few rows only after
// a split), to a linear residual of 0.1 times the curvature error; a fresh factorization is made
// when CG needs more than 12 iterations. On the 1.62M-face phantom that took 10 factorizations
// down to 2 (28 CG iterations in 6 solves), with the same map to ~1e-12 (TestRicciFlowPhantom).
// Step length: an undamped Newton step longer than 2 in u is first tried whole on a copy
// flipped to Delaunay for the new metric, and taken if that lowers the max curvature error
// without new degenerate triangles (once refused, not tried again); otherwise it is capped
// (below) and backtracked. On the 100k colon: 7 -> 5 Newton steps, 4 -> 1 factorizations.
// Gauge: u of vertex 0 stays 0. The per-triangle loops
// (angles, energies, Delaunay tests) run on Threads threads.
//
// Targets: curvature pi/2 (an interior angle of pi/2) at the four corners, 0 at every other
// boundary vertex (straight sides) and interior vertex; they satisfy Gauss-Bonnet (sum 2 pi).
//
// Layout of D1 (documented convention): corner c0 at (0, 0), c1 at (W, 0), c2 at (W, H), c3 at
// (0, H). Side 0 (c0 -> c1 along the boundary loop) is the bottom, side 1 the right, side 2 the
// top, side 3 the left. For a sliced tube pass the corners so that sides 0 and 2 are the two
// copies of the cut path and sides 1 and 3 the two end holes: the strip then runs left to right
// (paper Figure 9), W is its length and the conformal modulus H / W is small (paper Figure 10).
// The rectangle is scaled so that its area W * H equals the surface's area (the scale is
// otherwise arbitrary). Boundary vertices are projected onto the exact rectangle sides; the
// distance moved (relative to W) is reported as SideResidual (about the curvature tolerance).
//
// Orientation: if the boundary loop runs with the mesh on its left (counter-clockwise, the
// mesh's own orientation), triangles come out counter-clockwise (OrientationSign +1); if the
// loop runs the other way the map is mirrored so the corners still land as above, and triangles
// come out clockwise (OrientationSign -1).
//
// Original connectivity: vertices are never added, so every input vertex gets a UV. The
// intrinsic (flipped) triangulation lays out without folds, but an original triangle whose edges
// were flipped away can fold in UV (it happens near the one-face holes of a sliced tube, where
// the conformal factor varies enormously). Those folds are counted (FoldedTrianglesBeforeRepair)
// and repaired: first locally (tubemapFoldRepair.h), then, if that fails, by a mean-value
// harmonic map that keeps the UVs of all unfolded stars (linear precision) and is a bijection onto
// the rectangle (Floater). FoldedTriangles is what is left (0 unless repair is disabled).
//
// Failure modes (tubemap::Error): not a disk, a bad boundary loop or corners (see
// tubemapDiskTopology.h), a zero-length edge, a non-corner boundary vertex with a single
// triangle (its angle could only reach pi by degenerating), no convergence to Tolerance within
// MaxIterations (the message gives the residual and iteration count), a failed line search, or a
// layout whose sides are not straight (which is what a triangle left degenerate at convergence,
// reported in DegenerateTriangles, can cause; the boundary splits normally prevent it).
#ifndef tubemapRicciFlow_h
#define tubemapRicciFlow_h

#include "tubemapError.h"
#include "tubemapSparseSolver.h"
#include "tubemapTypes.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tubemap
{
struct RicciFlowOptions
{
  double Tolerance = 1e-9;  // max |K_i - target_i| at convergence, radians
  int MaxIterations = 200;  // Newton iterations
  bool DelaunayFlips = true; // intrinsic Ptolemy flips (off: fixed triangulation, extended energy)
  bool RepairFolds = true;  // repair folded original triangles in UV (see above)
  SparseSolverFactory Solver; // symmetric solver; empty = MakeDefaultSymmetricSolver()
  int Threads = 2;            // for the per-triangle loops; <= 0: all cores
  bool PtolemyOnInput = false; // flip the input with Ptolemy lengths too (not isometric; see .h)
  std::string Name = "surface"; // names the mesh in error messages
  bool BoundarySplits = true;  // split nearly degenerate boundary triangles (see
                               // tubemapIntrinsicTriangulation.h); off: accept degenerate ones
  bool ReuseFactorization = true; // near the solution, precondition CG with the last
                                  // factorization instead of factoring again (see above)
};

struct RicciFlowResult
{
  Polyline2 UV;       // per input vertex, in the rectangle [0, Width] x [0, Height]
  double Width = 0;   // length of the bottom/top sides
  double Height = 0;  // length of the left/right sides
  double Modulus = 0; // Height / Width
  Eigen::VectorXd LogScale; // final u per vertex (the metric is exp(u/2) times the input's, up to flips)
  int Iterations = 0;
  double CurvatureResidual = 0; // max |K - target| at exit
  Index IntrinsicFlips = 0;     // total Ptolemy flips
  Index DegenerateTriangles = 0; // intrinsic triangles with an angle of pi at convergence
  Index AddedVertices = 0;      // boundary-edge splits (not in the output)
  Index PatternAnalyses = 0;    // symbolic factorizations
  Index Factorizations = 0;     // numeric factorizations
  Index StaleFactorSolves = 0;  // Newton steps solved by CG preconditioned by an old factor
  Index StaleFactorFailures = 0; // ... that did not converge (a factorization followed)
  Index CGIterations = 0;       // total CG iterations of those solves
  double SideResidual = 0;      // max snap distance of boundary vertices, relative to Width
  int OrientationSign = 1;      // +1: triangles counter-clockwise in UV, -1: clockwise
  Index FoldedTrianglesBeforeRepair = 0;
  Index FoldedTriangles = 0;
  Index RepairedVertices = 0;
  bool UsedHarmonicRepair = false;
  double Seconds = 0;           // total
  double FactorizeSeconds = 0;  // numeric factorizations
  double AnalyzeSeconds = 0;    // symbolic factorizations
  double StaleFactorSeconds = 0; // CG solves with an old factor (successful or not)
  double FlipSeconds = 0;       // Delaunay flips (input and flow)
  double LineSearchSeconds = 0; // trial steps (angles, energies)
  double LayoutSeconds = 0;     // layout, snapping and fold repair
  int SplitRounds = 0;          // rounds of boundary splits

  // One record per Newton iteration (for profiling and tests).
  struct Iteration
  {
    double Residual = 0;   // max |K - target| before the step
    Index Flips = 0;       // Delaunay flips before the step
    Index Splits = 0;      // boundary splits before the step
    int Factorizations = 0; // numeric factorizations for the step (damping retries)
    int CGIterations = 0;   // CG iterations, when the step was solved with an old factor
    double Step = 0;       // accepted step length t (the direction is the Newton one)
    double Damping = 0;    // Levenberg-Marquardt mu of the accepted step
    Index Degenerate = 0;  // degenerate triangles before the step
    double Seconds = 0;    // wall time of the iteration (flips, assembly, solves, line search)
  };
  std::vector<Iteration> Trace;
};

// Target curvatures: pi/2 at the corners, 0 elsewhere. isBoundary has one flag per vertex.
// Throws tubemap::Error unless there are exactly 4 distinct corners, all boundary vertices.
std::vector<double> RectangleTargetCurvatures(
  const std::vector<char>& isBoundary, const std::vector<Index>& corners);

// Maps the disk `mesh` (3D, or 2D with z = 0) conformally onto a rectangle. boundaryLoop: the
// mesh's boundary vertices in order (either direction). corners: 4 vertex ids on the loop, in
// loop order. progress receives fractions in [0, 1].
RicciFlowResult RicciFlowToRectangle(const TriMesh& mesh, const std::vector<Index>& boundaryLoop,
  const std::vector<Index>& corners, const RicciFlowOptions& options = {},
  const ProgressCallback& progress = nullptr);
}

#endif
