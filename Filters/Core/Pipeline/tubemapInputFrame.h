// SPDX-License-Identifier: BSD-3-Clause
// The frame the map is computed in, for inputs not in mm or far from the origin (the one-step
// map's unit scaling and local frame, as functions the step filters vtkTubeMapInputFrame and
// vtkTubeMapOutputFrame run too, so that a chain gives the same numbers).
//
// Units: every length parameter of the method is in mm. An input whose bounding-box diagonal is
// not in [10, 10^4) (a mesh in metres, or in micrometres) is multiplied by the power of 1000 that
// brings it there (Exponent: 1 for metres), by exact steps of x 1000 or / 1000, so that x * 1000
// / 1000 gives x back exactly whenever x * 1000 was exact.
// Position: an input whose bounding-box centre lies more than LocalFrameDistance (10 m, in mm
// after the scaling) from the origin is moved to a frame centred on it first (Origin, in the
// input's units): squared lengths of coordinates 1e8 mm from the origin lose every digit that
// matters. Into the frame: (p - Origin) x 1000^Exponent; back: q / 1000^Exponent + Origin; 2D
// results of the plane projection move by the projected origin (Right . Origin, Up . Origin).
#ifndef tubemapInputFrame_h
#define tubemapInputFrame_h

#include "tubemapTypes.h"

namespace tubemap
{
constexpr double LocalFrameDistance = 1e4; // mm

// Field data of the step filters vtkTubeMapInputFrame / vtkTubeMapOutputFrame.
constexpr const char* FrameOriginName = "Frame.Origin";     // 3 components, input units
constexpr const char* FrameExponentName = "Frame.Exponent"; // the power of 1000
constexpr const char* FrameUnitScaleName = "Frame.UnitScale"; // 1000^Exponent

struct InputFrame
{
  Vec3 Origin = Vec3::Zero(); // subtracted first (input units); zero near the origin
  int Exponent = 0;           // then x 1000^Exponent
  bool Translated() const { return !(Origin.array() == 0.0).all(); }
  bool Identity() const { return Exponent == 0 && !Translated(); }
};

// The power of 1000 that brings the mesh's bounding-box diagonal into [10, 10^4) (0 for a mesh
// in mm, 1 for one in metres); 0 for an empty or non-finite mesh (validation names it).
int MillimetreExponent(const Polyline3& meshPoints);
// x * 1000^k by exact steps.
double ScaleBy(double x, int k);
// The frame of a mesh given by its points (all of them, used or not).
InputFrame ChooseInputFrame(const Polyline3& meshPoints);

Vec3 PointToFrame(const Vec3& p, const InputFrame& f);
Vec3 PointFromFrame(const Vec3& q, const InputFrame& f);
// 2D points of the plane projection with axes right, up.
Vec2 PlanarPointFromFrame(const Vec2& q, const InputFrame& f, const Vec3& right, const Vec3& up);
}

#endif
