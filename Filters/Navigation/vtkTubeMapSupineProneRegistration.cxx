// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSupineProneRegistration.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapSupineProneRegistration.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSupineProneRegistration, LowConfidence);

namespace
{
using namespace tubemap;

vtkPolyData* RequiredInput(vtkInformationVector** inputs, int port, const char* what)
{
  vtkPolyData* d = inputs[port]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputs[port])
    : nullptr;
  if (!d || d->GetNumberOfPoints() == 0)
  {
    throw Error(std::string("registration: the ") + what + " input (port " +
      std::to_string(port) + ") is empty");
  }
  return d;
}

vtkSmartPointer<vtkDoubleArray> VectorArray(const char* name, const Polyline3& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    a->SetTuple(static_cast<vtkIdType>(i), v[i].data());
  }
  return a;
}
}

vtkTubeMapSupineProneRegistration::vtkTubeMapSupineProneRegistration()
  : vtkTubeMapGlobalFilter(5, 2)
{
}

int vtkTubeMapSupineProneRegistration::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 4)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkTubeMapSupineProneRegistration::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  namespace names = tubemap::ArrayNames;
  this->LowConfidence = false;
  vtkPolyData* supineSurface = RequiredInput(inputs, 0, "supine surface");
  vtkPolyData* supineLine = RequiredInput(inputs, 1, "supine centerline");
  vtkPolyData* proneSurface = RequiredInput(inputs, 2, "prone surface");
  vtkPolyData* proneLine = RequiredInput(inputs, 3, "prone centerline");
  const Polyline3 supineWall = vtkbridge::PointsOf(supineSurface);
  const SupineProneRegistration reg(vtkbridge::ToPolyline3(supineLine), supineWall,
    vtkbridge::ToPolyline3(proneLine), vtkbridge::PointsOf(proneSurface));
  this->UpdateProgress(0.5);

  Polyline3 predicted(supineWall.size());
  for (std::size_t i = 0; i < supineWall.size(); ++i)
  {
    predicted[i] = reg.Predict(supineWall[i]);
  }
  vtkPolyData* out = outputs[0];
  out->ShallowCopy(supineSurface);
  out->GetPointData()->AddArray(VectorArray(names::ProneRegisteredPosition, predicted));
  const RegistrationQuality& q = reg.Quality();
  vtkFieldData* fd = out->GetFieldData();
  vtkbridge::AddFigure(fd, names::RegistrationFoldRadiusCost, q.FoldCost + q.RadiusCost);
  vtkbridge::AddFigure(fd, names::RegistrationWarpingCost, q.PathCost);
  vtkbridge::AddFigure(fd, names::RegistrationFoldCorrelation, q.ProfileCorrelation);
  vtkbridge::AddFigure(fd, names::RegistrationAngularCorrelation, q.AngularCorrelation);
  vtkbridge::AddFigure(fd, names::RegistrationLengthRatio, q.LengthRatio);
  vtkbridge::AddFigure(fd, names::RegistrationLowConfidence, q.LowConfidence ? 1.0 : 0.0);
  vtkbridge::AddFigure(fd, names::RegistrationSeconds, reg.Seconds());
  this->LowConfidence = q.LowConfidence;
  if (q.LowConfidence)
  {
    vtkWarningMacro("low-confidence registration: " << q.Reason);
  }

  vtkPointSet* points = inputs[4]->GetNumberOfInformationObjects() > 0
    ? vtkPointSet::GetData(inputs[4])
    : nullptr;
  if (points && points->GetNumberOfPoints() > 0)
  {
    const Polyline3 supine = vtkbridge::PointsOf(points);
    Polyline3 moved(supine.size());
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts;
    for (std::size_t i = 0; i < supine.size(); ++i)
    {
      moved[i] = reg.Predict(supine[i]);
      const vtkIdType id = pts->InsertNextPoint(moved[i].data());
      verts->InsertNextCell(1, &id);
    }
    vtkPolyData* po = outputs[1];
    po->SetPoints(pts);
    po->SetVerts(verts);
    po->GetPointData()->PassData(points->GetPointData());
    po->GetPointData()->AddArray(VectorArray(names::SupinePosition, supine));
  }
}

