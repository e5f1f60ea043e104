// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceSlicing.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapSurfaceSlicing);

vtkTubeMapSurfaceSlicing::vtkTubeMapSurfaceSlicing()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTubeMapSurfaceSlicing::RequestData(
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
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* centerline = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return RunRequest(this, { output }, [&]() {
    if (!centerline)
    {
      throw Error("no centerline on input port 1");
    }
    SlicingOptions options;
    options.Target = this->TargetFarthest ? SlicingOptions::TargetRule::FarthestFromSource
                                          : SlicingOptions::TargetRule::NearestToLastPoint;
    const SlicedSurface s =
      SliceSurface(ToTriMesh(mesh), ToPolyline3(centerline), options, MakeProgress(this));
    output->ShallowCopy(FromSlicedSurface(s));
  }, false);
}

void vtkTubeMapSurfaceSlicing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetFarthest: " << this->TargetFarthest << "\n";
}
