// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMapDefects
 * @brief What is wrong with the map (Map.Valid and the defect list): the one-step map's last
 * check, as a step of the chain.
 *
 * Runs tubemap::FindMapDefects (tubemapMapDefects.h), the function the one-step map runs, on
 * the same inputs: the map's final positions and 3D surface, its camera parameter, and the
 * counts the stages verified (self-intersections of the 2D skeleton and of the boundary polygon,
 * folds left in the surface's rectangle D1 and in the deformed target D2'). A defective map is
 * passed on, marked, with a warning (as the one-step filter).
 *
 * Input port 0: the map (vtkTubeMapMapCameras' port 0, in the map's frame: before
 * vtkTubeMapOutputFrame): point data Position3D, SkeletonParameter; field data
 * RicciFlow.FoldedTriangles (phi1's). Input port 1: the 2D skeleton (vtkTubeMapSkeletonLayout
 * port 0; field data Layout.IntersectionsAfter). Input port 2: the boundary polygon
 * (vtkTubeMapBoundaryPlacement port 1). Input port 3: the deformed target D2'
 * (vtkTubeMapHarmonicRectangleMap port 0; field data Harmonic.Folds).
 * Output: the map, everything passed on, with field data Map.Valid (1 or 0), Map.Defects
 * (messages), Map.DefectKinds, Map.DefectCounts, Map.DefectArcLength (mm), equal to the one-step
 * map's. No parameters.
 * Failure modes (vtkErrorMacro, empty output): a missing input, array or figure, a map without
 * triangles. Progress at the end.
 */
#ifndef vtkTubeMapMapDefects_h
#define vtkTubeMapMapDefects_h

#include "tubemapFiltersModule.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapMapDefects : public vtkTubeMapGlobalFilter
{
public:
  static vtkTubeMapMapDefects* New();
  vtkTypeMacro(vtkTubeMapMapDefects, vtkTubeMapGlobalFilter);

  void SetSkeleton2DConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetBoundaryConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }
  void SetDeformedTargetConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(3, o); }

protected:
  vtkTubeMapMapDefects() : vtkTubeMapGlobalFilter(4) {}
  ~vtkTubeMapMapDefects() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;
};

#endif
