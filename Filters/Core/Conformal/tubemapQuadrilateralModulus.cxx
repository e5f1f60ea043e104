// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapQuadrilateralModulus.h"

#include "tubemapDiskTopology.h"
#include "tubemapError.h"

namespace tubemap
{
QuadrilateralModulusResult HarmonicQuadrilateralModulus(const TriMesh& mesh,
  const std::vector<Index>& boundaryLoop, const std::vector<Index>& corners,
  const SparseSolverFactory& solver)
{
  const std::string what = "surface";
  const DiskTopology topo = BuildDiskTopology(mesh, what);
  CheckBoundaryLoop(mesh, topo, boundaryLoop, what);
  const std::vector<Index> cpos = CornerPositionsInLoop(boundaryLoop, corners, what);
  const Index nv = topo.VertexCount;
  const Index nb = static_cast<Index>(boundaryLoop.size());
  // Dirichlet values: side 1 (c1 -> c2) = 1, side 3 (c3 -> c0) = 0, corners included.
  std::vector<int> dirichlet(nv, -1);
  for (Index k = cpos[1];; k = (k + 1) % nb)
  {
    dirichlet[boundaryLoop[k]] = 1;
    if (k == cpos[2])
    {
      break;
    }
  }
  for (Index k = cpos[3];; k = (k + 1) % nb)
  {
    dirichlet[boundaryLoop[k]] = 0;
    if (k == cpos[0])
    {
      break;
    }
  }
  // Cotangent of the angle opposite each half-edge.
  std::vector<double> cot(3 * topo.FaceCount);
  for (Index f = 0; f < topo.FaceCount; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      // Half-edge 3f+k goes t[k] -> t[k+1]; the opposite corner is t[k+2].
      const Vec3 o = mesh.Points[t[(k + 2) % 3]];
      const Vec3 a = mesh.Points[t[k]] - o;
      const Vec3 b = mesh.Points[t[(k + 1) % 3]] - o;
      const double cross = a.cross(b).norm();
      if (!(cross > 0.0))
      {
        throw Error(what + " triangle " + std::to_string(f) + " is degenerate (zero area)");
      }
      cot[3 * f + k] = a.dot(b) / cross;
    }
  }
  std::vector<Index> freeIndex(nv, -1);
  Index nfree = 0;
  for (Index v = 0; v < nv; ++v)
  {
    if (dirichlet[v] < 0)
    {
      freeIndex[v] = nfree++;
    }
  }
  QuadrilateralModulusResult result;
  result.Potential = Eigen::VectorXd::Zero(nv);
  for (Index v = 0; v < nv; ++v)
  {
    if (dirichlet[v] >= 0)
    {
      result.Potential[v] = dirichlet[v];
    }
  }
  if (nfree > 0)
  {
    std::vector<Eigen::Triplet<double, int>> trip;
    trip.reserve(3 * 3 * topo.FaceCount);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nfree, 1);
    for (Index h = 0; h < 3 * topo.FaceCount; ++h)
    {
      const double w = 0.5 * cot[h];
      const Index a = DiskTopology::Origin(mesh, h), b = DiskTopology::Target(mesh, h);
      const Index fa = freeIndex[a], fb = freeIndex[b];
      if (fa >= 0)
      {
        trip.emplace_back(static_cast<int>(fa), static_cast<int>(fa), w);
      }
      if (fb >= 0)
      {
        trip.emplace_back(static_cast<int>(fb), static_cast<int>(fb), w);
      }
      if (fa >= 0 && fb >= 0)
      {
        trip.emplace_back(static_cast<int>(std::max(fa, fb)), static_cast<int>(std::min(fa, fb)), -w);
      }
      else if (fa >= 0)
      {
        rhs(fa, 0) += w * dirichlet[b];
      }
      else if (fb >= 0)
      {
        rhs(fb, 0) += w * dirichlet[a];
      }
    }
    SparseMatrix L(static_cast<int>(nfree), static_cast<int>(nfree));
    L.setFromTriplets(trip.begin(), trip.end());
    std::unique_ptr<SparseLinearSolver> s = solver ? solver() : MakeDefaultSymmetricSolver();
    if (!s->LowerTriangleOnly())
    {
      SparseMatrix full = L.selfadjointView<Eigen::Lower>();
      L = full;
    }
    s->AnalyzePattern(L);
    if (!s->Factorize(L))
    {
      throw Error("quadrilateral modulus: the Laplacian could not be factorized");
    }
    const Eigen::MatrixXd x = s->Solve(rhs);
    for (Index v = 0; v < nv; ++v)
    {
      if (freeIndex[v] >= 0)
      {
        result.Potential[v] = x(freeIndex[v], 0);
      }
    }
  }
  double energy = 0.0;
  for (Index h = 0; h < 3 * topo.FaceCount; ++h)
  {
    const double du = result.Potential[DiskTopology::Origin(mesh, h)] -
      result.Potential[DiskTopology::Target(mesh, h)];
    energy += 0.5 * cot[h] * du * du;
  }
  result.Modulus = energy;
  return result;
}
}
