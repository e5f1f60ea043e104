// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapInputFrame
 * @brief The mesh and its centerline in the frame the map is computed in: mm, near the origin
 * (the one-step map's unit scaling and local frame, as the first step of a chain).
 *
 * Runs tubemap::ChooseInputFrame and PointToFrame (tubemapInputFrame.h), the functions
 * vtkTubeMapContextPreservingMap uses: a mesh whose bounding-box diagonal is not in [10, 10^4)
 * (in metres, or micrometres) is scaled by the power of 1000 that brings it there, and one
 * centred more than 10 m from the origin is moved to a frame centred on it first. A mesh in mm
 * near the origin is passed on unchanged. vtkTubeMapOutputFrame brings the map back.
 *
 * Input port 0: the surface mesh. Input port 1: its centerline (Radius optional).
 * Outputs: port 0 the mesh, port 1 the centerline (its Radius scaled too), each with everything
 * else passed on and field data Frame.Origin (3 components, input units), Frame.Exponent (the
 * power of 1000), Frame.UnitScale (1000^Exponent).
 * Parameters: CheckCenterlineUnits (on): refuse a centerline in other units than its mesh
 * before scaling (tubemap::CheckCenterlineUnits, as the one-step map).
 * Failure modes (vtkErrorMacro, empty outputs): no mesh or no centerline, a centerline in other
 * units. Progress at the end.
 */
#ifndef vtkTubeMapInputFrame_h
#define vtkTubeMapInputFrame_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapInputFrame : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapInputFrame, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetBooleanMacro(CheckCenterlineUnits);

  void SetCenterlineConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapInputFrame() : vtkTubeMapGlobalFilter(2, 2) {}
  ~vtkTubeMapInputFrame() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  bool CheckCenterlineUnits = true;
};

#endif
