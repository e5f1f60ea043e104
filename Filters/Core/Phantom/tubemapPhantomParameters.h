// SPDX-License-Identifier: BSD-3-Clause
// Parameters of the synthetic colon phantom (tubemap::ColonPhantom).
//
// Units: millimetres, Hounsfield units (HU), radians. Coordinates: patient LPS (+x towards the
// patient's left, +y towards the back, +z towards the head). Every random choice is drawn from
// Seed through the phantom's own PRNG (tubemapPhantomRandom.h), in separate streams per component,
// so that e.g. removing the polyps does not move the haustral folds or the centerline.
#ifndef tubemapPhantomParameters_h
#define tubemapPhantomParameters_h

#include <cstdint>
#include <vector>

namespace tubemap
{
struct PhantomParameters
{
  // Seed of every random choice (centerline jitter, length, radii, folds, polyp positions, noise).
  std::uint64_t Seed = 1;

  // --- Centerline -------------------------------------------------------------------------------
  // Total centerline length, mm. 0 (default): drawn from the seed, uniformly in
  // [MinimumLength, MaximumLength]. Otherwise it must lie in [1200, 1600], the range for which the
  // anatomical layout is verified.
  double Length = 0.0;
  static constexpr double MinimumLength = 1200.0;
  static constexpr double MaximumLength = 1600.0;
  // Seeded displacement of each anatomical control point, mm (each coordinate uniform in
  // [-j, j]). The generator shrinks it deterministically when a geometric guarantee fails.
  double ControlPointJitter = 6.0;
  // Seeded change of each control point's lumen radius, mm (uniform in [-j, j]; the result is
  // clamped to the segment's anatomical range and to [12, 35]).
  double RadiusJitter = 1.5;

  // --- Wall -------------------------------------------------------------------------------------
  // Thickness of the soft-tissue wall outside the lumen surface, mm (used by the volume and by the
  // centerline's non-self-intersection guarantee). Must be in [0.5, 5].
  double WallThickness = 2.5;
  // Haustral folds: inward ridges across the lumen, every [FoldSpacingMin, FoldSpacingMax] mm
  // (seeded) from the end of the rectum to 40 mm before the cecum's cap. FoldSpacingMin must be
  // at least 2 FoldHalfWidth + 1 mm so that neighbouring folds never overlap.
  bool HaustralFolds = true;
  double FoldSpacingMin = 30.0;
  double FoldSpacingMax = 50.0;
  // Fold depth as a fraction of the local radius R(s) (each fold draws its own depth in
  // [0.75, 1.25] x FoldDepth); must be in [0, 0.3].
  double FoldDepth = 0.12;
  // Half width of a fold along the centerline, mm (raised-cosine profile, zero beyond). Must be
  // in [2, 15].
  double FoldHalfWidth = 6.0;

  // Sessile polyps (domes into the lumen): one per entry, its diameter in mm. Each diameter must
  // be in (0, 12] (12 mm is the smallest lumen radius the phantom ever has). Positions (arc length
  // and angle) are seeded, at least 50 mm from either end and 30 mm apart along the centerline.
  std::vector<double> PolypDiameters{ 4.0, 6.0, 10.0 };

  // --- Collapsed segments (issue 24; tubemapPhantomCollapse.h) ---------------------------------
  // Stretches where the lumen is closed (soft tissue in the CT, the surface mesh unchanged), so
  // the CT's air splits into CollapsedSegments + 1 pieces. At most MaximumCollapsedSegments: one
  // per CollapseSlot mm of the part of the shortest colon (MinimumLength) that lies
  // CollapseEndClearance mm from either end.
  int CollapsedSegments = 0;
  static constexpr double CollapseEndClearance = 100.0; // mm from the anus and the cecum's end
  static constexpr double CollapseSlot = 200.0;         // mm of centerline per collapse
  static constexpr int MaximumCollapsedSegments =
    static_cast<int>((MinimumLength - 2.0 * CollapseEndClearance) / CollapseSlot);
  static constexpr double MinimumCollapseLength = 20.0; // mm, fully closed part
  static constexpr double MaximumCollapseLength = 50.0;
  static constexpr double CollapseTaper = 2.0;   // mm over which the lumen closes at each end
  static constexpr double CollapseGap = 60.0;    // mm of open lumen at least between collapses
  static constexpr double CollapsePolypClearance = 20.0; // mm between a taper and a polyp's foot
  static constexpr double CollapseClosure = 3.0; // mm the closed lumen lies inside the tissue

  // --- Tagged-fluid pools (issue 24; tubemapPhantomFluid.h) ------------------------------------
  // Pools of fluid at FluidHU in the posterior (gravity-dependent, supine) part of the lumen;
  // one fills the lumen completely. At most MaximumFluidPools.
  int FluidPools = 0;
  static constexpr int MaximumFluidPools = 3;
  double FluidHU = 500.0; // must be in [200, 1500]
  static constexpr double MinimumPoolLength = 30.0; // mm
  static constexpr double MaximumPoolLength = 60.0;
  static constexpr double PoolTaper = 8.0;       // mm over which a pool's depth rises at each end
  static constexpr double PoolClearance = 30.0;  // mm from collapses, polyps and other pools
  static constexpr double PoolClosure = 3.0;     // mm a full pool's level lies above the lumen

  // --- Surface resolution -----------------------------------------------------------------------
  // Distance between vertex rings along the centerline, mm (the exact spacing is
  // Length / round(Length / RingSpacing)). Must be in [0.1, 20].
  static constexpr double DefaultRingSpacing = 2.0;
  double RingSpacing = DefaultRingSpacing;
  // Vertices per ring; must be in [8, 4096].
  static constexpr int DefaultVerticesPerRing = 48;
  int VerticesPerRing = DefaultVerticesPerRing;

  // --- Volume -----------------------------------------------------------------------------------
  double AirHU = -1000.0; // lumen (insufflated air)
  double WallHU = 40.0;   // colon wall and polyps (soft tissue)
  double FatHU = -100.0;  // everything outside the wall
  // Partial-volume blur: the HU profile across the lumen surface is a Gaussian-smoothed step
  // with this standard deviation, in voxels of the sampled grid (its largest spacing).
  // 0.5 makes the 10 %-90 % transition about 1.3 voxels wide. Must be in [0.1, 3].
  double PartialVolumeSigma = 0.5;
  // The HU value of the isosurface that coincides with the lumen surface (mesh). Must lie
  // strictly between AirHU and WallHU.
  double SurfaceHU = -500.0;
  // Worker threads for SampleVolume; 0 = std::thread::hardware_concurrency().
  int Threads = 0;
};

// Throws tubemap::Error naming the first invalid parameter (NaN, out of range, ...).
void ValidatePhantomParameters(const PhantomParameters& parameters);
}

#endif
