// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSupineProneRegistration.h"

#include "tubemapConstants.h"
#include "tubemapError.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace tubemap
{
namespace
{
constexpr double kFoldSmoothing = 15.0;   // mm, sigma of the ring mean's trend
constexpr double kCurvatureSmoothing = 5.0; // mm
constexpr double kBand = 0.12;            // fraction of the length around the diagonal
constexpr double kRadiusWeight = 0.5;
constexpr double kWindowStep = 4.0;       // mm between angular windows
constexpr int kWindowHalf = 6;            // bins each side of a window's centre
constexpr int kOffsets = 72;              // candidate angular offsets (5 degrees)
constexpr double kTransitionCost = 0.3;   // per window per (offset step)^2
constexpr double kVariationScale = 0.5;   // mm of RMS angular variation that counts fully
constexpr double kOffsetSmoothing = 8.0;  // mm
constexpr double kOrientationSmoothing = 30.0; // bins (mm): the gross radius profile
// Angular harmonics 1 and 2 of each ring are left out of the angular match: they are where the
// centerline runs inside the lumen and how its normal plane cuts a bend (an extracted, smoothed
// centerline is off centre at the bends, differently in the two scans: on CT-extracted walls the
// first harmonic alone put the angle on the wrong fold lobe, 114 degrees off over the last 400 mm
// of phantom seed 2). The folds' three lobes (harmonic 3 and up) carry the match.
constexpr int kRemovedHarmonics = 2;

// Gaussian smoothing of a 1-step profile, sigma in samples, clamped at the ends.
std::vector<double> Smooth(const std::vector<double>& v, double sigma)
{
  const int n = static_cast<int>(v.size());
  const int reach = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(static_cast<std::size_t>(2 * reach + 1));
  for (int k = -reach; k <= reach; ++k)
  {
    kernel[static_cast<std::size_t>(k + reach)] = std::exp(-0.5 * k * k / (sigma * sigma));
  }
  std::vector<double> out(v.size());
  for (int i = 0; i < n; ++i)
  {
    double s = 0.0, w = 0.0;
    for (int k = -reach; k <= reach; ++k)
    {
      const int j = i + k;
      if (j < 0 || j >= n)
      {
        continue;
      }
      s += kernel[static_cast<std::size_t>(k + reach)] * v[static_cast<std::size_t>(j)];
      w += kernel[static_cast<std::size_t>(k + reach)];
    }
    out[static_cast<std::size_t>(i)] = s / w;
  }
  return out;
}

void ZScore(std::vector<double>& v)
{
  double m = 0.0;
  for (double x : v)
  {
    m += x;
  }
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v)
  {
    s += (x - m) * (x - m);
  }
  s = std::sqrt(s / static_cast<double>(v.size()));
  for (double& x : v)
  {
    x = s > 1e-12 ? (x - m) / s : 0.0;
  }
}

// Linear interpolation of a per-bin profile at a fractional bin.
double Sample(const std::vector<double>& v, double x)
{
  x = std::min(std::max(x, 0.0), static_cast<double>(v.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(x), v.size() - 1);
  const std::size_t j = std::min(i + 1, v.size() - 1);
  const double f = x - static_cast<double>(i);
  return (1.0 - f) * v[i] + f * v[j];
}

struct Features
{
  std::vector<double> Fold, LogRadius, Curvature;
};

Features MakeFeatures(const WallProfile& wall, const TubeCoordinates& tube)
{
  Features f;
  const std::vector<double>& mean = wall.RingMean();
  const std::vector<double> trend = Smooth(mean, kFoldSmoothing / wall.ArcStep());
  f.Fold.resize(mean.size());
  f.LogRadius.resize(mean.size());
  for (std::size_t i = 0; i < mean.size(); ++i)
  {
    f.Fold[i] = trend[i] > 0.0 ? mean[i] / trend[i] - 1.0 : 0.0;
    f.LogRadius[i] = std::log(std::max(trend[i], 1e-3));
  }
  // Curvature at the bins from the polyline's points.
  const std::vector<double> k = tube.Curvature();
  const std::vector<double>& arcs = tube.ArcLengths();
  f.Curvature.resize(mean.size());
  std::size_t p = 0;
  for (std::size_t i = 0; i < mean.size(); ++i)
  {
    const double s = static_cast<double>(i) * wall.ArcStep();
    while (p + 2 < arcs.size() && arcs[p + 1] < s)
    {
      ++p;
    }
    const double span = arcs[p + 1] - arcs[p];
    const double t = span > 0.0 ? std::min(std::max((s - arcs[p]) / span, 0.0), 1.0) : 0.0;
    f.Curvature[i] = (1.0 - t) * k[p] + t * k[p + 1];
  }
  f.Curvature = Smooth(f.Curvature, kCurvatureSmoothing / wall.ArcStep());
  ZScore(f.Fold);
  ZScore(f.LogRadius);
  ZScore(f.Curvature);
  return f;
}

// A ring's angular variation without its mean and its harmonics 1 .. kRemovedHarmonics.
void RemoveLowHarmonics(std::vector<double>& ring)
{
  const int n = static_cast<int>(ring.size());
  double mean = 0.0;
  for (double x : ring)
  {
    mean += x;
  }
  mean /= n;
  for (double& x : ring)
  {
    x -= mean;
  }
  for (int h = 1; h <= kRemovedHarmonics && 2 * h < n; ++h)
  {
    double a = 0.0, b = 0.0;
    for (int j = 0; j < n; ++j)
    {
      a += ring[static_cast<std::size_t>(j)] * std::cos(2.0 * Pi * h * j / n);
      b += ring[static_cast<std::size_t>(j)] * std::sin(2.0 * Pi * h * j / n);
    }
    a *= 2.0 / n;
    b *= 2.0 / n;
    for (int j = 0; j < n; ++j)
    {
      ring[static_cast<std::size_t>(j)] -= a * std::cos(2.0 * Pi * h * j / n) + b * std::sin(2.0 * Pi * h * j / n);
    }
  }
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b)
{
  const double n = static_cast<double>(a.size());
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}
}

std::string RegistrationQuality::Rule()
{
  std::ostringstream r;
  r << "low when the centerline length ratio is outside [" << MinimumLengthRatio << ", "
    << MaximumLengthRatio << "], the fold + radius warping cost > " << MaximumPathCost
    << ", the fold correlation < " << MinimumProfileCorrelation << ", the angular correlation < "
    << MinimumAngularCorrelation << " or the angle offset travels > " << MaximumOffsetTravel
    << " degrees along the path";
  return r.str();
}

SupineProneRegistration::SupineProneRegistration(const Polyline3& supineCenterline,
  const Polyline3& supineWall, const Polyline3& proneCenterline, const Polyline3& proneWall)
  : SupineAxis(supineCenterline)
  , ProneAxis(proneCenterline)
  , SupineWallProfile(this->SupineAxis, supineWall)
  , ProneWallProfile(this->ProneAxis, proneWall)
{
  this->Q.LengthRatio = this->ProneAxis.Length() / this->SupineAxis.Length();
  // Orientation: the radius profile is far from symmetric (cecum 29-34 mm, sigmoid 12-16 mm), so
  // a prone centerline given cecum -> anus correlates better reversed; it is then reversed (and
  // its frame restarted at the anus) before anything else.
  {
    const std::vector<double> a = Smooth(this->SupineWallProfile.RingMean(), kOrientationSmoothing);
    const std::vector<double> b = Smooth(this->ProneWallProfile.RingMean(), kOrientationSmoothing);
    std::vector<double> forward(a.size()), backward(a.size());
    const double scale = static_cast<double>(b.size() - 1) / static_cast<double>(a.size() - 1);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      forward[i] = Sample(b, static_cast<double>(i) * scale);
      backward[i] = Sample(b, static_cast<double>(b.size() - 1) - static_cast<double>(i) * scale);
    }
    if (Pearson(a, backward) > Pearson(a, forward))
    {
      Polyline3 reversed(proneCenterline.rbegin(), proneCenterline.rend());
      this->ProneAxis = TubeCoordinates(reversed);
      this->ProneWallProfile = WallProfile(this->ProneAxis, proneWall);
      this->Q.ProneReversed = true;
    }
  }
  this->MatchArcs();
  this->MatchAngles();
  std::ostringstream why;
  if (this->Q.LengthRatio < RegistrationQuality::MinimumLengthRatio ||
    this->Q.LengthRatio > RegistrationQuality::MaximumLengthRatio)
  {
    why << "the centerline lengths differ by a factor " << this->Q.LengthRatio << " (outside ["
        << RegistrationQuality::MinimumLengthRatio << ", "
        << RegistrationQuality::MaximumLengthRatio << "]); ";
  }
  // The wall's own profiles only: the curvature changes when the mobile parts move, and an
  // extracted centerline's curvature is noisy at its ends.
  const double material = this->Q.FoldCost + this->Q.RadiusCost;
  if (material > RegistrationQuality::MaximumPathCost)
  {
    why << "the wall profiles along the path differ (mean fold + radius warping cost "
        << material << " > " << RegistrationQuality::MaximumPathCost << "); ";
  }
  if (this->Q.ProfileCorrelation < RegistrationQuality::MinimumProfileCorrelation)
  {
    why << "the fold profiles correlate " << this->Q.ProfileCorrelation
        << " after the path match (< " << RegistrationQuality::MinimumProfileCorrelation << "); ";
  }
  if (this->Q.AngularCorrelation < RegistrationQuality::MinimumAngularCorrelation)
  {
    why << "the walls' angular profiles correlate " << this->Q.AngularCorrelation
        << " (< " << RegistrationQuality::MinimumAngularCorrelation << "); ";
  }
  if (this->Q.OffsetTravel > RegistrationQuality::MaximumOffsetTravel)
  {
    why << "the angle offset wanders " << this->Q.OffsetTravel << " degrees along the path (> "
        << RegistrationQuality::MaximumOffsetTravel << "); ";
  }
  this->Q.Reason = why.str();
  if (!this->Q.Reason.empty())
  {
    this->Q.Reason.resize(this->Q.Reason.size() - 2);
    this->Q.LowConfidence = true;
  }
  this->Elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
}

void SupineProneRegistration::MatchArcs()
{
  const Features a = MakeFeatures(this->SupineWallProfile, this->SupineAxis);
  const Features b = MakeFeatures(this->ProneWallProfile, this->ProneAxis);
  const int n = static_cast<int>(a.Fold.size());
  const int m = static_cast<int>(b.Fold.size());
  const double inf = std::numeric_limits<double>::infinity();
  const double slope = static_cast<double>(m - 1) / static_cast<double>(n - 1);
  const double band = kBand * std::max(n, m);
  auto cost = [&](int i, int j) {
    const double d0 = a.Fold[i] - b.Fold[j];
    const double d1 = a.LogRadius[i] - b.LogRadius[j];
    // No curvature term: an extracted centerline's curvature is noisy (z-scored mismatch 0.13-0.22
    // on CT-extracted pairs against 0.01-0.03 on the phantom's own) and with weight 0.25 it slid
    // the warp by up to 52 mm over 300 mm of phantom seed 4; without it the phantom-surface
    // errors do not grow either (seeds 1-10: polyp p95 2.13 mm against 2.57 mm).
    return d0 * d0 + kRadiusWeight * d1 * d1;
  };
  std::vector<double> D(static_cast<std::size_t>(n) * m, inf);
  std::vector<unsigned char> from(static_cast<std::size_t>(n) * m, 0);
  auto at = [&](int i, int j) -> double& { return D[static_cast<std::size_t>(i) * m + j]; };
  for (int i = 0; i < n; ++i)
  {
    const int jc = static_cast<int>(std::lround(i * slope));
    const int j0 = std::max(0, static_cast<int>(jc - band));
    const int j1 = std::min(m - 1, static_cast<int>(jc + band));
    for (int j = j0; j <= j1; ++j)
    {
      const double c = cost(i, j);
      if (i == 0 && j == 0)
      {
        at(i, j) = c;
        continue;
      }
      double best = inf;
      unsigned char step = 0;
      if (i >= 1 && j >= 1 && at(i - 1, j - 1) < best)
      {
        best = at(i - 1, j - 1);
        step = 1;
      }
      // (2,3) and (3,2) through their intermediate cells: local stretch within [2/3, 3/2],
      // wide for the 15 % of a real colon, narrow enough that unrelated fold sequences do not
      // line up (a freer warp matches most folds of any colon to some fold of another).
      if (i >= 2 && j >= 3 && at(i - 2, j - 3) + cost(i - 1, j - 2) + cost(i, j - 1) < best)
      {
        best = at(i - 2, j - 3) + cost(i - 1, j - 2) + cost(i, j - 1);
        step = 2;
      }
      if (i >= 3 && j >= 2 && at(i - 3, j - 2) + cost(i - 2, j - 1) + cost(i - 1, j) < best)
      {
        best = at(i - 3, j - 2) + cost(i - 2, j - 1) + cost(i - 1, j);
        step = 3;
      }
      if (step != 0)
      {
        at(i, j) = best + c;
        from[static_cast<std::size_t>(i) * m + j] = step;
      }
    }
  }
  if (!std::isfinite(at(n - 1, m - 1)))
  {
    throw Error("registration: the centerlines cannot be matched along the path (their lengths "
                "differ by more than a factor 1.5)");
  }
  // Back-track; every supine bin on the path gets the mean of its prone bins.
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0), count(static_cast<std::size_t>(n), 0.0);
  int i = n - 1, j = m - 1, cells = 0;
  double total = 0.0;
  double terms[3] = { 0.0, 0.0, 0.0 };
  auto visit = [&](int ii, int jj) {
    sum[static_cast<std::size_t>(ii)] += jj;
    count[static_cast<std::size_t>(ii)] += 1.0;
    total += cost(ii, jj);
    const double d0 = a.Fold[ii] - b.Fold[jj];
    const double d1 = a.LogRadius[ii] - b.LogRadius[jj];
    const double d2 = a.Curvature[ii] - b.Curvature[jj];
    terms[0] += d0 * d0;
    terms[1] += kRadiusWeight * d1 * d1;
    terms[2] += d2 * d2;
    ++cells;
  };
  while (true)
  {
    visit(i, j);
    if (i == 0 && j == 0)
    {
      break;
    }
    const unsigned char step = from[static_cast<std::size_t>(i) * m + j];
    if (step == 1)
    {
      --i;
      --j;
    }
    else if (step == 2)
    {
      visit(i, j - 1);
      visit(i - 1, j - 2);
      i -= 2;
      j -= 3;
    }
    else
    {
      visit(i - 1, j);
      visit(i - 2, j - 1);
      i -= 3;
      j -= 2;
    }
  }
  this->Q.PathCost = total / cells;
  this->Q.FoldCost = terms[0] / cells;
  this->Q.RadiusCost = terms[1] / cells;
  this->Q.CurvatureCost = terms[2] / cells;
  std::vector<double> map(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
  {
    map[static_cast<std::size_t>(k)] = sum[static_cast<std::size_t>(k)] / count[static_cast<std::size_t>(k)];
  }
  map = Smooth(map, 3.0 / this->SupineWallProfile.ArcStep());
  for (int k = 1; k < n; ++k)
  {
    map[static_cast<std::size_t>(k)] = std::max(map[static_cast<std::size_t>(k)], map[static_cast<std::size_t>(k - 1)]);
  }
  this->ArcMap.resize(map.size());
  std::vector<double> warped(map.size());
  for (std::size_t k = 0; k < map.size(); ++k)
  {
    this->ArcMap[k] = map[k] * this->ProneWallProfile.ArcStep();
    warped[k] = Sample(b.Fold, map[k]);
  }
  this->Q.ProfileCorrelation = Pearson(a.Fold, warped);
}

void SupineProneRegistration::MatchAngles()
{
  const WallProfile& A = this->SupineWallProfile;
  const WallProfile& B = this->ProneWallProfile;
  const int nAng = A.AngleBins();
  const double da = 2.0 * Pi / nAng;
  const double dOff = 2.0 * Pi / kOffsets;
  const int windows = std::max(1, static_cast<int>(this->SupineAxis.Length() / kWindowStep) + 1);
  std::vector<std::vector<double>> corr(static_cast<std::size_t>(windows),
    std::vector<double>(kOffsets, 0.0));
  std::vector<double> weight(static_cast<std::size_t>(windows), 0.0);
  this->OffsetArc.resize(static_cast<std::size_t>(windows));
  if (kOffsets % nAng != 0)
  {
    throw Error("registration: the wall profile's angle bins must divide the angular offsets");
  }
  const int ratio = kOffsets / nAng; // offsets per angle bin
  std::vector<double> av(static_cast<std::size_t>(nAng)), bv(static_cast<std::size_t>(kOffsets));
  for (int w = 0; w < windows; ++w)
  {
    const double centre = std::min(w * kWindowStep, this->SupineAxis.Length());
    this->OffsetArc[static_cast<std::size_t>(w)] = centre;
    const int ic = static_cast<int>(std::lround(centre / A.ArcStep()));
    double aa = 0.0, bb = 0.0;
    int samples = 0;
    std::vector<double>& c = corr[static_cast<std::size_t>(w)];
    for (int i = std::max(0, ic - kWindowHalf); i <= std::min(A.ArcBins() - 1, ic + kWindowHalf); ++i)
    {
      const double sp = this->ArcMap[static_cast<std::size_t>(i)];
      for (int j = 0; j < nAng; ++j)
      {
        av[static_cast<std::size_t>(j)] = A.Bin(i, j);
      }
      for (int q = 0; q < kOffsets; ++q)
      {
        bv[static_cast<std::size_t>(q)] = B.Radius(sp, q * dOff);
      }
      RemoveLowHarmonics(av);
      RemoveLowHarmonics(bv);
      for (int k = 0; k < kOffsets; ++k)
      {
        double s = 0.0;
        for (int j = 0; j < nAng; ++j)
        {
          s += av[static_cast<std::size_t>(j)] * bv[static_cast<std::size_t>((j * ratio + k) % kOffsets)];
        }
        c[static_cast<std::size_t>(k)] += s;
      }
      for (int j = 0; j < nAng; ++j)
      {
        const double x = bv[static_cast<std::size_t>(j * ratio)];
        aa += av[static_cast<std::size_t>(j)] * av[static_cast<std::size_t>(j)];
        bb += x * x;
      }
      samples += nAng;
    }
    const double norm = std::sqrt(aa * bb);
    for (double& x : c)
    {
      x = norm > 0.0 ? x / norm : 0.0;
    }
    const double rms = samples > 0 ? std::sqrt(std::min(aa, bb) / samples) : 0.0;
    weight[static_cast<std::size_t>(w)] = std::min(1.0, rms / kVariationScale);
  }

  // Viterbi: maximize sum weight * corr - transition costs, from offset 0.
  auto circ = [](int k) {
    k = ((k % kOffsets) + kOffsets) % kOffsets;
    return std::min(k, kOffsets - k);
  };
  std::vector<double> score(kOffsets), next(kOffsets);
  std::vector<std::vector<int>> back(static_cast<std::size_t>(windows), std::vector<int>(kOffsets, 0));
  for (int k = 0; k < kOffsets; ++k)
  {
    const double d = circ(k);
    score[static_cast<std::size_t>(k)] = weight[0] * corr[0][static_cast<std::size_t>(k)] - kTransitionCost * d * d;
  }
  for (int w = 1; w < windows; ++w)
  {
    for (int k = 0; k < kOffsets; ++k)
    {
      double best = -std::numeric_limits<double>::infinity();
      int arg = k;
      for (int q = 0; q < kOffsets; ++q)
      {
        const double d = circ(k - q);
        const double v = score[static_cast<std::size_t>(q)] - kTransitionCost * d * d;
        if (v > best)
        {
          best = v;
          arg = q;
        }
      }
      next[static_cast<std::size_t>(k)] = best + weight[static_cast<std::size_t>(w)] * corr[static_cast<std::size_t>(w)][static_cast<std::size_t>(k)];
      back[static_cast<std::size_t>(w)][static_cast<std::size_t>(k)] = arg;
    }
    score.swap(next);
  }
  std::vector<int> state(static_cast<std::size_t>(windows));
  state[static_cast<std::size_t>(windows - 1)] = static_cast<int>(
    std::max_element(score.begin(), score.end()) - score.begin());
  for (int w = windows - 1; w > 0; --w)
  {
    state[static_cast<std::size_t>(w - 1)] = back[static_cast<std::size_t>(w)][static_cast<std::size_t>(state[static_cast<std::size_t>(w)])];
  }
  // Refine (parabola), unwrap, smooth with the windows' weights.
  std::vector<double> off(static_cast<std::size_t>(windows));
  double agreement = 0.0, wsum = 0.0;
  for (int w = 0; w < windows; ++w)
  {
    const std::vector<double>& c = corr[static_cast<std::size_t>(w)];
    const int k = state[static_cast<std::size_t>(w)];
    const double cm = c[static_cast<std::size_t>((k + kOffsets - 1) % kOffsets)];
    const double c0 = c[static_cast<std::size_t>(k)];
    const double cp = c[static_cast<std::size_t>((k + 1) % kOffsets)];
    const double den = cm - 2.0 * c0 + cp;
    const double frac = den < 0.0 ? std::min(0.5, std::max(-0.5, 0.5 * (cm - cp) / den)) : 0.0;
    off[static_cast<std::size_t>(w)] = (k + frac) * dOff;
    // Squared weights: the windows with folds dominate, not the many with noise only.
    const double w2 = weight[static_cast<std::size_t>(w)] * weight[static_cast<std::size_t>(w)];
    agreement += w2 * c0;
    wsum += w2;
  }
  this->Q.AngularCorrelation = wsum > 0.0 ? agreement / wsum : 0.0;
  for (int w = 1; w < windows; ++w)
  {
    double d = off[static_cast<std::size_t>(w)] - off[static_cast<std::size_t>(w - 1)];
    d -= 2.0 * Pi * std::round(d / (2.0 * Pi));
    off[static_cast<std::size_t>(w)] = off[static_cast<std::size_t>(w - 1)] + d;
  }
  if (off[0] > Pi)
  {
    for (double& x : off)
    {
      x -= 2.0 * Pi;
    }
  }
  const double sigma = kOffsetSmoothing / kWindowStep;
  const int reach = static_cast<int>(std::ceil(3.0 * sigma));
  this->Offset.resize(static_cast<std::size_t>(windows));
  for (int w = 0; w < windows; ++w)
  {
    double s = 0.0, ws = 0.0;
    for (int q = std::max(0, w - reach); q <= std::min(windows - 1, w + reach); ++q)
    {
      const double g = std::exp(-0.5 * (q - w) * (q - w) / (sigma * sigma)) *
        (weight[static_cast<std::size_t>(q)] + 1e-3);
      s += g * off[static_cast<std::size_t>(q)];
      ws += g;
    }
    this->Offset[static_cast<std::size_t>(w)] = s / ws;
  }
  double travel = 0.0;
  for (int w = 1; w < windows; ++w)
  {
    travel += std::abs(this->Offset[static_cast<std::size_t>(w)] - this->Offset[static_cast<std::size_t>(w - 1)]);
  }
  this->Q.OffsetTravel = travel * 180.0 / Pi;
}

double SupineProneRegistration::ProneArc(double supineArc) const
{
  return Sample(this->ArcMap, supineArc / this->SupineWallProfile.ArcStep());
}

double SupineProneRegistration::AngleOffset(double supineArc) const
{
  return Sample(this->Offset, supineArc / kWindowStep);
}

double SupineProneRegistration::SupineArc(double proneArc) const
{
  // ArcMap is S on the supine bins, piecewise linear and non-decreasing: the supine arcs where
  // it reaches proneArc form an interval [lo, hi] (a point unless S is flat there); its middle.
  const std::vector<double>& S = this->ArcMap;
  const double step = this->SupineWallProfile.ArcStep();
  const double x = std::min(std::max(proneArc, S.front()), S.back());
  auto crossing = [&](std::vector<double>::const_iterator it) {
    // it: the first bin with S > x (upper) or S >= x (lower); interpolate in the segment before.
    const std::size_t k = static_cast<std::size_t>(it - S.begin());
    if (k == 0)
    {
      return 0.0;
    }
    if (k >= S.size())
    {
      return static_cast<double>(S.size() - 1) * step;
    }
    const double span = S[k] - S[k - 1];
    const double f = span > 0.0 ? (x - S[k - 1]) / span : 1.0;
    return (static_cast<double>(k - 1) + std::min(std::max(f, 0.0), 1.0)) * step;
  };
  const double lo = crossing(std::lower_bound(S.begin(), S.end(), x));
  const double hi = crossing(std::upper_bound(S.begin(), S.end(), x));
  return std::min(0.5 * (lo + hi), this->SupineAxis.Length());
}

Vec3 SupineProneRegistration::Predict(const Vec3& supinePoint) const
{
  return this->Carry(supinePoint, true);
}

Vec3 SupineProneRegistration::PredictSupine(const Vec3& pronePoint) const
{
  return this->Carry(pronePoint, false);
}

Vec3 SupineProneRegistration::Carry(const Vec3& point, bool toProne) const
{
  const TubeCoordinates& fromAxis = toProne ? this->SupineAxis : this->ProneAxis;
  const TubeCoordinates& toAxis = toProne ? this->ProneAxis : this->SupineAxis;
  const WallProfile& fromWall = toProne ? this->SupineWallProfile : this->ProneWallProfile;
  const WallProfile& toWall = toProne ? this->ProneWallProfile : this->SupineWallProfile;
  // delta is a function of the supine arc, added supine -> prone, subtracted back.
  const double sign = toProne ? 1.0 : -1.0;
  const TubePoint t = fromAxis.Project(point);
  if (t.Beyond > 0.0)
  {
    // Past an end (a cap): the same place in the end's frame, scaled by the end rings' radii.
    const bool first = t.Arc < 0.5 * fromAxis.Length();
    const double sp = first ? 0.0 : toAxis.Length();
    const double ap = t.Angle + sign * this->AngleOffset(first ? 0.0 : this->SupineAxis.Length());
    const double k = toWall.RingMean()[first ? 0 : toWall.RingMean().size() - 1] /
      fromWall.RingMean()[first ? 0 : fromWall.RingMean().size() - 1];
    Vec3 o, tt, n, b;
    toAxis.Frame(sp, o, tt, n, b);
    return o + k * ((first ? -t.Beyond : t.Beyond) * tt +
      t.Distance * (std::cos(ap) * n + std::sin(ap) * b));
  }
  const double depth = t.Distance - fromWall.Radius(t.Arc, t.Angle);
  const double sp = toProne ? this->ProneArc(t.Arc) : this->SupineArc(t.Arc);
  const double ap = t.Angle + sign * this->AngleOffset(toProne ? t.Arc : sp);
  const double r = toWall.Radius(sp, ap);
  return toAxis.Point(sp, ap, std::max(0.0, r + depth));
}
}
