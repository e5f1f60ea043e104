// SPDX-License-Identifier: BSD-3-Clause
// A small interface over sparse direct solvers, so that the conformal code can swap Eigen's
// SimplicialLDLT for another factorization (CHOLMOD, PARDISO, ...) without touching the
// algorithms.
//
// The Newton iterations of the Ricci flow keep one sparsity pattern for many steps: callers run
// AnalyzePattern() once per pattern (ordering + symbolic factorization, the expensive part) and
// Factorize() once per step (numeric factorization only).
#ifndef tubemapSparseSolver_h
#define tubemapSparseSolver_h

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <functional>
#include <memory>

namespace tubemap
{
// Column-major, int indices: the format every Eigen sparse solver accepts without a copy.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseLinearSolver
{
public:
  virtual ~SparseLinearSolver() = default;

  // True if the solver reads only the lower triangle (symmetric solvers); the caller may then
  // assemble the lower triangle only.
  virtual bool LowerTriangleOnly() const = 0;

  // Ordering and symbolic analysis of A's pattern. Call again whenever the pattern changes.
  virtual void AnalyzePattern(const SparseMatrix& A) = 0;

  // Numeric factorization of A (same pattern as the last AnalyzePattern). Returns false when the
  // matrix is numerically singular or (for LDLT) not positive definite enough; never throws.
  virtual bool Factorize(const SparseMatrix& A) = 0;

  // Solves A x = b with the last successful factorization (b may have several columns).
  virtual Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const = 0;
};

using SparseSolverFactory = std::function<std::unique_ptr<SparseLinearSolver>()>;

// Eigen::SimplicialLDLT with an AMD ordering: symmetric positive definite matrices, lower
// triangle only. The ordering is computed on the first AnalyzePattern of a given size and reused
// for later patterns of that size as long as the symbolic factor stays within 1.3 times the
// size a fresh ordering gave (scaled by the pattern's size); beyond that it is recomputed
// (documented choice, see the .cxx: a stale ordering once made the phantom's factor 15 times
// larger). The default for the Ricci flow and the annulus modulus.
std::unique_ptr<SparseLinearSolver> MakeLDLTSolver();

// Eigen::SparseLU with COLAMD ordering: general square matrices (the non-symmetric mean-value
// harmonic maps), full matrix.
std::unique_ptr<SparseLinearSolver> MakeLUSolver();
}

#endif
