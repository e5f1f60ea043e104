// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomWall.h"

#include "tubemapError.h"
#include "tubemapPhantomRandom.h"
#include "tubemapConstants.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tubemap
{
namespace
{
constexpr double kBucket = 0.5;        // mm, bucket size of the fold / polyp look-up tables
constexpr double kPolypEndMargin = 50; // mm from either end of the centerline
constexpr double kFoldEndMargin = 40;  // mm from the cecum's end (plus the half width)

double WrapAngle(double a)
{
  // to (-pi, pi]
  a = std::fmod(a, 2.0 * Pi);
  if (a <= -Pi)
  {
    a += 2.0 * Pi;
  }
  else if (a > Pi)
  {
    a -= 2.0 * Pi;
  }
  return a;
}

// The fold or polyp index a look-up table holds for arc length s (-1: none), s clamped to it.
// -1 where no entry covers s (every bucket is -1 when the list is empty).
int BucketEntry(const std::vector<int>& bucket, double s)
{
  if (bucket.empty())
  {
    return -1;
  }
  const long b = std::min(static_cast<long>(bucket.size()) - 1,
    std::max(0L, static_cast<long>(std::floor(s / kBucket))));
  return bucket[b];
}
}

PhantomWall::PhantomWall(const PhantomCenterline& centerline, const PhantomParameters& parameters)
  : Centerline(&centerline)
  , HalfWidth(parameters.FoldHalfWidth)
{
  ValidatePhantomParameters(parameters);
  const double length = centerline.Length();

  // Haustral folds.
  if (parameters.HaustralFolds && parameters.FoldDepth > 0.0)
  {
    PhantomRandom rng(PhantomSubSeed(parameters.Seed, 3));
    const double rectumEnd = centerline.Segment("rectum").End;
    double s = rectumEnd + 0.5 * rng.Uniform(parameters.FoldSpacingMin, parameters.FoldSpacingMax);
    const double last = length - kFoldEndMargin - this->HalfWidth;
    while (s <= last)
    {
      HaustralFold fold;
      fold.ArcLength = s;
      fold.Depth = parameters.FoldDepth * rng.Uniform(0.75, 1.25);
      fold.Phase = rng.Uniform(0.0, 2.0 * Pi / 3.0);
      this->FoldList.push_back(fold);
      s += rng.Uniform(parameters.FoldSpacingMin, parameters.FoldSpacingMax);
    }
  }
  for (const HaustralFold& f : this->FoldList)
  {
    this->FoldCos3.push_back(std::cos(3.0 * f.Phase));
    this->FoldSin3.push_back(std::sin(3.0 * f.Phase));
  }

  // Look-up tables (the polyp table is filled once the polyps are placed).
  const std::size_t buckets = static_cast<std::size_t>(std::ceil(length / kBucket)) + 1;
  this->FoldBucket.assign(buckets, -1);
  this->PolypBucket.assign(buckets, -1);
  auto mark = [&](std::vector<int>& table, double a, double b, int value) {
    const long first = std::max(0L, static_cast<long>(std::floor(a / kBucket)));
    const long last = std::min(static_cast<long>(buckets) - 1, static_cast<long>(std::floor(b / kBucket)));
    for (long k = first; k <= last; ++k)
    {
      table[k] = value;
    }
  };
  for (std::size_t k = 0; k < this->FoldList.size(); ++k)
  {
    const double s = this->FoldList[k].ArcLength;
    mark(this->FoldBucket, s - this->HalfWidth, s + this->HalfWidth, static_cast<int>(k));
  }

  // Polyps: rejection sampling, each at least 50 mm from the ends and
  // max(30, D_i + D_j + 10) mm from the others along the centerline.
  {
    PhantomRandom rng(PhantomSubSeed(parameters.Seed, 4));
    for (std::size_t id = 0; id < parameters.PolypDiameters.size(); ++id)
    {
      const double d = parameters.PolypDiameters[id];
      const double lo = kPolypEndMargin + d;
      const double hi = length - kPolypEndMargin - d;
      bool placed = false;
      for (int attempt = 0; attempt < 10000 && !placed && hi > lo; ++attempt)
      {
        const double s = rng.Uniform(lo, hi);
        const double theta = rng.Uniform(0.0, 2.0 * Pi);
        bool ok = true;
        for (const Polyp& q : this->PolypList)
        {
          if (std::abs(q.ArcLength - s) < std::max(30.0, d + q.Diameter + 10.0))
          {
            ok = false;
            break;
          }
        }
        if (!ok)
        {
          continue;
        }
        Polyp p;
        p.Id = static_cast<int>(id);
        p.Diameter = d;
        p.Height = 0.5 * d;
        p.ArcLength = s;
        p.Angle = theta;
        this->PolypList.push_back(p);
        placed = true;
      }
      if (!placed)
      {
        std::ostringstream msg;
        msg << "cannot place polyp " << id << " (diameter " << d << " mm): the " << length
            << " mm colon has no free position 50 mm from its ends and 30 mm from the other "
               "polyps";
        throw Error(msg.str());
      }
    }
  }
  for (Polyp& p : this->PolypList)
  {
    const double rp = centerline.RadiusAt(p.ArcLength);
    this->PolypWallRadius.push_back(rp);
    this->PlacePolyp(p, centerline);
  }
  for (std::size_t k = 0; k < this->PolypList.size(); ++k)
  {
    const double s = this->PolypList[k].ArcLength;
    const double a = this->PolypList[k].Diameter;
    mark(this->PolypBucket, s - a, s + a, static_cast<int>(k));
  }
}

void PhantomWall::PlacePolyp(Polyp& p, const PhantomCenterline& centerline) const
{
  const PhantomFrame f = centerline.FrameAt(p.ArcLength);
  const Vec3 u = std::cos(p.Angle) * f.Normal + std::sin(p.Angle) * f.Binormal;
  const double wall = this->RadiusWithoutPolyps(p.ArcLength, p.Angle);
  p.Base = f.Origin + wall * u;
  p.Apex = f.Origin + (wall - p.Height) * u;
  p.Center = f.Origin + (wall - 0.5 * p.Height) * u;
}

double PhantomWall::FoldTerm(double s, double c, double sn, double* dfds, double* dfdtheta) const
{
  *dfds = 0.0;
  *dfdtheta = 0.0;
  const int k = BucketEntry(this->FoldBucket, s);
  if (k < 0)
  {
    return 0.0;
  }
  const HaustralFold& fold = this->FoldList[k];
  const double x = (s - fold.ArcLength) / this->HalfWidth;
  if (!(std::abs(x) < 1.0))
  {
    return 0.0;
  }
  // cos(3 theta), sin(3 theta) from (cos theta, sin theta) without trigonometric calls.
  const double c3 = c * (4.0 * c * c - 3.0);
  const double s3 = sn * (3.0 - 4.0 * sn * sn);
  const double cosd = c3 * this->FoldCos3[k] + s3 * this->FoldSin3[k];  // cos(3(theta - phi))
  const double sind = s3 * this->FoldCos3[k] - c3 * this->FoldSin3[k];  // sin(3(theta - phi))
  const double angular = 0.7 + 0.3 * cosd;
  const double along = 0.5 * (1.0 + std::cos(Pi * x));
  const double dalong = -0.5 * Pi * std::sin(Pi * x) / this->HalfWidth;
  *dfds = fold.Depth * angular * dalong;
  *dfdtheta = fold.Depth * (-0.9 * sind) * along;
  return fold.Depth * angular * along;
}

PhantomWallSample PhantomWall::Evaluate(double s, double c, double sn) const
{
  if (this->Material)
  {
    return this->EvaluateDeformed(s, c, sn);
  }
  const double length = this->Centerline->Length();
  s = std::min(std::max(s, 0.0), length);
  double dR = 0.0;
  const double R = this->Centerline->RadiusAt(s, &dR);
  double fs, ft;
  const double f = this->FoldTerm(s, c, sn, &fs, &ft);
  PhantomWallSample out;
  out.Radius = R * (1.0 - f);
  out.DrDs = dR * (1.0 - f) - R * fs;
  out.DrDtheta = -R * ft;
  out.BaseRadius = out.Radius;
  out.BaseDrDs = out.DrDs;
  out.BaseDrDtheta = out.DrDtheta;
  double hs, ht;
  const double h = this->PolypTerm(s, c, sn, &hs, &ht, &out.PolypId);
  if (out.PolypId >= 0)
  {
    out.Radius -= h;
    out.DrDs -= hs;
    out.DrDtheta -= ht;
  }
  return out;
}

double PhantomWall::PolypTerm(
  double s, double c, double sn, double* dhds, double* dhdtheta, int* id) const
{
  *dhds = 0.0;
  *dhdtheta = 0.0;
  *id = -1;
  const int k = BucketEntry(this->PolypBucket, s);
  if (k < 0)
  {
    return 0.0;
  }
  const Polyp& p = this->PolypList[k];
  const double a = p.Diameter;
  const double ds = s - p.ArcLength;
  if (!(std::abs(ds) < a))
  {
    return 0.0;
  }
  const double rp = this->PolypWallRadius[k];
  const double dtheta = WrapAngle(std::atan2(sn, c) - p.Angle);
  const double w = rp * dtheta;
  const double q = (ds * ds + w * w) / (a * a);
  if (!(q < 1.0))
  {
    return 0.0;
  }
  const double dhdq = -2.0 * p.Height * (1.0 - q);
  *dhds = dhdq * 2.0 * ds / (a * a);
  *dhdtheta = dhdq * 2.0 * w * rp / (a * a);
  *id = p.Id;
  return p.Height * (1.0 - q) * (1.0 - q);
}

PhantomWall::PhantomWall(
  const PhantomCenterline& centerline, const PhantomWall& material, const PhantomMaterialMap& map)
  : Centerline(&centerline)
  , HalfWidth(material.HalfWidth)
  , Material(&material)
  , Map(&map)
{
  for (const HaustralFold& f : material.Folds())
  {
    HaustralFold g = f;
    g.ArcLength = map.ToProne(f.ArcLength);
    g.Phase = f.Phase + map.Twist(f.ArcLength);
    this->FoldList.push_back(g);
  }
  for (const Polyp& q : material.Polyps())
  {
    Polyp p = q;
    p.ArcLength = map.ToProne(q.ArcLength);
    p.Angle = std::fmod(q.Angle + map.Twist(q.ArcLength) + 4.0 * Pi, 2.0 * Pi);
    this->PlacePolyp(p, centerline);
    this->PolypList.push_back(p);
  }
}

// r'(s', theta') = R'(s') (1 - f(s, theta)) - h(s, theta), s = S(s'), theta = theta' - tau(s):
// the chain rule gives d/ds' = S' (d/ds - tau' d/dtheta) on the material terms.
PhantomWallSample PhantomWall::EvaluateDeformed(double sp, double cp, double snp) const
{
  const double length = this->Centerline->Length();
  sp = std::min(std::max(sp, 0.0), length);
  double dSds = 1.0, dTau = 0.0;
  const double s = this->Map->ToSupine(sp, &dSds);
  const double tau = this->Map->Twist(s, &dTau);
  const double ct = std::cos(tau), st = std::sin(tau);
  const double c = cp * ct + snp * st; // cos(theta' - tau)
  const double sn = snp * ct - cp * st;
  double dR = 0.0;
  const double R = this->Centerline->RadiusAt(sp, &dR);
  double fs, ft;
  const double f = this->Material->FoldTerm(s, c, sn, &fs, &ft);
  PhantomWallSample out;
  out.Radius = R * (1.0 - f);
  out.DrDs = dR * (1.0 - f) - R * dSds * (fs - dTau * ft);
  out.DrDtheta = -R * ft;
  out.BaseRadius = out.Radius;
  out.BaseDrDs = out.DrDs;
  out.BaseDrDtheta = out.DrDtheta;
  double hs, ht;
  const double h = this->Material->PolypTerm(s, c, sn, &hs, &ht, &out.PolypId);
  if (out.PolypId >= 0)
  {
    out.Radius -= h;
    out.DrDs -= dSds * (hs - dTau * ht);
    out.DrDtheta -= ht;
  }
  return out;
}

double PhantomWall::Radius(double s, double theta) const
{
  return this->Evaluate(s, std::cos(theta), std::sin(theta)).Radius;
}

double PhantomWall::RadiusWithoutPolyps(double s, double theta) const
{
  if (this->Material)
  {
    return this->EvaluateDeformed(s, std::cos(theta), std::sin(theta)).BaseRadius;
  }
  const double length = this->Centerline->Length();
  s = std::min(std::max(s, 0.0), length);
  double fs, ft;
  const double f = this->FoldTerm(s, std::cos(theta), std::sin(theta), &fs, &ft);
  return this->Centerline->RadiusAt(s) * (1.0 - f);
}
}
