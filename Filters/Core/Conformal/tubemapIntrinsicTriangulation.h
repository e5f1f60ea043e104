// SPDX-License-Identifier: BSD-3-Clause
// An intrinsic triangulation with the vertex-scaling discrete conformal metric, kept Delaunay by
// Ptolemy edge flips (Gillespie, Springborn, Crane, "Discrete conformal equivalence of polyhedral
// surfaces", SIGGRAPH 2021; Springborn, "Ideal hyperbolic polyhedra and discrete
// uniformization", 2020).
//
// Metric: every edge ij of the current triangulation stores a base log length x0_ij; with the
// per-vertex log scale factors u, its length is l_ij = exp(x0_ij + (u_i + u_j) / 2) (Luo's
// vertex scaling). Its discrete conformal energy (Bobenko, Pinkall, Springborn 2015) is convex in
// u, has the angle defects as gradient and half the cotangent Laplacian as Hessian.
//
// Flips: an interior edge whose opposite angles sum to more than pi (tested with lengths only,
// so also for triangles that violate the triangle inequality) is replaced by the other diagonal
// with the Ptolemy length l_cd = (l_ad l_bc + l_bd l_ac) / l_ab. Ptolemy flips commute with vertex
// scaling, so x0 of the new edge is well defined, and they preserve the discrete conformal class.
// Vertices are never added or moved: the triangulation's vertices are exactly the input
// vertices. Two flips are refused (documented choice): one that would join two boundary vertices
// of the same straight side (the triangles between that edge and the side would have to become
// degenerate once the side straightens; sides are given as per-vertex bit masks, a corner
// belonging to its two sides), and one whose two opposite vertices coincide (a self-loop).
//
// Boundary edges (documented choice): a boundary edge cannot be flipped. When its opposite angle
// gets close to pi (above 0.8 pi = 144 degrees; the edge is then far from Delaunay in the doubled
// surface, where GSC would flip it across the boundary, and the triangle is about to degenerate)
// it can be split at its midpoint in the base metric (u = 0). Stewart's theorem makes that an
// exact refinement of the base piecewise-flat metric (the input surface, or its Ptolemy-flipped
// equivalent), so the surface being mapped does not change, only its discretization gets finer
// there: in practice at the one-face holes of a sliced tube, whose three edges must stretch over
// a whole side of the rectangle. The threshold is above the pi/2 of the doubled-surface Delaunay
// criterion so that well-shaped meshes (a quality CDT has no angle above 140 degrees) are never
// split: a split can make neighbouring edges non-Delaunay, and the Ptolemy flips that follow
// change the discrete conformal structure slightly. The new vertex is a boundary vertex of the
// same side with its own scale factor; the original vertices keep their indices 0 .. n-1 and new
// ones are appended.
//
// Degenerate triangles: lengths that violate the triangle inequality get angles (pi, 0, 0)
// (Bobenko-Pinkall-Springborn's extension), which keeps the energy convex and C^1; their
// cotangent weights are 0.
//
// Half-edges: triangle f owns half-edges 3f, 3f+1, 3f+2 in cyclic order; half-edge h starts at
// Origin(h); Twin(h) is -1 on the boundary.
#ifndef tubemapIntrinsicTriangulation_h
#define tubemapIntrinsicTriangulation_h

#include "tubemapDiskTopology.h"
#include "tubemapTypes.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace tubemap
{
class IntrinsicTriangulation
{
public:
  // Copies the connectivity of `mesh` (validated by `topology`) with x0 = log of the Euclidean
  // edge lengths. sideMask: per vertex, bit s set if the vertex lies on boundary side s (0 for
  // interior vertices); empty = every boundary vertex on one side. Throws tubemap::Error on a
  // zero-length or non-finite edge.
  IntrinsicTriangulation(const TriMesh& mesh, const DiskTopology& topology,
    const std::vector<unsigned char>& sideMask = {});

  Index VertexCount() const { return static_cast<Index>(this->BoundaryFlag.size()); }
  Index FaceCount() const { return static_cast<Index>(this->Origin.size() / 3); }
  Index HalfEdgeCount() const { return static_cast<Index>(this->Origin.size()); }
  static Index Next(Index h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static Index Prev(Index h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  Index OriginOf(Index h) const { return this->Origin[h]; }
  Index TargetOf(Index h) const { return this->Origin[Next(h)]; }
  Index TwinOf(Index h) const { return this->Twin[h]; }
  bool IsBoundaryVertex(Index v) const { return this->BoundaryFlag[v] != 0; }

  // Log length of half-edge h's edge for scale factors u (size VertexCount()).
  double LogLength(const Eigen::VectorXd& u, Index h) const
  {
    return this->LogLength0[h] + 0.5 * (u[this->Origin[h]] + u[this->Origin[Next(h)]]);
  }

  // Flips edges until every flippable interior edge is Delaunay for scale factors u. Returns the
  // number of flips. maxFlips bounds the work (floating-point ties near co-circular quads).
  // euclidean: the new edge gets the Euclidean length of the other diagonal of the unfolded
  // quad, an isometry of the piecewise-flat metric (the intrinsic Delaunay triangulation of
  // Bobenko and Springborn; used once on the input, where it makes the discrete conformal class
  // independent of how the input was triangulated). Otherwise Ptolemy lengths (the flow).
  Index FlipToDelaunay(const Eigen::VectorXd& u, Index maxFlips, bool euclidean = false);

  // Splits every boundary edge whose opposite angle exceeds 0.8 pi (while fewer than maxSplits
  // splits were made over the object's life). u grows by one entry per new vertex (the mean of
  // the split edge's end values). Returns the number of splits; call FlipToDelaunay after.
  Index SplitObtuseBoundaryEdges(Eigen::VectorXd& u, Index maxSplits);

  // Side mask of vertex v (bit s: on boundary side s).
  unsigned SideMaskOf(Index v) const { return this->SideMask[v]; }
  Index SplitCount() const { return this->Splits; }

  // True if the interior edge of half-edge h is Delaunay (opposite angles sum <= pi + tol).
  bool IsDelaunay(const Eigen::VectorXd& u, Index h) const;

  // Angles for scale factors u: Angle[h] is the corner angle of h's triangle at Origin(h), and
  // Cot[h] the cotangent of the angle opposite h's edge (0 for a degenerate triangle).
  // Returns the number of degenerate triangles (lengths violating the triangle inequality).
  Index ComputeAngles(const Eigen::VectorXd& u, std::vector<double>& angle,
    std::vector<double>* cot = nullptr) const;

  // Per-triangle part of the discrete conformal energy,
  //   e_f(u) = 2 (sum_a theta_a x_a + sum_a Lobachevsky(theta_a)) - pi (u_a + u_b + u_c),
  // whose sum plus sum_i Theta_i u_i (target angle sums) is the convex energy with gradient
  // Theta_i - (angle sum at i). TriangleEnergies fills e_f(u) from angles already computed by
  // ComputeAngles; TriangleEnergyDifference returns sum_f (e_f(u1) - energy0[f]) with
  // compensated summation, so that differences far below the total survive.
  void TriangleEnergies(const Eigen::VectorXd& u, const std::vector<double>& angle,
    std::vector<double>& energy) const;
  double TriangleEnergyDifference(
    const std::vector<double>& energy0, const Eigen::VectorXd& u1) const;

  // Isometric layout of the (flat) metric in the plane by breadth-first unfolding from triangle
  // `seedFace`: each triangle is placed from its edge shared with an already-placed triangle.
  // Triangles come out counter-clockwise. Returns a position per vertex.
  // Stability (documented choice): every half-edge carries its direction angle, obtained by
  // adding corner angles along the unfolding, and a new vertex is placed from that angle and
  // the edge length, never from the direction of the already-placed positions. Deriving the
  // direction from positions (pos[q] - pos[p]) feeds position errors back into directions and
  // amplifies them geometrically along a long strip: on phantom seed 2 (a 1.5 m colon, 750
  // rings) a residual holonomy of 1e-9 grew to boundary errors of 1e-4 of the width; with
  // angles the errors only add up (linear in the unfolding depth).
  Polyline2 Layout(const Eigen::VectorXd& u, Index seedFace = 0) const;

  // Threads for the per-triangle loops (default 2, <= 0: all cores).
  void SetThreads(int threads) { this->Threads = threads; }

  // Milnor's Lobachevsky function, -int_0^x log|2 sin t| dt (pi-periodic, odd).
  static double Lobachevsky(double x);

private:
  void Flip(const Eigen::VectorXd& u, Index h, bool euclidean = false);
  double TriangleEnergy(const Eigen::VectorXd& u, Index f, const double* cornerAngles) const;
  void SplitBoundaryEdge(Eigen::VectorXd& u, Index h, double t);
  Index Splits = 0;
  int Threads = 2;

  std::vector<Index> Origin;
  std::vector<Index> Twin;
  std::vector<double> LogLength0;
  std::vector<char> BoundaryFlag;
  std::vector<unsigned char> SideMask;
};
}

#endif
