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

// CHOLMOD (SuiteSparse) supernodal Cholesky, through Eigen::CholmodSupernodalLLT, lower triangle
// only. Compiled in only when CMake found CHOLMOD (TUBEMAP_HAVE_CHOLMOD, private to the core);
// HaveCholmod() says whether it was. The ordering is CHOLMOD's own, computed again at every
// AnalyzePattern (it is fast: a few percent of one factorization):
//   "auto"  CHOLMOD's default (AMD, and METIS as well when AMD's fill is high; the smaller wins),
//   "amd"   AMD only,
//   "metis" METIS nested dissection only (CHOLMOD's partition module must have METIS).
// Factorize() returns false on a matrix that is not positive definite (CHOLMOD's "minor" pivot)
// or has a non-finite entry. Threads: CHOLMOD's supernodal kernels call the system BLAS (the
// reference BLAS on the CI image: one thread).
// Throws tubemap::Error when CHOLMOD is not compiled in or the ordering name is unknown.
bool HaveCholmod();
std::unique_ptr<SparseLinearSolver> MakeCholmodSolver(const std::string& ordering = "auto");

// Experimental (issue #9's 1.5M-face target): wraps `inner` (an SPD solver factory) so that the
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

// The recommended symmetric solver for the Ricci flow's Hessian (cotangent Laplacian with one
// gauge vertex fixed, SPD): CHOLMOD supernodal ("cholmod") when compiled in, else
// MakeLDLTSolver(). Measured with Testing/Benchmarks/benchmark_solvers on the colon phantom S1
// (sliced disk; 10 Newton iterations, 9 factorizations, 7 pattern analyses; Ricci flow seconds,
// 2 threads, on the shared 2-core machine while another build ran, so +-30 %):
//   faces     ldlt    llt   cholmod  cholmod-amd  cholmod-metis   peak RSS (all within 10 %)
//   27k       1.08   1.12     0.81       1.22         1.90          29 MiB
//   109k      3.91   3.88     3.77       4.15         7.30         104 MiB
//   436k     22.8   17.6     13.7       18.4         32.9          380-440 MiB
// The moduli H/W agree to 7e-13 (relative) between all five. CHOLMOD's own choice ("auto") was
// AMD at every size (same moduli as cholmod-amd to the last digit); METIS gives a factor of the
// same size here but its ordering costs 3 s per analysis at 436k. With the reference BLAS the
// supernodal factorization is 1.4-1.7 times faster than Eigen's simplicial one at 436k; an
// optimized BLAS (OpenBLAS) would widen that.
// NOTE: tubemapRicciFlow.cxx and tubemapQuadrilateralModulus.cxx still fall back to
// MakeLDLTSolver() when no factory is given; switching them to this function is the Conformal
// part's one-line change.
std::unique_ptr<SparseLinearSolver> MakeDefaultSymmetricSolver();

// Eigen::SparseLU with COLAMD ordering: general square matrices (the non-symmetric mean-value
// harmonic maps), full matrix.
std::unique_ptr<SparseLinearSolver> MakeLUSolver();
}

#endif
