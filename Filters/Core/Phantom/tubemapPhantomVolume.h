// SPDX-License-Identifier: BSD-3-Clause
// The phantom as a CT-like volume: lumen air, a soft-tissue wall and polyps, surrounding fat,
// sampled on any oriented grid.
//
// The model is an implicit function F(x), an approximate signed distance in mm to the lumen
// surface (negative in the lumen):
//   - find the centerline "slab" that contains x: the sweep interval i and fraction t in [0, 1]
//     such that x lies in the plane through c(t) normal to T(t), with c(t) and T(t) interpolated
//     exactly as PhantomCenterline::FrameAt(i, t) interpolates them (a quadratic in t, solved
//     exactly); from that frame read the arc length s = (i + t) h, the angle theta and the
//     distance d from the axis;
//   - F = (d - r(s, theta)) / sqrt(1 + (dr/ds)^2 + (dr/dtheta / d)^2)  (first-order distance to
//     the level set, so the wall keeps its thickness across folds and polyps);
//   - behind the anus and beyond the cecum: F = |x - end point| - R(end) (the hemispherical caps);
//   - several parts of the colon near x: the smallest F (their walls never touch, see
//     PhantomCenterline's separation guarantee).
// Because the mesh's body vertices are built from the same frame interpolation and r(s, theta),
// F is zero at every body vertex up to rounding.
//
// HU = AirHU + (WallHU - AirHU) Phi((F - delta) / sigma) + (FatHU - WallHU) Phi((Fb - T) / sigma)
// with Phi the standard normal CDF (a Gaussian-blurred step: partial volume plus scanner blur),
// sigma = PartialVolumeSigma x the grid's largest spacing, T = WallThickness, Fb the same
// distance to the wall without the polyps (so a polyp is a solid soft-tissue dome on a wall of
// thickness T, never fat inside), and delta solved so that HU = SurfaceHU exactly where F = 0
// (away from polyps): the SurfaceHU (-500) isosurface of the continuous volume is the mesh.
// Values are exactly FatHU where Fb > T + 6 sigma and exactly AirHU where F < delta - 6 sigma.
// Collapsed segments (PhantomParameters::CollapsedSegments, tubemapPhantomCollapse.h) raise F
// of the chosen part by w(s) (r + CollapseClosure), closing the lumen; Fb is unchanged.
// Tagged-fluid pools (tubemapPhantomFluid.h) replace AirHU in the formula by the lumen content
// AirHU + (FluidHU - AirHU) Phi(depth below the fluid level / sigma).
// Optional noise: independent Gaussian noise of standard deviation noiseSigma HU per voxel,
// seeded by (PhantomParameters::Seed, voxel index), hence identical for any thread count.
//
// Speed: a uniform grid (4 mm cells) stores, per cell, one starting sweep sample for each nearby
// part of the colon; a voxel walks from there to its slab (a few dot products). Slices are
// shared among PhantomParameters::Threads std::threads.
#ifndef tubemapPhantomVolume_h
#define tubemapPhantomVolume_h

#include "tubemapError.h"
#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomCollapse.h"
#include "tubemapPhantomFluid.h"
#include "tubemapPhantomParameters.h"
#include "tubemapPhantomWall.h"
#include "tubemapTypes.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>

namespace tubemap
{
// A regular grid in patient coordinates. Voxel (i, j, k) has its centre at
//   Origin + Direction * (Spacing.cwiseProduct((i, j, k))),
// i.e. Direction's columns are the unit directions of the i, j and k axes in patient LPS (they
// need not be orthogonal: a gantry-tilted CT is sheared). Buffers are ordered with i fastest:
// index = i + Dimensions[0] * (j + Dimensions[1] * k).
struct VolumeGrid
{
  std::array<Index, 3> Dimensions{ { 1, 1, 1 } };
  Vec3 Origin = Vec3::Zero();
  Vec3 Spacing = Vec3::Ones();                         // mm, > 0
  Eigen::Matrix3d Direction = Eigen::Matrix3d::Identity(); // unit columns, non-degenerate

  Index VoxelCount() const { return Dimensions[0] * Dimensions[1] * Dimensions[2]; }
  Vec3 Point(Index i, Index j, Index k) const
  {
    return Origin +
      Direction * Vec3(Spacing[0] * static_cast<double>(i), Spacing[1] * static_cast<double>(j),
                    Spacing[2] * static_cast<double>(k));
  }
  // Throws tubemap::Error for a non-positive dimension, more than 2^34 voxels, a non-positive or
  // non-finite spacing, a non-finite origin, a direction column whose length is not 1 (within
  // 1e-3) or a nearly singular direction matrix (|det| < 1e-3).
  void Validate() const;
};

// An axis-aligned grid covering the box [lo, hi] enlarged by margin mm on every side, at the given
// isotropic spacing (mm); the box's low corner is voxel (0, 0, 0). Throws tubemap::Error for a
// non-positive spacing, a negative margin or an empty or non-finite box.
VolumeGrid AxisAlignedVolumeGrid(const Vec3& lo, const Vec3& hi, double spacing = 1.0,
  double margin = 20.0);

class PhantomVolumeSampler
{
public:
  // Keeps references to centerline and wall, which must outlive the sampler.
  PhantomVolumeSampler(const PhantomCenterline& centerline, const PhantomWall& wall,
    const PhantomParameters& parameters);
  ~PhantomVolumeSampler();

  // Fills hu (VoxelCount() values, see VolumeGrid for the order). noiseSigma >= 0 HU. Throws
  // tubemap::Error for an invalid grid, a null buffer or a negative / non-finite noiseSigma, and
  // tubemap::Aborted when the callback asks to stop (the buffer is then partly written).
  // The callback is called from the calling thread only. The int16 version rounds to the
  // nearest integer and clamps to [-32768, 32767].
  void Sample(const VolumeGrid& grid, float* hu, double noiseSigma = 0.0,
    const ProgressCallback& progress = {}) const;
  void Sample(const VolumeGrid& grid, std::int16_t* hu, double noiseSigma = 0.0,
    const ProgressCallback& progress = {}) const;

  // The noise-free value at one point, as a grid of the given voxel size (mm) would sample it.
  double SampleHU(const Vec3& point, double voxelSize = 1.0) const;
  // F(x) of the model above, mm (negative in the lumen, positive in a collapsed one); +infinity
  // farther than about WallThickness + 10 mm from the lumen surface.
  double LumenDistance(const Vec3& point) const;
  // The parameters' collapsed segments (PlacePhantomCollapses), closed in the volume.
  const std::vector<PhantomCollapse>& Collapses() const { return this->CollapseList; }
  // The parameters' tagged-fluid pools (PlacePhantomFluidPools): FluidHU below their level.
  const std::vector<PhantomFluidPool>& FluidPools() const { return this->PoolList; }

  struct Accelerator;

private:
  template <class T>
  void SampleImpl(const VolumeGrid& grid, T* hu, double noiseSigma,
    const ProgressCallback& progress) const;
  std::shared_ptr<const Accelerator> GetAccelerator(double band) const;

  const PhantomCenterline& Centerline;
  const PhantomWall& Wall;
  PhantomParameters Parameters;
  std::vector<PhantomCollapse> CollapseList;
  std::vector<PhantomFluidPool> PoolList;
  mutable std::mutex CacheMutex;
  mutable std::shared_ptr<const Accelerator> Cache;
};
}

#endif
