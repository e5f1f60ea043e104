// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapTargetRicciFlow
 * @brief phi2: the target triangulation S2 onto its rectangle D2 by discrete Ricci flow (paper
 * section 5.2).
 *
 * Runs tubemap::RicciFlowOfTarget (step 3 of tubemap::MapSurfaceToTarget, the one-step filter's
 * code): the target's boundary loop is checked to run through the polygon vertices in order,
 * and its corners are the polygon positions of the surface's corners, so side s of D2
 * corresponds to side s of D1.
 *
 * Input port 0: the output of vtkTubeMapTargetTriangulation (field data BoundaryLoop, Corners,
 * Target.PolygonVertices, Target.BoundarySteiner*).
 * Outputs:
 * - port 0: the target, everything passed on, plus point data RectangleCoordinates (phi2,
 *   (x, y, 0) in [0, W2] x [0, H2], mm) and the RicciFlow.* field data of
 *   vtkTubeMapSurfaceRicciFlow (of this flow).
 * - port 1: D2 itself, for viewing (the target with its points at phi2).
 * Parameters: Solver ("default"), Tolerance (1e-9 radians), MaxIterations (200), as
 * vtkTubeMapSurfaceRicciFlow.
 * Failure modes (vtkErrorMacro, empty outputs): an input that is not a target triangulation
 * (missing field data, a boundary loop out of order), no convergence. Progress during the flow;
 * an abort leaves empty outputs.
 */
#ifndef vtkTubeMapTargetRicciFlow_h
#define vtkTubeMapTargetRicciFlow_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapRicciFlowFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapTargetRicciFlow : public vtkTubeMapRicciFlowFilter
{
public:
  static vtkTubeMapTargetRicciFlow* New();
  vtkTypeMacro(vtkTubeMapTargetRicciFlow, vtkTubeMapRicciFlowFilter);

protected:
  vtkTubeMapTargetRicciFlow() = default;
  ~vtkTubeMapTargetRicciFlow() override = default;
  void Flow(vtkPolyData* input, vtkPolyData* out, vtkPolyData* rectangle) override;
};

#endif
