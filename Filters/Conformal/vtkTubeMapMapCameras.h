// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMapCameras
 * @brief The cameras of the map (paper section 5.3) and the straight strip of Figure 12: the
 * last step of the context preserving map.
 *
 * Runs tubemap::ComputeMapCameraStep, the one-step filter's camera code: each vertex's camera is
 * the 3D centerline point at the skeleton parameter read off phi1's x through the boundary's
 * correspondence (smoothed, kept a radius inside the ends; see tubemapMapCameras.h).
 *
 * Input port 0: the map (vtkTubeMapMapComposition's output): point data RectangleCoordinates
 * (phi1), field data BoundaryLoop, RicciFlow.Width, RicciFlow.Height. Input port 1: the
 * skeleton output (port 2) of vtkTubeMapBoundaryPlacement: point data Position3D (the resampled
 * 3D centerline, mm) and EstimatedRadius (mm). Input port 2: the boundary polygon (port 1) of
 * vtkTubeMapBoundaryPlacement: point data VertexId (= the map's BoundaryLoop, in order) and
 * SkeletonParameter (the correspondence of section 4.2, mm). Taking the correspondence from
 * there (not from the disk) keeps the surface's Ricci flow upstream of the boundary placement:
 * a change of the boundary's parameters does not re-run phi1.
 * Outputs:
 * - port 0: the map, everything passed on, with point data CameraPosition (mm, the ray origin)
 *   and SkeletonParameter (the camera parameter s(v), mm along the centerline), and
 *   field data Cameras.StartSetback, Cameras.EndSetback (mm). This is the context preserving
 *   map: its points and arrays equal vtkTubeMapContextPreservingMap's port 0 bit for bit.
 * - port 1: the straight strip (Figure 12): the same mesh and arrays at (x, y, 0), x = phi1's x
 *   scaled to the centerline's length, y across a width of twice the local radius.
 * No parameters (the camera smoothing is the core's default, 15 mm).
 * Failure modes (vtkErrorMacro, empty outputs): missing arrays or field data, a radius of
 * another size than the centerline, boundary vertices that all share one x. Progress at the end.
 */
#ifndef vtkTubeMapMapCameras_h
#define vtkTubeMapMapCameras_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapMapCameras : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapMapCameras, vtkTubeMapGlobalFilter);

  void SetSkeletonConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetBoundaryConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }

protected:
  vtkTubeMapMapCameras() : vtkTubeMapGlobalFilter(3, 2) {}
  ~vtkTubeMapMapCameras() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;
};

#endif
