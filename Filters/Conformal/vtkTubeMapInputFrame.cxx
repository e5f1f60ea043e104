// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapInputFrame.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapCenterlineFit.h"
#include "tubemapInputFrame.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapInputFrame, CheckCenterlineUnits);

namespace
{
using namespace tubemap;

// Every point of data in the frame (double precision), everything else passed on, own field
// data with the frame.
void ToFrame(vtkPolyData* in, vtkPolyData* out, const InputFrame& f)
{
  out->ShallowCopy(in);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(in->GetNumberOfPoints());
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    double p[3];
    in->GetPoint(i, p);
    const Vec3 q = PointToFrame(Vec3(p[0], p[1], p[2]), f);
    pts->SetPoint(i, q.x(), q.y(), q.z());
  }
  out->SetPoints(pts);
  vtkFieldData* fd = vtkbridge::OwnFieldData(out, in);
  vtkNew<vtkDoubleArray> origin;
  origin->SetName(FrameOriginName);
  origin->SetNumberOfComponents(3);
  origin->InsertNextTuple3(f.Origin.x(), f.Origin.y(), f.Origin.z());
  fd->RemoveArray(FrameOriginName);
  fd->AddArray(origin);
  vtkbridge::AddFigure(fd, FrameExponentName, static_cast<double>(f.Exponent));
  vtkbridge::AddFigure(fd, FrameUnitScaleName, ScaleBy(1.0, f.Exponent));
}
}

void vtkTubeMapInputFrame::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap::vtkbridge;
  vtkPolyData* meshOut = outputs[0];
  vtkPolyData* lineOut = outputs[1];
  vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = RequirePolyData(inputs, 1, "centerline");
  const TriMesh m = ToTriMesh(mesh);
  if (this->CheckCenterlineUnits)
  {
    // Before any scaling, as the one-step map: the mesh's factor would otherwise carry a
    // centerline in other units 1000 times too far.
    const std::string units = tubemap::CheckCenterlineUnits(m, ToPolyline3(centerline));
    if (!units.empty())
    {
      throw Error("centerline: " + units);
    }
  }
  const InputFrame f = ChooseInputFrame(m.Points);
  ToFrame(mesh, meshOut, f);
  ToFrame(centerline, lineOut, f);
  const std::vector<double> r = GetScalarArray(centerline->GetPointData(), ArrayNames::Radius,
    static_cast<Index>(centerline->GetNumberOfPoints()));
  if (!r.empty() && f.Exponent != 0)
  {
    std::vector<double> scaled;
    scaled.reserve(r.size());
    for (double x : r)
    {
      scaled.push_back(ScaleBy(x, f.Exponent));
    }
    AddScalarArray(lineOut->GetPointData(), ArrayNames::Radius, scaled);
  }
}
