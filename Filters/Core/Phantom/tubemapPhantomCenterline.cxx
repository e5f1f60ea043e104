// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomCenterline.h"

#include "tubemapError.h"
#include "tubemapPhantomRandom.h"
#include "tubemapRotationMinimizingFrame.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

namespace tubemap
{
namespace
{
// The anatomical layout, patient LPS mm, anus near the origin. Radii in mm with the range each
// control point's radius is clamped to after jitter. A named point starts that anatomical part;
// the part ends where the next one starts (the last ends at the cecum's tip).
struct ControlSpec
{
  double X, Y, Z;
  double Radius, MinRadius, MaxRadius;
  const char* Starts;
};

// Designed so that the unjittered curve passes every check for any length in [1200, 1600]
// (a uniform scale of about 0.85 to 1.15): the sigmoid forms an alpha loop whose return limb
// passes in front of (-y) the rectosigmoid junction, crossing it in the frontal projection; the
// transverse colon sags deep in front of the sigmoid loop.
const ControlSpec kLayout[] = {
  // rectum: up along the sacrum, posterior, near the midline
  { 0, 30, 0, 20, 20, 22, "rectum" },
  { 0, 48, 40, 23, 21, 25, nullptr },
  { -4, 63, 85, 24, 22, 25, nullptr },
  // sigmoid: an alpha loop
  { 0, 62, 130, 19, 17, 21, "sigmoid" },
  { 32, 52, 170, 15, 14, 16, nullptr },
  { 46, 14, 210, 13, 12, 14, nullptr },
  { -8, -14, 232, 13, 12, 14, nullptr },
  { -56, -8, 196, 13, 12, 14, nullptr },
  { -40, -8, 150, 13, 12, 14, nullptr },
  { 24, -4, 138, 14, 13, 15, nullptr },
  // descending colon: left, posterior, going up
  { 84, 24, 146, 15, 14, 16, "descending" },
  { 108, 40, 190, 16, 15, 17, nullptr },
  { 116, 48, 240, 16, 15, 17, nullptr },
  { 116, 50, 290, 17, 16, 18, nullptr },
  // splenic flexure: high on the left
  { 108, 44, 330, 18, 17, 19, "splenic flexure" },
  { 86, 18, 346, 20, 19, 21, nullptr },
  // transverse colon: to the right, sagging deep down anteriorly in front of the sigmoid
  { 55, -30, 320, 21, 20, 22, "transverse" },
  { 46, -62, 276, 22, 21, 23, nullptr },
  { 40, -72, 236, 23, 22, 24, nullptr },
  { 27, -77, 203, 23, 22, 24, nullptr },
  { -5, -78, 190, 23, 22, 24, nullptr },
  { -37, -77, 203, 23, 22, 24, nullptr },
  { -50, -72, 236, 23, 22, 24, nullptr },
  { -58, -62, 272, 23, 22, 24, nullptr },
  { -72, -44, 300, 24, 23, 25, nullptr },
  // hepatic flexure: right
  { -96, -14, 316, 24, 23, 25, "hepatic flexure" },
  // ascending colon: going down on the right
  { -118, 16, 298, 25, 24, 26, "ascending" },
  { -122, 28, 250, 25, 24, 26, nullptr },
  { -116, 26, 200, 27, 26, 28, nullptr },
  // cecum: the blind end, bottom right
  { -108, 12, 160, 30, 29, 32, "cecum" },
  { -100, 0, 135, 32, 30, 34, nullptr },
};
constexpr int kControlCount = static_cast<int>(sizeof(kLayout) / sizeof(kLayout[0]));

constexpr double kJitterScales[] = { 1.0, 0.7, 0.45, 0.25, 0.1, 0.0 };
constexpr int kArcSubsteps = 512; // chord table resolution per spline segment
constexpr double kCurvatureSafety = 1.03;

// Uniform cubic B-spline (C2: curvature is continuous, so it has no curvature peaks at the
// control points as an interpolating spline would). The control polygon is extended by the
// reflections 2 Q0 - Q1 and 2 Qn - Qn-1, so the curve starts exactly at Q0 and ends exactly at
// Qn with tangents along Q1 - Q0 and Qn - Qn-1; segment k runs from near Q_k to near Q_k+1.
struct Spline
{
  Polyline3 E; // extended control polygon
  std::vector<double> Cumulative; // arc length at each substep, (segments * K + 1) entries

  int SegmentCount() const { return static_cast<int>(this->E.size()) - 3; }

  void Evaluate(int seg, double u, Vec3& position, Vec3& derivative) const
  {
    const double v = 1.0 - u;
    const double u2 = u * u;
    const double u3 = u2 * u;
    const double b0 = v * v * v / 6.0;
    const double b1 = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
    const double b2 = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
    const double b3 = u3 / 6.0;
    position = b0 * this->E[seg] + b1 * this->E[seg + 1] + b2 * this->E[seg + 2] +
      b3 * this->E[seg + 3];
    const double d0 = -0.5 * v * v;
    const double d1 = 1.5 * u2 - 2.0 * u;
    const double d2 = -1.5 * u2 + u + 0.5;
    const double d3 = 0.5 * u2;
    derivative = d0 * this->E[seg] + d1 * this->E[seg + 1] + d2 * this->E[seg + 2] +
      d3 * this->E[seg + 3];
  }

  void Setup(const Polyline3& points)
  {
    const int n = static_cast<int>(points.size());
    this->E.clear();
    this->E.reserve(n + 2);
    this->E.push_back(2.0 * points[0] - points[1]);
    this->E.insert(this->E.end(), points.begin(), points.end());
    this->E.push_back(2.0 * points[n - 1] - points[n - 2]);
    const int segments = this->SegmentCount();
    // Arc-length table from chords of fine substeps.
    this->Cumulative.assign(static_cast<std::size_t>(segments) * kArcSubsteps + 1, 0.0);
    double total = 0.0;
    Vec3 prev, pos, der;
    this->Evaluate(0, 0.0, prev, der);
    for (int seg = 0; seg < segments; ++seg)
    {
      for (int k = 1; k <= kArcSubsteps; ++k)
      {
        this->Evaluate(seg, static_cast<double>(k) / kArcSubsteps, pos, der);
        total += (pos - prev).norm();
        prev = pos;
        this->Cumulative[static_cast<std::size_t>(seg) * kArcSubsteps + k] = total;
      }
    }
  }

  double Length() const { return this->Cumulative.back(); }

  // Arc length s -> (segment, u) by inverting the chord table.
  void Locate(double s, int& seg, double& u) const
  {
    const auto& c = this->Cumulative;
    s = std::min(std::max(s, 0.0), c.back());
    auto it = std::upper_bound(c.begin(), c.end(), s);
    std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - c.begin()));
    k = std::min(k, c.size() - 1);
    const double a = c[k - 1];
    const double b = c[k];
    const double f = b > a ? (s - a) / (b - a) : 0.0;
    const std::size_t sub = k - 1;
    seg = static_cast<int>(sub / kArcSubsteps);
    u = (static_cast<double>(sub % kArcSubsteps) + f) / kArcSubsteps;
    if (seg >= this->SegmentCount())
    {
      seg = this->SegmentCount() - 1;
      u = 1.0;
    }
  }
};

double Smootherstep(double w, double* derivative)
{
  w = std::min(std::max(w, 0.0), 1.0);
  if (derivative)
  {
    *derivative = 30.0 * w * w * (1.0 - w) * (1.0 - w);
  }
  return w * w * w * (w * (6.0 * w - 15.0) + 10.0);
}

// Segments p0-p1 and q0-q1 in the plane: do they properly cross?
bool SegmentsCross(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1)
{
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  const Vec2 r = p1 - p0;
  const Vec2 s = q1 - q0;
  const double d1 = cross(r, q0 - p0);
  const double d2 = cross(r, q1 - p0);
  const double d3 = cross(s, p0 - q0);
  const double d4 = cross(s, p1 - q0);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}
}

PhantomCenterline::PhantomCenterline(const PhantomParameters& parameters)
{
  ValidatePhantomParameters(parameters);

  // Independent streams: length + radii, and control point jitter.
  PhantomRandom lengthRng(PhantomSubSeed(parameters.Seed, 1));
  PhantomRandom jitterRng(PhantomSubSeed(parameters.Seed, 2));
  const double drawnLength =
    lengthRng.Uniform(PhantomParameters::MinimumLength, PhantomParameters::MaximumLength);
  const double targetLength = parameters.Length > 0.0 ? parameters.Length : drawnLength;

  std::vector<double> radii(kControlCount);
  for (int k = 0; k < kControlCount; ++k)
  {
    const ControlSpec& c = kLayout[k];
    const double r = c.Radius + lengthRng.Symmetric(parameters.RadiusJitter);
    radii[k] = std::min(std::max(r, std::max(c.MinRadius, 12.0)), std::min(c.MaxRadius, 35.0));
  }
  Polyline3 offsets(kControlCount);
  for (int k = 0; k < kControlCount; ++k)
  {
    const double x = jitterRng.Symmetric(1.0);
    const double y = jitterRng.Symmetric(1.0);
    const double z = jitterRng.Symmetric(1.0);
    offsets[k] = Vec3(x, y, z) * parameters.ControlPointJitter;
  }

  std::string failures;
  int attempt = 0;
  for (double scale : kJitterScales)
  {
    Polyline3 controls(kControlCount);
    for (int k = 0; k < kControlCount; ++k)
    {
      controls[k] = Vec3(kLayout[k].X, kLayout[k].Y, kLayout[k].Z) + scale * offsets[k];
    }
    std::string failure;
    if (this->Build(controls, radii, targetLength, parameters.WallThickness, failure))
    {
      this->AcceptedAttempt = attempt;
      return;
    }
    failures += (failures.empty() ? "" : "; ") + failure;
    ++attempt;
  }
  throw Error("phantom centerline: no attempt satisfies the geometric guarantees (" + failures +
    ")");
}

PhantomCenterline::PhantomCenterline(
  const Polyline3& controls, const std::vector<double>& radii, double wallThickness)
{
  if (static_cast<int>(controls.size()) != kControlCount ||
    static_cast<int>(radii.size()) != kControlCount)
  {
    throw Error("phantom centerline: " + std::to_string(controls.size()) + " control points and " +
      std::to_string(radii.size()) + " radii given, the layout has " +
      std::to_string(kControlCount));
  }
  Spline spline;
  spline.Setup(controls);
  std::string failure;
  if (!this->Build(controls, radii, spline.Length(), wallThickness, failure))
  {
    throw Error("phantom centerline: the given control points fail a guarantee (" + failure + ")");
  }
}

bool PhantomCenterline::Build(const Polyline3& rawControls, const std::vector<double>& radii,
  double targetLength, double wallThickness, std::string& failure)
{
  Spline spline;
  spline.Setup(rawControls);
  const double rawLength = spline.Length();
  if (!(rawLength > 0.0) || !std::isfinite(rawLength))
  {
    failure = "degenerate spline";
    return false;
  }
  // Scale about the anus to the target length (a B-spline is affine invariant).
  const double lambda = targetLength / rawLength;
  Polyline3 controls(rawControls.size());
  for (std::size_t k = 0; k < rawControls.size(); ++k)
  {
    controls[k] = rawControls[0] + lambda * (rawControls[k] - rawControls[0]);
  }
  spline.Setup(controls);
  this->TotalLength = spline.Length();
  this->Controls = controls;
  this->ControlRadius = radii;
  this->KnotArcLength.resize(controls.size());
  for (std::size_t k = 0; k < controls.size(); ++k)
  {
    this->KnotArcLength[k] = spline.Cumulative[k * kArcSubsteps];
  }

  // Sweep samples.
  const Index publicSegments = std::max<Index>(1, static_cast<Index>(std::lround(this->TotalLength)));
  const Index sweepSegments = 2 * publicSegments;
  this->Spacing = this->TotalLength / static_cast<double>(sweepSegments);
  this->SweepPoints.resize(sweepSegments + 1);
  this->SweepTangents.resize(sweepSegments + 1);
  this->SweepNormals.resize(sweepSegments + 1);
  for (Index i = 0; i <= sweepSegments; ++i)
  {
    int seg;
    double u;
    spline.Locate(static_cast<double>(i) * this->Spacing, seg, u);
    Vec3 pos, der;
    spline.Evaluate(seg, u, pos, der);
    this->SweepPoints[i] = pos;
    this->SweepTangents[i] = der.normalized();
  }
  this->SweepPoints.front() = controls.front();
  this->SweepPoints.back() = controls.back();

  // Rotation-minimizing frame by double reflection.
  this->SweepNormals = RotationMinimizingNormals(this->SweepPoints, this->SweepTangents);

  // Public 1 mm centerline.
  this->PublicPoints.resize(publicSegments + 1);
  this->PublicRadius.resize(publicSegments + 1);
  this->PublicArcLength.resize(publicSegments + 1);
  for (Index i = 0; i <= publicSegments; ++i)
  {
    this->PublicPoints[i] = this->SweepPoints[2 * i];
    this->PublicArcLength[i] = static_cast<double>(2 * i) * this->Spacing;
    this->PublicRadius[i] = this->RadiusAt(this->PublicArcLength[i]);
  }

  // Anatomical segments.
  this->AnatomicalSegments.clear();
  for (int k = 0; k < kControlCount; ++k)
  {
    if (!kLayout[k].Starts)
    {
      continue;
    }
    if (!this->AnatomicalSegments.empty())
    {
      this->AnatomicalSegments.back().End = this->KnotArcLength[k];
    }
    PhantomSegment seg;
    seg.Name = kLayout[k].Starts;
    seg.Begin = this->KnotArcLength[k];
    this->AnatomicalSegments.push_back(seg);
  }
  this->AnatomicalSegments.back().End = this->TotalLength;

  std::ostringstream why;
  // Check 1: curvature radius >= max(1.2 R, R + T + 1) (times a small safety factor).
  double worstRatio = 1e300;
  double worstAt = 0.0;
  for (Index i = 0; i < sweepSegments; ++i)
  {
    const Vec3& a = this->SweepTangents[i];
    const Vec3& b = this->SweepTangents[i + 1];
    const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
    const double s = (static_cast<double>(i) + 0.5) * this->Spacing;
    const double r = this->RadiusAt(s);
    const double required = std::max(CurvatureFactor * r, r + wallThickness + 1.0);
    const double curvatureRadius = angle > 0.0 ? this->Spacing / angle : 1e300;
    const double ratio = curvatureRadius / required;
    if (ratio < worstRatio)
    {
      worstRatio = ratio;
      worstAt = s;
    }
  }
  this->CurvatureRatio = worstRatio;
  if (worstRatio < kCurvatureSafety)
  {
    why << "curvature radius / required = " << worstRatio << " at s = " << worstAt << " mm";
    failure = why.str();
    return false;
  }

  // Check 2: non-neighbouring points are far apart (grid of 1 mm points + virtual cap points).
  struct Probe
  {
    Vec3 P;
    double R;
    double S;
  };
  std::vector<Probe> probes;
  probes.reserve(this->PublicPoints.size() + 80);
  double maxRadius = 0.0;
  for (std::size_t i = 0; i < this->PublicPoints.size(); ++i)
  {
    probes.push_back({ this->PublicPoints[i], this->PublicRadius[i], this->PublicArcLength[i] });
    maxRadius = std::max(maxRadius, this->PublicRadius[i]);
  }
  for (int end = 0; end < 2; ++end)
  {
    const Vec3 c = end == 0 ? this->SweepPoints.front() : this->SweepPoints.back();
    const Vec3 t = end == 0 ? -this->SweepTangents.front() : this->SweepTangents.back();
    const double r = end == 0 ? this->PublicRadius.front() : this->PublicRadius.back();
    for (double d = 1.0; d < r; d += 1.0)
    {
      const double rr = std::sqrt(r * r - d * d);
      probes.push_back({ c + d * t, rr, end == 0 ? -d : this->TotalLength + d });
    }
  }
  const double query = 2.0 * maxRadius + 2.0 * wallThickness + SeparationMargin;
  Vec3 lo = probes[0].P, hi = probes[0].P;
  for (const Probe& p : probes)
  {
    lo = lo.cwiseMin(p.P);
    hi = hi.cwiseMax(p.P);
  }
  const double cell = query;
  auto key = [&](const Vec3& p, int dx, int dy, int dz) {
    const long long ix = static_cast<long long>(std::floor((p.x() - lo.x()) / cell)) + dx;
    const long long iy = static_cast<long long>(std::floor((p.y() - lo.y()) / cell)) + dy;
    const long long iz = static_cast<long long>(std::floor((p.z() - lo.z()) / cell)) + dz;
    // Unsigned arithmetic: wrapping is intended (a hash of the cell coordinates).
    return (static_cast<std::uint64_t>(ix) * 1315423911ULL + static_cast<std::uint64_t>(iy)) *
      2654435761ULL + static_cast<std::uint64_t>(iz);
  };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  for (int i = 0; i < static_cast<int>(probes.size()); ++i)
  {
    grid[key(probes[i].P, 0, 0, 0)].push_back(i);
  }
  double worstSlack = 1e300;
  int worstI = -1, worstJ = -1;
  for (int i = 0; i < static_cast<int>(probes.size()); ++i)
  {
    const Probe& a = probes[i];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          auto it = grid.find(key(a.P, dx, dy, dz));
          if (it == grid.end())
          {
            continue;
          }
          for (int j : it->second)
          {
            if (j <= i)
            {
              continue;
            }
            const Probe& b = probes[j];
            if (std::abs(a.S - b.S) <= 2.0 * (a.R + b.R))
            {
              continue;
            }
            const double slack =
              (a.P - b.P).norm() - (a.R + b.R + 2.0 * wallThickness + SeparationMargin);
            if (slack < worstSlack)
            {
              worstSlack = slack;
              worstI = i;
              worstJ = j;
            }
          }
        }
  }
  this->SeparationSlack = worstSlack;
  if (worstSlack < 0.0)
  {
    why << "parts at s = " << probes[worstI].S << " and " << probes[worstJ].S
        << " mm are too close (slack " << worstSlack << " mm)";
    failure = why.str();
    return false;
  }

  // Check 3: the sigmoid crosses itself in the frontal (x-z) projection.
  {
    const PhantomSegment& sig = this->Segment("sigmoid");
    const Index i0 = static_cast<Index>(std::floor(sig.Begin));
    const Index i1 = std::min<Index>(publicSegments, static_cast<Index>(std::ceil(sig.End)));
    int crossings = 0;
    for (Index i = i0; i < i1; ++i)
    {
      const Vec2 p0(this->PublicPoints[i].x(), this->PublicPoints[i].z());
      const Vec2 p1(this->PublicPoints[i + 1].x(), this->PublicPoints[i + 1].z());
      for (Index j = i + 2; j < i1; ++j)
      {
        const Vec2 q0(this->PublicPoints[j].x(), this->PublicPoints[j].z());
        const Vec2 q1(this->PublicPoints[j + 1].x(), this->PublicPoints[j + 1].z());
        if (SegmentsCross(p0, p1, q0, q1))
        {
          ++crossings;
        }
      }
    }
    this->Crossings = crossings;
    if (crossings < 1)
    {
      failure = "the sigmoid does not cross itself in the frontal projection";
      return false;
    }
  }
  return true;
}

double PhantomCenterline::RadiusAt(double s, double* derivative) const
{
  const auto& knots = this->KnotArcLength;
  s = std::min(std::max(s, 0.0), this->TotalLength);
  auto it = std::upper_bound(knots.begin(), knots.end(), s);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - knots.begin()));
  k = std::min(k, knots.size() - 1);
  const double a = knots[k - 1];
  const double b = knots[k];
  const double span = b - a;
  double dw = 0.0;
  const double w = Smootherstep(span > 0.0 ? (s - a) / span : 0.0, &dw);
  const double r0 = this->ControlRadius[k - 1];
  const double r1 = this->ControlRadius[k];
  if (derivative)
  {
    *derivative = span > 0.0 ? (r1 - r0) * dw / span : 0.0;
  }
  return r0 + (r1 - r0) * w;
}

PhantomFrame PhantomCenterline::FrameAt(Index segment, double t) const
{
  const Index last = this->SampleCount() - 2;
  segment = std::min(std::max<Index>(segment, 0), last);
  t = std::min(std::max(t, 0.0), 1.0);
  const Vec3& c0 = this->SweepPoints[segment];
  const Vec3& c1 = this->SweepPoints[segment + 1];
  PhantomFrame f;
  f.Origin = c0 + t * (c1 - c0);
  const Vec3 tangent = this->SweepTangents[segment] +
    t * (this->SweepTangents[segment + 1] - this->SweepTangents[segment]);
  f.Tangent = tangent.normalized();
  Vec3 n = this->SweepNormals[segment] +
    t * (this->SweepNormals[segment + 1] - this->SweepNormals[segment]);
  n -= n.dot(f.Tangent) * f.Tangent;
  f.Normal = n.normalized();
  f.Binormal = f.Tangent.cross(f.Normal);
  return f;
}

PhantomFrame PhantomCenterline::FrameAt(double s) const
{
  const double x = std::min(std::max(s, 0.0), this->TotalLength) / this->Spacing;
  const Index last = this->SampleCount() - 2;
  const Index segment = std::min<Index>(static_cast<Index>(std::floor(x)), last);
  return this->FrameAt(segment, x - static_cast<double>(segment));
}

const PhantomSegment& PhantomCenterline::Segment(const std::string& name) const
{
  for (const PhantomSegment& s : this->AnatomicalSegments)
  {
    if (s.Name == name)
    {
      return s;
    }
  }
  throw Error("the phantom has no anatomical segment named '" + name + "'");
}
}
