// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapCameras.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapMapCameras.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapMapCameras);

vtkTubeMapMapCameras::vtkTubeMapMapCameras()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

int vtkTubeMapMapCameras::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  namespace names = ArrayNames;
  vtkPolyData* map = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* centerline = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* skeleton = vtkPolyData::GetData(inputVector[2]);
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* strip = vtkPolyData::GetData(outputVector, 1);
  try
  {
    if (!centerline || !skeleton)
    {
      throw Error("the cameras need the resampled 3D centerline (port 1: output port 1 of "
                  "vtkTubeMapSkeletonLayout) and the measured radius (port 2: output port 2 of "
                  "vtkTubeMapBoundaryPlacement)");
    }
    const std::string what = "port 0: the output of vtkTubeMapMapComposition";
    const Index n = static_cast<Index>(map->GetNumberOfPoints());
    const Polyline2 d1 = GetPlanarArray(map->GetPointData(), names::RectangleCoordinates, n, what);
    const std::vector<double> parameter =
      GetScalarArray(map->GetPointData(), names::SkeletonParameter, n);
    if (parameter.empty())
    {
      throw Error(std::string("the map has no point array '") + names::SkeletonParameter +
        "' (the correspondence of vtkTubeMapBoundaryPlacement; " + what + ")");
    }
    const std::vector<Index> loop = RequireIds(map->GetFieldData(), BoundaryLoopName, what);
    const double width = RequireFigure(map->GetFieldData(), names::RicciWidth, what);
    const double height = RequireFigure(map->GetFieldData(), names::RicciHeight, what);
    const Polyline3 c3 = ToPolyline3(centerline);
    const std::vector<double> radius = GetScalarArray(skeleton->GetPointData(),
      names::EstimatedRadius, static_cast<Index>(skeleton->GetNumberOfPoints()));
    if (radius.empty())
    {
      throw Error(std::string("port 2 has no point array '") + names::EstimatedRadius +
        "' (connect output port 2 of vtkTubeMapBoundaryPlacement)");
    }
    const MapCameraStep step = ComputeMapCameraStep(d1, width, height, loop, parameter, c3, radius);

    out->ShallowCopy(map);
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(map->GetFieldData());
    out->SetFieldData(fd);
    AddVectorArray(out->GetPointData(), names::CameraPosition, step.Cameras.Camera);
    AddScalarArray(out->GetPointData(), names::SkeletonParameter, step.Cameras.SkeletonParameter);
    AddFigure(out->GetFieldData(), names::CamerasStartSetback, step.Cameras.StartSetback);
    AddFigure(out->GetFieldData(), names::CamerasEndSetback, step.Cameras.EndSetback);
    strip->ShallowCopy(WithPlanarPoints(out, step.Straight));
  }
  catch (const Aborted&)
  {
    out->Initialize();
    strip->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    out->Initialize();
    strip->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTubeMapMapCameras::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
