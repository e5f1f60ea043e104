// SPDX-License-Identifier: BSD-3-Clause
// The map painted by visibility (tubemapWallCoverage.h): each map triangle filled with the
// colour of its face's state, through the map rasterizer (tubemapMapRasterizer.h), so the
// picture overlays map.png pixel for pixel at the same image geometry.
#ifndef tubemapCoverageImage_h
#define tubemapCoverageImage_h

#include "tubemapMapRasterizer.h"
#include "tubemapTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tubemap
{
namespace reading
{
// Colours (RGBA) of the four states: unseen red, antegrade only blue, retrograde only yellow,
// both grey-green; pixels outside the map are transparent black.
std::array<std::uint8_t, 4> CoverageColour(std::uint8_t state);

struct CoverageImage
{
  MapImageGeometry Geometry;
  std::vector<std::uint8_t> RGBA; // Width x Height x 4, row 0 = smallest v
};

// `map`: the flattened mesh (x, y of its points); `state`: one FaceVisibility per triangle.
// Throws tubemap::Error when the sizes differ (and for the rasterizer's own failure modes).
CoverageImage PaintCoverageMap(
  const TriMesh& map, const std::vector<std::uint8_t>& state, int longerSidePixels = 2048);
}
}

#endif
