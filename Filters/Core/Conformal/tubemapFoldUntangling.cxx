// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapFoldUntangling.h"

#include "tubemapError.h"
#include "tubemapFoldRepair.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

namespace tubemap
{
namespace
{
constexpr double Theta = 1.0 / 128.0;

double Chi(double d, double eps)
{
  // (d + sqrt(eps^2 + d^2)) / 2 without cancellation for d << 0.
  const double r = std::sqrt(eps * eps + d * d);
  return d >= 0 ? 0.5 * (d + r) : 0.5 * eps * eps / (r - d);
}

// One connected patch: free vertices (local ids) and the faces that move with them.
struct Patch
{
  std::vector<Index> Free;         // global ids
  std::vector<Index> Faces;        // global face ids
  std::vector<Eigen::Matrix2d> SInv; // per face: inverse of the scaled reference edge matrix
  std::vector<double> Area;        // per face: scaled reference area
  std::vector<std::array<int, 3>> Local; // per face corner: local free id or -1
};

class PatchEnergy
{
public:
  PatchEnergy(const std::vector<Triangle>& tris, Polyline2& pos, const Patch& patch, double& work)
    : Tris(tris)
    , Pos(pos)
    , P(patch)
    , Work(work)
  {
  }

  // Triangle evaluations left in the budget shared by all patches.
  bool OutOfWork() const { return this->Work <= 0.0; }

  void Set(const Eigen::VectorXd& x) const
  {
    for (std::size_t i = 0; i < this->P.Free.size(); ++i)
    {
      this->Pos[this->P.Free[i]] = Vec2(x[2 * i], x[2 * i + 1]);
    }
  }

  Eigen::VectorXd Get() const
  {
    Eigen::VectorXd x(2 * this->P.Free.size());
    for (std::size_t i = 0; i < this->P.Free.size(); ++i)
    {
      x[2 * i] = this->Pos[this->P.Free[i]].x();
      x[2 * i + 1] = this->Pos[this->P.Free[i]].y();
    }
    return x;
  }

  // Energy (and gradient when g is given) at x; also the smallest det J.
  double Evaluate(const Eigen::VectorXd& x, double eps, Eigen::VectorXd* g, double* detMin) const
  {
    this->Set(x);
    this->Work -= static_cast<double>(this->P.Faces.size());
    if (g)
    {
      g->setZero(x.size());
    }
    double e = 0.0;
    double dmin = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < this->P.Faces.size(); ++k)
    {
      const Triangle& t = this->Tris[this->P.Faces[k]];
      Eigen::Matrix2d X;
      X.col(0) = this->Pos[t[1]] - this->Pos[t[0]];
      X.col(1) = this->Pos[t[2]] - this->Pos[t[0]];
      const Eigen::Matrix2d J = X * this->P.SInv[k];
      const double d = J.determinant();
      dmin = std::min(dmin, d);
      const double c = Chi(d, eps);
      const double r = std::sqrt(eps * eps + d * d);
      const double dc = c / r; // chi'(d)
      const double f2 = J.squaredNorm();
      const double w = this->P.Area[k];
      e += w * ((1 - Theta) * f2 / c + Theta * (d * d + 1) / c);
      if (g)
      {
        Eigen::Matrix2d cof;
        cof << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
        const Eigen::Matrix2d dJ = (1 - Theta) * (2.0 * J / c - f2 * dc / (c * c) * cof) +
          Theta * (2.0 * d / c - (d * d + 1) * dc / (c * c)) * cof;
        const Eigen::Matrix2d dX = w * dJ * this->P.SInv[k].transpose();
        const std::array<int, 3>& loc = this->P.Local[k];
        const Vec2 g1 = dX.col(0), g2 = dX.col(1);
        const Vec2 g0 = -(g1 + g2);
        const Vec2 gc[3] = { g0, g1, g2 };
        for (int i = 0; i < 3; ++i)
        {
          if (loc[i] >= 0)
          {
            (*g)[2 * loc[i]] += gc[i].x();
            (*g)[2 * loc[i] + 1] += gc[i].y();
          }
        }
      }
    }
    if (detMin)
    {
      *detMin = dmin;
    }
    return e;
  }

private:
  const std::vector<Triangle>& Tris;
  Polyline2& Pos;
  const Patch& P;
  double& Work;
};

// L-BFGS with a backtracking (Armijo) line search; the energy is finite everywhere.
void MinimizeLBFGS(const PatchEnergy& energy, Eigen::VectorXd& x, double eps, int maxIterations)
{
  const int m = 8;
  std::vector<Eigen::VectorXd> S, Y;
  std::vector<double> Rho;
  Eigen::VectorXd g, gNew;
  double e = energy.Evaluate(x, eps, &g, nullptr);
  const double g0 = g.norm();
  for (int it = 0; it < maxIterations && !energy.OutOfWork(); ++it)
  {
    if (!(g.norm() > 1e-10 * std::max(1.0, g0)))
    {
      break;
    }
    Eigen::VectorXd q = g;
    std::vector<double> alpha(S.size());
    for (int i = static_cast<int>(S.size()) - 1; i >= 0; --i)
    {
      alpha[i] = Rho[i] * S[i].dot(q);
      q -= alpha[i] * Y[i];
    }
    if (!S.empty())
    {
      q *= S.back().dot(Y.back()) / Y.back().squaredNorm();
    }
    else
    {
      q *= 1.0 / std::max(g.norm(), 1e-300) * 1e-3; // small first step
    }
    for (std::size_t i = 0; i < S.size(); ++i)
    {
      const double beta = Rho[i] * Y[i].dot(q);
      q += (alpha[i] - beta) * S[i];
    }
    Eigen::VectorXd d = -q;
    double slope = g.dot(d);
    if (!(slope < 0))
    {
      d = -g * (1e-3 / std::max(g.norm(), 1e-300));
      slope = g.dot(d);
      S.clear();
      Y.clear();
      Rho.clear();
    }
    double t = 1.0;
    bool accepted = false;
    Eigen::VectorXd xNew;
    double eNew = e;
    for (int ls = 0; ls < 40; ++ls, t *= 0.5)
    {
      xNew = x + t * d;
      eNew = energy.Evaluate(xNew, eps, &gNew, nullptr);
      if (std::isfinite(eNew) && eNew <= e + 1e-4 * t * slope)
      {
        accepted = true;
        break;
      }
    }
    if (!accepted)
    {
      energy.Set(x);
      break;
    }
    const Eigen::VectorXd s = xNew - x, y = gNew - g;
    const double sy = s.dot(y);
    if (sy > 1e-300)
    {
      if (static_cast<int>(S.size()) == m)
      {
        S.erase(S.begin());
        Y.erase(Y.begin());
        Rho.erase(Rho.begin());
      }
      S.push_back(s);
      Y.push_back(y);
      Rho.push_back(1.0 / sy);
    }
    const double rel = (e - eNew) / std::max(std::abs(e), 1e-300);
    x = xNew;
    g = gNew;
    e = eNew;
    if (rel < 1e-12)
    {
      break;
    }
  }
  energy.Set(x);
}

// Regularized untangling of one patch (Garanzha et al.'s eps schedule).
void UntanglePatch(const std::vector<Triangle>& tris, Polyline2& pos, const Patch& patch,
  const FoldUntangleOptions& options, double& work)
{
  const PatchEnergy energy(tris, pos, patch, work);
  Eigen::VectorXd x = energy.Get();
  double detMin = 0;
  energy.Evaluate(x, 1.0, nullptr, &detMin);
  double eps = std::sqrt(1e-12 + 0.04 * std::pow(std::min(detMin, 0.0), 2));
  for (int outer = 0; outer < options.MaxOuterIterations && !energy.OutOfWork(); ++outer)
  {
    const double ePrev = energy.Evaluate(x, eps, nullptr, nullptr);
    MinimizeLBFGS(energy, x, eps, options.MaxInnerIterations);
    const double e = energy.Evaluate(x, eps, nullptr, &detMin);
    const double sigma = std::max(1.0 - e / ePrev, 0.1);
    const double mu = (1.0 - sigma) * Chi(detMin, eps);
    eps = detMin < mu ? 2.0 * std::sqrt(mu * (mu - detMin)) : 1e-10;
    if (detMin > 0 && std::abs(ePrev - e) / std::max(e, 1e-300) < 1e-3)
    {
      break;
    }
  }
  energy.Set(x);
}
}

FoldUntangleResult UntangleFolds(const std::vector<Triangle>& triangles, Polyline2& pos,
  const std::vector<char>& fixed, int orientationSign,
  const std::vector<Eigen::Matrix2d>& referenceEdges, const FoldUntangleOptions& options)
{
  const Index n = static_cast<Index>(pos.size());
  const Index nf = static_cast<Index>(triangles.size());
  if (static_cast<Index>(fixed.size()) != n || static_cast<Index>(referenceEdges.size()) != nf)
  {
    throw Error("untangling: one fixed flag per vertex and one reference shape per triangle "
                "are needed");
  }
  for (Index v = 0; v < n; ++v)
  {
    if (!pos[v].allFinite())
    {
      throw Error("untangling: vertex " + std::to_string(v) + " has a non-finite position");
    }
  }
  for (const Triangle& t : triangles)
  {
    for (Index v : t)
    {
      if (v < 0 || v >= n)
      {
        throw Error("untangling: a triangle refers to a vertex outside the map");
      }
    }
  }
  FoldUntangleResult result;
  // Work budget in triangle evaluations, shared by every patch (deterministic, unlike a time
  // limit).
  double budget =
    std::max(options.WorkPerTriangle * static_cast<double>(nf), options.MinimumWork);
  // Work counter-clockwise: mirror x where an orientation is clockwise.
  const double ms = orientationSign < 0 ? -1.0 : 1.0;
  Polyline2 work = pos;
  for (Vec2& p : work)
  {
    p.x() *= ms;
  }
  const Polyline2 before = work;
  // "Bad": folded, or degenerate below the area floor (fixed from the input map's mean area, so
  // that optimising a patch cannot move the bar).
  // Degenerate is relative to each triangle's reference area (the shape the map asks for),
  // scaled by the map's overall area ratio, as tubemapMapDefects judges "crushed" against the 3D
  // area: a triangle that is a sliver in its reference already (a flying-edges sliver of
  // 1e-9 mm^2) is no work, while one that phi1 crushed (its reference then the 3D shape) is.
  // Triangles without a usable reference fall back to the mean map area. The floors are fixed
  // from the input map, so that optimising a patch cannot move the bar.
  std::vector<double> floorArea(nf, 0.0);
  {
    double sumMap = 0.0, sumRef = 0.0, sumAll = 0.0;
    std::vector<double> refArea(nf, -1.0);
    for (Index f = 0; f < nf; ++f)
    {
      const double a = std::abs(SignedArea(work, triangles[f]));
      sumAll += a;
      const double d = 0.5 * std::abs(referenceEdges[f].determinant());
      if (std::isfinite(d) && d > 0.0)
      {
        refArea[f] = d;
        sumRef += d;
        sumMap += a;
      }
    }
    const double rel = std::max(0.0, options.DegenerateRelativeArea);
    const double ratio = sumRef > 0.0 ? sumMap / sumRef : 0.0;
    const double mean = sumAll / std::max<double>(1.0, static_cast<double>(nf));
    for (Index f = 0; f < nf; ++f)
    {
      floorArea[f] = refArea[f] > 0.0 ? rel * ratio * refArea[f] : rel * mean;
    }
  }
  const auto isBad = [&](Index f) { return SignedArea(work, triangles[f]) <= floorArea[f]; };
  std::vector<char> folded(nf, 0);
  const auto countBad = [&]() {
    Index folds = 0, degenerate = 0;
    for (Index f = 0; f < nf; ++f)
    {
      const double a = SignedArea(work, triangles[f]);
      folded[f] = a <= floorArea[f] ? 1 : 0;
      folds += a <= 0.0 ? 1 : 0;
      degenerate += (a > 0.0 && a <= floorArea[f]) ? 1 : 0;
    }
    return std::make_pair(folds, degenerate);
  };
  std::tie(result.FoldedBefore, result.DegenerateBefore) = countBad();
  result.FoldedAfter = result.FoldedBefore;
  result.DegenerateAfter = result.DegenerateBefore;
  if (result.FoldedBefore + result.DegenerateBefore == 0)
  {
    return result;
  }

  // Vertex -> faces.
  std::vector<Index> start(n + 1, 0), faces(3 * nf);
  for (const Triangle& t : triangles)
  {
    for (Index v : t)
    {
      ++start[v + 1];
    }
  }
  for (Index v = 0; v < n; ++v)
  {
    start[v + 1] += start[v];
  }
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index f = 0; f < nf; ++f)
    {
      for (Index v : triangles[f])
      {
        faces[fill[v]++] = f;
      }
    }
  }

  for (int rings = std::max(1, options.Rings); rings <= std::max(options.Rings, options.MaxRings);
       rings *= 2)
  {
    result.LargestRings = rings;
    // Patch faces: within `rings` rings (through shared vertices) of a folded face.
    std::vector<int> depth(nf, -1);
    std::deque<Index> queue;
    for (Index f = 0; f < nf; ++f)
    {
      if (folded[f])
      {
        depth[f] = 0;
        queue.push_back(f);
      }
    }
    while (!queue.empty())
    {
      const Index f = queue.front();
      queue.pop_front();
      if (depth[f] >= rings)
      {
        continue;
      }
      for (Index v : triangles[f])
      {
        for (Index k = start[v]; k < start[v + 1]; ++k)
        {
          const Index g = faces[k];
          if (depth[g] < 0)
          {
            depth[g] = depth[f] + 1;
            queue.push_back(g);
          }
        }
      }
    }
    // Free vertices: not fixed, every incident face in the patch.
    std::vector<char> isFree(n, 0);
    for (Index f = 0; f < nf; ++f)
    {
      if (depth[f] < 0)
      {
        continue;
      }
      for (Index v : triangles[f])
      {
        if (fixed[v] || isFree[v])
        {
          continue;
        }
        bool inside = true;
        for (Index k = start[v]; k < start[v + 1] && inside; ++k)
        {
          inside = depth[faces[k]] >= 0;
        }
        isFree[v] = inside ? 1 : 0;
      }
    }
    // Connected components of free vertices (through faces), one optimisation each.
    std::vector<int> comp(n, -1);
    int ncomp = 0;
    std::vector<Index> stack;
    for (Index s = 0; s < n; ++s)
    {
      if (!isFree[s] || comp[s] >= 0)
      {
        continue;
      }
      Patch patch;
      comp[s] = ncomp;
      stack.assign(1, s);
      std::vector<Index> patchFaces;
      while (!stack.empty())
      {
        const Index v = stack.back();
        stack.pop_back();
        patch.Free.push_back(v);
        for (Index k = start[v]; k < start[v + 1]; ++k)
        {
          const Index f = faces[k];
          patchFaces.push_back(f);
          for (Index w : triangles[f])
          {
            if (isFree[w] && comp[w] < 0)
            {
              comp[w] = ncomp;
              stack.push_back(w);
            }
          }
        }
      }
      ++ncomp;
      std::sort(patchFaces.begin(), patchFaces.end());
      patchFaces.erase(std::unique(patchFaces.begin(), patchFaces.end()), patchFaces.end());
      if (static_cast<Index>(patch.Free.size()) > options.MaxPatchVertices)
      {
        continue;
      }
      bool anyFolded = false;
      for (Index f : patchFaces)
      {
        anyFolded = anyFolded || isBad(f);
      }
      if (!anyFolded)
      {
        continue;
      }
      std::vector<int> local(n, -1); // only for this patch's free vertices
      for (std::size_t i = 0; i < patch.Free.size(); ++i)
      {
        local[patch.Free[i]] = static_cast<int>(i);
      }
      bool usable = true;
      for (Index f : patchFaces)
      {
        Eigen::Matrix2d R = referenceEdges[f];
        R.row(0) *= ms;
        const double a = 0.5 * R.determinant();
        if (!(a > 0) || !R.allFinite())
        {
          usable = false; // no usable reference shape here
          break;
        }
        patch.Faces.push_back(f);
        patch.SInv.push_back(R.inverse());
        // Every triangle weighs the same (the integrand is scale-free): with area weights the
        // needle-like triangles of a pinched neck, 1e-4 of the others' area, hardly counted
        // until eps was tiny (measured: 12 folds left instead of 2 on 40 harsh ribbons).
        patch.Area.push_back(1.0);
        const Triangle& t = triangles[f];
        patch.Local.push_back({ { local[t[0]], local[t[1]], local[t[2]] } });
      }
      if (!usable)
      {
        continue;
      }
      // Keep the patch's result only if it has fewer folds than before.
      Index foldsBefore = 0;
      for (Index f : patch.Faces)
      {
        foldsBefore += isBad(f) ? 1 : 0;
      }
      std::vector<Vec2, Eigen::aligned_allocator<Vec2>> saved(patch.Free.size());
      for (std::size_t i = 0; i < patch.Free.size(); ++i)
      {
        saved[i] = work[patch.Free[i]];
      }
      UntanglePatch(triangles, work, patch, options, budget);
      ++result.Patches;
      Index foldsAfter = 0;
      for (Index f : patch.Faces)
      {
        foldsAfter += isBad(f) ? 1 : 0;
      }
      if (foldsAfter >= foldsBefore)
      {
        for (std::size_t i = 0; i < patch.Free.size(); ++i)
        {
          work[patch.Free[i]] = saved[i];
        }
      }
    }
    std::tie(result.FoldedAfter, result.DegenerateAfter) = countBad();
    if (result.FoldedAfter + result.DegenerateAfter == 0)
    {
      break;
    }
    if (budget <= 0.0)
    {
      result.OutOfWork = true;
      break;
    }
  }
  for (Index v = 0; v < n; ++v)
  {
    if ((work[v] - before[v]).squaredNorm() > 0.0)
    {
      ++result.MovedVertices;
    }
    pos[v] = Vec2(ms * work[v].x(), work[v].y());
  }
  return result;
}
}
