// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSurfaceSlicing
 * @brief Slices a closed genus-0 surface open into a topological disk (paper section 4.1).
 *
 * Dijkstra shortest path (edge weight = edge length, no extra penalty) from the vertex nearest
 * the centerline's first point to the vertex nearest its last point (or, with TargetFarthest,
 * the vertex farthest from the source); one face is removed at each end (two holes) and the mesh
 * is cut along the path, duplicating its vertices (tubemap::SliceSurface).
 *
 * Input port 0: the closed genus-0 mesh (vtkTubeMapTopologyRepair's output). Input port 1: the 3D
 * centerline in the same frame.
 * Output: the disk (one boundary loop, Euler characteristic 1). Point data: OriginalVertexId (id
 * in the closed mesh), SideLabel (0 = original M0, 1 = duplicate), CornerId (-1, or 0..3: path
 * start/end on side 0, path end/start on side 1). Field data: BoundaryLoop (disk ids,
 * counter-clockwise seen from outside, from corner 0), CutPath, CutPathDuplicate, Corners,
 * RemovedFaces, Slicing.CutLength (mm), Slicing.EulerCharacteristic, Slicing.BoundaryLoops.
 * Failure modes: a mesh that is not closed/manifold/genus 0, a centerline far from the surface
 * ("is it in the mesh's frame?"), a degenerate path.
 */
#ifndef vtkTubeMapSurfaceSlicing_h
#define vtkTubeMapSurfaceSlicing_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSurfaceSlicing : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSurfaceSlicing, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetBooleanMacro(TargetFarthest);

  void SetCenterlineConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

protected:
  vtkTubeMapSurfaceSlicing() : vtkTubeMapGlobalFilter(2, 1, false) {}
  ~vtkTubeMapSurfaceSlicing() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  bool TargetFarthest = false;
};

#endif
