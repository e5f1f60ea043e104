// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapCoverageImage.h"

#include "tubemapError.h"
#include "tubemapWallCoverage.h"

#include <string>

namespace tubemap
{
namespace reading
{
std::array<std::uint8_t, 4> CoverageColour(std::uint8_t state)
{
  switch (state)
  {
    case SeenAntegrade:
      return { 70, 130, 220, 255 };
    case SeenRetrograde:
      return { 235, 200, 40, 255 };
    case SeenBoth:
      return { 150, 190, 150, 255 };
    default:
      return { 220, 30, 30, 255 };
  }
}

CoverageImage PaintCoverageMap(
  const TriMesh& map, const std::vector<std::uint8_t>& state, int longerSidePixels)
{
  if (state.size() != map.Triangles.size())
  {
    throw Error("coverage has " + std::to_string(state.size()) + " face states for " +
      std::to_string(map.Triangles.size()) + " map triangles");
  }
  CoverageImage image;
  image.Geometry = ComputeMapImageGeometry(map, 0.0, longerSidePixels);
  const MapRasterizer raster(map, image.Geometry);
  const int w = image.Geometry.Width, h = image.Geometry.Height;
  image.RGBA.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
  std::vector<MapPixelSample> row;
  for (int j = 0; j < h; ++j)
  {
    raster.RasterizeRow(j, row);
    for (const MapPixelSample& s : row)
    {
      const auto c = CoverageColour(state[static_cast<size_t>(s.Triangle)]);
      std::uint8_t* px = &image.RGBA[(static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(s.X)) * 4];
      for (int k = 0; k < 4; ++k)
      {
        px[k] = c[static_cast<size_t>(k)];
      }
    }
  }
  return image;
}
}
}
