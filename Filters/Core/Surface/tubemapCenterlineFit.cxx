// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapCenterlineFit.h"

#include "tubemapError.h"
#include "tubemapMedian.h"
#include "tubemapPolylineOrder.h"
#include "tubemapPointGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tubemap
{
namespace
{
struct Box
{
  Vec3 Lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 Hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void Add(const Vec3& p)
  {
    this->Lo = this->Lo.cwiseMin(p);
    this->Hi = this->Hi.cwiseMax(p);
  }
  double Diagonal() const { return this->Hi.x() >= this->Lo.x() ? (this->Hi - this->Lo).norm() : 0.0; }
};

std::string Format(const char* fmt, double a, double b = 0, double c = 0, double d = 0)
{
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

// Parity of the crossings of the rays from a point along +x, +y and +z with the closed surface.
// One column grid per axis: the plane perpendicular to the axis is binned, each triangle stored in
// the cells its projection's bounding box covers, so a ray visits the triangles of one cell.
class InsideTest
{
public:
  explicit InsideTest(const TriMesh& mesh)
    : Mesh(mesh)
  {
    Box box;
    for (const Vec3& p : mesh.Points)
    {
      box.Add(p);
    }
    this->Lo = box.Lo;
    this->Hi = box.Hi;
    // A perturbation of the ray's foot, far below any edge length and irrational in both
    // directions of the plane, so a ray practically never passes exactly through an edge or a
    // vertex (where the parity would depend on round-off); three axes and a majority vote absorb
    // the rare case that it does.
    this->Epsilon = std::max(1e-300, box.Diagonal() * 1e-9);
    const double cellsPerSide = std::max(1.0, std::sqrt(static_cast<double>(mesh.Triangles.size())));
    for (int a = 0; a < 3; ++a)
    {
      Axis& g = this->Axes[a];
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      const double eu = std::max(this->Hi[u] - this->Lo[u], 1e-300);
      const double ev = std::max(this->Hi[v] - this->Lo[v], 1e-300);
      const double h = std::max(std::sqrt(eu * ev) / cellsPerSide, std::max(eu, ev) / 4096.0);
      g.InvH = 1.0 / h;
      g.NU = std::min<long long>(4096, static_cast<long long>(eu / h) + 1);
      g.NV = std::min<long long>(4096, static_cast<long long>(ev / h) + 1);
      std::vector<Index> count(static_cast<size_t>(g.NU * g.NV) + 1, 0);
      auto forCells = [&](const Triangle& t, auto&& fn) {
        double lu = std::numeric_limits<double>::infinity(), hu = -lu, lv = lu, hv = -lu;
        for (Index i : t)
        {
          const Vec3& p = mesh.Points[static_cast<size_t>(i)];
          lu = std::min(lu, p[u]);
          hu = std::max(hu, p[u]);
          lv = std::min(lv, p[v]);
          hv = std::max(hv, p[v]);
        }
        const long long u0 = g.Cell(lu - this->Lo[u], g.NU), u1 = g.Cell(hu - this->Lo[u], g.NU);
        const long long v0 = g.Cell(lv - this->Lo[v], g.NV), v1 = g.Cell(hv - this->Lo[v], g.NV);
        for (long long cu = u0; cu <= u1; ++cu)
        {
          for (long long cv = v0; cv <= v1; ++cv)
          {
            fn(static_cast<size_t>(cu * g.NV + cv));
          }
        }
      };
      for (const Triangle& t : mesh.Triangles)
      {
        forCells(t, [&](size_t c) { ++count[c + 1]; });
      }
      for (size_t c = 1; c < count.size(); ++c)
      {
        count[c] += count[c - 1];
      }
      g.Start = count;
      g.Items.resize(static_cast<size_t>(count.back()));
      for (size_t ti = 0; ti < mesh.Triangles.size(); ++ti)
      {
        forCells(mesh.Triangles[ti],
          [&](size_t c) { g.Items[static_cast<size_t>(count[c]++)] = static_cast<Index>(ti); });
      }
    }
  }

  bool Inside(const Vec3& q) const
  {
    int votes = 0;
    for (int a = 0; a < 3; ++a)
    {
      votes += this->Parity(q, a) ? 1 : 0;
    }
    return votes >= 2;
  }

private:
  struct Axis
  {
    double InvH = 1.0;
    long long NU = 1, NV = 1;
    std::vector<Index> Start, Items;
    long long Cell(double d, long long n) const
    {
      return std::clamp(static_cast<long long>(std::floor(d * this->InvH)), 0LL, n - 1);
    }
  };

  bool Parity(const Vec3& q, int a) const
  {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    const double pu = q[u] + this->Epsilon * 0.7548776662466927;
    const double pv = q[v] + this->Epsilon * 0.5698402909980532;
    if (pu < this->Lo[u] || pu > this->Hi[u] || pv < this->Lo[v] || pv > this->Hi[v])
    {
      return false;
    }
    const Axis& g = this->Axes[a];
    const size_t c = static_cast<size_t>(
      g.Cell(pu - this->Lo[u], g.NU) * g.NV + g.Cell(pv - this->Lo[v], g.NV));
    bool odd = false;
    for (Index k = g.Start[c]; k < g.Start[c + 1]; ++k)
    {
      const Triangle& t = this->Mesh.Triangles[static_cast<size_t>(g.Items[static_cast<size_t>(k)])];
      const Vec3& A = this->Mesh.Points[static_cast<size_t>(t[0])];
      const Vec3& B = this->Mesh.Points[static_cast<size_t>(t[1])];
      const Vec3& C = this->Mesh.Points[static_cast<size_t>(t[2])];
      // Signed areas of the foot against the projected edges.
      const double wa = (B[u] - pu) * (C[v] - pv) - (B[v] - pv) * (C[u] - pu);
      const double wb = (C[u] - pu) * (A[v] - pv) - (C[v] - pv) * (A[u] - pu);
      const double wc = (A[u] - pu) * (B[v] - pv) - (A[v] - pv) * (B[u] - pu);
      const bool pos = wa > 0 && wb > 0 && wc > 0;
      const bool neg = wa < 0 && wb < 0 && wc < 0;
      if (!pos && !neg)
      {
        continue;
      }
      const double w = wa + wb + wc;
      const double hit = (wa * A[a] + wb * B[a] + wc * C[a]) / w;
      if (hit > q[a])
      {
        odd = !odd;
      }
    }
    return odd;
  }

  const TriMesh& Mesh;
  Vec3 Lo, Hi;
  double Epsilon = 0;
  Axis Axes[3];
};

struct Samples
{
  Polyline3 Points;
  std::vector<double> Arc; // mm from the first point
};

Samples Resample(const Polyline3& c, double step)
{
  Samples s;
  double arc = 0.0;
  s.Points.push_back(c[0]);
  s.Arc.push_back(0.0);
  for (size_t i = 1; i < c.size(); ++i)
  {
    const double len = (c[i] - c[i - 1]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k)
    {
      const double f = static_cast<double>(k) / n;
      s.Points.push_back(c[i - 1] + f * (c[i] - c[i - 1]));
      s.Arc.push_back(arc + f * len);
    }
    arc += len;
  }
  return s;
}

// Inside flags, wall distances, the typical radius and the outside length of a sample set.
struct Placement
{
  std::vector<char> Inside;
  std::vector<char> Out; // outside by more than the tolerance
  std::vector<double> Wall;
  double TypicalRadius = 0;
  double OutsideLength = 0;
  double MaxOutside = 0;
  double From = -1, To = -1;
  double InsideFraction = 0;
};

Placement Place(const Samples& s, const InsideTest& inside, const PointGrid& vertices,
  double tolerance)
{
  Placement p;
  const size_t n = s.Points.size();
  p.Inside.resize(n);
  p.Wall.resize(n);
  std::vector<double> in;
  for (size_t i = 0; i < n; ++i)
  {
    p.Inside[i] = inside.Inside(s.Points[i]) ? 1 : 0;
    vertices.Nearest(s.Points[i], &p.Wall[i]);
    if (p.Inside[i])
    {
      in.push_back(p.Wall[i]);
    }
  }
  p.InsideFraction = static_cast<double>(in.size()) / static_cast<double>(n);
  p.TypicalRadius = Median(in);
  const double limit = tolerance * p.TypicalRadius;
  std::vector<char>& out = p.Out;
  out.assign(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    out[i] = !p.Inside[i] && (in.empty() || p.Wall[i] > limit);
    if (out[i])
    {
      p.MaxOutside = std::max(p.MaxOutside, p.Wall[i]);
      p.From = p.From < 0 ? s.Arc[i] : p.From;
      p.To = s.Arc[i];
    }
  }
  // A segment's length counts as outside in proportion to its outside end points.
  for (size_t i = 1; i < n; ++i)
  {
    p.OutsideLength += 0.5 * (out[i - 1] + out[i]) * (s.Arc[i] - s.Arc[i - 1]);
  }
  return p;
}
}

namespace
{
struct UnitFactor
{
  double Factor;
  const char* Pair;
};

// The unit conversion a ratio of sizes is within 25 % of, or null.
const UnitFactor* NearUnitFactor(double ratio)
{
  static const UnitFactor units[] = { { 1000.0, "mm against m" }, { 25.4, "mm against inch" },
    { 10.0, "mm against cm" } };
  for (const UnitFactor& unit : units)
  {
    if (std::abs(ratio / unit.Factor - 1.0) <= 0.25)
    {
      return &unit;
    }
  }
  return nullptr;
}
}

std::string CheckRadiusUnits(
  const std::vector<double>& radius, double typicalRadius, const CenterlineFitOptions& options)
{
  std::vector<double> r;
  r.reserve(radius.size());
  for (double x : radius)
  {
    if (std::isfinite(x) && x > 0.0)
    {
      r.push_back(x);
    }
  }
  if (r.empty() || !(typicalRadius > 0.0) || !std::isfinite(typicalRadius))
  {
    return {};
  }
  const double median = Median(std::move(r));
  const double ratio = std::max(median, typicalRadius) / std::min(median, typicalRadius);
  if (ratio <= options.MaxRadiusRatio)
  {
    return {};
  }
  // The ratio only: the two medians are in the frame the map works in (mm), not the input's.
  std::string msg = Format("its radius array is %.4g times the surface's distance from it (median "
                           "radius against median wall distance)",
    median / typicalRadius);
  if (const UnitFactor* unit = NearUnitFactor(ratio))
  {
    return msg + Format(": a factor of %g, so the radius is probably in other units than the points (",
                   unit->Factor) + unit->Pair + "); scale the radius array with the points";
  }
  return msg + ": the radius array does not describe this tube (another centerline's, or not a radius)";
}

std::string CheckCenterlineUnits(
  const TriMesh& mesh, const Polyline3& centerline, const CenterlineFitOptions& options)
{
  Box bm, bc;
  for (const Vec3& p : mesh.Points)
  {
    bm.Add(p);
  }
  for (const Vec3& p : centerline)
  {
    bc.Add(p);
  }
  const double dm = bm.Diagonal(), dc = bc.Diagonal();
  if (!(dm > 0.0) || !(dc > 0.0) || !std::isfinite(dm) || !std::isfinite(dc))
  {
    return {}; // validation names empty, degenerate or non-finite input
  }
  const double ratio = std::max(dm, dc) / std::min(dm, dc);
  if (ratio <= options.MaxExtentRatio)
  {
    return {};
  }
  // A centerline much smaller than its surface may just be short (the coverage check names
  // that); only the factor of 1000 is then taken as a sign of other units.
  const bool smallerCenterline = dc < dm;
  const char* larger = dc > dm ? "centerline" : "surface";
  const char* smaller = dc > dm ? "surface" : "centerline";
  std::string msg = Format("the centerline's extent (%.4g) is %.4g times the surface's (%.4g)",
    dc, dc > dm ? ratio : 1.0 / ratio, dm);
  const UnitFactor* unit = NearUnitFactor(ratio);
  if (unit && (!smallerCenterline || unit->Factor == 1000.0))
  {
    msg += Format(": a factor of %g, so the two are probably in different units (", unit->Factor) +
      unit->Pair + "; the " + larger + " in the smaller unit); scale the " + smaller + " or the " +
      larger + " so both use the same unit";
    return msg;
  }
  if (smallerCenterline && ratio < 500.0)
  {
    return {}; // short, or of another body: CheckCenterlineFit tells which
  }
  return msg + ": the centerline does not belong to this surface (other units, another patient "
               "or another series?)";
}

CenterlineFit CheckCenterlineFit(
  const TriMesh& closedMesh, const Polyline3& centerline, const CenterlineFitOptions& options)
{
  CenterlineFit fit;
  if (centerline.size() < 2 || closedMesh.Triangles.empty())
  {
    fit.Problem = "the centerline needs at least 2 points and the surface at least one triangle";
    return fit;
  }
  for (size_t i = 1; i < centerline.size(); ++i)
  {
    fit.Length += (centerline[i] - centerline[i - 1]).norm();
  }
  if (!(fit.Length > 0.0) || !std::isfinite(fit.Length))
  {
    fit.Problem = "the centerline has no length";
    return fit;
  }

  // Order first: the samples of a shuffled polyline mean nothing.
  fit.SegmentToNeighbour = SegmentToNeighbourRatio(centerline);
  if (fit.SegmentToNeighbour > options.MaxSegmentToNeighbour)
  {
    fit.Problem = DescribePolylineOrder(centerline);
    if (fit.Problem.empty()) // a stricter option than the shared bound
    {
      fit.Problem = Format("the centerline's points are not in order along the curve (segment "
                           "to neighbour ratio %.3g)", fit.SegmentToNeighbour);
    }
    return fit;
  }

  const double step = options.Step > 0.0 ? options.Step : std::min(1.0, fit.Length / 4000.0);
  const Samples samples = Resample(centerline, step);
  const Samples& s = samples;
  fit.Samples = static_cast<Index>(s.Points.size());
  const InsideTest inside(closedMesh);
  const PointGrid vertices(closedMesh.Points);
  const Placement p = Place(s, inside, vertices, options.OutsideTolerance);
  fit.InsideFraction = p.InsideFraction;
  fit.TypicalRadius = p.TypicalRadius;
  fit.OutsideLength = p.OutsideLength;
  fit.OutsideFraction = p.OutsideLength / fit.Length;
  fit.MaxOutsideDistance = p.MaxOutside;
  fit.OutsideFrom = p.From;
  fit.OutsideTo = p.To;

  // Tails outside at the ends only (a centerline run on past the caps, one extracted up to the
  // image border) are trimmed, up to MaxTrimFraction of the length; anything else outside is
  // refused below.
  size_t i0 = 0, i1 = s.Points.size() - 1;
  while (i0 < s.Points.size() && p.Out[i0])
  {
    ++i0;
  }
  while (i1 > i0 && p.Out[i1])
  {
    --i1;
  }
  bool middleClean = i0 < i1;
  for (size_t i = i0; middleClean && i <= i1; ++i)
  {
    middleClean = !p.Out[i];
  }
  const double trimStart = i0 < s.Points.size() ? s.Arc[i0] : fit.Length;
  const double trimEnd = i0 < s.Points.size() ? s.Arc.back() - s.Arc[i1] : 0.0;
  if (middleClean && (trimStart > 0.0 || trimEnd > 0.0) &&
    trimStart + trimEnd <= options.MaxTrimFraction * fit.Length)
  {
    fit.TrimStart = trimStart;
    fit.TrimEnd = trimEnd;
  }
  const bool trimmed = fit.TrimStart > 0.0 || fit.TrimEnd > 0.0;

  if (!trimmed && fit.OutsideFraction > options.MaxOutsideFraction)
  {
    Samples mirrored = s;
    for (Vec3& q : mirrored.Points)
    {
      q = Vec3(-q.x(), -q.y(), q.z());
    }
    const Placement m = Place(mirrored, inside, vertices, options.OutsideTolerance);
    fit.FitsMirrored = m.OutsideLength / fit.Length <= options.MaxOutsideFraction;
    std::string msg = Format("%.0f %% of the centerline (%.1f mm of %.1f mm) lies outside the surface",
            100.0 * fit.OutsideFraction, fit.OutsideLength, fit.Length) +
      Format(", between arc length %.1f and %.1f mm, up to %.1f mm from the surface", fit.OutsideFrom,
        fit.OutsideTo, fit.MaxOutsideDistance);
    const double tol = 1e-6 * fit.Length;
    const bool atStart = fit.OutsideFrom <= tol;
    const bool atEnd = fit.OutsideTo >= s.Arc.back() - tol;
    if (fit.FitsMirrored)
    {
      msg += ": mirrored in x and y it fits, so the centerline and the surface are probably in "
             "different patient frames (RAS against LPS); negate the centerline's x and y";
    }
    else if (p.InsideFraction < 0.5)
    {
      msg += ": the centerline does not belong to this surface (another patient, series or "
             "coordinate frame?)";
    }
    else if (atStart || atEnd)
    {
      msg += ": it runs out through the wall or past the tube's end; a centerline must stay "
             "inside the lumen from one end of the tube to the other (trim or recompute it)";
    }
    else
    {
      msg += ": it leaves the lumen through the wall; a centerline must stay inside the tube";
    }
    fit.Problem = msg;
    return fit;
  }

  // Retraced ends: a centerline whose end turns back into the tube it came along (a cusp, as a
  // skeletonization leaves at a blunt end) covers that stretch twice; the untangled 2D skeleton
  // then folds the map there. The part after the turn is redundant and is trimmed: samples
  // within half a radius of samples more than one radius earlier (later, at the start) along
  // the curve, back to the turning point.
  size_t keepFrom = trimmed ? i0 : 0, keepTo = trimmed ? i1 : s.Points.size() - 1;
  {
    const double R = std::max(p.TypicalRadius, step);
    const PointGrid all(s.Points);
    std::vector<Index> near;
    auto retraced = [&](size_t k, bool atEnd) {
      near.clear();
      all.WithinRadius(s.Points[k], 0.5 * R, near);
      for (Index j : near)
      {
        const size_t u = static_cast<size_t>(j);
        if (u < keepFrom || u > keepTo)
        {
          continue;
        }
        if (atEnd ? s.Arc[u] < s.Arc[k] - 1.0 * R : s.Arc[u] > s.Arc[k] + 1.0 * R)
        {
          return true;
        }
      }
      return false;
    };
    // The turning point: the end sample lies beside its partner (the nearest sample far enough
    // along the curve), and the curve went from the partner to the turn and back to the end, so
    // the turn is the sample between them farthest from the end (robust to jitter, which
    // lengthens one limb's arc and not the other's).
    auto turn = [&](size_t end, bool atEnd) {
      near.clear();
      all.WithinRadius(s.Points[end], 0.5 * R, near);
      double bestD = std::numeric_limits<double>::infinity();
      size_t partner = end;
      for (Index j : near)
      {
        const size_t u = static_cast<size_t>(j);
        const bool far = atEnd ? s.Arc[u] < s.Arc[end] - 1.0 * R : s.Arc[u] > s.Arc[end] + 1.0 * R;
        const double d = (s.Points[u] - s.Points[end]).norm();
        if (u >= keepFrom && u <= keepTo && far && d < bestD)
        {
          bestD = d;
          partner = u;
        }
      }
      size_t best = end;
      double farthest = -1.0;
      for (size_t u = std::min(partner, end); u <= std::max(partner, end); ++u)
      {
        const double d = (s.Points[u] - s.Points[end]).norm();
        if (d > farthest)
        {
          farthest = d;
          best = u;
        }
      }
      return best;
    };
    size_t k = keepTo;
    while (k > keepFrom && retraced(k, true))
    {
      --k;
    }
    if (k < keepTo && s.Arc[keepTo] - s.Arc[k] >= 0.25 * R && k > keepFrom)
    {
      const size_t t = turn(keepTo, true);
      fit.RetracedEnd = s.Arc[keepTo] - s.Arc[t];
      keepTo = t;
    }
    k = keepFrom;
    while (k < keepTo && retraced(k, false))
    {
      ++k;
    }
    if (k > keepFrom && s.Arc[k] - s.Arc[keepFrom] >= 0.25 * R && k < keepTo)
    {
      const size_t t = turn(keepFrom, false);
      fit.RetracedStart = s.Arc[t] - s.Arc[keepFrom];
      keepFrom = t;
    }
    if (fit.RetracedStart + fit.RetracedEnd > 0.0)
    {
      fit.TrimStart = s.Arc[keepFrom];
      fit.TrimEnd = s.Arc.back() - s.Arc[keepTo];
      if (fit.TrimStart + fit.TrimEnd > options.MaxTrimFraction * fit.Length)
      {
        fit.Problem = Format("the centerline turns back on itself: %.1f mm at its start and %.1f mm "
                             "at its end retrace the tube it came along, more than %.0f %% of its "
                             "length; give a centerline that runs once from one end to the other",
          fit.RetracedStart, fit.RetracedEnd, 100.0 * options.MaxTrimFraction);
        return fit;
      }
    }
  }
  const bool cut = fit.TrimStart > 0.0 || fit.TrimEnd > 0.0;

  // Coverage: how far the surface reaches past each end (of the trimmed centerline).
  {
    Samples kept;
    if (cut)
    {
      kept.Points.assign(s.Points.begin() + static_cast<long>(keepFrom), s.Points.begin() + static_cast<long>(keepTo) + 1);
      kept.Arc.assign(s.Arc.begin() + static_cast<long>(keepFrom), s.Arc.begin() + static_cast<long>(keepTo) + 1);
    }
    const Samples& s = cut ? kept : samples;
    const PointGrid sampleGrid(s.Points);
    const size_t last = s.Points.size() - 1;
    auto direction = [&](size_t end, size_t towards) {
      // Outward tangent from the samples within one typical radius of the end (a stable chord).
      const double reach = std::max(p.TypicalRadius, step);
      size_t k = towards;
      if (end == 0)
      {
        while (k < last && s.Arc[k] - s.Arc[0] < reach)
        {
          ++k;
        }
      }
      else
      {
        while (k > 0 && s.Arc[last] - s.Arc[k] < reach)
        {
          --k;
        }
      }
      const Vec3 d = s.Points[end] - s.Points[k];
      return d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3(Vec3::Zero());
    };
    const Vec3 t0 = direction(0, 1), t1 = direction(last, last - 1);
    double e0 = 0.0, e1 = 0.0;
    for (const Vec3& v : closedMesh.Points)
    {
      const Index k = sampleGrid.Nearest(v);
      if (k == 0)
      {
        e0 = std::max(e0, (v - s.Points[0]).dot(t0));
      }
      else if (static_cast<size_t>(k) == last)
      {
        e1 = std::max(e1, (v - s.Points[last]).dot(t1));
      }
    }
    fit.OverhangStart = std::max(0.0, e0 - p.TypicalRadius);
    fit.OverhangEnd = std::max(0.0, e1 - p.TypicalRadius);
    const double keptLength = fit.Length - fit.TrimStart - fit.TrimEnd;
    fit.Coverage = keptLength / (keptLength + fit.OverhangStart + fit.OverhangEnd);
    if (fit.Coverage < options.MinCoverage)
    {
      fit.Problem = Format("the centerline covers only %.0f %% of the tube: the surface reaches "
                           "%.1f mm past its first point and %.1f mm past its last (beyond one "
                           "radius, %.1f mm); give a centerline from one end of the tube to the "
                           "other",
        100.0 * fit.Coverage, fit.OverhangStart, fit.OverhangEnd, p.TypicalRadius);
    }
  }
  return fit;
}

Polyline3 TrimCenterline(const Polyline3& centerline, std::vector<double>& radius, double from,
  double to)
{
  Polyline3 out;
  std::vector<double> r;
  const bool hasRadius = radius.size() == centerline.size();
  double arc = 0.0;
  auto add = [&](const Vec3& p, double rad) {
    if (out.empty() || p != out.back())
    {
      out.push_back(p);
      r.push_back(rad);
    }
  };
  for (size_t i = 0; i + 1 < centerline.size(); ++i)
  {
    const double len = (centerline[i + 1] - centerline[i]).norm();
    const double a = arc, b = arc + len;
    arc = b;
    if (b < from || a > to || len <= 0.0)
    {
      continue;
    }
    const double ra = hasRadius ? radius[i] : 0.0, rb = hasRadius ? radius[i + 1] : 0.0;
    const double f0 = std::clamp((from - a) / len, 0.0, 1.0);
    const double f1 = std::clamp((to - a) / len, 0.0, 1.0);
    add(centerline[i] + f0 * (centerline[i + 1] - centerline[i]), ra + f0 * (rb - ra));
    add(centerline[i] + f1 * (centerline[i + 1] - centerline[i]), ra + f1 * (rb - ra));
  }
  if (hasRadius)
  {
    radius = r;
  }
  return out;
}

namespace
{
double PolylineLength(const Polyline3& p)
{
  double l = 0.0;
  for (size_t i = 1; i < p.size(); ++i)
  {
    l += (p[i] - p[i - 1]).norm();
  }
  return l;
}

void BinomialPass(Polyline3& p, Polyline3& tmp)
{
  tmp = p;
  for (size_t i = 1; i + 1 < p.size(); ++i)
  {
    p[i] = 0.25 * (tmp[i - 1] + 2.0 * tmp[i] + tmp[i + 1]);
  }
}
}

CenterlineSmoothing SmoothRoughCenterline(Polyline3& centerline, double roughLengthExcess,
  int maxPasses)
{
  CenterlineSmoothing r;
  r.LengthBefore = r.LengthAfter = PolylineLength(centerline);
  if (centerline.size() < 3 || !(r.LengthBefore > 0.0))
  {
    return r;
  }
  Polyline3 trial = centerline, tmp;
  for (int k = 0; k < 10; ++k)
  {
    BinomialPass(trial, tmp);
  }
  if (r.LengthBefore <= (1.0 + roughLengthExcess) * PolylineLength(trial))
  {
    return r; // smooth: unchanged
  }
  double length = r.LengthBefore;
  for (; r.Passes < maxPasses;)
  {
    BinomialPass(centerline, tmp);
    ++r.Passes;
    const double l = PolylineLength(centerline);
    const bool done = l > (1.0 - 0.002) * length;
    length = l;
    if (done && r.Passes >= 10)
    {
      break;
    }
  }
  r.LengthAfter = length;
  return r;
}

FittedCenterline FitCenterlineToSurface(const TriMesh& closedMesh, const Polyline3& centerline,
  const std::vector<double>& radius, bool checkUnits)
{
  if (checkUnits)
  {
    const std::string units = CheckCenterlineUnits(closedMesh, centerline);
    if (!units.empty())
    {
      throw Error("centerline: " + units);
    }
  }
  FittedCenterline out;
  out.Points = centerline;
  out.Radius = radius;
  out.Fit = CheckCenterlineFit(closedMesh, out.Points);
  if (!out.Fit.Problem.empty())
  {
    throw Error("centerline: " + out.Fit.Problem);
  }
  const std::string radiusProblem = CheckRadiusUnits(out.Radius, out.Fit.TypicalRadius);
  if (!radiusProblem.empty())
  {
    throw Error("centerline: " + radiusProblem);
  }
  if (out.Fit.TrimStart > 0.0 || out.Fit.TrimEnd > 0.0)
  {
    out.Points = TrimCenterline(
      out.Points, out.Radius, out.Fit.TrimStart, out.Fit.Length - out.Fit.TrimEnd);
    out.Changed = true;
    if (out.Points.size() < 3)
    {
      throw Error("centerline: fewer than 3 points are left inside the surface");
    }
  }
  // A rough (zigzag) centerline is smoothed, unless the smoothed one fits worse.
  Polyline3 smoothed = out.Points;
  const CenterlineSmoothing sm = SmoothRoughCenterline(smoothed);
  if (sm.Passes > 0)
  {
    const CenterlineFit again = CheckCenterlineFit(closedMesh, smoothed);
    if (again.Problem.empty() && again.TrimStart + again.TrimEnd == 0.0)
    {
      out.Points = smoothed;
      out.Smoothing = sm;
      out.Changed = true;
    }
  }
  return out;
}
}
