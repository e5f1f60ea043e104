// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapCenterlineFit.h"


#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapCenterlineFit.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapCenterlineFit);

void vtkTubeMapCenterlineFit::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = vtkPolyData::GetData(inputs[1]);
  std::vector<Index> ids;
  const Polyline3 c = ToPolyline3(centerline, &ids);
  // The radius along the polyline's order (the points may be listed in another).
  const std::vector<double> byId = GetScalarArray(centerline->GetPointData(), ArrayNames::Radius,
    static_cast<Index>(centerline->GetNumberOfPoints()));
  std::vector<double> radius;
  for (size_t k = 0; k < ids.size() && !byId.empty(); ++k)
  {
    radius.push_back(byId[static_cast<size_t>(ids[k])]);
  }
  this->UpdateProgress(0.1);
  const FittedCenterline f = FitCenterlineToSurface(ToTriMesh(mesh), c, radius);
  if (f.Changed)
  {
    out->ShallowCopy(FromPolyline(f.Points));
    if (!f.Radius.empty())
    {
      AddScalarArray(out->GetPointData(), ArrayNames::Radius, f.Radius);
    }
  }
  else
  {
    out->ShallowCopy(centerline);
  }
  vtkFieldData* fd = OwnFieldData(out, centerline);
  const std::pair<const char*, double> figures[] = {
    { "CenterlineFit.InsideFraction", f.Fit.InsideFraction },
    { "CenterlineFit.Coverage", f.Fit.Coverage },
    { "CenterlineFit.TypicalRadius", f.Fit.TypicalRadius },
    { "CenterlineFit.TrimmedStart", f.Fit.TrimStart },
    { "CenterlineFit.TrimmedEnd", f.Fit.TrimEnd },
    { "CenterlineFit.SmoothingPasses", static_cast<double>(f.Smoothing.Passes) },
    { "CenterlineFit.Changed", f.Changed ? 1.0 : 0.0 },
  };
  for (const auto& x : figures)
  {
    AddFigure(out->GetFieldData(), x.first, x.second);
  }
}

void vtkTubeMapCenterlineFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
