// SPDX-License-Identifier: BSD-3-Clause
// Defects of a finished map, found after the fact so that none is ever reported as plain success
// (issue 15): a folded map shows some of the wall twice and hides some of it, and a reader can
// miss a polyp there.
//
// Kinds (MapDefect::Kind, also the CLI's report.json "defects" kinds):
//   "flipped_triangles"   map triangles whose orientation is opposite to the map's overall one;
//   "zero_area_triangles" map triangles crushed to nothing: area ratio (map area / 3D area) at
//                         most ZeroAreaRelative x the map's overall ratio (total map area / total
//                         3D area); a triangle that is already a sliver in 3D (flying edges
//                         leaves some of 1e-9 mm^2) has a normal ratio and is no defect, while
//                         one collapsed onto a point or a line in the map always counts;
//   "unmapped_vertices"   vertices without a finite map position (the surface only partly mapped);
//   "skeleton_self_intersections", "boundary_self_intersections": of the 2D skeleton and of the
//                         2D boundary polygon (section 3 and 4 promise none);
//   "rectangle_folds", "target_folds": folds left in the Ricci-flow rectangle D1 or in the
//                         deformed target D2' (section 5; each makes the composition unreliable).
// Each defect carries the skeleton arc-length range (mm along the 3D centerline, -1 when not
// local) of the triangles or vertices concerned, and a one-line message naming both.
#ifndef tubemapMapDefects_h
#define tubemapMapDefects_h

#include "tubemapTypes.h"

#include <string>
#include <vector>

namespace tubemap
{
struct MapDefect
{
  std::string Kind;
  Index Count = 0;
  double ArcFrom = -1, ArcTo = -1; // mm along the 3D centerline; -1: not local
  std::string Message;
};

struct MapDefectInput
{
  const TriMesh* Surface = nullptr;                    // the sliced surface S1
  const Polyline2* Map = nullptr;                      // per vertex of S1
  const std::vector<double>* SkeletonParameter = nullptr; // per vertex of S1, mm; may be null
  Index SkeletonSelfIntersections = 0;
  Index BoundarySelfIntersections = 0;
  Index RectangleFolds = 0;
  Index TargetFolds = 0;
  double ZeroAreaRelative = 1e-8;
};

// The defects of a map, empty when it is valid. Independent of how the map was made: only the
// final positions and the counts the stages verified are read.
std::vector<MapDefect> FindMapDefects(const MapDefectInput& input);

// "30 flipped map triangles between skeleton arc length 812.0 and 845.5 mm; ..." (all defects).
std::string DescribeMapDefects(const std::vector<MapDefect>& defects);
}

#endif
