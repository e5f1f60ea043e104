// SPDX-License-Identifier: BSD-3-Clause
// Conformal modulus of a quadrilateral surface from a harmonic function: the independent check
// of the Ricci flow's rectangle (its H / W).
//
// With the corner convention of tubemapRicciFlow.h (side 0 = c0->c1 bottom, side 1 right,
// side 2 top, side 3 left), solve Laplace's equation with the cotangent weights of the input
// mesh for u = 0 on side 3, u = 1 on side 1 and natural (Neumann) conditions on sides 0 and 2.
// On the rectangle [0, W] x [0, H] that u is x / W and its Dirichlet energy is
//   int |grad u|^2 = H / W,
// the modulus (the capacity of the quadrilateral between its short sides, the reciprocal of
// the extremal length). Cotangent weights are those of the linear finite element (valid for
// obtuse triangles as well), so the discrete energy is an upper bound that converges under
// refinement.
#ifndef tubemapQuadrilateralModulus_h
#define tubemapQuadrilateralModulus_h

#include "tubemapSparseSolver.h"
#include "tubemapTypes.h"

#include <Eigen/Core>

#include <vector>

namespace tubemap
{
struct QuadrilateralModulusResult
{
  double Modulus = 0;        // int |grad u|^2 = H / W
  Eigen::VectorXd Potential; // u per vertex
};

// mesh: a disk (3D or 2D). boundaryLoop, corners: as for RicciFlowToRectangle. Throws
// tubemap::Error on invalid input (see tubemapDiskTopology.h) or a degenerate triangle.
QuadrilateralModulusResult HarmonicQuadrilateralModulus(const TriMesh& mesh,
  const std::vector<Index>& boundaryLoop, const std::vector<Index>& corners,
  const SparseSolverFactory& solver = {});
}

#endif
