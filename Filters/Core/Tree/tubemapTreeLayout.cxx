// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTreeLayout.h"

#include "tubemapError.h"
#include "tubemapLengthen.h"
#include "tubemapPredicates2D.h"
#include "tubemapProjection.h"
#include "tubemapSelfIntersections.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tubemap
{
namespace
{
constexpr double Pi = 3.141592653589793;
// Past this many Clearance of arc length from their shared node, segments sharing a node must
// be Clearance apart too (closer to it they may meet at any angle).
constexpr double AdjacentExclusion = 3.0;

Vec2 Rotate(const Vec2& v, double a)
{
  const double c = std::cos(a), s = std::sin(a);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// Unit direction from the start of `p` to its point at arc length a (clamped to the length).
template <class P>
typename P::value_type DirectionFromStart(const P& p, double a, bool fromEnd)
{
  using V = typename P::value_type;
  const std::size_t n = p.size();
  auto at = [&](std::size_t k) -> const V& { return fromEnd ? p[n - 1 - k] : p[k]; };
  double acc = 0.0;
  V q = at(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    const double l = (at(k + 1) - at(k)).norm();
    if (acc + l >= a)
    {
      q = at(k) + (l > 0.0 ? (a - acc) / l : 0.0) * (at(k + 1) - at(k));
      break;
    }
    acc += l;
  }
  V d = q - at(0);
  const double dn = d.norm();
  return dn > 0.0 ? V(d / dn) : d;
}

template <class P>
double Length(const P& p)
{
  double L = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
  {
    L += (p[k + 1] - p[k]).norm();
  }
  return L;
}

template <class P>
double AngleAt(const CenterlineTree& tree, const std::vector<P>& seg, Index child, double arc)
{
  using V = typename P::value_type;
  const Index node = tree.Segments[child].StartNode;
  const Index parent = tree.Nodes[node].Parent;
  const P& c = seg[child];
  const V dc = DirectionFromStart(c, std::min(arc, 0.5 * Length(c)), false);
  V din;
  if (parent >= 0)
  {
    const P& p = seg[parent];
    din = -DirectionFromStart(p, std::min(arc, 0.5 * Length(p)), true);
  }
  else
  {
    const P& f = seg[tree.Nodes[node].Children.front()];
    din = -DirectionFromStart(f, std::min(arc, 0.5 * Length(f)), false);
  }
  return std::acos(std::clamp(din.dot(dc), -1.0, 1.0));
}

// Boxes "meet" when they are at most `margin` apart along each axis (a cheap superset of
// the Euclidean test: this runs for every pair of edges).
using Box = Eigen::AlignedBox2d;
bool Meets(const Box& a, const Box& b, double margin)
{
  return (a.min().array() <= b.max().array() + margin).all() &&
    (b.min().array() <= a.max().array() + margin).all();
}

Box BoxOf(const Polyline2& p)
{
  Box b;
  for (const Vec2& q : p)
  {
    b.extend(q);
  }
  return b;
}

double SegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  return std::min(std::min(PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d)),
    std::min(PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)));
}

// One segment's polyline with its arc lengths and which end (if any) is the node it shares
// with the other segment of a pair.
struct Side
{
  const Polyline2* P = nullptr;
  const std::vector<double>* Arc = nullptr;
  int Shared = 0; // 0: none, 1: start, 2: end
  // Arc length from the shared node to edge e's nearer end.
  double FromShared(std::size_t e) const
  {
    return this->Shared == 1 ? (*this->Arc)[e] : this->Arc->back() - (*this->Arc)[e + 1];
  }
  bool AtShared(std::size_t e) const
  {
    return (this->Shared == 1 && e == 0) || (this->Shared == 2 && e + 2 == this->P->size());
  }
};

// Tests a pair of segments by the rules of step 3. Returns the number of failing edge pairs
// (stops at the first when `stop`); minDist gets the least distance of edge pairs that fall
// under the clearance rule; work (if given) counts the edge pairs looked at.
Index PairConflicts(const Side& a, const Side& b, double clearance, bool stop, double* minDist,
  Index* work = nullptr)
{
  const Polyline2& p = *a.P;
  const Polyline2& q = *b.P;
  const bool adjacent = a.Shared != 0;
  const double exclusion = AdjacentExclusion * clearance;
  Index fails = 0;
  for (std::size_t e = 0; e + 1 < p.size(); ++e)
  {
    if (work)
    {
      *work += static_cast<Index>(q.size() - 1); // the row of edge pairs looked at next
    }
    const Box be(p[e].cwiseMin(p[e + 1]), p[e].cwiseMax(p[e + 1]));
    for (std::size_t f = 0; f + 1 < q.size(); ++f)
    {
      const Box bf(q[f].cwiseMin(q[f + 1]), q[f].cwiseMax(q[f + 1]));
      // Pairs farther apart than the clearance (or than the least distance met so far) can
      // neither touch nor lower it.
      if (!Meets(be, bf, minDist ? std::max(clearance, *minDist) : clearance))
      {
        continue;
      }
      bool fail = false;
      const bool clearanceRule =
        !adjacent || (a.FromShared(e) >= exclusion && b.FromShared(f) >= exclusion);
      if (adjacent && a.AtShared(e) && b.AtShared(f))
      {
        const Vec2& x = a.Shared == 1 ? p[e + 1] : p[e];
        const Vec2& y = b.Shared == 1 ? q[f + 1] : q[f];
        const Vec2& node = a.Shared == 1 ? p[e] : p[e + 1];
        fail = AdjacentSegmentsOverlap(x, node, y);
      }
      else if (SegmentsIntersect(p[e], p[e + 1], q[f], q[f + 1]))
      {
        fail = true;
      }
      else if (clearanceRule && (clearance > 0.0 || (minDist && !adjacent)))
      {
        const double d = SegmentDistance(p[e], p[e + 1], q[f], q[f + 1]);
        if (minDist && !adjacent)
        {
          *minDist = std::min(*minDist, d);
        }
        fail = d < clearance;
      }
      if (fail)
      {
        ++fails;
        if (stop)
        {
          return fails;
        }
      }
    }
  }
  return fails;
}

// Which end of segment a is shared with segment b: 0 none, 1 start, 2 end.
int SharedEnd(const CenterlineTree& t, Index a, Index b)
{
  const auto& sa = t.Segments[a];
  const auto& sb = t.Segments[b];
  if (sa.StartNode == sb.StartNode || sa.StartNode == sb.EndNode)
  {
    return 1;
  }
  return sa.EndNode == sb.StartNode ? 2 : 0;
}

class Placer
{
public:
  Placer(const CenterlineTree& t, const TreeLayoutOptions& o)
    : T(t)
    , O(o)
    , Pts(t.Segments.size())
    , Arc(t.Segments.size())
    , BoxOfSeg(t.Segments.size())
    , Placed(t.Segments.size(), false)
  {
  }

  // Places segment s with points `pts` if it is simple and passes against every placed
  // segment. (A rotation rounds the points: a shape apart from itself by a few ulps, as the
  // untangling of a 3D fold-back can leave it, may touch itself once rotated.) Fails, and
  // sets Exhausted, once Work exceeds Budget.
  bool TryPlace(Index s, const Polyline2& pts)
  {
    this->Work += static_cast<Index>(pts.size());
    this->Exhausted = this->Exhausted || this->Work > this->Budget;
    if (this->Exhausted)
    {
      return false;
    }
    const Box b = BoxOf(pts);
    const std::vector<double> arc = CumulativeArcLength(pts);
    for (std::size_t o = 0; o < this->Pts.size(); ++o)
    {
      if (!this->Placed[o] || !Meets(b, this->BoxOfSeg[o], this->O.Clearance))
      {
        continue;
      }
      const int sa = SharedEnd(this->T, s, static_cast<Index>(o));
      const int sb = sa == 0 ? 0 : SharedEnd(this->T, static_cast<Index>(o), s);
      if (PairConflicts(Side{ &pts, &arc, sa }, Side{ &this->Pts[o], &this->Arc[o], sb },
            this->O.Clearance, true, nullptr, &this->Work) > 0)
      {
        return false;
      }
    }
    if (HasSelfIntersections(pts)) // last: most tries fail against other segments first
    {
      return false;
    }
    this->Pts[s] = pts;
    this->Arc[s] = arc;
    this->BoxOfSeg[s] = b;
    this->Placed[s] = true;
    return true;
  }

  const CenterlineTree& T;
  const TreeLayoutOptions& O;
  std::vector<Polyline2> Pts;
  std::vector<std::vector<double>> Arc;
  std::vector<Box> BoxOfSeg;
  std::vector<bool> Placed;
  Index Work = 0;   // edge pairs looked at (and points tried)
  Index Budget = 0; // shared by all the tries of one layout
  bool Exhausted = false;
};

// All failing edge pairs of a complete layout (every pair of segments, and each segment's own
// self-intersections); minDist gets the least distance between segments sharing no node.
Index CountConflicts(const CenterlineTree& t, const std::vector<Polyline2>& pts,
  double clearance, double* minDist)
{
  std::vector<std::vector<double>> arc(pts.size());
  std::vector<Box> box(pts.size());
  for (std::size_t s = 0; s < pts.size(); ++s)
  {
    arc[s] = CumulativeArcLength(pts[s]);
    box[s] = BoxOf(pts[s]);
  }
  Index fails = 0;
  for (std::size_t a = 0; a < pts.size(); ++a)
  {
    fails += CountSelfIntersections(pts[a]);
    for (std::size_t b = a + 1; b < pts.size(); ++b)
    {
      if (!Meets(box[a], box[b], minDist ? std::max(clearance, *minDist) : clearance))
      {
        continue; // too far apart to touch, to fail the clearance, or to lower minDist
      }
      const int sa = SharedEnd(t, static_cast<Index>(a), static_cast<Index>(b));
      const int sb = sa == 0 ? 0 : SharedEnd(t, static_cast<Index>(b), static_cast<Index>(a));
      fails += PairConflicts(
        Side{ &pts[a], &arc[a], sa }, Side{ &pts[b], &arc[b], sb }, clearance, false, minDist);
    }
  }
  return fails;
}

double EdgeAngle(const Polyline2& p, std::size_t k)
{
  const Vec2 d = p[k + 1] - p[k];
  return std::atan2(d.y(), d.x());
}

// Edge k's direction angle relative to edge 0, unwrapped (the sum of the turning angles).
std::vector<double> CumulativeTurning(const Polyline2& shape)
{
  const std::vector<double> turn = TurningAngles(shape);
  std::vector<double> c(shape.size() - 1, 0.0);
  for (std::size_t k = 1; k < c.size(); ++k)
  {
    c[k] = c[k - 1] + turn[k];
  }
  return c;
}

// The segment's shape, from the origin, with edge k at angle start + f c_k (chords kept).
Polyline2 Rebend(const Polyline2& shape, double f, double start)
{
  const std::vector<double> c = CumulativeTurning(shape);
  Polyline2 out(shape.size(), Vec2::Zero());
  for (std::size_t k = 0; k + 1 < shape.size(); ++k)
  {
    const double angle = start + f * c[k];
    out[k + 1] = out[k] + (shape[k + 1] - shape[k]).norm() * Vec2(std::cos(angle), std::sin(angle));
  }
  return out;
}

// Every turning angle multiplied by f, the first edge's direction kept.
Polyline2 Unbend(const Polyline2& shape, double f)
{
  const Vec2 d = shape[1] - shape[0];
  return Rebend(shape, f, std::atan2(d.y(), d.x()));
}

// The shape unbent just enough that all its edge directions lie in [lo, hi] (centred there).
Polyline2 BendInto(const Polyline2& shape, double lo, double hi)
{
  const std::vector<double> c = CumulativeTurning(shape);
  const auto [cmin, cmax] = std::minmax_element(c.begin(), c.end());
  const double w = *cmax - *cmin;
  const double f = w > hi - lo ? (hi - lo) / w : 1.0;
  return Rebend(shape, f, 0.5 * (lo + hi) - 0.5 * f * (*cmin + *cmax));
}

// The fan layout of step 4 (straight segments in nested angular intervals).
std::vector<Polyline2> FanLayout(const CenterlineTree& t, const std::vector<Polyline2>& shape,
  const Vec2& root)
{
  const std::size_t ns = t.Segments.size();
  std::vector<double> leaves(ns, 0.0);
  for (std::size_t s = ns; s-- > 0;)
  {
    const auto& ch = t.ChildSegments(static_cast<Index>(s));
    leaves[s] = ch.empty() ? 1.0 : leaves[s];
    if (t.Segments[s].Parent >= 0)
    {
      leaves[t.Segments[s].Parent] += leaves[s];
    }
  }
  auto initialAngle = [&](Index s) {
    const Vec2 d = DirectionFromStart(shape[s], 1e300, false);
    return std::atan2(d.y(), d.x());
  };
  std::vector<double> lo(ns), hi(ns);
  // Splits [a, b] among `children` in proportion to their ends, ordered by their step-1
  // angle relative to `reference` (wrapped to [0, 2 pi) when `positive`, else (-pi, pi]),
  // each with a gap of 5 % of its share on both sides and at most 0.9 pi wide.
  auto share = [&](std::vector<Index> children, double a, double b, double reference,
                 bool positive) {
    auto key = [&](Index c) {
      const double r = std::remainder(initialAngle(c) - reference, 2.0 * Pi);
      return positive && r < 0.0 ? r + 2.0 * Pi : r;
    };
    std::stable_sort(
      children.begin(), children.end(), [&](Index x, Index y) { return key(x) < key(y); });
    double total = 0.0;
    for (const Index c : children)
    {
      total += leaves[c];
    }
    double at = a;
    for (const Index c : children)
    {
      const double w = (b - a) * leaves[c] / total;
      const double mid = at + 0.5 * w;
      const double half = std::min(0.45 * w, 0.45 * Pi);
      lo[c] = mid - half;
      hi[c] = mid + half;
      at += w;
    }
  };
  const auto& rootChildren = t.Nodes[0].Children;
  const double a0 = initialAngle(rootChildren.front());
  if (rootChildren.size() == 1)
  {
    lo[rootChildren.front()] = a0 - 0.45 * Pi;
    hi[rootChildren.front()] = a0 + 0.45 * Pi;
  }
  else
  {
    double total = 0.0;
    for (const Index c : rootChildren)
    {
      total += leaves[c];
    }
    const double start = a0 - Pi * leaves[rootChildren.front()] / total;
    share(rootChildren, start, start + 2.0 * Pi, a0, true);
  }
  std::vector<Polyline2> out(ns);
  std::vector<Vec2, Eigen::aligned_allocator<Vec2>> node(t.Nodes.size(), root);
  for (std::size_t s = 0; s < ns; ++s)
  {
    const Polyline2 bent = BendInto(shape[s], lo[s], hi[s]);
    const Vec2 start = node[t.Segments[s].StartNode];
    out[s].resize(bent.size());
    for (std::size_t k = 0; k < bent.size(); ++k)
    {
      out[s][k] = start + bent[k];
    }
    out[s][0] = start;
    node[t.Segments[s].EndNode] = out[s].back();
    const auto& ch = t.ChildSegments(static_cast<Index>(s));
    if (!ch.empty())
    {
      const Vec2 d = shape[s][shape[s].size() - 2] - shape[s].back(); // the end, backwards
      share(ch, lo[s], hi[s], std::atan2(-d.y(), -d.x()), false);
    }
  }
  return out;
}
}

double JunctionAngle2D(const CenterlineTree& tree, const std::vector<Polyline2>& segments,
  Index child, double angleArc)
{
  return AngleAt(tree, segments, child, angleArc);
}

double JunctionAngle3D(const CenterlineTree& tree, Index child, double angleArc)
{
  std::vector<Polyline3> seg;
  seg.reserve(tree.Segments.size());
  for (const auto& s : tree.Segments)
  {
    seg.push_back(s.Points);
  }
  return AngleAt(tree, seg, child, angleArc);
}

TreeLayout ComputeTreeLayout(
  const CenterlineTree& tree, const TreeLayoutOptions& options, TreeLayoutReport* report)
{
  ValidateCenterlineTree(tree);
  ValidateViewPlane(options.View);
  if (!(std::isfinite(options.Clearance) && options.Clearance >= 0.0))
  {
    throw Error("tree layout: the clearance must be a finite number >= 0");
  }
  if (!(options.AngleStep > 0.0 && options.AngleStep <= 0.5 * Pi))
  {
    throw Error("tree layout: the angle step must be in (0, pi/2]");
  }
  if (!(std::isfinite(options.AngleArc) && options.AngleArc > 0.0))
  {
    throw Error("tree layout: the angle arc must be a finite number > 0");
  }
  const std::size_t ns = tree.Segments.size();
  TreeLayoutReport rep;

  // Step 1: project and lengthen every segment; carry each subtree to its parent's end.
  std::vector<Polyline2> shape(ns); // each from the origin
  std::vector<Polyline2> lengthened(ns);
  std::vector<Vec2, Eigen::aligned_allocator<Vec2>> node2(tree.Nodes.size());
  node2[0] = ProjectPoints({ tree.Nodes[0].Position }, options.View).front();
  for (std::size_t s = 0; s < ns; ++s)
  {
    const CenterlineTreeSegment& seg = tree.Segments[s];
    Polyline2 l;
    if (seg.Points.size() >= 3)
    {
      Skeleton3 s3;
      s3.Points = seg.Points;
      s3.ArcLength = CumulativeArcLength(seg.Points);
      s3.OriginalIndex.resize(seg.Points.size());
      std::iota(s3.OriginalIndex.begin(), s3.OriginalIndex.end(), 0.0);
      l = Lengthen(s3, Project(s3, options.View)).Points;
    }
    else
    {
      // A single chord: its projected direction (or +x seen end-on) and its 3D length.
      const Polyline2 q = ProjectPoints(seg.Points, options.View);
      const Vec2 d = q[1] - q[0];
      const double L = (seg.Points[1] - seg.Points[0]).norm();
      l = { q[0], q[0] + (d.norm() > 1e-9 * L ? Vec2(d.normalized()) : Vec2(1.0, 0.0)) * L };
    }
    shape[s].resize(l.size());
    for (std::size_t k = 0; k < l.size(); ++k)
    {
      shape[s][k] = l[k] - l[0];
    }
    const Vec2 start = node2[seg.StartNode];
    lengthened[s].resize(l.size());
    for (std::size_t k = 0; k < l.size(); ++k)
    {
      lengthened[s][k] = start + shape[s][k];
    }
    node2[seg.EndNode] = lengthened[s].back();
  }
  rep.LengthenedIntersections = CountConflicts(tree, lengthened, 0.0, nullptr);

  // Step 2: segments crossing themselves are untangled as single tubes.
  for (std::size_t s = 0; s < ns; ++s)
  {
    if (shape[s].size() < 3 || !HasSelfIntersections(shape[s]))
    {
      continue;
    }
    ++rep.SegmentsUntangled;
    Skeleton2 sk = MakeSkeleton2(shape[s]);
    Polyline2 u = Untangle(sk, options.Untangle).Points;
    const double L3 = Length(tree.Segments[s].Points);
    const double scale = L3 / Length(u);
    Polyline2 v(u.size());
    for (std::size_t k = 0; k < u.size(); ++k)
    {
      v[k] = scale * (u[k] - u[0]);
    }
    v[0] = Vec2::Zero();
    shape[s] = HasSelfIntersections(v) ? Unbend(shape[s], 0.0) : v;
  }

  // Step 3: placement, parents first, by the smallest rotation, then shrunk turning angles;
  // when a segment finds no place, again with every segment unbent by a global factor.
  const int steps = static_cast<int>(std::floor(Pi / options.AngleStep + 1e-9));
  bool fan = true;
  std::vector<Polyline2> placed;
  Index work = 0;
  Index budget = options.WorkBudget;
  if (budget <= 0)
  {
    Index n = 0;
    for (const auto& seg : tree.Segments)
    {
      n += static_cast<Index>(seg.Points.size());
    }
    budget = 64000 * n + 200000000; // about a second or two on one core
  }
  for (const double global : { 1.0, 0.7, 0.5, 0.35, 0.2, 0.1, 0.0 })
  {
    if (options.ForceFan)
    {
      break;
    }
    Placer placer(tree, options);
    placer.Work = work;
    placer.Budget = budget;
    // Rotation of each placed segment's last edge against step 2's: its children are turned
    // by it, so they keep their junction angle to that edge when nothing else is rotated.
    std::vector<double> endTurn(ns, 0.0);
    Index rotated = 0, straightened = 0;
    bool ok = true;
    for (std::size_t s = 0; s < ns && ok; ++s)
    {
      const CenterlineTreeSegment& seg = tree.Segments[s];
      const double base = seg.Parent >= 0 ? endTurn[seg.Parent] : 0.0;
      const Vec2 start = seg.Parent >= 0 ? placer.Pts[seg.Parent].back() : node2[0];
      bool done = false;
      for (const double local : { 1.0, 0.5, 0.0 })
      {
        const double f = global * local;
        const Polyline2 sh = f == 1.0 ? shape[s] : Unbend(shape[s], f);
        if (f != 1.0 && f != 0.0 && HasSelfIntersections(sh))
        {
          continue;
        }
        for (int i = 0; i <= 2 * steps && !done; ++i)
        {
          const double theta = (i % 2 == 1 ? 1.0 : -1.0) * ((i + 1) / 2) * options.AngleStep;
          Polyline2 pts(sh.size());
          for (std::size_t k = 0; k < sh.size(); ++k)
          {
            pts[k] = start + Rotate(sh[k], base + theta);
          }
          pts[0] = start;
          if (placer.TryPlace(static_cast<Index>(s), pts))
          {
            done = true;
            endTurn[s] = EdgeAngle(pts, pts.size() - 2) - EdgeAngle(shape[s], shape[s].size() - 2);
            rotated += theta != 0.0 ? 1 : 0;
            straightened += local != 1.0 ? 1 : 0;
          }
        }
        if (done)
        {
          break;
        }
      }
      ok = done;
    }
    work = placer.Work;
    rep.PlacementWork = work;
    if (placer.Exhausted)
    {
      rep.HitWorkBudget = true;
      break; // straight to the fan
    }
    if (ok)
    {
      fan = false;
      placed = placer.Pts;
      rep.Rotated = rotated;
      rep.Straightened = straightened;
      rep.GlobalUnbend = global;
      break;
    }
  }
  std::vector<Polyline2> final2 = fan ? FanLayout(tree, shape, node2[0]) : placed;
  rep.Fan = fan;
  rep.MinClearance = std::numeric_limits<double>::infinity();
  const Index left = CountConflicts(tree, final2, fan ? 0.0 : options.Clearance, &rep.MinClearance);
  if (left > 0)
  {
    Index self = 0;
    for (const Polyline2& p : final2)
    {
      self += CountSelfIntersections(p);
    }
    throw Error("tree layout: " + std::to_string(left) + " intersections or clearance " +
      "failures remain (" + std::to_string(self) + " within segments) after the " +
      (fan ? "fan" : "placement") + " (internal error)");
  }

  TreeLayout out;
  out.Nodes.resize(tree.Nodes.size());
  out.Nodes[0] = final2.front().front();
  for (std::size_t s = 0; s < ns; ++s)
  {
    Skeleton2 sk;
    sk.Points = final2[s];
    sk.Radius = tree.Segments[s].Radius;
    sk.ArcLength = CumulativeArcLength(sk.Points);
    sk.OriginalIndex.resize(sk.Points.size());
    std::iota(sk.OriginalIndex.begin(), sk.OriginalIndex.end(), 0.0);
    out.Nodes[tree.Segments[s].EndNode] = sk.Points.back();
    out.Segments.push_back(std::move(sk));
  }
  std::vector<Polyline3> seg3; // once, not per junction
  for (const auto& seg : tree.Segments)
  {
    seg3.push_back(seg.Points);
  }
  double sum = 0.0, sum3 = 0.0;
  for (std::size_t v = 0; v < tree.Nodes.size(); ++v)
  {
    if (tree.Nodes[v].Children.size() < 2)
    {
      continue;
    }
    for (const Index c : tree.Nodes[v].Children)
    {
      TreeJunctionAngle a;
      a.Node = static_cast<Index>(v);
      a.Segment = c;
      a.Angle3D = AngleAt(tree, seg3, c, options.AngleArc);
      a.Angle2DBefore = JunctionAngle2D(tree, lengthened, c, options.AngleArc);
      a.Angle2DAfter = JunctionAngle2D(tree, final2, c, options.AngleArc);
      sum += std::abs(a.Angle2DAfter - a.Angle2DBefore);
      sum3 += std::abs(a.Angle2DAfter - a.Angle3D);
      rep.Angles.push_back(a);
    }
  }
  if (!rep.Angles.empty())
  {
    rep.MeanAngleChange = sum / rep.Angles.size();
    rep.MeanAngleChange3D = sum3 / rep.Angles.size();
  }
  if (report)
  {
    *report = rep;
  }
  return out;
}
}
