// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapCenterlineRadius
 * @brief The lumen radius measured on the surface along a centerline that has none (paper
 * section 4.3), for the skeleton layout's spacing step (3.4).
 *
 * A centerline without a radius (a GCA midline JSON) cannot be spaced: the spacing keeps
 * sections r_i + r_j apart. The one-step vtkTubeMapContextPreservingMap then measures the
 * radius along the centerline's own points with tubemap::MeasureCenterlineRadius (slice,
 * correspondence, radius); this filter runs the same function, so a chain of step filters
 * computes the same map.
 *
 * Input port 0: the closed genus-0 mesh (vtkTubeMapTopologyRepair's output, mm). Input port 1:
 * the centerline (one polyline in the same frame).
 * Output: the centerline, everything passed on, with point data Radius (mm, one per point):
 * the input's own when it has one and KeepGivenRadius is on (the default, as the one-step
 * filter), else the measured one. Field data: CenterlineRadius.Measured (1 when measured).
 * Parameters: KeepGivenRadius (on).
 * Failure modes (vtkErrorMacro, empty output): no centerline, a mesh that is not closed genus 0,
 * a centerline far from the surface, and what slicing and the correspondence refuse. Progress
 * during the slicing; an abort leaves an empty output.
 */
#ifndef vtkTubeMapCenterlineRadius_h
#define vtkTubeMapCenterlineRadius_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapCenterlineRadius : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapCenterlineRadius, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetBooleanMacro(KeepGivenRadius);

  void SetCenterlineConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapCenterlineRadius() : vtkTubeMapGlobalFilter(2) {}
  ~vtkTubeMapCenterlineRadius() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  bool KeepGivenRadius = true;
};

#endif
