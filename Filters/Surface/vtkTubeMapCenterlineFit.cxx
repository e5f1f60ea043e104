// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapCenterlineFit.h"

#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"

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

vtkTubeMapCenterlineFit::vtkTubeMapCenterlineFit()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTubeMapCenterlineFit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  tubemap::vtkbridge::ParallelInputs parallel(this, inputVector, outputVector);
  if (!parallel.ComputesHere())
  {
    return 1;
  }
  inputVector = parallel.Inputs();
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* centerline = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  try
  {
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
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(centerline->GetFieldData());
    out->SetFieldData(fd);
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
  catch (const Aborted&)
  {
    out->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    out->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTubeMapCenterlineFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
