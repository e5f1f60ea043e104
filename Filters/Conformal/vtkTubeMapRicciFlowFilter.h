// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapRicciFlowFilter
 * @brief Abstract base of the two Ricci-flow steps (vtkTubeMapSurfaceRicciFlow: phi1 of the
 * sliced surface, vtkTubeMapTargetRicciFlow: phi2 of the target triangulation): their shared
 * parameters and outputs.
 *
 * Outputs: port 0 the input with point data RectangleCoordinates and the RicciFlow.* figures in
 * field data; port 1 the same mesh at its rectangle positions (see the subclasses).
 * Parameters: Solver ("default": CHOLMOD when built with it, else Eigen's LDLT; see
 * tubemapSparseSolver.h; an unknown name is an error listing the available ones), Tolerance
 * (1e-9 radians), MaxIterations (200 Newton iterations).
 * Subclasses implement Flow(); errors and aborts are handled here (empty outputs).
 */
#ifndef vtkTubeMapRicciFlowFilter_h
#define vtkTubeMapRicciFlowFilter_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class TUBEMAPFILTERS_EXPORT vtkTubeMapRicciFlowFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAbstractMacro(vtkTubeMapRicciFlowFilter, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetStringMacro(Solver);
  vtkTubeMapSetGetClampMacro(Tolerance, double, 1e-14, 1.0);
  vtkTubeMapSetGetClampMacro(MaxIterations, int, 1, 100000);

protected:
  vtkTubeMapRicciFlowFilter();
  ~vtkTubeMapRicciFlowFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  // Runs the flow on `input` and fills both outputs; throws tubemap::Error naming the problem.
  virtual void Flow(vtkPolyData* input, vtkPolyData* out, vtkPolyData* rectangle) = 0;

  std::string Solver = "default";
  double Tolerance = 1e-9;
  int MaxIterations = 200;

private:
  // Deleted here, so for every subclass too.
  vtkTubeMapRicciFlowFilter(const vtkTubeMapRicciFlowFilter&) = delete;
  void operator=(const vtkTubeMapRicciFlowFilter&) = delete;
};

#endif
