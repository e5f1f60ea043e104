// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTargetRefinement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace target
{
Refinement::Refinement(const Polyline2& polygon, const TargetTriangulationOptions& options,
  double area2, const Vec2& lo, const Vec2& hi, double meanEdge, Triangulator& tr,
  TargetTriangulation& result)
  : Polygon(polygon)
  , N(static_cast<Index>(polygon.size()))
  , Options(options)
  , Area2(area2)
  , Tr(tr)
  , Result(result)
  , BoundaryLength(polygon.size())
  , VertexH(polygon.size())
  , BoundaryFlag(polygon.size(), 1)
  , VertexEdge(polygon.size(), -1)
  , ApexTried(polygon.size(), 0)
{
  this->BoundaryGrid.Init(lo, hi, 2.0 * meanEdge, this->N);
  for (Index i = 0; i < this->N; ++i)
  {
    const Vec2& a = this->Polygon[i];
    const Vec2& b = this->Polygon[(i + 1) % this->N];
    const Vec2 m = 0.5 * (a + b);
    const double r = 0.5 * (b - a).norm();
    this->BoundaryLength[i] = 2 * r;
    this->BoundaryGrid.CountBox(m - Vec2(r, r), m + Vec2(r, r));
  }
  this->BoundaryGrid.Finish();
  for (Index i = 0; i < this->N; ++i)
  {
    const Vec2& a = this->Polygon[i];
    const Vec2& b = this->Polygon[(i + 1) % this->N];
    const Vec2 m = 0.5 * (a + b);
    const double r = 0.5 * (b - a).norm();
    this->BoundaryGrid.FillBox(m - Vec2(r, r), m + Vec2(r, r), i);
  }
  if (this->Options.SplitBoundary)
  {
    this->Sub.resize(this->N);
    for (Index i = 0; i < this->N; ++i)
    {
      this->Sub[i] = { { 0.0, static_cast<int>(i) }, { 1.0, static_cast<int>((i + 1) % this->N) } };
    }
  }
  this->MinAngleBound = this->Options.MinAngleDegrees * Pi / 180.0;
  this->MaxEdge2 = this->Options.MaxEdgeLength > 0
    ? this->Options.MaxEdgeLength * this->Options.MaxEdgeLength
    : std::numeric_limits<double>::infinity();
  for (Index i = 0; i < this->N; ++i)
  {
    this->VertexH[i] =
      std::max(this->BoundaryLength[i], this->BoundaryLength[(i + this->N - 1) % this->N]);
  }
  this->RestartQueue();
  this->Steiner = static_cast<Index>(this->Tr.P.size()) - this->N;
}

void Refinement::Run(const ProgressCallback& progress)
{
  if (this->Options.SplitBoundary)
  {
    this->Steiner += this->SplitEncroachedSubsegments();
    this->RestartQueue();
  }
  ReportProgress(progress, 0.35);
  double progressSoFar = 0.35;
  for (int round = 0;; ++round)
  {
    while (this->Head < this->Queue.size() && this->Steiner < this->Options.MaxSteinerPoints)
    {
      const auto [t, stamp] = this->Queue[this->Head++];
      if ((this->Head & 4095) == 0)
      {
        // Monotone across the rounds (the queue restarts after each chord split).
        progressSoFar = std::max(progressSoFar,
          0.35 + 0.6 * std::min(1.0, static_cast<double>(this->Head) / (this->Queue.size() + 1)));
        ReportProgress(progress, progressSoFar);
      }
      if (this->Tr.T[t].Stamp != stamp || !this->IsBad(t))
      {
        continue;
      }
      this->RefineTriangle(t);
    }
    // Chords left by the refinement (or made by its flips) are split, then the triangles are
    // refined again; a few rounds suffice (the count printed by the tests is 0 after round 2).
    if (!this->Options.SplitChords)
    {
      break;
    }
    Index split = this->SplitChords();
    if (this->Options.SplitBoundary && split > 0)
    {
      split += this->SplitEncroachedSubsegments(); // subsegments the new midpoints encroach
    }
    this->Steiner += split;
    if (split == 0)
    {
      break;
    }
    if (round >= 8)
    {
      while (this->SplitChords() > 0)
      {
      }
      break;
    }
    this->RestartQueue();
  }
}

Index Refinement::Encroached(const Vec2& q) const
{
  Index hit = -1;
  this->BoundaryGrid.Query(q, q, [&](Index i) {
    if (hit >= 0)
    {
      return;
    }
    const Vec2& a = this->Polygon[i];
    const Vec2& b = this->Polygon[(i + 1) % this->N];
    // Diametral lens (Chew, Shewchuk): q sees the edge under more than 120 degrees.
    const Vec2 qa = a - q, qb = b - q;
    if (qa.dot(qb) < -0.5 * qa.norm() * qb.norm())
    {
      hit = i;
    }
  });
  return hit;
}

bool Refinement::InsertAt(int start, const Vec2& q, bool allowEdge)
{
  int t = start, e = -1;
  const auto w = this->Tr.Locate(q, t, e);
  if (w == Triangulator::WalkResult::Blocked || w == Triangulator::WalkResult::OnVertex)
  {
    return false;
  }
  if (w == Triangulator::WalkResult::OnEdge && (this->Tr.T[t].C[e] || !allowEdge))
  {
    return false;
  }
  const int p = static_cast<int>(this->Tr.P.size());
  this->Tr.P.push_back(q);
  this->Tr.VertexTri.push_back(t);
  if (w == Triangulator::WalkResult::OnEdge)
  {
    this->Tr.InsertOnEdge(t, e, p, this->Stack);
  }
  else
  {
    this->Tr.InsertInTriangle(t, p, this->Stack);
  }
  return true;
}

bool Refinement::IsBoundaryVertex(int v) const
{
  return static_cast<std::size_t>(v) < this->BoundaryFlag.size() && this->BoundaryFlag[v];
}

void Refinement::MarkInterior()
{
  this->BoundaryFlag.resize(this->Tr.P.size(), 0);
  this->VertexEdge.resize(this->Tr.P.size(), -1);
}

Index Refinement::SplitChords()
{
  Index count = 0;
  for (std::size_t t = 0; t < this->Tr.T.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Tri A = this->Tr.T[t];
      const int a = A.V[(k + 1) % 3], b = A.V[(k + 2) % 3];
      if (!A.C[k] && A.N[k] >= 0 && this->IsBoundaryVertex(a) && this->IsBoundaryVertex(b))
      {
        // The midpoint lies on this edge: insert it there directly, then look at the
        // (changed) triangle t again from its first edge.
        const int p = static_cast<int>(this->Tr.P.size());
        // a or b may be a boundary Steiner point
        this->Tr.P.push_back(0.5 * (this->Tr.P[a] + this->Tr.P[b]));
        this->Tr.VertexTri.push_back(static_cast<int>(t));
        this->Tr.InsertOnEdge(static_cast<int>(t), k, p, this->Stack);
        this->MarkInterior();
        ++count;
        k = -1;
      }
    }
  }
  return count;
}

bool Refinement::IsBad(int t) const
{
  const Tri& A = this->Tr.T[t];
  const Vec2 &a = this->Tr.P[A.V[0]], &b = this->Tr.P[A.V[1]], &c = this->Tr.P[A.V[2]];
  // Size: the longest edge that refinement can shorten (boundary edges are never split).
  const double l2[3] = { (c - b).squaredNorm(), (a - c).squaredNorm(), (b - a).squaredNorm() };
  double longest = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    if (!A.C[k] || this->Options.SplitBoundary)
    {
      longest = std::max(longest, l2[k]);
    }
  }
  // Next to a long boundary edge no triangle can be small: the size bound there is the
  // longest boundary edge at one of the triangle's polygon vertices (else the refinement
  // would keep trying to shrink triangles it cannot shrink, and seed slivers doing it).
  double limit2 = this->MaxEdge2;
  for (int k = 0; k < 3; ++k)
  {
    if (A.V[k] < this->N && !this->Options.SplitBoundary)
    {
      limit2 = std::max(limit2, this->VertexH[A.V[k]] * this->VertexH[A.V[k]]);
    }
  }
  if (longest > limit2)
  {
    return true;
  }
  if (this->MinAngleBound <= 0.0)
  {
    return false;
  }
  int corner = 0;
  if (MinAngle(a, b, c, &corner) >= this->MinAngleBound)
  {
    return false;
  }
  // The smallest angle between two boundary edges is an input corner: leave it.
  return !(A.C[(corner + 1) % 3] && A.C[(corner + 2) % 3]);
}

void Refinement::QueueAround(int p)
{
  for (int dir = 0; dir < 2; ++dir)
  {
    int s = this->Tr.VertexTri[p];
    for (int spin = 0; spin < 256 && s >= 0; ++spin)
    {
      this->Queue.push_back({ s, this->Tr.T[s].Stamp });
      const Tri& S = this->Tr.T[s];
      const int ip = Triangulator::Index3(S, p);
      s = dir == 0 ? S.N[(ip + 2) % 3] : S.N[(ip + 1) % 3];
      if (s == this->Tr.VertexTri[p])
      {
        break;
      }
    }
  }
}

void Refinement::QueueNewTriangles()
{
  for (std::size_t k = this->LastTriangleCount; k < this->Tr.T.size(); ++k)
  {
    this->Queue.push_back({ static_cast<int>(k), this->Tr.T[k].Stamp });
  }
  this->LastTriangleCount = this->Tr.T.size();
}

void Refinement::RestartQueue()
{
  this->Queue.clear();
  this->Head = 0;
  for (std::size_t t = 0; t < this->Tr.T.size(); ++t)
  {
    this->Queue.push_back({ static_cast<int>(t), this->Tr.T[t].Stamp });
  }
  this->LastTriangleCount = this->Tr.T.size();
}

void Refinement::RequeueAroundNewPoint()
{
  const int p = static_cast<int>(this->Tr.P.size()) - 1;
  int s = this->Tr.VertexTri[p];
  for (int spin = 0; spin < 64 && s >= 0; ++spin)
  {
    this->Queue.push_back({ s, this->Tr.T[s].Stamp });
    const Tri& S = this->Tr.T[s];
    const int ip = Triangulator::Index3(S, p);
    s = S.N[(ip + 2) % 3];
    if (s == this->Tr.VertexTri[p])
    {
      break;
    }
  }
}

void Refinement::RefineTriangle(int t)
{
  const Tri& A = this->Tr.T[t];
  const Vec2 cc = Circumcenter(this->Tr.P[A.V[0]], this->Tr.P[A.V[1]], this->Tr.P[A.V[2]]);
  bool inserted = false;
  if (this->Options.SplitBoundary && cc.allFinite())
  {
    // Ruppert: a circumcentre that encroaches boundary subsegments splits them instead.
    const Index split = this->SplitEncroachedBy(cc);
    if (split > 0)
    {
      this->Steiner += split;
      this->QueueNewTriangles();
      this->Queue.push_back({ t, this->Tr.T[t].Stamp });
      return;
    }
  }
  const Index enc = cc.allFinite() && !this->Options.SplitBoundary ? this->Encroached(cc) : -1;
  if (cc.allFinite() && enc < 0)
  {
    inserted = this->InsertAt(t, cc, true);
  }
  if (!inserted && cc.allFinite())
  {
    inserted = this->InsertOffCentre(t, cc);
  }
  if (!inserted)
  {
    inserted = this->InsertApex(t, enc);
  }
  if (inserted)
  {
    ++this->Steiner;
    this->QueueNewTriangles();
    this->RequeueAroundNewPoint();
    if (this->Queue.size() > 4 * this->Tr.T.size() + 1024 && this->Head > this->Queue.size() / 2)
    {
      this->Queue.erase(
        this->Queue.begin(), this->Queue.begin() + static_cast<std::ptrdiff_t>(this->Head));
      this->Head = 0;
    }
  }
}

bool Refinement::InsertOffCentre(int t, const Vec2& cc)
{
  const Tri& B = this->Tr.T[t];
  int ks = 0;
  double shortest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    const double l = (this->Tr.P[B.V[(k + 1) % 3]] - this->Tr.P[B.V[(k + 2) % 3]]).norm();
    if (l < shortest)
    {
      shortest = l;
      ks = k;
    }
  }
  const Vec2 mid = 0.5 * (this->Tr.P[B.V[(ks + 1) % 3]] + this->Tr.P[B.V[(ks + 2) % 3]]);
  for (double f : { 0.6, 0.4 })
  {
    const Vec2 q = mid + f * (cc - mid);
    if (this->Encroached(q) >= 0)
    {
      continue;
    }
    int s2 = t, e2 = -1;
    if (this->Tr.Locate(q, s2, e2) != Triangulator::WalkResult::Inside)
    {
      continue;
    }
    bool farEnough = true;
    for (int k = 0; k < 3; ++k)
    {
      farEnough = farEnough && (this->Tr.P[this->Tr.T[s2].V[k]] - q).norm() >= 0.3 * shortest;
    }
    if (farEnough && this->InsertAt(s2, q, false))
    {
      return true;
    }
  }
  return false;
}

bool Refinement::InsertApex(int t, Index enc)
{
  Index e = enc;
  if (e < 0)
  {
    for (int k = 0; k < 3 && e < 0; ++k)
    {
      const Tri& B = this->Tr.T[t];
      if (B.C[k])
      {
        const int a = B.V[(k + 1) % 3], b = B.V[(k + 2) % 3];
        if (a < this->N && b < this->N) // not a subsegment of a split edge
        {
          e = (b == (a + 1) % this->N) ? a : b;
        }
      }
    }
  }
  if (e >= 0 && !this->ApexTried[e])
  {
    this->ApexTried[e] = 1;
    // The polygon interior is on the left of e in counter-clockwise order.
    const Vec2& a = this->Polygon[e];
    const Vec2& b = this->Polygon[(e + 1) % this->N];
    Vec2 normal(-(b - a).y(), (b - a).x());
    if (this->Area2 < 0)
    {
      normal = -normal;
    }
    const double len = (b - a).norm();
    const Vec2 apex = 0.5 * (a + b) + (0.5 * std::sqrt(3.0)) * normal;
    if (this->Encroached(apex) < 0)
    {
      int s = t, ee = -1;
      const auto w = this->Tr.Locate(apex, s, ee);
      bool farEnough = w == Triangulator::WalkResult::Inside;
      if (farEnough)
      {
        const Tri& S = this->Tr.T[s];
        for (int k = 0; k < 3; ++k)
        {
          farEnough = farEnough && (this->Tr.P[S.V[k]] - apex).norm() >= 0.5 * len;
        }
      }
      if (farEnough)
      {
        return this->InsertAt(s, apex, false);
      }
    }
  }
  return false;
}
}
}
