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
#include <string>
#include <vector>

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

// Eigen::SimplicialLLT (Cholesky without the diagonal D) with the same AMD ordering and reuse
// rule as MakeLDLTSolver. Offered for comparison (benchmark_solvers); about as fast as LDLT.
std::unique_ptr<SparseLinearSolver> MakeLLTSolver();

// CHOLMOD (SuiteSparse) Cholesky LL', through Eigen::CholmodDecomposition, lower triangle only:
// supernodal from supernodalMinimumRows rows, simplicial below (issue 21: at 49k rows, the sliced
// 100k colon, Debian's CHOLMOD 3.0.14 spent more in the OpenMP regions it opens per supernode
// than in arithmetic: 0.13-0.23 s per factorization against 0.04-0.07 s simplicial; at 218k rows
// simplicial was still no slower under load, so the switch sits at 100k rows, measured on the
// shared machine only). During each CHOLMOD call OpenMP's dynamic team sizing is on (see the
// .cxx). Compiled in only when CMake found CHOLMOD (TUBEMAP_HAVE_CHOLMOD, private to the core);
// HaveCholmod() says whether it was. The ordering is CHOLMOD's own, computed again at every
// AnalyzePattern (it is fast: a few percent of one factorization):
//   "auto"  CHOLMOD's default (AMD, and METIS as well when AMD's fill is high; the smaller wins),
//   "amd"   AMD only,
//   "metis" METIS nested dissection only (CHOLMOD's partition module must have METIS).
// Factorize() returns false on a matrix that is not positive definite (CHOLMOD's "minor" pivot)
// or has a non-finite entry. Threads: CHOLMOD's supernodal kernels call the system BLAS
// (OpenBLAS on the CI image, scripts/setup.sh), held to one thread during each call.
// Throws tubemap::Error when CHOLMOD is not compiled in or the ordering name is unknown.
bool HaveCholmod();
constexpr Eigen::Index CholmodSupernodalMinimumRows = 100000;
std::unique_ptr<SparseLinearSolver> MakeCholmodSolver(const std::string& ordering = "auto",
  Eigen::Index supernodalMinimumRows = CholmodSupernodalMinimumRows);

// Experimental, superseded by RicciFlowOptions::ReuseFactorization (which decides per Newton
// step when an old factor is good enough): wraps `inner` (an SPD solver factory) so that the
// first Factorize factors and later ones of the same size do not: Solve then runs conjugate
// gradients on the current matrix, preconditioned by the kept factor, to a relative residual of
// 1e-13, and refactors (analysis + numeric) the current matrix when CG needs more than 25
// iterations or breaks down (non-positive curvature). AnalyzePattern is deferred the same way.
// Caveat: Factorize cannot detect an indefinite matrix until Solve; Solve then returns NaN
// if the fresh factorization fails too, which makes the caller's step fail.
std::unique_ptr<SparseLinearSolver> MakeReusingSolver(SparseSolverFactory inner);

// Symmetric positive definite solvers by name, for options, the CLI and benchmarks:
//   "ldlt"   MakeLDLTSolver()          (always)
//   "llt"    MakeLLTSolver()           (always)
//   "cholmod", "cholmod-amd", "cholmod-metis"   MakeCholmodSolver("auto" / "amd" / "metis")
//            (only when HaveCholmod())
//   "default" MakeDefaultSymmetricSolver()
//   NAME-pcg  MakeReusingSolver(SymmetricSolverFactory(NAME)), e.g. "cholmod-pcg" (not listed
//            by SymmetricSolverNames)
// SymmetricSolverNames() lists the names this build offers (without "default"), in that order.
// SymmetricSolverFactory throws tubemap::Error naming the unknown (or not compiled-in) solver and
// the names that are available.
std::vector<std::string> SymmetricSolverNames();
SparseSolverFactory SymmetricSolverFactory(const std::string& name);
// The name "default" stands for in this build: "cholmod" where compiled in, else "ldlt".
std::string DefaultSymmetricSolverName();

// The recommended symmetric solver for the Ricci flow's Hessian (cotangent Laplacian with one
// gauge vertex fixed, SPD), and the default of RicciFlowOptions and the annulus modulus:
// MakeCholmodSolver("auto") when CHOLMOD is compiled in, else MakeLDLTSolver(). CHOLMOD calls
// the system BLAS with one thread (see the .cxx). Measured with Testing/Benchmarks/
// benchmark_solvers on the colon phantom S1 (the sliced disk), Ricci flow with the stale-factor
// inexact Newton (3 factorizations, 3 analyses, ~35 CG iterations at 1.62M), 2 threads, CPU
// seconds of the child (user + system; the 2-core machine was shared, load 6-9, so wall times
// were about twice these), 2026-12-15, OpenBLAS 0.3.21 (libopenblas0-pthread):
//   faces     ldlt    cholmod   (peak RSS within 5 %)
//   27k       0.18     0.20      26-30 MiB
//   109k      1.09     1.11      106-109 MiB
//   436k      5.56     5.12      400 MiB
//   1.62M    31.6     21.5       1405 MiB cholmod, 1458 MiB ldlt
// At 1.62M: factorize 9.1 s wall for 3 (cholmod) vs 26.4 s (ldlt), analyse 2.7 vs 9.7 s. The
// moduli agree to 1e-12 (relative) between the solvers. With OpenBLAS on 2 threads, CHOLMOD
// took 34 s of CPU at 1.62M (spinning threads), hence the one thread. With the reference BLAS
// (before OpenBLAS was installed; fresh factorization every step) the two tied at 1.62M (110.9 s
// ldlt, 110.7 s cholmod wall, 10 factorizations each). METIS ("cholmod-metis") costs 3 s per
// analysis at 436k for a factor only about 15 % cheaper. Since issue 21 (2026-12-25) CHOLMOD is
// simplicial below CholmodSupernodalMinimumRows and runs its OpenMP regions with dynamic teams,
// and the flow needs fewer factorizations: the table above is history (see the Conformal README).
std::unique_ptr<SparseLinearSolver> MakeDefaultSymmetricSolver();

// Eigen::SparseLU with COLAMD ordering: general square matrices (the non-symmetric mean-value
// harmonic maps), full matrix.
std::unique_ptr<SparseLinearSolver> MakeLUSolver();

// Runs work() with the system BLAS (OpenBLAS, when loaded) held to one thread throughout and
// restored after, for solvers used on two threads at once: each CHOLMOD call sets one thread and
// restores the caller's count after, and two threads restoring it in turn could let the other's
// call run threaded (threaded BLAS sums need not be reproducible bit for bit).
void WithSingleThreadedBlas(const std::function<void()>& work);
}

#endif
