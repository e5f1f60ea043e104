// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMeshValidation
 * @brief Cleans and checks a surface mesh before slicing (paper section 4.1 needs a closed
 * genus-0 surface).
 *
 * Input: vtkPolyData with polygons or triangle strips (both are triangulated).
 * Output: the cleaned mesh: duplicate points merged (MergeTolerance x bounding-box diagonal),
 * degenerate (repeated-index or zero-area) and duplicate triangles dropped, unreferenced points
 * removed, orientation made consistent and outward. Point data of surviving points is kept.
 * Field data: Validation.InputPoints, .InputTriangles, .Points, .Triangles, .MergedPoints,
 * .ZeroAreaTriangles, .BoundaryEdges, .BoundaryLoops, .NonManifoldEdges, .NonManifoldVertices,
 * .Components, .EulerCharacteristic, .Genus (-1 when undefined), .FlippedTriangles,
 * .NonFinitePoints, and Validation.Problems (a string, empty when usable).
 *
 * Parameters: MergeTolerance (1e-7, relative), FailOnProblems (on: an unusable mesh is an error
 * that names the problem, e.g. "open boundary with 3 loops", "2 components", "genus 1"),
 * RequireGenusZero (off: a closed mesh of higher genus passes, for vtkTubeMapTopologyRepair),
 * RepairNonManifold (off; the one-step map's Repair does it: isolated non-manifold edges and
 * vertices, e.g. a decimator's dangling fin, are repaired and the mesh validated again, by the
 * one-step map's function tubemap::ValidateAndRepairNonManifold; too many defects are an error
 * naming them). The Validation.* counts are then the repaired mesh's; the input's non-manifold
 * counts are Validation.InputNonManifoldEdges / .InputNonManifoldVertices, and
 * Validation.NonManifoldRepaired, .FinTrianglesRemoved, .VerticesSplit say what changed (the
 * point data is not passed on when it did: the repair renumbers the points).
 */
#ifndef vtkTubeMapMeshValidation_h
#define vtkTubeMapMeshValidation_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapMeshValidation : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapMeshValidation, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkTubeMapSetGetBooleanMacro(FailOnProblems);
  vtkTubeMapSetGetBooleanMacro(RequireGenusZero);
  vtkTubeMapSetGetBooleanMacro(RepairNonManifold);

protected:
  vtkTubeMapMeshValidation() : vtkTubeMapGlobalFilter(1, 1, false) {}
  ~vtkTubeMapMeshValidation() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  double MergeTolerance = 1e-7;
  bool FailOnProblems = true;
  bool RequireGenusZero = false;
  bool RepairNonManifold = false;
};

#endif
