// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceRicciFlow.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapRicciFlow.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapSurfaceRicciFlow);

void vtkTubeMapSurfaceRicciFlow::Flow(vtkPolyData* disk, vtkPolyData* out, vtkPolyData* rect)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  const std::string what = "connect the sliced disk of vtkTubeMapSurfaceSlicing";
  const TriMesh mesh = ToTriMesh(disk);
  const std::vector<Index> loop = RequireIds(disk->GetFieldData(), BoundaryLoopName, what);
  const std::vector<Index> corners = RequireIds(disk->GetFieldData(), CornersName, what);
  RicciFlowResult r = RicciFlowToRectangle(mesh, loop, corners,
    MakeRicciOptions(this->Solver, this->Tolerance, this->MaxIterations), MakeProgress(this));
  SetRicciFlowOutputs(disk, r, out, rect);
}
