// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapRendererBase.h"
#include "vtkTubeMapParallelGather.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapMapRayCaster.h"
#include "vtkTubeMapCoreBridge.h"

#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkShortArray.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
// A 3-component point array of the map as core points; throws naming the problem.
tubemap::Polyline3 VectorArray(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetPointData()->GetArray(name);
  if (!a)
  {
    std::ostringstream msg;
    msg << "the flattened mesh has no " << name << " point array"
        << (std::string(name) == tubemap::ArrayNames::CameraPosition
               ? " (the ray origin of each vertex: its skeleton point)"
               : " (the original 3D position of each vertex)");
    throw tubemap::Error(msg.str());
  }
  if (a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != mesh->GetNumberOfPoints())
  {
    std::ostringstream msg;
    msg << "the " << name << " point array has " << a->GetNumberOfTuples() << " tuples of "
        << a->GetNumberOfComponents() << " components; " << mesh->GetNumberOfPoints()
        << " tuples of 3 are needed";
    throw tubemap::Error(msg.str());
  }
  tubemap::Polyline3 out(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double t[3];
    a->GetTuple(i, t);
    out[static_cast<std::size_t>(i)] = tubemap::Vec3(t[0], t[1], t[2]);
  }
  return out;
}
}

vtkTubeMapMapRendererBase::vtkTubeMapMapRendererBase()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkTubeMapMapRendererBase::~vtkTubeMapMapRendererBase() = default;

void vtkTubeMapMapRendererBase::SetVolumeData(vtkImageData* volume)
{
  this->SetInputData(1, volume);
}

void vtkTubeMapMapRendererBase::SetVolumeConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkTubeMapMapRendererBase::SetColorTransferFunction(vtkColorTransferFunction* f)
{
  if (this->ColorTransferFunction != f)
  {
    this->ColorTransferFunction = f;
    this->Modified();
  }
}

vtkColorTransferFunction* vtkTubeMapMapRendererBase::GetColorTransferFunction()
{
  return this->ColorTransferFunction;
}

void vtkTubeMapMapRendererBase::SetScalarOpacity(vtkPiecewiseFunction* f)
{
  if (this->ScalarOpacity != f)
  {
    this->ScalarOpacity = f;
    this->Modified();
  }
}

vtkPiecewiseFunction* vtkTubeMapMapRendererBase::GetScalarOpacity()
{
  return this->ScalarOpacity;
}

vtkMTimeType vtkTubeMapMapRendererBase::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ColorTransferFunction)
  {
    t = std::max(t, this->ColorTransferFunction->GetMTime());
  }
  if (this->ScalarOpacity)
  {
    t = std::max(t, this->ScalarOpacity->GetMTime());
  }
  return t;
}

int vtkTubeMapMapRendererBase::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkTubeMapMapRendererBase::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // The image geometry depends on the mesh's bounds. When the mesh is already there (data set
  // with SetInputData, or an up-to-date upstream) it is announced here; otherwise RequestData
  // sets the whole extent once it has the mesh.
  int extent[6] = { 0, -1, 0, -1, 0, 0 };
  double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  if (mesh && mesh->GetNumberOfPoints() > 0 && mesh->GetNumberOfPolys() > 0)
  {
    try
    {
      const tubemap::TriMesh map = tubemap::vtkbridge::ToTriMesh(mesh);
      const tubemap::MapImageGeometry g = tubemap::ComputeMapImageGeometry(
        map, this->MmPerPixel, this->LongerSidePixels, this->MarginPixels);
      extent[1] = g.Width - 1;
      extent[3] = g.Height - 1;
      origin[0] = g.Origin[0];
      origin[1] = g.Origin[1];
      spacing[0] = spacing[1] = g.Spacing;
    }
    catch (const tubemap::Error&)
    {
      // Reported by RequestData.
    }
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 4);
  return 1;
}

int vtkTubeMapMapRendererBase::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The whole mesh and the whole volume, whatever part of the image is asked for (rays go
  // anywhere in the volume). Under ParaView's MPI server the mesh's pieces are asked for as
  // usual and gathered to rank 0 in RequestData instead: asking every rank for the whole mesh
  // would have every rank compute the whole map upstream.
  vtkInformation* meshInfo = inputVector[0]->GetInformationObject(0);
  if (meshInfo && !tubemap::vtkbridge::ParallelInputs::Applies(outputVector))
  {
    meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    meshInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* volInfo = inputVector[1]->GetInformationObject(0);
    if (volInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      volInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        volInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

int vtkTubeMapMapRendererBase::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h); image outputs are
  // shared out to the ranks by extent when `parallel` goes out of scope.
  tubemap::vtkbridge::ParallelInputs parallel(this, inputVector, outputVector);
  if (!parallel.ComputesHere())
  {
    return 1;
  }
  inputVector = parallel.Inputs();
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  output->Initialize();
  this->NumberOfMapPixels = this->NumberOfFallbackPixels = this->NumberOfLowOpacityPixels = 0;
  this->LastRenderSeconds = 0.0;
  if (tubemap::vtkbridge::UpstreamAborted(this))
  {
    // The map (or another input) was aborted: stop as it did, without an error, and pass the
    // abort on downstream. Only the computing rank is here, after the collectives.
    this->SetAbortExecute(1);
    return 1;
  }
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* volumeData =
    inputVector[1]->GetNumberOfInformationObjects() > 0 ? vtkImageData::GetData(inputVector[1]) : nullptr;
  try
  {
    if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfPolys() == 0)
    {
      throw tubemap::Error("the flattened mesh is empty (no points or no triangles)");
    }
    tubemap::MapRenderInput input;
    input.Map = tubemap::vtkbridge::ToTriMesh(mesh);
    input.Position3D = VectorArray(mesh, tubemap::ArrayNames::Position3D);
    input.CameraPosition = VectorArray(mesh, tubemap::ArrayNames::CameraPosition);

    tubemap::MapRenderOptions o;
    o.Mode = static_cast<tubemap::MapRenderMode>(this->Mode);
    const bool volumeMode = this->Mode == Isosurface || this->Mode == DirectVolume;
    o.WallValue = this->WallValue;
    o.MmPerPixel = this->MmPerPixel;
    o.LongerSidePixels = this->LongerSidePixels;
    o.Supersampling = this->Supersampling;
    o.MarginPixels = this->MarginPixels;
    o.StepFactor = this->StepFactor;
    o.RefineSteps = this->RefineSteps;
    o.FarFactor = this->FarFactor;
    o.FarOffset = this->FarOffset;
    o.Lighting.Ambient = this->Ambient;
    o.Lighting.Diffuse = this->Diffuse;
    o.Lighting.Specular = this->Specular;
    o.Lighting.SpecularPower = this->SpecularPower;
    o.SurfaceColor = tubemap::Vec3(this->SurfaceColor[0], this->SurfaceColor[1], this->SurfaceColor[2]);
    o.Background = tubemap::Vec3(this->Background[0], this->Background[1], this->Background[2]);
    o.OpacityUnitDistance = this->OpacityUnitDistance;
    o.ShadeVolume = this->ShadeVolume;
    o.EarlyTermination = this->EarlyTermination;
    o.SobelGradient = this->SobelGradient;
    o.CurvatureRange = this->CurvatureRange;
    o.MaxOutsideFraction = this->MaxOutsideFraction;
    if (this->ColorTransferFunction && this->ColorTransferFunction->GetSize() > 0)
    {
      std::vector<std::array<double, 4>> nodes;
      for (int i = 0; i < this->ColorTransferFunction->GetSize(); ++i)
      {
        double v[6];
        this->ColorTransferFunction->GetNodeValue(i, v);
        nodes.push_back({ v[0], v[1], v[2], v[3] });
      }
      o.ColorFunction = tubemap::MapTransferFunction::Color(nodes);
    }
    if (this->ScalarOpacity && this->ScalarOpacity->GetSize() > 0)
    {
      std::vector<std::array<double, 2>> nodes;
      for (int i = 0; i < this->ScalarOpacity->GetSize(); ++i)
      {
        double v[4];
        this->ScalarOpacity->GetNodeValue(i, v);
        nodes.push_back({ v[0], v[1] });
      }
      o.OpacityFunction = tubemap::MapTransferFunction::Opacity(nodes);
    }

    // The volume, sampled in place where the type allows.
    tubemap::MapVolume volume;
    std::vector<float> converted;
    const bool useVolume = volumeMode && volumeData;
    if (volumeMode && !volumeData)
    {
      o.Mode = tubemap::MapRenderMode::MeshShading; // no volume: render the mesh
    }
    if (useVolume)
    {
      vtkDataArray* scalars = volumeData->GetPointData()->GetScalars();
      if (!scalars)
      {
        std::ostringstream msg;
        msg << "the volume has no point scalars (HU values)";
        if (volumeData->GetPointData()->GetNumberOfArrays() > 0)
        {
          msg << "; it has " << volumeData->GetPointData()->GetNumberOfArrays()
              << " point array(s) but none is the active scalars";
        }
        throw tubemap::Error(msg.str());
      }
      if (scalars->GetNumberOfComponents() != 1)
      {
        std::ostringstream msg;
        msg << "the volume scalars have " << scalars->GetNumberOfComponents()
            << " components; one (HU) is needed";
        throw tubemap::Error(msg.str());
      }
      int ext[6];
      volumeData->GetExtent(ext);
      const std::array<int, 3> dims{ { ext[1] - ext[0] + 1, ext[3] - ext[2] + 1,
        ext[5] - ext[4] + 1 } };
      if (scalars->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2])
      {
        throw tubemap::Error("the volume's scalars do not match its extent");
      }
      double origin[3];
      volumeData->TransformIndexToPhysicalPoint(ext[0], ext[2], ext[4], origin);
      const double* sp = volumeData->GetSpacing();
      Eigen::Matrix3d dir;
      vtkMatrix3x3* m = volumeData->GetDirectionMatrix();
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          dir(r, c) = m->GetElement(r, c);
        }
      }
      const tubemap::Vec3 org(origin[0], origin[1], origin[2]);
      const tubemap::Vec3 spacing(sp[0], sp[1], sp[2]);
      if (auto* f = vtkFloatArray::FastDownCast(scalars))
      {
        volume = tubemap::MapVolume(dims, org, spacing, dir, f->GetPointer(0), tubemap::MapVoxelType::Float32);
      }
      else if (auto* s = vtkShortArray::FastDownCast(scalars))
      {
        volume = tubemap::MapVolume(dims, org, spacing, dir, s->GetPointer(0), tubemap::MapVoxelType::Int16);
      }
      else if (auto* u = vtkUnsignedShortArray::FastDownCast(scalars))
      {
        volume = tubemap::MapVolume(dims, org, spacing, dir, u->GetPointer(0), tubemap::MapVoxelType::UInt16);
      }
      else
      {
        converted.resize(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
        for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
        {
          converted[static_cast<std::size_t>(i)] = static_cast<float>(scalars->GetComponent(i, 0));
        }
        volume = tubemap::MapVolume(dims, org, spacing, dir, converted.data(), tubemap::MapVoxelType::Float32);
      }
    }

    const tubemap::MapRayCaster caster(input, useVolume ? &volume : nullptr, o);
    const tubemap::MapImageGeometry& g = caster.Geometry();
    const int extent[6] = { 0, g.Width - 1, 0, g.Height - 1, 0, 0 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    output->SetExtent(const_cast<int*>(extent));
    output->SetOrigin(g.Origin[0], g.Origin[1], 0.0);
    output->SetSpacing(g.Spacing, g.Spacing, 1.0);
    const vtkIdType n = static_cast<vtkIdType>(g.NumberOfPixels());
    vtkNew<vtkUnsignedCharArray> rgba;
    rgba->SetName(tubemap::ArrayNames::RGBA);
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(n);
    output->GetPointData()->SetScalars(rgba);
    float* hits = nullptr;
    std::int32_t* tris = nullptr;
    if (this->GenerateHitPoints)
    {
      vtkNew<vtkFloatArray> a;
      a->SetName(tubemap::ArrayNames::HitPoint);
      a->SetNumberOfComponents(3);
      a->SetNumberOfTuples(n);
      output->GetPointData()->AddArray(a);
      hits = a->GetPointer(0);
    }
    if (this->GenerateTriangleIds)
    {
      vtkNew<vtkIntArray> a;
      a->SetName(tubemap::ArrayNames::TriangleId);
      a->SetNumberOfTuples(n);
      output->GetPointData()->AddArray(a);
      static_assert(sizeof(int) == sizeof(std::int32_t), "int must be 32 bits");
      tris = reinterpret_cast<std::int32_t*>(a->GetPointer(0));
    }
    tubemap::MapRenderStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    this->UpdateProgress(0.0);
    if (!this->RenderImage(caster, useVolume ? &volume : nullptr, rgba->GetPointer(0), hits, tris, stats))
    {
      output->Initialize();
      return this->GetAbortExecute() ? 1 : 0;
    }
    this->LastRenderSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    this->UpdateProgress(1.0);
    this->NumberOfMapPixels = stats.MapPixels;
    this->NumberOfFallbackPixels = stats.FallbackPixels;
    this->NumberOfLowOpacityPixels = stats.LowOpacityPixels;
  }
  catch (const tubemap::Aborted&)
  {
    output->Initialize();
    return 1;
  }
  catch (const tubemap::Error& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory for the map image");
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkTubeMapMapRendererBase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* modes[] = { "Isosurface", "DirectVolume", "MeshShading", "MeshCurvature" };
  os << indent << "Mode: " << modes[this->Mode] << "\n";
  tubemap::vtkbridge::PrintProperties(os, indent,
    "WallValue MmPerPixel LongerSidePixels Supersampling MarginPixels StepFactor RefineSteps",
    this->WallValue, this->MmPerPixel, this->LongerSidePixels, this->Supersampling,
    this->MarginPixels, this->StepFactor, this->RefineSteps);
  os << indent << "FarFactor: " << this->FarFactor << ", FarOffset: " << this->FarOffset << "\n";
  os << indent << "Ambient / Diffuse / Specular / SpecularPower: " << this->Ambient << " / "
     << this->Diffuse << " / " << this->Specular << " / " << this->SpecularPower << "\n";
  tubemap::vtkbridge::PrintProperties(os, indent,
    "SurfaceColor OpacityUnitDistance ShadeVolume EarlyTermination SobelGradient CurvatureRange "
    "MaxOutsideFraction GenerateHitPoints GenerateTriangleIds NumberOfMapPixels "
    "NumberOfFallbackPixels",
    this->SurfaceColor, this->OpacityUnitDistance, this->ShadeVolume, this->EarlyTermination,
    this->SobelGradient, this->CurvatureRange, this->MaxOutsideFraction, this->GenerateHitPoints,
    this->GenerateTriangleIds, this->NumberOfMapPixels, this->NumberOfFallbackPixels);
}
