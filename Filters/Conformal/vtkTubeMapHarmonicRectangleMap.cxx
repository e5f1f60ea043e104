// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapHarmonicRectangleMap.h"


#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapSurfaceToTarget.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapHarmonicRectangleMap);

void vtkTubeMapHarmonicRectangleMap::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* deformed = outputs[1];
  vtkPolyData* target = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* surface = RequirePolyData(
    inputs, 1, "surface", "connect output port 0 of vtkTubeMapSurfaceRicciFlow");
  Index n = 0;
  const TargetTriangulation t = ToTargetTriangulation(target, &n);
  const Polyline2 d2 = GetPlanarArray(target->GetPointData(), ArrayNames::RectangleCoordinates,
    static_cast<Index>(t.Mesh.Points.size()), "port 0: the output of vtkTubeMapTargetRicciFlow");
  const int sign2 = static_cast<int>(RequireFigure(target->GetFieldData(),
    ArrayNames::RicciOrientationSign, "port 0: the output of vtkTubeMapTargetRicciFlow"));
  const std::string surfaceWhat = "port 1: the output of vtkTubeMapSurfaceRicciFlow";
  const Polyline2 d1 = GetPlanarArray(surface->GetPointData(), ArrayNames::RectangleCoordinates,
    static_cast<Index>(surface->GetNumberOfPoints()), surfaceWhat);
  const std::vector<Index> loop = RequireIds(surface->GetFieldData(), BoundaryLoopName, surfaceWhat);
  if (static_cast<Index>(loop.size()) != n)
  {
    throw Error("the surface's boundary loop has " + std::to_string(loop.size()) +
      " vertices but the target was triangulated from a polygon of " + std::to_string(n) +
      "; they must correspond one to one (connect outputs of the same pipeline)");
  }
  Polyline2 boundaryD1(loop.size());
  for (size_t k = 0; k < loop.size(); ++k)
  {
    if (loop[k] < 0 || loop[k] >= static_cast<Index>(d1.size()))
    {
      throw Error("the surface's boundary loop names a vertex it does not have");
    }
    boundaryD1[k] = d1[static_cast<size_t>(loop[k])];
  }
  this->UpdateProgress(0.1);
  if (this->GetAbortExecute())
  {
    throw Aborted();
  }
  const DeformedTarget d = DeformTargetOntoRectangle(t, d2, sign2, boundaryD1);
  out->ShallowCopy(target);
  vtkFieldData* fd = OwnFieldData(out, target);
  AddPlanarArray(out->GetPointData(), ArrayNames::DeformedRectangleCoordinates, d.Positions);
  AddFigure(out->GetFieldData(), ArrayNames::HarmonicFolds, static_cast<double>(d.Folds));
  deformed->ShallowCopy(WithPlanarPoints(out, d.Positions));
}

void vtkTubeMapHarmonicRectangleMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
