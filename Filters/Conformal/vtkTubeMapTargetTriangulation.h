// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapTargetTriangulation
 * @brief S2: the refined constrained Delaunay triangulation of the map's boundary polygon
 * (paper section 5.2, the target domain).
 *
 * Runs tubemap::TriangulateTargetDomain (step 2 of tubemap::MapSurfaceToTarget) with the
 * one-step filter's defaults, and tubemap::TargetCornerPositions for the corners of phi2.
 *
 * Input port 0: the boundary polygon, output port 1 of vtkTubeMapBoundaryPlacement: one closed
 * polygon in z = 0 (mm) in the order of the disk's boundary loop, with point data VertexId (the
 * disk vertex) and CornerId (-1, or 0..3).
 * Output: the triangulation S2 (triangles, z = 0; points 0 .. n-1 are the polygon's, in order,
 * then the Steiner points). Field data: BoundaryLoop (target vertex ids: the polygon vertices in
 * order with the boundary Steiner points between them), Corners (the four corners' target ids
 * = their polygon positions), Target.PolygonVertices (n), Target.BoundarySteinerVertex,
 * Target.BoundarySteinerEdge (polygon edge k, from vertex k to k + 1), Target.BoundarySteiner
 * Parameter (t in (0, 1) along it), Target.MinAngle (degrees, over all triangles),
 * Target.SteinerPoints, Target.BadTriangles (below MinAngle), Target.Seconds.
 * Parameters: MinAngle (20 degrees, in [0, 34]; 0 = no angle refinement), EdgeFactor (2: longest
 * edge = EdgeFactor x the polygon's mean edge length; 0 = no size bound), SplitBoundary (on:
 * Steiner points on the polygon's edges, see tubemapSurfaceToTarget.h for why).
 * Failure modes (vtkErrorMacro, empty output): no polygon cell, fewer than 3 vertices, a
 * non-simple polygon, missing VertexId/CornerId point data, corners that are not four distinct
 * polygon vertices in loop order. Progress during the refinement; an abort leaves an empty
 * output.
 */
#ifndef vtkTubeMapTargetTriangulation_h
#define vtkTubeMapTargetTriangulation_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapTargetTriangulation : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapTargetTriangulation, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetClampMacro(MinAngle, double, 0.0, 34.0);
  vtkTubeMapSetGetClampMacro(EdgeFactor, double, 0.0, 1e6);
  vtkTubeMapSetGetBooleanMacro(SplitBoundary);

protected:
  vtkTubeMapTargetTriangulation() = default;
  ~vtkTubeMapTargetTriangulation() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  double MinAngle = 20.0;
  double EdgeFactor = 2.0;
  bool SplitBoundary = true;
};

#endif
