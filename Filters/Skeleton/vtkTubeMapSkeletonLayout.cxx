// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonLayout.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapProjection.h"
#include "tubemapSkeletonLayout.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonLayout, ViewMode, Spacing, SpaceSections,
  RestoreLength, RibbonWidthFactor);

void vtkTubeMapSkeletonLayout::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out2D = outputs[0];
  vtkPolyData* out3D = outputs[1];
  vtkPolyData* stages = outputs[2];
  vtkPolyData* input = vtkPolyData::GetData(inputs[0]);
  const Skeleton3 input3 = ToSkeleton3(input);
  SkeletonLayoutOptions options;
  options.ResampleSpacing = this->Spacing;
  options.RestoreLength = this->RestoreLength;
  options.Spacing.RibbonWidthFactor = this->RibbonWidthFactor;
  options.KeepStages = true;
  SetLayoutView({ this->ViewMode, this->Right, this->Up, this->ViewDirection, this->UpHint },
    inputs[1]->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(inputs[1], 0)
                                                       : nullptr,
    "input port 1", options);
  if (!this->SpaceSections)
  {
    options.Spacing.MaxPasses = 0;
  }
  const SkeletonLayoutResult r =
    ComputeSkeletonLayout(input3.Points, input3.Radius, options, MakeProgress(this));

  out2D->ShallowCopy(FromSkeleton(r.Final));
  AddVectorArray(out2D->GetPointData(), ArrayNames::Position3D, r.Resampled.Points);
  PassFieldData(input, out2D);
  vtkFieldData* fd = out2D->GetFieldData();
  AddViewPlane(fd, r.Plane);
  AddFigure(fd, "Layout.Length3D", r.Length3D);
  AddFigure(fd, "Layout.Length2D", r.Length2D);
  AddFigure(fd, "Layout.IntersectionsProjected", static_cast<double>(r.IntersectionsProjected));
  AddFigure(fd, "Layout.IntersectionsBefore", static_cast<double>(r.IntersectionsBefore));
  AddFigure(fd, "Layout.IntersectionsAfter", static_cast<double>(r.IntersectionsAfter));
  AddFigure(fd, "Layout.Iterations", static_cast<double>(r.Iterations));
  AddFigure(fd, "Layout.Fallbacks", static_cast<double>(r.Fallbacks));
  AddFigure(fd, "Layout.MinClearance", r.MinClearance);
  AddFigure(fd, "Layout.ScaleFactor", r.ScaleFactor);
  AddFigure(fd, "Layout.Seconds", r.Seconds);

  out3D->ShallowCopy(FromSkeleton(r.Resampled));
  AddViewPlane(out3D->GetFieldData(), r.Plane);

  // Stages as separate polylines, for figures.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> stageId;
  stageId->SetName(tubemap::ArrayNames::Stage);
  const Skeleton2* list[] = { &r.Projected, &r.Lengthened, &r.Untangled, &r.Smoothed, &r.Spaced,
    &r.Final };
  for (int s = 0; s < 6; ++s)
  {
    if (list[s]->Points.empty())
    {
      continue;
    }
    lines->InsertNextCell(static_cast<vtkIdType>(list[s]->Points.size()));
    for (const Vec2& p : list[s]->Points)
    {
      lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), 0.0));
    }
    stageId->InsertNextValue(s);
  }
  stages->SetPoints(points);
  stages->SetLines(lines);
  stages->GetCellData()->AddArray(stageId);
}
