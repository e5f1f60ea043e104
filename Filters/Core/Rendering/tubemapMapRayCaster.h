// SPDX-License-Identifier: BSD-3-Clause
// The map renderer of paper section 5.3: every pixel of the flattened map casts a ray from its
// camera position (the skeleton point of the surface it shows) through its original 3D wall
// position into the CT volume.
//
// Inputs
// - MapRenderInput::Map: the flattened mesh, points (u, v, 0) in mm (z ignored), triangles.
// - MapRenderInput::Position3D: per map point, its original 3D position on the wall (X, mm).
// - MapRenderInput::CameraPosition: per map point, its skeleton point (C, mm): the ray origin.
// - A MapVolume (HU) for the Isosurface and DirectVolume modes; none for the mesh modes.
//
// Per pixel (see tubemapMapRasterizer.h for which pixels are inside the map): X and C are
// interpolated barycentrically in the pixel's triangle; the ray is C + t d, d = (X - C)/|X - C|,
// sampled at t_k = k h for k = 0, 1, ... while t_k <= FarFactor |X - C| + FarOffset (defaults
// 1.5 and 10 mm), with h = StepFactor * the smallest voxel spacing (default 0.5, at most 0.5).
// Samples whose continuous index lies outside the grid box are skipped (a ray may start or end
// outside the volume). The sample positions do not depend on the clipping, so the CPU and GPU
// renderers sample the same points.
//
// Modes
// - Isosurface (default): the first k with f(t_{k-1}) < WallValue <= f(t_k) (both inside the
//   grid, neither NaN) brackets the lumen/wall crossing (default -500 HU: air below, tissue
//   above). The crossing is the linear interpolation of the bracket, refined by RefineSteps
//   (default 3) steps of regula falsi. Shading at the hit: normal n = -grad f / |grad f|
//   (the Sobel gradient, or central differences with SobelGradient off, see
//   tubemapMapVolume.h; the fallback below uses the same), light and eye at the ray origin (l = -d),
//   Phong: rgb = SurfaceColor * (Ambient + Diffuse * max(0, n.l)) + Specular * max(0, n.l)^Power
//   (defaults: colour (0.93, 0.66, 0.58), 0.15, 0.75, 0.25, 24), clamped to [0, 1].
//   Fallback (why: every pixel inside the map must show something, also where the lumen is
//   collapsed or the threshold is never crossed): the pixel is shaded as if the wall were at X,
//   with the gradient at X flipped to face the camera (n = l when X is outside the volume or the
//   gradient vanishes), and counted in MapRenderStats::FallbackPixels.
// - DirectVolume: front-to-back compositing of all samples with the colour and opacity transfer
//   functions (through 4096-entry lookup tables, see tubemapMapTransferFunction.h). Opacity is
//   corrected for the step: a = 1 - (1 - alpha)^(h / OpacityUnitDistance) (default unit 1 mm).
//   With ShadeVolume (default on) each sample's colour is lit like the isosurface (Phong with the
//   sample's gradient normal; samples with a vanishing gradient get Ambient + Diffuse).
//   Compositing stops once the accumulated opacity reaches EarlyTermination (default 0.99); the
//   remainder shows Background (default black). Pixels that end below 0.5 opacity are counted in
//   MapRenderStats::LowOpacityPixels (still rendered, over the background).
// - MeshShading (no volume): Lambert shading of the original surface: per-vertex normals of the
//   3D mesh (Position3D with the map's triangles; vertices at the same 3D position, e.g. the two
//   sides of the cut, are welded first so the seam is smooth), interpolated per pixel, lit from
//   the camera: rgb = SurfaceColor * (Ambient + Diffuse * |n . l|), l = (C - X)/|C - X|
//   (two-sided: the mesh's orientation is not known).
// - MeshCurvature (no volume): the mean curvature of the 3D surface (cotangent Laplacian on the
//   welded mesh; boundary vertices take the mean of their interior neighbours), signed so that a
//   bump towards the camera (a polyp) is positive and the inside of a tube of radius R is
//   -1/(2R), mapped blue (-range) - white (0) - red (+range); range = CurvatureRange (1/mm), or
//   the 95th percentile of |H| when CurvatureRange is 0 (default).
//
// Outputs (row-major, row 0 = smallest v, MapImageGeometry gives the placement): RGBA8, with
// alpha 255 inside the map and (0, 0, 0, 0) outside; optional hit points (3 floats per pixel,
// world mm: the isosurface hit, the fallback X, the point where DVR opacity passed 0.5 (else X),
// or X in the mesh modes; NaN outside the map); optional triangle ids (-1 outside).
//
// Threads: RenderRows is const and thread-safe for disjoint row ranges; Render() splits the rows
// over std::threads.
//
// Speed: empty-space skipping over blocks of 8^3 voxels (built on construction, about 0.1 s for
// 10^8 voxels): a ray jumps over blocks where no sample can cross the wall (Isosurface: all of
// the block's voxels, including its far faces, are below WallValue) or can be visible
// (DirectVolume: the opacity table is zero over the block's value range). Only samples whose
// value is certainly irrelevant are skipped, so the image is the same as without skipping (the
// sample before a crossing is re-evaluated when it was skipped).
//
// Failure modes (tubemap::Error): an empty map, array sizes that differ from the number of map
// points, non-finite coordinates in points referenced by triangles, a missing volume for the
// volume modes, more than MaxOutsideFraction (default 1 %) of the Position3D points outside the
// volume's grid box (widened by one voxel), invalid options (non-finite WallValue, StepFactor
// outside (0, 0.5], negative coefficients, missing transfer functions in DirectVolume), an
// image too large (see tubemapMapRasterizer.h). Render() throws tubemap::Aborted when the
// progress callback asks to stop.
#ifndef tubemapMapRayCaster_h
#define tubemapMapRayCaster_h

#include "tubemapError.h"
#include "tubemapMapRasterizer.h"
#include "tubemapMapTransferFunction.h"
#include "tubemapMapVolume.h"
#include "tubemapTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tubemap
{
enum class MapRenderMode
{
  Isosurface = 0,
  DirectVolume = 1,
  MeshShading = 2,
  MeshCurvature = 3
};

struct MapLighting
{
  double Ambient = 0.15;
  double Diffuse = 0.75;
  double Specular = 0.25;
  double SpecularPower = 24.0;
};

struct MapRenderOptions
{
  MapRenderMode Mode = MapRenderMode::Isosurface;
  double WallValue = -500.0; // HU
  double StepFactor = 0.5;   // step = StepFactor * smallest voxel spacing; (0, 0.5]
  double FarFactor = 1.5;    // rays end at FarFactor * |X - C| + FarOffset
  double FarOffset = 10.0;   // mm
  int RefineSteps = 3;       // regula falsi steps after the linear interpolation; [0, 16]
  // Isosurface shading normal from the Sobel gradient (tubemapMapVolume.h; default) or, off,
  // from central differences (VTK's volume mapper's own; vtkTubeMapVolumeMapperMapRenderer
  // replaces it by this Sobel gradient where it can). The central difference passes the trilinear field's
  // voxel-scale ripple to the normal, which the specular highlight shows as wood-grain rings
  // over smooth walls (docs/images/sobel-gradient-before-after.png, the default phantom).
  bool SobelGradient = true;

  double MmPerPixel = 0.0;     // 0: automatic from LongerSidePixels
  int LongerSidePixels = 2048; // image size along the map's longer side when automatic
  int MarginPixels = 2;        // empty pixels around the map bounds
  // Rays per pixel side, 1..4: each pixel is the box-filtered mean of Supersampling^2 rays at
  // its sub-pixel centres (colour weighted by coverage, alpha the covered fraction, so the
  // map's outline is anti-aliased); HitPoint and TriangleId are those of the covered sample
  // nearest the pixel's centre. Costs Supersampling^2 the rays. The GPU renderer takes 1 only.
  int Supersampling = 1;

  Vec3 SurfaceColor = Vec3(0.93, 0.66, 0.58);
  MapLighting Lighting;

  MapTransferFunction ColorFunction;   // DirectVolume: HU -> rgb
  MapTransferFunction OpacityFunction; // DirectVolume: HU -> alpha per OpacityUnitDistance
  double OpacityUnitDistance = 1.0;    // mm
  bool ShadeVolume = true;
  double EarlyTermination = 0.99;
  Vec3 Background = Vec3::Zero();

  double CurvatureRange = 0.0; // MeshCurvature colour range (1/mm); 0 = automatic

  double MaxOutsideFraction = 0.01; // of Position3D points outside the volume before refusing

  bool EmptySpaceSkipping = true; // same image either way; off only to measure or to test it
};

struct MapRenderInput
{
  TriMesh Map;               // (u, v, 0) mm
  Polyline3 Position3D;      // per map point
  Polyline3 CameraPosition;  // per map point
};

struct MapRenderStats
{
  Index MapPixels = 0;        // pixels inside the map (all rendered)
  Index FallbackPixels = 0;   // isosurface pixels without a crossing (shaded at X)
  Index LowOpacityPixels = 0; // DVR pixels that ended below 0.5 opacity

  MapRenderStats& operator+=(const MapRenderStats& o)
  {
    this->MapPixels += o.MapPixels;
    this->FallbackPixels += o.FallbackPixels;
    this->LowOpacityPixels += o.LowOpacityPixels;
    return *this;
  }
};

class MapRayCaster
{
public:
  // Validates the input, computes the image geometry and prepares the rasterizer (and the mesh
  // normals or curvature in the mesh modes). `volume` may be null in the mesh modes; it must
  // outlive this object (it is not copied). The map arrays are copied.
  MapRayCaster(const MapRenderInput& input, const MapVolume* volume,
    const MapRenderOptions& options = MapRenderOptions());

  // The output image's geometry (pixels of the result).
  const MapImageGeometry& Geometry() const { return this->ImageGeometry; }
  // The rasterizer of the rays: of Geometry() itself when Supersampling is 1, else of the
  // sub-pixel grid (Supersampling times finer).
  const MapRasterizer& Rasterizer() const { return this->Raster; }
  const MapRenderOptions& Options() const { return this->Opts; }
  // The ray step (mm; the GPU renderer samples the same rays).
  double Step() const { return this->StepMm; }
  // The (copied) input, for renderers that do the per-pixel work elsewhere (the GPU).
  const TriMesh& Map() const { return this->MapMesh; }
  const Polyline3& Positions() const { return this->X; }
  const Polyline3& Cameras() const { return this->C; }
  const MapVolume* Volume() const { return this->Vol; }
  // Number of Position3D points outside the volume's grid box (counted on construction).
  Index PointsOutsideVolume() const { return this->Outside; }

  // Renders rows [rowBegin, rowEnd) into full-image buffers: rgba has Width*Height*4 bytes,
  // hitPoints (optional) Width*Height*3 floats, triangleIds (optional) Width*Height ints. Only
  // those rows are written (every pixel of them). Thread-safe for disjoint row ranges.
  MapRenderStats RenderRows(int rowBegin, int rowEnd, std::uint8_t* rgba,
    float* hitPoints = nullptr, std::int32_t* triangleIds = nullptr) const;

  // All rows, split over `threads` std::threads (0 = std::thread::hardware_concurrency()).
  // Progress is reported from the calling thread; throws tubemap::Aborted when it asks to stop.
  MapRenderStats Render(std::uint8_t* rgba, float* hitPoints = nullptr,
    std::int32_t* triangleIds = nullptr, int threads = 1, const ProgressCallback& progress = {})
    const;

private:
  template <class T>
  void CastRow(int row, const std::vector<MapPixelSample>& pixels, const T* voxels,
    std::uint8_t* rgba, float* hit, MapRenderStats& stats) const;
  void MeshRow(const std::vector<MapPixelSample>& pixels, std::uint8_t* rgba, float* hit) const;
  // One row of the ray grid (the rasterizer's), into row buffers of its width.
  void RenderRayRow(int row, std::vector<MapPixelSample>& pixels, std::uint8_t* rowRGBA,
    float* rowHit, std::int32_t* rowTri, MapRenderStats& stats) const;
  void PrepareMesh();
  void PrepareBlocks();

  MapRenderOptions Opts;
  const MapVolume* Vol = nullptr;
  TriMesh MapMesh;
  Polyline3 X, C;
  MapRasterizer Raster;
  MapImageGeometry ImageGeometry;
  double StepMm = 0.5;
  rendering::TransferTable ColorLUT, OpacityLUT;
  Polyline3 VertexNormals;          // MeshShading
  std::vector<double> VertexValues; // MeshCurvature: signed mean curvature, 1/mm
  // Empty-space skipping: blocks of 8^3 cells; Skip[b] = 1 when no sample in the block can
  // matter (Isosurface: every voxel of the block is below WallValue; DirectVolume: the opacity
  // table is zero over the block's value range).
  std::vector<std::uint8_t> Skip;
  std::array<int, 3> Blocks{ { 0, 0, 0 } };
  double CurvatureScale = 1.0;
  Index Outside = 0;
};

// The samples k = kLo..kHi (kHi < kLo: none) of a ray q0 + k dq in voxel-index space that lie
// inside a grid of `dims` voxels, with k bounded to [0, floor(tEnd / h)] (tEnd: the ray's length
// in mm, h: its step in mm). Shared by the CPU ray caster and the volume-mapper renderer, which
// must clip their rays identically to agree.
void ClipRayToGrid(const Vec3& q0, const Vec3& dq, const std::array<int, 3>& dims, double tEnd,
  double h, double& kLo, double& kHi);

// Convenience: the whole image in one call.
struct MapImage
{
  MapImageGeometry Geometry;
  std::vector<std::uint8_t> RGBA;
  std::vector<float> HitPoints;
  std::vector<std::int32_t> TriangleIds;
  MapRenderStats Stats;
};
MapImage RenderMap(const MapRenderInput& input, const MapVolume* volume,
  const MapRenderOptions& options = MapRenderOptions(), int threads = 1,
  const ProgressCallback& progress = {});
}

#endif
