// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMapNavigation
 * @brief The navigation link between the 3D view and the map: 3D points (a polyp centre, an
 * endoscope path) to map coordinates, and map points back to the 3D surface point and its camera.
 *
 * A thin wrapper over tubemap::MapNavigation (Filters/Core/Pipeline/tubemapMapNavigation.h: the
 * exact definitions, the grids, the tie rules).
 *
 * Inputs:
 * - port 0, vtkPolyData: the flattened map as vtkTubeMapContextPreservingMap's Map output (port
 *   0) writes it: points (u, v, 0) in mm, triangles only, point data Position3D (3 components,
 *   the original surface position, mm) and CameraPosition (3 components, the skeleton point of
 *   section 5.3).
 * - port 1, vtkPointSet: the points to map. SurfaceToMap and RayToMap read their 3D coordinates
 *   (mm, the surface's frame); RayToMap also reads the 3-component point array named
 *   RayDirectionArrayName (default "RayDirection"); MapToSurface and MapToMap read (x, y) as a
 *   map position (z is ignored). A vtkPolyData keeps its vertices and lines (a path stays a polyline); any
 *   other point set gets one vertex per point.
 *
 * Output, vtkPolyData, one point per input point in input order, the input's point data passed:
 * - SurfaceToMap (0, default) and RayToMap (1): points at the map position (u, v, 0).
 * - MapToSurface (2): points at the 3D surface point.
 * - MapToMap (3): a point on one map of a supine/prone pair to the other map and the other
 *   scan's wall. The map must carry the correspondence of `tubemap register` (its
 *   supine_map.vtp or prone_map.vtp: point data RegisteredPosition3D, RegisteredMapPosition,
 *   RegistrationValid). Points at the other map's position (u, v, 0); point data added besides
 *   those of MapToSurface: RegisteredMapPosition, RegisteredPosition3D (the other wall's point),
 *   RegistrationValid (1: the point is on this map and its triangle's corners all have a valid
 *   correspondence; 0: NaN values) and RegistrationAcrossCut (1: the triangle straddles the other
 *   map's cut, its heaviest corner's (u, v) is used). The corners' correspondences are
 *   interpolated with the point's barycentric weights (tubemap::CarryMapPoint,
 *   Filters/Core/Registration/tubemapMapCorrespondence.h). Field data also
 *   Navigation.RegisteredPoints.
 * Point data added: InputPoint (the query point), MapPosition (u, v, 0), SurfacePoint (3D),
 * CameraPosition (the interpolated camera), MapTriangleId (the map triangle, -1 when invalid),
 * Barycentric (3 weights of that triangle), SurfaceDistance (3D modes: query to surface point,
 * mm; the ray length in RayToMap) or MapDistance (MapToSurface: 0 inside the map, the snap
 * distance otherwise), NavigationValid (1 found, 0 not; an invalid point's coordinates and values
 * are NaN); on a whole-colon map (cell data ColonSegmentId, `tubemap map --whole-colon`) also
 * ColonSegmentId, the colon segment of the point's triangle (-1 when invalid). Field data:
 * Navigation.ValidPoints, Navigation.InvalidPoints.
 *
 * Parameters: Mode (SurfaceToMap); MapSnapDistance (1 mm: map points outside the map but this
 * close snap onto it); MaxSurfaceDistance (0 = no limit, mm: 3D points or ray hits farther are
 * invalid); RayDirectionArrayName ("RayDirection").
 *
 * Failure modes (vtkErrorMacro naming the problem, empty output): no map or no points input, a
 * map without Position3D or CameraPosition (or with the wrong component count), cells other than
 * triangles, a non-finite map position, RayToMap without the direction array, MapToMap on a map
 * without the correspondence arrays (or with the wrong component counts). Points that cannot
 * be mapped (outside the map, a ray that hits nothing, farther than MaxSurfaceDistance, NaN) do
 * not fail the run: they are flagged NavigationValid = 0 and a warning gives their count.
 *
 * The search structure is built once per map (rebuilt when input 0 or the parameters change),
 * so moving only the points (a "you are here" marker) costs just the queries. Progress is
 * reported and abort honoured every 4096 points.
 */
#ifndef vtkTubeMapMapNavigation_h
#define vtkTubeMapMapNavigation_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

#include <string>

class TUBEMAPFILTERS_EXPORT vtkTubeMapMapNavigation : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapMapNavigation, vtkTubeMapGlobalFilter);

  enum Modes { SurfaceToMap = 0, RayToMap = 1, MapToSurface = 2, MapToMap = 3 };
  vtkTubeMapSetGetClampMacro(Mode, int, SurfaceToMap, MapToMap);
  void SetModeToSurfaceToMap() { this->SetMode(SurfaceToMap); }
  void SetModeToRayToMap() { this->SetMode(RayToMap); }
  void SetModeToMapToSurface() { this->SetMode(MapToSurface); }
  void SetModeToMapToMap() { this->SetMode(MapToMap); }

  vtkTubeMapSetGetClampMacro(MapSnapDistance, double, 0.0, 1e6);
  vtkTubeMapSetGetClampMacro(MaxSurfaceDistance, double, 0.0, 1e12);
  vtkTubeMapSetGetStringMacro(RayDirectionArrayName);

  /// The map (port 0) and the points (port 1).
  void SetMapConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(0, o); }
  void SetPointsConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetPointsData(vtkDataObject* d) { this->SetInputData(1, d); }

  /// Counts of the last run.
  vtkGetMacro(NumberOfValidPoints, vtkIdType);
  vtkGetMacro(NumberOfInvalidPoints, vtkIdType);
  /// MapToMap: the points with a valid correspondence in the last run.
  vtkGetMacro(NumberOfRegisteredPoints, vtkIdType);

protected:
  vtkTubeMapMapNavigation();
  ~vtkTubeMapMapNavigation() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  int Mode = SurfaceToMap;
  double MapSnapDistance = 1.0;
  double MaxSurfaceDistance = 0.0;
  std::string RayDirectionArrayName = "RayDirection";
  vtkIdType NumberOfValidPoints = 0;
  vtkIdType NumberOfInvalidPoints = 0;
  vtkIdType NumberOfRegisteredPoints = 0;
  class vtkInternals;
  vtkInternals* Internals;
};

#endif
