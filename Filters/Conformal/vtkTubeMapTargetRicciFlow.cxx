// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapTargetRicciFlow.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapSurfaceToTarget.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapTargetRicciFlow);

void vtkTubeMapTargetRicciFlow::Flow(vtkPolyData* target, vtkPolyData* out, vtkPolyData* rect)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  Index n = 0;
  const TargetTriangulation t = ToTargetTriangulation(target, &n);
  const std::vector<Index> corners = RequireIds(target->GetFieldData(), CornersName,
    "the output of vtkTubeMapTargetTriangulation");
  RicciFlowResult r = RicciFlowOfTarget(t, n, corners,
    MakeRicciOptions(this->Solver, this->Tolerance, this->MaxIterations), MakeProgress(this));
  SetRicciFlowOutputs(target, r, out, rect);
}
