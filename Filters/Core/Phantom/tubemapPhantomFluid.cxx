// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomFluid.h"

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
constexpr int kTries = 4000; // rejection-sampling draws per pool

bool Apart(double a0, double a1, double b0, double b1, double gap)
{
  return a1 + gap <= b0 || b1 + gap <= a0;
}
}

Vec3 PhantomGravity()
{
  return Vec3(0.0, 1.0, 0.0);
}

std::vector<PhantomFluidPool> PlacePhantomFluidPools(const PhantomCenterline& centerline,
  const std::vector<Polyp>& polyps, const std::vector<PhantomCollapse>& collapses,
  const PhantomParameters& parameters)
{
  ValidatePhantomParameters(parameters);
  using P = PhantomParameters;
  std::vector<PhantomFluidPool> out;
  const int n = parameters.FluidPools;
  if (n == 0)
  {
    return out;
  }
  PhantomRandom rng(PhantomSubSeed(parameters.Seed, 7));
  const double lo = P::CollapseEndClearance;
  for (int k = 0; k < n; ++k)
  {
    const double length = rng.Uniform(P::MinimumPoolLength, P::MaximumPoolLength);
    const double fill = k == 0 ? 1.0 : rng.Uniform(0.3, 0.6);
    const double hi = centerline.Length() - P::CollapseEndClearance - length;
    bool placed = false;
    for (int t = 0; t < kTries && !placed && hi > lo; ++t)
    {
      const double a = rng.Uniform(lo, hi);
      const double b = a + length;
      bool ok = true;
      for (const PhantomCollapse& c : collapses)
      {
        ok = ok && Apart(a, b, c.StartArc - P::CollapseTaper, c.EndArc + P::CollapseTaper,
                     P::PoolClearance);
      }
      for (const Polyp& p : polyps)
      {
        ok = ok && Apart(a, b, p.ArcLength - p.Diameter, p.ArcLength + p.Diameter,
                     P::PoolClearance);
      }
      for (const PhantomFluidPool& q : out)
      {
        ok = ok && Apart(a, b, q.StartArc, q.EndArc, P::PoolClearance);
      }
      if (ok)
      {
        out.push_back({ k, a, b, fill });
        placed = true;
      }
    }
    if (!placed)
    {
      std::ostringstream msg;
      msg << "fluid pool " << k + 1 << " of " << n << " cannot be placed: collapsed segments, "
          << "polyps and other pools leave no room (use fewer)";
      throw Error(msg.str());
    }
  }
  std::sort(out.begin(), out.end(),
    [](const PhantomFluidPool& a, const PhantomFluidPool& b) { return a.StartArc < b.StartArc; });
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    out[k].Id = static_cast<int>(k);
  }
  return out;
}

double PhantomFluidFill(const std::vector<PhantomFluidPool>& pools, double arc)
{
  const double taper = PhantomParameters::PoolTaper;
  for (const PhantomFluidPool& p : pools)
  {
    if (arc >= p.StartArc && arc <= p.EndArc)
    {
      const double inside = std::min(arc - p.StartArc, p.EndArc - arc);
      const double v = inside >= taper ? 1.0 : 0.5 * (1.0 - std::cos(Pi * inside / taper));
      return p.Fill * v;
    }
  }
  return 0.0;
}
}
