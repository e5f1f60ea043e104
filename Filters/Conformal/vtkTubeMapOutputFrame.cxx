// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapOutputFrame.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapInputFrame.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapOutputFrame);

void vtkTubeMapOutputFrame::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* map = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* frameSource = vtkPolyData::GetData(inputs[1]);
  vtkPolyData* skeleton = inputs[2]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputs[2]) : nullptr;
  vtkDataArray* origin =
    frameSource ? frameSource->GetFieldData()->GetArray(FrameOriginName) : nullptr;
  if (!map || !origin || origin->GetNumberOfComponents() != 3 ||
    !frameSource->GetFieldData()->GetArray(FrameExponentName))
  {
    throw Error("no frame on input port 1: connect an output of vtkTubeMapInputFrame");
  }
  InputFrame f;
  f.Origin =
    Vec3(origin->GetComponent(0, 0), origin->GetComponent(0, 1), origin->GetComponent(0, 2));
  f.Exponent = static_cast<int>(GetFigure(frameSource->GetFieldData(), FrameExponentName));
  ViewPlane plane;
  if (f.Translated() && !(skeleton && GetViewPlane(skeleton->GetFieldData(), plane)))
  {
    throw Error("the frame is translated: the view plane is needed; connect port 0 of "
                "vtkTubeMapSkeletonLayout to input port 2");
  }
  out->ShallowCopy(map);
  if (f.Identity())
  {
    return;
  }
  const vtkIdType n = map->GetNumberOfPoints();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    map->GetPoint(i, p);
    const Vec2 q = PlanarPointFromFrame(Vec2(p[0], p[1]), f, plane.Right, plane.Up);
    pts->SetPoint(i, q.x(), q.y(), p[2]);
  }
  out->SetPoints(pts);
  vtkPointData* pd = map->GetPointData();
  for (const char* name : { ArrayNames::Position3D, ArrayNames::CameraPosition })
  {
    vtkDataArray* a = pd->GetArray(name);
    if (!a || a->GetNumberOfComponents() != 3)
    {
      continue;
    }
    Polyline3 v(static_cast<size_t>(a->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      const Vec3 q(a->GetComponent(i, 0), a->GetComponent(i, 1), a->GetComponent(i, 2));
      v[static_cast<size_t>(i)] = PointFromFrame(q, f);
    }
    AddVectorArray(out->GetPointData(), name, v);
  }
  InputFrame scaleOnly;
  scaleOnly.Exponent = f.Exponent;
  if (vtkDataArray* a = pd->GetArray(ArrayNames::RectangleCoordinates))
  {
    Polyline3 v(static_cast<size_t>(a->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      const Vec3 q(a->GetComponent(i, 0), a->GetComponent(i, 1),
        a->GetNumberOfComponents() > 2 ? a->GetComponent(i, 2) : 0.0);
      v[static_cast<size_t>(i)] = PointFromFrame(q, scaleOnly);
    }
    AddVectorArray(out->GetPointData(), ArrayNames::RectangleCoordinates, v);
  }
  std::vector<double> s = GetScalarArray(pd, ArrayNames::SkeletonParameter, n);
  for (double& x : s)
  {
    x = ScaleBy(x, -f.Exponent);
  }
  if (!s.empty())
  {
    AddScalarArray(out->GetPointData(), ArrayNames::SkeletonParameter, s);
  }
}
