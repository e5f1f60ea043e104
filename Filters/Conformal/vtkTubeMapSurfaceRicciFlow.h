// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSurfaceRicciFlow
 * @brief phi1: the sliced surface S1 onto the rectangle D1 by discrete Ricci flow (paper
 * section 5.1, Figure 9).
 *
 * Runs tubemap::RicciFlowToRectangle, the first step of tubemap::MapSurfaceToTarget (the
 * one-step vtkTubeMapContextPreservingMap runs the same function with the same defaults).
 *
 * Input port 0: the sliced disk S1, the output of vtkTubeMapSurfaceSlicing (or the disk output
 * of vtkTubeMapBoundaryPlacement, but then a change of the boundary's parameters re-runs this,
 * the most expensive step): triangles (mm) with field data BoundaryLoop (disk vertex ids, loop
 * order) and Corners (the four corner vertex ids in loop order).
 * Outputs:
 * - port 0: the input disk, everything passed on, plus point data RectangleCoordinates
 *   (phi1(v) = (x, y, 0) in [0, W] x [0, H], mm; x runs along the tube) and field data
 *   RicciFlow.Width, .Height (mm), .Modulus (H / W), .Iterations, .Residual (max |K - target|,
 *   radians), .OrientationSign (+1: triangles counter-clockwise in D1), .FoldedTriangles,
 *   .FoldedTrianglesBeforeRepair, .Seconds.
 * - port 1: D1 itself, for viewing: the disk with its points at (x, y, 0) of phi1.
 * Parameters (vtkTubeMapRicciFlowFilter's): Solver ("default": CHOLMOD when built with it, else
 * Eigen's LDLT; an unknown name is an error listing the available ones), Tolerance (1e-9
 * radians), MaxIterations (200 Newton iterations).
 * Failure modes (vtkErrorMacro, empty outputs): an input that is not a sliced disk (missing
 * BoundaryLoop or Corners, not a disk, corners not on the loop in order), non-finite
 * coordinates, no convergence (named with the residual). UpdateProgress during the flow; an
 * abort leaves empty outputs. Units: the input's (the flow's tolerances assume mm; the
 * one-step filter brings other units to mm first, in a chain vtkTubeMapInputFrame does).
 */
#ifndef vtkTubeMapSurfaceRicciFlow_h
#define vtkTubeMapSurfaceRicciFlow_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapRicciFlowFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSurfaceRicciFlow : public vtkTubeMapRicciFlowFilter
{
public:
  static vtkTubeMapSurfaceRicciFlow* New();
  vtkTypeMacro(vtkTubeMapSurfaceRicciFlow, vtkTubeMapRicciFlowFilter);

protected:
  vtkTubeMapSurfaceRicciFlow() = default;
  ~vtkTubeMapSurfaceRicciFlow() override = default;
  void Flow(vtkPolyData* input, vtkPolyData* out, vtkPolyData* rectangle) override;
};

#endif
