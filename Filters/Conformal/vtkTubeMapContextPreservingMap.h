// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapContextPreservingMap
 * @brief The whole context preserving map in one filter (paper sections 3-5): mesh +
 * centerline in, flattened mesh out.
 *
 * Runs tubemap::ComputeContextPreservingMap: validation, repair of isolated non-manifold edges
 * and vertices and topology repair (both on by default; a clean genus-0 input is never
 * changed), skeleton layout, slicing, correspondence, radius, boundary,
 * Ricci flow of the surface and of the triangulated target domain to rectangles, the harmonic
 * map between them, and the composition f = phi2^-1 o h o phi1.
 *
 * The same map step by step: vtkTubeMapInputFrame (unit scaling, local frame),
 * vtkTubeMapMeshValidation (RepairNonManifold on), vtkTubeMapTopologyRepair,
 * vtkTubeMapLongEdgeRefinement, vtkTubeMapCenterlineFit, vtkTubeMapCenterlineRadius,
 * vtkTubeMapSkeletonLayout, vtkTubeMapSurfaceSlicing, vtkTubeMapSkeletalCorrespondence,
 * vtkTubeMapSkeletonRadius, vtkTubeMapBoundaryPlacement, then vtkTubeMapSurfaceRicciFlow,
 * vtkTubeMapTargetTriangulation, vtkTubeMapTargetRicciFlow, vtkTubeMapHarmonicRectangleMap,
 * vtkTubeMapMapComposition, vtkTubeMapMapCameras, vtkTubeMapMapDefects (Map.Valid) and
 * vtkTubeMapOutputFrame. This filter and those run the same core functions with the same
 * defaults (one code path: tubemap::ComputeContextPreservingMap calls them in that order), so
 * their chain (Examples/Python/step_by_step.py) gives this filter's port 0 bit for bit (points,
 * arrays, Map.Valid and the defect list) for any input, in metres, far from the origin or with
 * isolated non-manifold defects too (test_step_filters_chain). A chain re-runs only the steps
 * after a changed parameter.
 *
 * Inputs: port 0 the closed surface mesh (mm; polygons and strips are triangulated); port 1 the 3D centerline (one
 * polyline in the same frame; Radius point array optional); optional port 2 a data set whose
 * field data carries the view plane (ViewRight, ViewUp; e.g. vtkTubeMapDICOMSeriesReader's
 * volume), used when ViewMode is FromInput; optional port 3 a placed 2D skeleton (one polyline,
 * points (x, y, *) in map mm): the map's skeleton is this polyline instead of a layout of the
 * centerline (tubemap::SkeletonLayoutOptions::Placed; ours, issue 24: a colon segment mapped
 * onto its stretch of the whole colon's layout), so the map lies where the polyline does.
 * Outputs (all with the sliced mesh's connectivity unless noted):
 * - port 0 the map: points (x, y, 0) in mm. Point data: Position3D (original 3D position),
 *   CameraPosition (the ray origin of section 5.3), SkeletonParameter (mm along the centerline),
 *   SideLabel, OriginalVertexId, CornerId, RectangleCoordinates (phi1). Cell data:
 *   ConformalDistortion (sigma1/sigma2), LogAreaRatio. Field data: the figures below.
 * - port 1 the rectangle D1 (the paper's Figure 9), same point data.
 * - port 2 the straight strip whose width follows the radius (Figure 12), same point data.
 * - port 3 the 2D skeleton (polyline, Radius); port 4 the boundary polygon; port 5 the target
 *   domain's triangulation S2; port 6 the skeleton stages as polylines (cell data Stage: 0
 *   projected, 1 lengthened, 2 untangled, 3 smoothed, 4 spaced, 5 final), for figures.
 * Field data (port 0): Map.ModulusSurface, Map.ModulusTarget, Map.FlippedTriangles,
 * Map.DistortionMean, Map.DistortionMax, Map.MeanAbsBeltrami (mean |mu|), Map.RibbonWidthFactor,
 * Map.BoundarySlide, Map.BoundarySlideMax, Map.BoundarySlideMean, Map.BoundaryWidthFactorMin,
 * Map.BoundaryWidthFactorMax, Map.BoundarySlideFallback (tubemapBoundarySlide.h),
 * Map.BoundarySelfIntersections, Map.MapAspect,
 * Map.StraightAspect, Map.SkeletonLength3D, Map.SkeletonLength2D, Map.SkeletonIntersections,
 * Map.InputPoints, Map.InputTriangles, Map.InputGenus, Map.RepairHandles, Map.RepairFacesAdded,
 * Map.RepairAreaAffected, Map.RepairNonManifoldEdges, Map.RepairNonManifoldVertices (found in
 * the input), Map.RepairFinTrianglesRemoved, Map.RepairVerticesSplit (what the non-manifold
 * repair did), Map.RefinementEdgesSplit (long edges bisected), Map.InputCellsTriangulated (polygons and strips triangulated), Map.TargetMinAngle, Map.Solver (a string: the solver used, "default"
 * resolved), and Stage.<name> seconds per stage; plus the
 * view plane (ViewRight, ViewUp, ViewNormal). Map.Valid (1 or 0) and, one tuple per defect
 * (tubemapMapDefects.h: flipped or zero-area map triangles, unmapped vertices, skeleton or
 * boundary self-intersections, folds left in D1 or D2'), Map.Defects (message), Map.DefectKinds,
 * Map.DefectCounts and Map.DefectArcLength (skeleton arc-length range in mm, -1 when not local).
 *
 * Parameters: ViewMode (Supine, RightUp, Direction, Automatic, FromInput) with Right, Up,
 * ViewDirection, UpHint as vtkTubeMapSkeletonLayout; Repair (on); RefineEdgesLongerThan (4: edges
 * over 4 x the median edge length are bisected first, a mesh without them is unchanged; 0 off);
 * TargetMinAngle (20 degrees); RibbonWidthFactor (1: the paper's ribbon of half-width r around the
 * 2D skeleton; up to pi, tubemapRibbonWidth.h: the spacing makes room for k r and the boundary
 * is placed at k r; outside [1, pi] an error); BoundarySlide (0: the paper's correspondence;
 * F > 0: the boundary matched to the surface's conformal coordinate, slides of at most F local
 * radii, tubemapBoundarySlide.h; not in the step filters; negative an error);
 * Solver ("default": CHOLMOD when built with it, else Eigen's LDLT; or "ldlt", "llt",
 * "cholmod", "cholmod-amd", "cholmod-metis" as the build offers, see tubemapSparseSolver.h), the
 * sparse solver of both Ricci flows; an unknown name is an error listing the available ones.
 * Failure modes: every stage's errors, named with the stage (an open mesh, 2 components, a
 * centerline that does not belong to the surface: other units, outside it, out of order,
 * covering part of the tube (tubemapCenterlineFit.h); non-convergence of the Ricci flow with its
 * residual, ...): vtkErrorMacro and empty outputs. A map that was computed but has defects is
 * output with Map.Valid = 0 and a vtkWarningMacro naming the defects and where they are.
 */
#ifndef vtkTubeMapContextPreservingMap_h
#define vtkTubeMapContextPreservingMap_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapViewPlane.h"

#include "vtkTubeMapGlobalFilter.h"

#include <string>

class TUBEMAPFILTERS_EXPORT vtkTubeMapContextPreservingMap : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapContextPreservingMap, vtkTubeMapGlobalFilter);

  vtkTubeMapViewPlaneProperties();
  enum Ports
  {
    MapPort = 0,
    RectanglePort = 1,
    StraightPort = 2,
    SkeletonPort = 3,
    BoundaryPort = 4,
    TargetPort = 5,
    StagesPort = 6
  };
  vtkTubeMapSetGetBooleanMacro(Repair);
  // Edges longer than this x the median edge length are bisected before mapping (decimators'
  // needles distort the discrete conformal map; tubemapLongEdgeRefinement.h). 0 = off.
  vtkTubeMapSetGetClampMacro(RefineEdgesLongerThan, double, 0.0, 1e6);
  vtkTubeMapSetGetClampMacro(TargetMinAngle, double, 0.0, 30.0);
  // The boundary ribbon's half-width in radii, k in [1, pi] (1, the paper's, by default; pi:
  // the target's modulus about the surface rectangle's, a nearly conformal map). Not clamped:
  // a value outside [1, pi] is an error (vtkErrorMacro, empty outputs).
  vtkTubeMapSetGetMacro(RibbonWidthFactor, double);
  // The boundary matched to the surface's conformal coordinate (tubemapBoundarySlide.h): the
  // bound of the correspondence's slide in local radii; > 0 also matches the ribbon's width.
  // 0 (default): the paper's correspondence and width. Not clamped: negative is an error.
  vtkTubeMapSetGetMacro(BoundarySlide, double);
  vtkTubeMapSetGetStringMacro(Solver);

  void SetCenterlineConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetViewSourceConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(2, o); }
  void SetPlacedSkeletonConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(3, o); }

protected:
  vtkTubeMapContextPreservingMap() : vtkTubeMapGlobalFilter(4, 7)
  {
    // Port 2: the optional view plane source (ViewMode FromInput); port 3: the optional placed
    // skeleton.
    this->SetOptionalInputPort(2);
    this->SetOptionalInputPort(3);
  }
  ~vtkTubeMapContextPreservingMap() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  vtkTubeMapViewPlaneMembers();
  bool Repair = true;
  double RefineEdgesLongerThan = 4.0;
  double TargetMinAngle = 20.0;
  double RibbonWidthFactor = 1.0;
  double BoundarySlide = 0.0;
  std::string Solver = "default";
};

#endif
