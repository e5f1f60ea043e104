// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapUntangle.h"

#include "tubemapLengthen.h"
#include "tubemapPredicates2D.h"
#include "tubemapSelfIntersections.h"
#include "tubemapTangles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <unordered_map>

namespace tubemap
{
namespace
{
// The current intersecting segment pairs of an open polyline, kept up to date as points move.
class IntersectionTracker
{
public:
  explicit IntersectionTracker(Polyline2& points)
    : P(points)
  {
    this->Rebuild();
  }

  Index Count() const { return this->Pairs; }

  bool Has(Index s, Index t) const
  {
    if (s < 0 || s >= this->M)
    {
      return false;
    }
    const auto& v = this->Hits[s];
    return std::find(v.begin(), v.end(), t) != v.end();
  }

  void Rebuild()
  {
    const Index n = static_cast<Index>(this->P.size());
    this->M = n - 1;
    Vec2 lo = this->P[0], hi = this->P[0];
    for (const Vec2& p : this->P)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // Reflections move points around; a margin keeps most of them inside the grid.
    this->Grid.Build(this->P, false, 0.0, 0.25 * (hi - lo).maxCoeff());
    this->Hits.assign(this->M, {});
    this->Active.clear();
    this->Pairs = 0;
    this->Flag.assign(this->M, 0);
    std::vector<Index> tmp;
    for (Index s = 0; s < this->M; ++s)
    {
      tmp.clear();
      SegmentIntersections(this->P, this->Grid, s, tmp);
      for (Index t : tmp)
      {
        if (t > s)
        {
          this->Add(s, t);
        }
      }
    }
  }

  // Points `moved` (ascending) have new positions in P: every segment next to one of them is
  // re-tested against all others. (Pairs of segments reflected together used to keep their
  // status untested, but a reflection rounds the coordinates, and on grid-like input with exact
  // touchings and collinear overlaps the exact predicates then answer differently: the
  // tracker drifted from the true count, a trial could report a drop that the applied move did
  // not give, and a 56-point fuzz input repeated one zero-displacement "improving" move 6,700
  // times up to the correction bound.)
  void Moved(const std::vector<Index>& moved)
  {
    this->Operations += static_cast<Index>(moved.size());
    for (Index k : moved)
    {
      if (!this->Grid.Covers(this->P[k]))
      {
        this->Rebuild();
        return;
      }
    }
    std::vector<Index>& changed = this->Changed;
    changed.clear();
    for (Index k : moved)
    {
      for (Index s : { k - 1, k })
      {
        if (s >= 0 && s < this->M && (changed.empty() || changed.back() < s))
        {
          changed.push_back(s);
        }
      }
    }
    if (!std::is_sorted(changed.begin(), changed.end()))
    {
      std::sort(changed.begin(), changed.end());
      changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    }
    for (Index s : changed)
    {
      this->Flag[s] = 1;
    }
    for (Index s : changed)
    {
      this->RemoveAll(s);
      this->Grid.Update(s, this->P[s], this->P[s + 1]);
    }
    std::vector<Index>& tmp = this->Tmp;
    for (Index s : changed)
    {
      tmp.clear();
      const Vec2& a = this->P[s];
      const Vec2& b = this->P[s + 1];
      this->Grid.Visit(a.cwiseMin(b), a.cwiseMax(b), [&](Index t) {
        ++this->Operations;
        // A pair of two changed segments is tested once, from the lower one.
        if (t == s || (this->Flag[t] && t < s))
        {
          return false;
        }
        if (PolylineSegmentsIntersect(this->P, s, t, false))
        {
          this->Add(std::min(s, t), std::max(s, t));
        }
        return false;
      });
    }
    for (Index s : changed)
    {
      this->Flag[s] = 0;
    }
  }

  std::vector<SelfIntersection> List() const
  {
    this->Operations += this->Pairs;
    std::vector<SelfIntersection> out;
    out.reserve(this->Pairs);
    for (Index s : this->Active)
    {
      std::vector<Index> others = this->Hits[s];
      std::sort(others.begin(), others.end());
      for (Index t : others)
      {
        if (t <= s)
        {
          continue;
        }
        SelfIntersection x;
        x.SegmentA = s;
        x.SegmentB = t;
        const SegmentMeeting m =
          SegmentIntersectionPoint(this->P[s], this->P[s + 1], this->P[t], this->P[t + 1]);
        x.Point = m.Point;
        x.ParamA = m.ParamA;
        x.ParamB = m.ParamB;
        out.push_back(x);
      }
    }
    return out;
  }

  // A hash of the set of intersecting pairs.
  std::uint64_t Signature() const
  {
    this->Operations += this->Pairs;
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](std::uint64_t v) {
      h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 1099511628211ull;
    };
    for (Index s : this->Active)
    {
      std::vector<Index> others = this->Hits[s];
      std::sort(others.begin(), others.end());
      for (Index t : others)
      {
        if (t > s)
        {
          mix(static_cast<std::uint64_t>(s) * 0x100000001b3ull + static_cast<std::uint64_t>(t));
        }
      }
    }
    mix(static_cast<std::uint64_t>(this->Pairs));
    return h;
  }

  // Elementary steps so far (segment pairs tested or removed, intersections listed or hashed):
  // the untangler's measure of time, which point moves alone understate where segments cross
  // many others (a centerline given out of order has O(n^2) intersections).
  mutable Index Operations = 0;

private:
  void Add(Index s, Index t)
  {
    if (this->Hits[s].empty())
    {
      this->Active.insert(s);
    }
    if (this->Hits[t].empty())
    {
      this->Active.insert(t);
    }
    this->Hits[s].push_back(t);
    this->Hits[t].push_back(s);
    ++this->Pairs;
  }

  // Removes the pairs of segment s.
  void RemoveAll(Index s)
  {
    auto& hs = this->Hits[s];
    this->Operations += static_cast<Index>(hs.size());
    for (Index t : hs)
    {
      auto& v = this->Hits[t];
      auto it = std::find(v.begin(), v.end(), s);
      if (it != v.end())
      {
        *it = v.back();
        v.pop_back();
      }
      if (v.empty())
      {
        this->Active.erase(t);
      }
      --this->Pairs;
    }
    hs.clear();
    this->Active.erase(s);
  }

  Polyline2& P;
  Index M = 0;
  SegmentGrid Grid;
  std::vector<std::vector<Index>> Hits;
  std::set<Index> Active;
  std::vector<char> Flag;
  std::vector<Index> Changed, Tmp;
  Index Pairs = 0;
};

void CountType(UntangleReport& r, TangleType t)
{
  switch (t)
  {
    case TangleType::Abutment:
      ++r.Abutments;
      break;
    case TangleType::Loop:
      ++r.Loops;
      break;
    case TangleType::Crossing:
      ++r.Crossings;
      break;
  }
}

// A correction to try: an event and its variant (tubemapTangles.h).
struct Move
{
  TangleEvent Event;
  bool LengthPreserving = false;
  bool Retract = false; // abutment: RetractAbutment
};

// What a move did.
struct Effect
{
  Index Count = 0;           // intersections after it
  double LengthLoss = 0.0;   // mm, >= 0 when the skeleton got shorter
  double Displacement = 0.0; // sum of squared point moves
};

// Order of preference between two moves from a state with `current` intersections: moves
// that lower the count come first, and among those the one that loses the least length
// (lengths within 0.05 mm count as equal), then the lower count; otherwise the lower count.
// Last, the smaller displacement.
bool Better(const Effect& a, const Effect& b, Index current)
{
  const bool ha = a.Count < current, hb = b.Count < current;
  if (ha != hb)
  {
    return ha;
  }
  if (ha && std::abs(a.LengthLoss - b.LengthLoss) > 0.05)
  {
    return a.LengthLoss < b.LengthLoss;
  }
  if (a.Count != b.Count)
  {
    return a.Count < b.Count;
  }
  // Within 1 micrometre the lengths count as equal; then the smaller change wins.
  if (std::abs(a.LengthLoss - b.LengthLoss) > 1e-3)
  {
    return a.LengthLoss < b.LengthLoss;
  }
  return a.Displacement < b.Displacement;
}

// Applies moves and takes them back, keeping the tracker in step.
class Mover
{
public:
  Mover(Polyline2& points, IntersectionTracker& tracker)
    : P(points)
    , T(tracker)
  {
  }

  // Points moved by all applies and reverts so far (the untangler's work measure).
  Index Work = 0;

  Effect Apply(const Move& m)
  {
    const TangleEvent& ev = m.Event;
    this->Touched =
      ev.Type == TangleType::Abutment ? std::vector<Index>{ ev.OffendingPoint } : ev.Region();
    this->Work += static_cast<Index>(this->Touched.size());
    this->Saved.resize(this->Touched.size());
    for (std::size_t i = 0; i < this->Touched.size(); ++i)
    {
      this->Saved[i] = this->P[this->Touched[i]];
    }
    const double before = this->TouchedLength();
    if (!m.Retract || !RetractAbutment(this->P, ev))
    {
      ApplyCorrection(this->P, ev, m.LengthPreserving);
    }
    this->T.Moved(this->Touched);
    Effect e;
    e.Count = this->T.Count();
    e.LengthLoss = before - this->TouchedLength();
    for (std::size_t i = 0; i < this->Touched.size(); ++i)
    {
      e.Displacement += (this->P[this->Touched[i]] - this->Saved[i]).squaredNorm();
    }
    return e;
  }

  void Revert()
  {
    this->Work += static_cast<Index>(this->Touched.size());
    for (std::size_t i = 0; i < this->Touched.size(); ++i)
    {
      this->P[this->Touched[i]] = this->Saved[i];
    }
    this->T.Moved(this->Touched);
  }

private:
  // Length of the segments next to the touched points (the only ones a move changes).
  double TouchedLength() const
  {
    const Index n = static_cast<Index>(this->P.size());
    double l = 0.0;
    Index last = -1;
    for (Index k : this->Touched)
    {
      for (Index s : { k - 1, k })
      {
        if (s >= 0 && s + 1 < n && s > last)
        {
          l += (this->P[s + 1] - this->P[s]).norm();
          last = s;
        }
      }
    }
    return l;
  }

  Polyline2& P;
  IntersectionTracker& T;
  std::vector<Index> Touched;
  Polyline2 Saved;
};

// Tries every move, returns the index of the best by Better() (-1 for none) and its effect.
// Moves whose resulting intersection set is in `tabu` are skipped when `useTabu`.
Index BestMove(Mover& mover, const IntersectionTracker& tracker, const std::vector<Move>& moves,
  Effect& bestEffect, const std::unordered_map<std::uint64_t, int>* tabu = nullptr)
{
  Index best = -1;
  const Index current = tracker.Count();
  for (std::size_t c = 0; c < moves.size(); ++c)
  {
    const Effect e = mover.Apply(moves[c]);
    // A move that moves no point changes nothing: never chosen (it could only repeat).
    const bool allowed = e.Displacement > 0.0 &&
      (!tabu || tabu->find(tracker.Signature()) == tabu->end());
    mover.Revert();
    if (allowed && (best < 0 || Better(e, bestEffect, current)))
    {
      best = static_cast<Index>(c);
      bestEffect = e;
      if (e.Count == 0 && e.LengthLoss <= 1e-3)
      {
        break;
      }
    }
  }
  return best;
}

// The paper's operation and its length-preserving variant for one event.
std::vector<Move> Variants(const TangleEvent& ev, bool lengthPreserving)
{
  std::vector<Move> v = { { ev, false, false } };
  if (lengthPreserving)
  {
    v.push_back({ ev, true, false });
    if (ev.Type == TangleType::Abutment && ev.PokedSegment >= 0)
    {
      v.push_back({ ev, false, true });
    }
  }
  return v;
}

// Candidate corrections for the fallback, around the first intersections in path order.
std::vector<Move> FallbackCandidates(const Polyline2& P, const std::vector<SelfIntersection>& xs,
  const std::vector<TangleEvent>& events, bool lengthPreserving)
{
  constexpr std::size_t MaxEvents = 12;
  constexpr std::size_t MaxIntersections = 8;
  const Index n = static_cast<Index>(P.size());
  std::vector<Move> moves;
  std::size_t taken = 0;
  for (const TangleEvent& ev : events)
  {
    if (ev.Degenerate)
    {
      continue;
    }
    for (const Move& m : Variants(ev, lengthPreserving))
    {
      moves.push_back(m);
    }
    if (++taken >= MaxEvents)
    {
      break;
    }
  }
  // Intersections in path order (by their first segment): xs is sorted that way.
  std::size_t used = 0;
  for (std::size_t i = 0; i < xs.size() && used < MaxIntersections; ++i)
  {
    const SelfIntersection& x = xs[i];
    const Index a = x.SegmentA, b = x.SegmentB;
    if (b - a < 2)
    {
      continue;
    }
    ++used;
    TangleEvent loop;
    loop.Type = TangleType::Loop;
    loop.First = loop.Second = static_cast<Index>(i);
    loop.Runs.push_back({ a + 1, b });
    loop.AxisFrom = x.Point;
    // Axis 1: through the span's median point (the paper's loop axis).
    loop.AxisTo = P[(a + 1 + b) / 2];
    if ((loop.AxisTo - loop.AxisFrom).squaredNorm() > 0.0)
    {
      for (const Move& m : Variants(loop, lengthPreserving))
      {
        moves.push_back(m);
      }
    }
    // Axis 2: the bisector of the way out along segment a and the way back along segment b,
    // which maps one onto the other: locally the exact "smoothing" of the crossing.
    Vec2 u = P[a + 1] - P[a], w = P[b] - P[b + 1];
    if (u.squaredNorm() > 0.0 && w.squaredNorm() > 0.0)
    {
      u.normalize();
      w.normalize();
      Vec2 bis = u + w;
      if (bis.squaredNorm() < 1e-24)
      {
        bis = Vec2(-u.y(), u.x());
      }
      loop.AxisTo = x.Point + bis;
      for (const Move& m : Variants(loop, lengthPreserving))
      {
        moves.push_back(m);
      }
    }
    // Averaging (or mirroring) each end point of the two segments.
    for (Index c : { a, a + 1, b, b + 1 })
    {
      if (c >= 1 && c <= n - 2)
      {
        TangleEvent ab;
        ab.Type = TangleType::Abutment;
        ab.First = ab.Second = static_cast<Index>(i);
        ab.OffendingPoint = c;
        for (const Move& m : Variants(ab, lengthPreserving))
        {
          moves.push_back(m);
        }
      }
    }
  }
  return moves;
}

// Length recovery (see header): position-based distance-constraint sweeps that move the end
// points of segments shorter than their target back towards it, one point at a time, each
// move checked so that it creates no intersection. Returns the number of moves made.
Index RecoverSegmentLengths(Polyline2& P, const std::vector<double>& target, int sweeps)
{
  const Index n = static_cast<Index>(P.size());
  SegmentGrid grid;
  grid.Build(P);
  Index moves = 0;
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    Index moved = 0;
    for (Index s = 0; s + 1 < n; ++s)
    {
      const Vec2 d = P[s + 1] - P[s];
      const double l = d.norm();
      if (!(l > 0.0) || std::abs(l - target[s]) <= 1e-6 * target[s])
      {
        continue;
      }
      const Vec2 half = 0.5 * (target[s] - l) / l * d;
      for (const auto& [k, step] :
        { std::pair<Index, Vec2>(s, -half), std::pair<Index, Vec2>(s + 1, half) })
      {
        const Vec2 q = P[k] + step;
        if (PointMoveCreatesIntersection(P, grid, k, q))
        {
          continue;
        }
        grid.MovePoint(P, k, q);
        ++moved;
      }
    }
    moves += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return moves;
}

// Distance between segments [a, b] and [c, d] that do not intersect.
double SegmentGap(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  auto toSegment = [](const Vec2& p, const Vec2& u, const Vec2& v) {
    const Vec2 e = v - u;
    const double l2 = e.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((p - u).dot(e) / l2, 0.0, 1.0) : 0.0;
    return (u + t * e - p).norm();
  };
  return std::min({ toSegment(a, c, d), toSegment(b, c, d), toSegment(c, a, b), toSegment(d, a, b) });
}

// The tolerance of NearlyTouches: far above the rounding of a coordinate (1e-16 of the
// extent), far below any gap that matters.
double TouchTolerance(const Polyline2& P)
{
  Vec2 lo = P[0], hi = P[0];
  for (const Vec2& p : P)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 1e-12 * std::max((hi - lo).maxCoeff(), 1e-300);
}

// True when two non-adjacent segments, apart by the exact predicates, are closer than `eps`.
// Such a result is intersection-free only by the last bits of its coordinates: a later step
// that rounds them (the layout's length-restoring scale, smoothing) can make the pair cross.
// (Fuzz finding: a dense-grid layout left two strands 1e-16 apart along 2 mm, and the
// restoring scale by 1.088 made them cross twice.)
bool NearlyTouches(const Polyline2& P, double eps)
{
  const Index m = static_cast<Index>(P.size()) - 1;
  SegmentGrid grid;
  grid.Build(P);
  const Vec2 pad(eps, eps);
  for (Index s = 0; s < m; ++s)
  {
    const Vec2& a = P[s];
    const Vec2& b = P[s + 1];
    const bool hit = grid.Visit(a.cwiseMin(b) - pad, a.cwiseMax(b) + pad, [&](Index t) {
      return t > s + 1 && SegmentGap(a, b, P[t], P[t + 1]) < eps;
    });
    if (hit)
    {
      return true;
    }
  }
  return false;
}

// The last resort: scale all turning angles by f (see header).
// A segment the corrections shrank below 1e-9 of its input length `target` gets that length
// back (so a collapsed curve unbends to its input length, not to a point).
double Unbend(Polyline2& points, const std::vector<double>& target)
{
  const Index n = static_cast<Index>(points.size());
  const std::vector<double> theta = TurningAngles(points);
  std::vector<double> length(n - 1);
  double total = 0.0;
  for (Index k = 0; k + 1 < n; ++k)
  {
    length[k] = (points[k + 1] - points[k]).norm();
    if (!(length[k] > 1e-9 * target[k]))
    {
      length[k] = target[k];
    }
    total += length[k];
  }
  const double mean = total / static_cast<double>(n - 1);
  const Vec2 d0 = points[1] - points[0];
  const double heading0 = d0.squaredNorm() > 0.0 ? std::atan2(d0.y(), d0.x()) : 0.0;
  Polyline2 trial(n);
  for (int step = 9; step >= 0; --step)
  {
    const double f = 0.1 * step;
    trial[0] = points[0];
    double heading = heading0;
    for (Index k = 0; k + 1 < n; ++k)
    {
      heading += f * theta[k];
      if (step == 0)
      {
        // Exactly along +x: strictly increasing x, never self-intersecting.
        const double l = std::max({ length[k], 1e-9 * mean,
          1e-12 * (std::abs(trial[k].x()) + total) });
        trial[k + 1] = Vec2(trial[k].x() + l, trial[0].y());
      }
      else
      {
        trial[k + 1] = trial[k] + length[k] * Vec2(std::cos(heading), std::sin(heading));
      }
    }
    if (step == 0 || (!HasSelfIntersections(trial) && !NearlyTouches(trial, TouchTolerance(trial))))
    {
      points = trial;
      return f;
    }
  }
  return 0.0;
}

// The untangling loop on a polyline without repeated consecutive points (see header).
void UntangleDistinct(Polyline2& P, const UntangleOptions& options, UntangleReport& report,
  const ProgressCallback& progress)
{
  report.LengthBefore = PolylineLength(P);

  std::vector<double> target(P.size() - 1);
  for (std::size_t k = 0; k + 1 < P.size(); ++k)
  {
    target[k] = (P[k + 1] - P[k]).norm();
  }
  IntersectionTracker tracker(P);
  report.InitialIntersections = tracker.Count();
  const Index i0 = report.InitialIntersections;
  const Index bound = options.MaxIterations > 0 ? options.MaxIterations : 200 + 20 * i0;
  const Index window = options.StallWindow > 0 ? options.StallWindow : 50 + i0 / 2;
  const Index nPoints = static_cast<Index>(P.size());
  const Index workBudget = options.WorkBudget > 0 ? options.WorkBudget : 2000 * nPoints + 20000000;
  const Index operationBudget =
    options.OperationBudget > 0 ? options.OperationBudget : 5000 * nPoints + 100000000;
  report.IterationBound = bound;

  std::unordered_map<std::uint64_t, int> seen;    // for stall detection (reset by the fallback)
  std::unordered_map<std::uint64_t, int> visited; // every intersection set met (tabu for lateral moves)
  Mover mover(P, tracker);
  Index best = tracker.Count();
  Index sinceBest = 0;
  Index uphill = 0;
  bool needLastResort = false;
  const bool lp = options.LengthPreserving;
  for (int pass = 0; pass < 2; ++pass)
  {
    while (tracker.Count() > 0)
    {
      if (report.Iterations >= bound ||
        (options.Fallback && (mover.Work > workBudget || tracker.Operations > operationBudget)))
      {
        report.HitIterationBound = true;
        needLastResort = options.Fallback;
        break;
      }
      if (report.Iterations % 32 == 0)
      {
        ReportProgress(progress, std::min(0.99, static_cast<double>(report.Iterations) / bound));
      }
      const Index current = tracker.Count();
      const std::vector<SelfIntersection> xs = tracker.List();
      const std::vector<TangleEvent> events = ClassifyIntersections(P, xs);
      const std::uint64_t signature = tracker.Signature();
      ++visited[signature];
      const int repeats = ++seen[signature];
      const bool stalled = repeats > options.StallRepeats || sinceBest > window;

      // 1. The paper's choice (best of its two variants) when it lowers the count.
      const Index chosen = SelectCorrection(events);
      std::vector<Move> paper;
      Effect paperEffect;
      Index paperBest = -1;
      if (chosen >= 0)
      {
        paper = Variants(events[chosen], lp);
        paperBest = BestMove(mover, tracker, paper, paperEffect);
      }
      Move apply;
      bool isFallback = false;
      if (!options.Fallback)
      {
        // The paper's loop only.
        if (paperBest < 0)
        {
          break;
        }
        apply = paper[paperBest];
      }
      else if (paperBest >= 0 && (paperEffect.Count < current || (!options.GuardPaperChoice && !stalled)))
      {
        apply = paper[paperBest];
      }
      else
      {
        // 2. Any candidate that lowers the count.
        const std::vector<Move> candidates = FallbackCandidates(P, xs, events, lp);
        Effect e;
        const Index c = BestMove(mover, tracker, candidates, e);
        if (c >= 0 && e.Count < current)
        {
          apply = candidates[c];
          isFallback = true;
        }
        else if (paperBest >= 0 && !stalled)
        {
          // 3. The paper's choice even though it does not help (the paper always applies it).
          apply = paper[paperBest];
        }
        else
        {
          // 4. Stalled: a count-neutral move to an intersection set not met before.
          ++report.Stalls;
          Effect le;
          const Index l = BestMove(mover, tracker, candidates, le, &visited);
          // No count-neutral move: an uphill one (to a new intersection set), a limited number
          // of times.
          if (l < 0 || (le.Count > current && ++uphill > 10 + i0 / 4))
          {
            needLastResort = true;
            break;
          }
          apply = candidates[l];
          isFallback = true;
          seen.clear();
          sinceBest = 0;
        }
      }
      CountType(report, apply.Event.Type);
      mover.Apply(apply);
      if (isFallback)
      {
        ++report.FallbackCorrections;
      }
      ++report.Iterations;
      if (tracker.Count() < best)
      {
        best = tracker.Count();
        sinceBest = 0;
      }
      else
      {
        ++sinceBest;
      }
    }
    if (needLastResort)
    {
      break;
    }
    // Verify with an independent full search; continue if the incremental record was off.
    if (CountSelfIntersections(P) == 0 || report.Iterations >= bound)
    {
      break;
    }
    tracker.Rebuild();
  }
  // A collapsed segment (a correction put two points onto each other) is not a valid result
  // either: the last resort gives it its input length back.
  bool collapsed = false;
  for (std::size_t k = 0; k + 1 < P.size(); ++k)
  {
    collapsed = collapsed || !((P[k + 1] - P[k]).norm() > 1e-9 * target[k]);
  }
  // Nor is one whose strands touch to the last bits (see NearlyTouches).
  if (options.Fallback &&
    (needLastResort || collapsed || CountSelfIntersections(P) > 0 ||
      NearlyTouches(P, TouchTolerance(P))))
  {
    report.UnbendFactor = Unbend(P, target);
  }
  report.FinalIntersections = CountSelfIntersections(P);
  report.Work = mover.Work;
  report.Operations = tracker.Operations;
  report.LengthBeforeRecovery = PolylineLength(P);
  if (options.RecoverySweeps > 0 && report.FinalIntersections == 0)
  {
    // The recovery's moves are checked by exact predicates only; if they brought two strands
    // into touching distance, its result is not taken.
    const Polyline2 before = P;
    report.RecoveryMoves = RecoverSegmentLengths(P, target, options.RecoverySweeps);
    if (options.Fallback && NearlyTouches(P, TouchTolerance(P)))
    {
      P = before;
      report.RecoveryMoves = 0;
    }
  }
  report.FinalIntersections = CountSelfIntersections(P);
  report.LengthAfter = PolylineLength(P);
}

// Spreads the input points that were merged into one back along the curve (see header): a
// run of r + 1 equal input points at merged point j takes the first half of the merged segment
// (j, j + 1), evenly, the last run the second half of the segment before it. The points stay
// on the untangled polyline, so its shape, its length and its intersection set are unchanged.
Polyline2 SpreadMergedPoints(const Polyline2& merged, const std::vector<Index>& owner)
{
  const Index n = static_cast<Index>(owner.size());
  const Index m = static_cast<Index>(merged.size());
  Polyline2 out(n);
  Index i0 = 0;
  while (i0 < n)
  {
    const Index j = owner[i0];
    Index i1 = i0;
    while (i1 + 1 < n && owner[i1 + 1] == j)
    {
      ++i1;
    }
    const Index r = i1 - i0;
    for (Index k = 0; k <= r; ++k)
    {
      if (r == 0)
      {
        out[i0] = merged[j];
      }
      else if (j + 1 < m)
      {
        const double t = 0.5 * static_cast<double>(k) / static_cast<double>(r + 1);
        out[i0 + k] = merged[j] + t * (merged[j + 1] - merged[j]);
      }
      else
      {
        const double t = 0.5 + 0.5 * static_cast<double>(k + 1) / static_cast<double>(r + 1);
        out[i0 + k] = k == r ? merged[j] : merged[j - 1] + t * (merged[j] - merged[j - 1]);
      }
    }
    i0 = i1 + 1;
  }
  return out;
}
}

Skeleton2 Untangle(const Skeleton2& input, const UntangleOptions& options,
  UntangleReport* reportOut, const ProgressCallback& progress)
{
  ValidateSkeleton(input, "skeleton");
  if (options.MaxIterations < 0 || options.StallWindow < 0 || options.StallRepeats < 0)
  {
    throw Error("untangling: iteration bound, stall window and stall repeats must be >= 0");
  }
  UntangleReport report;
  Skeleton2 out = input;
  const Index n = static_cast<Index>(input.Points.size());
  // Repeated consecutive points: merged (owner[i] = merged index of input point i).
  Polyline2 merged;
  std::vector<Index> owner(n);
  for (Index i = 0; i < n; ++i)
  {
    if (merged.empty() || input.Points[i] != merged.back())
    {
      merged.push_back(input.Points[i]);
    }
    owner[i] = static_cast<Index>(merged.size()) - 1;
  }
  const Index m = static_cast<Index>(merged.size());
  if (m == n)
  {
    UntangleDistinct(out.Points, options, report, progress);
  }
  else
  {
    // ValidateSkeleton refuses zero total length, so at least 2 distinct points remain.
    report.MergedPoints = n - m;
    if (m >= 3)
    {
      UntangleDistinct(merged, options, report, progress);
    }
    else
    {
      report.LengthBefore = report.LengthBeforeRecovery = report.LengthAfter =
        PolylineLength(merged);
    }
    report.InitialIntersections = CountSelfIntersections(input.Points);
    out.Points = SpreadMergedPoints(merged, owner);
    report.FinalIntersections = CountSelfIntersections(out.Points);
    if (options.Fallback && report.FinalIntersections > 0)
    {
      // Rounding of a spread point can touch a nearby strand: the last resort on the full curve.
      std::vector<double> length(n - 1);
      for (Index k = 0; k + 1 < n; ++k)
      {
        length[k] = (out.Points[k + 1] - out.Points[k]).norm();
      }
      report.UnbendFactor = std::min(report.UnbendFactor, Unbend(out.Points, length));
      report.FinalIntersections = CountSelfIntersections(out.Points);
    }
    report.LengthAfter = PolylineLength(out.Points);
  }
  if (options.Fallback && report.FinalIntersections > 0)
  {
    // Not reached (the straight last resort cannot intersect itself); refuse rather than
    // return a tangled result.
    throw Error("untangling: " + std::to_string(report.FinalIntersections) +
      " self-intersections remain after the last resort");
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
