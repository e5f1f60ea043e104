// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonRadius.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapSkeletonRadius.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonRadius, RadiusMethod, SmoothingIterations,
  SlabHalfWidth);

void vtkTubeMapSkeletonRadius::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* disk = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = RequireCenterline3D(inputs);
  if (!HasCorrespondence(disk))
  {
    throw Error("the disk on port 0 has no skeletal correspondence; connect "
                "vtkTubeMapSkeletalCorrespondence's output");
  }
  std::vector<Index> ids;
  const Polyline3 c3 = ToPolyline3(centerline, &ids);
  const SlicedSurface sliced = ToSlicedSurface(disk);
  const SkeletalCorrespondence corr =
    ToCorrespondence(disk, sliced, static_cast<Index>(c3.size()));
  ReportProgress(MakeProgress(this), 0.1);
  RadiusOptions ro;
  ro.Method = this->RadiusMethod == 1 ? RadiusOptions::Estimator::PaperCutPath
                                      : RadiusOptions::Estimator::SlabMedian;
  ro.SmoothingIterations = this->SmoothingIterations;
  ro.SlabHalfWidth = this->SlabHalfWidth;
  const SkeletonRadius radius = ComputeSkeletonRadius(sliced, corr, c3, ro);
  out->ShallowCopy(centerline);
  vtkFieldData* fd = OwnFieldData(out, centerline);
  // Per point id (the polyline may list its points in another order); a point off the
  // polyline gets NaN.
  std::vector<double> r(static_cast<size_t>(centerline->GetNumberOfPoints()), std::nan(""));
  for (size_t k = 0; k < ids.size() && k < radius.Radius.size(); ++k)
  {
    r[static_cast<size_t>(ids[k])] = radius.Radius[k];
  }
  AddScalarArray(out->GetPointData(), ArrayNames::EstimatedRadius, r);
  AddFigure(fd, "Radius.SampledPoints", static_cast<double>(radius.SampledPoints));
  AddFigure(fd, "Radius.InterpolatedPoints", static_cast<double>(radius.InterpolatedPoints));
  AddFigure(fd, "Radius.Method", static_cast<double>(this->RadiusMethod));
}
