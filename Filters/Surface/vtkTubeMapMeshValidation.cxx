// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMeshValidation.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapMeshPreparation.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapMeshValidation, MergeTolerance, FailOnProblems,
  RequireGenusZero, RepairNonManifold);

void vtkTubeMapMeshValidation::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* output = outputs[0];
  vtkPolyData* input = vtkPolyData::GetData(inputs[0]);
  if (!input || input->GetNumberOfPoints() == 0 ||
    input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    throw Error("the surface is empty (no points or no polygons)");
  }
  // Polygons with more than three points and strips are triangulated first (the core takes
  // triangles).
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  vtkPolyData* tri = triangles->GetOutput();
  MeshValidationOptions options;
  options.MergeTolerance = this->MergeTolerance;
  // The one-step map's preparation (one function): validation, and with RepairNonManifold the
  // repair of isolated non-manifold edges and vertices and a second validation.
  const PreparedMesh prepared =
    ValidateAndRepairNonManifold(ToTriMesh(tri), this->RepairNonManifold, options, MakeProgress(this));
  const MeshValidation& v = prepared.Validation;
  const NonManifoldRepair& nm = prepared.NonManifold;
  const MeshReport& r = v.Report;
  const std::string problems = DescribeMeshProblems(r, this->RequireGenusZero);
  if (this->FailOnProblems && !problems.empty())
  {
    throw Error("unusable surface: " + problems);
  }
  output->ShallowCopy(FromTriMesh(v.Mesh));
  // Keep the point data of the points that survived (the first input point of each merge);
  // not after a non-manifold repair, which renumbers the points.
  if (!nm.Changed)
  {
    vtkPointData* inPD = tri->GetPointData();
    vtkPointData* outPD = output->GetPointData();
    outPD->CopyAllocate(inPD, static_cast<vtkIdType>(v.Mesh.Points.size()));
    std::vector<char> done(v.Mesh.Points.size(), 0);
    for (size_t i = 0; i < v.PointMap.size(); ++i)
    {
      const Index o = v.PointMap[i];
      if (o >= 0 && !done[static_cast<size_t>(o)])
      {
        outPD->CopyData(inPD, static_cast<vtkIdType>(i), static_cast<vtkIdType>(o));
        done[static_cast<size_t>(o)] = 1;
      }
    }
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkFieldData* fd = output->GetFieldData();
  const std::pair<const char*, double> figures[] = {
    { "Validation.InputPoints", static_cast<double>(r.InputPoints) },
    { "Validation.InputTriangles", static_cast<double>(r.InputTriangles) },
    { "Validation.Points", static_cast<double>(r.Points) },
    { "Validation.Triangles", static_cast<double>(r.Triangles) },
    { "Validation.MergedPoints", static_cast<double>(r.MergedPoints) },
    { "Validation.ZeroAreaTriangles", static_cast<double>(r.ZeroAreaTriangles) },
    { "Validation.BoundaryEdges", static_cast<double>(r.BoundaryEdges) },
    { "Validation.BoundaryLoops", static_cast<double>(r.BoundaryLoops) },
    { "Validation.NonManifoldEdges", static_cast<double>(r.NonManifoldEdges) },
    { "Validation.NonManifoldVertices", static_cast<double>(r.NonManifoldVertices) },
    { "Validation.Components", static_cast<double>(r.Components) },
    { "Validation.EulerCharacteristic", static_cast<double>(r.EulerCharacteristic) },
    { "Validation.Genus", static_cast<double>(r.Genus) },
    { "Validation.FlippedTriangles", static_cast<double>(r.FlippedTriangles) },
    { "Validation.NonFinitePoints", static_cast<double>(r.NonFinitePoints) },
    { "Validation.InputNonManifoldEdges", static_cast<double>(prepared.Input.NonManifoldEdges) },
    { "Validation.InputNonManifoldVertices", static_cast<double>(prepared.Input.NonManifoldVertices) },
    { "Validation.NonManifoldRepaired", nm.Changed ? 1.0 : 0.0 },
    { "Validation.FinTrianglesRemoved", static_cast<double>(nm.FinTrianglesRemoved) },
    { "Validation.VerticesSplit", static_cast<double>(nm.VerticesSplit) },
  };
  for (const auto& f : figures)
  {
    AddFigure(fd, f.first, f.second);
  }
  vtkNew<vtkStringArray> text;
  text->SetName("Validation.Problems");
  text->InsertNextValue(problems);
  fd->RemoveArray("Validation.Problems");
  fd->AddArray(text);
}
