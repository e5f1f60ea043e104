// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapWallCoverage.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPrintProperties.h"
#include "vtkTubeMapReadingBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapWallCoverage.h"

#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkCellData.h>

#include <vector>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapWallCoverage, ViewDistance, MinPatchArea);

vtkTubeMapWallCoverage::vtkTubeMapWallCoverage()
  : vtkTubeMapGlobalFilter(3, 2)
{
  // Port 2: the optional retrograde path.
  this->SetOptionalInputPort(2, "vtkPolyData");
}

void vtkTubeMapWallCoverage::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  namespace names = ArrayNames;
  vtkPolyData* wallData = vtkPolyData::GetData(inputs[0]);
  if (!wallData || wallData->GetNumberOfPoints() == 0)
  {
    throw Error("coverage: the wall input (port 0) is empty");
  }
  // A map is read at its 3D positions; the triangles are the map's (one wall face a map face).
  TriMesh wall = vtkbridge::ToTriMesh(wallData);
  // The result is per triangle; only a wall of triangles keeps its cells one for one.
  if (static_cast<size_t>(wallData->GetNumberOfCells()) != wall.Triangles.size())
  {
    throw Error("coverage: the wall has cells other than triangles (triangulate it first)");
  }
  if (vtkDataArray* p3 = wallData->GetPointData()->GetArray(names::Position3D))
  {
    if (p3->GetNumberOfComponents() != 3 || p3->GetNumberOfTuples() != wallData->GetNumberOfPoints())
    {
      throw Error(std::string("coverage: the wall's ") + names::Position3D +
        " array is not one 3D point per point");
    }
    for (vtkIdType i = 0; i < p3->GetNumberOfTuples(); ++i)
    {
      p3->GetTuple(i, wall.Points[static_cast<size_t>(i)].data());
    }
  }
  std::vector<Index> identity;
  if (vtkDataArray* o = wallData->GetPointData()->GetArray(names::OriginalVertexId))
  {
    if (o->GetNumberOfTuples() == wallData->GetNumberOfPoints() && o->GetNumberOfComponents() == 1)
    {
      identity.reserve(static_cast<size_t>(o->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
      {
        identity.push_back(static_cast<Index>(o->GetComponent(i, 0)));
      }
    }
  }
  const reading::CameraPath ante =
    vtkbridge::ToCameraPath(vtkPolyData::GetData(inputs[1]), true, "antegrade path (port 1)");
  const reading::CameraPath retro = vtkbridge::ToCameraPath(
    vtkPolyData::GetData(inputs[2]), false, "retrograde path (port 2)");
  if (ante.Frames.empty())
  {
    throw Error("coverage: the antegrade path (port 1) has no camera");
  }
  reading::CoverageOptions o;
  o.ViewDistanceMM = this->ViewDistance;
  o.MinPatchAreaMM2 = this->MinPatchArea;
  const reading::CoverageResult r = reading::ComputeWallCoverage(wall, ante, retro, o, identity);
  this->UpdateProgress(0.9);

  vtkPolyData* out = outputs[0];
  out->ShallowCopy(wallData);
  vtkbridge::AddCoverageArrays(out->GetCellData(), r);
  vtkFieldData* fd = out->GetFieldData();
  vtkbridge::AddFigure(fd, names::CoverageAntegrade, r.FractionAntegrade);
  vtkbridge::AddFigure(fd, names::CoverageRetrograde, r.FractionRetrograde);
  vtkbridge::AddFigure(fd, names::CoverageEither, r.FractionEither);
  vtkbridge::AddFigure(fd, names::CoverageBothDirections, r.FractionBoth);
  vtkbridge::AddFigure(fd, names::CoverageUnseenPatches, static_cast<double>(r.Patches.size()));
  // A map's own points are its (u, v, 0) positions: the patches' MapPosition.
  vtkbridge::PatchesToPolyData(r, wall,
    wallData->GetPointData()->GetArray(names::Position3D) ? wallData->GetPoints() : nullptr, outputs[1]);
}
