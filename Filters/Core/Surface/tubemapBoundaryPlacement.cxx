// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapBoundaryPlacement.h"

#include "tubemapPolygonSimplicity.h"
#include "tubemapRibbonWidth.h"
#include "tubemapPointGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace tubemap
{
BoundaryLoopInput MakeBoundaryLoopInput(
  const SlicedSurface& sliced, const SkeletalCorrespondence& correspondence)
{
  if (correspondence.VertexParameter.size() != sliced.Mesh.Points.size())
  {
    throw Error("skeletal correspondence does not match the sliced surface");
  }
  std::vector<char> onPath(sliced.Mesh.Points.size(), 0);
  for (Index v : sliced.CutPath)
  {
    onPath[v] = 1;
  }
  for (Index v : sliced.CutPathDuplicate)
  {
    onPath[v] = 1;
  }
  BoundaryLoopInput in;
  for (Index v : sliced.BoundaryLoop)
  {
    in.VertexIds.push_back(v);
    in.Parameter.push_back(correspondence.VertexParameter[v]);
    in.Side.push_back(sliced.SideLabel[v]);
    in.OnPath.push_back(onPath[v]);
  }
  return in;
}

namespace
{
constexpr double kPi = 3.14159265358979323846;
// Bits of the grid the polygon is rounded to, below its size (see build()).
constexpr int kGridBits = 24;

Vec2 LeftNormal(const Vec2& t)
{
  return Vec2(-t.y(), t.x());
}
}

BoundaryPolygon PlaceBoundary(const Polyline2& skeleton, const std::vector<double>& skeletonRadius,
  const BoundaryLoopInput& loop, const BoundaryOptions& options)
{
  const double widthFactor = options.RibbonWidthFactor;
  CheckRibbonWidthFactor(widthFactor, "boundary placement");
  // The ribbon's half-width before shrinking: k r (k = 1 multiplies exactly, the paper's map).
  std::vector<double> radius(skeletonRadius);
  for (double& r : radius)
  {
    r *= widthFactor;
  }
  const Index m = static_cast<Index>(skeleton.size());
  const Index nl = static_cast<Index>(loop.VertexIds.size());
  if (m < 2)
  {
    throw Error("2D skeleton has " + std::to_string(m) + " points; at least 2 are needed");
  }
  if (static_cast<Index>(radius.size()) != m)
  {
    throw Error("radius has " + std::to_string(radius.size()) + " values for " +
      std::to_string(m) + " skeleton points");
  }
  if (nl < 3 || static_cast<Index>(loop.Parameter.size()) != nl ||
    static_cast<Index>(loop.Side.size()) != nl || static_cast<Index>(loop.OnPath.size()) != nl)
  {
    throw Error("boundary loop needs at least 3 vertices with a parameter, side and path flag "
                "each (got " + std::to_string(nl) + ")");
  }
  for (Index j = 0; j < m; ++j)
  {
    if (!skeleton[j].allFinite())
    {
      throw Error("2D skeleton point " + std::to_string(j) + " is not finite");
    }
    if (!std::isfinite(radius[j]) || !(radius[j] > 0.0))
    {
      throw Error("radius at skeleton point " + std::to_string(j) + " is " +
        std::to_string(skeletonRadius[j]) + "; it must be finite and > 0");
    }
  }
  Index pathVertices = 0;
  // Parameters within rounding of the ends (1e-9 of the range: the correspondence interpolates
  // arc lengths) are clamped; anything farther outside is refused.
  const double tEnd = static_cast<double>(m - 1);
  std::vector<double> param(loop.Parameter.begin(), loop.Parameter.end());
  for (Index i = 0; i < nl; ++i)
  {
    double& t = param[i];
    if (std::isfinite(t) && t < 0.0 && t >= -1e-9 * tEnd)
    {
      t = 0.0;
    }
    if (std::isfinite(t) && t > tEnd && t <= tEnd * (1.0 + 1e-9))
    {
      t = tEnd;
    }
    if (!std::isfinite(t) || t < 0.0 || t > tEnd)
    {
      throw Error("boundary vertex " + std::to_string(i) + " has skeleton parameter " +
        std::to_string(t) + " outside [0, " + std::to_string(m - 1) + "]");
    }
    pathVertices += loop.OnPath[i] ? 1 : 0;
  }
  if (pathVertices < 2)
  {
    throw Error("boundary loop has fewer than 2 cut-path vertices");
  }
  {
    const SelfIntersections tangles = FindPolygonSelfIntersections(skeleton, false, 1);
    if (!tangles.Simple())
    {
      std::ostringstream s;
      s << "2D skeleton self-intersects (" << tangles.Count << " crossing segment pairs";
      if (!tangles.Pairs.empty())
      {
        s << ", first between segments " << tangles.Pairs[0].first << " and "
          << tangles.Pairs[0].second;
      }
      if (tangles.DegenerateSegments > 0)
      {
        s << ", " << tangles.DegenerateSegments << " zero-length segments";
      }
      s << "): untangle it first";
      throw Error(s.str());
    }
  }

  // A wider ribbon (k > 1) amplifies the measured radius's point-scale variation (haustra,
  // a coarse mesh) k times into notches of the boundary, fold-backs that step 3 would shrink
  // away: the half-width is averaged over +-h points, h ~ k r / 2 of arc (k = 1: as given).
  if (widthFactor > 1.0)
  {
    double length = 0.0;
    for (Index j = 1; j < m; ++j)
    {
      length += (skeleton[j] - skeleton[j - 1]).norm();
    }
    const double meanSegment = length / static_cast<double>(m - 1);
    std::vector<double> prefix(static_cast<std::size_t>(m) + 1, 0.0);
    for (Index j = 0; j < m; ++j)
    {
      prefix[j + 1] = prefix[j] + radius[j];
    }
    std::vector<double> averaged(radius);
    for (Index j = 0; j < m && meanSegment > 0.0; ++j)
    {
      const Index h =
        std::max<Index>(1, static_cast<Index>(std::lround(0.5 * radius[j] / meanSegment)));
      const Index lo = std::max<Index>(0, j - h), hi = std::min(m - 1, j + h);
      averaged[j] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
    }
    radius.swap(averaged);
  }

  // The placement skeleton: the input, smoothed locally only at kinks and where the ribbon
  // cannot be made simple by shrinking (see the header).
  Polyline2 S = skeleton;
  int outDekinkSweeps = 0;
  std::vector<double> arc(static_cast<std::size_t>(m), 0.0);
  Polyline2 segNormal(static_cast<std::size_t>(m - 1));
  Polyline2 normal(static_cast<std::size_t>(m));
  auto geometry = [&]() {
    for (Index j = 1; j < m; ++j)
    {
      arc[j] = arc[j - 1] + (S[j] - S[j - 1]).norm();
    }
    for (Index j = 0; j + 1 < m; ++j)
    {
      const Vec2 d = S[j + 1] - S[j];
      segNormal[j] = d.norm() > 0.0 ? LeftNormal(d.normalized()) : Vec2(0.0, 1.0);
    }
    // Tangents: central differences; for a wider ribbon (k > 1) over +-h points, h ~ k r / 2
    // of arc, so that the offset k r does not amplify the skeleton's point-scale wiggles into
    // fold-backs and crossings of the polygon (which step 3 would shrink away).
    const double meanSegment = arc.back() / static_cast<double>(m - 1);
    for (Index j = 0; j < m; ++j)
    {
      const Index h = widthFactor > 1.0 && meanSegment > 0.0
        ? std::max<Index>(1, static_cast<Index>(std::lround(0.5 * radius[j] / meanSegment)))
        : 1;
      const Vec2 d = S[std::min(j + h, m - 1)] - S[std::max<Index>(j - h, 0)];
      normal[j] = d.norm() > 0.0 ? LeftNormal(d.normalized()) : segNormal[std::min(j, m - 2)];
    }
  };
  // Kinks: points where the skeleton turns by more than MaxTurningAngle get smoothed (a
  // [1/4, 1/2, 1/4] step, repeated while any remain), as long as the skeleton stays simple.
  auto turning = [&](const Polyline2& P, Index j) {
    const Vec2 a = P[j] - P[j - 1], b = P[j + 1] - P[j];
    return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
  };
  const double maxTurn = std::clamp(options.MaxTurningAngle, 0.1, kPi);
  for (int sweep = 0; sweep < 100 && m > 2 && maxTurn < kPi; ++sweep)
  {
    // A kink and its two neighbours on each side are smoothed together, which spreads the
    // turning instead of just shortening the kink's segments.
    std::vector<char> mark(static_cast<std::size_t>(m), 0);
    bool any = false;
    for (Index j = 1; j + 1 < m; ++j)
    {
      if (turning(S, j) > maxTurn)
      {
        for (Index k = std::max<Index>(1, j - 2); k <= std::min<Index>(m - 2, j + 2); ++k)
        {
          mark[k] = 1;
        }
        any = true;
      }
    }
    Polyline2 trial = S;
    for (Index j = 1; j + 1 < m; ++j)
    {
      if (mark[j])
      {
        trial[j] = 0.5 * S[j] + 0.25 * (S[j - 1] + S[j + 1]);
      }
    }
    if (!any || !FindPolygonSelfIntersections(trial, false, 0).Simple())
    {
      break;
    }
    S.swap(trial);
    ++outDekinkSweeps;
  }
  geometry();
  const double spacing = arc.back() / static_cast<double>(m - 1);
  const double clearance = std::clamp(options.Clearance, 1e-3, 1.0);
  double floorFactor = std::clamp(options.MinShrinkFactor, 1e-6, 1.0);
  const double sideSign = options.MirrorSides ? -1.0 : 1.0;
  std::vector<double> f(static_cast<std::size_t>(m), 1.0);
  // Per-side factors of the curvature room limit for a wider ribbon (k > 1; see the header):
  // the left (+d) and right (-d) half-widths are f fl r and f fr r. With k = 1 they stay 1 and
  // the curvature limit goes into f, both sides alike (the paper's symmetric ribbon).
  const bool oneSidedBends = widthFactor > 1.0;
  std::vector<double> fl(static_cast<std::size_t>(m), 1.0), fr(static_cast<std::size_t>(m), 1.0);
  std::vector<double> sortedR(radius);
  std::nth_element(sortedR.begin(), sortedR.begin() + m / 2, sortedR.end());
  const double medianR = sortedR[m / 2];
  const int w = options.Window > 0
    ? options.Window
    : static_cast<int>(std::clamp(std::lround(0.5 * medianR / spacing), 2L, 25L));

  if (options.LimitRadius)
  {
    // Curvature: the inner side folds where r exceeds the radius of curvature AT THE SCALE OF
    // THE RIBBON: the net (signed) turning over windows of arc length up to about r around the
    // point, divided by the window's length. A single kink or a zig-zag a few points long turns
    // the offset only a little (the exact test of step 3 catches what remains), a bend of
    // radius rho < r over a length of r folds it.
    std::vector<double> signedTurn(static_cast<std::size_t>(m), 0.0);
    for (Index j = 1; j + 1 < m; ++j)
    {
      const Vec2 a = S[j] - S[j - 1], b = S[j + 1] - S[j];
      signedTurn[j] = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    std::vector<double> turnPrefix(static_cast<std::size_t>(m) + 1, 0.0);
    for (Index j = 0; j < m; ++j)
    {
      turnPrefix[j + 1] = turnPrefix[j] + signedTurn[j];
    }
    for (Index j = 1; j + 1 < m; ++j)
    {
      // Windows [j - h, j + h] for h = 1, 2, 4, ... up to about r / spacing points.
      const Index hmax = std::max<Index>(1, static_cast<Index>(std::lround(radius[j] / spacing)));
      double kappa = 0.0;
      bool left = true; // the bend's inner side: left (+d) where the net turning is positive
      for (Index h = 1;; h = std::min(2 * h, hmax))
      {
        const Index lo = std::max<Index>(1, j - h), hi = std::min(m - 2, j + h);
        const double net = turnPrefix[hi + 1] - turnPrefix[lo];
        const double turn = std::abs(net);
        const double len = std::max(arc[hi + 1] - arc[lo - 1], 1e-12) - 0.0;
        // The window spans the segments from lo - 1 to hi + 1; its turning is shared by them.
        if (turn / len > kappa)
        {
          left = net > 0.0;
        }
        kappa = std::max(kappa, turn / len);
        if (h >= hmax)
        {
          break;
        }
      }
      if (kappa > 0.0 && oneSidedBends)
      {
        // Only the inner side can fold: the outer keeps its k r.
        double& inner = left ? fl[j] : fr[j];
        inner = std::min(inner, clearance / (kappa * radius[j]));
      }
      else if (kappa > 0.0)
      {
        f[j] = std::min(f[j], clearance / (kappa * radius[j]));
      }
    }
    // Other sections: points far apart along the skeleton but close in the plane.
    Polyline3 pts(static_cast<std::size_t>(m));
    for (Index j = 0; j < m; ++j)
    {
      pts[j] = Vec3(S[j].x(), S[j].y(), 0.0);
    }
    const PointGrid grid(pts);
    const double rmax = *std::max_element(radius.begin(), radius.end());
    std::vector<Index> near;
    for (Index j = 0; j < m; ++j)
    {
      near.clear();
      grid.WithinRadius(pts[j], (radius[j] + rmax) / clearance, near);
      for (Index k : near)
      {
        if (k <= j)
        {
          continue;
        }
        const double rs = radius[j] + radius[k];
        if (arc[k] - arc[j] <= 0.5 * kPi * rs)
        {
          continue;
        }
        const double dist = (S[k] - S[j]).norm();
        if (clearance * dist < rs)
        {
          const double fac = clearance * dist / rs;
          f[j] = std::min(f[j], fac);
          f[k] = std::min(f[k], fac);
        }
      }
    }
    // Smooth without exceeding the limits: running minimum, then running mean.
    auto smoothFactors = [&](std::vector<double>& g) {
      std::vector<double> eroded(g);
      for (Index j = 0; j < m; ++j)
      {
        for (Index k = std::max<Index>(0, j - w); k <= std::min(m - 1, j + w); ++k)
        {
          eroded[j] = std::min(eroded[j], g[k]);
        }
      }
      for (Index j = 0; j < m; ++j)
      {
        double sum = 0.0;
        int c = 0;
        for (Index k = std::max<Index>(0, j - w); k <= std::min(m - 1, j + w); ++k)
        {
          sum += eroded[k];
          ++c;
        }
        g[j] = std::max(floorFactor, std::min(g[j], sum / c));
      }
    };
    smoothFactors(f);
    if (oneSidedBends)
    {
      smoothFactors(fl);
      smoothFactors(fr);
    }
  }

  BoundaryPolygon out;
  out.VertexIds = loop.VertexIds;
  out.InputRadius = skeletonRadius;
  out.Points.resize(static_cast<std::size_t>(nl));
  auto build = [&]() {
    for (Index i = 0; i < nl; ++i)
    {
      if (!loop.OnPath[i])
      {
        continue;
      }
      const double t = param[i];
      const Index k = std::min<Index>(static_cast<Index>(t), m - 2);
      const double a = t - static_cast<double>(k);
      const Vec2 p0 = (1.0 - a) * S[k] + a * S[k + 1];
      // Side 0 is on the left (+d) unless MirrorSides; fl, fr are 1 for k = 1.
      const std::vector<double>& g = (loop.Side[i] == 0) == (sideSign > 0.0) ? fl : fr;
      const double r = (1.0 - a) * radius[k] * f[k] * g[k] + a * radius[k + 1] * f[k + 1] * g[k + 1];
      Vec2 d = (1.0 - a) * normal[k] + a * normal[k + 1];
      d = sideSign * (d.norm() > 1e-12 ? Vec2(d.normalized()) : segNormal[k]);
      out.Points[i] = loop.Side[i] == 0 ? Vec2(p0 + r * d) : Vec2(p0 - r * d);
    }
    // Every point is rounded to a binary grid of about 2^-24 of the polygon's size (30 nm for a
    // colon): the target triangulation's refinement makes discrete choices (which triangle to
    // split first, exact predicates on nearly cocircular points), so inputs that differ by
    // round-off only (a rotated, rescaled or moved input: 1e-14 .. 2e-13 of the extent on the
    // real colon) gave another Steiner point and a map 2.6e-3 of the extent apart; on the grid
    // they are the same numbers unless a coordinate lies within that round-off of a grid line
    // (probability ~1e-13 / 2^-24 per coordinate, 3e-6). Hole vertices: equal intervals on the
    // straight segment between the path vertices around them, EXACTLY collinear: the two ends
    // and the step are on the grid, so every point a + q step is exact (integer multiples of the
    // grid below 2^52 of it). Interpolated points would be collinear only to round-off, and the
    // exact orientation predicates of the target triangulation then saw the straight end edge
    // as a tiny convex or reflex turn decided by that round-off.
    double size = 0.0;
    for (Index i = 0; i < nl; ++i)
    {
      if (loop.OnPath[i])
      {
        size = std::max(size, out.Points[i].cwiseAbs().maxCoeff());
      }
    }
    int e = 0;
    std::frexp(size > 0.0 && std::isfinite(size) ? size : 1.0, &e);
    const double quantum = std::ldexp(1.0, e - kGridBits);
    out.GridQuantum = quantum;
    auto snap = [quantum](const Vec2& v) {
      return Vec2(quantum * std::round(v.x() / quantum), quantum * std::round(v.y() / quantum));
    };
    for (Index i = 0; i < nl; ++i)
    {
      if (loop.OnPath[i])
      {
        out.Points[i] = snap(out.Points[i]);
      }
    }
    for (Index i = 0; i < nl; ++i)
    {
      if (loop.OnPath[i] || !loop.OnPath[(i + nl - 1) % nl])
      {
        continue;
      }
      const Index a = (i + nl - 1) % nl;
      Index b = i;
      Index run = 0;
      while (!loop.OnPath[b])
      {
        b = (b + 1) % nl;
        ++run;
      }
      const Vec2 start = snap(out.Points[a]);
      const Vec2 step = snap((out.Points[b] - start) / static_cast<double>(run + 1));
      out.Points[a] = start;
      for (Index q = 1; q <= run + 1; ++q)
      {
        out.Points[(a + q) % nl] = start + static_cast<double>(q) * step;
      }
    }
  };

  const double shrink = std::clamp(options.PassShrink, 0.05, 0.99);
  for (int pass = 0;; ++pass)
  {
    build();
    const SelfIntersections x = FindPolygonSelfIntersections(out.Points, true, 4096);
    // Fold-backs: a side of the ribbon that turns back on itself at a vertex (by more than
    // MaxBoundaryTurn) is simple but a cusp or spike of no width, where the inner offset of a
    // bend is tighter than the radius at the scale of a few cut-path vertices (which the
    // curvature room limit, measured at the ribbon's scale, lets through). The conformal map of
    // the target domain crowds its boundary to nothing there (random phantom seed 178: turns of
    // 141 and -174 degrees 0.05 mm apart, scale factor exp(-20)). Shrunk like an intersection,
    // within MaxPasses; a simple polygon with fold-backs left after that is kept (counted).
    std::vector<Index> folds;
    if (x.Simple())
    {
      const double cosMax = std::cos(std::clamp(options.MaxBoundaryTurn, 0.0, kPi));
      for (Index i = 0; i < nl; ++i)
      {
        const Index a = (i + nl - 1) % nl, b = (i + 1) % nl;
        if (!loop.OnPath[i] || !loop.OnPath[a] || !loop.OnPath[b] ||
          loop.Side[a] != loop.Side[i] || loop.Side[b] != loop.Side[i])
        {
          continue;
        }
        const Vec2 u = out.Points[i] - out.Points[a], v = out.Points[b] - out.Points[i];
        const double uv = u.norm() * v.norm();
        if (uv > 0.0 && u.dot(v) < cosMax * uv)
        {
          folds.push_back(i);
        }
      }
      out.FoldBacks = static_cast<Index>(folds.size());
      if (folds.empty() || pass >= options.MaxPasses)
      {
        break;
      }
    }
    if (!x.Simple() && pass >= options.MaxPasses)
    {
      std::ostringstream s;
      s << "boundary polygon still self-intersects after " << pass << " passes ("
        << x.Count << " crossing segment pairs, " << x.DegenerateSegments
        << " zero-length segments; smallest radius factor "
        << *std::min_element(f.begin(), f.end()) << ", " << out.SkeletonSmoothingRounds
        << " local skeleton smoothings)";
      // Diagnose the usual cause: the cut-path vertices sample the skeleton too sparsely to
      // follow its bends, so even a zero radius gives crossing chords.
      Polyline2 chords;
      for (Index i = 0; i < nl; ++i)
      {
        if (loop.OnPath[i] && loop.Side[i] == 0)
        {
          const double t = param[i];
          const Index k = std::min<Index>(static_cast<Index>(t), m - 2);
          const double a = t - static_cast<double>(k);
          chords.push_back((1.0 - a) * S[k] + a * S[k + 1]);
        }
      }
      if (!FindPolygonSelfIntersections(chords, false, 0).Simple())
      {
        s << ": the " << chords.size() << " cut-path vertices are too sparse along the "
          << m << "-point skeleton to follow its bends (their chords cross even at zero "
          << "radius); use a finer mesh or a smoother skeleton";
      }
      throw Error(s.str());
    }
    ++out.Passes;
    // Skeleton windows under the intersecting segments.
    std::vector<std::pair<Index, Index>> windows;
    auto window = [&](Index seg) {
      const double t0 = param[seg], t1 = param[(seg + 1) % nl];
      const Index j0 = std::max<Index>(0, static_cast<Index>(std::floor(std::min(t0, t1))) - w);
      const Index j1 = std::min<Index>(m - 1, static_cast<Index>(std::ceil(std::max(t0, t1))) + w);
      windows.emplace_back(j0, j1);
    };
    for (const auto& pr : x.Pairs)
    {
      window(pr.first);
      window(pr.second);
    }
    for (const Index i : folds)
    {
      window((i + nl - 1) % nl);
      window(i);
    }
    if (x.Pairs.empty() && folds.empty())
    {
      windows.emplace_back(0, m - 1); // only degenerate segments: a safe fallback
    }
    std::vector<char> hit(static_cast<std::size_t>(m), 0);
    bool stuck = false;
    for (const auto& win : windows)
    {
      bool atFloor = true;
      for (Index j = win.first; j <= win.second; ++j)
      {
        hit[j] = 1;
        atFloor = atFloor && f[j] <= floorFactor;
      }
      stuck = stuck || atFloor;
    }
    for (Index j = 0; j < m; ++j)
    {
      if (hit[j])
      {
        f[j] = std::max(floorFactor, f[j] * shrink);
      }
    }
    // Shrinking cannot help any more somewhere (the ribbon is at its thinnest and its chords
    // still cross: a kink of the skeleton sharper than the cut path's vertices can follow):
    // smooth the placement skeleton there, the paper's "smoothing to remove intersections",
    // as long as the skeleton stays simple.
    if (stuck && options.SkeletonSmoothing)
    {
      Polyline2 trial = S;
      for (const auto& win : windows)
      {
        const Index j0 = std::max<Index>(1, win.first), j1 = std::min<Index>(m - 2, win.second);
        for (int it = 0; it < 3; ++it)
        {
          Polyline2 next = trial;
          for (Index j = j0; j <= j1; ++j)
          {
            next[j] = 0.25 * trial[j - 1] + 0.5 * trial[j] + 0.25 * trial[j + 1];
          }
          trial.swap(next);
        }
      }
      if (FindPolygonSelfIntersections(trial, false, 0).Simple())
      {
        S.swap(trial);
        geometry();
        ++out.SkeletonSmoothingRounds;
        stuck = false;
      }
    }
    // Last resort where neither helped (a section closer to another than the floor allows, or
    // smoothing would tangle the skeleton): lower the floor, halving down to 1e-6. While the
    // ribbon's chords at zero radius are simple, a thin enough ribbon is simple too.
    if (stuck && floorFactor > 1e-6)
    {
      floorFactor = std::max(1e-6, 0.5 * floorFactor);
      ++out.FloorHalvings;
    }
  }
  for (Index j = 0; j < m; ++j)
  {
    out.MaxSkeletonDisplacement = std::max(out.MaxSkeletonDisplacement, (S[j] - skeleton[j]).norm());
  }
  out.PlacementSkeleton = std::move(S);
  out.KinkSmoothingSweeps = outDekinkSweeps;

  // With one-sided bends (k > 1) the factor of the mean half-width, f (fl + fr) / 2 (f for k = 1).
  for (Index j = 0; j < m; ++j)
  {
    f[j] *= 0.5 * (fl[j] + fr[j]);
  }
  out.ShrinkFactor = f;
  out.Radius.resize(static_cast<std::size_t>(m));
  double sum = 0.0;
  for (Index j = 0; j < m; ++j)
  {
    out.Radius[j] = radius[j] * f[j];
    out.MinShrinkFactor = std::min(out.MinShrinkFactor, f[j]);
    sum += f[j];
    out.ShrunkPoints += f[j] < 1.0 ? 1 : 0;
  }
  out.MeanShrinkFactor = sum / static_cast<double>(m);
  out.SignedArea = 0.5 * PolygonSignedArea2(out.Points);
  return out;
}
}
