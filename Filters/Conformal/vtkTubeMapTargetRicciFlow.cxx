// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapTargetRicciFlow.h"

#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapSurfaceToTarget.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapTargetRicciFlow);

vtkTubeMapTargetRicciFlow::vtkTubeMapTargetRicciFlow()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkTubeMapTargetRicciFlow::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  tubemap::vtkbridge::ParallelInputs parallel(this, inputVector, outputVector);
  if (!parallel.ComputesHere())
  {
    return 1;
  }
  inputVector = parallel.Inputs();
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* target = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* rect = vtkPolyData::GetData(outputVector, 1);
  try
  {
    Index n = 0;
    const TargetTriangulation t = ToTargetTriangulation(target, &n);
    const std::vector<Index> corners = RequireIds(target->GetFieldData(), CornersName,
      "the output of vtkTubeMapTargetTriangulation");
    RicciFlowResult r = RicciFlowOfTarget(t, n, corners,
      MakeRicciOptions(this->Solver, this->Tolerance, this->MaxIterations), MakeProgress(this));
    out->ShallowCopy(target);
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(target->GetFieldData());
    out->SetFieldData(fd);
    AddPlanarArray(out->GetPointData(), ArrayNames::RectangleCoordinates, r.UV);
    AddRicciFigures(out->GetFieldData(), r);
    rect->ShallowCopy(WithPlanarPoints(out, r.UV));
  }
  catch (const Aborted&)
  {
    out->Initialize();
    rect->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    out->Initialize();
    rect->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTubeMapTargetRicciFlow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Solver: " << this->Solver << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
}
