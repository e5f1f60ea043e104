// SPDX-License-Identifier: BSD-3-Clause
// Image geometry of the rendered map and a watertight scan-line rasterizer for its 2D triangles.
//
// Image geometry: pixel (i, j) has its centre at Origin + Spacing * (i, j) in map coordinates
// (mm), i.e. exactly where a vtkImageData with that origin and spacing puts point (i, j), so the
// image overlays the flattened mesh. Rows go up in v (row 0 is the smallest v).
//
// Fill rule (why: every pixel centre inside the map must be rendered exactly once, with no
// cracks along shared edges): vertices are snapped to 1/256 pixel and the edge functions are
// evaluated in exact 64-bit integer arithmetic. A pixel belongs to a triangle when its centre,
// nudged by an infinitesimal (1, delta) with 0 < delta << 1 (right, and a little up), lies inside
// the snapped triangle. Consequences:
// - every pixel centre inside the union of the (snapped) triangles of a non-overlapping mesh is
//   covered exactly once, including centres on shared edges and shared vertices;
// - on the map's outer boundary, centres on left / bottom edges are covered and centres on right
//   / top edges are not (an axis-aligned rectangle [x0, x1] x [y0, y1] in pixel units covers the
//   centres x0 <= i < x1, y0 <= j < y1).
// Orientation: the map may be counter-clockwise or clockwise; the orientation of the larger total
// signed area is the front. Back-facing (folded) and zero-area triangles cover nothing: in a
// map with a fold the folded region is still covered by its front-facing neighbours (winding
// number 1 = front - back >= 1), so skipping back faces never opens a hole.
//
// Failure modes (tubemap::Error): no triangles, a triangle index out of range, a non-finite map
// point, a degenerate map bounding box, an image over MaxImageSide pixels along a side or over
// MaxImagePixels pixels in all, invalid parameters (non-positive or non-finite scale).
#ifndef tubemapMapRasterizer_h
#define tubemapMapRasterizer_h

#include "tubemapTypes.h"

#include <cstdint>
#include <vector>

namespace tubemap
{
struct MapImageGeometry
{
  Vec2 Origin = Vec2::Zero(); // map coordinates (mm) of the centre of pixel (0, 0)
  double Spacing = 1.0;       // mm per pixel
  int Width = 0;
  int Height = 0;

  Vec2 PixelCentre(double i, double j) const { return this->Origin + this->Spacing * Vec2(i, j); }
  // Continuous pixel coordinates of a map point (pixel centres are integers).
  Vec2 ToPixel(const Vec2& uv) const { return (uv - this->Origin) / this->Spacing; }
  Index NumberOfPixels() const { return static_cast<Index>(this->Width) * this->Height; }
};

// Largest image the renderers accept: 32768 pixels along a side, 2^28 pixels in all.
constexpr int MaxImageSide = 32768;
constexpr Index MaxImagePixels = Index(1) << 28;

// The image geometry for a map whose points have (u, v) = (x, y) of `mapPoints`:
// - mmPerPixel > 0: that scale; mmPerPixel == 0: the scale at which the longer side of the image
//   (map bounds plus the margin) is `longerSidePixels` pixels (default 2048);
// - marginPixels (>= 0) empty pixels beyond the map bounds on every side (default 2).
// Only points referenced by a triangle count for the bounds.
MapImageGeometry ComputeMapImageGeometry(const TriMesh& map, double mmPerPixel = 0.0,
  int longerSidePixels = 2048, int marginPixels = 2);

// One covered pixel: column, triangle id, and barycentric weights of the triangle's vertices
// (Triangles[t][0..2]); weights are >= 0 and sum to 1.
struct MapPixelSample
{
  int X;
  Index Triangle;
  double B[3];
};

class MapRasterizer
{
public:
  MapRasterizer() = default;
  // Snaps the map's 2D points (x, y; z is ignored) to the image's subpixel grid and buckets the
  // triangles by rows. O(points + triangles + total row span).
  MapRasterizer(const TriMesh& map, const MapImageGeometry& geometry);

  const MapImageGeometry& Geometry() const { return this->Geom; }
  // +1 when counter-clockwise triangles are front-facing, -1 when clockwise ones are.
  int FrontOrientation() const { return this->Front; }
  // Triangles that cover nothing: back-facing (folded) or of zero area after snapping.
  Index SkippedTriangles() const { return this->Skipped; }

  // The covered pixels of row `row`, in increasing x for each triangle (appended to `out`,
  // which is cleared first). Thread-safe (const); rows may be rasterized in any order.
  void RasterizeRow(int row, std::vector<MapPixelSample>& out) const;

private:
  MapImageGeometry Geom;
  std::vector<Triangle> Tris;
  std::vector<std::int64_t> SX, SY; // snapped pixel coordinates, 1/256 pixel units
  std::vector<double> PX, PY;       // exact pixel coordinates
  std::vector<std::int32_t> RowMin, RowMax; // per triangle; RowMin > RowMax when skipped
  int Front = 1;
  Index Skipped = 0;
  int BandRows = 8;
  std::vector<Index> BandStart; // CSR: triangles of band b are BandTris[BandStart[b]..[b+1])
  std::vector<Index> BandTris;
};
}

#endif
