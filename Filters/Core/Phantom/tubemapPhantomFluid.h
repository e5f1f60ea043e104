// SPDX-License-Identifier: BSD-3-Clause
// Tagged-fluid pools of the phantom (issue 24): contrast-tagged fluid (FluidHU, a few hundred HU)
// lying in the gravity-dependent part of the lumen over a few centimetres. The phantom is a
// supine scan, so gravity points posterior (+y in patient LPS).
//
// Placement (seeded, stream 7): PhantomParameters::FluidPools pools of length in
// [MinimumPoolLength, MaximumPoolLength], at least CollapseEndClearance mm from either end,
// PoolClearance mm from every collapse (taper included), polyp footprint and other pool, by
// rejection sampling, then numbered in arc order. The first pool drawn fills the lumen
// completely (Fill 1: it splits the air like a collapse); the others fill a fraction in
// [0.3, 0.6] of the lumen's diameter.
//
// Shape: at arc length s in a pool the fluid fills the lumen where the height below the axis,
// h = (x - c(s)) . g, exceeds (R(s) + PoolClosure) (1 - 2 f(s)), f(s) = Fill v(s), v a
// raised-cosine taper over PoolTaper mm inside each end (1 in between). The level is flat
// across the lumen (normal to gravity); with Fill 1 the whole cross-section is fluid.
#ifndef tubemapPhantomFluid_h
#define tubemapPhantomFluid_h

#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomCollapse.h"
#include "tubemapPhantomParameters.h"
#include "tubemapPhantomWall.h"

#include <vector>

namespace tubemap
{
struct PhantomFluidPool
{
  int Id = 0;            // 0, 1, ... from the anus
  double StartArc = 0.0; // mm along the centerline
  double EndArc = 0.0;
  double Fill = 0.0;     // fraction of the lumen's diameter filled in the pool's middle, (0, 1]
};

// Unit vector of gravity in patient LPS for the phantom's supine scan (posterior).
Vec3 PhantomGravity();

// The parameters' FluidPools pools, in arc order (empty for 0). Throws tubemap::Error for
// invalid parameters and when the pools cannot be placed.
std::vector<PhantomFluidPool> PlacePhantomFluidPools(const PhantomCenterline& centerline,
  const std::vector<Polyp>& polyps, const std::vector<PhantomCollapse>& collapses,
  const PhantomParameters& parameters);

// f(s) of the shape above: the filled fraction of the diameter at arc length s (0 outside).
double PhantomFluidFill(const std::vector<PhantomFluidPool>& pools, double arc);
}

#endif
