// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapOutputFrame
 * @brief The map back in the input's units and frame (the one-step map's unit scaling and local
 * frame undone, as the last step of a chain that starts with vtkTubeMapInputFrame).
 *
 * Runs tubemap::PointFromFrame and PlanarPointFromFrame (tubemapInputFrame.h), as
 * vtkTubeMapContextPreservingMap does on its result, so the chain's map equals its port 0 bit for
 * bit for any input. A frame that is the identity passes the map on unchanged.
 *
 * Input port 0: the map (vtkTubeMapMapCameras' port 0). Input port 1: an output of
 * vtkTubeMapInputFrame (field data Frame.Origin, Frame.Exponent). Input port 2 (needed only
 * when the frame is translated): the 2D skeleton of vtkTubeMapSkeletonLayout (field data
 * ViewRight, ViewUp: the 2D map moves by the projected origin).
 * Output: the map with its points, Position3D, CameraPosition (3D: scaled back, then moved back),
 * SkeletonParameter and RectangleCoordinates (scaled back) in the input's units; other arrays
 * and the field data's figures (mm) are passed on as they are.
 * Failure modes (vtkErrorMacro, empty output): a missing frame, a translated frame without the
 * view plane. Progress at the end.
 */
#ifndef vtkTubeMapOutputFrame_h
#define vtkTubeMapOutputFrame_h

#include "tubemapFiltersModule.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapOutputFrame : public vtkTubeMapGlobalFilter
{
public:
  static vtkTubeMapOutputFrame* New();
  vtkTypeMacro(vtkTubeMapOutputFrame, vtkTubeMapGlobalFilter);

  void SetFrameConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetSkeleton2DConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }

protected:
  vtkTubeMapOutputFrame() : vtkTubeMapGlobalFilter(3)
  {
    this->SetOptionalInputPort(2, "vtkPolyData");
  }
  ~vtkTubeMapOutputFrame() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;
};

#endif
