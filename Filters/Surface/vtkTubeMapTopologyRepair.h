// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapTopologyRepair
 * @brief Removes handles so that a closed surface becomes genus 0 (needed by the slicing of
 * paper section 4.1; real colon segmentations carry handles where two loops of bowel touch).
 *
 * Each handle is cut along the shortest non-separating cycle around it and both rims are capped
 * (tubemap::RepairTopology: the smallest local change; see its header for why). A genus-0 input
 * passes through unchanged (same points and triangles).
 * Input: a closed, manifold, oriented mesh (vtkTubeMapMeshValidation's output).
 * Output: the genus-0 mesh (point data is not carried: the vertex set changes). Field data:
 * Repair.GenusBefore, Repair.GenusAfter, Repair.Handles, Repair.LoopLength (mm, sum),
 * Repair.FacesAdded, Repair.VerticesAdded, Repair.AreaAffected (mm^2), Repair.Changed (0/1).
 * Parameters: MaxHandles (64: more is refused as "not a colon").
 * Failure modes: an open or non-manifold mesh, more handles than MaxHandles.
 */
#ifndef vtkTubeMapTopologyRepair_h
#define vtkTubeMapTopologyRepair_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapTopologyRepair : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapTopologyRepair, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetClampMacro(MaxHandles, vtkIdType, 0, 100000);

protected:
  vtkTubeMapTopologyRepair() : vtkTubeMapGlobalFilter(1, 1, false) {}
  ~vtkTubeMapTopologyRepair() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  vtkIdType MaxHandles = 64;
};

#endif
