// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapHarmonicRectangleMap
 * @brief h: the harmonic map between the two rectangles, S2's mesh moved from D2 onto D1 (the
 * paper's D2', section 5.2).
 *
 * Runs tubemap::DeformTargetOntoRectangle (step 4 of tubemap::MapSurfaceToTarget): mean-value
 * weights computed on D2 (positive, so by Floater's theorem a bijection onto the convex D1),
 * Dirichlet boundary from the boundary correspondence: polygon vertex k goes to phi1 of the
 * surface's boundary vertex k, each boundary Steiner point to its parameter on that edge's D1
 * segment.
 *
 * Input port 0: the target with phi2 (output port 0 of vtkTubeMapTargetRicciFlow: point data
 * RectangleCoordinates, field data RicciFlow.OrientationSign, Target.PolygonVertices,
 * BoundaryLoop, Target.BoundarySteiner*). Input port 1: the surface with phi1 (output port 0 of
 * vtkTubeMapSurfaceRicciFlow: point data RectangleCoordinates, field data BoundaryLoop).
 * Outputs:
 * - port 0: the target, everything passed on, plus point data DeformedRectangleCoordinates
 *   (D2', (x, y, 0), inside D1) and field data Harmonic.DeformedTargetFolds (folded triangles
 *   of D2' left after a local repair; 0 expected).
 * - port 1: D2' itself, for viewing (the target with its points at D2').
 * No parameters (the general sparse solver is Eigen's LU).
 * Failure modes (vtkErrorMacro, empty outputs): missing arrays, a surface loop whose size is not
 * the target polygon's (connect the same pipeline's outputs), a split edge whose ends phi1 did
 * not put on one side of D1. Progress at the start and end; an abort request before the solve
 * leaves empty outputs.
 */
#ifndef vtkTubeMapHarmonicRectangleMap_h
#define vtkTubeMapHarmonicRectangleMap_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapHarmonicRectangleMap : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapHarmonicRectangleMap, vtkTubeMapGlobalFilter);

  void SetSurfaceConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapHarmonicRectangleMap() : vtkTubeMapGlobalFilter(2, 2) {}
  ~vtkTubeMapHarmonicRectangleMap() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;
};

#endif
