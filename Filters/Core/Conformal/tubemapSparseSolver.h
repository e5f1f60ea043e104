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
// gauge vertex fixed, SPD): MakeLDLTSolver(), CHOLMOD or not, because CHOLMOD did not win clearly.
// Measured with Testing/Benchmarks/benchmark_solvers on the colon phantom S1 (the sliced disk;
// 10-11 Newton iterations, 9-10 factorizations, 7-8 pattern analyses), Ricci flow seconds, 2
// threads, shared 2-core machine, reference BLAS:
//   faces     ldlt    llt   cholmod  cholmod-amd  cholmod-metis  ldlt-pcg  peak RSS (within 10 %)
//   27k*      1.08   1.12     0.81       1.22         1.90           -       29 MiB
//   109k*     3.91   3.88     3.77       4.15         7.30           -      104 MiB
//   436k*    22.8   17.6     13.7       18.4         32.9            -      380-440 MiB
//   436k        -      -     16.4         -             -          15.3     397-441 MiB
//   1.62M     110.9     -    110.7         -             -            -      1445-1480 MiB
// (* while another build ran: +-30 %; the 1.62M pair ran alone, one after the other: factorize
// 78.4 s ldlt / 82.6 s cholmod for 10 factorizations, analyse 14.5 / 10.1 s for 8.)
// The moduli H/W agree to 1.1e-12 (relative) between all solvers at every size. CHOLMOD's own
// choice ("auto") was AMD at every size (bit-identical moduli to cholmod-amd); METIS costs 3 s
// per analysis at 436k for no smaller factor. The factor of this long strip grows like n * w
// (w = vertices around the tube), so one factorization goes 0.16 s -> 1 s -> 8 s from 109k to
// 436k to 1.62M faces: the Ricci flow, not the solver choice, is what misses the 1.5M target.
// An optimized BLAS (OpenBLAS) may make CHOLMOD's supernodal kernels win; not measured.
std::unique_ptr<SparseLinearSolver> MakeDefaultSymmetricSolver();

// Eigen::SparseLU with COLAMD ordering: general square matrices (the non-symmetric mean-value
// harmonic maps), full matrix.
std::unique_ptr<SparseLinearSolver> MakeLUSolver();
}

#endif
