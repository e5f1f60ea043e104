// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSparseSolver.h"

#include <Eigen/SparseCholesky>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include "tubemapError.h"

#ifdef TUBEMAP_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#include <dlfcn.h>
#endif

#include <algorithm>
#include <limits>
#include <utility>
#include <sstream>

namespace tubemap
{
namespace
{
// An Eigen simplicial solver whose symbolic factor size can be read after analyzePattern: Eigen
// sizes L there, but matrixL() asserts that the numeric factorization has run (that assertion
// aborted the solver's unit tests in the assertion-enabled sanitizer build).
template <typename EigenSolver>
class SymbolicSizedSolver final : public EigenSolver
{
public:
  Eigen::Index FactorNonZeros() const { return this->m_matrix.nonZeros(); }
};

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
  Eigen::Index FactorNonZeros() const { return this->Solver.FactorNonZeros(); }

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
  SymbolicSizedSolver<EigenSolver> Solver;
};

using LDLTSolver = SimplicialSolver<
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>, true>;
using LLTSolver = SimplicialSolver<
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>, false>;

#ifdef TUBEMAP_HAVE_CHOLMOD
// A process-wide integer setting of a library that CHOLMOD uses, read and written through
// functions looked up at run time (nothing links against those libraries): set to Value for the
// scope of a CHOLMOD call and restored after, so the caller's own setting is left as it was.
class ScopedRuntimeSetting
{
public:
  struct Functions
  {
    int (*Get)() = nullptr;
    void (*Set)(int) = nullptr;
  };
  static Functions Lookup(const char* getName, const char* setName)
  {
    Functions f;
    f.Get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, getName));
    f.Set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, setName));
    return f;
  }
  ScopedRuntimeSetting(const Functions& f, int value)
  {
    if (f.Get && f.Set)
    {
      this->Saved = f.Get();
      if (this->Saved != value)
      {
        this->Set = f.Set;
        f.Set(value);
      }
    }
  }
  ~ScopedRuntimeSetting()
  {
    if (this->Set)
    {
      this->Set(this->Saved);
    }
  }
  ScopedRuntimeSetting(const ScopedRuntimeSetting&) = delete;
  ScopedRuntimeSetting& operator=(const ScopedRuntimeSetting&) = delete;

private:
  void (*Set)(int) = nullptr; // set only when the value was changed
  int Saved = 0;
};

// CHOLMOD's supernodal kernels call the system BLAS. When that is OpenBLAS (Debian's
// libopenblas0-pthread), its threads are set to one for the duration of a CHOLMOD call: with two
// threads the 1.62M-face flow took 34 s of CPU instead of 20.6 s (its threads spin) and threaded
// BLAS sums need not be reproducible bit for bit. The caller's own BLAS threads (numpy in the
// same Python process) are restored after.
const ScopedRuntimeSetting::Functions& OpenBlasThreads()
{
  static const auto f =
    ScopedRuntimeSetting::Lookup("openblas_get_num_threads", "openblas_set_num_threads");
  return f;
}

// CHOLMOD's supernodal kernels (Debian's libcholmod3) run OpenMP regions with a fixed team of 4
// threads: on 2 cores shared with other work the team's barriers made a factorization at 436k
// faces take 6.3 s of wall time instead of 3.7 s with one thread. OpenMP's dynamic adjustment
// (omp_set_dynamic, a per-thread setting) is switched on for the duration of a CHOLMOD call and
// restored after: the runtime then sizes each team to the idle cores. Those regions only zero,
// scatter and assemble disjoint entries, so the factor does not depend on the team size.
const ScopedRuntimeSetting::Functions& OpenMPDynamic()
{
  static const auto f = ScopedRuntimeSetting::Lookup("omp_get_dynamic", "omp_set_dynamic");
  return f;
}

class CholmodSolver final : public SparseLinearSolver
{
public:
  CholmodSolver(int ordering, Eigen::Index supernodalMinimumRows)
    : SupernodalMinimumRows(supernodalMinimumRows)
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
    // Simplicial below SupernodalMinimumRows (see the header): CHOLMOD's supernodal numeric
    // factorization opens an OpenMP region per supernode, which at 49k rows cost more than the
    // arithmetic (0.13-0.23 s per factorization against 0.04-0.07 s simplicial, issue 21).
    this->Solver.setMode(A.rows() < this->SupernodalMinimumRows ? Eigen::CholmodSimplicialLLt
                                                                : Eigen::CholmodSupernodalLLt);
    const ScopedRuntimeSetting blas(OpenBlasThreads(), 1);
    const ScopedRuntimeSetting omp(OpenMPDynamic(), 1);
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
    const ScopedRuntimeSetting blas(OpenBlasThreads(), 1);
    const ScopedRuntimeSetting omp(OpenMPDynamic(), 1);
    this->Solver.factorize(A);
    return this->Solver.info() == Eigen::Success;
  }
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const override
  {
    const ScopedRuntimeSetting blas(OpenBlasThreads(), 1);
    return this->Solver.solve(b);
  }

private:
  Eigen::Index SupernodalMinimumRows;
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> Solver;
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

namespace
{
// Keeps the factor of an earlier matrix and solves later ones (same size) by conjugate
// gradients preconditioned with it; refactors (analysis + numeric) when CG needs more than
// MaxIterations or breaks down. Newton's Hessians change little between steps, so most steps
// cost a few triangular solves instead of a factorization.
class ReusingSolver final : public SparseLinearSolver
{
public:
  explicit ReusingSolver(SparseSolverFactory inner)
    : Inner(std::move(inner))
  {
  }
  bool LowerTriangleOnly() const override { return true; }
  void AnalyzePattern(const SparseMatrix& A) override
  {
    if (!this->Factor || this->FactorSize != A.rows())
    {
      this->Factor.reset();
    }
  }
  bool Factorize(const SparseMatrix& A) override
  {
    if (!Eigen::Map<const Eigen::VectorXd>(A.valuePtr(), A.nonZeros()).allFinite())
    {
      return false;
    }
    this->Current = A.selfadjointView<Eigen::Lower>();
    if (this->Factor && this->FactorSize == A.rows())
    {
      this->Fresh = false;
      return true;
    }
    return this->Refactor(A);
  }
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const override
  {
    Eigen::MatrixXd x = this->Factor->Solve(b);
    if (this->Fresh)
    {
      return x;
    }
    bool ok = true;
    for (Eigen::Index c = 0; c < b.cols() && ok; ++c)
    {
      ok = this->Pcg(b.col(c), x.col(c));
    }
    if (ok)
    {
      return x;
    }
    // CG failed: factor the current matrix (logically const: the result does not change).
    auto* self = const_cast<ReusingSolver*>(this);
    const SparseMatrix lower = this->Current.triangularView<Eigen::Lower>();
    if (!self->Refactor(lower))
    {
      return Eigen::MatrixXd::Constant(b.rows(), b.cols(), std::numeric_limits<double>::quiet_NaN());
    }
    return this->Factor->Solve(b);
  }

private:
  static constexpr int MaxIterations = 25;
  static constexpr double RelativeTolerance = 1e-13;

  bool Refactor(const SparseMatrix& lower)
  {
    this->Factor = this->Inner();
    this->Factor->AnalyzePattern(lower);
    this->FactorSize = lower.rows();
    this->Fresh = this->Factor->Factorize(lower);
    if (!this->Fresh)
    {
      this->Factor.reset();
    }
    return this->Fresh;
  }

  bool Pcg(const Eigen::VectorXd& b, Eigen::Ref<Eigen::VectorXd> x) const
  {
    const double bn = b.norm();
    if (bn == 0)
    {
      x.setZero();
      return true;
    }
    Eigen::VectorXd r = b - this->Current * x;
    Eigen::VectorXd z = this->Factor->Solve(r);
    Eigen::VectorXd p = z;
    double rz = r.dot(z);
    for (int it = 0; it < MaxIterations; ++it)
    {
      if (r.norm() <= RelativeTolerance * bn)
      {
        return true;
      }
      const Eigen::VectorXd ap = this->Current * p;
      const double pap = p.dot(ap);
      if (!(pap > 0) || !(rz > 0))
      {
        return false;
      }
      const double alpha = rz / pap;
      x += alpha * p;
      r -= alpha * ap;
      z = this->Factor->Solve(r);
      const double rzNew = r.dot(z);
      p = z + (rzNew / rz) * p;
      rz = rzNew;
    }
    return r.norm() <= RelativeTolerance * bn;
  }

  SparseSolverFactory Inner;
  std::unique_ptr<SparseLinearSolver> Factor;
  Eigen::Index FactorSize = -1;
  bool Fresh = false;
  SparseMatrix Current; // full symmetric
};
}

std::unique_ptr<SparseLinearSolver> MakeReusingSolver(SparseSolverFactory inner)
{
  return std::make_unique<ReusingSolver>(std::move(inner));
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

std::unique_ptr<SparseLinearSolver> MakeCholmodSolver(
  const std::string& ordering, Eigen::Index supernodalMinimumRows)
{
#ifdef TUBEMAP_HAVE_CHOLMOD
  if (ordering == "auto")
  {
    return std::make_unique<CholmodSolver>(-1, supernodalMinimumRows);
  }
  if (ordering == "amd")
  {
    return std::make_unique<CholmodSolver>(CHOLMOD_AMD, supernodalMinimumRows);
  }
  if (ordering == "metis")
  {
    return std::make_unique<CholmodSolver>(CHOLMOD_METIS, supernodalMinimumRows);
  }
  throw Error("unknown CHOLMOD ordering '" + ordering + "'; use auto, amd or metis");
#else
  (void)ordering;
  (void)supernodalMinimumRows;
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
  if (name.size() > 4 && name.compare(name.size() - 4, 4, "-pcg") == 0)
  {
    SparseSolverFactory inner = SymmetricSolverFactory(name.substr(0, name.size() - 4));
    return [inner] { return MakeReusingSolver(inner); };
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

std::string DefaultSymmetricSolverName()
{
  // CHOLMOD where compiled in (a third less CPU at 1.62M faces with OpenBLAS, a tie below; see
  // the header), else Eigen's LDLT.
  return HaveCholmod() ? "cholmod" : "ldlt";
}

std::unique_ptr<SparseLinearSolver> MakeDefaultSymmetricSolver()
{
  return SymmetricSolverFactory(DefaultSymmetricSolverName())();
}

std::unique_ptr<SparseLinearSolver> MakeLUSolver()
{
  return std::make_unique<LUSolver>();
}

void WithSingleThreadedBlas(const std::function<void()>& work)
{
#ifdef TUBEMAP_HAVE_CHOLMOD
  const ScopedRuntimeSetting blas(OpenBlasThreads(), 1);
#endif
  work();
}
}
