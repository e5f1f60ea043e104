// SPDX-License-Identifier: BSD-3-Clause
// Every array and field-data name TubeMap reads or writes, defined once. Filters, tests, the
// Python package and the ParaView XML use these names.
#ifndef tubemapArrayNames_h
#define tubemapArrayNames_h

namespace tubemap
{
namespace ArrayNames
{
// Skeleton (centerline) point data.
constexpr const char* Radius = "Radius";               // mm, local lumen radius
constexpr const char* ArcLength = "ArcLength";         // mm from the first point
constexpr const char* OriginalIndex = "OriginalIndex"; // index of the input point it came from

// Sliced surface point data.
constexpr const char* OriginalVertexId = "OriginalVertexId"; // vertex id in the closed mesh
constexpr const char* SideLabel = "SideLabel";               // 0 = original (M0), 1 = duplicate
constexpr const char* CornerId = "CornerId";                 // -1, or 0..3 for the four corners
constexpr const char* SkeletonParameter = "SkeletonParameter"; // position along the skeleton, mm

// Flattened map point data.
constexpr const char* Position3D = "Position3D";     // original 3D position (mm)
constexpr const char* CameraPosition = "CameraPosition"; // ray origin: the vertex's skeleton point
constexpr const char* RectangleCoordinates = "RectangleCoordinates"; // phi1 image in D1

// The section-5 step filters (Filters/Conformal: vtkTubeMapSurfaceRicciFlow, ...).
// Point data: D2' of the target mesh (vtkTubeMapHarmonicRectangleMap), (x, y, 0).
constexpr const char* DeformedRectangleCoordinates = "DeformedRectangleCoordinates";
// Field data of a Ricci flow step's output (one tuple each).
constexpr const char* RicciWidth = "RicciFlow.Width";   // W of the rectangle, mm
constexpr const char* RicciHeight = "RicciFlow.Height"; // H, mm
constexpr const char* RicciModulus = "RicciFlow.Modulus"; // H / W
constexpr const char* RicciIterations = "RicciFlow.Iterations";
constexpr const char* RicciResidual = "RicciFlow.Residual"; // max |K - target|, radians
constexpr const char* RicciOrientationSign = "RicciFlow.OrientationSign"; // +1 ccw, -1 cw
constexpr const char* RicciFoldedTriangles = "RicciFlow.FoldedTriangles";
constexpr const char* RicciFoldedBeforeRepair = "RicciFlow.FoldedTrianglesBeforeRepair";
constexpr const char* RicciSeconds = "RicciFlow.Seconds";
// Field data of the target triangulation (vtkTubeMapTargetTriangulation); the boundary loop
// and corners use the sliced disk's names (BoundaryLoop, Corners: vtkIdTypeArray of vertex ids).
constexpr const char* TargetPolygonVertices = "Target.PolygonVertices"; // n: points 0..n-1
constexpr const char* TargetSteinerVertex = "Target.BoundarySteinerVertex"; // vtkIdTypeArray
constexpr const char* TargetSteinerEdge = "Target.BoundarySteinerEdge";     // vtkIdTypeArray
constexpr const char* TargetSteinerParameter = "Target.BoundarySteinerParameter"; // double
constexpr const char* TargetMinAngle = "Target.MinAngle"; // degrees
constexpr const char* TargetSteinerPoints = "Target.SteinerPoints";
constexpr const char* TargetBadTriangles = "Target.BadTriangles";
constexpr const char* TargetSeconds = "Target.Seconds";
// Field data of the harmonic map and the composition.
constexpr const char* HarmonicFolds = "Harmonic.DeformedTargetFolds"; // 0 by Floater
constexpr const char* CompositionFoldedBeforeRepair = "Composition.FoldedTrianglesBeforeRepair";
constexpr const char* CompositionFoldedTriangles = "Composition.FoldedTriangles";
constexpr const char* CompositionRepairedVertices = "Composition.RepairedVertices";
constexpr const char* CompositionPointsOutside = "Composition.PointsOutside";
constexpr const char* CompositionOrientationSign = "Composition.OrientationSign";
constexpr const char* CompositionFlippedTriangles = "Composition.FlippedTriangles";
constexpr const char* CompositionDistortionMean = "Composition.DistortionMean";
constexpr const char* CompositionDistortionMax = "Composition.DistortionMax";
// Field data of the camera step.
constexpr const char* CamerasStartSetback = "Cameras.StartSetback"; // mm
constexpr const char* CamerasEndSetback = "Cameras.EndSetback";     // mm
// Point data of vtkTubeMapBoundaryPlacement's skeleton output: the radius measured on the
// surface (section 4.3), before the boundary's local shrinking.
constexpr const char* EstimatedRadius = "EstimatedRadius";

// Phantom.
constexpr const char* PolypId = "PolypId";
constexpr const char* PolypDiameter = "PolypDiameter"; // mm
// Centerline of a phantom with collapsed segments (issue 24, tubemapPhantomCollapse.h): point
// data, 1 where the lumen is closed (the arc length lies in a collapse), else 0; field data, one
// tuple per collapse: start and end arc length (mm), start point, end point (patient LPS mm), the
// columns of DIR/collapsed.csv. Neither is there without collapses.
constexpr const char* Collapsed = "Collapsed";
constexpr const char* CollapsedSegments = "CollapsedSegments";
// The same for tagged-fluid pools (tubemapPhantomFluid.h): point data, the filled fraction of the
// lumen's diameter (0 outside a pool, 1 where it is full); field data, per pool: start and end
// arc length, fill, start point, end point (DIR/fluid.csv).
constexpr const char* FluidFill = "FluidFill";
constexpr const char* FluidPools = "FluidPools";
// Supine surface of a `tubemap phantom --prone-pair`: each vertex's true position in the prone
// scan (patient LPS mm, 3 components), the ground truth of `tubemap register`.
constexpr const char* ProneCorrespondence = "ProneCorrespondence";
// vtkTubeMapSupineProneRegistration: point data of its surface output (each supine vertex's
// predicted prone position, mm) and of its points output (the supine input point); field data
// of the surface output (tubemapSupineProneRegistration.h, RegistrationQuality).
constexpr const char* ProneRegisteredPosition = "ProneRegisteredPosition";
constexpr const char* SupinePosition = "SupinePosition";
constexpr const char* RegistrationFoldRadiusCost = "Registration.FoldRadiusCost";
constexpr const char* RegistrationWarpingCost = "Registration.WarpingCost";
constexpr const char* RegistrationFoldCorrelation = "Registration.FoldCorrelation";
constexpr const char* RegistrationAngularCorrelation = "Registration.AngularCorrelation";
constexpr const char* RegistrationLengthRatio = "Registration.LengthRatio";
constexpr const char* RegistrationLowConfidence = "Registration.LowConfidence"; // 1 or 0
constexpr const char* RegistrationSeconds = "Registration.Seconds";
// The register output's supine_map.vtp / prone_map.vtp point data (tubemapMapCorrespondence.h):
// each map vertex's registered counterpart in the other scan, and the map-to-map mode of
// vtkTubeMapMapNavigation (its output point data, RegistrationAcrossCut too).
constexpr const char* RegisteredPosition3D = "RegisteredPosition3D";   // the other wall's point, mm
constexpr const char* RegisteredMapPosition = "RegisteredMapPosition"; // (u, v, 0) in the other map
constexpr const char* RegisteredWallDistance = "RegisteredWallDistance"; // carried point to the other wall, mm
constexpr const char* RegistrationValid = "RegistrationValid";         // 1 valid, 0 not (the others NaN)
constexpr const char* RegistrationAcrossCut = "RegistrationAcrossCut"; // 1: the other map's cut (see the core)
// Field data of those maps: the fraction of valid vertices.
constexpr const char* RegistrationValidFraction = "Registration.ValidFraction";

// Quality metrics (cell data).
constexpr const char* ConformalDistortion = "ConformalDistortion"; // sigma1 / sigma2
constexpr const char* LogAreaRatio = "LogAreaRatio";

// Field data written by the volume readers.
constexpr const char* PatientPosition = "PatientPosition";
constexpr const char* ImageOrientationPatient = "ImageOrientationPatient";
constexpr const char* Modality = "Modality";
constexpr const char* ViewRight = "ViewRight";   // supine view plane, world coordinates
constexpr const char* ViewUp = "ViewUp";
constexpr const char* ViewNormal = "ViewNormal"; // towards the viewer

// Skeleton-stage polylines (vtkTubeMapSkeletonLayout, vtkTubeMapContextPreservingMap) cell data.
constexpr const char* Stage = "Stage"; // 0 projected, 1 lengthened, 2 untangled, ...

// Lumen segmentation point data (vtkTubeMapLumenSegmentation).
constexpr const char* LumenMask = "LumenMask"; // unsigned char, 1 = lumen

// The colon's air segments (vtkTubeMapColonSegments, `tubemap map --colon-label`): point data of
// the colon label's centerline and field data (one value per segment or gap, colon order). The
// whole-colon map (`tubemap map --whole-colon`) uses the same names: ColonSegmentId as point and
// cell data of map.vtp and surface.vtp (the segment shown) and as cell data of gaps.vtp (-1), the
// arcs of the mapped segments and of the gaps as map.vtp's field data.
constexpr const char* ColonSegmentId = "ColonSegmentId"; // int, the segment over a point, -1 in a gap
constexpr const char* ColonSegmentsStartArc = "ColonSegments.StartArc"; // mm along the centerline
constexpr const char* ColonSegmentsEndArc = "ColonSegments.EndArc";
constexpr const char* ColonSegmentsVolume = "ColonSegments.Volume"; // mm^3
constexpr const char* ColonSegmentsSeedPoint = "ColonSegments.SeedPoint"; // 3 components, world mm
constexpr const char* ColonGapsStartArc = "ColonSegments.GapStartArc";
constexpr const char* ColonGapsEndArc = "ColonSegments.GapEndArc";
constexpr const char* ColonSegmentsColonLength = "ColonSegments.ColonLength"; // mm
constexpr const char* ColonSegmentsAirLengthFraction = "ColonSegments.AirLengthFraction";
constexpr const char* ColonSegmentsLongest = "ColonSegments.LongestSegment"; // index
constexpr const char* ColonSegmentsSmallComponents = "ColonSegments.SmallComponents";
constexpr const char* ColonSegmentsLabelVoxels = "ColonSegments.LabelVoxels";
constexpr const char* ColonSegmentsLabelPieces = "ColonSegments.LabelPieces";
constexpr const char* ColonBridgesStartArc = "ColonSegments.BridgeStartArc"; // straight bridges
constexpr const char* ColonBridgesEndArc = "ColonSegments.BridgeEndArc";     // between label pieces
// (vtkTubeMapColonCourse: the crossings of tissue). Candidate air components the CT-only chain
// did not reach, and their volume (mm^3); 0 with a label.
constexpr const char* ColonSegmentsLeftOutComponents = "ColonSegments.LeftOutComponents";
constexpr const char* ColonSegmentsLeftOutVolume = "ColonSegments.LeftOutVolume";

// Rendered map image point data (the ray casters).
constexpr const char* RGBA = "RGBA";             // unsigned char x 4, alpha 0 outside the map
constexpr const char* HitPoint = "HitPoint";     // float x 3, the 3D point a pixel shows
constexpr const char* TriangleId = "TriangleId"; // the map triangle under a pixel, -1 outside

// Navigation link (vtkTubeMapMapNavigation) point data.
constexpr const char* MapPosition = "MapPosition";         // (u, v, 0) in the map, mm
constexpr const char* SurfacePoint = "SurfacePoint";       // the point on the 3D surface, mm
constexpr const char* SurfaceDistance = "SurfaceDistance"; // |input - surface point| (3D -> map), mm
constexpr const char* MapDistance = "MapDistance";         // snap distance outside the map (map -> 3D), mm
constexpr const char* MapTriangleId = "MapTriangleId";     // the map (sliced mesh) triangle, -1 invalid
constexpr const char* Barycentric = "Barycentric";         // 3 weights of the triangle's vertices
constexpr const char* NavigationValid = "NavigationValid"; // 1 = found, 0 = invalid (outputs NaN)
constexpr const char* InputPoint = "InputPoint";           // the query point as given
constexpr const char* RayDirection = "RayDirection";       // default input array of the ray mode

// Fly-through camera paths (vtkTubeMapFlyThroughPath, tubemap flythrough): polyline point data
// (ArcLength too, mm from the centerline's first point) and field data.
constexpr const char* CameraDirection = "CameraDirection";     // unit view direction
constexpr const char* CameraUp = "CameraUp";                   // unit, perpendicular to it
constexpr const char* CameraFieldOfView = "CameraFieldOfView"; // full cone angle, degrees
constexpr const char* CameraClearance = "CameraClearance";     // mm to the wall, NaN: no wall
constexpr const char* FlyThroughAntegrade = "FlyThrough.Antegrade"; // 1 antegrade, 0 retrograde
constexpr const char* FlyThroughMaxTurn = "FlyThrough.MaxTurnDegreesPerMM"; // measured
constexpr const char* FlyThroughMinClearance = "FlyThrough.MinClearance";   // mm
constexpr const char* FlyThroughClearanceViolations = "FlyThrough.ClearanceViolations";
constexpr const char* FlyThroughTrimmedFrames = "FlyThrough.TrimmedFrames";
// Wall coverage (tubemap coverage's coverage.vtp) cell data.
constexpr const char* Visibility = "Visibility";       // 0 unseen, 1 antegrade, 2 retrograde, 3 both
constexpr const char* UnseenPatchId = "UnseenPatchId"; // index into coverage.json's list, -1 none
// vtkTubeMapWallCoverage field data: fractions of the wall's area, and the patch count.
constexpr const char* CoverageAntegrade = "Coverage.Antegrade";
constexpr const char* CoverageRetrograde = "Coverage.Retrograde";
constexpr const char* CoverageEither = "Coverage.Both";            // seen in at least one direction
constexpr const char* CoverageBothDirections = "Coverage.BothDirections"; // seen in each
constexpr const char* CoverageUnseenPatches = "Coverage.UnseenPatches";
// vtkTubeMapWallCoverage's second output, one vertex per unseen patch (largest first) at its
// wall point, with MapPosition (NaN unless the wall is a map), CameraPosition, CameraDirection,
// CameraUp, CameraFieldOfView, ArcLength (the camera that sees it) and these.
constexpr const char* UnseenPatchArea = "UnseenPatchArea";           // mm^2
constexpr const char* UnseenPatchFace = "UnseenPatchFace";           // the wall face of its point
constexpr const char* UnseenPatchFaceCount = "UnseenPatchFaceCount"; // faces in the patch
constexpr const char* UnseenPatchLineOfSight = "UnseenPatchLineOfSight"; // 1: the camera sees it
constexpr const char* UnseenPatchAntegrade = "UnseenPatchAntegrade"; // 1: camera from the antegrade path

// Field data of the whole map (vtkTubeMapContextPreservingMap), read by the CLI's report.json.
constexpr const char* MapModulusSurface = "Map.ModulusSurface";
constexpr const char* MapModulusTarget = "Map.ModulusTarget";
constexpr const char* MapFlippedTriangles = "Map.FlippedTriangles";
constexpr const char* MapDistortionMean = "Map.DistortionMean";
constexpr const char* MapDistortionMax = "Map.DistortionMax";
constexpr const char* MapMeanAbsBeltrami = "Map.MeanAbsBeltrami"; // mean |mu|, tubemapMapQuality.h
constexpr const char* MapRibbonWidthFactor = "Map.RibbonWidthFactor"; // k, tubemapRibbonWidth.h
// The boundary matched to the surface's conformal coordinate (tubemapBoundarySlide.h): the
// slide's bound in local radii (0: off), the largest and mean slide (mm), the ribbon's width
// factors and the fallback (0: applied, 1: slide dropped, 2: both dropped).
constexpr const char* MapBoundarySlide = "Map.BoundarySlide";
constexpr const char* MapBoundarySlideMax = "Map.BoundarySlideMax";
constexpr const char* MapBoundarySlideMean = "Map.BoundarySlideMean";
constexpr const char* MapBoundaryWidthFactorMin = "Map.BoundaryWidthFactorMin";
constexpr const char* MapBoundaryWidthFactorMax = "Map.BoundaryWidthFactorMax";
constexpr const char* MapBoundarySlideFallback = "Map.BoundarySlideFallback";
constexpr const char* MapBoundarySelfIntersections = "Map.BoundarySelfIntersections";
constexpr const char* MapAspect = "Map.MapAspect";
constexpr const char* MapStraightAspect = "Map.StraightAspect";
constexpr const char* MapSkeletonLength3D = "Map.SkeletonLength3D";
constexpr const char* MapSkeletonLength2D = "Map.SkeletonLength2D";
constexpr const char* MapSkeletonIntersections = "Map.SkeletonIntersections";
constexpr const char* MapInputPoints = "Map.InputPoints";
constexpr const char* MapInputTriangles = "Map.InputTriangles";
constexpr const char* MapInputGenus = "Map.InputGenus";
constexpr const char* MapRepairHandles = "Map.RepairHandles";
constexpr const char* MapRepairFacesAdded = "Map.RepairFacesAdded";
constexpr const char* MapRepairAreaAffected = "Map.RepairAreaAffected";
// Non-manifold repair: defects found in the input, fin triangles removed, vertices split.
constexpr const char* MapRepairNonManifoldEdges = "Map.RepairNonManifoldEdges";
constexpr const char* MapRepairNonManifoldVertices = "Map.RepairNonManifoldVertices";
constexpr const char* MapRepairFinTriangles = "Map.RepairFinTrianglesRemoved";
constexpr const char* MapRepairVerticesSplit = "Map.RepairVerticesSplit";
// Long edges bisected before mapping (tubemapLongEdgeRefinement.h).
constexpr const char* MapRefinementEdgesSplit = "Map.RefinementEdgesSplit";
// Input polygons (n > 3) and triangle strips that were triangulated on the way in.
constexpr const char* MapInputCellsTriangulated = "Map.InputCellsTriangulated";
constexpr const char* MapTargetMinAngle = "Map.TargetMinAngle";
constexpr const char* MapBoundaryMinShrinkFactor = "Map.BoundaryMinShrinkFactor";
constexpr const char* MapBoundaryMeanShrinkFactor = "Map.BoundaryMeanShrinkFactor";
constexpr const char* MapUnitScale = "Map.UnitScale"; // input x this = mm (1000: metres)
// The centerline check (tubemapCenterlineFit.h), in the input's units where lengths.
constexpr const char* MapCenterlineInsideFraction = "Map.CenterlineInsideFraction";
constexpr const char* MapCenterlineCoverage = "Map.CenterlineCoverage";
constexpr const char* MapCenterlineTypicalRadius = "Map.CenterlineTypicalRadius";
constexpr const char* MapCenterlineTrimmedStart = "Map.CenterlineTrimmedStart";
constexpr const char* MapCenterlineTrimmedEnd = "Map.CenterlineTrimmedEnd";
constexpr const char* MapCenterlineRetracedStart = "Map.CenterlineRetracedStart"; // of the trim
constexpr const char* MapCenterlineRetracedEnd = "Map.CenterlineRetracedEnd";
constexpr const char* MapCenterlineSmoothingPasses = "Map.CenterlineSmoothingPasses"; // 0: smooth
constexpr const char* MapCenterlineLengthBeforeSmoothing = "Map.CenterlineLengthBeforeSmoothing";
constexpr const char* MapSolver = "Map.Solver"; // string: the Ricci flows' sparse solver
// The map's defects (tubemapMapDefects.h): Map.Valid 1 when there are none, else 0; one tuple per
// defect in the others (kind, count, skeleton arc-length range in mm or -1, message).
constexpr const char* MapValid = "Map.Valid";
constexpr const char* MapDefects = "Map.Defects";                 // string: the messages
constexpr const char* MapDefectKinds = "Map.DefectKinds";         // string
constexpr const char* MapDefectCounts = "Map.DefectCounts";       // double
constexpr const char* MapDefectArcLength = "Map.DefectArcLength"; // double, 2 components
constexpr const char* StagePrefix = "Stage."; // + stage name: seconds per stage
constexpr const char* StageStartMiBPrefix = "StageStartMiB."; // + stage name: resident MiB at its start
constexpr const char* StagePeakMiBPrefix = "StagePeakMiB."; // + stage name: its peak resident MiB (-1: unknown)
}
}

#endif
