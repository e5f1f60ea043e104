// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapHarmonicMap.h"

#include "tubemapError.h"

#include <cmath>
#include <string>

namespace tubemap
{
Polyline2 MeanValueHarmonicMap(const std::vector<Triangle>& triangles,
  const Polyline2& weightPositions, const std::vector<char>& fixed,
  const Polyline2& fixedPositions, const SparseSolverFactory& solver)
{
  const Index nv = static_cast<Index>(weightPositions.size());
  if (static_cast<Index>(fixed.size()) != nv || static_cast<Index>(fixedPositions.size()) != nv)
  {
    throw Error("harmonic map: " + std::to_string(nv) + " weight positions but " +
      std::to_string(fixed.size()) + " fixed flags and " + std::to_string(fixedPositions.size()) +
      " fixed positions; one of each per vertex is needed");
  }
  std::vector<Index> freeIndex(nv, -1);
  Index nfree = 0;
  Index nfixed = 0;
  for (Index v = 0; v < nv; ++v)
  {
    if (!weightPositions[v].allFinite())
    {
      throw Error("harmonic map: vertex " + std::to_string(v) + " has a non-finite position");
    }
    if (fixed[v])
    {
      if (!fixedPositions[v].allFinite())
      {
        throw Error("harmonic map: fixed vertex " + std::to_string(v) +
          " has a non-finite target position");
      }
      ++nfixed;
    }
    else
    {
      freeIndex[v] = nfree++;
    }
  }
  if (nfixed == 0)
  {
    throw Error("harmonic map: no fixed (boundary) vertex");
  }
  Polyline2 result(nv);
  for (Index v = 0; v < nv; ++v)
  {
    result[v] = fixed[v] ? fixedPositions[v] : Vec2(0, 0);
  }
  if (nfree == 0)
  {
    return result;
  }

  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(triangles.size() * 6 + nfree);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nfree, 2);
  std::vector<double> diag(nfree, 0.0);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const Triangle& t = triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= nv)
      {
        throw Error("harmonic map: triangle " + std::to_string(f) + " has an index out of range");
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      const Index i = t[k];
      if (fixed[i])
      {
        continue;
      }
      const Index j = t[(k + 1) % 3];
      const Index l = t[(k + 2) % 3];
      const Vec2 e1 = weightPositions[j] - weightPositions[i];
      const Vec2 e2 = weightPositions[l] - weightPositions[i];
      const double n1 = e1.norm(), n2 = e2.norm();
      if (!(n1 > 0.0) || !(n2 > 0.0))
      {
        throw Error("harmonic map: triangle " + std::to_string(f) +
          " has two vertices at the same position");
      }
      // tan(alpha / 2) = sin / (1 + cos), with the unsigned angle alpha in [0, pi].
      const double cross = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
      const double denom = std::max(n1 * n2 + e1.dot(e2), 1e-14 * n1 * n2);
      const double tanHalf = cross / denom;
      const double wj = tanHalf / n1;
      const double wl = tanHalf / n2;
      const Index fi = freeIndex[i];
      diag[fi] += wj + wl;
      for (const auto& [nb, w] : { std::pair<Index, double>{ j, wj }, { l, wl } })
      {
        if (fixed[nb])
        {
          rhs.row(fi) += w * fixedPositions[nb].transpose();
        }
        else
        {
          triplets.emplace_back(static_cast<int>(fi), static_cast<int>(freeIndex[nb]), -w);
        }
      }
    }
  }
  for (Index i = 0; i < nfree; ++i)
  {
    if (!(diag[i] > 0.0))
    {
      throw Error("harmonic map: a free vertex has no neighbours with a positive weight "
                  "(isolated or all its triangles are degenerate)");
    }
    triplets.emplace_back(static_cast<int>(i), static_cast<int>(i), diag[i]);
  }
  SparseMatrix A(static_cast<int>(nfree), static_cast<int>(nfree));
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  std::unique_ptr<SparseLinearSolver> s = solver ? solver() : MakeLUSolver();
  s->AnalyzePattern(A);
  if (!s->Factorize(A))
  {
    throw Error("harmonic map: the linear system is singular (a group of free vertices is not "
                "connected to any fixed vertex)");
  }
  const Eigen::MatrixXd x = s->Solve(rhs);
  if (!x.allFinite())
  {
    throw Error("harmonic map: the solver returned non-finite positions");
  }
  for (Index v = 0; v < nv; ++v)
  {
    if (!fixed[v])
    {
      result[v] = x.row(freeIndex[v]).transpose();
    }
  }
  return result;
}
}
