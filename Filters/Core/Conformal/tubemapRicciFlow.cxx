// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapRicciFlow.h"

#include "tubemapConstants.h"
#include "tubemapDiskTopology.h"
#include "tubemapFoldRepair.h"
#include "tubemapHarmonicMap.h"
#include "tubemapIntrinsicTriangulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace tubemap
{
namespace
{
// Stale-factor inexact Newton (see the Newton loop): tried at every undamped step once a factor
// exists; CG stops at ForcingFactor times the curvature error (relative residual of the linear
// system), and gives up after StaleFactorMaxCG iterations (one CG iteration costs about a seventh
// of a factorization at 220k vertices).
constexpr double ForcingFactor = 0.1;
// Boundary splits are looked for once the max curvature error is below SplitResidual: the angles
// are then close to final (splitting for transient angles would refine where nothing
// degenerates), and the Newton steps that recover from a split overlap the last steps of the
// flow. With 1e-6 the splits came after convergence and cost 3-4 extra steps per round (1.62M
// phantom: 10 -> 9 steps; its 210k-vertex target domain: 19 -> 14).
constexpr double SplitResidual = 1e-2;
constexpr int StaleFactorMaxCG = 12;
// Largest undamped Newton step (max |du|) tried whole before the capped line search; e^10 in
// the lengths keeps the trial's exp() of log-length differences far from overflow.
constexpr double FullStepLimit = 20.0;

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

// Lower-triangular Hessian with a fixed pattern; entries found by binary search in the CSC
// columns, so assembly writes values in place (no triplets, no sort).
class HessianPattern
{
public:
  SparseMatrix H;
  std::vector<int> HalfEdgeEntry; // per half-edge: value index of (max, min), -1 if pinned
  std::vector<int> DiagonalEntry;

  // Pattern of the current edges, plus (when the size is unchanged) every entry of the previous
  // pattern: edges flipped away stay as explicit zeros, so flipping back needs no new analysis.
  // Built column by column (counting sort, then a sort and unique per column): Eigen's
  // setFromTriplets took 17 % of the flow on the 100k colon (issue 21).
  void Build(const IntrinsicTriangulation& it, Index pinned)
  {
    const Index nv = it.VertexCount();
    const Index nh = it.HalfEdgeCount();
    const bool keepOld = this->H.rows() == nv;
    std::vector<int> start(nv + 1, 0);
    for (Index v = 0; v < nv; ++v)
    {
      ++start[v + 1]; // the diagonal
    }
    for (Index h = 0; h < nh; ++h)
    {
      const Index a = it.OriginOf(h), b = it.TargetOf(h);
      if (a != pinned && b != pinned && a != b)
      {
        ++start[std::min(a, b) + 1];
      }
    }
    if (keepOld)
    {
      const int* outer = this->H.outerIndexPtr();
      for (Index c = 0; c < nv; ++c)
      {
        start[c + 1] += outer[c + 1] - outer[c];
      }
    }
    for (Index c = 0; c < nv; ++c)
    {
      start[c + 1] += start[c];
    }
    std::vector<int> rows(static_cast<std::size_t>(start[nv]));
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (Index v = 0; v < nv; ++v)
    {
      rows[fill[v]++] = static_cast<int>(v);
    }
    for (Index h = 0; h < nh; ++h)
    {
      const Index a = it.OriginOf(h), b = it.TargetOf(h);
      if (a != pinned && b != pinned && a != b)
      {
        rows[fill[std::min(a, b)]++] = static_cast<int>(std::max(a, b));
      }
    }
    if (keepOld)
    {
      const int* outer = this->H.outerIndexPtr();
      const int* inner = this->H.innerIndexPtr();
      for (Index c = 0; c < nv; ++c)
      {
        for (int e = outer[c]; e < outer[c + 1]; ++e)
        {
          rows[fill[c]++] = inner[e];
        }
      }
    }
    // Sort and deduplicate each column in place, compacting towards the front.
    int nnz = 0;
    std::vector<int> outer(nv + 1, 0);
    for (Index c = 0; c < nv; ++c)
    {
      int* b = rows.data() + start[c];
      int* e = rows.data() + start[c + 1];
      std::sort(b, e);
      e = std::unique(b, e);
      outer[c] = nnz;
      for (int* p = b; p != e; ++p)
      {
        rows[nnz++] = *p;
      }
    }
    outer[nv] = nnz;
    this->H = SparseMatrix(static_cast<int>(nv), static_cast<int>(nv));
    this->H.resizeNonZeros(nnz);
    std::copy(outer.begin(), outer.end(), this->H.outerIndexPtr());
    std::copy(rows.begin(), rows.begin() + nnz, this->H.innerIndexPtr());
    std::fill(this->H.valuePtr(), this->H.valuePtr() + nnz, 0.0);
    this->DiagonalEntry.resize(nv);
    for (Index v = 0; v < nv; ++v)
    {
      this->DiagonalEntry[v] = this->Find(v, v);
    }
    this->UpdateEntries(it, pinned);
  }

  // Re-finds every half-edge's entry after flips; false if a pair is missing from the pattern.
  bool UpdateEntries(const IntrinsicTriangulation& it, Index pinned)
  {
    this->HalfEdgeEntry.resize(it.HalfEdgeCount());
    for (Index h = 0; h < it.HalfEdgeCount(); ++h)
    {
      const Index a = it.OriginOf(h), b = it.TargetOf(h);
      if (a == pinned || b == pinned || a == b)
      {
        this->HalfEdgeEntry[h] = -1;
        continue;
      }
      const int e = this->Find(std::max(a, b), std::min(a, b));
      if (e < 0)
      {
        return false;
      }
      this->HalfEdgeEntry[h] = e;
    }
    return true;
  }

private:
  int Find(Index row, Index col) const
  {
    const int* outer = this->H.outerIndexPtr();
    const int* inner = this->H.innerIndexPtr();
    const int* begin = inner + outer[col];
    const int* end = inner + outer[col + 1];
    const int* it = std::lower_bound(begin, end, static_cast<int>(row));
    if (it == end || *it != row)
    {
      return -1;
    }
    return static_cast<int>(it - inner);
  }
};

// Conjugate gradients on A x = b (A: lower triangle of an SPD matrix of size n), preconditioned
// by the factorization of an earlier Newton matrix of size n0 <= n (the Ricci flow's Hessians of
// consecutive steps differ by a little everywhere, or a lot in a few rows after a boundary split:
// either way the preconditioned matrix is close to the identity plus a low-rank term) and by the
// diagonal for the rows the factor does not have (vertices added by splits since). Stops when
// ||b - A x|| <= relTol ||b||. Returns the iterations used, or -1 when CG broke down or did not
// converge within maxIterations.
int StaleFactorCG(const SparseMatrix& lower, const SparseLinearSolver& factor, Index n0,
  const Eigen::VectorXd& b, double relTol, int maxIterations, Eigen::VectorXd& x)
{
  const Index n = lower.rows();
  const auto A = lower.selfadjointView<Eigen::Lower>();
  Eigen::VectorXd tailDiag;
  if (n > n0)
  {
    tailDiag = lower.diagonal().tail(n - n0);
    if (!(tailDiag.minCoeff() > 0.0))
    {
      return -1;
    }
  }
  auto precondition = [&](const Eigen::VectorXd& r) {
    Eigen::VectorXd z(n);
    z.head(n0) = factor.Solve(r.head(n0)).col(0);
    if (n > n0)
    {
      z.tail(n - n0) = r.tail(n - n0).cwiseQuotient(tailDiag);
    }
    return z;
  };
  const double bn = b.norm();
  x = Eigen::VectorXd::Zero(n);
  if (bn == 0.0)
  {
    return 0;
  }
  Eigen::VectorXd r = b;
  Eigen::VectorXd z = precondition(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  for (int it = 1; it <= maxIterations; ++it)
  {
    const Eigen::VectorXd ap = A * p;
    const double pap = p.dot(ap);
    if (!(pap > 0.0) || !(rz > 0.0))
    {
      return -1;
    }
    const double alpha = rz / pap;
    x += alpha * p;
    r -= alpha * ap;
    if (!(r.norm() > relTol * bn))
    {
      return x.allFinite() ? it : -1;
    }
    z = precondition(r);
    const double rzNew = r.dot(z);
    p = z + (rzNew / rz) * p;
    rz = rzNew;
  }
  return -1;
}
}

std::vector<double> RectangleTargetCurvatures(
  const std::vector<char>& isBoundary, const std::vector<Index>& corners)
{
  if (corners.size() != 4)
  {
    throw Error("a rectangle needs exactly 4 corners, got " + std::to_string(corners.size()));
  }
  std::vector<double> target(isBoundary.size(), 0.0);
  for (int c = 0; c < 4; ++c)
  {
    const Index v = corners[c];
    if (v < 0 || v >= static_cast<Index>(isBoundary.size()))
    {
      throw Error("corner " + std::to_string(c) + " is vertex " + std::to_string(v) +
        ", outside the mesh");
    }
    if (!isBoundary[v])
    {
      throw Error("corner " + std::to_string(c) + " (vertex " + std::to_string(v) +
        ") is not a boundary vertex");
    }
    if (target[v] != 0.0)
    {
      throw Error("corner vertex " + std::to_string(v) + " is given twice");
    }
    target[v] = 0.5 * Pi;
  }
  return target;
}

RicciFlowResult RicciFlowToRectangle(const TriMesh& mesh, const std::vector<Index>& boundaryLoop,
  const std::vector<Index>& corners, const RicciFlowOptions& options,
  const ProgressCallback& progress)
{
  const double tStart = Now();
  RicciFlowResult result;
  const std::string what = options.Name;
  const DiskTopology topo = BuildDiskTopology(mesh, what);
  const int loopDirection = CheckBoundaryLoop(mesh, topo, boundaryLoop, what);
  const std::vector<Index> cornerPos = CornerPositionsInLoop(boundaryLoop, corners, what);
  const std::vector<double> targetK = RectangleTargetCurvatures(topo.IsBoundary, corners);
  if (!(options.Tolerance > 0.0) || options.MaxIterations < 1)
  {
    throw Error("Ricci flow: the tolerance must be > 0 and MaxIterations >= 1");
  }
  const Index nv = topo.VertexCount;
  for (Index v = 0; v < nv; ++v)
  {
    const Index degree = topo.VertexFacesStart[v + 1] - topo.VertexFacesStart[v];
    if (topo.IsBoundary[v] && degree == 1 && targetK[v] == 0.0)
    {
      throw Error(what + " boundary vertex " + std::to_string(v) +
        " belongs to a single triangle, so its angle cannot become pi (a straight side) "
        "without the triangle degenerating; split that triangle first");
    }
  }

  std::vector<unsigned char> sideMask(nv, 0);
  {
    const Index nb = static_cast<Index>(boundaryLoop.size());
    for (int s = 0; s < 4; ++s)
    {
      for (Index k = cornerPos[s];; k = (k + 1) % nb)
      {
        sideMask[boundaryLoop[k]] |= static_cast<unsigned char>(1u << s);
        if (k == cornerPos[(s + 1) % 4])
        {
          break;
        }
      }
    }
  }
  IntrinsicTriangulation it(mesh, topo, sideMask);
  it.SetThreads(options.Threads);
  Eigen::VectorXd theta(nv); // target angle sums
  for (Index v = 0; v < nv; ++v)
  {
    theta[v] = (topo.IsBoundary[v] ? Pi : 2.0 * Pi) - targetK[v];
  }
  const Index pinned = 0;
  const Index maxFlips = 50 * it.HalfEdgeCount() + 1000;
  const Index maxSplits = std::max<Index>(64, nv / 10);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd g(nv), gTrial(nv);
  std::vector<double> angle, cot, angleTrial, faceEnergy;

  auto gradient = [&](const Eigen::VectorXd& uu, Eigen::VectorXd& gg, std::vector<double>& ang,
                    std::vector<double>* cots) {
    const Index degenerate = it.ComputeAngles(uu, ang, cots);
    gg = theta;
    for (Index h = 0; h < it.HalfEdgeCount(); ++h)
    {
      gg[it.OriginOf(h)] -= ang[h];
    }
    return degenerate;
  };

  HessianPattern pattern;
  std::unique_ptr<SparseLinearSolver> solver =
    options.Solver ? options.Solver() : MakeDefaultSymmetricSolver();
  bool analyzed = false;       // pattern.H matches the current triangulation
  bool solverAnalyzed = false; // the solver's symbolic factorization matches pattern.H
  bool haveFactor = false;     // the solver holds a numeric factorization (of size factorSize)
  Index factorSize = 0;
  bool patternStale = true;
  bool fullTrials = true;     // whole Newton steps beyond the cap may be tried (see below)
  double damping = 0.0;
  int splitRounds = 0;
  double firstResidual = -1.0;
  double reported = 0.0; // progress fraction reported so far
  Index degenerate = 0;
  int iter = 0;
  for (;; ++iter)
  {
    RicciFlowResult::Iteration rec;
    const double tIteration = Now();
    if (options.DelaunayFlips)
    {
      const double tf = Now();
      // The first pass, on the input metric, flips isometrically (intrinsic Delaunay
      // triangulation); later passes use Ptolemy flips (discrete conformal equivalence).
      const Index flips = it.FlipToDelaunay(u, maxFlips, iter == 0 && !options.PtolemyOnInput);
      result.IntrinsicFlips += flips;
      result.FlipSeconds += Now() - tf;
      rec.Flips = flips;
      patternStale = patternStale || flips > 0;
    }
    const Index nvi = it.VertexCount();
    degenerate = gradient(u, g, angle, &cot);
    const double residual = g.cwiseAbs().maxCoeff();
    result.CurvatureResidual = residual;
    if (!std::isfinite(residual))
    {
      throw Error("Ricci flow: non-finite curvature at iteration " + std::to_string(iter));
    }
    if (firstResidual < 0)
    {
      firstResidual = std::max(residual, 10 * options.Tolerance);
    }
    if (residual <= std::max(options.Tolerance, SplitResidual) && splitRounds < 8 &&
      options.DelaunayFlips && options.BoundarySplits)
    {
      // Nearly converged in this triangulation (the angles are close to final). Boundary edges
      // whose opposite angle is close to pi (tubemapIntrinsicTriangulation.h) are split, and the
      // flow continues from here; a few rounds settle it. Splitting only near convergence (SplitResidual)
      // avoids refining for transient angles.
      const Index splits = it.SplitObtuseBoundaryEdges(u, maxSplits);
      if (splits > 0)
      {
        ++splitRounds;
        ++result.SplitRounds;
        rec.Residual = residual;
        rec.Splits = splits;
        rec.Degenerate = degenerate;
        rec.Seconds = Now() - tIteration;
        result.Trace.push_back(rec);
        const Index old = theta.size();
        theta.conservativeResize(it.VertexCount());
        for (Index v = old; v < it.VertexCount(); ++v)
        {
          theta[v] = Pi; // a boundary vertex on a straight side
        }
        analyzed = false;
        continue;
      }
      splitRounds = 8;
    }
    if (residual <= options.Tolerance)
    {
      break;
    }
    if (iter >= options.MaxIterations)
    {
      std::ostringstream msg;
      msg << "Ricci flow did not converge: max curvature error " << residual << " after "
          << iter << " iterations (tolerance " << options.Tolerance << ")";
      throw Error(msg.str());
    }
    // Never backwards: a boundary split raises the residual again (to about 0.6).
    reported = std::max(reported,
      0.9 * std::clamp(std::log(firstResidual / residual) /
            std::log(firstResidual / options.Tolerance), 0.0, 1.0));
    ReportProgress(progress, reported);

    // Hessian: half the cotangent Laplacian of the current triangulation.
    if (!analyzed || (patternStale && !pattern.UpdateEntries(it, pinned)))
    {
      pattern.Build(it, pinned);
      analyzed = true;
      solverAnalyzed = false; // analysed only when a factorization is needed (below)
    }
    patternStale = false;
    double* val = pattern.H.valuePtr();
    std::fill(val, val + pattern.H.nonZeros(), 0.0);
    for (Index h = 0; h < it.HalfEdgeCount(); ++h)
    {
      const double w = 0.5 * cot[h];
      const Index a = it.OriginOf(h), b = it.TargetOf(h);
      if (pattern.HalfEdgeEntry[h] >= 0)
      {
        val[pattern.HalfEdgeEntry[h]] -= w;
      }
      if (a != pinned)
      {
        val[pattern.DiagonalEntry[a]] += w;
      }
      if (b != pinned)
      {
        val[pattern.DiagonalEntry[b]] += w;
      }
    }
    val[pattern.DiagonalEntry[pinned]] = 1.0;
    // The undamped Hessian's diagonal; damping adds mu * (diag + delta) (Levenberg-Marquardt),
    // which keeps steps finite when degenerate triangles make the Hessian nearly singular.
    std::vector<double> diag(nvi);
    double meanDiag = 0.0;
    for (Index v = 0; v < nvi; ++v)
    {
      diag[v] = val[pattern.DiagonalEntry[v]];
      meanDiag += std::abs(diag[v]);
    }
    meanDiag /= nvi;
    const double delta = 1e-3 * meanDiag + 1e-300;
    Eigen::MatrixXd rhs = -g;
    rhs(pinned, 0) = 0.0;
    const double energyNoise = 1e-13 * static_cast<double>(it.FaceCount()) + 1e-300;
    Eigen::VectorXd uTrial(nvi), d(nvi);
    bool haveEnergy = false;
    bool accepted = false;
    rec.Residual = residual;
    rec.Degenerate = degenerate;
    const double tls = Now();
    double tFactor = 0.0;
    double tTrialFlips = 0.0; // counted in FlipSeconds, not in LineSearchSeconds
    // The Newton matrix changes little from step to step (and a boundary split changes it in a
    // few rows only), so the last factorization preconditions CG on the current one instead of
    // a new factorization (inexact Newton: the linear residual is at most ForcingFactor times the
    // curvature error, so convergence stays fast). A fresh factorization is made when CG does not
    // converge within StaleFactorMaxCG iterations or when the step needs damping. Tried at every
    // step (issue 21), not only after full steps and splits as before: the capped first steps
    // of the 1.62M phantom converged in 3-6 CG iterations too (5 -> 2 factorizations, 27.6 ->
    // 20.1 s CPU for the flow; 4 -> 2 on the 109k phantom, 5 -> 2 at 436k).
    bool tryStaleFactor = options.ReuseFactorization && haveFactor && nvi >= factorSize;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt)
    {
      for (Index v = 0; v < nvi; ++v)
      {
        val[pattern.DiagonalEntry[v]] = diag[v] + (v == pinned ? 0.0 : damping * (diag[v] + delta));
      }
      if (tryStaleFactor && damping == 0.0)
      {
        const double t0 = Now();
        const int cg = StaleFactorCG(pattern.H, *solver, factorSize, rhs.col(0),
          std::clamp(ForcingFactor * residual, 1e-14, 1e-2), StaleFactorMaxCG, d);
        result.StaleFactorSeconds += Now() - t0;
        tFactor += Now() - t0;
        tryStaleFactor = false; // once per step: if this direction fails, factor afresh
        if (cg < 0)
        {
          ++result.StaleFactorFailures;
          continue;
        }
        ++result.StaleFactorSolves;
        result.CGIterations += cg;
        rec.CGIterations = cg;
      }
      else
      {
        double t0 = Now();
        if (!solverAnalyzed)
        {
          solver->AnalyzePattern(pattern.H);
          result.AnalyzeSeconds += Now() - t0;
          ++result.PatternAnalyses;
          solverAnalyzed = true;
        }
        t0 = Now();
        const bool factored = solver->Factorize(pattern.H);
        result.FactorizeSeconds += Now() - t0;
        tFactor += Now() - t0;
        ++result.Factorizations;
        ++rec.Factorizations;
        haveFactor = factored;
        factorSize = nvi;
        if (!factored)
        {
          damping = std::max(10.0 * damping, 1e-6);
          continue;
        }
        d = solver->Solve(rhs).col(0);
      }
      d[pinned] = 0.0;
      const double slope = g.dot(d);
      if (!d.allFinite() || !(slope < 0.0))
      {
        damping = std::max(10.0 * damping, 1e-6);
        continue;
      }
      // Short backtracking on the convex energy of the current triangulation; if it needs more
      // than a few halvings, the quadratic model is poor: damp more and re-solve.
      // Cap the step: where triangles are degenerate the energy is linear in u (zero Hessian)
      // and Newton steps are unbounded; 2 in u is a factor e in the lengths.
      const double maxStep = d.cwiseAbs().maxCoeff();
      const double tCap = std::min(1.0, 2.0 / maxStep);
      if (fullTrials && tCap < 1.0 && damping == 0.0 && maxStep <= FullStepLimit &&
        options.DelaunayFlips)
      {
        // But first the whole undamped Newton step, on a copy flipped to Delaunay for the new
        // metric: it is taken when, so flipped, it lowers the max curvature error and makes no
        // triangle degenerate. From u = 0 the sliced colon's first step is 9 in u at the
        // one-face holes; the cap cut it into four short steps with a fresh factorization each
        // (issue 21: 7 -> 5 Newton steps, 4 -> 1 factorizations on the 100k colon). Judged
        // before the flips it misled: on the 1.62M phantom it lowered the error there, but
        // after the flips the error was higher, 3 triangles degenerate, 10 steps instead of 8.
        // Once refused it is not tried again (a refusal costs a copy, the flips and the angles).
        // The trial's flips are bounded by the half-edge count (the colon's took 604 for 290k
        // half-edges, the phantom's 89k for 4.9M): a step that needs more is refused, so a wild
        // step cannot spend the flow's whole flip budget (caps of 8 instead of 2 in u made the
        // 436k phantom flow run for minutes).
        uTrial = u + d;
        IntrinsicTriangulation trial = it;
        const double tf = Now();
        const Index trialFlipLimit = trial.HalfEdgeCount();
        const Index trialFlips = trial.FlipToDelaunay(uTrial, trialFlipLimit, false);
        tTrialFlips = Now() - tf;
        result.FlipSeconds += tTrialFlips;
        Index trialDegenerate = degenerate + 1;
        if (trialFlips < trialFlipLimit)
        {
          trialDegenerate = trial.ComputeAngles(uTrial, angleTrial, nullptr);
          gTrial = theta;
          for (Index h = 0; h < trial.HalfEdgeCount(); ++h)
          {
            gTrial[trial.OriginOf(h)] -= angleTrial[h];
          }
        }
        if (trialDegenerate <= degenerate && gTrial.cwiseAbs().maxCoeff() < residual)
        {
          it = std::move(trial);
          result.IntrinsicFlips += trialFlips;
          patternStale = patternStale || trialFlips > 0;
          accepted = true;
          rec.Step = 1.0;
          break;
        }
        fullTrials = false;
      }
      double t = tCap;
      for (int ls = 0; ls < 8 && !accepted; ++ls, t *= 0.5)
      {
        uTrial = u + t * d;
        if (ls == 0 && t == 1.0)
        {
          // A full Newton step that at least halves the max curvature error is taken without
          // evaluating the energy (the common case once the flow is near the solution).
          gradient(uTrial, gTrial, angleTrial, nullptr);
          if (gTrial.cwiseAbs().maxCoeff() <= 0.5 * residual)
          {
            accepted = true;
            rec.Step = 1.0;
            damping = damping < 1e-6 ? 0.0 : 0.1 * damping;
            break;
          }
        }
        if (-t * slope > energyNoise)
        {
          if (!haveEnergy)
          {
            it.TriangleEnergies(u, angle, faceEnergy);
            haveEnergy = true;
          }
          const double dE = it.TriangleEnergyDifference(faceEnergy, uTrial) + theta.dot(t * d);
          accepted = dE <= 1e-4 * t * slope;
        }
        else
        {
          // Round-off regime: accept a step that reduces the max curvature error.
          gradient(uTrial, gTrial, angleTrial, nullptr);
          accepted = gTrial.cwiseAbs().maxCoeff() < residual;
        }
        if (accepted)
        {
          rec.Step = t;
          damping = (ls == 0) ? (damping < 1e-6 ? 0.0 : 0.1 * damping)
                              : std::max(4.0 * damping, 1e-6);
        }
      }
      if (!accepted)
      {
        damping = std::max(10.0 * damping, 1e-4);
      }
    }
    if (!accepted)
    {
      std::ostringstream msg;
      msg << "Ricci flow line search failed at iteration " << iter << " (max curvature error "
          << residual << ", tolerance " << options.Tolerance << ")";
      throw Error(msg.str());
    }
    result.LineSearchSeconds += Now() - tls - tFactor - tTrialFlips;
    rec.Damping = damping;
    rec.Seconds = Now() - tIteration;
    result.Trace.push_back(rec);
    u.swap(uTrial);
  }
  result.Iterations = iter;
  result.DegenerateTriangles = degenerate;

  // Layout, then the rigid motion (and mirror) that puts the corners at (0,0), (W,0), (W,H),
  // (0,H).
  result.AddedVertices = it.VertexCount() - nv;
  const double tLayout = Now();
  Polyline2 uv = it.Layout(u, 0);
  uv.resize(nv);
  const Vec2 c0 = uv[corners[0]];
  const Vec2 ex = (uv[corners[1]] - c0).normalized();
  const Vec2 ey(-ex.y(), ex.x());
  const double mirror = loopDirection > 0 ? 1.0 : -1.0;
  for (Vec2& p : uv)
  {
    const Vec2 q = p - c0;
    p = Vec2(q.dot(ex), mirror * q.dot(ey));
  }
  result.OrientationSign = loopDirection > 0 ? 1 : -1;
  Vec2 cp[4];
  for (int c = 0; c < 4; ++c)
  {
    cp[c] = uv[corners[c]];
  }
  const double width = 0.5 * ((cp[1] - cp[0]).norm() + (cp[2] - cp[3]).norm());
  const double height = 0.5 * ((cp[2] - cp[1]).norm() + (cp[3] - cp[0]).norm());
  if (!(width > 0) || !(height > 0) || cp[2].y() <= 0 || cp[3].y() <= 0)
  {
    throw Error("Ricci flow: the corners did not lay out as a rectangle");
  }
  const Vec2 ideal[4] = { Vec2(0, 0), Vec2(width, 0), Vec2(width, height), Vec2(0, height) };
  const Index nb = static_cast<Index>(boundaryLoop.size());
  double sideResidual = 0.0;
  Polyline2 snapped = uv;
  for (int s = 0; s < 4; ++s)
  {
    const Vec2 a = cp[s], b = cp[(s + 1) % 4];
    const Vec2 e = b - a;
    const double len2 = e.squaredNorm();
    double lastT = 0.0;
    for (Index k = cornerPos[s];; k = (k + 1) % nb)
    {
      const Index v = boundaryLoop[k];
      const double tt = (k == cornerPos[s]) ? 0.0 : (k == cornerPos[(s + 1) % 4]) ? 1.0
                                                   : (uv[v] - a).dot(e) / len2;
      if (k != cornerPos[s] && !(tt > lastT))
      {
        // Equal parameters: the layout put neighbouring boundary vertices on one point. That is
        // conformal crowding (a narrow channel or spike of the domain is shrunk exponentially),
        // not a fold; name it, since the fix is in the domain, not here.
        const double uMin = u.head(nv).minCoeff();
        std::ostringstream msg;
        msg << "Ricci flow of the " << what << ": boundary vertex " << v
            << " is out of order along rectangle side " << s;
        if (tt == lastT)
        {
          msg << " (it lands on the same point as its neighbour: the conformal map crowds "
                 "part of the boundary to nothing, scale factor down to exp("
              << 0.5 * uMin << "), which a very narrow channel or spike of the domain causes)";
        }
        else
        {
          msg << " (folded boundary)";
        }
        throw Error(msg.str());
      }
      lastT = tt;
      const Vec2 q = ideal[s] + tt * (ideal[(s + 1) % 4] - ideal[s]);
      sideResidual = std::max(sideResidual, (q - uv[v]).norm());
      snapped[v] = q;
      if (k == cornerPos[(s + 1) % 4])
      {
        break;
      }
    }
  }
  result.SideResidual = sideResidual / width;
  if (result.SideResidual > 1e-5)
  {
    std::ostringstream msg;
    msg << "Ricci flow: the layout's sides are not straight (boundary vertices up to "
        << result.SideResidual << " of the width away from the rectangle)";
    throw Error(msg.str());
  }
  uv.swap(snapped);

  // Scale to the surface's area.
  double area = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    area += 0.5 * (mesh.Points[t[1]] - mesh.Points[t[0]])
                    .cross(mesh.Points[t[2]] - mesh.Points[t[0]])
                    .norm();
  }
  const double scale = std::sqrt(area / (width * height));
  for (Vec2& p : uv)
  {
    p *= scale;
  }
  result.Width = width * scale;
  result.Height = height * scale;
  result.Modulus = height / width;

  // Original connectivity.
  result.FoldedTrianglesBeforeRepair =
    CountFoldedTriangles(mesh.Triangles, uv, result.OrientationSign);
  result.FoldedTriangles = result.FoldedTrianglesBeforeRepair;
  if (result.FoldedTriangles > 0 && options.RepairFolds)
  {
    const FoldRepairResult local =
      RepairFoldsLocally(mesh.Triangles, uv, topo.IsBoundary, result.OrientationSign);
    result.FoldedTriangles = local.FoldedAfter;
    result.RepairedVertices = local.MovedVertices;
    if (result.FoldedTriangles > 0)
    {
      const Polyline2 before = uv;
      uv = MeanValueHarmonicMap(mesh.Triangles, before, topo.IsBoundary, before);
      result.UsedHarmonicRepair = true;
      result.FoldedTriangles = CountFoldedTriangles(mesh.Triangles, uv, result.OrientationSign);
      Index movedCount = 0;
      for (Index v = 0; v < nv; ++v)
      {
        movedCount += (uv[v] - before[v]).norm() > 1e-9 * result.Width ? 1 : 0;
      }
      result.RepairedVertices = std::max(result.RepairedVertices, movedCount);
    }
  }
  result.UV = std::move(uv);
  result.LayoutSeconds = Now() - tLayout;
  result.LogScale = u.head(nv);
  result.Seconds = Now() - tStart;
  ReportProgress(progress, 1.0);
  return result;
}
}
