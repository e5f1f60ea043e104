// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSparseSolver.h"

#include <Eigen/SparseCholesky>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

namespace tubemap
{
namespace
{
class LDLTSolver final : public SparseLinearSolver
{
public:
  bool LowerTriangleOnly() const override { return true; }
  void AnalyzePattern(const SparseMatrix& A) override
  {
    // The fill-reducing (AMD) ordering is computed for the first pattern of a given size and
    // kept for later ones: the Ricci flow's edge flips change a few entries per step, and
    // reordering costs more than the little extra fill.
    if (this->Permutation.size() != A.rows())
    {
      // As in Eigen's SimplicialCholesky: the ordering's output is P^-1, the matrix factorized
      // is P A P^T.
      Eigen::AMDOrdering<int> amd;
      const SparseMatrix full = A.selfadjointView<Eigen::Lower>();
      Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
      amd(full, inverse);
      this->Permutation = inverse.inverse();
    }
    this->Permute(A);
    this->Solver.analyzePattern(this->Permuted);
  }
  bool Factorize(const SparseMatrix& A) override
  {
    this->Permute(A);
    this->Solver.factorize(this->Permuted);
    if (this->Solver.info() != Eigen::Success)
    {
      return false;
    }
    // SimplicialLDLT reports success on an indefinite or singular matrix; a zero or negative
    // pivot would make the Newton direction meaningless, so refuse it here.
    const Eigen::VectorXd d = this->Solver.vectorD();
    return d.size() == 0 || (d.allFinite() && d.minCoeff() > 0.0);
  }
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const override
  {
    const Eigen::MatrixXd pb = this->Permutation * b;
    const Eigen::MatrixXd x = this->Solver.solve(pb);
    return this->Permutation.inverse() * x;
  }

private:
  void Permute(const SparseMatrix& A)
  {
    this->Permuted.resize(A.rows(), A.cols());
    this->Permuted.selfadjointView<Eigen::Lower>() =
      A.selfadjointView<Eigen::Lower>().twistedBy(this->Permutation);
  }

  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Permutation;
  SparseMatrix Permuted;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> Solver;
};

class LUSolver final : public SparseLinearSolver
{
public:
  bool LowerTriangleOnly() const override { return false; }
  void AnalyzePattern(const SparseMatrix& A) override { this->Solver.analyzePattern(A); }
  bool Factorize(const SparseMatrix& A) override
  {
    this->Solver.factorize(A);
    return this->Solver.info() == Eigen::Success;
  }
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const override
  {
    // SparseLU::solve is not const in Eigen 3.4.
    return const_cast<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>&>(this->Solver)
      .solve(b);
  }

private:
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> Solver;
};
}

std::unique_ptr<SparseLinearSolver> MakeLDLTSolver()
{
  return std::make_unique<LDLTSolver>();
}

std::unique_ptr<SparseLinearSolver> MakeLUSolver()
{
  return std::make_unique<LUSolver>();
}
}
