// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapBoundaryPlacement
 * @brief Skeletal correspondence, radius along the skeleton and the 2D boundary of the map
 * (paper sections 4.2-4.4).
 *
 * Input port 0: the sliced disk (vtkTubeMapSurfaceSlicing), or that disk with its skeletal
 * correspondence (vtkTubeMapSkeletalCorrespondence's output: point data SkeletonIndex, field data
 * Correspondence.CenterlinePoints), which is then used instead of computing one. Input port 1:
 * the resampled 3D centerline (port 1 of vtkTubeMapSkeletonLayout), or that centerline with
 * point data EstimatedRadius (vtkTubeMapSkeletonRadius's output), which is then used instead
 * of measuring one. Input port 2: the 2D skeleton with the same points in the same order
 * (port 0 of vtkTubeMapSkeletonLayout).
 * One filter (ports 0 and 1 from the slicing and the layout) or three (correspondence and radius
 * as their own steps, so that a change of Clearance re-runs neither) give the same numbers: both
 * run tubemap::ComputeSkeletalCorrespondence, ComputeSkeletonRadius and PlaceBoundary, as the
 * one-step map does (tubemap::ComputeMapBoundary).
 * Outputs:
 * - port 0: the disk with point data SkeletonParameter (mm along the 3D skeleton, for every
 *   vertex: boundary vertices by the paper's correspondence, others interpolated by the core).
 * - port 1: the 2D boundary polygon (one closed polygon cell in z = 0), its points in the order
 *   of the disk's BoundaryLoop, with point data VertexId (the disk vertex), SkeletonParameter,
 *   SideLabel and CornerId (the disk's: -1 or 0..3; vtkTubeMapTargetTriangulation reads it). It is simple (verified): where a ribbon would overlap another section the radius
 *   is shrunk locally.
 * - port 2: the 2D skeleton with point data Radius (mm, the boundary's half-width after the
 *   local shrinking), ShrinkFactor and EstimatedRadius (mm, the radius measured on the surface,
 *   section 4.3) and Position3D (the 3D centerline point, mm); vtkTubeMapMapCameras reads both.
 * Field data (port 1): Boundary.MinShrinkFactor, Boundary.MeanShrinkFactor, Boundary.ShrunkPoints,
 * Boundary.SignedArea (mm^2), Boundary.CorrespondenceGiven and Boundary.RadiusGiven (1 when read
 * from the inputs).
 * Parameters: RadiusMethod (0 = slab median, default; 1 = the paper's cut-path estimator),
 * SmoothingIterations (10) of the correspondence and the radius, Clearance (0.9),
 * CorrespondenceSmoothingSegments (4, in skeleton segments: the correspondence is smoothed over
 * at least that much of the path whatever the mesh resolution; 0 = SmoothingIterations only;
 * see tubemapSkeletalCorrespondence.h); the first three only apply to what is computed here, not
 * to a correspondence or radius read from the inputs. RibbonWidthFactor (1, the paper's): the
 * boundary's half-width in radii, k in [1, pi] (tubemapRibbonWidth.h; pi: the target's modulus
 * about the surface rectangle's, a nearly conformal map); give vtkTubeMapSkeletonLayout the same
 * k so that its spacing leaves room, else the ribbon is shrunk locally (Boundary.MeanShrinkFactor).
 * Failure modes (vtkErrorMacro, empty outputs): a RibbonWidthFactor outside [1, pi], missing inputs, a centerline and skeleton of
 * different sizes, a correspondence computed on another centerline, a radius array of the wrong
 * size or not positive, a 2D skeleton that self-intersects, a polygon still not simple (see
 * tubemapBoundaryPlacement.h). Progress after the correspondence and the radius; an abort
 * leaves empty outputs.
 */
#ifndef vtkTubeMapBoundaryPlacement_h
#define vtkTubeMapBoundaryPlacement_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

class TUBEMAPFILTERS_EXPORT vtkTubeMapBoundaryPlacement : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapBoundaryPlacement, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetClampMacro(RadiusMethod, int, 0, 1);
  vtkTubeMapSetGetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkTubeMapSetGetClampMacro(CorrespondenceSmoothingSegments, double, 0.0, 1000.0);
  vtkTubeMapSetGetClampMacro(Clearance, double, 0.01, 1.0);
  // Not clamped: a value outside [1, pi] is an error, not silently another map.
  vtkTubeMapSetGetMacro(RibbonWidthFactor, double);

  void SetCenterline3DConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetSkeleton2DConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }

protected:
  vtkTubeMapBoundaryPlacement();
  ~vtkTubeMapBoundaryPlacement() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapBoundaryPlacement(const vtkTubeMapBoundaryPlacement&) = delete;
  void operator=(const vtkTubeMapBoundaryPlacement&) = delete;
  int RadiusMethod = 0;
  int SmoothingIterations = 10;
  double CorrespondenceSmoothingSegments = 4.0;
  double Clearance = 0.9;
  double RibbonWidthFactor = 1.0;
};

#endif
