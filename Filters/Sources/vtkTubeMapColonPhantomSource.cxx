// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapColonPhantomSource.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPhantomOutputs.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapPatientOrientation.h"
#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomWall.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <sstream>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapColonPhantomSource, Seed, PolypDiameters, CollapsedSegments, FluidPools, FluidHU, RingSpacing,
  VerticesPerRing, GenerateVolume, VolumeSpacing, VolumeMargin, NoiseSigma, PatientPosition,
  ObliqueAngle);

namespace
{
tubemap::PhantomParameters MakeParameters(
  unsigned int seed, const std::vector<double>& polyps, int collapsedSegments, int fluidPools,
  double fluidHU)
{
  tubemap::PhantomParameters p;
  p.Seed = seed;
  p.PolypDiameters = polyps;
  p.CollapsedSegments = collapsedSegments;
  p.FluidPools = fluidPools;
  p.FluidHU = fluidHU;
  return p;
}

}

vtkTubeMapColonPhantomSource::vtkTubeMapColonPhantomSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(4);
  const tubemap::PhantomParameters parameters;
  this->Seed = static_cast<unsigned int>(parameters.Seed);
  this->PolypDiameters = parameters.PolypDiameters;
  this->CollapsedSegments = parameters.CollapsedSegments;
  this->FluidPools = parameters.FluidPools;
  this->FluidHU = parameters.FluidHU;
  const tubemap::vtkbridge::PhantomOutputOptions options;
  this->RingSpacing = options.RingSpacing;
  this->VerticesPerRing = options.VerticesPerRing;
  this->GenerateVolume = options.GenerateVolume;
  this->VolumeSpacing = options.VolumeSpacing;
  this->VolumeMargin = options.VolumeMargin;
  this->NoiseSigma = options.NoiseSigma;
  this->PatientPosition = options.PatientPosition;
  this->ObliqueAngle = options.ObliqueAngle;
}

void vtkTubeMapColonPhantomSource::GetOutputOptions(
  tubemap::vtkbridge::PhantomOutputOptions& options) const
{
  options.RingSpacing = this->RingSpacing;
  options.VerticesPerRing = this->VerticesPerRing;
  options.GenerateVolume = this->GenerateVolume;
  options.VolumeSpacing = this->VolumeSpacing;
  options.VolumeMargin = this->VolumeMargin;
  options.NoiseSigma = this->NoiseSigma;
  options.PatientPosition = this->PatientPosition;
  options.ObliqueAngle = this->ObliqueAngle;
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
      const tubemap::PhantomParameters p = MakeParameters(
        this->Seed, this->PolypDiameters, this->CollapsedSegments, this->FluidPools, this->FluidHU);
      tubemap::ValidatePhantomParameters(p);
      const tubemap::PhantomCenterline centerline(p);
      const tubemap::VolumeGrid grid = tubemap::vtkbridge::PhantomScannerGrid(centerline, p, this->PatientPosition,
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
  vtkPolyData* surfaceOut = vtkPolyData::GetData(outputVector, SurfacePort);
  vtkPolyData* centerlineOut = vtkPolyData::GetData(outputVector, CenterlinePort);
  vtkPolyData* polypsOut = vtkPolyData::GetData(outputVector, PolypsPort);
  vtkImageData* volumeOut = vtkImageData::GetData(outputVector, VolumePort);
  return tubemap::vtkbridge::RunRequest(
    this, { surfaceOut, centerlineOut, polypsOut, volumeOut }, [&]() {
    const tubemap::PhantomParameters p = MakeParameters(
        this->Seed, this->PolypDiameters, this->CollapsedSegments, this->FluidPools, this->FluidHU);
    tubemap::ValidatePhantomParameters(p);
    if (!tubemap::IsKnownPatientPosition(this->PatientPosition))
    {
      tubemap::AxialImageAxes(this->PatientPosition); // throws the clear message
    }
    const tubemap::PhantomCenterline centerline(p);
    const tubemap::PhantomWall wall(centerline, p);
    this->UpdateProgress(0.05);
    tubemap::vtkbridge::PhantomOutputOptions options;
    this->GetOutputOptions(options);
    const double surfaceShare = this->GenerateVolume ? 0.3 : 0.95;
    tubemap::vtkbridge::FillPhantomOutputs(centerline, wall, p, options, surfaceOut,
      centerlineOut, polypsOut, volumeOut,
      tubemap::vtkbridge::MakeProgress(this, 0.05, 0.05 + surfaceShare),
      tubemap::vtkbridge::MakeProgress(this, 0.05 + surfaceShare, 1.0));
  }, true, "phantom: ");
}
