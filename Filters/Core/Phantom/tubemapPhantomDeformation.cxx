// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomDeformation.h"

#include "tubemapConstants.h"
#include "tubemapError.h"
#include "tubemapPhantomRandom.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
namespace
{
// Layout control points (tubemapPhantomCenterline.cxx, kLayout) of the two mobile parts.
constexpr std::size_t kSigmoidFirst = 3, kSigmoidLast = 9;
constexpr std::size_t kTransverseFirst = 16, kTransverseLast = 24;
constexpr double kScales[] = { 1.0, 0.75, 0.5, 0.25, 0.0 };
constexpr double kRadiusScales[] = { 1.0, 0.5, 0.0 };
constexpr double kDegree = Pi / 180.0;

double Smootherstep(double w, double* derivative)
{
  w = std::min(std::max(w, 0.0), 1.0);
  *derivative = 30.0 * w * w * (1.0 - w) * (1.0 - w);
  return w * w * w * (w * (6.0 * w - 15.0) + 10.0);
}

// Index k of the interval [knots[k], knots[k+1]] holding x (clamped to the ends).
std::size_t Interval(const std::vector<double>& knots, double x)
{
  auto it = std::upper_bound(knots.begin(), knots.end(), x);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - knots.begin()));
  return std::min(k, knots.size() - 1) - 1;
}

// A seeded displacement of 25-50 mm, mostly anterior (-y).
Vec3 DrawDisplacement(PhantomRandom& rng)
{
  const double x = rng.Symmetric(0.3);
  const double z = rng.Symmetric(0.4);
  const double magnitude = rng.Uniform(25.0, PhantomDeformation::MaximumDisplacement);
  return magnitude * Vec3(x, -1.0, z).normalized();
}
}

PhantomDeformation DrawProneDeformation(std::uint64_t seed, std::size_t controlCount)
{
  if (controlCount <= kTransverseLast + 1)
  {
    throw Error("prone deformation: the layout has too few control points");
  }
  PhantomDeformation d;
  d.Displacement.assign(controlCount, Vec3::Zero());
  d.RadiusFactor.assign(controlCount, 1.0);
  d.Twist.assign(controlCount, 0.0);
  d.Slide.assign(controlCount - 1, 0.0);

  PhantomRandom moveRng(PhantomSubSeed(seed, 10));
  const Vec3 sigmoid = DrawDisplacement(moveRng);
  const Vec3 transverse = DrawDisplacement(moveRng);
  // sin() tapers: largest mid-segment, small next to the fixed rectum and flexures.
  for (std::size_t k = kSigmoidFirst; k <= kSigmoidLast; ++k)
  {
    d.Displacement[k] = std::sin(Pi * static_cast<double>(k - kSigmoidFirst + 1) /
                          static_cast<double>(kSigmoidLast - kSigmoidFirst + 2)) * sigmoid;
  }
  for (std::size_t k = kTransverseFirst; k <= kTransverseLast; ++k)
  {
    d.Displacement[k] = std::sin(Pi * static_cast<double>(k - kTransverseFirst + 1) /
                          static_cast<double>(kTransverseLast - kTransverseFirst + 2)) * transverse;
  }

  PhantomRandom radiusRng(PhantomSubSeed(seed, 11));
  const double distension = radiusRng.Uniform(0.9, 1.1);
  for (double& f : d.RadiusFactor)
  {
    f = std::min(std::max(distension * radiusRng.Uniform(0.92, 1.08),
                   PhantomDeformation::MinimumRadiusFactor),
      PhantomDeformation::MaximumRadiusFactor);
  }

  PhantomRandom twistRng(PhantomSubSeed(seed, 12));
  auto amplitude = [&]() {
    const double sign = twistRng.Uniform() < 0.5 ? -1.0 : 1.0;
    return sign * twistRng.Uniform(15.0, 35.0) * kDegree;
  };
  const double aS = amplitude();
  const double aT = amplitude();
  for (std::size_t k = 0; k < controlCount; ++k)
  {
    double t = 0.0;
    if (k > kSigmoidFirst)
    {
      t += aS * std::min(1.0, static_cast<double>(k - kSigmoidFirst) /
                                static_cast<double>(kSigmoidLast - kSigmoidFirst));
    }
    if (k > kTransverseFirst - 1)
    {
      t += aT * std::min(1.0, static_cast<double>(k - kTransverseFirst + 1) /
                                static_cast<double>(kTransverseLast - kTransverseFirst + 1));
    }
    d.Twist[k] = std::min(std::max(t, -PhantomDeformation::MaximumTwist),
      PhantomDeformation::MaximumTwist);
  }

  PhantomRandom slideRng(PhantomSubSeed(seed, 13));
  for (double& b : d.Slide)
  {
    b = slideRng.Symmetric(0.12);
  }
  return d;
}

PhantomCenterline BuildProneCenterline(const PhantomCenterline& supine,
  const PhantomDeformation& deformation, double wallThickness, double& acceptedScale,
  double* acceptedRadiusScale)
{
  const Polyline3& controls = supine.ControlPoints();
  const std::vector<double>& radii = supine.ControlRadii();
  if (deformation.Displacement.size() != controls.size() ||
    deformation.RadiusFactor.size() != radii.size())
  {
    throw Error("prone deformation: drawn for another number of control points");
  }
  const std::vector<PhantomSegment>& supineParts = supine.Segments();
  // The displacement matters most (the centimetres), so for each displacement scale
  // the radius change is shrunk first: a wider lumen is what fails the curvature guarantee at
  // the tight flexures.
  for (double scale : kScales)
  {
    for (double radiusScale : kRadiusScales)
    {
      Polyline3 moved(controls.size());
      std::vector<double> r(radii.size());
      for (std::size_t k = 0; k < controls.size(); ++k)
      {
        moved[k] = controls[k] + scale * deformation.Displacement[k];
        r[k] = std::min(
          std::max(radii[k] * (1.0 + radiusScale * (deformation.RadiusFactor[k] - 1.0)), 12.0),
          35.0);
      }
      const bool last = scale == 0.0 && radiusScale == 0.0;
      try
      {
        PhantomCenterline prone(moved, r, wallThickness);
        const std::vector<PhantomSegment>& proneParts = prone.Segments();
        bool stretchOk = proneParts.size() == supineParts.size();
        for (std::size_t k = 0; stretchOk && k < proneParts.size(); ++k)
        {
          const double ratio = (proneParts[k].End - proneParts[k].Begin) /
            (supineParts[k].End - supineParts[k].Begin);
          stretchOk = ratio >= PhantomDeformation::MinimumStretch &&
            ratio <= PhantomDeformation::MaximumStretch;
        }
        if (stretchOk || last)
        {
          acceptedScale = scale;
          if (acceptedRadiusScale)
          {
            *acceptedRadiusScale = radiusScale;
          }
          return prone;
        }
      }
      catch (const Error&)
      {
        if (last)
        {
          throw;
        }
      }
    }
  }
  throw Error("prone deformation: no scale gives a valid centerline"); // not reached: 0 is valid
}

PhantomMaterialMap::PhantomMaterialMap(const PhantomCenterline& supine,
  const PhantomCenterline& prone, const PhantomDeformation& deformation)
  : TwistKnots(supine.KnotArcLengths())
  , TwistAtKnot(deformation.Twist)
{
  const std::vector<PhantomSegment>& a = supine.Segments();
  const std::vector<PhantomSegment>& b = prone.Segments();
  if (a.size() != b.size() || a.empty() || deformation.Slide.size() < a.size() ||
    this->TwistAtKnot.size() != this->TwistKnots.size())
  {
    throw Error("prone material map: the two centerlines have different layouts");
  }
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    this->SupineKnots.push_back(a[k].Begin);
    this->ProneKnots.push_back(b[k].Begin);
  }
  this->SupineKnots.push_back(supine.Length());
  this->ProneKnots.push_back(prone.Length());
  this->Slide.resize(a.size());
  for (std::size_t k = 0; k < this->Slide.size(); ++k)
  {
    // ds'/ds = ratio / (1 + b cos(2 pi w')): keep both extremes inside the stretch bounds.
    const double ratio = (this->ProneKnots[k + 1] - this->ProneKnots[k]) /
      (this->SupineKnots[k + 1] - this->SupineKnots[k]);
    const double limit = std::max(0.0,
      std::min(1.0 - ratio / PhantomDeformation::MaximumStretch,
        ratio / PhantomDeformation::MinimumStretch - 1.0));
    this->Slide[k] = std::min(std::max(deformation.Slide[k], -limit), limit);
  }
}

double PhantomMaterialMap::ToSupine(double proneArc, double* derivative) const
{
  if (this->IsIdentity())
  {
    if (derivative)
    {
      *derivative = 1.0;
    }
    return proneArc;
  }
  const double sp = std::min(std::max(proneArc, 0.0), this->ProneKnots.back());
  const std::size_t k = Interval(this->ProneKnots, sp);
  const double dKp = this->ProneKnots[k + 1] - this->ProneKnots[k];
  const double dK = this->SupineKnots[k + 1] - this->SupineKnots[k];
  const double wp = (sp - this->ProneKnots[k]) / dKp;
  const double b = this->Slide[k];
  const double w = wp + b * std::sin(2.0 * Pi * wp) / (2.0 * Pi);
  if (derivative)
  {
    *derivative = dK / dKp * (1.0 + b * std::cos(2.0 * Pi * wp));
  }
  return this->SupineKnots[k] + dK * w;
}

double PhantomMaterialMap::ToProne(double supineArc) const
{
  if (this->IsIdentity())
  {
    return supineArc;
  }
  const double s = std::min(std::max(supineArc, 0.0), this->SupineKnots.back());
  const std::size_t k = Interval(this->SupineKnots, s);
  const double dKp = this->ProneKnots[k + 1] - this->ProneKnots[k];
  const double dK = this->SupineKnots[k + 1] - this->SupineKnots[k];
  const double w = (s - this->SupineKnots[k]) / dK;
  const double b = this->Slide[k];
  // Newton on w' + b sin(2 pi w') / (2 pi) = w: monotone with slope >= 1 - |b| > 0.8.
  double wp = w;
  for (int it = 0; it < 50; ++it)
  {
    const double g = wp + b * std::sin(2.0 * Pi * wp) / (2.0 * Pi) - w;
    const double step = g / (1.0 + b * std::cos(2.0 * Pi * wp));
    wp = std::min(std::max(wp - step, 0.0), 1.0);
    if (std::abs(step) < 1e-15)
    {
      break;
    }
  }
  return this->ProneKnots[k] + dKp * wp;
}

double PhantomMaterialMap::Twist(double supineArc, double* derivative) const
{
  if (this->IsIdentity())
  {
    if (derivative)
    {
      *derivative = 0.0;
    }
    return 0.0;
  }
  const double s = std::min(std::max(supineArc, 0.0), this->TwistKnots.back());
  const std::size_t k = Interval(this->TwistKnots, s);
  const double dK = this->TwistKnots[k + 1] - this->TwistKnots[k];
  double dw = 0.0;
  const double w = Smootherstep((s - this->TwistKnots[k]) / dK, &dw);
  const double t0 = this->TwistAtKnot[k];
  const double t1 = this->TwistAtKnot[k + 1];
  if (derivative)
  {
    *derivative = (t1 - t0) * dw / dK;
  }
  return t0 + (t1 - t0) * w;
}

double PhantomMaterialMap::MinimumStretch() const
{
  double m = 1.0;
  for (std::size_t k = 0; k < this->Slide.size(); ++k)
  {
    const double ratio = (this->ProneKnots[k + 1] - this->ProneKnots[k]) /
      (this->SupineKnots[k + 1] - this->SupineKnots[k]);
    m = std::min(m, ratio / (1.0 + std::abs(this->Slide[k])));
  }
  return m;
}

double PhantomMaterialMap::MaximumStretch() const
{
  double m = 1.0;
  for (std::size_t k = 0; k < this->Slide.size(); ++k)
  {
    const double ratio = (this->ProneKnots[k + 1] - this->ProneKnots[k]) /
      (this->SupineKnots[k + 1] - this->SupineKnots[k]);
    m = std::max(m, ratio / (1.0 - std::abs(this->Slide[k])));
  }
  return m;
}
}
