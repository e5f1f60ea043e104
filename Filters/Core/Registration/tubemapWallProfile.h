// SPDX-License-Identifier: BSD-3-Clause
// The lumen wall of one scan as a function of tube coordinates: the mean distance r(s, theta)
// of the wall's vertices from the centerline on a grid of arc bins (ArcStep mm) and angle bins,
// and the profiles along the centerline the registration matches (tubemapSupineProneRegistration.h).
//
// Each wall vertex (its projection on the centerline, TubeCoordinates::Project) adds its
// distance to the arc bins within 3 sigma (Gaussian weights, sigma = 1.5 ArcStep: a mesh's rings
// may be sparser than the bins) and to the two nearest angle bins (linear weights). Vertices
// beyond an end (the caps) are left out. Empty bins take the nearest filled bin along the arc at
// the same angle, then the ring's mean.
#ifndef tubemapWallProfile_h
#define tubemapWallProfile_h

#include "tubemapTubeCoordinates.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
class WallProfile
{
public:
  // Throws tubemap::Error when no vertex projects inside the centerline's ends, or when fewer
  // than half the arc bins receive a vertex (the wall does not follow this centerline).
  WallProfile(const TubeCoordinates& tube, const Polyline3& wall, double arcStep = 1.0,
    int angleBins = 36);

  int ArcBins() const { return this->NArc; }
  int AngleBins() const { return this->NAngle; }
  double ArcStep() const { return this->Step; }
  // r(s, theta), bilinear in the bins, periodic in theta.
  double Radius(double arc, double angle) const;
  // Mean over the angle of bin i (its ring's mean radius).
  const std::vector<double>& RingMean() const { return this->Mean; }
  // The bins' values, arc bin major.
  double Bin(int arcBin, int angleBin) const
  {
    return this->R[static_cast<std::size_t>(arcBin) * this->NAngle + angleBin];
  }
  // Fraction of arc bins that received a vertex before filling.
  double Coverage() const { return this->Covered; }

private:
  int NArc = 0;
  int NAngle = 0;
  double Step = 1.0;
  double Covered = 0.0;
  std::vector<double> R;
  std::vector<double> Mean;
};
}

#endif
