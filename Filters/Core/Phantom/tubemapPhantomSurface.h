// SPDX-License-Identifier: BSD-3-Clause
// The phantom's lumen surface: a closed, genus-0, outward-oriented triangle mesh of the colon's
// inner wall, with the phantom's ground truth per vertex.
//
// Layout (what every vertex index means):
//  - Body: RingCount rings at s_k = k Length / (RingCount - 1), k = 0 .. RingCount-1, where
//    RingCount - 1 = max(1, round(Length / RingSpacing)); VerticesPerRing vertices each, vertex
//    (k, j) at index k * VerticesPerRing + j, placed at
//        c(s_k) + r(s_k, theta_j) (cos theta_j Normal(s_k) + sin theta_j Binormal(s_k)),
//    theta_j = 2 pi j / VerticesPerRing, in the frame of PhantomCenterline::FrameAt (the same
//    interpolation the volume sampler inverts, so every body vertex lies exactly on the volume's
//    SurfaceHU isosurface before trilinear interpolation).
//  - Caps: a hemisphere of radius R(0) behind the anus and one of radius R(Length) beyond the
//    cecum (folds and polyps stay clear of both ends, so the rings there are circles of exactly
//    that radius and the caps join them tangentially). Each cap has M - 1 rings at polar angles
//    phi_m = m pi / (2 M), M = max(2, round(pi R / (2 RingSpacing))), and an apex vertex. A cap
//    ring halves its vertex count (down to 6 at least) whenever the halved ring's vertex spacing is
//    still <= 1.5 x the meridian spacing, to keep the cap's triangles close to equilateral. Cap
//    vertices follow the body: first the anus cap (outermost ring first, apex last), then the
//    cecum cap.
//  - Triangles: neighbouring rings are zipped by angle (quads split along (k, j+1)-(k+1, j)),
//    counter-clockwise seen from outside: normals point away from the lumen.
// Size: 2 (RingCount - 1) VerticesPerRing body triangles plus the caps; the defaults (2 mm, 48)
// give about 60k-80k triangles.
#ifndef tubemapPhantomSurface_h
#define tubemapPhantomSurface_h

#include "tubemapError.h"
#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomWall.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct PhantomSurface
{
  TriMesh Mesh;
  // Per vertex: the polyp whose dome the vertex lies on (its ArrayNames::PolypId), or -1.
  std::vector<int> VertexPolypId;
  // Per vertex: arc length along the centerline, mm. Cap vertices continue past the ends:
  // -z behind the anus and Length + z beyond the cecum, z = the vertex's distance along the end
  // tangent from the end point.
  std::vector<double> VertexArcLength;
  // Per vertex: theta in [0, 2 pi) (0 at an apex).
  std::vector<double> VertexAngle;
  Index RingCount = 0;       // body rings
  Index VerticesPerRing = 0;
  Index BodyVertexCount = 0; // RingCount * VerticesPerRing
};

// Builds the surface. ringSpacing in mm (> 0), verticesPerRing in [8, 4096]; throws
// tubemap::Error otherwise or when the mesh would have more than 200000 rings or 100 million
// triangles, and tubemap::Aborted when the callback asks to stop.
PhantomSurface BuildPhantomSurface(const PhantomCenterline& centerline, const PhantomWall& wall,
  double ringSpacing, int verticesPerRing, const ProgressCallback& progress = {});
}

#endif
