// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapColonPhantomSource.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapPatientOrientation.h"
#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomSurface.h"
#include "tubemapPhantomVolume.h"
#include "tubemapPhantomWall.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <cmath>
#include <limits>
#include <sstream>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapColonPhantomSource, Seed, PolypDiameters, RingSpacing,
  VerticesPerRing, GenerateVolume, VolumeSpacing, VolumeMargin, NoiseSigma, PatientPosition,
  ObliqueAngle);

namespace
{
tubemap::PhantomParameters MakeParameters(unsigned int seed, const std::vector<double>& polyps)
{
  tubemap::PhantomParameters p;
  p.Seed = seed;
  p.PolypDiameters = polyps;
  return p;
}

// The scanner's grid for the phantom: axial slices oriented for the patient position, covering
// every centerline point's lumen disc plus wall and margin along each grid axis.
tubemap::VolumeGrid MakeGrid(const tubemap::PhantomCenterline& centerline,
  const tubemap::PhantomParameters& p, const std::string& position, double oblique,
  double spacing, double margin)
{
  const Eigen::Matrix3d axes = tubemap::AxialImageAxes(position, oblique);
  tubemap::Vec3 lo = tubemap::Vec3::Constant(std::numeric_limits<double>::max());
  tubemap::Vec3 hi = -lo;
  const auto& pts = centerline.Points();
  const auto& radius = centerline.Radius();
  for (size_t i = 0; i < pts.size(); ++i)
  {
    const tubemap::Vec3 c = axes.transpose() * pts[i];
    const double reach = radius[i] + p.WallThickness + margin;
    lo = lo.cwiseMin(c - tubemap::Vec3::Constant(reach));
    hi = hi.cwiseMax(c + tubemap::Vec3::Constant(reach));
  }
  tubemap::VolumeGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dimensions[static_cast<size_t>(a)] =
      static_cast<tubemap::Index>(std::ceil((hi[a] - lo[a]) / spacing)) + 1;
  }
  grid.Spacing = tubemap::Vec3::Constant(spacing);
  grid.Direction = axes;
  grid.Origin = axes * lo;
  return grid;
}
}

vtkTubeMapColonPhantomSource::vtkTubeMapColonPhantomSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(4);
}

void vtkTubeMapColonPhantomSource::AddPolypDiameter(double diameter)
{
  this->PolypDiameters.push_back(diameter);
  this->Modified();
}

void vtkTubeMapColonPhantomSource::RemoveAllPolypDiameters()
{
  if (!this->PolypDiameters.empty())
  {
    this->PolypDiameters.clear();
    this->Modified();
  }
}

double vtkTubeMapColonPhantomSource::GetPolypDiameter(int i)
{
  return (i >= 0 && i < this->GetNumberOfPolypDiameters())
    ? this->PolypDiameters[static_cast<size_t>(i)]
    : 0.0;
}

vtkImageData* vtkTubeMapColonPhantomSource::GetVolume()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(VolumePort));
}

int vtkTubeMapColonPhantomSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == VolumePort ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkTubeMapColonPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* volInfo = outputVector->GetInformationObject(VolumePort);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (this->GenerateVolume)
  {
    try
    {
      const tubemap::PhantomParameters p = MakeParameters(this->Seed, this->PolypDiameters);
      tubemap::ValidatePhantomParameters(p);
      const tubemap::PhantomCenterline centerline(p);
      const tubemap::VolumeGrid grid = MakeGrid(centerline, p, this->PatientPosition,
        this->ObliqueAngle, this->VolumeSpacing, this->VolumeMargin);
      if (static_cast<double>(grid.VoxelCount()) > 2147483647.0)
      {
        vtkErrorMacro("the phantom volume would have " << grid.VoxelCount()
                                                       << " voxels (more than 2^31); raise VolumeSpacing");
        return 0;
      }
      for (int a = 0; a < 3; ++a)
      {
        extent[2 * a + 1] = static_cast<int>(grid.Dimensions[static_cast<size_t>(a)]) - 1;
        spacing[a] = grid.Spacing[a];
        origin[a] = grid.Origin[a];
        for (int c = 0; c < 3; ++c)
        {
          direction[3 * a + c] = grid.Direction(a, c);
        }
      }
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("phantom: " << e.what());
      return 0;
    }
  }
  volInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  volInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  volInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  volInfo->Set(vtkDataObject::DIRECTION(), direction, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(volInfo, VTK_FLOAT, 1);
  return 1;
}

int vtkTubeMapColonPhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  namespace names = tubemap::ArrayNames;
  vtkPolyData* surfaceOut = vtkPolyData::GetData(outputVector, SurfacePort);
  vtkPolyData* centerlineOut = vtkPolyData::GetData(outputVector, CenterlinePort);
  vtkPolyData* polypsOut = vtkPolyData::GetData(outputVector, PolypsPort);
  vtkImageData* volumeOut = vtkImageData::GetData(outputVector, VolumePort);
  return tubemap::vtkbridge::RunRequest(
    this, { surfaceOut, centerlineOut, polypsOut, volumeOut }, [&]() {
    const tubemap::PhantomParameters p = MakeParameters(this->Seed, this->PolypDiameters);
    tubemap::ValidatePhantomParameters(p);
    if (!tubemap::IsKnownPatientPosition(this->PatientPosition))
    {
      tubemap::AxialImageAxes(this->PatientPosition); // throws the clear message
    }
    const tubemap::PhantomCenterline centerline(p);
    const tubemap::PhantomWall wall(centerline, p);
    this->UpdateProgress(0.05);

    // Surface.
    const double surfaceShare = this->GenerateVolume ? 0.3 : 0.95;
    const tubemap::PhantomSurface surface = tubemap::BuildPhantomSurface(centerline, wall,
      this->RingSpacing, this->VerticesPerRing,
      tubemap::vtkbridge::MakeProgress(this, 0.05, 0.05 + surfaceShare));
    surfaceOut->ShallowCopy(tubemap::vtkbridge::FromTriMesh(surface.Mesh));
    vtkNew<vtkIntArray> polypId;
    polypId->SetName(names::PolypId);
    polypId->SetNumberOfTuples(static_cast<vtkIdType>(surface.VertexPolypId.size()));
    for (size_t i = 0; i < surface.VertexPolypId.size(); ++i)
    {
      polypId->SetValue(static_cast<vtkIdType>(i), surface.VertexPolypId[i]);
    }
    surfaceOut->GetPointData()->AddArray(polypId);

    // Centerline.
    centerlineOut->ShallowCopy(tubemap::vtkbridge::FromPolyline(centerline.Points()));
    tubemap::vtkbridge::AddScalarArray(centerlineOut->GetPointData(), names::Radius, centerline.Radius());
    tubemap::vtkbridge::AddScalarArray(
      centerlineOut->GetPointData(), names::ArcLength, centerline.ArcLength());
    centerlineOut->GetPointData()->SetActiveScalars(names::Radius);

    // Polyps.
    vtkNew<vtkPoints> polypPoints;
    polypPoints->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkIntArray> ids;
    ids->SetName(names::PolypId);
    vtkNew<vtkDoubleArray> diameters;
    diameters->SetName(names::PolypDiameter);
    for (const tubemap::Polyp& polyp : wall.Polyps())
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
    if (this->GenerateVolume)
    {
      const tubemap::VolumeGrid grid = MakeGrid(centerline, p, this->PatientPosition,
        this->ObliqueAngle, this->VolumeSpacing, this->VolumeMargin);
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
      const tubemap::PhantomVolumeSampler sampler(centerline, wall, p);
      sampler.Sample(grid, hu->GetPointer(0), this->NoiseSigma,
        tubemap::vtkbridge::MakeProgress(this, 0.05 + surfaceShare, 1.0));
      volumeOut->GetPointData()->SetScalars(hu);

      const tubemap::ViewPlane plane = tubemap::SupineViewPlane();
      vtkNew<vtkStringArray> position;
      position->SetName(names::PatientPosition);
      position->InsertNextValue(this->PatientPosition);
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
  }, true, "phantom: ");
}
