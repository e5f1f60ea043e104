// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSpacing.h"

#include "tubemapPredicates2D.h"
#include "tubemapSelfIntersections.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace
{
struct Context
{
  const Polyline2& P;
  std::vector<double> R;   // radius per point
  std::vector<double> Arc; // 2D arc length
  double Factor;
  double RMax = 0.0;

  Context(const Skeleton2& s, const Polyline2& points, double defaultRadius, double factor)
    : P(points)
    , Factor(factor)
  {
    const std::size_t n = points.size();
    this->R = s.Radius.empty() ? std::vector<double>(n, defaultRadius) : s.Radius;
    this->RMax = *std::max_element(this->R.begin(), this->R.end());
    this->UpdateArc();
  }

  void UpdateArc() { this->Arc = CumulativeArcLength(this->P); }

  double SegmentRadius(Index j) const { return std::max(this->R[j], this->R[j + 1]); }

  bool Neighbour(Index i, Index j) const
  {
    const double si = this->Arc[i];
    double d;
    if (si < this->Arc[j])
    {
      d = this->Arc[j] - si;
    }
    else if (si > this->Arc[j + 1])
    {
      d = si - this->Arc[j + 1];
    }
    else
    {
      d = 0.0;
    }
    return d <= this->Factor * (this->R[i] + this->SegmentRadius(j));
  }

  Vec2 Normal(Index i) const
  {
    const Index n = static_cast<Index>(this->P.size());
    const Vec2 t = this->P[std::min(i + 1, n - 1)] - this->P[std::max<Index>(i - 1, 0)];
    const double tn = t.norm();
    if (!(tn > 0.0))
    {
      return Vec2::Zero();
    }
    return Vec2(-t.y(), t.x()) / tn;
  }
};

struct Hits
{
  bool Plus = false, Minus = false;
  double TPlus = 0.0, TMinus = 0.0; // signed offsets along the normal
};

Hits RadiusSegmentHits(const Context& c, const SegmentGrid& grid, Index i, double half, const Vec2& nrm)
{
  Hits h;
  const Vec2 a = c.P[i] - half * nrm;
  const Vec2 b = c.P[i] + half * nrm;
  grid.Visit(a.cwiseMin(b), a.cwiseMax(b), [&](Index j) {
    if (c.Neighbour(i, j))
    {
      return false;
    }
    const Vec2& p = c.P[j];
    const Vec2& q = c.P[j + 1];
    if (!SegmentsIntersect(a, b, p, q))
    {
      return false;
    }
    const SegmentMeeting m = SegmentIntersectionPoint(a, b, p, q);
    const double t = (2.0 * m.ParamA - 1.0) * half;
    if (t >= 0.0)
    {
      if (!h.Plus || t < h.TPlus)
      {
        h.TPlus = t;
      }
      h.Plus = true;
    }
    if (t <= 0.0)
    {
      if (!h.Minus || t > h.TMinus)
      {
        h.TMinus = t;
      }
      h.Minus = true;
    }
    return false;
  });
  return h;
}

void CheckOptions(const SpacingOptions& o)
{
  if (!std::isfinite(o.RadiusScale) || o.RadiusScale < 0.0)
  {
    throw Error("spacing: RadiusScale must be finite and >= 0");
  }
  if (!std::isfinite(o.DefaultRadius) || o.DefaultRadius < 0.0)
  {
    throw Error("spacing: DefaultRadius must be finite and >= 0");
  }
  if (!std::isfinite(o.NeighbourArcFactor) || o.NeighbourArcFactor < 0.0)
  {
    throw Error("spacing: NeighbourArcFactor must be finite and >= 0");
  }
  if (!std::isfinite(o.MaxStretch) || !(o.MaxStretch > 0.0))
  {
    throw Error("spacing: MaxStretch must be finite and > 0");
  }
  if (o.MaxPasses < 0 || o.Falloff < 0)
  {
    throw Error("spacing: MaxPasses and Falloff must be >= 0");
  }
  if (!std::isfinite(o.Margin) || o.Margin < 0.0 || o.Margin > 1.0)
  {
    throw Error("spacing: Margin must be in [0, 1]");
  }
  if (!std::isfinite(o.MaxStep) || !(o.MaxStep > 0.0) || !std::isfinite(o.Tolerance) ||
    o.Tolerance < 0.0)
  {
    throw Error("spacing: MaxStep must be finite and > 0, Tolerance finite and >= 0");
  }
}

Index CountViolations(const Context& c, const SegmentGrid& grid, double scale, double tol)
{
  Index v = 0;
  const Index n = static_cast<Index>(c.P.size());
  for (Index i = 0; i < n; ++i)
  {
    const double half = scale * c.R[i];
    const Vec2 nrm = c.Normal(i);
    if (!(half > tol) || nrm.squaredNorm() == 0.0)
    {
      continue;
    }
    const Hits h = RadiusSegmentHits(c, grid, i, half, nrm);
    if (h.Plus || h.Minus)
    {
      ++v;
    }
  }
  return v;
}

double Clearance(const Context& c, const SegmentGrid& grid, Index* where)
{
  double best = std::numeric_limits<double>::infinity();
  if (where)
  {
    *where = -1;
  }
  if (!(c.RMax > 0.0))
  {
    return best;
  }
  best = ClearanceCap;
  const Index n = static_cast<Index>(c.P.size());
  for (Index i = 0; i < n; ++i)
  {
    const double reach = ClearanceCap * (c.R[i] + c.RMax);
    const Vec2 lo = c.P[i] - Vec2(reach, reach), hi = c.P[i] + Vec2(reach, reach);
    grid.Visit(lo, hi, [&](Index j) {
      if (c.Neighbour(i, j))
      {
        return false;
      }
      double t = 0.0;
      const double d = PointSegmentDistance(c.P[i], c.P[j], c.P[j + 1], &t);
      const double rr = c.R[i] + (1.0 - t) * c.R[j] + t * c.R[j + 1];
      if (rr > 0.0 && d / rr < best)
      {
        best = d / rr;
        if (where)
        {
          *where = i;
        }
      }
      return false;
    });
  }
  return best;
}
}

double MinClearance(
  const Skeleton2& skeleton, double defaultRadius, double neighbourArcFactor, Index* where)
{
  ValidateSkeleton(skeleton, "skeleton");
  Context c(skeleton, skeleton.Points, defaultRadius, neighbourArcFactor);
  SegmentGrid grid;
  grid.Build(skeleton.Points);
  return Clearance(c, grid, where);
}

Index RadiusSegmentViolations(
  const Skeleton2& skeleton, double radiusScale, double defaultRadius, double neighbourArcFactor)
{
  ValidateSkeleton(skeleton, "skeleton");
  Context c(skeleton, skeleton.Points, defaultRadius, neighbourArcFactor);
  SegmentGrid grid;
  grid.Build(skeleton.Points);
  return CountViolations(c, grid, radiusScale, 0.0);
}

Skeleton2 Space(const Skeleton2& input, const SpacingOptions& options, SpacingReport* reportOut,
  const ProgressCallback& progress)
{
  ValidateSkeleton(input, "skeleton");
  CheckOptions(options);
  SpacingReport report;
  Skeleton2 out = input;
  Polyline2& P = out.Points;
  const Index n = static_cast<Index>(P.size());
  Context c(out, P, options.DefaultRadius, options.NeighbourArcFactor);
  report.LengthBefore = PolylineLength(P);
  SegmentGrid grid;
  grid.Build(P);
  report.ViolationsBefore = CountViolations(c, grid, options.RadiusScale, options.Tolerance);
  report.MinClearanceBefore = Clearance(c, grid, nullptr);

  std::vector<double> rest(n > 0 ? n - 1 : 0);
  for (Index s = 0; s + 1 < n; ++s)
  {
    rest[s] = (P[s + 1] - P[s]).norm();
  }
  std::vector<double> delta(n);
  std::vector<Vec2> normal(n);
  std::vector<Vec2> move(n);
  const int F = options.Falloff;
  for (int pass = 0; pass < options.MaxPasses && c.RMax > 0.0; ++pass)
  {
    ReportProgress(progress, static_cast<double>(pass) / options.MaxPasses);
    // 1. Wanted displacement of every point along its normal.
    bool any = false;
    for (Index i = 0; i < n; ++i)
    {
      delta[i] = 0.0;
      normal[i] = c.Normal(i);
      const double half = (1.0 + options.Margin) * options.RadiusScale * c.R[i];
      if (!(half > options.Tolerance) || normal[i].squaredNorm() == 0.0)
      {
        continue;
      }
      const Hits h = RadiusSegmentHits(c, grid, i, half, normal[i]);
      double d = 0.0;
      if (h.Plus && h.Minus)
      {
        d = 0.5 * (h.TPlus + h.TMinus);
      }
      else if (h.Plus)
      {
        d = h.TPlus - half;
      }
      else if (h.Minus)
      {
        d = h.TMinus + half;
      }
      if (std::abs(d) > options.Tolerance)
      {
        delta[i] = std::clamp(0.5 * d, -options.MaxStep, options.MaxStep);
        any = true;
      }
    }
    if (!any)
    {
      break;
    }
    // 2. Falloff to the neighbours: sum of the weighted pushes, divided by the total weight of
    //    the pushing points when that exceeds 1 (an average where many push, the full
    //    weighted push next to a single one).
    for (Index j = 0; j < n; ++j)
    {
      Vec2 sum = Vec2::Zero();
      double weight = 0.0;
      for (Index i = std::max<Index>(0, j - F); i <= std::min(n - 1, j + F); ++i)
      {
        if (delta[i] == 0.0)
        {
          continue;
        }
        const double w = 1.0 - static_cast<double>(std::abs(i - j)) / (F + 1);
        sum += w * delta[i] * normal[i];
        weight += w;
      }
      move[j] = weight > 1.0 ? Vec2(sum / weight) : sum;
    }
    // 3. Apply with the intersection check.
    Index applied = 0;
    for (Index j = 0; j < n; ++j)
    {
      if (move[j].squaredNorm() == 0.0)
      {
        continue;
      }
      auto acceptable = [&](const Vec2& q) {
        // Neither segment of the point may stretch or shrink beyond MaxStretch of its length
        // at the start (keeps the layout from running away), nor meet another segment.
        for (Index s : { j - 1, j })
        {
          if (s < 0 || s + 1 >= n)
          {
            continue;
          }
          const double l = ((s == j ? P[j + 1] : P[j - 1]) - q).norm();
          if (l > (1.0 + options.MaxStretch) * rest[s] || l < rest[s] / (1.0 + options.MaxStretch))
          {
            return false;
          }
        }
        return !PointMoveCreatesIntersection(P, grid, j, q);
      };
      Vec2 q = P[j] + move[j];
      bool ok = acceptable(q);
      if (!ok)
      {
        q = P[j] + 0.5 * move[j];
        ok = acceptable(q);
      }
      if (!ok)
      {
        ++report.MovesUndone;
        continue;
      }
      P[j] = q;
      if (j > 0)
      {
        grid.Update(j - 1, P[j - 1], P[j]);
      }
      if (j + 1 < n)
      {
        grid.Update(j, P[j], P[j + 1]);
      }
      ++applied;
    }
    report.MovesApplied += applied;
    ++report.Passes;
    c.UpdateArc();
    if (applied == 0)
    {
      break;
    }
    if (pass % 16 == 15)
    {
      grid.Build(P); // re-fit the grid to the moved skeleton
    }
  }
  grid.Build(P);
  c.UpdateArc();
  report.ViolationsAfter = CountViolations(c, grid, options.RadiusScale, options.Tolerance);
  report.MinClearanceAfter = Clearance(c, grid, nullptr);
  report.LengthAfter = PolylineLength(P);
  UpdateArcLength(out);
  ReportProgress(progress, 1.0);
  if (reportOut)
  {
    *reportOut = report;
  }
  return out;
}
}
