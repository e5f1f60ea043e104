// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletalCorrespondence.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapSkeletalCorrespondence);

vtkTubeMapSkeletalCorrespondence::vtkTubeMapSkeletalCorrespondence()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTubeMapSkeletalCorrespondence::RequestData(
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
  vtkPolyData* centerline = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  return RunRequest(this, { out }, [&]() {
    if (!centerline)
    {
      throw Error("no 3D centerline on input port 1 (port 1 of vtkTubeMapSkeletonLayout)");
    }
    const SlicedSurface sliced = ToSlicedSurface(disk);
    const Polyline3 c3 = ToPolyline3(centerline);
    ReportProgress(MakeProgress(this), 0.1);
    CorrespondenceOptions co;
    co.SmoothingIterations = this->SmoothingIterations;
    co.SmoothingSkeletonSegments = this->SmoothingSegments;
    const SkeletalCorrespondence corr = ComputeSkeletalCorrespondence(sliced, c3, co);
    out->ShallowCopy(disk);
    // Own field data: the figures must not land in the upstream disk's.
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(disk->GetFieldData());
    out->SetFieldData(fd);
    AddCorrespondence(out, corr, static_cast<Index>(c3.size()));
  });
}

void vtkTubeMapSkeletalCorrespondence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "SmoothingSegments: " << this->SmoothingSegments << "\n";
}
