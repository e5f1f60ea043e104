// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapCameras.h"


#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapMapCameras.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapMapCameras);

void vtkTubeMapMapCameras::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  namespace names = ArrayNames;
  vtkPolyData* out = outputs[0];
  vtkPolyData* strip = outputs[1];
  vtkPolyData* map = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* skeleton = vtkPolyData::GetData(inputs[1]);
  vtkPolyData* polygon = vtkPolyData::GetData(inputs[2]);
  if (!skeleton || !polygon)
  {
    throw Error("the cameras need the skeleton (port 1: output port 2 of "
                "vtkTubeMapBoundaryPlacement) and the boundary polygon (port 2: its output "
                "port 1)");
  }
  const std::string what = "port 0: the output of vtkTubeMapMapComposition";
  const Index n = static_cast<Index>(map->GetNumberOfPoints());
  const Polyline2 d1 = GetPlanarArray(map->GetPointData(), names::RectangleCoordinates, n, what);
  const std::vector<Index> loop = RequireIds(map->GetFieldData(), BoundaryLoopName, what);
  const double width = RequireFigure(map->GetFieldData(), names::RicciWidth, what);
  const double height = RequireFigure(map->GetFieldData(), names::RicciHeight, what);

  const std::string skeletonWhat = "port 1: output port 2 of vtkTubeMapBoundaryPlacement";
  const Index ns = static_cast<Index>(skeleton->GetNumberOfPoints());
  const std::vector<double> radius =
    GetScalarArray(skeleton->GetPointData(), names::EstimatedRadius, ns);
  vtkDataArray* position = skeleton->GetPointData()->GetArray(names::Position3D);
  if (radius.empty() || !position || position->GetNumberOfTuples() != ns ||
    position->GetNumberOfComponents() != 3)
  {
    throw Error(std::string("the skeleton has no point arrays '") + names::EstimatedRadius +
      "' and '" + names::Position3D + "' (" + skeletonWhat + ")");
  }
  Polyline3 c3(static_cast<size_t>(ns));
  for (Index i = 0; i < ns; ++i)
  {
    c3[static_cast<size_t>(i)] = Vec3(position->GetComponent(i, 0), position->GetComponent(i, 1),
      position->GetComponent(i, 2));
  }

  // The correspondence of the loop's vertices, from the polygon (vertex k = loop[k]).
  const std::string polygonWhat = "port 2: output port 1 of vtkTubeMapBoundaryPlacement";
  const Index np = static_cast<Index>(polygon->GetNumberOfPoints());
  vtkDataArray* vertexId = polygon->GetPointData()->GetArray("VertexId");
  const std::vector<double> loopParameter =
    GetScalarArray(polygon->GetPointData(), names::SkeletonParameter, np);
  if (!vertexId || vertexId->GetNumberOfTuples() != np || loopParameter.empty())
  {
    throw Error(std::string("the boundary polygon has no point arrays 'VertexId' and '") +
      names::SkeletonParameter + "' (" + polygonWhat + ")");
  }
  if (np != static_cast<Index>(loop.size()))
  {
    throw Error("the boundary polygon has " + std::to_string(np) + " points but the map's "
      "boundary loop " + std::to_string(loop.size()) + " (connect outputs of the same pipeline)");
  }
  std::vector<double> parameter(static_cast<size_t>(n), 0.0); // only the loop's are read
  for (Index k = 0; k < np; ++k)
  {
    const Index v = static_cast<Index>(vertexId->GetComponent(k, 0));
    if (v != loop[static_cast<size_t>(k)])
    {
      throw Error("the boundary polygon's vertex " + std::to_string(k) + " is disk vertex " +
        std::to_string(v) + " but the map's boundary loop has " +
        std::to_string(loop[static_cast<size_t>(k)]) + " there (connect outputs of the same "
        "pipeline)");
    }
    parameter[static_cast<size_t>(v)] = loopParameter[static_cast<size_t>(k)];
  }
  const MapCameraStep step = ComputeMapCameraStep(d1, width, height, loop, parameter, c3, radius);

  out->ShallowCopy(map);
  vtkFieldData* fd = OwnFieldData(out, map);
  AddVectorArray(out->GetPointData(), names::CameraPosition, step.Cameras.Camera);
  AddScalarArray(out->GetPointData(), names::SkeletonParameter, step.Cameras.SkeletonParameter);
  AddFigure(out->GetFieldData(), names::CamerasStartSetback, step.Cameras.StartSetback);
  AddFigure(out->GetFieldData(), names::CamerasEndSetback, step.Cameras.EndSetback);
  strip->ShallowCopy(WithPlanarPoints(out, step.Straight));
}

void vtkTubeMapMapCameras::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
