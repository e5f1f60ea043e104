// SPDX-License-Identifier: BSD-3-Clause
// A synthetic flattened tube and its CT-like volume, with known answers: for the renderer's
// tests, its benchmark and demos (the real flattened map comes from the conformal part).
//
// Geometry: an axis a(s), s in [0, Length] mm: straight along +z, or (BendRadius > 0) a circular
// arc of that radius in the x-z plane. Frame: T(s) the tangent, E1(s) in the x-z plane, E2 = +y.
// The lumen wall is W(s, theta) = a(s) + Radius (cos(theta) E1 + sin(theta) E2). The map cuts
// the tube along theta = 0 and unrolls it: map point (u, v) = (s, Radius * theta), theta in
// [0, 2 pi] (the two sides of the cut are different map points at the same 3D position),
// Position3D = W(s, theta), CameraPosition = a(s). Beyond its ends the axis continues straight
// (so rays near the ends see a tube, not a cap).
//
// Volume (HU) at a point p at distance r from the (extended) axis:
//   tissue(p) = max(S((r - Radius)/Sigma), max over polyps S((rho - |p - P|)/Sigma)),
//   value = Lumen + (Wall - Lumen) tissue + (Fat - Wall) S((r - Radius - WallThickness)/Sigma),
// with S(x) = 1/(1 + exp(-x)) (a smooth partial-volume edge, so trilinear sampling and gradients
// behave as on CT), plus optional deterministic noise (uniform, +-NoiseAmplitude HU, a hash of
// the voxel index, so two scenes with the same seed have the same noise).
// Polyps: spheres of diameter D centred on the wall at W(s_p, theta_p), half inside the lumen;
// their 3D centre maps to the map point (s_p, Radius * theta_p).
//
// Failure modes (tubemap::Error): non-positive radius, length, segments or spacing; a bend radius
// not larger than Radius + WallThickness; a polyp outside the tube's length or with a
// non-positive diameter; a volume over 2^30 voxels.
#ifndef tubemapMapTestScene_h
#define tubemapMapTestScene_h

#include "tubemapMapRayCaster.h"
#include "tubemapMapVolume.h"
#include "tubemapTypes.h"

#include <array>
#include <vector>

namespace tubemap
{
struct MapTestPolyp
{
  double ArcLength = 0.0; // s (mm)
  double Angle = 0.0;     // theta (radians, [0, 2 pi))
  double Diameter = 6.0;  // mm
};

struct MapTestSceneOptions
{
  double Radius = 12.0;        // mm
  double Length = 120.0;       // mm
  double BendRadius = 0.0;     // mm; 0 = straight
  double WallThickness = 3.0;  // mm
  double Sigma = 0.5;          // mm, edge width of the partial-volume profile
  int AxialSegments = 0;       // mesh rows; 0 = about 1 mm long
  int AngularSegments = 0;     // mesh columns; 0 = about 1 mm wide
  double Jitter = 0.0;         // in [0, 0.4]: moves interior map vertices by up to this many
                               // cells (a less regular mesh), X and C follow
  Vec3 Spacing = Vec3(0.8, 0.8, 1.0); // mm
  std::array<int, 3> Dimensions{ { 0, 0, 0 } }; // 0 = enclose the tube plus Margin
  double Margin = 8.0;         // mm beyond the outer wall when Dimensions are automatic
  Eigen::Matrix3d Direction = Eigen::Matrix3d::Identity(); // the volume grid's axes
  double Lumen = -1000.0, Wall = 40.0, Fat = -100.0;       // HU
  double NoiseAmplitude = 0.0; // HU
  unsigned Seed = 1;
  std::vector<MapTestPolyp> Polyps;
  bool MakeVolume = true;
};

struct MapTestScene
{
  MapRenderInput Map;
  std::array<int, 3> Dimensions{ { 0, 0, 0 } };
  Vec3 Origin = Vec3::Zero();
  Vec3 Spacing = Vec3::Ones();
  Eigen::Matrix3d Direction = Eigen::Matrix3d::Identity();
  std::vector<float> Voxels; // i fastest
  std::vector<Vec3, Eigen::aligned_allocator<Vec3>> PolypCentres; // 3D (on the wall)
  Polyline2 PolypMapPositions;                                    // (u, v)

  // A view of Voxels (valid while this scene lives and Voxels is not changed).
  MapVolume Volume() const;
};

MapTestScene MakeMapTestScene(const MapTestSceneOptions& options);

// The volume grid MakeMapTestScene would make (dimensions and origin; spacing and direction are
// the options'), without computing any voxel.
void MapTestSceneGrid(const MapTestSceneOptions& options, std::array<int, 3>& dimensions,
  Vec3& origin);

// The scene's axis point, tangent and E1 at arc length s (for tests).
void MapTestSceneFrame(const MapTestSceneOptions& options, double s, Vec3& point, Vec3& tangent,
  Vec3& e1);
// The analytic (noise-free) value at a world point.
double MapTestSceneValue(const MapTestSceneOptions& options, const Vec3& p);
}

#endif
