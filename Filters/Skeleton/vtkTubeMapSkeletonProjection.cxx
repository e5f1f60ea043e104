// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonProjection.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapAutoView.h"
#include "tubemapProjection.h"

#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonProjection, ViewMode, Right, Up, ViewDirection);

vtkTubeMapSkeletonProjection::vtkTubeMapSkeletonProjection()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTubeMapSkeletonProjection::FillInputPortInformation(int port, vtkInformation* info)
{
  // Port 1: the optional view plane source (ViewMode FromInput).
  return port == 1 ? tubemap::vtkbridge::FillOptionalInputPort(info)
                   : this->Superclass::FillInputPortInformation(port, info);
}

void vtkTubeMapSkeletonProjection::Execute(
  vtkPolyData* input, vtkPolyData* output, vtkInformationVector** inputVector)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  const Skeleton3 skeleton = ToSkeleton3(input);
  ViewPlane plane;
  AutoViewResult autoView;
  SkeletonLayoutOptions view;
  SetLayoutView({ this->ViewMode, this->Right, this->Up, this->ViewDirection, this->UpHint },
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(inputVector[1], 0)
                                                       : nullptr,
    "input port 1", view);
  if (view.View == ViewMode::Automatic)
  {
    autoView = FindBestViewPlane(skeleton, view.Auto, MakeProgress(this));
    plane = autoView.Plane;
  }
  else
  {
    plane = FixedViewPlane(view);
  }
  const Skeleton2 projected = Project(skeleton, plane);
  output->ShallowCopy(FromSkeleton(projected));
  AddVectorArray(output->GetPointData(), ArrayNames::Position3D, skeleton.Points);
  PassFieldData(input, output);
  AddViewPlane(output->GetFieldData(), plane);
  if (this->ViewMode == Automatic)
  {
    AddFigure(output->GetFieldData(), "Projection.Intersections",
      static_cast<double>(autoView.Score.Intersections));
    AddFigure(output->GetFieldData(), "Projection.Overlap", autoView.Score.Overlap);
  }
}
