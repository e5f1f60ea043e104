// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapBoundaryPlacement.h"
#include "vtkTubeMapParallelGather.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapBoundaryPlacement.h"
#include "tubemapSkeletalCorrespondence.h"
#include "tubemapSkeletonRadius.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapBoundaryPlacement, RadiusMethod, SmoothingIterations,
  CorrespondenceSmoothingSegments, Clearance, RibbonWidthFactor);

vtkTubeMapBoundaryPlacement::vtkTubeMapBoundaryPlacement()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(3);
}

int vtkTubeMapBoundaryPlacement::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* diskOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* polygonOut = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* skeletonOut = vtkPolyData::GetData(outputVector, 2);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  return RunGlobalRequest(
    this, inputVector, outputVector, { diskOut, polygonOut, skeletonOut }, [&](vtkInformationVector** inputs) {
    vtkPolyData* disk = vtkPolyData::GetData(inputs[0]);
    vtkPolyData* centerline = vtkPolyData::GetData(inputs[1]);
    vtkPolyData* skeleton = vtkPolyData::GetData(inputs[2]);
    if (!centerline || !skeleton)
    {
      throw Error("boundary placement needs the 3D centerline (port 1) and the 2D skeleton (port 2)");
    }
    const SlicedSurface sliced = ToSlicedSurface(disk);
    std::vector<Index> ids;
    const Polyline3 c3 = ToPolyline3(centerline, &ids);
    const Polyline3 s3 = ToPolyline3(skeleton);
    if (c3.size() != s3.size())
    {
      throw Error("the 3D centerline has " + std::to_string(c3.size()) +
        " points but the 2D skeleton has " + std::to_string(s3.size()) +
        "; connect ports 1 and 0 of vtkTubeMapSkeletonLayout");
    }
    Polyline2 s2;
    s2.reserve(s3.size());
    for (const Vec3& p : s3)
    {
      s2.emplace_back(p.x(), p.y());
    }
    // The correspondence and the radius of the step filters when they are connected (the same
    // core functions: the same numbers), else computed here.
    SkeletalCorrespondence corr;
    const bool givenCorrespondence = HasCorrespondence(disk);
    if (givenCorrespondence)
    {
      corr = ToCorrespondence(disk, sliced, static_cast<Index>(c3.size()));
    }
    else
    {
      CorrespondenceOptions co;
      co.SmoothingIterations = this->SmoothingIterations;
      co.SmoothingSkeletonSegments = this->CorrespondenceSmoothingSegments;
      corr = ComputeSkeletalCorrespondence(sliced, c3, co);
    }
    ReportProgress(MakeProgress(this), 0.3);
    SkeletonRadius radius;
    const std::vector<double> byId = GetScalarArray(centerline->GetPointData(),
      ArrayNames::EstimatedRadius, static_cast<Index>(centerline->GetNumberOfPoints()));
    const bool givenRadius = !byId.empty();
    if (givenRadius)
    {
      for (Index id : ids)
      {
        radius.Radius.push_back(byId[static_cast<size_t>(id)]);
      }
    }
    else
    {
      RadiusOptions ro;
      ro.Method = this->RadiusMethod == 1 ? RadiusOptions::Estimator::PaperCutPath
                                          : RadiusOptions::Estimator::SlabMedian;
      ro.SmoothingIterations = this->SmoothingIterations;
      radius = ComputeSkeletonRadius(sliced, corr, c3, ro);
    }
    ReportProgress(MakeProgress(this), 0.6);
    BoundaryOptions bo;
    bo.Clearance = this->Clearance;
    bo.RibbonWidthFactor = this->RibbonWidthFactor;
    const BoundaryPolygon b = PlaceBoundary(s2, radius.Radius, MakeBoundaryLoopInput(sliced, corr), bo);

    diskOut->ShallowCopy(disk);
    AddScalarArray(diskOut->GetPointData(), ArrayNames::SkeletonParameter, corr.VertexArcLength);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> polys;
    polys->InsertNextCell(static_cast<vtkIdType>(b.Points.size()));
    vtkNew<vtkIdTypeArray> vertexId;
    vertexId->SetName("VertexId");
    vtkNew<vtkIntArray> side, corner;
    side->SetName(ArrayNames::SideLabel);
    corner->SetName(ArrayNames::CornerId); // the target triangulation's corners (section 5)
    std::vector<double> param;
    param.reserve(b.Points.size());
    for (size_t i = 0; i < b.Points.size(); ++i)
    {
      polys->InsertCellPoint(points->InsertNextPoint(b.Points[i].x(), b.Points[i].y(), 0.0));
      const Index v = b.VertexIds[i];
      vertexId->InsertNextValue(static_cast<vtkIdType>(v));
      side->InsertNextValue(sliced.SideLabel[static_cast<size_t>(v)]);
      corner->InsertNextValue(sliced.CornerId[static_cast<size_t>(v)]);
      param.push_back(corr.VertexArcLength[static_cast<size_t>(v)]);
    }
    polygonOut->SetPoints(points);
    polygonOut->SetPolys(polys);
    polygonOut->GetPointData()->AddArray(vertexId);
    polygonOut->GetPointData()->AddArray(side);
    polygonOut->GetPointData()->AddArray(corner);
    AddScalarArray(polygonOut->GetPointData(), ArrayNames::SkeletonParameter, param);
    vtkFieldData* fd = polygonOut->GetFieldData();
    AddFigure(fd, "Boundary.MinShrinkFactor", b.MinShrinkFactor);
    AddFigure(fd, "Boundary.MeanShrinkFactor", b.MeanShrinkFactor);
    AddFigure(fd, "Boundary.ShrunkPoints", static_cast<double>(b.ShrunkPoints));
    AddFigure(fd, "Boundary.SignedArea", b.SignedArea);
    AddFigure(fd, "Boundary.CorrespondenceGiven", givenCorrespondence ? 1.0 : 0.0);
    AddFigure(fd, "Boundary.RadiusGiven", givenRadius ? 1.0 : 0.0);

    skeletonOut->ShallowCopy(FromPolyline(s2));
    AddScalarArray(skeletonOut->GetPointData(), ArrayNames::Radius, b.Radius);
    AddScalarArray(skeletonOut->GetPointData(), "ShrinkFactor", b.ShrinkFactor);
    AddScalarArray(skeletonOut->GetPointData(), ArrayNames::EstimatedRadius, radius.Radius);
    AddVectorArray(skeletonOut->GetPointData(), ArrayNames::Position3D, c3); // for the cameras
  });
}
