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
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  return RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
    vtkPolyData* centerline = vtkPolyData::GetData(inputs[1]);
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
