// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomParameters.h"

#include "tubemapError.h"

#include <cmath>
#include <sstream>
#include <string>

namespace tubemap
{
namespace
{
void RequireRange(const char* name, double value, double lo, double hi)
{
  if (!std::isfinite(value))
  {
    throw Error(std::string("phantom parameter ") + name + " is not a finite number");
  }
  if (value < lo || value > hi)
  {
    std::ostringstream msg;
    msg << "phantom parameter " << name << " = " << value << " is outside [" << lo << ", " << hi
        << "]";
    throw Error(msg.str());
  }
}

void RequireFinite(const char* name, double value)
{
  if (!std::isfinite(value))
  {
    throw Error(std::string("phantom parameter ") + name + " is not a finite number");
  }
}
}

void ValidatePhantomParameters(const PhantomParameters& p)
{
  RequireFinite("Length", p.Length);
  if (p.Length != 0.0)
  {
    RequireRange("Length", p.Length, PhantomParameters::MinimumLength,
      PhantomParameters::MaximumLength);
  }
  RequireRange("ControlPointJitter", p.ControlPointJitter, 0.0, 15.0);
  RequireRange("RadiusJitter", p.RadiusJitter, 0.0, 5.0);
  RequireRange("WallThickness", p.WallThickness, 0.5, 5.0);
  RequireRange("FoldSpacingMin", p.FoldSpacingMin, 10.0, 200.0);
  RequireRange("FoldSpacingMax", p.FoldSpacingMax, p.FoldSpacingMin, 200.0);
  RequireRange("FoldDepth", p.FoldDepth, 0.0, 0.3);
  RequireRange("FoldHalfWidth", p.FoldHalfWidth, 2.0, 15.0);
  if (p.FoldSpacingMin < 2.0 * p.FoldHalfWidth + 1.0)
  {
    std::ostringstream msg;
    msg << "phantom parameter FoldSpacingMin = " << p.FoldSpacingMin
        << " mm is less than 2 FoldHalfWidth + 1 mm = " << 2.0 * p.FoldHalfWidth + 1.0
        << " mm (neighbouring folds would overlap)";
    throw Error(msg.str());
  }
  for (std::size_t i = 0; i < p.PolypDiameters.size(); ++i)
  {
    const double d = p.PolypDiameters[i];
    if (!std::isfinite(d))
    {
      throw Error("polyp " + std::to_string(i) + " diameter is not a finite number");
    }
    if (d <= 0.0)
    {
      std::ostringstream msg;
      msg << "polyp " << i << " diameter " << d << " mm is not positive";
      throw Error(msg.str());
    }
    if (d > 12.0)
    {
      std::ostringstream msg;
      msg << "polyp " << i << " diameter " << d
          << " mm is larger than the smallest lumen radius of the phantom (12 mm)";
      throw Error(msg.str());
    }
  }
  if (p.PolypDiameters.size() > 32)
  {
    throw Error("phantom has " + std::to_string(p.PolypDiameters.size()) +
      " polyps; at most 32 are supported");
  }
  if (p.CollapsedSegments < 0 || p.CollapsedSegments > PhantomParameters::MaximumCollapsedSegments)
  {
    std::ostringstream msg;
    msg << "phantom parameter CollapsedSegments = " << p.CollapsedSegments << " is outside [0, "
        << PhantomParameters::MaximumCollapsedSegments << "] (one collapse per "
        << PhantomParameters::CollapseSlot << " mm of the shortest colon, "
        << PhantomParameters::MinimumLength << " mm, less "
        << PhantomParameters::CollapseEndClearance << " mm at either end)";
    throw Error(msg.str());
  }
  if (p.FluidPools < 0 || p.FluidPools > PhantomParameters::MaximumFluidPools)
  {
    throw Error("phantom parameter FluidPools = " + std::to_string(p.FluidPools) +
      " is outside [0, " + std::to_string(PhantomParameters::MaximumFluidPools) + "]");
  }
  RequireRange("FluidHU", p.FluidHU, 200.0, 1500.0);
  RequireRange("RingSpacing", p.RingSpacing, 0.1, 20.0);
  if (p.VerticesPerRing < 8 || p.VerticesPerRing > 4096)
  {
    throw Error("phantom parameter VerticesPerRing = " + std::to_string(p.VerticesPerRing) +
      " is outside [8, 4096]");
  }
  RequireRange("AirHU", p.AirHU, -3000.0, 3000.0);
  RequireRange("WallHU", p.WallHU, -3000.0, 3000.0);
  RequireRange("FatHU", p.FatHU, -3000.0, 3000.0);
  RequireRange("PartialVolumeSigma", p.PartialVolumeSigma, 0.1, 3.0);
  RequireFinite("SurfaceHU", p.SurfaceHU);
  if (!(p.AirHU < p.SurfaceHU && p.SurfaceHU < p.WallHU))
  {
    std::ostringstream msg;
    msg << "phantom parameter SurfaceHU = " << p.SurfaceHU << " must lie strictly between AirHU ("
        << p.AirHU << ") and WallHU (" << p.WallHU << ")";
    throw Error(msg.str());
  }
  if (p.Threads < 0 || p.Threads > 256)
  {
    throw Error("phantom parameter Threads = " + std::to_string(p.Threads) +
      " is outside [0, 256]");
  }
}
}
