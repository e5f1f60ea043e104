// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapLongEdgeRefinement
 * @brief Bisects edges much longer than the median (decimators' needles) before the map, the
 * surface's shape unchanged (tubemapLongEdgeRefinement.h explains why).
 *
 * Runs tubemap::RefineLongEdges as the one-step vtkTubeMapContextPreservingMap does after its
 * topology repair (its RefineEdgesLongerThan, default 4), so a chain of step filters maps the
 * same mesh.
 * Input: the closed mesh (vtkTubeMapTopologyRepair's output, triangles).
 * Output: the refined mesh: the input's vertices with their ids and positions, then the new
 * midpoints; the input passed through unchanged (same points, cells and arrays) when no edge is
 * longer than the threshold. Point data is not carried when vertices are added. Field data:
 * Refinement.EdgesSplit, Refinement.LongEdgesBefore, Refinement.MedianEdgeLength,
 * Refinement.Threshold, Refinement.LongestBefore, Refinement.LongestAfter (mesh units),
 * Refinement.Changed (0/1).
 * Parameters: MaxEdgeFactor (4: split edges longer than 4 x the median edge length; 0: off, the
 * input passes through).
 * Failure modes (vtkErrorMacro, empty output): no triangles, a non-finite point, a runaway
 * refinement (more than 10 x the input's vertices added).
 */
#ifndef vtkTubeMapLongEdgeRefinement_h
#define vtkTubeMapLongEdgeRefinement_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapLongEdgeRefinement : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapLongEdgeRefinement, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetClampMacro(MaxEdgeFactor, double, 0.0, 1e6);

protected:
  vtkTubeMapLongEdgeRefinement() = default;
  ~vtkTubeMapLongEdgeRefinement() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  double MaxEdgeFactor = 4.0;
};

#endif
