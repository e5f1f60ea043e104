// SPDX-License-Identifier: BSD-3-Clause
// The endoluminal view of a fly-through camera rendered through the CT: a perspective image
// whose rays start at the camera and stop where the CT first crosses the wall's iso-value.
//
// Definitions: a square image of Size x Size pixels spanning the camera's field of view across
// its width and height (so the view cone is the image's inscribed circle); row 0 is the top (the
// camera's up). Each pixel's ray samples the CT (trilinear, tubemapMapVolume.h) every half of the
// smallest voxel spacing up to MaxDepthMM or the edge of the grid; the first step from below to
// at least IsoValueHU (air to wall) is the hit, placed by linear interpolation. Shading: a
// headlight at the camera, normal = -(CT gradient) at the hit, ambient 0.15 + diffuse 0.75 x
// |cos| of the surface colour, plus specular 0.25 x cos^24 (the map renderer's Phong constants,
// tubemapMapRayCaster.h). A ray with no hit is black. Output: RGBA, alpha 255.
//
// Failure modes (tubemap::Error): an empty volume, Size outside [8, 8192], a non-positive
// MaxDepthMM, a camera with a non-finite or non-unit direction or up, or a field of view
// outside (0, 180).
#ifndef tubemapEndoluminalView_h
#define tubemapEndoluminalView_h

#include "tubemapFlyThrough.h"
#include "tubemapMapVolume.h"

#include <cstdint>
#include <vector>

namespace tubemap
{
namespace reading
{
struct EndoluminalViewOptions
{
  int Size = 256;
  double IsoValueHU = -500.0;
  double MaxDepthMM = 150.0;
  Vec3 SurfaceColor = Vec3(0.93, 0.66, 0.58);
  int Threads = 0; // 0: std::thread::hardware_concurrency()
};

std::vector<std::uint8_t> RenderEndoluminalView(
  const MapVolume& ct, const CameraFrame& camera, const EndoluminalViewOptions& options = {});
}
}

#endif
