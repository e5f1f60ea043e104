// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapWallCoverage
 * @brief Which parts of the colon wall a fly-through shows (occlusion by folds), per face, and
 * the connected patches it misses.
 *
 * A thin wrapper over tubemap::reading::ComputeWallCoverage (Filters/Core/Reading/
 * tubemapWallCoverage.h, where the definitions are: a face is seen from a camera within
 * ViewDistance, inside its view cone, facing it, with no wall triangle between; tested by ray
 * casting against a bounding-volume hierarchy of the wall).
 *
 * Inputs:
 *  - port 0, vtkPolyData: the wall, triangles (mm). A `tubemap map` output (map.vtp, or the
 *    map filters' output) is taken at its 3D positions (point array Position3D) and its seam's
 *    duplicated vertices are identified through OriginalVertexId, so a patch is not cut by the
 *    seam; any other surface at its points.
 *  - port 1, vtkPolyData: the antegrade cameras (vtkTubeMapFlyThroughPath's output 0: a polyline
 *    with CameraDirection, CameraUp, CameraFieldOfView).
 *  - port 2 (optional), vtkPolyData: the retrograde cameras (its output 1).
 *
 * Output 0 (WallPort, vtkPolyData): the wall as given (its points, cells and arrays), plus cell data
 * Visibility (0 unseen, 1 antegrade, 2 retrograde, 3 both; unsigned char) and UnseenPatchId
 * (index of the face's unseen patch of at least MinPatchArea, largest first; -1 none); field data
 * Coverage.Antegrade, Coverage.Retrograde, Coverage.Both (seen in at least one direction),
 * Coverage.BothDirections (seen in each) as fractions of the wall's area, and
 * Coverage.UnseenPatches. Names in tubemapArrayNames.h.
 *
 * Output 1 (UnseenPatchesPort, vtkPolyData): one vertex per unseen patch, largest first (the
 * index is the faces' UnseenPatchId), at its wall point, with point data UnseenPatchArea (mm^2),
 * UnseenPatchFace, UnseenPatchFaceCount, MapPosition (the centroid of that face on the map, as
 * coverage.json's map_xy; NaN when the wall is not a map), and the camera that sees it:
 * CameraPosition, CameraDirection, CameraUp, CameraFieldOfView, ArcLength,
 * UnseenPatchLineOfSight (0: no path position has a line of sight, the nearest is aimed at it),
 * UnseenPatchAntegrade (1: from the antegrade path). What coverage.json's unseen_patches list.
 *
 * Parameters: ViewDistance (mm, default 60, in (0, 1e4]); MinPatchArea (mm^2, default 10, in
 * [0, 1e9]).
 *
 * Failure modes (vtkErrorMacro naming the problem, empty output): no wall or no triangles, a
 * non-triangle cell, non-finite points, no antegrade camera, a path without the camera arrays,
 * a non-unit camera direction, a field of view outside (0, 180).
 */
#ifndef vtkTubeMapWallCoverage_h
#define vtkTubeMapWallCoverage_h

#include "tubemapFiltersModule.h"

#include "vtkTubeMapGlobalFilter.h"
#include "vtkTubeMapSetGet.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapWallCoverage : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapWallCoverage, vtkTubeMapGlobalFilter);

  enum Ports { WallPort = 0, UnseenPatchesPort = 1 };

  vtkTubeMapSetGetClampMacro(ViewDistance, double, 1e-3, 1e4);
  vtkTubeMapSetGetClampMacro(MinPatchArea, double, 0.0, 1e9);

  /// The antegrade (port 1) and retrograde (port 2, optional) camera paths.
  void SetAntegradeConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetRetrogradeConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }

protected:
  vtkTubeMapWallCoverage();
  ~vtkTubeMapWallCoverage() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  double ViewDistance = 60.0;
  double MinPatchArea = 10.0;
};

#endif
