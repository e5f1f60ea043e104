// SPDX-License-Identifier: BSD-3-Clause
// The colon's air segments in colon order from the CT alone, without a label (issue 24, item 1;
// VTK-free, ITK-free). The same result as tubemapColonSegments.h, so that what is built on a
// labelled colon works on an unlabelled CT too.
//
// A collapsed or fluid-filled stretch splits the lumen into several air components. Without a
// label nothing says which components are colon and in which order, so the colon's course is
// followed from component to component through the tissue between them:
//   1. Candidates: the air components inside the body (FindBodyAir, tubemapLumenMask.h: below
//      AirThreshold, not outside air, not lungs) of at least MinSegmentVolume; smaller ones are
//      counted (SmallComponents) and cost as air when a crossing passes them (residual gas in a
//      collapsed stretch marks its course). Each candidate gets its centerline
//      (tubemapLumenCenterline: tip to tip, the lower tip first); one without (too small for a
//      path) cannot be chained.
//   2. The chain starts at the candidate with the lowest tip (world z: the feet; the rectum), from
//      that tip. Where a crossing joins a candidate, its centerline's hook from the tip on the
//      wall to the axis is cut (1.5 median radii of arc); the crossing starts at the chain's cut
//      end E and leaves through the candidate's end face: its voxels within 2.5 radii +
//      TipReach of E and within 45 degrees of the chain's direction at E (over its last 10 mm),
//      not the lumen's side (a neighbouring loop beside the tip is not the colon's course).
//      From there a minimal-cost path (Dijkstra over the 26-connected voxels within
//      MaxBridgeLength mm of E along each axis, the start at AirCost x its distance from E)
//      runs through the tissue: a step costs its length times the mean of its two voxels'
//      costs per mm,
//        AirCost below AirThreshold, rising linearly to 1 at SoftTissueHU (fat about 0.9, so the
//        fat around the colon is no detour), then linearly to 3 at BoneThreshold;
//        impassable: BoneThreshold and above, the air outside the body and in the lungs, and the
//        candidates' air (a crossing reaches a candidate through an end face, not its side).
//      It ends on an unused candidate's end face (the same cone about either cut tip Q), the
//      cost completed by AirCost x the distance to Q. Of these hits the best has the least
//      cost x (1 + DirectionWeight ((1 - cos a) + (1 - cos b)) / 4), a the angle between the
//      chain's direction at E and E -> Q, b between E -> Q and the candidate's direction into
//      itself from Q: the colon goes on where it was heading. The search stops at a cost of
//      MaxBridgeLength (mm of soft tissue), or when no hit can beat the best one. The best
//      hit's candidate is chained from Q, joined by the path E, the voxels, Q (smoothed as a
//      centerline, sigma 2 mm, 1 mm points; its radius interpolated between E's and Q's); the
//      chain goes on from the candidate's other tip. No hit: the chain ends there, and is then
//      extended the same way from the first candidate's other tip (the lowest tip need not be
//      an end of the colon's air: a CT slab cuts the colon), that part prepended. Unreached
//      candidates (lungs' remnants, stomach, small bowel pockets) are left out and counted
//      (LeftOutComponents, LeftOutVolume).
//   3. The chain's centerline is ColonSegments::Centerline; the Bridges are the crossings' tissue
//      parts (between the two faces' voxels). A segment's interval is its part of the chain:
//      from the previous bridge's end (0 for the first) to the next bridge's start (the colon
//      length for the last), not the arcs its voxels are nearest to as with a label: a crossing
//      may run beside its segments' air (a tapered end, the fat beside a face), whose voxels
//      would stretch the interval over it. The seed points are chosen as FindColonSegments
//      chooses them (ProjectColonSegments), the gaps are the bridges of at least MinGap mm
//      (OrderColonSegments).
// The chain is greedy: a wrong turn (a stomach or a small bowel loop nearer, in cost and
// direction, than the colon's next segment) is not undone, and the colon's course is not
// checked against anatomy beyond "rectum lowest".
//
// Failure modes (tubemap::Error, "colon course: ..."): an invalid grid, a null CT, non-finite
// voxels, no voxel below AirThreshold, no air inside the body, no candidate ("no air component
// of at least 5 mL inside the body"), no candidate with a centerline, invalid options. One
// candidate is not an error: a colon without a collapse is one segment and no gap. tubemap::Aborted from the callback.
// Cost: the body air (a few streaming passes), one centerline per candidate (its box), one
// Dijkstra per chain step over at most the box (2 (MaxBridgeLength + 2.5 radii + TipReach) /
// spacing)^3, usually the few centimetres to the next face (TotalSegmentator example_ct, 3 mm:
// 0.4 s; the 1.6 mm phantom: 2.1 s, at a load of 7 on 2 cores). Memory: two bytes per CT voxel
// (the voxel classes, a dilation) and five per box voxel (at 0.8 mm about 170 MB).
#ifndef tubemapColonCourse_h
#define tubemapColonCourse_h

#include "tubemapColonSegments.h"

namespace tubemap
{
struct ColonCourseOptions
{
  double AirThreshold = -800.0;      // HU, as the lumen segmentation's default
  int Connectivity = 26;             // 6, 18 or 26
  // mm^3 (5 mL, about 3 cm of a 15 mm-radius colon): smaller pockets are not candidates.
  // Without a label they are the usual distractors (stomach, duodenum, small bowel gas), and
  // they need not be candidates to help: a crossing passes them at AirCost. On the
  // TotalSegmentator example_ct_sm, 1 mL chains a 3.1 mL stomach and a 1.7 mL duodenum pocket
  // between the two colon segments, 5 mL the two colon segments alone (one CT: not validated).
  double MinSegmentVolume = 5000.0;
  double MaxBridgeLength = 100.0;    // mm (of soft tissue): the longest crossing
  double AirCost = 0.1;              // cost per mm in air (soft tissue: 1)
  double SoftTissueHU = 0.0;         // HU, see step 2
  double BoneThreshold = 300.0;      // HU: impassable at and above
  double DirectionWeight = 1.0;      // see step 2
  double TipReach = 5.0;             // mm
  double MaxArcJump = 10.0;          // mm, as ColonSegmentsOptions
  double MinGap = 5.0;               // mm
  int Threads = 0;                   // 0: ImagingThreadCount()
};

// hu has grid.VoxelCount() values (i fastest). LabelVoxels and LabelPieces of the result are 0.
ColonSegments FindColonCourse(const float* hu, const ImagingGrid& grid,
  const ColonCourseOptions& options = {}, const ProgressCallback& progress = {});
ColonSegments FindColonCourse(const std::int16_t* hu, const ImagingGrid& grid,
  const ColonCourseOptions& options = {}, const ProgressCallback& progress = {});
ColonSegments FindColonCourse(const double* hu, const ImagingGrid& grid,
  const ColonCourseOptions& options = {}, const ProgressCallback& progress = {});
}

#endif
