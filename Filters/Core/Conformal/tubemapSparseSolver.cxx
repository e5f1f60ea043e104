// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSparseSolver.h"

#include <Eigen/SparseCholesky>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include "tubemapError.h"

#ifdef TUBEMAP_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <sstream>

namespace tubemap
{
namespace
{
// Eigen's simplicial Cholesky (LDLT or LLT) behind a reused AMD ordering.
template <typename EigenSolver, bool HasD>
class SimplicialSolver final : public SparseLinearSolver
{
public:
  bool LowerTriangleOnly() const override { return true; }
  void AnalyzePattern(const SparseMatrix& A) override
  {
    // The fill-reducing (AMD) ordering is computed for the first pattern of a given size and
    // kept for later ones while it stays good: the Ricci flow's edge flips change a few entries
    // per step. It is not always good: on the colon phantom (74k faces) 18k Ptolemy flips in one
    // Newton step made the old ordering's factor 15 times larger (1.0 -> 15.5 million entries,
    // 30 s per factorization instead of 0.1 s). So the symbolic factor's size is checked (it is
    // known right after the symbolic analysis, before any numeric work) and the ordering is
    // recomputed when it grew by more than FillGrowthLimit over the fresh ordering's factor.
    const bool sameSize = this->Permutation.size() == A.rows();
    if (sameSize)
    {
      this->Permute(A);
      this->Solver.analyzePattern(this->Permuted);
      const double fill = static_cast<double>(this->FactorNonZeros());
      const double expected = this->FreshFill * static_cast<double>(A.nonZeros()) /
        std::max<double>(1.0, static_cast<double>(this->FreshPatternNonZeros));
      if (fill <= FillGrowthLimit * expected)
      {
        return;
      }
    }
    // As in Eigen's SimplicialCholesky: the ordering's output is P^-1, the matrix factorized
    // is P A P^T.
    Eigen::AMDOrdering<int> amd;
    const SparseMatrix full = A.selfadjointView<Eigen::Lower>();
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    amd(full, inverse);
    this->Permutation = inverse.inverse();
    this->Permute(A);
    this->Solver.analyzePattern(this->Permuted);
    this->FreshFill = static_cast<double>(this->FactorNonZeros());
    this->FreshPatternNonZeros = A.nonZeros();
  }
  bool Factorize(const SparseMatrix& A) override
  {
    this->Permute(A);
    this->Solver.factorize(this->Permuted);
    if (this->Solver.info() != Eigen::Success)
    {
      return false;
    }
    if constexpr (HasD)
    {
      // SimplicialLDLT reports success on an indefinite or singular matrix; a zero or negative
      // pivot would make the Newton direction meaningless, so refuse it here.
      const Eigen::VectorXd d = this->Solver.vectorD();
      return d.size() == 0 || (d.allFinite() && d.minCoeff() > 0.0);
    }
    else
    {
      // SimplicialLLT fails on a non-positive pivot; a NaN entry slips through as a NaN factor.
      return this->Solver.matrixL().nestedExpression().coeffs().allFinite();
    }
  }
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const override
  {
    const Eigen::MatrixXd pb = this->Permutation * b;
    const Eigen::MatrixXd x = this->Solver.solve(pb);
    return this->Permutation.inverse() * x;
  }

private:
  static constexpr double FillGrowthLimit = 1.3;

  // Entries of L after analyzePattern (Eigen sizes L there, before the numeric factorization).
  Eigen::Index FactorNonZeros() const { return this->Solver.matrixL().nestedExpression().nonZeros(); }

  void Permute(const SparseMatrix& A)
  {
    this->Permuted.resize(A.rows(), A.cols());
    this->Permuted.selfadjointView<Eigen::Lower>() =
      A.selfadjointView<Eigen::Lower>().twistedBy(this->Permutation);
  }

  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Permutation;
  SparseMatrix Permuted;
  double FreshFill = 0;
  Eigen::Index FreshPatternNonZeros = 0;
  EigenSolver Solver;
};

using LDLTSolver = SimplicialSolver<
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>, true>;
using LLTSolver = SimplicialSolver<
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>, false>;

#ifdef TUBEMAP_HAVE_CHOLMOD
class CholmodSolver final : public SparseLinearSolver
{
public:
  explicit CholmodSolver(int ordering)
  {
    cholmod_common& c = this->Solver.cholmod();
    if (ordering >= 0)
    {
      // One method only: CHOLMOD then skips its AMD-vs-METIS comparison.
      c.nmethods = 1;
      c.method[0].ordering = ordering;
      c.postorder = 1;
    }
  }
  bool LowerTriangleOnly() const override { return true; }
  void AnalyzePattern(const SparseMatrix& A) override
  {
    this->Solver.analyzePattern(A);
    if (this->Solver.info() != Eigen::Success)
    {
      throw Error("CHOLMOD could not analyse the sparsity pattern (out of memory or a bad matrix)");
    }
  }
  bool Factorize(const SparseMatrix& A) override
  {
    // A NaN entry would give a NaN factor that CHOLMOD still calls positive definite.
    if (!Eigen::Map<const Eigen::VectorXd>(A.valuePtr(), A.nonZeros()).allFinite())
    {
      return false;
    }
    this->Solver.factorize(A);
    return this->Solver.info() == Eigen::Success;
  }
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const override { return this->Solver.solve(b); }

private:
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> Solver;
};
#endif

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

std::unique_ptr<SparseLinearSolver> MakeLLTSolver()
{
  return std::make_unique<LLTSolver>();
}

bool HaveCholmod()
{
#ifdef TUBEMAP_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

std::unique_ptr<SparseLinearSolver> MakeCholmodSolver(const std::string& ordering)
{
#ifdef TUBEMAP_HAVE_CHOLMOD
  if (ordering == "auto")
  {
    return std::make_unique<CholmodSolver>(-1);
  }
  if (ordering == "amd")
  {
    return std::make_unique<CholmodSolver>(CHOLMOD_AMD);
  }
  if (ordering == "metis")
  {
    return std::make_unique<CholmodSolver>(CHOLMOD_METIS);
  }
  throw Error("unknown CHOLMOD ordering '" + ordering + "'; use auto, amd or metis");
#else
  (void)ordering;
  throw Error("CHOLMOD is not available: TubeMap was built without SuiteSparse (libsuitesparse-dev)");
#endif
}

std::vector<std::string> SymmetricSolverNames()
{
  std::vector<std::string> names{ "ldlt", "llt" };
  if (HaveCholmod())
  {
    names.insert(names.end(), { "cholmod", "cholmod-amd", "cholmod-metis" });
  }
  return names;
}

SparseSolverFactory SymmetricSolverFactory(const std::string& name)
{
  if (name == "default")
  {
    return [] { return MakeDefaultSymmetricSolver(); };
  }
  if (name == "ldlt")
  {
    return [] { return MakeLDLTSolver(); };
  }
  if (name == "llt")
  {
    return [] { return MakeLLTSolver(); };
  }
  if (HaveCholmod() && (name == "cholmod" || name == "cholmod-amd" || name == "cholmod-metis"))
  {
    const std::string ordering = name == "cholmod" ? "auto" : name.substr(8);
    return [ordering] { return MakeCholmodSolver(ordering); };
  }
  std::ostringstream msg;
  msg << "unknown symmetric sparse solver '" << name << "'; this build offers default";
  for (const std::string& n : SymmetricSolverNames())
  {
    msg << ", " << n;
  }
  throw Error(msg.str());
}

std::unique_ptr<SparseLinearSolver> MakeDefaultSymmetricSolver()
{
#ifdef TUBEMAP_HAVE_CHOLMOD
  return MakeCholmodSolver("auto");
#else
  return MakeLDLTSolver();
#endif
}

std::unique_ptr<SparseLinearSolver> MakeLUSolver()
{
  return std::make_unique<LUSolver>();
}
}
