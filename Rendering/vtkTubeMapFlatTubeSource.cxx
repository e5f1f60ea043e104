// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapFlatTubeSource.h"

#include "tubemapArrayNames.h"
#include "tubemapMapTestScene.h"
#include "vtkTubeMapCoreBridge.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkTubeMapFlatTubeSource);

namespace
{
tubemap::MapTestSceneOptions Options(double radius, double length, double bend, double wall,
  double edge, int axial, int angular, double jitter, const double* spacing, const int* dims,
  const double* dir, double noise, int seed, bool volume, const std::vector<double>& polyps)
{
  tubemap::MapTestSceneOptions o;
  o.Radius = radius;
  o.Length = length;
  o.BendRadius = bend;
  o.WallThickness = wall;
  o.Sigma = edge;
  o.AxialSegments = axial;
  o.AngularSegments = angular;
  o.Jitter = jitter;
  o.Spacing = tubemap::Vec3(spacing[0], spacing[1], spacing[2]);
  o.Dimensions = { { dims[0], dims[1], dims[2] } };
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      o.Direction(r, c) = dir[3 * r + c];
    }
  }
  o.NoiseAmplitude = noise;
  o.Seed = static_cast<unsigned>(seed);
  o.MakeVolume = volume;
  for (std::size_t i = 0; i + 2 < polyps.size(); i += 3)
  {
    tubemap::MapTestPolyp p;
    p.ArcLength = polyps[i];
    p.Angle = polyps[i + 1];
    p.Diameter = polyps[i + 2];
    o.Polyps.push_back(p);
  }
  return o;
}
}

vtkTubeMapFlatTubeSource::vtkTubeMapFlatTubeSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

void vtkTubeMapFlatTubeSource::SetDirection(const double d[9])
{
  if (!std::equal(d, d + 9, this->Direction))
  {
    std::copy(d, d + 9, this->Direction);
    this->Modified();
  }
}

void vtkTubeMapFlatTubeSource::SetDirection(double d0, double d1, double d2, double d3, double d4,
  double d5, double d6, double d7, double d8)
{
  const double d[9] = { d0, d1, d2, d3, d4, d5, d6, d7, d8 };
  this->SetDirection(d);
}

void vtkTubeMapFlatTubeSource::AddPolyp(double arcLength, double angle, double diameter)
{
  this->Polyps.insert(this->Polyps.end(), { arcLength, angle, diameter });
  this->Modified();
}

void vtkTubeMapFlatTubeSource::RemoveAllPolyps()
{
  if (!this->Polyps.empty())
  {
    this->Polyps.clear();
    this->Modified();
  }
}

vtkImageData* vtkTubeMapFlatTubeSource::GetVolume()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkTubeMapFlatTubeSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkImageData");
  return 1;
}

int vtkTubeMapFlatTubeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(1);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  double origin[3] = { 0, 0, 0 };
  if (this->GenerateVolume)
  {
    try
    {
      const tubemap::MapTestSceneOptions o = Options(this->Radius, this->Length, this->BendRadius,
        this->WallThickness, this->EdgeWidth, this->AxialSegments, this->AngularSegments,
        this->Jitter, this->Spacing, this->Dimensions, this->Direction, this->NoiseAmplitude,
        this->Seed, this->GenerateVolume, this->Polyps);
      std::array<int, 3> dims;
      tubemap::Vec3 org;
      tubemap::MapTestSceneGrid(o, dims, org);
      extent[1] = dims[0] - 1;
      extent[3] = dims[1] - 1;
      extent[5] = dims[2] - 1;
      origin[0] = org[0], origin[1] = org[1], origin[2] = org[2];
    }
    catch (const tubemap::Error&)
    {
      // Reported by RequestData.
    }
  }
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), this->Spacing, 3);
  info->Set(vtkDataObject::DIRECTION(), this->Direction, 9);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkTubeMapFlatTubeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* map = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* volume = vtkImageData::GetData(outputVector, 1);
  map->Initialize();
  volume->Initialize();
  try
  {
    const tubemap::MapTestSceneOptions o = Options(this->Radius, this->Length, this->BendRadius,
      this->WallThickness, this->EdgeWidth, this->AxialSegments, this->AngularSegments,
      this->Jitter, this->Spacing, this->Dimensions, this->Direction, this->NoiseAmplitude,
      this->Seed, this->GenerateVolume, this->Polyps);
    const tubemap::MapTestScene scene = tubemap::MakeMapTestScene(o);
    map->ShallowCopy(tubemap::vtkbridge::FromTriMesh(scene.Map.Map));
    tubemap::vtkbridge::AddVectorArray(map->GetPointData(), tubemap::ArrayNames::Position3D, scene.Map.Position3D);
    tubemap::vtkbridge::AddVectorArray(
      map->GetPointData(), tubemap::ArrayNames::CameraPosition, scene.Map.CameraPosition);
    vtkNew<vtkDoubleArray> uv, centre;
    uv->SetName("PolypMapPosition");
    uv->SetNumberOfComponents(2);
    centre->SetName("PolypCentre");
    centre->SetNumberOfComponents(3);
    for (std::size_t i = 0; i < scene.PolypCentres.size(); ++i)
    {
      uv->InsertNextTuple2(scene.PolypMapPositions[i][0], scene.PolypMapPositions[i][1]);
      centre->InsertNextTuple(scene.PolypCentres[i].data());
    }
    map->GetFieldData()->AddArray(uv);
    map->GetFieldData()->AddArray(centre);
    if (this->GenerateVolume)
    {
      volume->SetExtent(0, scene.Dimensions[0] - 1, 0, scene.Dimensions[1] - 1, 0, scene.Dimensions[2] - 1);
      volume->SetOrigin(scene.Origin.data());
      volume->SetSpacing(scene.Spacing.data());
      volume->SetDirectionMatrix(this->Direction);
      vtkNew<vtkFloatArray> s;
      s->SetName("ImageScalars");
      s->SetNumberOfTuples(static_cast<vtkIdType>(scene.Voxels.size()));
      std::copy(scene.Voxels.begin(), scene.Voxels.end(), s->GetPointer(0));
      volume->GetPointData()->SetScalars(s);
    }
  }
  catch (const tubemap::Error& e)
  {
    vtkErrorMacro(<< e.what());
    map->Initialize();
    volume->Initialize();
    return 0;
  }
  return 1;
}

void vtkTubeMapFlatTubeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Length: " << this->Length << "\n";
  os << indent << "BendRadius: " << this->BendRadius << "\n";
  os << indent << "NumberOfPolyps: " << this->Polyps.size() / 3 << "\n";
}
