// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomCollapse.h"

#include "tubemapConstants.h"
#include "tubemapError.h"
#include "tubemapPhantomRandom.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tubemap
{
namespace
{
constexpr double kStartStep = 0.5; // mm, grid of candidate start positions

// Whether [a, b] keeps CollapsePolypClearance mm beyond every polyp's footprint.
bool ClearOfPolyps(double a, double b, const std::vector<Polyp>& polyps)
{
  for (const Polyp& p : polyps)
  {
    const double reach = p.Diameter + PhantomParameters::CollapsePolypClearance;
    if (b > p.ArcLength - reach && a < p.ArcLength + reach)
    {
      return false;
    }
  }
  return true;
}
}

std::vector<PhantomCollapse> PlacePhantomCollapses(const PhantomCenterline& centerline,
  const std::vector<Polyp>& polyps, const PhantomParameters& parameters)
{
  ValidatePhantomParameters(parameters);
  std::vector<PhantomCollapse> out;
  const int n = parameters.CollapsedSegments;
  if (n == 0)
  {
    return out;
  }
  using P = PhantomParameters;
  PhantomRandom rng(PhantomSubSeed(parameters.Seed, 6));
  const double first = P::CollapseEndClearance;
  const double slot = (centerline.Length() - 2.0 * P::CollapseEndClearance) / n;
  const double taper = P::CollapseTaper;
  for (int k = 0; k < n; ++k)
  {
    // The closed part plus its tapers must lie in [lo, hi].
    const double lo = first + k * slot + 0.5 * P::CollapseGap;
    const double hi = first + (k + 1) * slot - 0.5 * P::CollapseGap;
    const double drawn = rng.Uniform(P::MinimumCollapseLength, P::MaximumCollapseLength);
    const double pick = rng.Uniform();
    bool placed = false;
    for (const double length : { drawn, P::MinimumCollapseLength })
    {
      std::vector<double> starts;
      for (double s = lo + taper; s + length + taper <= hi; s += kStartStep)
      {
        if (ClearOfPolyps(s - taper, s + length + taper, polyps))
        {
          starts.push_back(s);
        }
      }
      if (starts.empty())
      {
        continue;
      }
      const std::size_t i = std::min(starts.size() - 1,
        static_cast<std::size_t>(pick * static_cast<double>(starts.size())));
      out.push_back({ k, starts[i], starts[i] + length });
      placed = true;
      break;
    }
    if (!placed)
    {
      std::ostringstream msg;
      msg << "collapsed segment " << k + 1 << " of " << n << " cannot be placed between arc "
          << lo << " and " << hi << " mm: polyps are in the way (use fewer collapsed segments or "
          << "polyps)";
      throw Error(msg.str());
    }
  }
  return out;
}

double PhantomCollapseWeight(const std::vector<PhantomCollapse>& collapses, double arc)
{
  const double taper = PhantomParameters::CollapseTaper;
  double w = 0.0;
  for (const PhantomCollapse& c : collapses)
  {
    double outside = 0.0; // distance outside [StartArc, EndArc]
    if (arc < c.StartArc)
    {
      outside = c.StartArc - arc;
    }
    else if (arc > c.EndArc)
    {
      outside = arc - c.EndArc;
    }
    if (outside < taper)
    {
      w = std::max(w, 0.5 * (1.0 + std::cos(Pi * outside / taper)));
    }
  }
  return w;
}
}
