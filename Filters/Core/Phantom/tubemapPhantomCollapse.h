// SPDX-License-Identifier: BSD-3-Clause
// Collapsed segments of the phantom (issue 24): stretches of the colon where the lumen is closed,
// so that the CT's air splits into PhantomParameters::CollapsedSegments + 1 pieces.
//
// Placement (seeded, stream 6): the part of the centerline at least CollapseEndClearance mm from
// either end is cut into N equal slots; slot k holds collapse k, CollapseGap / 2 mm away from the
// slot's ends (so consecutive collapses have at least CollapseGap mm of air between them, taper
// included) and its taper CollapsePolypClearance mm beyond every polyp's footprint (|s - s_p| >
// D_p). Its length is drawn in [MinimumCollapseLength, MaximumCollapseLength] (the minimum when
// the drawn one does not fit beside a polyp), its start uniformly among the positions that fit.
//
// Shape: in [StartArc, EndArc] the lumen is fully closed; over CollapseTaper mm before and after
// it narrows with a raised-cosine weight w(s) (1 inside, 0 beyond the taper). The CT model adds
// w(s) (r(s, theta) + CollapseClosure) to the distance F to the lumen surface, so where w = 1 the
// whole lumen is at least CollapseClosure mm inside soft tissue (the wall HU); the wall's outer
// side (fat beyond it) is unchanged. The surface mesh is not changed: it stays the uncollapsed
// lumen, the ground truth of the whole colon.
#ifndef tubemapPhantomCollapse_h
#define tubemapPhantomCollapse_h

#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomParameters.h"
#include "tubemapPhantomWall.h"

#include <vector>

namespace tubemap
{
struct PhantomCollapse
{
  int Id = 0;            // 0, 1, ... from the anus
  double StartArc = 0.0; // mm along the centerline: the lumen is closed in [StartArc, EndArc]
  double EndArc = 0.0;
};

// The parameters' CollapsedSegments sites, in arc order (empty for 0). Throws tubemap::Error for
// invalid parameters and when a site cannot be placed (polyps in the way).
std::vector<PhantomCollapse> PlacePhantomCollapses(const PhantomCenterline& centerline,
  const std::vector<Polyp>& polyps, const PhantomParameters& parameters);

// w(s) of the shape above: 1 in a collapse, falling to 0 over CollapseTaper mm outside it.
double PhantomCollapseWeight(const std::vector<PhantomCollapse>& collapses, double arc);
}

#endif
