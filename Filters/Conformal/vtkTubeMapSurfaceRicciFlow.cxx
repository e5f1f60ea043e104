// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceRicciFlow.h"

#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapRicciFlow.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapSurfaceRicciFlow);

vtkTubeMapSurfaceRicciFlow::vtkTubeMapSurfaceRicciFlow()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkTubeMapSurfaceRicciFlow::RequestData(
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
  vtkPolyData* disk = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* rect = vtkPolyData::GetData(outputVector, 1);
  try
  {
    const std::string what = "connect the sliced disk of vtkTubeMapSurfaceSlicing";
    const TriMesh mesh = ToTriMesh(disk);
    const std::vector<Index> loop = RequireIds(disk->GetFieldData(), BoundaryLoopName, what);
    const std::vector<Index> corners = RequireIds(disk->GetFieldData(), CornersName, what);
    RicciFlowResult r = RicciFlowToRectangle(mesh, loop, corners,
      MakeRicciOptions(this->Solver, this->Tolerance, this->MaxIterations), MakeProgress(this));
    out->ShallowCopy(disk);
    // Own field data: the figures must not land in the upstream disk's.
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(disk->GetFieldData());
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

void vtkTubeMapSurfaceRicciFlow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Solver: " << this->Solver << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
}
