// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapFlyThroughPath.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapFlyThrough.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <vector>

vtkStandardNewMacro(vtkTubeMapFlyThroughPath);

namespace
{
void FillPath(const tubemap::reading::CameraPath& path, vtkPolyData* out)
{
  using namespace tubemap;
  namespace names = ArrayNames;
  const vtkIdType n = static_cast<vtkIdType>(path.Frames.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  Polyline3 dir, up;
  std::vector<double> fov, arc, clearance;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const reading::CameraFrame& f = path.Frames[static_cast<size_t>(i)];
    points->SetPoint(i, f.Position.data());
    dir.push_back(f.Direction);
    up.push_back(f.Up);
    fov.push_back(f.FieldOfViewDegrees);
    arc.push_back(f.ArcLength);
    clearance.push_back(f.Clearance);
    lines->InsertCellPoint(i);
  }
  out->SetPoints(points);
  out->SetLines(lines);
  vtkbridge::AddVectorArray(out->GetPointData(), names::CameraDirection, dir);
  vtkbridge::AddVectorArray(out->GetPointData(), names::CameraUp, up);
  vtkbridge::AddScalarArray(out->GetPointData(), names::CameraFieldOfView, fov);
  vtkbridge::AddScalarArray(out->GetPointData(), names::ArcLength, arc);
  vtkbridge::AddScalarArray(out->GetPointData(), names::CameraClearance, clearance);
  vtkFieldData* fd = out->GetFieldData();
  vtkbridge::AddFigure(fd, names::FlyThroughAntegrade, path.Antegrade ? 1.0 : 0.0);
  vtkbridge::AddFigure(fd, names::FlyThroughMaxTurn, path.MaxTurnDegreesPerMM);
  vtkbridge::AddFigure(fd, names::FlyThroughMinClearance, path.MinClearance);
  vtkbridge::AddFigure(fd, names::FlyThroughClearanceViolations, static_cast<double>(path.ClearanceViolations));
  vtkbridge::AddFigure(fd, names::FlyThroughTrimmedFrames, static_cast<double>(path.TrimmedFrames));
}
}

vtkTubeMapFlyThroughPath::vtkTubeMapFlyThroughPath()
  : vtkTubeMapGlobalFilter(2, 2)
{
  // Port 1: the optional wall, for the clearance.
  this->SetOptionalInputPort(1, "vtkPolyData");
}

void vtkTubeMapFlyThroughPath::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  vtkPolyData* centerline = vtkPolyData::GetData(inputs[0]);
  if (!centerline)
  {
    throw Error("no centerline input");
  }
  const Polyline3 c = vtkbridge::ToPolyline3(centerline);
  TriMesh wall;
  vtkPolyData* wallData = vtkPolyData::GetData(inputs[1]);
  if (wallData)
  {
    wall = vtkbridge::ToTriMesh(wallData);
  }
  reading::FlyThroughOptions o;
  o.StepMM = this->Step;
  o.FieldOfViewDegrees = this->FieldOfView;
  o.MaxTurnDegreesPerMM = this->MaxTurn;
  o.LookAheadMM = this->LookAhead;
  o.MinClearanceMM = this->MinClearance;
  o.UpHint = Vec3(this->UpHint[0], this->UpHint[1], this->UpHint[2]);
  const reading::FlyThrough f = reading::ComputeFlyThrough(c, wallData ? &wall : nullptr, o);
  FillPath(f.Antegrade, outputs[AntegradePort]);
  FillPath(f.Retrograde, outputs[RetrogradePort]);
}

void vtkTubeMapFlyThroughPath::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  tubemap::vtkbridge::PrintProperties(os, indent, "Step FieldOfView MaxTurn LookAhead MinClearance",
    this->Step, this->FieldOfView, this->MaxTurn, this->LookAhead, this->MinClearance);
  os << indent << "UpHint: " << this->UpHint[0] << " " << this->UpHint[1] << " " << this->UpHint[2] << "\n";
}
