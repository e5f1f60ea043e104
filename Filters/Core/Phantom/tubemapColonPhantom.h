// SPDX-License-Identifier: BSD-3-Clause
// tubemap::ColonPhantom: TubeMap's synthetic human large intestine, the embedded default input
// and the ground truth for the tests of every later stage.
//
// One object holds, deterministically for PhantomParameters::Seed (bitwise identical across runs
// and thread counts):
//   - the centerline (about 1 mm spacing, anus -> cecum) with its lumen radius R(s)
//     (PhantomCenterline: anatomy, guarantees and their verification);
//   - the lumen wall r(s, theta) with haustral folds and polyps (PhantomWall: definitions of a
//     polyp's diameter and centre);
//   - the closed, genus-0, outward-oriented lumen surface (PhantomSurface: vertex layout);
//   - a CT-like volume on any grid (PhantomVolumeSampler: HU model; its SurfaceHU isosurface
//     is the surface mesh).
// Coordinates: patient LPS, mm (+x patient's left, +y posterior, +z head).
//
// Construction costs a few milliseconds (the centerline and the wall); the surface and the volume
// are computed on request. The object is cheap to copy (shared, immutable state) and its const
// methods may be called from several threads at once.
//
// Typical use:
//   tubemap::ColonPhantom phantom;                       // seed 1, polyps of 4, 6 and 10 mm
//   tubemap::TriMesh mesh = phantom.Surface();           // ~70k triangles
//   tubemap::VolumeGrid grid = phantom.DefaultGrid(1.0); // colon's box + 20 mm, 1 mm voxels
//   std::vector<float> hu(grid.VoxelCount());
//   phantom.SampleVolume(grid, hu.data());
#ifndef tubemapColonPhantom_h
#define tubemapColonPhantom_h

#include "tubemapError.h"
#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomCollapse.h"
#include "tubemapPhantomDeformation.h"
#include "tubemapPhantomParameters.h"
#include "tubemapPhantomSurface.h"
#include "tubemapPhantomVolume.h"
#include "tubemapPhantomWall.h"
#include "tubemapTypes.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace tubemap
{
class ColonPhantom
{
public:
  // Validates the parameters and builds the centerline, folds and polyps. Throws tubemap::Error
  // naming the problem for invalid parameters (NaN, out of range: see PhantomParameters), or
  // when the geometric guarantees cannot be met or the polyps cannot be placed.
  explicit ColonPhantom(const PhantomParameters& parameters = PhantomParameters());

  const PhantomParameters& Parameters() const;

  // --- Centerline -------------------------------------------------------------------------------
  // Points from the anus to the cecum, about 1 mm apart (Length / round(Length)).
  const Polyline3& Centerline() const;
  // R(s) at each centerline point, mm, in [12, 35].
  const std::vector<double>& Radius() const;
  // Arc length of each centerline point, mm.
  const std::vector<double>& CenterlineArcLength() const;
  // Total length, mm, in [1200, 1600].
  double Length() const;
  // Anatomical parts as arc-length intervals (rectum, sigmoid, ..., cecum).
  const std::vector<PhantomSegment>& Segments() const;
  const PhantomCenterline& CenterlineModel() const;

  // --- Wall -------------------------------------------------------------------------------------
  const std::vector<Polyp>& Polyps() const;
  const std::vector<HaustralFold>& Folds() const;
  const PhantomWall& Wall() const;
  // Collapsed segments (PhantomParameters::CollapsedSegments, tubemapPhantomCollapse.h), in arc
  // order: closed in the volume; the surface and the centerline stay those of the whole colon.
  const std::vector<PhantomCollapse>& Collapses() const;
  // Tagged-fluid pools (PhantomParameters::FluidPools, tubemapPhantomFluid.h), in arc order.
  const std::vector<PhantomFluidPool>& FluidPools() const;

  // --- Surface ----------------------------------------------------------------------------------
  // The lumen surface at the parameters' RingSpacing and VerticesPerRing (about 3 ms per 10k
  // triangles); SurfaceWithAttributes adds per-vertex polyp id, arc length and angle.
  TriMesh Surface(const ProgressCallback& progress = {}) const;
  PhantomSurface SurfaceWithAttributes(const ProgressCallback& progress = {}) const;
  // The same at another resolution (e.g. 0.5 mm x 192 for about 1.5 million triangles).
  PhantomSurface SurfaceWithAttributes(double ringSpacing, int verticesPerRing,
    const ProgressCallback& progress = {}) const;

  // --- Volume -----------------------------------------------------------------------------------
  // Samples the phantom into hu[grid.VoxelCount()] (i fastest), see PhantomVolumeSampler for the
  // HU model and the errors (invalid grid, null buffer, negative noise; Aborted from the
  // callback). The vector version allocates the buffer (tubemap::Error if it does not fit).
  void SampleVolume(const VolumeGrid& grid, float* hu, double noiseSigma = 0.0,
    const ProgressCallback& progress = {}) const;
  void SampleVolume(const VolumeGrid& grid, std::int16_t* hu, double noiseSigma = 0.0,
    const ProgressCallback& progress = {}) const;
  std::vector<float> SampleVolume(const VolumeGrid& grid, double noiseSigma = 0.0,
    const ProgressCallback& progress = {}) const;
  // The noise-free HU at one point as a grid of voxelSize mm would sample it.
  double SampleHU(const Vec3& point, double voxelSize = 1.0) const;
  // Approximate signed distance to the lumen surface, mm (negative inside the lumen, positive in
  // a collapsed part of it); +infinity farther than about WallThickness + 10 mm from it.
  double LumenDistance(const Vec3& point) const;

  // Axis-aligned box of the lumen surface with its wall (every point of the colon, caps
  // included, lies inside [lo, hi]).
  void Bounds(Vec3& lo, Vec3& hi) const;
  // The default grid: Bounds() enlarged by margin mm (default 20), axis aligned, at the given
  // isotropic spacing (default 1 mm). Throws tubemap::Error for spacing <= 0 or margin < 0.
  VolumeGrid DefaultGrid(double spacing = 1.0, double margin = 20.0) const;

  // --- Prone scan (issue 22; the model is in tubemapPhantomDeformation.h) ---------------------
  // The same colon scanned prone: this phantom's seeded deformation. Throws tubemap::Error when
  // called on a prone phantom or on one with collapsed segments or fluid pools (not carried to
  // the prone scan).
  ColonPhantom Prone() const;
  bool IsProne() const;
  // The fraction of the drawn displacement and radius change the prone centerline uses (1 = all,
  // less when a guarantee failed; see BuildProneCenterline); 0 for a supine phantom.
  double DeformationScale() const;
  // The same for the radius change (tried 1, 0.5, 0 for each displacement scale).
  double RadiusChangeScale() const;
  // Supine <-> prone arc length and twist; the identity for a supine phantom.
  const PhantomMaterialMap& MaterialMap() const;
  // Where the supine material point at tube coordinates (arc length s, angle theta) lying
  // `offset` mm outside the supine lumen surface (radially) is in this phantom (the identity
  // for a supine phantom). A polyp's centre is at offset H / 2 below its apex (Polyp).
  Vec3 CorrespondingPoint(double supineArc, double supineAngle, double offset = 0.0) const;
  // The position in this phantom of every vertex of a surface of the supine phantom (body
  // vertices by their arc length and angle, cap vertices with their end's frame, twist and
  // radius change). Throws tubemap::Error for a supine phantom.
  Polyline3 CorrespondingSurfacePoints(const PhantomSurface& supineSurface) const;

private:
  struct State;
  explicit ColonPhantom(std::shared_ptr<const State> state);
  std::shared_ptr<const State> Impl;
};
}

#endif
