// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTangles.h"

#include "tubemapError.h"
#include "tubemapPredicates2D.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
const char* TangleTypeName(TangleType type)
{
  switch (type)
  {
    case TangleType::Abutment:
      return "abutment";
    case TangleType::Loop:
      return "loop";
    case TangleType::Crossing:
      return "crossing";
  }
  return "unknown";
}

std::vector<Index> TangleEvent::Region() const
{
  std::vector<Index> out;
  out.reserve(static_cast<std::size_t>(this->RegionSize()));
  for (const auto& r : this->Runs)
  {
    for (Index i = r[0]; i <= r[1]; ++i)
    {
      out.push_back(i);
    }
  }
  return out;
}

Index TangleEvent::RegionSize() const
{
  Index n = 0;
  for (const auto& r : this->Runs)
  {
    n += r[1] - r[0] + 1;
  }
  return n;
}

std::vector<Encounter> BuildEncounterList(const std::vector<SelfIntersection>& intersections)
{
  std::vector<Encounter> list;
  list.reserve(2 * intersections.size());
  for (std::size_t i = 0; i < intersections.size(); ++i)
  {
    const SelfIntersection& x = intersections[i];
    if (x.SegmentB - x.SegmentA < 2)
    {
      continue; // fold-back of adjacent segments: handled as an abutment of the shared vertex
    }
    list.push_back({ x.SegmentA, x.ParamA, x.SegmentB, static_cast<Index>(i) });
    list.push_back({ x.SegmentB, x.ParamB, x.SegmentA, static_cast<Index>(i) });
  }
  std::sort(list.begin(), list.end(), [](const Encounter& l, const Encounter& r) {
    if (l.Segment != r.Segment)
    {
      return l.Segment < r.Segment;
    }
    if (l.Param != r.Param)
    {
      return l.Param < r.Param;
    }
    return l.Other < r.Other;
  });
  return list;
}

namespace
{
// The parameter of intersection x along segment s (one of its two).
double ParamOn(const SelfIntersection& x, Index s)
{
  return s == x.SegmentA ? x.ParamA : x.ParamB;
}

bool Before(Index s1, double t1, Index s2, double t2)
{
  return s1 != s2 ? s1 < s2 : t1 < t2;
}

// Merges [from, to] (ignored when empty) into sorted, separated runs.
void AddRun(std::vector<std::array<Index, 2>>& runs, Index from, Index to)
{
  if (from > to)
  {
    return;
  }
  runs.push_back({ from, to });
  std::sort(runs.begin(), runs.end());
  std::vector<std::array<Index, 2>> merged;
  for (const auto& r : runs)
  {
    if (!merged.empty() && r[0] <= merged.back()[1] + 1)
    {
      merged.back()[1] = std::max(merged.back()[1], r[1]);
    }
    else
    {
      merged.push_back(r);
    }
  }
  runs.swap(merged);
}

double Extent(const Polyline2& points)
{
  if (points.empty())
  {
    return 0.0;
  }
  Vec2 lo = points[0], hi = points[0];
  for (const Vec2& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}
}

std::vector<TangleEvent> ClassifyIntersections(
  const Polyline2& points, const std::vector<SelfIntersection>& intersections)
{
  const Index n = static_cast<Index>(points.size());
  const double tiny = 1e-12 * std::max(Extent(points), 1e-300);
  std::vector<TangleEvent> events;
  // Fold-backs first: abutments of the shared vertex.
  for (std::size_t i = 0; i < intersections.size(); ++i)
  {
    const SelfIntersection& x = intersections[i];
    if (x.SegmentB == x.SegmentA + 1)
    {
      TangleEvent e;
      e.Type = TangleType::Abutment;
      e.First = e.Second = static_cast<Index>(i);
      e.OffendingPoint = x.SegmentB;
      events.push_back(e);
    }
  }
  const std::vector<Encounter> list = BuildEncounterList(intersections);
  for (std::size_t k = 0; k + 1 < list.size(); ++k)
  {
    const Encounter& e = list[k];
    const Encounter& f = list[k + 1];
    const SelfIntersection& X = intersections[e.Intersection];
    const SelfIntersection& Y = intersections[f.Intersection];
    TangleEvent ev;
    ev.ListPosition = static_cast<Index>(k);
    ev.First = e.Intersection;
    ev.Second = f.Intersection;
    if (e.Intersection == f.Intersection)
    {
      ev.Type = TangleType::Loop;
      const Index a = X.SegmentA, b = X.SegmentB;
      AddRun(ev.Runs, a + 1, b);
      const Index median = (a + 1 + b) / 2;
      ev.AxisFrom = X.Point;
      ev.AxisTo = points[median];
      ev.Degenerate = (ev.AxisTo - ev.AxisFrom).norm() <= tiny || ev.Runs.empty();
      events.push_back(std::move(ev));
      continue;
    }
    // Shared segment?
    Index shared = -1, o1 = -1, o2 = -1;
    if (X.SegmentA == Y.SegmentA || X.SegmentA == Y.SegmentB)
    {
      shared = X.SegmentA;
      o1 = X.SegmentB;
      o2 = X.SegmentA == Y.SegmentA ? Y.SegmentB : Y.SegmentA;
    }
    else if (X.SegmentB == Y.SegmentA || X.SegmentB == Y.SegmentB)
    {
      shared = X.SegmentB;
      o1 = X.SegmentA;
      o2 = X.SegmentB == Y.SegmentA ? Y.SegmentB : Y.SegmentA;
    }
    if (shared >= 0 && std::abs(o1 - o2) == 1)
    {
      ev.Type = TangleType::Abutment;
      ev.OffendingPoint = std::max(o1, o2);
      ev.PokedSegment = shared;
      ev.Degenerate = ev.OffendingPoint < 1 || ev.OffendingPoint > n - 2;
      events.push_back(std::move(ev));
      continue;
    }
    ev.Type = TangleType::Crossing;
    // Strand 1: between e and f along the path.
    AddRun(ev.Runs, e.Segment + 1, f.Segment);
    // Strand 2: between the other entries of X and Y.
    const Index sx = e.Other, sy = f.Other;
    const double tx = ParamOn(X, sx), ty = ParamOn(Y, sy);
    if (Before(sx, tx, sy, ty))
    {
      AddRun(ev.Runs, sx + 1, sy);
    }
    else
    {
      AddRun(ev.Runs, sy + 1, sx);
    }
    ev.AxisFrom = X.Point;
    ev.AxisTo = Y.Point;
    ev.Degenerate = (ev.AxisTo - ev.AxisFrom).norm() <= tiny || ev.Runs.empty();
    events.push_back(std::move(ev));
  }
  return events;
}

Index SelectCorrection(const std::vector<TangleEvent>& events)
{
  for (TangleType type : { TangleType::Abutment, TangleType::Loop, TangleType::Crossing })
  {
    for (std::size_t i = 0; i < events.size(); ++i)
    {
      if (events[i].Type == type && !events[i].Degenerate)
      {
        return static_cast<Index>(i);
      }
    }
  }
  return -1;
}

bool RepairJoint(Polyline2& points, Index i, double l1, double l2)
{
  const Index n = static_cast<Index>(points.size());
  if (i < 1 || i > n - 2 || !(l1 > 0.0) || !(l2 > 0.0))
  {
    return false;
  }
  const Vec2 a = points[i - 1], b = points[i + 1];
  const double d = (b - a).norm();
  if (!(d > 0.0))
  {
    return false;
  }
  const double slack = 1e-12 * (l1 + l2);
  if (d > l1 + l2 + slack || d < std::abs(l1 - l2) - slack)
  {
    return false;
  }
  const double x = (d * d + l1 * l1 - l2 * l2) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - x * x));
  const Vec2 e = (b - a) / d;
  const Vec2 perp(-e.y(), e.x());
  const Vec2 q1 = a + x * e + h * perp;
  const Vec2 q2 = a + x * e - h * perp;
  const Vec2 q = (q1 - points[i]).squaredNorm() <= (q2 - points[i]).squaredNorm() ? q1 : q2;
  if (!q.allFinite())
  {
    return false;
  }
  points[i] = q;
  return true;
}

bool RetractAbutment(Polyline2& points, const TangleEvent& event)
{
  const Index n = static_cast<Index>(points.size());
  const Index c = event.OffendingPoint;
  const Index s = event.PokedSegment;
  if (event.Type != TangleType::Abutment || c < 1 || c > n - 2 || s < 0 || s + 1 >= n)
  {
    return false;
  }
  const Vec2 m = 0.5 * (points[c - 1] + points[c + 1]);
  const Vec2 a = points[s], b = points[s + 1];
  const Vec2 d = b - a;
  const Vec2 nrm(-d.y(), d.x());
  const double hm = (m - a).dot(nrm), hp = (points[c] - a).dot(nrm);
  if (!(hm * hp < 0.0))
  {
    return false;
  }
  const double t = 0.8 * hm / (hm - hp); // where m -> p crosses the line, times 0.8
  const Vec2 q = m + t * (points[c] - m);
  if (!q.allFinite())
  {
    return false;
  }
  points[c] = q;
  return true;
}

std::vector<Index> ApplyCorrection(Polyline2& points, const TangleEvent& event, bool repair)
{
  const Index n = static_cast<Index>(points.size());
  if (event.Type == TangleType::Abutment)
  {
    const Index c = event.OffendingPoint;
    if (c < 1 || c > n - 2)
    {
      throw Error("abutment correction: offending point out of range");
    }
    if (repair && points[c - 1] != points[c + 1])
    {
      points[c] = ReflectThroughLine(points[c], points[c - 1], points[c + 1]);
    }
    else
    {
      points[c] = 0.5 * (points[c - 1] + points[c + 1]);
    }
    return { c };
  }
  for (const auto& r : event.Runs)
  {
    if (r[0] < 0 || r[1] >= n || r[0] > r[1])
    {
      throw Error("correction region out of range");
    }
  }
  if ((event.AxisTo - event.AxisFrom).squaredNorm() == 0.0)
  {
    throw Error("correction has a degenerate reflection line");
  }
  // Segment lengths before the move, for the joint repair.
  auto segLength = [&](Index s) { return (points[s + 1] - points[s]).norm(); };
  struct Joint
  {
    Index Point;
    double L1, L2;
  };
  std::vector<Joint> joints;
  if (repair)
  {
    for (const auto& r : event.Runs)
    {
      const Index i0 = r[0], i1 = r[1];
      if (i0 >= 1 && i0 <= n - 2)
      {
        joints.push_back({ i0, segLength(i0 - 1), segLength(i0) });
      }
      if (i1 != i0 && i1 >= 1 && i1 <= n - 2)
      {
        joints.push_back({ i1, segLength(i1 - 1), segLength(i1) });
      }
    }
  }
  for (const auto& r : event.Runs)
  {
    for (Index i = r[0]; i <= r[1]; ++i)
    {
      points[i] = ReflectThroughLine(points[i], event.AxisFrom, event.AxisTo);
    }
  }
  for (const Joint& j : joints)
  {
    RepairJoint(points, j.Point, j.L1, j.L2);
  }
  return event.Region();
}
}
