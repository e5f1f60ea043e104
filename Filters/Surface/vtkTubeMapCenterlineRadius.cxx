// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapCenterlineRadius.h"

#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapMapBoundary.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapCenterlineRadius, KeepGivenRadius);

void vtkTubeMapCenterlineRadius::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = RequirePolyData(inputs, 1, "centerline");
  std::vector<Index> ids;
  const Polyline3 c = ToPolyline3(centerline, &ids);
  const bool given = !GetScalarArray(centerline->GetPointData(), ArrayNames::Radius,
    static_cast<Index>(centerline->GetNumberOfPoints())).empty();
  out->ShallowCopy(centerline);
  vtkFieldData* fd = OwnFieldData(out, centerline);
  const bool measure = !(given && this->KeepGivenRadius);
  if (measure)
  {
    const std::vector<double> measured =
      MeasureCenterlineRadius(ToTriMesh(mesh), c, {}, MakeProgress(this));
    // Per point id (the polyline may list its points in another order); a point off the
    // polyline gets NaN.
    std::vector<double> r(static_cast<size_t>(centerline->GetNumberOfPoints()), std::nan(""));
    for (size_t k = 0; k < ids.size() && k < measured.size(); ++k)
    {
      r[static_cast<size_t>(ids[k])] = measured[k];
    }
    AddScalarArray(out->GetPointData(), ArrayNames::Radius, r);
  }
  AddFigure(out->GetFieldData(), "CenterlineRadius.Measured", measure ? 1.0 : 0.0);
}
