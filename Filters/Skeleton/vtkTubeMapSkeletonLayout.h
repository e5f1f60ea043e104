// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonLayout
 * @brief The whole skeleton layout of paper section 3 with the paper's defaults: resample (1 mm),
 * project, lengthen, untangle, smooth, space, smooth.
 *
 * Input port 0: the 3D centerline (one polyline; Radius point array recommended, mm). Optional
 * input port 1: a data set with the view plane in its field data (ViewMode FromInput).
 * Outputs:
 * - port 0: the final 2D skeleton (z = 0) with ArcLength, OriginalIndex, Radius, Position3D.
 * - port 1: the resampled 3D centerline, point for point the same as port 0 (the slicing and
 *   boundary filters need both).
 * - port 2: the stages as polylines (cell data "Stage": 0 projected, 1 lengthened, 2 untangled,
 *   3 smoothed, 4 spaced, 5 final) for figures like the paper's Figures 3 and 5.
 * Field data (port 0): the view plane (ViewRight, ViewUp, ViewNormal) and Layout.Length3D,
 * Layout.Length2D (mm), Layout.IntersectionsProjected, Layout.IntersectionsBefore,
 * Layout.IntersectionsAfter (always 0), Layout.Iterations, Layout.Fallbacks, Layout.MinClearance,
 * Layout.ScaleFactor, Layout.Seconds.
 *
 * Parameters: ViewMode and vectors as vtkTubeMapSkeletonProjection; Spacing (1 mm); SpaceSections
 * (on); RestoreLength (on: rescale the final skeleton so its length equals the 3D length);
 * RibbonWidthFactor (1): the spacing leaves room for a boundary ribbon of half-width k r, k in
 * [1, pi] (tubemapRibbonWidth.h, tubemapSpacing.h; Layout.MinClearance is then in units of
 * k (r_i + r_j)); give vtkTubeMapBoundaryPlacement the same k. Outside [1, pi]: vtkErrorMacro,
 * empty outputs.
 */
#ifndef vtkTubeMapSkeletonLayout_h
#define vtkTubeMapSkeletonLayout_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapViewPlane.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonLayout : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonLayout, vtkTubeMapGlobalFilter);

  vtkTubeMapViewPlaneProperties();
  vtkTubeMapSetGetClampMacro(Spacing, double, 1e-6, 1e6);
  vtkTubeMapSetGetBooleanMacro(SpaceSections);
  vtkTubeMapSetGetBooleanMacro(RestoreLength);
  vtkTubeMapSetGetMacro(RibbonWidthFactor, double);

  void SetViewSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkTubeMapSkeletonLayout() : vtkTubeMapGlobalFilter(2, 3)
  {
    // Port 1: the optional view plane source (ViewMode FromInput).
    this->SetOptionalInputPort(1);
  }
  ~vtkTubeMapSkeletonLayout() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  vtkTubeMapViewPlaneMembers();
  double Spacing = 1.0;
  bool SpaceSections = true;
  bool RestoreLength = true;
  double RibbonWidthFactor = 1.0;
};

#endif
