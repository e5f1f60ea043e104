// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMapComposition
 * @brief f = phi2^-1 o h o phi1: the flattened mesh, the context preserving map without its
 * cameras (paper section 5.2).
 *
 * Runs tubemap::ComposeSurfaceMap (step 5 of tubemap::MapSurfaceToTarget): each surface
 * vertex's D1 position is located in D2' and mapped by its barycentric coordinates there into
 * S2's plane; boundary vertex k goes exactly to polygon vertex k; folds are repaired (local
 * kernel repair, then the untangling of growing patches) and counted; the conformal distortion
 * and area ratio are measured against the 3D surface.
 *
 * Input port 0: the surface with phi1 (output port 0 of vtkTubeMapSurfaceRicciFlow: 3D points
 * in mm, point data RectangleCoordinates, field data BoundaryLoop, RicciFlow.OrientationSign).
 * Input port 1: the deformed target (output port 0 of vtkTubeMapHarmonicRectangleMap: S2's
 * points, point data DeformedRectangleCoordinates, field data Target.PolygonVertices and its
 * flow's RicciFlow.OrientationSign).
 * Output: the map: the surface's triangles with points (x, y, 0) in mm (S2's plane); every
 * point, cell and field data array of port 0 passed on, plus point data Position3D (the 3D
 * position), cell data ConformalDistortion (sigma1 / sigma2, >= 1) and LogAreaRatio, field data
 * Composition.FoldedTrianglesBeforeRepair, .FoldedTriangles (after repair; 0 expected),
 * .RepairedVertices, .PointsOutside (located outside D2' by round-off), .OrientationSign
 * (expected orientation of the map's triangles), .FlippedTriangles, .DistortionMean (area
 * weighted), .DistortionMax. vtkTubeMapMapCameras adds the cameras.
 * Parameters: RepairFolds (on), FailOnFolds (off, as the one-step filter: a fold left is
 * counted and reported, never hidden; on: it is an error).
 * Failure modes (vtkErrorMacro, empty output): missing arrays or field data, sizes that do not
 * match (outputs of different pipelines), a vertex that cannot be located, folds left with
 * FailOnFolds. Progress at the start and end; an abort request before the composition leaves
 * an empty output.
 */
#ifndef vtkTubeMapMapComposition_h
#define vtkTubeMapMapComposition_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapMapComposition : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapMapComposition, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetBooleanMacro(RepairFolds);
  vtkTubeMapSetGetBooleanMacro(FailOnFolds);

  void SetTargetConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapMapComposition() : vtkTubeMapGlobalFilter(2) {}
  ~vtkTubeMapMapComposition() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  bool RepairFolds = true;
  bool FailOnFolds = false;
};

#endif
