// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMidlineJSONReader.h"
#include "vtkTubeMapPrintProperties.h"
#include "vtkTubeMapSurfaceReader.h"

#include "vtkTubeMapCoreBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapMidlineJSON.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapMidlineJSONReader, FileName);

vtkPolyDataAlgorithm* vtkTubeMapMidlineJSONReader::NewCenterlineReader(const char* fileName)
{
  const std::string name = fileName ? fileName : "";
  if (name.size() >= 5 && name.compare(name.size() - 5, 5, ".json") == 0)
  {
    vtkTubeMapMidlineJSONReader* r = vtkTubeMapMidlineJSONReader::New();
    r->SetFileName(fileName);
    return r;
  }
  vtkTubeMapSurfaceReader* r = vtkTubeMapSurfaceReader::New();
  r->SetFileName(fileName);
  return r;
}

vtkTubeMapMidlineJSONReader::vtkTubeMapMidlineJSONReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkTubeMapMidlineJSONReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->FileName.empty())
  {
    vtkErrorMacro("no midline JSON file name given");
    return 0;
  }
  try
  {
    const tubemap::Midline midline = tubemap::ReadMidlineJSON(this->FileName);
    if (midline.Points.size() < 2)
    {
      vtkErrorMacro("midline '" << this->FileName << "' has " << midline.Points.size()
                                << " point(s); a polyline needs at least 2");
      return 0;
    }
    output->ShallowCopy(tubemap::vtkbridge::FromPolyline(midline.Points));
    if (!midline.Tangents.empty())
    {
      tubemap::vtkbridge::AddVectorArray(output->GetPointData(), "Tangents", midline.Tangents);
    }
    if (!midline.Normals.empty())
    {
      tubemap::vtkbridge::AddVectorArray(output->GetPointData(), "Normals", midline.Normals);
    }
    std::vector<double> arc(midline.Points.size(), 0.0);
    for (size_t i = 1; i < arc.size(); ++i)
    {
      arc[i] = arc[i - 1] + (midline.Points[i] - midline.Points[i - 1]).norm();
    }
    tubemap::vtkbridge::AddScalarArray(output->GetPointData(), tubemap::ArrayNames::ArcLength, arc);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot read midline '" << this->FileName << "': " << e.what());
    output->Initialize();
    return 0;
  }
  return 1;
}
