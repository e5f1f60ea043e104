// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapPhantomOutputs.h"

#include "vtkTubeMapCoreBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapPatientOrientation.h"
#include "tubemapPhantomCollapse.h"
#include "tubemapPhantomFluid.h"
#include "tubemapPhantomSurface.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>

namespace tubemap
{
namespace vtkbridge
{
VolumeGrid PhantomScannerGrid(const PhantomCenterline& centerline,
  const PhantomParameters& p, const std::string& position, double oblique,
  double spacing, double margin)
{
  const Eigen::Matrix3d axes = AxialImageAxes(position, oblique);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  const auto& pts = centerline.Points();
  const auto& radius = centerline.Radius();
  for (size_t i = 0; i < pts.size(); ++i)
  {
    const Vec3 c = axes.transpose() * pts[i];
    const double reach = radius[i] + p.WallThickness + margin;
    lo = lo.cwiseMin(c - Vec3::Constant(reach));
    hi = hi.cwiseMax(c + Vec3::Constant(reach));
  }
  VolumeGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dimensions[static_cast<size_t>(a)] =
      static_cast<Index>(std::ceil((hi[a] - lo[a]) / spacing)) + 1;
  }
  grid.Spacing = Vec3::Constant(spacing);
  grid.Direction = axes;
  grid.Origin = axes * lo;
  return grid;
}

namespace
{
// One tuple per site: start and end arc length, extra values, start and end point (the columns of
// the CLI's collapsed.csv / fluid.csv).
void AddSiteTable(const PhantomCenterline& centerline, const char* name,
  const std::vector<std::vector<double>>& sites, vtkPolyData* centerlineOut)
{
  vtkNew<vtkDoubleArray> table;
  table->SetName(name);
  table->SetNumberOfComponents(static_cast<int>(sites.front().size()) + 6);
  for (const std::vector<double>& site : sites)
  {
    std::vector<double> row = site;
    for (const double s : { site[0], site[1] })
    {
      const Vec3 p = centerline.FrameAt(s).Origin;
      row.insert(row.end(), { p.x(), p.y(), p.z() });
    }
    table->InsertNextTuple(row.data());
  }
  centerlineOut->GetFieldData()->AddArray(table);
}

// The ground truth of the collapsed segments and fluid pools on the centerline
// (tubemapArrayNames.h); nothing without them, so such a centerline is the one written before
// issue 24.
void AddClosureArrays(const PhantomCenterline& centerline,
  const std::vector<PhantomCollapse>& collapses, const std::vector<PhantomFluidPool>& pools,
  vtkPolyData* centerlineOut)
{
  const std::vector<double>& arc = centerline.ArcLength();
  if (!collapses.empty())
  {
    vtkNew<vtkUnsignedCharArray> closed;
    closed->SetName(ArrayNames::Collapsed);
    closed->SetNumberOfTuples(static_cast<vtkIdType>(arc.size()));
    std::vector<std::vector<double>> sites;
    for (const PhantomCollapse& c : collapses)
    {
      sites.push_back({ c.StartArc, c.EndArc });
    }
    for (std::size_t i = 0; i < arc.size(); ++i)
    {
      bool in = false;
      for (const PhantomCollapse& c : collapses)
      {
        in = in || (arc[i] >= c.StartArc && arc[i] <= c.EndArc);
      }
      closed->SetValue(static_cast<vtkIdType>(i), in ? 1 : 0);
    }
    centerlineOut->GetPointData()->AddArray(closed);
    AddSiteTable(centerline, ArrayNames::CollapsedSegments, sites, centerlineOut);
  }
  if (!pools.empty())
  {
    std::vector<double> fill(arc.size());
    for (std::size_t i = 0; i < arc.size(); ++i)
    {
      fill[i] = PhantomFluidFill(pools, arc[i]);
    }
    AddScalarArray(centerlineOut->GetPointData(), ArrayNames::FluidFill, fill);
    std::vector<std::vector<double>> sites;
    for (const PhantomFluidPool& q : pools)
    {
      sites.push_back({ q.StartArc, q.EndArc, q.Fill });
    }
    AddSiteTable(centerline, ArrayNames::FluidPools, sites, centerlineOut);
  }
}
}

void FillPhantomOutputs(const PhantomCenterline& centerline, const PhantomWall& wall,
  const PhantomParameters& p, const PhantomOutputOptions& options, vtkPolyData* surfaceOut,
  vtkPolyData* centerlineOut, vtkPolyData* polypsOut, vtkImageData* volumeOut,
  const ProgressCallback& surfaceProgress, const ProgressCallback& volumeProgress)
{
  namespace names = ArrayNames;

  // Surface.
  const PhantomSurface surface = BuildPhantomSurface(centerline, wall,
    options.RingSpacing, options.VerticesPerRing, surfaceProgress);
  surfaceOut->ShallowCopy(FromTriMesh(surface.Mesh));
  vtkNew<vtkIntArray> polypId;
  polypId->SetName(names::PolypId);
  polypId->SetNumberOfTuples(static_cast<vtkIdType>(surface.VertexPolypId.size()));
  for (size_t i = 0; i < surface.VertexPolypId.size(); ++i)
  {
    polypId->SetValue(static_cast<vtkIdType>(i), surface.VertexPolypId[i]);
  }
  surfaceOut->GetPointData()->AddArray(polypId);

  // Centerline.
  centerlineOut->ShallowCopy(FromPolyline(centerline.Points()));
  AddScalarArray(centerlineOut->GetPointData(), names::Radius, centerline.Radius());
  AddScalarArray(
    centerlineOut->GetPointData(), names::ArcLength, centerline.ArcLength());
  centerlineOut->GetPointData()->SetActiveScalars(names::Radius);
  const std::vector<PhantomCollapse> collapses = PlacePhantomCollapses(centerline, wall.Polyps(), p);
  AddClosureArrays(centerline, collapses,
    PlacePhantomFluidPools(centerline, wall.Polyps(), collapses, p), centerlineOut);

  // Polyps.
  vtkNew<vtkPoints> polypPoints;
  polypPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> ids;
  ids->SetName(names::PolypId);
  vtkNew<vtkDoubleArray> diameters;
  diameters->SetName(names::PolypDiameter);
  for (const Polyp& polyp : wall.Polyps())
  {
    const vtkIdType id = polypPoints->InsertNextPoint(polyp.Center.data());
    verts->InsertNextCell(1, &id);
    ids->InsertNextValue(polyp.Id);
    diameters->InsertNextValue(polyp.Diameter);
  }
  polypsOut->SetPoints(polypPoints);
  polypsOut->SetVerts(verts);
  polypsOut->GetPointData()->AddArray(ids);
  polypsOut->GetPointData()->AddArray(diameters);

  // Volume.
  if (options.GenerateVolume)
  {
    const VolumeGrid grid = PhantomScannerGrid(centerline, p, options.PatientPosition,
      options.ObliqueAngle, options.VolumeSpacing, options.VolumeMargin);
    volumeOut->SetDimensions(static_cast<int>(grid.Dimensions[0]),
      static_cast<int>(grid.Dimensions[1]), static_cast<int>(grid.Dimensions[2]));
    volumeOut->SetOrigin(grid.Origin.data());
    volumeOut->SetSpacing(grid.Spacing.data());
    vtkNew<vtkMatrix3x3> direction;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        direction->SetElement(r, c, grid.Direction(r, c));
      }
    }
    volumeOut->SetDirectionMatrix(direction);
    vtkNew<vtkFloatArray> hu;
    hu->SetName("ImageScalars");
    hu->SetNumberOfTuples(static_cast<vtkIdType>(grid.VoxelCount()));
    const PhantomVolumeSampler sampler(centerline, wall, p);
    sampler.Sample(grid, hu->GetPointer(0), options.NoiseSigma, volumeProgress);
    volumeOut->GetPointData()->SetScalars(hu);

    const ViewPlane plane = SupineViewPlane();
    vtkNew<vtkStringArray> position;
    position->SetName(names::PatientPosition);
    position->InsertNextValue(options.PatientPosition.c_str());
    volumeOut->GetFieldData()->AddArray(position);
    for (const auto& v : { std::make_pair(names::ViewRight, plane.Right),
           std::make_pair(names::ViewUp, plane.Up),
           std::make_pair(names::ViewNormal, plane.Normal) })
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(v.first);
      a->SetNumberOfComponents(3);
      a->InsertNextTuple(v.second.data());
      volumeOut->GetFieldData()->AddArray(a);
    }
  }
}
}
}
