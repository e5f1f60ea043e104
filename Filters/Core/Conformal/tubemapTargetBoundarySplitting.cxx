// SPDX-License-Identifier: BSD-3-Clause
// Boundary splitting of the target triangulation's refinement (SplitBoundary): boundary edges
// are split at subsegment midpoints where refinement points or triangle apexes encroach them.
#include "tubemapTargetRefinement.h"

#include <algorithm>

namespace tubemap
{
namespace target
{
bool Refinement::SplitSubsegment(Index i, std::size_t j)
{
  std::vector<OnEdge>& se = this->Sub[i];
  const double tm = 0.5 * (se[j].T + se[j + 1].T);
  if (se[j + 1].T - se[j].T < 2.0 * this->Options.MinBoundarySplitFraction)
  {
    return false;
  }
  int t = -1, k = -1;
  if (!this->Tr.FindEdge(se[j].V, se[j + 1].V, t, k) || !this->Tr.T[t].C[k] ||
    this->Tr.T[t].N[k] >= 0)
  {
    return false;
  }
  const Vec2& a = this->Polygon[i];
  const Vec2& b = this->Polygon[(i + 1) % this->N];
  const int p = static_cast<int>(this->Tr.P.size());
  this->Tr.P.push_back((1.0 - tm) * a + tm * b);
  this->Tr.VertexTri.push_back(t);
  this->MarkInterior();
  this->BoundaryFlag[p] = 1;
  this->VertexEdge[p] = i;
  this->Tr.InsertOnBoundaryEdge(t, k, p, this->Stack);
  se.insert(se.begin() + static_cast<std::ptrdiff_t>(j + 1), OnEdge{ tm, p });
  this->Result.BoundarySteinerPoints.push_back({ p, i, tm });
  this->QueueAround(p);
  return true;
}

bool Refinement::SubsegmentOf(int u, int v, Index& i, std::size_t& j) const
{
  if (u >= this->N)
  {
    i = this->VertexEdge[u];
  }
  else if (v >= this->N)
  {
    i = this->VertexEdge[v];
  }
  else
  {
    i = (u + 1) % this->N == v ? u : v;
  }
  if (i < 0)
  {
    return false;
  }
  const std::vector<OnEdge>& se = this->Sub[i];
  for (j = 0; j + 1 < se.size(); ++j)
  {
    if ((se[j].V == u && se[j + 1].V == v) || (se[j].V == v && se[j + 1].V == u))
    {
      return true;
    }
  }
  return false;
}

Index Refinement::SplitEncroachedBy(const Vec2& q)
{
  std::vector<std::pair<Index, std::size_t>> hits;
  this->BoundaryGrid.Query(q, q, [&](Index i) {
    const std::vector<OnEdge>& se = this->Sub[i];
    for (std::size_t j = 0; j + 1 < se.size(); ++j)
    {
      if ((this->Tr.P[se[j].V] - q).dot(this->Tr.P[se[j + 1].V] - q) < 0.0)
      {
        hits.push_back({ i, j });
      }
    }
  });
  // Later subsegments of an edge first, so that earlier indices stay valid.
  std::sort(hits.begin(), hits.end(), [](const auto& x, const auto& y) {
    return x.first < y.first || (x.first == y.first && x.second > y.second);
  });
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  Index count = 0;
  for (const auto& [i, j] : hits)
  {
    count += this->SplitSubsegment(i, j) ? 1 : 0;
  }
  return count;
}

Index Refinement::SplitEncroachedSubsegments()
{
  Index count = 0;
  for (int pass = 0; pass < 64; ++pass)
  {
    Index now = 0;
    for (std::size_t t = 0; t < this->Tr.T.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Tri& A = this->Tr.T[t];
        if (!A.C[k])
        {
          continue;
        }
        const int u = A.V[(k + 1) % 3], v = A.V[(k + 2) % 3];
        if ((this->Tr.P[u] - this->Tr.P[A.V[k]]).dot(this->Tr.P[v] - this->Tr.P[A.V[k]]) >= 0.0)
        {
          continue;
        }
        Index i = -1;
        std::size_t j = 0;
        if (this->SubsegmentOf(u, v, i, j) && this->SplitSubsegment(i, j))
        {
          ++now;
        }
      }
    }
    count += now;
    if (now == 0)
    {
      break;
    }
  }
  return count;
}
}
}
