// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSpacing.h"

#include "tubemapConstants.h"
#include "tubemapPointGrid.h"
#include "tubemapPredicates2D.h"
#include "tubemapRibbonWidth.h"
#include "tubemapSelfIntersections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

  // widthFactor: the radii are taken k times (the boundary ribbon's half-width k r).
  Context(const Skeleton2& s, const Polyline2& points, double defaultRadius, double factor,
    double widthFactor = 1.0)
    : P(points)
    , Factor(factor)
  {
    const std::size_t n = points.size();
    this->R = s.Radius.empty() ? std::vector<double>(n, defaultRadius) : s.Radius;
    for (double& r : this->R)
    {
      r *= widthFactor;
    }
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

// Visits every non-neighbouring point pair (i < j) closer than goal * (r_i + r_j), with the
// neighbour rule on the arc length `arc`; f(i, j, distance, wanted distance).
template <class F>
void VisitClosePairs(const Polyline2& P, const std::vector<double>& R, const std::vector<double>& arc,
  double rmax, double factor, double goal, const PointGrid& grid, F&& f)
{
  const Index n = static_cast<Index>(P.size());
  for (Index i = 0; i < n; ++i)
  {
    const double reach = goal * (R[i] + rmax);
    if (!(reach > 0.0))
    {
      continue;
    }
    grid.Visit(P[i], reach, [&](Index j) {
      if (j <= i)
      {
        return;
      }
      const double rs = R[i] + R[j];
      if (!(rs > 0.0) || arc[j] - arc[i] <= factor * rs)
      {
        return;
      }
      const double want = goal * rs;
      const double d2 = (P[i] - P[j]).squaredNorm();
      if (d2 < want * want)
      {
        f(i, j, std::sqrt(d2), want);
      }
    });
  }
}

double PointSeparation(const Polyline2& P, const std::vector<double>& R,
  const std::vector<double>& arc, double factor, double goal, Index* closePairs)
{
  const double rmax = *std::max_element(R.begin(), R.end());
  if (closePairs)
  {
    *closePairs = 0;
  }
  if (!(rmax > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double cap = std::max(goal, ClearanceCap);
  const PointGrid grid(P, cap * 2.0 * rmax);
  double best = ClearanceCap;
  VisitClosePairs(P, R, arc, rmax, factor, cap, grid, [&](Index i, Index j, double d, double) {
    const double ratio = d / (R[i] + R[j]);
    best = std::min(best, ratio);
    if (closePairs && ratio < goal)
    {
      ++*closePairs;
    }
  });
  return best;
}

// Stage 1 (see the header). P is moved in place; R per point; arc0 and rest from the input.
void Separate(Polyline2& P, const std::vector<double>& R, const std::vector<double>& arc0,
  const std::vector<double>& rest, const SpacingOptions& o, SpacingReport& report,
  const ProgressCallback& progress)
{
  const Index n = static_cast<Index>(P.size());
  const double rmax = *std::max_element(R.begin(), R.end());
  const double goal = o.Clearance;
  if (!(rmax > 0.0) || !(goal > 0.0) || o.SeparationPasses <= 0 || n < 3)
  {
    return;
  }
  const double meanSeg = arc0.back() / static_cast<double>(n - 1);
  const double step = o.SeparationStep * meanSeg;
  // The grid cell: the typical wanted distance (median radius), not the largest, so that a few
  // wide points do not make every query scan the whole skeleton.
  std::vector<double> sorted(R);
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double cell = std::max(goal * 2.0 * sorted[n / 2], meanSeg);
  std::vector<int> width(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    width[i] = static_cast<int>(std::clamp(std::lround(o.FalloffRadii * R[i] / meanSeg), 2L, 400L));
  }
  std::vector<Vec2> acc(static_cast<std::size_t>(n)), move(static_cast<std::size_t>(n)),
    tangent(static_cast<std::size_t>(n));
  std::vector<double> wsum(static_cast<std::size_t>(n)), msum(static_cast<std::size_t>(n)),
    mmax(static_cast<std::size_t>(n));
  Polyline2 trial;
  std::vector<Index> active, moved;
  SegmentGrid sgrid;
  const double gridMargin = 4.0 * goal * rmax;
  sgrid.Build(P, false, 0.0, gridMargin);
  auto tryMove = [&](Index j, const Vec2& q) {
    if (PointMoveCreatesIntersection(P, sgrid, j, q))
    {
      return false;
    }
    sgrid.MovePoint(P, j, q);
    return true;
  };
  auto moveHalving = [&](Index j, const Vec2& d) {
    if (tryMove(j, P[j] + d) || tryMove(j, P[j] + 0.5 * d))
    {
      ++report.MovesApplied;
      return true;
    }
    ++report.MovesUndone;
    return false;
  };

  // Turning-angle excess: > 0 where the radius of curvature is below Clearance * r.
  auto bendExcess = [&](const Polyline2& X, Index j) {
    const Vec2 a = X[j] - X[j - 1], b = X[j + 1] - X[j];
    const double theta = std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
    const double l = 0.5 * (a.norm() + b.norm());
    return l > 0.0 ? theta * goal * R[j] / l - 1.0 : 0.0;
  };

  double best = std::numeric_limits<double>::infinity();
  int lastImprovement = 0;
  for (int pass = 0; pass < o.SeparationPasses; ++pass)
  {
    ReportProgress(progress, 0.9 * pass / o.SeparationPasses);
    // 1. Pushes, along the normal (a tangential push only stretches or folds the chain; the
    //    length projection slides it instead).
    const PointGrid pgrid(P, cell);
    for (Index i = 0; i < n; ++i)
    {
      const Vec2 t = P[std::min(i + 1, n - 1)] - P[std::max<Index>(i - 1, 0)];
      const double tn = t.norm();
      tangent[i] = tn > 0.0 ? Vec2(t / tn) : Vec2::Zero();
    }
    auto normalPart = [&](Index i, const Vec2& u) -> Vec2 {
      return u - u.dot(tangent[i]) * tangent[i];
    };
    std::fill(acc.begin(), acc.end(), Vec2::Zero());
    std::fill(wsum.begin(), wsum.end(), 0.0);
    double worst = 0.0;
    VisitClosePairs(P, R, arc0, rmax, o.NeighbourArcFactor, goal, pgrid,
      [&](Index i, Index j, double d, double want) {
        Vec2 u;
        if (d > 1e-12 * want)
        {
          u = (P[i] - P[j]) / d;
        }
        else
        {
          u = Vec2(-tangent[i].y(), tangent[i].x());
        }
        const double def = want - d;
        worst = std::max(worst, def / want);
        acc[i] += def * def * normalPart(i, u);
        acc[j] -= def * def * normalPart(j, u);
        wsum[i] += def;
        wsum[j] += def;
      });
    // Done when the separation is reached (the bends are a side goal: a bend that cannot widen
    // must not keep the loop going), or stuck: no 1 % improvement in 25 passes.
    if (worst < o.SeparationTolerance)
    {
      break;
    }
    if (pass == 0 || worst < 0.99 * best)
    {
      best = std::min(best, worst);
      lastImprovement = pass;
    }
    else if (pass - lastImprovement > 25)
    {
      break; // stuck: impossible here, or blocked by the intersection check
    }
    // 2. Falloff along the chain. Where several pushes overlap they are averaged rather than
    //    summed: the sum of the weighted pushes is scaled by min(1, largest push / sum of the
    //    weighted push magnitudes). With equal pushes that is division by the sum of the weights
    //    past 1; unlike a count of the pushing points it is continuous when a point starts or
    //    stops being pushed (its push then is ~0), so round-off cannot switch whole moves.
    std::fill(move.begin(), move.end(), Vec2::Zero());
    std::fill(msum.begin(), msum.end(), 0.0);
    std::fill(mmax.begin(), mmax.end(), 0.0);
    for (Index i = 0; i < n; ++i)
    {
      if (!(wsum[i] > 0.0))
      {
        continue;
      }
      const Vec2 pi = 0.5 * acc[i] / wsum[i];
      const double pn = pi.norm();
      const int F = width[i];
      for (Index j = std::max<Index>(0, i - F); j <= std::min(n - 1, i + F); ++j)
      {
        const double w = 0.5 + 0.5 * std::cos(Pi * static_cast<double>(std::abs(i - j)) / (F + 1));
        move[j] += w * pi;
        msum[j] += w * pn;
        mmax[j] = std::max(mmax[j], pn);
      }
    }
    // 3. Smooth the move field along the chain (a few [1/4, 1/2, 1/4] steps): neighbouring
    //    points then move almost alike, so the moves cannot shear the chain into zig-zags.
    for (Index j = 0; j < n; ++j)
    {
      if (msum[j] > mmax[j])
      {
        move[j] *= mmax[j] / msum[j];
      }
    }
    for (int it = 0; it < o.FieldSmoothing; ++it)
    {
      trial.assign(move.begin(), move.end());
      for (Index j = 0; j < n; ++j)
      {
        const Vec2& a = trial[std::max<Index>(0, j - 1)];
        const Vec2& b = trial[std::min(n - 1, j + 1)];
        move[j] = 0.5 * trial[j] + 0.25 * (a + b);
      }
    }
    // 4. Apply, one point at a time, each move checked exactly (retried at half, else undone).
    for (Index j = 0; j < n; ++j)
    {
      Vec2 d = move[j];
      const double dn = d.norm();
      if (dn > step)
      {
        d *= step / dn;
      }
      if (dn > 1e-12 * meanSeg)
      {
        moveHalving(j, d);
      }
    }
    // 5. Bending: a Laplacian step where the chain turns tighter than Clearance * r (always at
    //    spikes: a turn of more than 90 degrees at one point).
    //    The first sweep visits every point, the later ones only the neighbourhoods of the
    //    points the previous sweep moved.
    active.clear();
    for (Index j = 1; j + 1 < n; ++j)
    {
      active.push_back(j);
    }
    for (int it = 0; o.Bending && it < o.BendingIterations && !active.empty(); ++it)
    {
      moved.clear();
      for (Index j : active)
      {
        const Vec2 a = P[j] - P[j - 1], b = P[j + 1] - P[j];
        if ((bendExcess(P, j) > 0.0 || a.dot(b) < 0.0) &&
          moveHalving(j, 0.25 * (P[j - 1] + P[j + 1] - 2.0 * P[j])))
        {
          moved.push_back(j);
        }
      }
      active.clear();
      for (Index j : moved)
      {
        for (Index k = std::max<Index>(1, j - 1); k <= std::min(n - 2, j + 1); ++k)
        {
          if (active.empty() || active.back() < k)
          {
            active.push_back(k);
          }
        }
      }
    }
    // 6. Length restoration (alternating sweep direction).
    for (int sweep = 0; sweep < o.LengthSweeps; ++sweep)
    {
      for (Index k = 0; k + 1 < n; ++k)
      {
        const Index s = sweep % 2 == 0 ? k : n - 2 - k;
        const Vec2 d = P[s + 1] - P[s];
        const double l = d.norm();
        // Only stretched segments are pulled back (a string, not a rod): pushing compressed
        //    segments apart buckles compressed stretches, and which way a straight stretch
        //    buckles is decided by round-off (a rotated or rescaled input then diverged to 1e-3
        //    of the extent). Excess below 1e-4 of the length is left alone, shrunk by that much
        //    rather than cut off so that the correction stays continuous in the points.
        const double e = std::max(0.0, l - rest[s] - 1e-4 * rest[s]);
        if (!(l > 0.0) || e == 0.0)
        {
          continue;
        }
        const Vec2 c = (0.5 * e / l) * d;
        moveHalving(s, c);
        moveHalving(s + 1, -c);
      }
    }
    if (pass % 32 == 31)
    {
      sgrid.Build(P, false, 0.0, gridMargin);
    }
    ++report.SeparationPasses;
  }
}

void CheckOptions(const SpacingOptions& o)
{
  RequireAtLeast(o.RadiusScale, 0.0, "spacing", "RadiusScale");
  RequireAtLeast(o.DefaultRadius, 0.0, "spacing", "DefaultRadius");
  RequireAtLeast(o.NeighbourArcFactor, 0.0, "spacing", "NeighbourArcFactor");
  RequireAbove(o.MaxStretch, 0.0, "spacing", "MaxStretch");
  if (o.MaxPasses < 0 || o.Falloff < 0)
  {
    throw Error("spacing: MaxPasses and Falloff must be >= 0");
  }
  if (!std::isfinite(o.Margin) || o.Margin < 0.0 || o.Margin > 1.0)
  {
    throw Error("spacing: Margin must be in [0, 1]");
  }
  if (!std::isfinite(o.FalloffRadii) || o.FalloffRadii < 0.0 || o.FieldSmoothing < 0 ||
    o.BendingIterations < 0)
  {
    throw Error("spacing: FalloffRadii must be finite and >= 0, FieldSmoothing and "
                "BendingIterations >= 0");
  }
  if (!std::isfinite(o.Clearance) || o.Clearance < 0.0 || o.Clearance > 10.0)
  {
    throw Error("spacing: Clearance must be in [0, 10]");
  }
  if (o.SeparationPasses < 0 || o.LengthSweeps < 0 || !std::isfinite(o.SeparationStep) ||
    !(o.SeparationStep > 0.0) || !std::isfinite(o.SeparationTolerance) ||
    o.SeparationTolerance < 0.0)
  {
    throw Error("spacing: SeparationPasses and LengthSweeps must be >= 0, SeparationStep "
                "finite and > 0, SeparationTolerance finite and >= 0");
  }
  if (!std::isfinite(o.MaxStep) || !(o.MaxStep > 0.0) || !std::isfinite(o.Tolerance) ||
    o.Tolerance < 0.0)
  {
    throw Error("spacing: MaxStep must be finite and > 0, Tolerance finite and >= 0");
  }
  CheckRibbonWidthFactor(o.RibbonWidthFactor, "spacing");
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

double MinPointSeparation(const Skeleton2& skeleton, double defaultRadius,
  double neighbourArcFactor, double goal, Index* closePairs)
{
  ValidateSkeleton(skeleton, "skeleton");
  const std::vector<double> R = skeleton.Radius.empty()
    ? std::vector<double>(skeleton.Points.size(), defaultRadius)
    : skeleton.Radius;
  return PointSeparation(skeleton.Points, R, CumulativeArcLength(skeleton.Points),
    neighbourArcFactor, goal, closePairs);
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
  Context c(out, P, options.DefaultRadius, options.NeighbourArcFactor, options.RibbonWidthFactor);
  report.LengthBefore = PolylineLength(P);
  // Stage 2's step and tolerance are in mean segment lengths, so that the spacing is the same
  // for a skeleton in any unit (with the 1 mm resampling of the layout they are about mm).
  const double meanSegment = n > 1 ? report.LengthBefore / static_cast<double>(n - 1) : 0.0;
  const double maxStep = options.MaxStep * meanSegment;
  const double tolerance = options.Tolerance * meanSegment;
  SegmentGrid grid;
  grid.Build(P);
  report.ViolationsBefore = CountViolations(c, grid, options.RadiusScale, tolerance);
  report.MinClearanceBefore = Clearance(c, grid, nullptr);

  std::vector<double> rest(n > 0 ? n - 1 : 0);
  for (Index s = 0; s + 1 < n; ++s)
  {
    rest[s] = (P[s + 1] - P[s]).norm();
  }
  // Stage 1: separation (neighbours by the input's arc length, which it keeps).
  const std::vector<double> arc0 = c.Arc;
  report.SeparationBefore = PointSeparation(
    P, c.R, arc0, options.NeighbourArcFactor, options.Clearance, &report.ClosePairsBefore);
  if (c.RMax > 0.0 && options.Clearance > 0.0)
  {
    const ProgressCallback sub = progress
      ? ProgressCallback([&](double f) { return progress(0.5 * f); })
      : ProgressCallback();
    Separate(P, c.R, arc0, rest, options, report, sub);
    grid.Build(P);
    c.UpdateArc();
  }
  std::vector<double> delta(n);
  std::vector<Vec2> normal(n);
  std::vector<Vec2> move(n);
  const int F = options.Falloff;
  for (int pass = 0; pass < options.MaxPasses && c.RMax > 0.0; ++pass)
  {
    ReportProgress(progress, 0.5 + 0.5 * static_cast<double>(pass) / options.MaxPasses);
    // 1. Wanted displacement of every point along its normal.
    bool any = false;
    for (Index i = 0; i < n; ++i)
    {
      delta[i] = 0.0;
      normal[i] = c.Normal(i);
      const double half = (1.0 + options.Margin) * options.RadiusScale * c.R[i];
      if (!(half > tolerance) || normal[i].squaredNorm() == 0.0)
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
      if (std::abs(d) > tolerance)
      {
        delta[i] = std::clamp(0.5 * d, -maxStep, maxStep);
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
      grid.MovePoint(P, j, q);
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
  report.ViolationsAfter = CountViolations(c, grid, options.RadiusScale, tolerance);
  report.MinClearanceAfter = Clearance(c, grid, nullptr);
  report.LengthAfter = PolylineLength(P);
  report.SeparationAfter = PointSeparation(P, c.R, arc0, options.NeighbourArcFactor,
    options.Clearance, &report.ClosePairsAfter);
  for (Index s = 0; s + 1 < n; ++s)
  {
    if (!(rest[s] > 0.0))
    {
      continue;
    }
    report.MaxSegmentStretch =
      std::max(report.MaxSegmentStretch, std::abs((P[s + 1] - P[s]).norm() / rest[s] - 1.0));
  }
  UpdateArcLength(out);
  ReportProgress(progress, 1.0);
  if (reportOut)
  {
    *reportOut = report;
  }
  return out;
}
}
