// SPDX-License-Identifier: BSD-3-Clause
// Automatic choice of the projection plane when no canonical view is known (paper 3.1: "a
// plane which minimizes structural overlap and skeletal intersections can be used").
//
// Score of a view (lexicographic, lower is better):
//   1. Intersections: CountSelfIntersections of the projected (not lengthened) skeleton;
//   2. Overlap (mm): sum over pairs of skeleton points i < j that are not neighbours along the
//      skeleton (3D arc length apart by more than NeighbourArcFactor * (r_i + r_j)) and whose
//      projections are closer than r_i + r_j, of (r_i + r_j - distance). It measures how much
//      the tube of radius r around the projected skeleton covers itself.
//   3. ProjectedLength (mm, higher is better): the 2D length of the projection. It only
//      decides between views that tie on 1 and 2 (typically all with zero overlap) and picks
//      the least foreshortened one, which lengthening then changes least (for a planar curve:
//      the view along its normal).
// The radius is the skeleton's, or DefaultRadius for a skeleton without radii.
//
// Search: a Fibonacci lattice of `Directions` view directions on the half sphere (d and -d
// give mirror images with equal scores), then pattern-search refinement of the best
// `Candidates` ones: try 8 directions at angle `step` around the current one, move when the
// score improves, halve the step otherwise, stop below MinStepDegrees. The chosen direction
// is flipped, if needed, to have a non-negative dot product with PreferredViewDirection, and
// the plane's up vector is the projection of UpHint (ViewPlaneFromDirection).
#ifndef tubemapAutoView_h
#define tubemapAutoView_h

#include "tubemapError.h"
#include "tubemapProjection.h"

namespace tubemap
{
struct ViewScore
{
  Index Intersections = 0;
  double Overlap = 0.0;         // mm
  double ProjectedLength = 0.0; // mm
  bool operator<(const ViewScore& o) const
  {
    if (this->Intersections != o.Intersections)
    {
      return this->Intersections < o.Intersections;
    }
    if (this->Overlap != o.Overlap)
    {
      return this->Overlap < o.Overlap;
    }
    return this->ProjectedLength > o.ProjectedLength;
  }
};

struct AutoViewOptions
{
  int Directions = 300;              // initial lattice on the half sphere
  int Candidates = 4;                // best lattice directions refined
  double MinStepDegrees = 0.25;      // refinement stops below this step
  int MaxEvaluations = 3000;         // hard cap on scored views
  double DefaultRadius = 10.0;       // mm, used when the skeleton has no radii
  double NeighbourArcFactor = 1.5707963267948966; // pi/2, see ScoreView
  Vec3 UpHint = Vec3(0, 0, 1);
  Vec3 PreferredViewDirection = Vec3(0, 1, 0); // the supine view looks along +y
};

struct AutoViewResult
{
  ViewPlane Plane;
  Vec3 ViewDirection = Vec3(0, 1, 0); // unit, from the viewer into the scene (= -Normal)
  ViewScore Score;
  Index Evaluations = 0;
};

// The score of one view plane. Throws tubemap::Error for an invalid skeleton or plane, or a
// negative/non-finite default radius or factor.
ViewScore ScoreView(const Skeleton3& skeleton, const ViewPlane& plane, double defaultRadius = 10.0,
  double neighbourArcFactor = 1.5707963267948966);

// Searches the view plane with the lowest score. The skeleton should be resampled (the score
// counts points). Throws tubemap::Error for invalid input or options (Directions < 1,
// Candidates < 1, non-finite or zero vectors); tubemap::Aborted when `progress` says stop.
AutoViewResult FindBestViewPlane(const Skeleton3& skeleton, const AutoViewOptions& options = {},
  const ProgressCallback& progress = {});
}

#endif
