// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapLumenSurface.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapImagingBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapHugePages.h"
#include "tubemapLumenMask.h"
#include "tubemapMaskSmoothing.h"
#include "tubemapMeshDecimation.h"
#include "tubemapMeshValidation.h"
#include "tubemapTopologyRepair.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapLumenSurface, IsosurfaceSource, MaskSmoothing, WallValue,
  SmoothingIterations, PassBand, TargetFaces, TargetFraction, RepairTopology, DecimationMethod,
  SmoothBeforeDecimation);

vtkTubeMapLumenSurface::vtkTubeMapLumenSurface()
{
  this->SetNumberOfInputPorts(2);
}

int vtkTubeMapLumenSurface::FillInputPortInformation(int port, vtkInformation* info)
{
  // Port 1: the optional CT.
  if (port == 1)
  {
    return tubemap::vtkbridge::FillOptionalInputPort(info, "vtkImageData");
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTubeMapLumenSurface::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  for (int port = 0; port < 2; ++port)
  {
    tubemap::imagingbridge::RequestWholeExtent(inputVector[port]);
  }
  return 1;
}

namespace
{
void StepProgress(vtkAlgorithm* self, double progress)
{
  self->UpdateProgress(progress);
  if (self->GetAbortExecute())
  {
    throw tubemap::Aborted();
  }
}

// Wall-clock seconds per step, reported as field data (the benchmark prints them).
struct StepTimer
{
  std::chrono::steady_clock::time_point Last = std::chrono::steady_clock::now();
  std::ostringstream Text;
  void Lap(const char* name)
  {
    const auto now = std::chrono::steady_clock::now();
    Text << (Text.tellp() > 0 ? ", " : "") << name << " "
         << std::chrono::duration<double>(now - Last).count() << " s";
    Last = now;
  }
};
}

int vtkTubeMapLumenSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace ib = tubemap::imagingbridge;
  using tubemap::vtkbridge::AddFigure;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkImageData* maskImage = vtkImageData::GetData(inputs[0]);
    vtkImageData* ctImage =
      inputs[1]->GetNumberOfInformationObjects() > 0 ? vtkImageData::GetData(inputs[1]) : nullptr;
    tubemap::vtkbridge::EnsureThreadedBackend();
    StepTimer timer;
    if (!maskImage)
    {
      throw tubemap::Error("no input mask");
    }
    const tubemap::ImagingGrid grid = ib::GridOf(maskImage);
    std::vector<std::uint8_t> mask = ib::BinaryMaskOf(maskImage);
    const tubemap::Index nx = grid.Dimensions[0], ny = grid.Dimensions[1], nz = grid.Dimensions[2];

    // Bounding box of the lumen, slabs of slices on the threads (a serial scan of the
    // 100-million-voxel mask was on the surface's critical path).
    tubemap::Index lo[3] = { nx, ny, nz }, hi[3] = { -1, -1, -1 };
    std::mutex boxMutex;
    tubemap::ImagingParallelFor(nz, [&](tubemap::Index k0, tubemap::Index k1) {
      tubemap::Index l[3] = { nx, ny, nz }, h[3] = { -1, -1, -1 };
      for (tubemap::Index k = k0; k < k1; ++k)
      {
        for (tubemap::Index j = 0; j < ny; ++j)
        {
          const std::uint8_t* row = mask.data() + nx * (j + ny * k);
          const std::uint8_t* first = std::find(row, row + nx, 1);
          if (first == row + nx)
          {
            continue;
          }
          const tubemap::Index i0 = first - row;
          tubemap::Index i1 = nx - 1;
          while (!row[i1])
          {
            --i1;
          }
          l[0] = std::min(l[0], i0);
          h[0] = std::max(h[0], i1);
          l[1] = std::min(l[1], j);
          h[1] = std::max(h[1], j);
          l[2] = std::min(l[2], k);
          h[2] = std::max(h[2], k);
        }
      }
      std::lock_guard<std::mutex> lock(boxMutex);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], l[a]);
        hi[a] = std::max(hi[a], h[a]);
      }
    });
    if (hi[0] < 0)
    {
      throw tubemap::Error("mask has no foreground voxel (no lumen to contour)");
    }
    const bool useCT = this->IsosurfaceSource == CT;
    vtkDataArray* ct = nullptr;
    if (useCT)
    {
      if (!ctImage)
      {
        throw tubemap::Error("IsosurfaceSource is CT but no CT volume is connected to port 1");
      }
      const tubemap::ImagingGrid ctGrid = ib::GridOf(ctImage);
      if (ctGrid.Dimensions != grid.Dimensions ||
        (ctGrid.Origin - grid.Origin).norm() > 1e-6 * (1.0 + grid.Origin.norm()) ||
        (ctGrid.Spacing - grid.Spacing).norm() > 1e-9 * grid.Spacing.norm() ||
        (ctGrid.Direction - grid.Direction).norm() > 1e-9)
      {
        throw tubemap::Error("the CT on port 1 is not on the mask's grid (dimensions, origin, "
                             "spacing and direction must agree)");
      }
      ct = ib::ScalarsOf(ctImage, "CT volume");
    }
    StepProgress(this, 0.02);

    // (1) The field to contour, on the padded box, in the index frame (origin = the world
    // position of voxel (0, 0, 0), spacing, no direction).
    const int pad = useCT ? 3 : static_cast<int>(std::ceil(3.0 * this->MaskSmoothing)) + 2;
    int extent[6];
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a] = static_cast<int>(lo[a]) - pad;
      extent[2 * a + 1] = static_cast<int>(hi[a]) + pad;
    }
    vtkNew<vtkImageData> field;
    field->SetExtent(extent);
    field->SetOrigin(grid.Origin.data());
    field->SetSpacing(grid.Spacing.data());
    vtkNew<vtkFloatArray> values;
    values->SetName("Field");
    const tubemap::Index fx = extent[1] - extent[0] + 1, fy = extent[3] - extent[2] + 1,
                         fz = extent[5] - extent[4] + 1;
    values->SetNumberOfTuples(static_cast<vtkIdType>(fx * fy * fz));
    float* fv = values->GetPointer(0);
    tubemap::AdviseHugePages(fv, static_cast<size_t>(fx * fy * fz) * sizeof(float));
    const std::array<tubemap::Index, 3> boxLo{ { extent[0], extent[2], extent[4] } };
    if (useCT)
    {
      std::vector<std::uint8_t> near = mask;
      tubemap::DilateBits(near.data(), grid.Dimensions, 2);
      const float outsideCT = static_cast<float>(this->WallValue + 1500.0);
      vtkSMPTools::For(0, static_cast<vtkIdType>(fz), [&](vtkIdType k0, vtkIdType k1) {
        for (vtkIdType kk = k0; kk < k1; ++kk)
        {
          const tubemap::Index k = boxLo[2] + kk;
          for (tubemap::Index jj = 0; jj < fy; ++jj)
          {
            const tubemap::Index j = boxLo[1] + jj;
            float* row = fv + fx * (jj + fy * kk);
            for (tubemap::Index ii = 0; ii < fx; ++ii)
            {
              const tubemap::Index i = boxLo[0] + ii;
              const bool inGrid = i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz;
              const tubemap::Index v = inGrid ? grid.Linear(i, j, k) : -1;
              row[ii] = (inGrid && near[static_cast<size_t>(v)])
                ? static_cast<float>(ct->GetComponent(v, 0))
                : outsideCT;
            }
          }
        }
      });
    }
    else
    {
      // The 0 / 1 mask, Gaussian smoothed (tubemapMaskSmoothing.h).
      tubemap::SmoothMask(mask.data(), grid.Dimensions, boxLo, { { fx, fy, fz } },
        this->MaskSmoothing, fv);
    }
    field->GetPointData()->SetScalars(values);
    // The mask's copy is not needed past the field: freed before the contour and the decimation
    // (a grid's worth of bytes less at the peak, when tubemap map runs the centerline beside).
    std::vector<std::uint8_t>().swap(mask);
    timer.Lap(useCT ? "field" : "mask smoothing");
    StepProgress(this, 0.2);

    vtkSmartPointer<vtkPolyData> mesh;
    {
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputData(field);
      contour->SetValue(0, useCT ? this->WallValue : 0.5);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      contour->InterpolateAttributesOff();
      contour->Update();
      mesh = contour->GetOutput();
      field->Initialize(); // free the field
      timer.Lap("flying edges");
    }
    const vtkIdType contourFaces = mesh->GetNumberOfPolys();
    if (contourFaces == 0)
    {
      throw tubemap::Error("the contour has no triangle (the lumen is too thin to contour)");
    }
    StepProgress(this, 0.35);

    // Into world coordinates, x_world = O + D (x - O), as the core's mesh.
    tubemap::TriMesh tri;
    {
      vtkPoints* pts = mesh->GetPoints();
      const vtkIdType np = pts->GetNumberOfPoints();
      tri.Points.resize(static_cast<size_t>(np));
      const tubemap::Vec3 o = grid.Origin;
      const Eigen::Matrix3d d = grid.Direction;
      vtkSMPTools::For(0, np, [&](vtkIdType b, vtkIdType e) {
        double p[3];
        for (vtkIdType i = b; i < e; ++i)
        {
          pts->GetPoint(i, p);
          tri.Points[static_cast<size_t>(i)] = o + d * (tubemap::Vec3(p[0], p[1], p[2]) - o);
        }
      });
      vtkCellArray* polys = mesh->GetPolys();
      tri.Triangles.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
      vtkIdType npts;
      const vtkIdType* ids;
      for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
      {
        if (npts == 3)
        {
          tri.Triangles.push_back({ ids[0], ids[1], ids[2] });
        }
      }
      mesh = nullptr;
    }
    timer.Lap("contour");

    // (2) The largest piece.
    tubemap::Index pieces = 1;
    tri = tubemap::LargestComponent(tri, &pieces);
    StepProgress(this, 0.4);

    auto sincSmooth = [&](tubemap::TriMesh& m) {
      if (this->SmoothingIterations <= 0)
      {
        return;
      }
      vtkNew<vtkWindowedSincPolyDataFilter> sinc;
      sinc->SetInputData(tubemap::vtkbridge::FromTriMesh(m));
      sinc->SetNumberOfIterations(this->SmoothingIterations);
      sinc->SetPassBand(this->PassBand);
      sinc->NormalizeCoordinatesOn();
      sinc->NonManifoldSmoothingOn();
      sinc->FeatureEdgeSmoothingOff();
      sinc->BoundarySmoothingOff();
      sinc->Update();
      vtkPoints* sp = sinc->GetOutput()->GetPoints();
      for (size_t i = 0; i < m.Points.size(); ++i)
      {
        double p[3];
        sp->GetPoint(static_cast<vtkIdType>(i), p);
        m.Points[i] = tubemap::Vec3(p[0], p[1], p[2]);
      }
    };
    // (3) Windowed-sinc smoothing, before decimation when asked (the literal order; slow on
    // the full contour), else after.
    if (this->SmoothBeforeDecimation)
    {
      sincSmooth(tri);
      timer.Lap("smoothing");
    }
    const vtkIdType smoothedFaces = static_cast<vtkIdType>(tri.Triangles.size());
    StepProgress(this, 0.5);

    // (4) Decimation.
    const vtkIdType target = this->TargetFaces > 0
      ? this->TargetFaces
      : std::max<vtkIdType>(4, static_cast<vtkIdType>(std::llround(this->TargetFraction * smoothedFaces)));
    tubemap::DecimationReport decimation;
    if (target < smoothedFaces)
    {
      if (this->DecimationMethod == VTKQuadric)
      {
        vtkNew<vtkQuadricDecimation> deci;
        deci->SetInputData(tubemap::vtkbridge::FromTriMesh(tri));
        deci->SetTargetReduction(1.0 - static_cast<double>(target) / static_cast<double>(smoothedFaces));
        deci->VolumePreservationOn();
        deci->AttributeErrorMetricOff();
        deci->Update();
        tri = tubemap::vtkbridge::ToTriMesh(deci->GetOutput());
        tri = tubemap::LargestComponent(tri, nullptr);
      }
      else
      {
        tubemap::DecimationOptions dopt;
        dopt.TargetFaces = target;
        tri = tubemap::DecimateMesh(tri, dopt, &decimation,
          tubemap::vtkbridge::MakeProgress(this, 0.5, 0.8));
      }
    }
    const vtkIdType decimatedFaces = static_cast<vtkIdType>(tri.Triangles.size());
    timer.Lap("decimation");
    StepProgress(this, 0.8);
    if (!this->SmoothBeforeDecimation)
    {
      sincSmooth(tri);
      timer.Lap("smoothing");
    }
    StepProgress(this, 0.85);

    // (5) Validation, topology repair, validation.
    tubemap::MeshValidation v1 = tubemap::ValidateMesh(tri);
    const std::string problems = tubemap::DescribeMeshProblems(v1.Report, false);
    if (!problems.empty())
    {
      throw tubemap::Error("the decimated lumen surface is not usable: " + problems);
    }
    tubemap::TopologyRepair repair;
    repair.Mesh = v1.Mesh;
    repair.GenusBefore = repair.GenusAfter = v1.Report.Genus;
    if (this->RepairTopology && v1.Report.Genus > 0)
    {
      repair = tubemap::RepairTopology(v1.Mesh, tubemap::TopologyRepairOptions(),
        tubemap::vtkbridge::MakeProgress(this, 0.85, 0.97));
    }
    tubemap::MeshValidation v2 = tubemap::ValidateMesh(repair.Mesh);
    tubemap::RequireUsableMesh(v2.Report, this->RepairTopology);
    timer.Lap("validation and repair");
    StepProgress(this, 0.97);

    vtkSmartPointer<vtkPolyData> result = tubemap::vtkbridge::FromTriMesh(v2.Mesh);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(result);
    normals->SplittingOff();
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    output->ShallowCopy(normals->GetOutput());
    output->GetFieldData()->ShallowCopy(maskImage->GetFieldData());
    // The mask's own report belongs to the segmentation; keep it, add the surface's.
    vtkFieldData* fd = output->GetFieldData();
    AddFigure(fd, "LumenSurface.ContourFaces", static_cast<double>(contourFaces));
    AddFigure(fd, "LumenSurface.Components", pieces);
    AddFigure(fd, "LumenSurface.SmoothedFaces", static_cast<double>(smoothedFaces));
    AddFigure(fd, "LumenSurface.DecimatedFaces", static_cast<double>(decimatedFaces));
    AddFigure(fd, "LumenSurface.Faces", static_cast<double>(output->GetNumberOfPolys()));
    AddFigure(fd, "LumenSurface.GenusBefore", static_cast<double>(repair.GenusBefore));
    AddFigure(fd, "LumenSurface.GenusAfter", static_cast<double>(v2.Report.Genus));
    AddFigure(fd, "LumenSurface.HandlesRepaired", static_cast<double>(repair.Handles.size()));
    vtkNew<vtkDoubleArray> loops;
    loops->SetName("LumenSurface.HandleLoopLengths");
    tubemap::Index facesAdded = 0;
    for (const tubemap::HandleRepair& h : repair.Handles)
    {
      loops->InsertNextValue(h.LoopLength);
      facesAdded += h.FacesAdded;
    }
    fd->RemoveArray(loops->GetName());
    fd->AddArray(loops);
    AddFigure(fd, "LumenSurface.RepairFacesAdded", static_cast<double>(facesAdded));
    ib::AddFieldString(fd, "LumenSurface.Validation", tubemap::FormatMeshReport(v2.Report));
    std::ostringstream rs;
    rs << "genus " << repair.GenusBefore << " -> " << v2.Report.Genus << ", "
       << repair.Handles.size() << " handle(s) cut, " << facesAdded << " cap faces added; "
       << "first validation: " << v1.Report.MergedPoints << " merged points, "
       << v1.Report.ZeroAreaTriangles + v1.Report.RepeatedIndexTriangles
       << " degenerate faces dropped, " << v1.Report.FlippedTriangles << " faces flipped";
    ib::AddFieldString(fd, "LumenSurface.Repair", rs.str());
    ib::AddFieldString(fd, "LumenSurface.Decimation",
      decimation.InputFaces > 0 ? decimation.Summary() : std::string("not run (TubeMap) or VTK"));
    timer.Lap("output");
    ib::AddFieldString(fd, "LumenSurface.Timing", timer.Text.str());
  });
}
