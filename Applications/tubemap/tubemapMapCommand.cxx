// SPDX-License-Identifier: BSD-3-Clause
// `tubemap map`: the whole pipeline from a surface mesh and its centerline (and optionally the
// CT) to the map, its pictures and a JSON report.
#include "tubemapArrayNames.h"
#include "tubemapCommands.h"
#include "tubemapOutputTransaction.h"
#include "tubemapPNGEncoder.h"
#include "tubemapError.h"
#include "tubemapRibbonWidth.h"
#include "tubemapSparseSolver.h"
#include "tubemapStageMemory.h"

#include "vtkTubeMapCenterlineExtraction.h"
#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapContextPreservingMap.h"
#include "vtkTubeMapDICOMSeriesReader.h"
#include "vtkTubeMapLumenSegmentation.h"
#include "vtkTubeMapLumenSurface.h"
#include "vtkTubeMapMapRayCaster.h"
#include "vtkTubeMapVolumeMapperMapRenderer.h"
#include "vtkTubeMapMidlineJSONReader.h"
#include "vtkTubeMapSurfaceReader.h"
#include "vtkTubeMapColonCourse.h"
#include "vtkTubeMapColonSegments.h"
#include "vtkTubeMapSkeletonLayout.h"
#include "vtkTubeMapVolumeReader.h"

#include <vtkAbstractArray.h>
#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTrivialProducer.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkImageAppend.h>
#include <vtkImageCanvasSource2D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkVariant.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <thread>

namespace tubemap
{
namespace cli
{
namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Runs an algorithm; throws with `stage` and VTK's last error message when it fails.
void Run(vtkAlgorithm* a, const std::string& stage)
{
  ClearVTKError();
  a->Update();
  const std::string err = LastVTKError();
  if (a->GetExecutive() && !err.empty())
  {
    throw std::runtime_error(stage + ": " + err);
  }
}

// Run for a step that reads or checks the user's input: its failure is an input error (exit 3).
void RunOnInput(vtkAlgorithm* a, const std::string& stage)
{
  try
  {
    Run(a, stage);
  }
  catch (const std::exception& e)
  {
    throw InputError(e.what());
  }
}
}

namespace
{
// `data` as .vtp bytes; `path` names the file in the error. Does not clear VTK's last error, so
// it can run beside a pipeline on another thread (EncodeMapFiles).
std::string EncodePolyData(const std::string& path, vtkPolyData* data)
{
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(data);
  w->WriteToOutputStringOn();
  // Appended raw data, not inline base64: encoding the 97k-face colon map.vtp took 0.14 s
  // inline and 0.023 s appended (7.5 MB instead of 10.0 MB), on the loaded 2-core machine.
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  // LZ4 rather than VTK's default zlib: the 1.6M-face map.vtp took 6.8 s to write with zlib
  // and 2.1 s with LZ4 (133 MB instead of 102 MB; reading is as fast), on the loaded 2-core
  // machine.
  w->SetCompressorTypeToLZ4();
  if (w->Write() != 1 || w->GetErrorCode() != 0)
  {
    const std::string err = LastVTKError();
    throw std::runtime_error("cannot encode '" + path + "'" + (err.empty() ? std::string() : ": " + err));
  }
  return w->GetOutputString();
}

// `image` as PNG bytes (tubemapPNGEncoder.h; vtkPNGWriter for any other pixel type).
std::string EncodePNG(const std::string& path, vtkImageData* image)
{
  if (PNGEncoder::Accepts(image))
  {
    try
    {
      return PNGEncoder::Encode(image);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error("cannot encode '" + path + "': " + e.what());
    }
  }
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(image);
  w->WriteToMemoryOn();
  // zlib level 1 instead of VTK's 5: the 2048-pixel map.png encoded in 0.17 s instead of 0.30 s,
  // 21 % larger (the pixels are the same).
  w->SetCompressionLevel(1);
  w->Write();
  vtkUnsignedCharArray* bytes = w->GetResult();
  if (w->GetErrorCode() != 0 || !bytes || bytes->GetNumberOfValues() == 0)
  {
    const std::string err = LastVTKError();
    throw std::runtime_error("cannot encode '" + path + "'" + (err.empty() ? std::string() : ": " + err));
  }
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
    static_cast<std::size_t>(bytes->GetNumberOfValues()));
}
}

// The writers encode in memory and the transaction writes the bytes with checked calls: VTK's
// XML writer, writing a file itself, crashed (signal 11) on a full disk. (Also used by the
// reading commands, tubemapCommands.h.)
void StagePolyData(OutputTransaction& output, const std::string& name, vtkPolyData* data)
{
  ClearVTKError();
  // The encoder's own copy is freed before the bytes are written.
  output.Stage(name, EncodePolyData(output.FinalPath(name), data));
}

void StagePNG(OutputTransaction& output, const std::string& name, vtkImageData* image)
{
  ClearVTKError();
  output.Stage(name, EncodePNG(output.FinalPath(name), image));
}

namespace
{
// The stage figure (paper Figures 3 and 5): projected, lengthened, untangled, smoothed, spaced
// and final skeletons side by side, each scaled into its own panel, with the map's boundary
// drawn around the final one.
vtkSmartPointer<vtkImageData> SkeletonFigure(vtkPolyData* stages, vtkPolyData* boundary)
{
  const int panel = 700, cols = 3, rows = 2;
  vtkNew<vtkImageCanvasSource2D> canvas;
  canvas->SetScalarTypeToUnsignedChar();
  canvas->SetNumberOfScalarComponents(3);
  canvas->SetExtent(0, cols * panel - 1, 0, rows * panel - 1, 0, 0);
  canvas->SetDrawColor(255, 255, 255);
  canvas->FillBox(0, cols * panel - 1, 0, rows * panel - 1);
  double b[6];
  stages->GetBounds(b);
  const double span = std::max(b[1] - b[0], b[3] - b[2]);
  const double scale = span > 0 ? (panel - 40) / span : 1.0;
  auto draw = [&](vtkPolyData* pd, vtkIdType cell, int index, const double color[3]) {
    vtkNew<vtkIdList> ids;
    pd->GetCellPoints(cell, ids);
    const int px = (index % cols) * panel, py = (rows - 1 - index / cols) * panel;
    canvas->SetDrawColor(color[0], color[1], color[2]);
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i)
    {
      double p[3], q[3];
      pd->GetPoint(ids->GetId(i - 1), p);
      pd->GetPoint(ids->GetId(i), q);
      canvas->DrawSegment(px + 20 + static_cast<int>((p[0] - b[0]) * scale),
        py + 20 + static_cast<int>((p[1] - b[2]) * scale),
        px + 20 + static_cast<int>((q[0] - b[0]) * scale),
        py + 20 + static_cast<int>((q[1] - b[2]) * scale));
    }
  };
  const double ink[3] = { 20, 20, 20 }, red[3] = { 200, 30, 30 };
  for (vtkIdType c = 0; c < stages->GetNumberOfCells() && c < 6; ++c)
  {
    draw(stages, c, static_cast<int>(c), ink);
  }
  if (boundary && boundary->GetNumberOfCells() > 0)
  {
    draw(boundary, 0, 5, red);
  }
  canvas->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(canvas->GetOutput());
  return out;
}

using Json = nlohmann::ordered_json; // ordered: report.json keeps the order written here

// A figure: null when unknown (NaN) or not finite, an integer when it is one, otherwise rounded
// to 10 significant digits (what the report has always printed; more would be noise).
Json Number(double v)
{
  if (!std::isfinite(v))
  {
    return nullptr;
  }
  if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0)
  {
    return static_cast<std::int64_t>(v);
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return std::strtod(buf, nullptr);
}

Json PathOrNull(const std::string& p)
{
  return p.empty() ? Json(nullptr) : Json(p);
}

// What report.json says besides the map's own field data.
struct MapRunFacts
{
  std::string Source;                 // "dicom", "volume" or "mesh"
  std::string Mesh, Centerline, CT;   // input paths; empty: not given
  Json Segmentation, Surface, CenterlineExtraction; // the CT stages; null: none
  Json ColonSegments; // --colon-label; null: none
  Json Segments, Gaps, WholeColon; // --whole-colon; null: none
  // How the CT's geometry was read: "dicom" (gantry tilt in degrees, 0: none, resampled onto
  // an orthogonal grid when not 0) or a volume file's rule (e.g. NIfTI "sform"); empty: no CT.
  std::string CTGeometry;
  double GantryTiltDegrees = 0;
  bool Repair = true;
  std::vector<std::pair<std::string, double>> Seconds;
  std::vector<std::pair<std::string, tubemap::StageMemory>> Memory;
};

// The defects a map's field data lists (vtkbridge::AddMapDefects wrote them).
std::vector<tubemap::MapDefect> ReadMapDefects(vtkFieldData* fd)
{
  namespace names = tubemap::ArrayNames;
  auto* messages = vtkStringArray::SafeDownCast(fd->GetAbstractArray(names::MapDefects));
  auto* kinds = vtkStringArray::SafeDownCast(fd->GetAbstractArray(names::MapDefectKinds));
  vtkDataArray* counts = fd->GetArray(names::MapDefectCounts);
  vtkDataArray* range = fd->GetArray(names::MapDefectArcLength);
  std::vector<tubemap::MapDefect> defects;
  for (vtkIdType i = 0; messages && i < messages->GetNumberOfValues(); ++i)
  {
    tubemap::MapDefect d;
    d.Kind = kinds ? kinds->GetValue(i) : std::string();
    d.Count = counts ? static_cast<tubemap::Index>(counts->GetComponent(i, 0)) : 0;
    d.ArcFrom = range ? range->GetComponent(i, 0) : -1.0;
    d.ArcTo = range ? range->GetComponent(i, 1) : -1.0;
    d.Message = messages->GetValue(i);
    defects.push_back(std::move(d));
  }
  return defects;
}

// report.json is built here and nowhere else, so a block added to it is added in one place.
Json ReportJson(const MapRunFacts& facts, vtkFieldData* fd)
{
  auto fig = [fd](const char* name) {
    vtkDataArray* a = fd->GetArray(name);
    return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0)
                                           : std::numeric_limits<double>::quiet_NaN();
  };
  namespace names = tubemap::ArrayNames;
  Json j;
  j["input"] = { { "source", facts.Source }, { "mesh", PathOrNull(facts.Mesh) },
    { "centerline", PathOrNull(facts.Centerline) }, { "ct", PathOrNull(facts.CT) },
    { "faces", Number(fig(names::MapInputTriangles)) },
    { "vertices", Number(fig(names::MapInputPoints)) },
    { "genus", Number(fig(names::MapInputGenus)) },
    { "cells_triangulated", Number(fig(names::MapInputCellsTriangulated)) },
    { "ct_geometry", PathOrNull(facts.CTGeometry) },
    { "gantry_tilt_deg", facts.CT.empty() ? Json(nullptr) : Number(facts.GantryTiltDegrees) } };
  if (!facts.Segmentation.is_null())
  {
    j["segmentation"] = facts.Segmentation;
    j["surface"] = facts.Surface;
    j["centerline"] = facts.CenterlineExtraction;
  }
  if (!facts.ColonSegments.is_null())
  {
    j["colon_segments"] = facts.ColonSegments;
  }
  if (!facts.Segments.is_null())
  {
    j["whole_colon"] = facts.WholeColon;
    j["segments"] = facts.Segments;
    j["gaps"] = facts.Gaps;
  }
  j["repair"] = { { "enabled", facts.Repair }, { "handles", Number(fig(names::MapRepairHandles)) },
    { "faces_added", Number(fig(names::MapRepairFacesAdded)) },
    { "area_affected_mm2", Number(fig(names::MapRepairAreaAffected)) },
    { "non_manifold_edges", Number(fig(names::MapRepairNonManifoldEdges)) },
    { "non_manifold_vertices", Number(fig(names::MapRepairNonManifoldVertices)) },
    { "fin_triangles_removed", Number(fig(names::MapRepairFinTriangles)) },
    { "vertices_split", Number(fig(names::MapRepairVerticesSplit)) },
    { "long_edges_split", Number(fig(names::MapRefinementEdgesSplit)) } };
  j["centerline_fit"] = { { "inside_fraction", Number(fig(names::MapCenterlineInsideFraction)) },
    { "coverage", Number(fig(names::MapCenterlineCoverage)) },
    { "typical_radius", Number(fig(names::MapCenterlineTypicalRadius)) },
    { "trimmed_start", Number(fig(names::MapCenterlineTrimmedStart)) },
    { "trimmed_end", Number(fig(names::MapCenterlineTrimmedEnd)) },
    { "retraced_start", Number(fig(names::MapCenterlineRetracedStart)) },
    { "retraced_end", Number(fig(names::MapCenterlineRetracedEnd)) },
    { "smoothing_passes", Number(fig(names::MapCenterlineSmoothingPasses)) },
    { "length_before_smoothing", Number(fig(names::MapCenterlineLengthBeforeSmoothing)) } };
  vtkAbstractArray* solverUsed = fd->GetAbstractArray(names::MapSolver);
  j["solver"] = solverUsed && solverUsed->GetNumberOfValues() > 0
    ? solverUsed->GetVariantValue(0).ToString()
    : std::string("unknown");
  // "stages" (seconds), "stage_start_mib" and "stage_peak_mib" (resident MiB, -1: unknown) have
  // the same keys: the map's stages from its field data, then the command's own.
  const auto stageObject = [&](const char* prefix, auto value) {
    Json o = Json::object();
    for (vtkIdType i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      const char* name = fd->GetArrayName(static_cast<int>(i));
      if (name && std::string(name).rfind(prefix, 0) == 0)
      {
        o[std::string(name).substr(std::strlen(prefix))] = Number(fig(name));
      }
    }
    for (std::size_t k = 0; k < facts.Seconds.size(); ++k)
    {
      // The CT stages are single steps: named as they are; the others sum several sub-stages.
      const std::string& n = facts.Seconds[k].first;
      const bool single = n == "segmentation" || n == "surface" || n == "centerline";
      o[single ? n : n + "_total"] = Number(value(k));
    }
    return o;
  };
  j["stages"] = stageObject(names::StagePrefix, [&](std::size_t k) { return facts.Seconds[k].second; });
  j["stage_start_mib"] = stageObject(
    names::StageStartMiBPrefix, [&](std::size_t k) { return facts.Memory[k].second.StartMiB; });
  j["stage_peak_mib"] = stageObject(
    names::StagePeakMiBPrefix, [&](std::size_t k) { return facts.Memory[k].second.PeakMiB; });
  j["peak_rss_mib"] = Number(tubemap::StageMemoryMeter::ProcessPeakMiB());
  const std::pair<const char*, const char*> keys[] = {
    { "skeleton_length_3d", names::MapSkeletonLength3D },
    { "skeleton_length_2d", names::MapSkeletonLength2D },
    { "skeleton_intersections", names::MapSkeletonIntersections },
    { "boundary_self_intersections", names::MapBoundarySelfIntersections },
    { "boundary_min_shrink_factor", names::MapBoundaryMinShrinkFactor },
    { "boundary_mean_shrink_factor", names::MapBoundaryMeanShrinkFactor },
    { "unit_scale", names::MapUnitScale },
    { "flipped_triangles", names::MapFlippedTriangles },
    { "conformal_distortion_mean", names::MapDistortionMean },
    { "conformal_distortion_max", names::MapDistortionMax },
    { "conformal_mean_abs_mu", names::MapMeanAbsBeltrami },
    { "ribbon_width_factor", names::MapRibbonWidthFactor },
    { "boundary_slide", names::MapBoundarySlide },
    { "boundary_slide_max_mm", names::MapBoundarySlideMax },
    { "boundary_slide_mean_mm", names::MapBoundarySlideMean },
    { "boundary_width_factor_min", names::MapBoundaryWidthFactorMin },
    { "boundary_width_factor_max", names::MapBoundaryWidthFactorMax },
    { "boundary_slide_fallback", names::MapBoundarySlideFallback },
    { "modulus_surface", names::MapModulusSurface },
    { "modulus_target", names::MapModulusTarget },
    { "target_min_angle_deg", names::MapTargetMinAngle },
    { "map_aspect", names::MapAspect },
    { "straight_aspect", names::MapStraightAspect },
  };
  for (const auto& k : keys)
  {
    j[k.first] = Number(fig(k.second));
  }
  // The map's defects (tubemapMapDefects.h), one object each: kind, count, skeleton arc-length
  // range in mm (null when not local), message.
  j["valid"] = fig(names::MapValid) == 1.0;
  Json defects = Json::array();
  for (const tubemap::MapDefect& d : ReadMapDefects(fd))
  {
    defects.push_back({ { "kind", d.Kind }, { "count", Number(static_cast<double>(d.Count)) },
      { "arc_length_mm",
        d.ArcFrom < 0.0 ? Json(nullptr) : Json::array({ Number(d.ArcFrom), Number(d.ArcTo) }) },
      { "message", d.Message } });
  }
  j["defects"] = std::move(defects);
  return j;
}

// Empty for a valid map; otherwise its defects in one line (for the single stderr line).
std::string DefectLine(vtkFieldData* fd)
{
  vtkDataArray* valid = fd->GetArray(tubemap::ArrayNames::MapValid);
  if (valid && valid->GetNumberOfTuples() > 0 && valid->GetComponent(0, 0) == 1.0)
  {
    return {};
  }
  auto* messages = vtkStringArray::SafeDownCast(fd->GetAbstractArray(tubemap::ArrayNames::MapDefects));
  std::string line;
  for (vtkIdType i = 0; messages && i < messages->GetNumberOfValues(); ++i)
  {
    line += (i ? "; " : "") + messages->GetValue(i);
  }
  return line.empty() ? std::string("its validity is unknown (no Map.Valid)") : line;
}

const char* const kMapHelp = R"(tubemap map --dicom DIR | --volume FILE | --mesh FILE --centerline FILE [--dicom DIR | --volume FILE]
            --out DIR [options]

Runs the whole context preserving map. From a CT alone (--dicom or --volume without --mesh and
--centerline): lumen segmentation (air below --threshold, minus the air outside the body and in
the lungs, the largest remaining component or the one at --seed), the lumen surface (Gaussian-
smoothed mask, flying edges, topology-preserving decimation to --faces, windowed sinc, genus-0
repair) and the centerline (penalized minimal path through the distance-to-wall field, 1 mm
points with Radius). Then, for a CT or a given mesh: mesh validation (polygons and strips are
triangulated), repair of isolated non-manifold edges and vertices, and topology repair,
bisection of long edges (over 4 x the median: decimators' needles; report.json
repair.long_edges_split), skeleton layout (projection, lengthening, untangling, smoothing,
spacing), slicing and boundary placement, Ricci flow to rectangles, harmonic map and
composition, and rendering. Writes to DIR:
  map.vtp         the flattened mesh with every array (Position3D, CameraPosition, ...)
  map.png         the rendered map (ray cast through the CT when one is given, else the mesh)
  skeleton.png    the skeleton at each stage, and the map's boundary
  straight.png    the straightened maps for comparison (the rectangle, the radius strip)
  surface.vtp     (from a CT only) the extracted lumen surface, patient LPS mm
  centerline.vtp  (from a CT only) the extracted centerline with Radius and ArcLength
  gaps.vtp        (--whole-colon only) the gaps' polylines on the map
  report.json     input (with cells triangulated, the CT's geometry rule and gantry tilt),
                  segmentation (from a CT), repair, centerline_fit (inside fraction, coverage,
                  tails trimmed), per-stage seconds and resident memory (MiB at the start, peak;
                  -1: unknown), the process's peak, quality figures, "valid" and "defects"

Inputs:
  --dicom DIR         the CT as a DICOM series (the largest series in DIR, or --series); gives
                      the supine view plane and the rendering; refused unless Modality is CT
  --volume FILE       the CT as NIfTI (.nii, .nii.gz), NRRD (.nrrd, .nhdr) or MetaImage
                      (.mha, .mhd), in HU
  --mesh FILE         closed surface: .vtp, .vtk, .stl, .obj, .ply (mm)
  --centerline FILE   its centerline: .vtp/.vtk polyline (Radius array optional) or midline .json
                      (--mesh and --centerline go together; without them a CT is required)
  --out DIR           output folder (created); all or nothing: see "Output" below

CT options (used when the surface and centerline are extracted from the CT):
  --threshold HU      air threshold of the segmentation (default -800)
  --seed X,Y,Z        keep the air component at (or within 10 mm of) this point, patient LPS mm
                      (default: the largest component that is neither outside air nor lung)
  --colon-label FILE[:N]
                      a colon label (NIfTI, NRRD, MetaImage; voxels equal to N, or any nonzero
                      voxel without :N; e.g. TotalSegmentator's label 20), on the CT's grid or
                      any other: the colon's air segments are found along the label's
                      centerline, in colon order, and the one covering the longest stretch of
                      the colon is mapped (instead of the largest air component). report.json
                      colon_segments lists every segment, the gaps between them and the
                      fraction of the colon's length mapped; a warning line says when the map
                      shows part of the colon only. Not with --seed
  --whole-colon       every air segment on one map. The colon's course: the centerline of
                      --colon-label's label, or without a label the course from the CT alone
                      (the air components inside the body chained from the rectum through the
                      tissue of the collapsed stretches, vtkTubeMapColonCourse; components it
                      does not reach are counted in colon_segments.left_out_components). That
                      whole centerline, collapsed parts included, is laid out as a map's skeleton
                      (its 2D length is its 3D length); each segment is mapped as a single
                      tube with its stretch of that skeleton, between its start and end arc,
                      as its skeleton, so the segments lie in colon order; each gap (no air
                      there, or a segment that could not be mapped) is the skeleton between
                      them, as long on the map as along the colon: dashed in map.png, a polyline
                      in gaps.vtp (Position3D, ArcLength). map.vtp's ColonSegmentId (point and
                      cell data) names each part's segment; surface.vtp holds every segment's
                      surface and centerline.vtp the label's centerline; no straight.png.
                      report.json adds segments (index, length_mm, area_mm2, map_area_mm2,
                      flipped_triangles, start_arc_mm, end_arc_mm, mapped, failure), gaps
                      (start_arc_mm, end_arc_mm, length_mm, map_length_mm, bridged_mm, kind) and
                      whole_colon (mapped_length_fraction, ...); a segment that cannot be
                      mapped is left off with a warning line, none mapped is an error
  --tagged-fluid      electronic cleansing: bright tagged fluid (> 200 HU) touching the air
                      counts as lumen
  --faces N           faces of the decimated surface (default 75000, about 5 % of the
                      1.5 million of a 512 x 512 x 400 scan, as in the paper; 0 = 5 % of the
                      marching-cubes faces)
  --series UID        the DICOM series to read when DIR holds several
  --allow-non-ct      read a DICOM series whose Modality is not CT (only useful with --mesh and
                      --centerline: the volume is then used for rendering; segmentation needs HU)

Options:
  --view MODE         supine (default): the DICOM header's supine plane (the patient's coronal
                      plane seen from the front, head up); for NIfTI/NRRD/MHA volumes and for a
                      mesh without a CT, the coronal plane of patient LPS coordinates; auto
                      (search the plane with fewest crossings); or rx,ry,rz,ux,uy,uz (right and
                      up vectors)
  --no-repair         refuse a mesh of genus > 0, or with non-manifold edges or vertices,
                      instead of repairing it
  --refine-edges F    bisect mesh edges longer than F x the median edge before mapping
                      (default 4: decimators' needles distort the conformal map; 0: off)
  --ribbon-width K    half-width of the map's boundary ribbon around the 2D skeleton, in radii,
                      1 to pi (default 1, the paper's: the ribbon is 2r wide for a wall 2 pi r
                      round, so the map stretches the wall about 3:1 across the skeleton and a
                      round polyp looks oval; pi or 'pi': nearly conformal, the map wider and
                      its sections spaced farther apart; report.json ribbon_width_factor)
  --boundary-slide F  match the boundary to the surface's conformal coordinate: the ribbon's
                      width follows the surface's conformal length (factors 1/2 to 2) and each
                      boundary vertex's skeleton position slides by at most F local radii
                      towards the one its coordinate asks for (default 0: the paper's
                      correspondence and width; 1 with --ribbon-width pi: less distortion;
                      report.json boundary_slide, boundary_slide_max_mm / _mean_mm,
                      boundary_width_factor_min / _max, boundary_slide_fallback)
  --solver NAME       sparse solver of the Ricci flows: default (CHOLMOD when this build has it,
                      else Eigen's LDLT), or one of: @SOLVERS@
  --resolution N      pixels along the map's longer side (default 2048)
  --supersampling N   rays per pixel side for map.png, 1 to 4 (default 1; N x N rays averaged:
                      an anti-aliased image at N^2 the render time; the cpu renderer only)
  --no-render         skip map.png and straight.png
  --renderer NAME     cpu (default: the reference ray caster) or gpu (VTK's
                      vtkGPUVolumeRayCastMapper with the map's rays; needs an OpenGL context,
                      else it warns and renders on the CPU; 'volume-mapper' is the same); both
                      take the same rays (paper section 5.3)
  --stage-memory      measure each stage's peak resident memory (report.json stage_peak_mib;
                      -1 without this option). It resets the kernel's peak-RSS mark at every
                      stage, so /usr/bin/time or wait4 then report less than the true peak;
                      report.json's peak_rss_mib is the true peak either way
  --quiet             no progress output
  --threads N         worker threads

Output:
  Every file is written into a staging folder inside DIR (.tubemap-staging-PID) and moved into
  place only when all of them are complete, so a run that fails at any stage, or is
  interrupted, leaves DIR as it was (a DIR that did not exist is not created; files of an
  earlier run stay as they were). DIR is checked before any work: a symbolic link that does
  not lead to a folder, a component that is a file, a folder in the way of an output name
  (e.g. DIR/report.json/), or a DIR in use by another tubemap run (the run holds a lock on
  DIR) is refused at once. A staging folder left by a killed run (SIGKILL) is removed by the
  next run into DIR.

Exit codes:
  0    success
  1    a computation failed (the message names the stage and the reason)
  2    bad command line (unknown option, missing or malformed value, conflicting inputs)
  3    an input is missing or unusable: a file or folder that does not exist or cannot be
       read, a truncated or undecodable DICOM file, a non-CT series, a CT with no lumen air
       (the segmentation finds nothing to map); or an output cannot be written: DIR unusable
       or in use (see Output), a full disk or a file size limit (the message names the file)
  4    the map was computed and written but has defects (flipped or zero-area map triangles,
       unmapped vertices, skeleton or boundary self-intersections, folds left in the
       conformal maps): report.json has "valid": false and a "defects" list (kind, count,
       skeleton arc-length range in mm, message), map.vtp's field data Map.Valid = 0; the one
       stderr line names the defects and where they lie along the skeleton. Never read such a
       map as complete.
  130  interrupted by SIGINT (143: SIGTERM, 129: SIGHUP); DIR is left as it was
Errors are one line on stderr, starting with "tubemap: error: ".
)";
}

std::string SolverList()
{
  std::string names;
  for (const std::string& n : tubemap::SymmetricSolverNames())
  {
    names += (names.empty() ? "" : ", ") + n;
  }
  return names;
}

std::string MapCommandHelp()
{
  std::string help = kMapHelp;
  const std::string key = "@SOLVERS@";
  help.replace(help.find(key), key.size(), SolverList());
  return help;
}

Arguments MapArguments()
{
  Arguments a;
  a.AddOptions("mesh centerline dicom volume series out view=supine resolution=2048 "
    "supersampling=1 threshold=-800 seed colon-label faces=75000 refine-edges=4 ribbon-width=1 "
    "boundary-slide=0 threads=0 solver=default renderer=cpu");
  a.AddFlags("tagged-fluid whole-colon allow-non-ct no-repair no-render stage-memory quiet");
  return a;
}

// The steps of `tubemap map`, in order: check the arguments, read the inputs (or extract them
// from the CT), compute the map, stage its files and renderings, write the report, commit.
namespace
{
// The checked arguments.
struct MapOptions
{
  bool FromCT = false;
  std::string Renderer, Solver, Out, MeshFile, CenterlineFile;
  long long Resolution = 0, Faces = 0, Supersampling = 1;
  double Threshold = 0, RefineEdges = 4;
  double RibbonWidth = 1; // k, tubemapRibbonWidth.h
  double BoundarySlide = 0; // local radii, tubemapBoundarySlide.h
  std::vector<double> Seed; // empty: the largest component
  std::string ColonLabelFile; // --colon-label FILE[:N]; empty: none
  int ColonLabelValue = -1;   // N; -1: any nonzero voxel
  bool WholeColon = false;    // --whole-colon: every segment on one map
};

MapOptions CheckMapArguments(const Arguments& args)
{
  if (!args.Has("out"))
  {
    throw UsageError("tubemap map needs --out DIR");
  }
  if (args.Has("mesh") != args.Has("centerline"))
  {
    throw UsageError("give --mesh FILE and --centerline FILE together, or neither (then the CT "
                     "from --dicom or --volume is segmented)");
  }
  if (args.Has("dicom") && args.Has("volume"))
  {
    throw UsageError("give either --dicom or --volume, not both");
  }
  MapOptions o;
  o.FromCT = !args.Has("mesh");
  if (o.FromCT && !args.Has("dicom") && !args.Has("volume"))
  {
    throw UsageError("tubemap map needs a CT (--dicom DIR or --volume FILE), or --mesh FILE and "
                     "--centerline FILE");
  }
  if (!o.FromCT)
  {
    for (const char* option : { "seed", "threshold", "faces", "tagged-fluid", "colon-label" })
    {
      if (args.Has(option))
      {
        throw UsageError(std::string("option '--") + option +
          "' applies to the segmentation of a CT, not to a given --mesh and --centerline");
      }
    }
  }
  if (args.Has("series") && !args.Has("dicom"))
  {
    throw UsageError("option '--series' needs --dicom DIR");
  }
  o.Renderer = args.String("renderer");
  if (o.Renderer != "cpu" && o.Renderer != "volume-mapper" && o.Renderer != "gpu")
  {
    throw UsageError("option '--renderer' must be cpu or gpu (or volume-mapper, the same as gpu), got '" + o.Renderer + "'");
  }
  o.Solver = args.String("solver");
  try
  {
    tubemap::SymmetricSolverFactory(o.Solver); // the factory's check, before any work
  }
  catch (const tubemap::Error& e)
  {
    throw UsageError(std::string("option '--solver': ") + e.what());
  }
  o.Resolution = args.Integer("resolution", 16, 16384);
  o.Supersampling = args.Integer("supersampling", 1, 4);
  if (o.Supersampling > 1 && o.Renderer != "cpu")
  {
    throw UsageError("option '--supersampling' above 1 needs '--renderer cpu' (got '" +
      o.Renderer + "')");
  }
  o.Threshold = args.Double("threshold", -1100.0, 0.0);
  o.RefineEdges = args.Double("refine-edges", 0.0, 1e6);
  if (o.RefineEdges > 0.0 && o.RefineEdges < 1.0)
  {
    throw UsageError("option '--refine-edges' must be 0 (off) or at least 1 (x the median edge), got " +
      args.String("refine-edges"));
  }
  if (args.String("ribbon-width") == "pi")
  {
    o.RibbonWidth = tubemap::RibbonWidthFactorMax;
  }
  else
  {
    o.RibbonWidth = args.Double("ribbon-width", -1e300, 1e300);
    if (!(o.RibbonWidth >= tubemap::RibbonWidthFactorMin && o.RibbonWidth <= tubemap::RibbonWidthFactorMax))
    {
      throw UsageError("option '--ribbon-width' must be in [1, pi] (or 'pi'), got " +
        args.String("ribbon-width"));
    }
  }
  o.BoundarySlide = args.Double("boundary-slide", 0.0, 1e6);
  o.Faces = args.Integer("faces", 0, 100000000);
  if (o.Faces > 0 && o.Faces < 100)
  {
    throw UsageError("option '--faces' must be 0 (5 % of the contour) or at least 100");
  }
  if (args.Has("seed"))
  {
    o.Seed = args.DoubleList("seed", -1e6, 1e6);
    if (o.Seed.size() != 3)
    {
      throw UsageError("option '--seed' needs three numbers x,y,z (patient LPS mm)");
    }
  }
  if (args.Has("colon-label"))
  {
    if (args.Has("seed"))
    {
      throw UsageError("give either --colon-label (the longest colon segment is kept) or --seed, not both");
    }
    std::string file = args.String("colon-label");
    const std::size_t colon = file.rfind(':');
    if (colon != std::string::npos && colon + 1 < file.size() &&
      file.find_first_not_of("0123456789", colon + 1) == std::string::npos)
    {
      const std::string value = file.substr(colon + 1);
      if (value.size() > 9)
      {
        throw UsageError("option '--colon-label': label value '" + value + "' is too large");
      }
      o.ColonLabelValue = std::stoi(value);
      file = file.substr(0, colon);
    }
    if (!std::filesystem::exists(file))
    {
      throw InputError("colon label file '" + file + "' does not exist");
    }
    o.ColonLabelFile = file;
  }
  o.WholeColon = args.Flag("whole-colon");
  o.Out = args.String("out");
  o.MeshFile = args.String("mesh");
  o.CenterlineFile = args.String("centerline");
  if (o.WholeColon && !o.FromCT)
  {
    throw UsageError("option '--whole-colon' needs a CT (--dicom or --volume), not --mesh");
  }
  if (o.WholeColon && args.Has("seed"))
  {
    throw UsageError("give either --whole-colon (every segment is mapped) or --seed, not both");
  }
  if (!o.FromCT)
  {
    for (const std::string& f : { o.MeshFile, o.CenterlineFile })
    {
      if (!std::filesystem::exists(f))
      {
        throw InputError("input file '" + f + "' does not exist");
      }
    }
  }
  if (args.Has("volume") && !std::filesystem::exists(args.String("volume")))
  {
    throw InputError("volume file '" + args.String("volume") + "' does not exist");
  }
  return o;
}

// Every file of the run, staged and moved into --out together at the end.
std::vector<std::string> MapOutputNames(const Arguments& args, const MapOptions& o)
{
  std::vector<std::string> names = { "map.vtp", "skeleton.png", "report.json" };
  if (o.FromCT)
  {
    names.insert(names.end(), { "surface.vtp", "centerline.vtp" });
  }
  if (o.WholeColon)
  {
    names.push_back("gaps.vtp");
  }
  if (!args.Flag("no-render"))
  {
    names.push_back("map.png");
    if (!o.WholeColon)
    {
      names.push_back("straight.png");
    }
  }
  return names;
}

// Seconds and memory per stage of the command (report.json's "*_total" and CT stage entries).
struct StageClock
{
  std::vector<std::pair<std::string, double>> Seconds;
  std::vector<std::pair<std::string, tubemap::StageMemory>> Memory;
  tubemap::StageMemoryMeter Meter;
  double T0 = Now();

  // Ends the stage `name`; returns its seconds.
  double Lap(const std::string& name)
  {
    const double t = Now(), dt = t - this->T0;
    this->Seconds.emplace_back(name, dt);
    this->Memory.emplace_back(name, this->Meter.Lap());
    this->T0 = t;
    return dt;
  }
};

// The CT (null when neither --dicom nor --volume), read.
vtkSmartPointer<vtkAlgorithm> ReadCT(const Arguments& args, Progress& progress)
{
  vtkSmartPointer<vtkAlgorithm> volumeReader;
  if (args.Has("dicom"))
  {
    auto r = vtkSmartPointer<vtkTubeMapDICOMSeriesReader>::New();
    r->SetDirectoryName(args.String("dicom").c_str());
    r->SetSeriesInstanceUID(args.String("series").c_str());
    r->SetRequireCT(!args.Flag("allow-non-ct"));
    volumeReader = r;
  }
  else if (args.Has("volume"))
  {
    auto r = vtkSmartPointer<vtkTubeMapVolumeReader>::New();
    r->SetFileName(args.String("volume").c_str());
    volumeReader = r;
  }
  if (volumeReader)
  {
    progress.Watch(volumeReader, "reading CT");
    try
    {
      Run(volumeReader, "CT");
    }
    catch (const std::exception& e)
    {
      std::string what = e.what();
      if (what.find("RequireCT is on") != std::string::npos)
      {
        what = what.substr(0, what.find(" (RequireCT is on)")) +
          " (--allow-non-ct reads it for rendering a given --mesh)";
      }
      throw InputError(what);
    }
    progress.Finish("reading CT");
  }
  return volumeReader;
}

// The surface and its centerline, read or extracted from the CT, with the CT stages' report
// blocks (null when read).
struct MapInputs
{
  vtkSmartPointer<vtkAlgorithm> Mesh, Centerline;
  Json Segmentation, Surface, CenterlineExtraction;
  Json ColonSegments; // null without --colon-label
};

double FieldNumber(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0)
                                         : std::numeric_limits<double>::quiet_NaN();
}

std::string FieldString(vtkFieldData* fd, const char* name)
{
  vtkStringArray* a = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

// A left-out air component at least this large, and this fraction of the kept one, is warned
// about (a gas bubble in the small bowel is a few mL; a colon segment tens to hundreds).
constexpr double kOtherLumenWarningMl = 20.0;
constexpr double kOtherLumenWarningFraction = 0.1;

// The colon's air segments as report.json's colon_segments block ("mapped_segment" set by
// MarkMappedSegment): along the label with --colon-label (vtkTubeMapColonSegments; `region`
// becomes the label), else (--whole-colon on a CT alone) along the course chained through the
// CT's collapsed stretches (vtkTubeMapColonCourse; `region` stays null: the whole CT).
Json FindColonSegments(const MapOptions& o, vtkAlgorithm* volumeReader, Progress& progress,
  StageClock& clock, vtkSmartPointer<vtkAlgorithm>& region,
  vtkSmartPointer<vtkAlgorithm>* colonCenterline = nullptr)
{
  namespace names = tubemap::ArrayNames;
  const bool fromLabel = !o.ColonLabelFile.empty();
  vtkSmartPointer<vtkPolyDataAlgorithm> segments;
  if (fromLabel)
  {
    auto label = vtkSmartPointer<vtkTubeMapVolumeReader>::New();
    label->SetFileName(o.ColonLabelFile.c_str());
    RunOnInput(label, "colon label");
    region = label;
    auto alongLabel = vtkSmartPointer<vtkTubeMapColonSegments>::New();
    alongLabel->SetInputConnection(0, volumeReader->GetOutputPort());
    alongLabel->SetLabelConnection(label->GetOutputPort());
    alongLabel->SetLabelValue(o.ColonLabelValue);
    alongLabel->SetAirThreshold(o.Threshold);
    segments = alongLabel;
  }
  else
  {
    auto course = vtkSmartPointer<vtkTubeMapColonCourse>::New();
    course->SetInputConnection(0, volumeReader->GetOutputPort());
    course->SetAirThreshold(o.Threshold);
    segments = course;
  }
  progress.Watch(segments, "colon segments");
  // A label without colon voxels or without air, a CT with one air component: the input is
  // unusable, not a failed step.
  RunOnInput(segments, "colon segments");
  progress.Finish("colon segments");
  const double seconds = clock.Lap("colon_segments");
  if (colonCenterline)
  {
    *colonCenterline = segments;
  }
  vtkFieldData* fd = segments->GetOutput()->GetFieldData();
  auto values = [fd](const char* name) {
    std::vector<double> v;
    vtkDataArray* a = fd->GetArray(name);
    for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    {
      v.push_back(a->GetComponent(i, 0));
    }
    return v;
  };
  const std::vector<double> start = values(names::ColonSegmentsStartArc),
                            end = values(names::ColonSegmentsEndArc),
                            volume = values(names::ColonSegmentsVolume),
                            gapStart = values(names::ColonGapsStartArc),
                            gapEnd = values(names::ColonGapsEndArc),
                            bridgeStart = values(names::ColonBridgesStartArc),
                            bridgeEnd = values(names::ColonBridgesEndArc);
  vtkDataArray* seeds = fd->GetArray(names::ColonSegmentsSeedPoint);
  const double length = FieldNumber(fd, names::ColonSegmentsColonLength);
  Json list = Json::array(), gaps = Json::array(), bridges = Json::array();
  for (std::size_t i = 0; i < start.size(); ++i)
  {
    double p[3];
    seeds->GetTuple(static_cast<vtkIdType>(i), p);
    list.push_back({ { "index", i }, { "start_arc_mm", Number(start[i]) },
      { "end_arc_mm", Number(end[i]) }, { "length_mm", Number(end[i] - start[i]) },
      { "volume_ml", Number(volume[i] / 1000.0) },
      { "seed_lps", Json::array({ Number(p[0]), Number(p[1]), Number(p[2]) }) },
      { "mapped", false } });
  }
  for (std::size_t i = 0; i < gapStart.size(); ++i)
  {
    gaps.push_back({ { "start_arc_mm", Number(gapStart[i]) }, { "end_arc_mm", Number(gapEnd[i]) },
      { "length_mm", Number(gapEnd[i] - gapStart[i]) } });
  }
  for (std::size_t i = 0; i < bridgeStart.size(); ++i)
  {
    bridges.push_back({ { "start_arc_mm", Number(bridgeStart[i]) },
      { "end_arc_mm", Number(bridgeEnd[i]) } });
  }
  Json j = { { "source", fromLabel ? "colon label" : "ct course" },
    { "label", fromLabel ? Json(o.ColonLabelFile) : Json(nullptr) },
    { "label_value", !fromLabel ? Json(nullptr)
        : o.ColonLabelValue < 0 ? Json("nonzero") : Json(o.ColonLabelValue) },
    { "colon_length_mm", Number(length) },
    { "label_pieces", Number(FieldNumber(fd, names::ColonSegmentsLabelPieces)) },
    { "bridges", bridges }, { "segments", list }, { "gaps", gaps },
    { "small_air_components", Number(FieldNumber(fd, names::ColonSegmentsSmallComponents)) },
    { "air_length_fraction", Number(FieldNumber(fd, names::ColonSegmentsAirLengthFraction)) },
    { "mapped_segment", nullptr }, { "mapped_length_fraction", nullptr },
    { "seconds", Number(seconds) } };
  if (!fromLabel)
  {
    // Air components inside the body that the chain did not reach (stomach, small bowel, ...).
    j["left_out_components"] = Number(FieldNumber(fd, names::ColonSegmentsLeftOutComponents));
    j["left_out_volume_ml"] = Number(FieldNumber(fd, names::ColonSegmentsLeftOutVolume) / 1000.0);
  }
  return j;
}

// The colon segments to try for the map, the longest stretch first.
std::vector<std::size_t> SegmentsByLength(const Json& colon)
{
  std::vector<std::size_t> order(colon["segments"].size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return colon["segments"][a]["length_mm"].get<double>() > colon["segments"][b]["length_mm"].get<double>();
  });
  return order;
}

// Marks segment `mapped` in colon_segments and warns when the map is not the whole colon.
void MarkMappedSegment(Json& colon, std::size_t mapped)
{
  const double length = colon["colon_length_mm"].get<double>();
  Json& segments = colon["segments"];
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    segments[i]["mapped"] = i == mapped;
  }
  const double fraction = length > 0.0 ? segments[mapped]["length_mm"].get<double>() / length : 0.0;
  colon["mapped_segment"] = mapped;
  colon["mapped_length_fraction"] = Number(fraction);
  if (segments.size() > 1 || fraction < 0.9)
  {
    // Not an error (the map of one segment is valid), but the map is not the whole colon.
    PrintWarning("the map shows colon segment " + std::to_string(mapped + 1) + " of " +
      std::to_string(segments.size()) + ", " + std::to_string(static_cast<int>(std::lround(100.0 * fraction))) +
      " % of the colon label's " + std::to_string(static_cast<int>(std::lround(length))) +
      " mm (report.json colon_segments)");
  }
}

// --whole-colon: the colon segment to extract (instead of the longest that is lumen), from the
// colon_segments block found once (its seed_lps), with the label, when there is one, as the
// segmentation's region.
struct ColonSegmentChoice
{
  const Json* Colon = nullptr; // null: choose as without --whole-colon
  vtkAlgorithm* Region = nullptr; // null: the whole CT (a colon course found without a label)
  std::size_t Index = 0;
};

MapInputs ExtractFromCT(const Arguments& args, const MapOptions& o, vtkAlgorithm* volumeReader,
  Progress& progress, StageClock& clock, const ColonSegmentChoice& choice = {})
{
  MapInputs in;
  clock.Lap("read");
  auto seg = vtkSmartPointer<vtkTubeMapLumenSegmentation>::New();
  seg->SetInputConnection(volumeReader->GetOutputPort());
  seg->SetAirThreshold(o.Threshold);
  seg->SetTaggedFluid(args.Flag("tagged-fluid"));
  if (!o.Seed.empty())
  {
    seg->UseSeedPointOn();
    seg->SetSeedPoint(o.Seed[0], o.Seed[1], o.Seed[2]);
  }
  // With a colon label: the segments by the length of colon they cover, the first that the
  // segmentation keeps (a segment joined to the outside air or a lung in the CT is removed with
  // it, and its seed is then not lumen).
  std::vector<std::size_t> candidates{ 0 };
  if (choice.Colon)
  {
    candidates = { choice.Index };
    if (choice.Region)
    {
      seg->SetRegionConnection(choice.Region->GetOutputPort());
      seg->SetRegionValue(o.ColonLabelValue);
    }
  }
  else if (!o.ColonLabelFile.empty())
  {
    vtkSmartPointer<vtkAlgorithm> region;
    in.ColonSegments = FindColonSegments(o, volumeReader, progress, clock, region);
    candidates = SegmentsByLength(in.ColonSegments);
    // The lumen's air only near the label: gas the label leaves out cannot join it.
    seg->SetRegionConnection(region->GetOutputPort());
    seg->SetRegionValue(o.ColonLabelValue);
  }
  // The lumen is chosen by a colon segment's seed: along a label, or one segment of the whole
  // colon (its course from a label or from the CT alone).
  const bool bySegment = choice.Colon || !o.ColonLabelFile.empty();
  Json rejected = Json::array();
  progress.Watch(seg, "segmentation");
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    if (bySegment)
    {
      const Json& seed =
        (choice.Colon ? *choice.Colon : in.ColonSegments)["segments"][candidates[c]]["seed_lps"];
      seg->UseSeedPointOn();
      seg->SetSeedPoint(seed[0].get<double>(), seed[1].get<double>(), seed[2].get<double>());
    }
    try
    {
      Run(seg, "segmentation");
      break;
    }
    catch (const std::exception& e)
    {
      const std::string what = e.what();
      if (bySegment && what.find("is not in lumen air") != std::string::npos)
      {
        rejected.push_back({ { "index", candidates[c] }, { "reason", what } });
        if (c + 1 < candidates.size())
        {
          continue;
        }
        throw InputError(std::string(o.ColonLabelFile.empty() ? "colon course" : "colon label") +
          ": none of its " + std::to_string(candidates.size()) +
          " air segments is lumen in the CT (each is joined to the outside air or a lung, or is "
          "not air after the segmentation's threshold)");
      }
      // The CT has no lumen to map (no air, all outside or in the lungs, a wrong seed): the
      // input is unusable for this command, not a failed computation.
      throw InputError(what);
    }
  }
  if (!o.ColonLabelFile.empty() && !choice.Colon)
  {
    in.ColonSegments["rejected_segments"] = rejected;
    MarkMappedSegment(in.ColonSegments, candidates[rejected.size()]);
  }
  progress.Finish("segmentation");
  const double tSegmentation = clock.Lap("segmentation");
  vtkFieldData* sfd = seg->GetOutput()->GetFieldData();
  if (!(FieldNumber(sfd, "LumenSegmentation.LumenVoxels") > 0))
  {
    throw InputError("segmentation: no lumen voxel was found in the CT");
  }
  // The candidates' volumes (before growth and filling): a large air component left out is
  // likely more colon (a collapsed or fluid-filled stretch between them), which the map lacks.
  const double voxelMl = FieldNumber(sfd, "LumenSegmentation.LumenVolume") / 1000.0 /
    FieldNumber(sfd, "LumenSegmentation.LumenVoxels");
  const double keptMl = voxelMl * FieldNumber(sfd, "LumenSegmentation.KeptComponentVoxels");
  const double runnerUpMl = voxelMl * FieldNumber(sfd, "LumenSegmentation.RunnerUpComponentVoxels");
  if (!bySegment && o.Seed.empty() &&
    runnerUpMl >= std::max(kOtherLumenWarningMl, kOtherLumenWarningFraction * keptMl))
  {
    PrintWarning("the map shows the largest air component (" + std::to_string(std::lround(keptMl)) +
      " mL); another of " + std::to_string(std::lround(runnerUpMl)) +
      " mL is left out, so part of the colon may be missing (give --colon-label, or --seed)");
  }
  in.Segmentation = { { "voxels", Number(FieldNumber(sfd, "LumenSegmentation.LumenVoxels")) },
    { "volume_ml", Number(FieldNumber(sfd, "LumenSegmentation.LumenVolume") / 1000.0) },
    { "threshold_hu", Number(o.Threshold) }, { "components_kept", 1 },
    { "kept_by", !o.ColonLabelFile.empty() ? "colon label" : bySegment ? "colon course"
        : o.Seed.empty() ? "largest" : "seed" },
    { "seed",
      o.Seed.empty() ? Json(nullptr)
                     : Json::array({ Number(o.Seed[0]), Number(o.Seed[1]), Number(o.Seed[2]) }) },
    { "candidate_components", Number(FieldNumber(sfd, "LumenSegmentation.CandidateComponents")) },
    { "kept_component_ml", Number(keptMl) }, { "runner_up_component_ml", Number(runnerUpMl) },
    { "air_voxels", Number(FieldNumber(sfd, "LumenSegmentation.AirVoxels")) },
    { "outside_air_voxels", Number(FieldNumber(sfd, "LumenSegmentation.OutsideAirVoxels")) },
    { "lung_voxels", Number(FieldNumber(sfd, "LumenSegmentation.LungVoxels")) },
    { "tagged_fluid", args.Flag("tagged-fluid") },
    { "fluid_voxels", Number(FieldNumber(sfd, "LumenSegmentation.FluidVoxels")) },
    { "seconds", Number(tSegmentation) },
    { "summary", FieldString(sfd, "LumenSegmentation.Summary") } };

  auto surface = vtkSmartPointer<vtkTubeMapLumenSurface>::New();
  if (o.Faces > 0)
  {
    surface->SetTargetFaces(static_cast<vtkIdType>(o.Faces));
  }
  auto centerline = vtkSmartPointer<vtkTubeMapCenterlineExtraction>::New();
  // The surface and the centerline read only the mask, and their slow parts (the decimation,
  // the Dijkstra sweeps) are serial: they run at once, the centerline on a second thread, so
  // on 2 cores the pair takes about as long as the slower one instead of the sum (issue 21);
  // with --threads 1, one after the other. Each reads its own shallow copy of the mask
  // (SetInputData), so the two pipelines share no information object; one progress bar (the
  // surface's). The mesh, the centerline and the map are the same as one after the other (the
  // surface's point normals, from vtkPolyDataNormals, vary in their last bits from run to run
  // either way). When either fails, both run again one after the other below, so the error
  // names its stage as a serial run does.
  double tSurface = 0.0, tCenterline = 0.0;
  bool concurrent = false;
  if (vtkSMPTools::GetEstimatedNumberOfThreads() > 1)
  {
    for (vtkAlgorithm* a : { static_cast<vtkAlgorithm*>(surface), static_cast<vtkAlgorithm*>(centerline) })
    {
      auto mask = vtkSmartPointer<vtkImageData>::New();
      mask->ShallowCopy(seg->GetOutput());
      a->SetInputDataObject(0, mask);
    }
    progress.Watch(surface, "surface and centerline");
    ClearVTKError();
    // VTK runs a vtkSMPTools loop serially while another thread is inside one unless nested
    // parallelism is on: with it on, each stage's loops are threaded as when it runs alone.
    const bool nested = vtkSMPTools::GetNestedParallelism();
    vtkSMPTools::SetNestedParallelism(true);
    const double t0 = Now();
    bool thrown = false; // an exception out of Update (the filters catch their own): run again
    std::thread worker([&]() {
      try
      {
        centerline->Update();
      }
      catch (...)
      {
        thrown = true;
      }
      tCenterline = Now() - t0;
    });
    try
    {
      surface->Update();
    }
    catch (...)
    {
      worker.join();
      vtkSMPTools::SetNestedParallelism(nested);
      throw;
    }
    tSurface = Now() - t0;
    worker.join();
    vtkSMPTools::SetNestedParallelism(nested);
    concurrent = !thrown && LastVTKError().empty() && surface->GetOutput()->GetNumberOfPolys() > 0 &&
      centerline->GetOutput()->GetNumberOfPoints() > 0;
    if (concurrent)
    {
      progress.Finish("surface and centerline");
    }
    else
    {
      surface->RemoveObservers(vtkCommand::ProgressEvent);
    }
  }
  if (concurrent)
  {
    // Each stage's own seconds; their overlap is surface_and_centerline_total (wall), and the
    // memory of the pair is given to each.
    const double wall = clock.Lap("surface");
    clock.Seconds.back().second = tSurface;
    clock.Seconds.emplace_back("centerline", tCenterline);
    clock.Memory.push_back({ "centerline", clock.Memory.back().second });
    clock.Seconds.emplace_back("surface_and_centerline", wall);
    clock.Memory.push_back({ "surface_and_centerline", clock.Memory.back().second });
  }
  else
  {
    surface->SetInputConnection(seg->GetOutputPort());
    centerline->SetInputConnection(seg->GetOutputPort());
    progress.Watch(surface, "surface");
    Run(surface, "surface");
    progress.Finish("surface");
    tSurface = clock.Lap("surface");
  }
  vtkFieldData* mfd = surface->GetOutput()->GetFieldData();
  in.Surface = { { "contour_faces", Number(FieldNumber(mfd, "LumenSurface.ContourFaces")) },
    { "faces", Number(FieldNumber(mfd, "LumenSurface.Faces")) },
    { "target_faces", Number(static_cast<double>(o.Faces)) },
    { "genus_before", Number(FieldNumber(mfd, "LumenSurface.GenusBefore")) },
    { "handles_repaired", Number(FieldNumber(mfd, "LumenSurface.HandlesRepaired")) },
    { "seconds", Number(tSurface) }, { "timing", FieldString(mfd, "LumenSurface.Timing") } };

  if (!concurrent)
  {
    progress.Watch(centerline, "centerline");
    Run(centerline, "centerline");
    progress.Finish("centerline");
    tCenterline = clock.Lap("centerline");
  }
  vtkPolyData* line = centerline->GetOutput();
  in.CenterlineExtraction = { { "points", line->GetNumberOfPoints() },
    { "length_mm", Number(FieldNumber(line->GetFieldData(), "CenterlineExtraction.Length")) },
    { "seconds", Number(tCenterline) },
    { "timing", FieldString(line->GetFieldData(), "CenterlineExtraction.Timing") } };
  in.Mesh = surface;
  in.Centerline = centerline;
  return in;
}

MapInputs ReadMeshAndCenterline(const MapOptions& o, StageClock& clock)
{
  MapInputs in;
  auto meshReader = vtkSmartPointer<vtkTubeMapSurfaceReader>::New();
  meshReader->SetFileName(o.MeshFile.c_str());
  RunOnInput(meshReader, "mesh");
  vtkSmartPointer<vtkAlgorithm> centerlineReader =
    vtkSmartPointer<vtkPolyDataAlgorithm>::Take(vtkTubeMapMidlineJSONReader::NewCenterlineReader(o.CenterlineFile.c_str()));
  RunOnInput(centerlineReader, "centerline");
  in.Mesh = meshReader;
  in.Centerline = centerlineReader;
  clock.Lap("read");
  return in;
}

// --view on a filter with the view plane properties (vtkTubeMapViewPlane.h): the map, or the
// whole colon's skeleton layout.
template <class Filter>
void SetMapView(const Arguments& args, vtkAlgorithm* volumeReader, Filter* filter)
{
  const std::string view = args.String("view");
  if (view == "supine")
  {
    if (volumeReader)
    {
      filter->SetViewSourceConnection(volumeReader->GetOutputPort());
      filter->SetViewMode(Filter::FromInput);
    }
  }
  else if (view == "auto")
  {
    filter->SetViewMode(Filter::Automatic);
  }
  else
  {
    Arguments v;
    v.AddOption("view");
    v.Parse({ "--view", view });
    const std::vector<double> vec = v.DoubleList("view", -1e9, 1e9);
    if (vec.size() != 6)
    {
      throw UsageError("option '--view' must be supine, auto or six numbers rx,ry,rz,ux,uy,uz");
    }
    filter->SetViewMode(Filter::RightUp);
    filter->SetRight(vec[0], vec[1], vec[2]);
    filter->SetUp(vec[3], vec[4], vec[5]);
  }
}

// The map (paper sections 3 to 5.2), run.
// placed (--whole-colon): the segment's stretch of the whole colon's 2D skeleton, laid out by
// `layout` (whose view plane the map then takes).
vtkSmartPointer<vtkTubeMapContextPreservingMap> ComputeMap(const Arguments& args,
  const MapOptions& o, const MapInputs& in, vtkAlgorithm* volumeReader, Progress& progress,
  StageClock& clock, vtkAlgorithm* placed = nullptr, vtkAlgorithm* layout = nullptr)
{
  auto map = vtkSmartPointer<vtkTubeMapContextPreservingMap>::New();
  map->SetInputConnection(0, in.Mesh->GetOutputPort());
  map->SetInputConnection(1, in.Centerline->GetOutputPort());
  map->SetRepair(!args.Flag("no-repair"));
  map->SetSolver(o.Solver.c_str());
  map->SetRefineEdgesLongerThan(o.RefineEdges);
  map->SetRibbonWidthFactor(o.RibbonWidth);
  map->SetBoundarySlide(o.BoundarySlide);
  SetMapView(args, volumeReader, map.Get());
  if (placed)
  {
    map->SetPlacedSkeletonConnection(placed->GetOutputPort());
    map->SetViewSourceConnection(layout->GetOutputPort(0));
    map->SetViewMode(vtkTubeMapContextPreservingMap::FromInput);
  }
  progress.Watch(map, "flattening");
  Run(map, "map");
  progress.Finish("flattening");
  clock.Lap("map");
  if (map->GetOutput(vtkTubeMapContextPreservingMap::MapPort)->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("map: the flattening produced no mesh");
  }
  return map;
}

// map.vtp, the CT's surface and centerline when extracted, and skeleton.png, encoded and then
// staged. With more than one thread (vtkSMPTools) they are encoded on a second thread while the
// main one renders the straight maps (issue 21): the encoding is serial (0.12 s of CPU for the
// 100k colon) and so is much of each rendering, so on 2 cores the pair takes about as long as the
// longer. The two touch different data objects (the map filter's MapPort, StagesPort and
// BoundaryPort here; StraightPort and RectanglePort there), and the files are the same bytes
// either way. map.png is rendered after Finish(), so nothing reads MapPort on two threads.
class MapFileEncoding
{
public:
  MapFileEncoding(OutputTransaction& output, const MapOptions& o, const MapInputs& in,
    vtkTubeMapContextPreservingMap* map, bool concurrent)
    : Output(output)
  {
    this->Add("map.vtp", map->GetOutput(vtkTubeMapContextPreservingMap::MapPort));
    if (o.FromCT)
    {
      this->Add("surface.vtp", vtkPolyData::SafeDownCast(in.Mesh->GetOutputDataObject(0)));
      this->Add("centerline.vtp", vtkPolyData::SafeDownCast(in.Centerline->GetOutputDataObject(0)));
    }
    this->Stages = map->GetOutput(vtkTubeMapContextPreservingMap::StagesPort);
    this->Boundary = map->GetOutput(vtkTubeMapContextPreservingMap::BoundaryPort);
    this->SkeletonPath = output.FinalPath("skeleton.png");
    ClearVTKError();
    this->IsConcurrent = concurrent;
    if (concurrent)
    {
      this->Worker = std::thread([this]() { this->Encode(); });
    }
    else
    {
      this->Encode();
    }
  }
  ~MapFileEncoding() { this->Join(); }
  bool Concurrent() const { return this->IsConcurrent; }
  MapFileEncoding(const MapFileEncoding&) = delete;
  MapFileEncoding& operator=(const MapFileEncoding&) = delete;

  // Waits for the encoding, rethrows its error, stages the files.
  void Finish()
  {
    this->Join();
    if (this->Failure)
    {
      std::rethrow_exception(this->Failure);
    }
    for (File& f : this->Files)
    {
      this->Output.Stage(f.Name, f.Bytes);
      f.Bytes = std::string();
    }
    this->Output.Stage("skeleton.png", this->SkeletonBytes);
    this->SkeletonBytes = std::string();
  }

private:
  struct File
  {
    std::string Name, Path;
    vtkPolyData* Data = nullptr;
    std::string Bytes;
  };
  void Add(const char* name, vtkPolyData* data)
  {
    this->Files.push_back({ name, this->Output.FinalPath(name), data, std::string() });
  }
  // Never throws (it may run on the worker): the first error is kept for Finish().
  void Encode()
  {
    try
    {
      for (File& f : this->Files)
      {
        f.Bytes = EncodePolyData(f.Path, f.Data);
      }
      this->SkeletonBytes = EncodePNG(this->SkeletonPath, SkeletonFigure(this->Stages, this->Boundary));
    }
    catch (...)
    {
      this->Failure = std::current_exception();
    }
  }
  void Join()
  {
    if (this->Worker.joinable())
    {
      this->Worker.join();
    }
  }

  OutputTransaction& Output;
  std::vector<File> Files;
  vtkPolyData* Stages = nullptr;
  vtkPolyData* Boundary = nullptr;
  std::string SkeletonPath, SkeletonBytes;
  std::exception_ptr Failure;
  bool IsConcurrent = false;
  std::thread Worker;
};

// Rendering (paper section 5.3): map.png and straight.png, through the CT when given, else the
// mesh's shading.
class MapRendering
{
public:
  MapRendering(const MapOptions& o, vtkAlgorithm* volumeReader, Progress& progress)
    : Options(o)
    , VolumeReader(volumeReader)
    , Prog(progress)
  {
  }

  // The picture of one map mesh (--whole-colon: all segments at once).
  vtkSmartPointer<vtkImageData> Picture(vtkPolyData* mesh, const std::string& stage)
  {
    return this->Render(mesh, stage);
  }

  // map.png.
  void Map(OutputTransaction& output, vtkTubeMapContextPreservingMap* map)
  {
    StagePNG(output, "map.png", this->Render(map->GetOutput(vtkTubeMapContextPreservingMap::MapPort), "rendering map"));
  }

  // straight.png's picture: the straight strip above the rectangle.
  vtkSmartPointer<vtkImageData> Straight(vtkTubeMapContextPreservingMap* map)
  {
    vtkNew<vtkImageAppend> stack;
    stack->SetAppendAxis(1);
    stack->PreserveExtentsOff();
    stack->AddInputData(this->Render(map->GetOutput(vtkTubeMapContextPreservingMap::StraightPort), "rendering strip"));
    stack->AddInputData(this->Render(map->GetOutput(vtkTubeMapContextPreservingMap::RectanglePort), "rendering rectangle"));
    stack->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(stack->GetOutput());
    return image;
  }

private:
  vtkSmartPointer<vtkImageData> Render(vtkPolyData* mesh, const std::string& stage)
  {
    const MapOptions& o = this->Options;
    vtkSmartPointer<vtkTubeMapMapRendererBase> caster;
    if (o.Renderer == "gpu" || o.Renderer == "volume-mapper")
    {
      caster = vtkSmartPointer<vtkTubeMapVolumeMapperMapRenderer>::New();
    }
    else
    {
      caster = vtkSmartPointer<vtkTubeMapMapRayCaster>::New();
    }
    caster->SetInputData(0, mesh);
    if (this->VolumeReader)
    {
      caster->SetInputConnection(1, this->VolumeReader->GetOutputPort());
    }
    else
    {
      caster->SetMode(vtkTubeMapMapRendererBase::MeshShading);
    }
    caster->SetLongerSidePixels(static_cast<int>(o.Resolution));
    caster->SetSupersampling(static_cast<int>(o.Supersampling));
    this->Prog.Watch(caster, stage);
    Run(caster, stage);
    this->Prog.Finish(stage);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(caster->GetOutput());
    return image;
  }

  const MapOptions& Options;
  vtkAlgorithm* VolumeReader;
  Progress& Prog;
};

// report.json, staged last: it describes the files staged before it.
// --whole-colon's report blocks (null without it).
struct WholeColonReport
{
  Json Summary, Segments, Gaps;
};

void StageReport(OutputTransaction& output, const Arguments& args, const MapOptions& o,
  MapInputs& in, vtkAlgorithm* volumeReader, const StageClock& clock, vtkFieldData* mapFields,
  WholeColonReport whole = {})
{
  MapRunFacts facts;
  facts.Source = o.FromCT ? (args.Has("dicom") ? "dicom" : "volume") : "mesh";
  facts.Mesh = o.FromCT ? std::string() : o.MeshFile;
  facts.Centerline = o.FromCT ? std::string() : o.CenterlineFile;
  facts.CT = args.Has("dicom") ? args.String("dicom") : args.String("volume");
  if (auto* dicom = vtkTubeMapDICOMSeriesReader::SafeDownCast(volumeReader))
  {
    facts.CTGeometry = "dicom";
    facts.GantryTiltDegrees = dicom->GetGantryTilt();
  }
  else if (auto* file = vtkTubeMapVolumeReader::SafeDownCast(volumeReader))
  {
    facts.CTGeometry = file->GetGeometrySource();
  }
  if (o.FromCT)
  {
    facts.Segmentation = std::move(in.Segmentation);
    facts.Surface = std::move(in.Surface);
    facts.CenterlineExtraction = std::move(in.CenterlineExtraction);
    facts.ColonSegments = std::move(in.ColonSegments);
  }
  facts.WholeColon = std::move(whole.Summary);
  facts.Segments = std::move(whole.Segments);
  facts.Gaps = std::move(whole.Gaps);
  facts.Repair = !args.Flag("no-repair");
  facts.Seconds = clock.Seconds;
  facts.Memory = clock.Memory;
  output.Stage("report.json", ReportJson(facts, mapFields).dump(2) + "\n");
}
}

// After the commit: a defective map is written, marked in report.json and map.vtp (Map.Valid =
// 0), and the run ends with exit code 4 and one line naming the defects; else "<what> written".
int MapExitCode(const Arguments& args, const MapOptions& o, vtkFieldData* mapFields,
  const std::string& what)
{
  const std::string defects = DefectLine(mapFields);
  if (!defects.empty())
  {
    std::fprintf(stderr,
      "tubemap: error: the map is defective: %s (written to %s, marked \"valid\": false in "
      "report.json)\n",
      defects.c_str(), o.Out.c_str());
    return ExitDefectiveMap;
  }
  if (!args.Flag("quiet"))
  {
    std::fprintf(stderr, "tubemap: %s written to %s\n", what.c_str(), o.Out.c_str());
  }
  return ExitOk;
}

// --whole-colon (issue 24): every air segment of the colon on one map. The colon label's
// complete centerline (through the collapsed parts) is laid out once as a map's centerline is
// (vtkTubeMapSkeletonLayout: projection, lengthening, untangling, spacing; the 2D length is the
// 3D length); each segment is extracted and mapped as a single tube (ExtractFromCT,
// ComputeMap) with its stretch of that 2D skeleton, between its start and end arc, as its
// placed skeleton, so its target domain is the ribbon there and the segments lie in colon
// order on one map. The gaps are the 2D skeleton's stretches between them (gaps.vtp, dashed in
// map.png), as long on the map as along the colon's centerline.
namespace
{
// The whole colon's 2D skeleton (layout port 0) between colon arcs a and b (mm; a > b: from b
// back to a), as a polyline with Position3D and ArcLength (colon arc) point data. The 2D points
// are taken at 2D arc length (arc2, the skeleton's own, scaled to the colon's length: the
// layout's is its 3D length, but locally untangling and spacing stretch or shrink it by up to
// a fifth, seen on the phantom's sigmoid), so each stretch is on the map as long as along the
// colon; Position3D at 3D arc length (arc3).
vtkSmartPointer<vtkPolyData> SkeletonStretch(vtkPolyData* skeleton, const std::vector<double>& arc2,
  const std::vector<double>& arc3, double a, double b)
{
  namespace names = tubemap::ArrayNames;
  vtkDataArray* p3 = skeleton->GetPointData()->GetArray(names::Position3D);
  const double lo = std::min(a, b), hi = std::max(a, b);
  // The point at arc s of a polyline given by `get` and its cumulative arc `arc`.
  auto interpolate = [](const std::vector<double>& arc, double s, auto get, double* out) {
    const std::size_t k = static_cast<std::size_t>(
      std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(arc.size()) - 1,
        std::max<std::ptrdiff_t>(1, std::upper_bound(arc.begin(), arc.end(), s) - arc.begin())));
    const double span = arc[k] - arc[k - 1];
    const double t = span > 0.0 ? std::min(1.0, std::max(0.0, (s - arc[k - 1]) / span)) : 0.0;
    double u[3], v[3];
    get(static_cast<vtkIdType>(k - 1), u);
    get(static_cast<vtkIdType>(k), v);
    for (int c = 0; c < 3; ++c)
    {
      out[c] = u[c] + t * (v[c] - u[c]);
    }
  };
  std::vector<double> samples{ lo };
  for (double s : arc2)
  {
    if (s > lo && s < hi)
    {
      samples.push_back(s);
    }
  }
  samples.push_back(hi);
  if (a > b)
  {
    std::reverse(samples.begin(), samples.end());
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> position, arcLength;
  position->SetName(names::Position3D);
  position->SetNumberOfComponents(3);
  arcLength->SetName(names::ArcLength);
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<vtkIdType>(samples.size()));
  for (double s : samples)
  {
    double x[3], y[3];
    interpolate(arc2, s, [skeleton](vtkIdType i, double* p) { skeleton->GetPoint(i, p); }, x);
    interpolate(arc3, s, [p3](vtkIdType i, double* p) { p3->GetTuple(i, p); }, y);
    line->InsertCellPoint(points->InsertNextPoint(x[0], x[1], 0.0));
    position->InsertNextTuple(y);
    arcLength->InsertNextValue(s);
  }
  out->SetPoints(points);
  out->SetLines(line);
  out->GetPointData()->AddArray(position);
  out->GetPointData()->AddArray(arcLength);
  return out;
}

double PolylineLength2D(vtkPolyData* line)
{
  double length = 0.0;
  for (vtkIdType i = 1; i < line->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    line->GetPoint(i - 1, p);
    line->GetPoint(i, q);
    length += std::hypot(q[0] - p[0], q[1] - p[1]);
  }
  return length;
}

// Marks every point and cell of `data` as colon segment k (ArrayNames::ColonSegmentId).
void MarkSegment(vtkPolyData* data, int k)
{
  for (vtkDataSetAttributes* a : { static_cast<vtkDataSetAttributes*>(data->GetPointData()),
         static_cast<vtkDataSetAttributes*>(data->GetCellData()) })
  {
    vtkNew<vtkIntArray> id;
    id->SetName(tubemap::ArrayNames::ColonSegmentId);
    const vtkIdType n = a == data->GetPointData() ? data->GetNumberOfPoints() : data->GetNumberOfCells();
    id->SetNumberOfValues(n);
    id->Fill(k);
    a->AddArray(id);
  }
}

// The wall's area (Position3D) and the map's area (the points) of a map mesh, mm^2.
std::pair<double, double> MapAreas(vtkPolyData* map)
{
  vtkDataArray* p3 = map->GetPointData()->GetArray(tubemap::ArrayNames::Position3D);
  double wall = 0.0, flat = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < map->GetNumberOfCells(); ++c)
  {
    map->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 3)
    {
      continue;
    }
    double m[3][3], e1[3], e2[3], n[3];
    for (int k = 0; k < 3; ++k)
    {
      p3->GetTuple(ids->GetId(k), m[k]);
    }
    vtkMath::Subtract(m[1], m[0], e1);
    vtkMath::Subtract(m[2], m[0], e2);
    vtkMath::Cross(e1, e2, n);
    wall += 0.5 * vtkMath::Norm(n);
    double u[3], v[3], w[3];
    map->GetPoint(ids->GetId(0), u);
    map->GetPoint(ids->GetId(1), v);
    map->GetPoint(ids->GetId(2), w);
    flat += 0.5 * std::fabs((v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0]));
  }
  return { wall, flat };
}

void SetFigure(vtkFieldData* fd, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (double v : values)
  {
    a->InsertNextValue(v);
  }
  fd->AddArray(a);
}

// Dashes (4 mm drawn, 3 mm left out) along each gap polyline into map.png, in map mm through the
// image's origin and spacing (the renderers' output geometry); parts outside the image are
// left out.
void DrawGapMarkers(vtkImageData* image, vtkPolyData* gaps)
{
  if (!image || image->GetScalarType() != VTK_UNSIGNED_CHAR)
  {
    return;
  }
  double origin[3], spacing[3];
  int extent[6];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetExtent(extent);
  const int comps = image->GetNumberOfScalarComponents();
  const unsigned char ink[4] = { 230, 40, 40, 255 };
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < gaps->GetNumberOfCells(); ++c)
  {
    gaps->GetCellPoints(c, ids);
    double along = 0.0;
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i)
    {
      double p[3], q[3];
      gaps->GetPoint(ids->GetId(i - 1), p);
      gaps->GetPoint(ids->GetId(i), q);
      const double length = std::hypot(q[0] - p[0], q[1] - p[1]);
      const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * spacing[0]))));
      for (int s = 0; s <= steps; ++s)
      {
        const double t = static_cast<double>(s) / steps;
        if (std::fmod(along + t * length, 7.0) > 4.0)
        {
          continue;
        }
        const int x = static_cast<int>(std::lround((p[0] + t * (q[0] - p[0]) - origin[0]) / spacing[0]));
        const int y = static_cast<int>(std::lround((p[1] + t * (q[1] - p[1]) - origin[1]) / spacing[1]));
        for (int dx = -1; dx <= 1; ++dx)
        {
          for (int dy = -1; dy <= 1; ++dy)
          {
            const int i = x + dx, j = y + dy;
            if (i < extent[0] || i > extent[1] || j < extent[2] || j > extent[3])
            {
              continue;
            }
            auto* pixel = static_cast<unsigned char*>(image->GetScalarPointer(i, j, extent[4]));
            for (int k = 0; k < comps && k < 4; ++k)
            {
              pixel[k] = ink[k];
            }
          }
        }
      }
      along += length;
    }
  }
}

// One colon segment's map (or why there is none).
struct SegmentMap
{
  std::size_t Index = 0;
  double Start = 0, End = 0;
  vtkSmartPointer<vtkPolyData> Map, Surface;
  MapInputs In;
  std::string Failure;
};

int RunWholeColonMap(const Arguments& args, const MapOptions& o, OutputTransaction& output,
  Progress& progress, StageClock& clock, vtkAlgorithm* volumeReader)
{
  namespace names = tubemap::ArrayNames;
  // The colon's course and segments (tubemap::ColonSegments): from the label or from the CT
  // alone (FindColonSegments). Either gives the same three things: the
  // colon_segments block (segments with seed_lps and arcs, gaps, bridges, colon_length_mm),
  // the centerline as vtkTubeMapColonSegments outputs it (Radius, ArcLength), and the region
  // the segmentation keeps to (null: the whole CT).
  vtkSmartPointer<vtkAlgorithm> region, colonLine;
  Json colon = FindColonSegments(o, volumeReader, progress, clock, region, &colonLine);

  auto layout = vtkSmartPointer<vtkTubeMapSkeletonLayout>::New();
  layout->SetInputConnection(colonLine->GetOutputPort());
  layout->SetRibbonWidthFactor(o.RibbonWidth);
  SetMapView(args, volumeReader, layout.Get());
  progress.Watch(layout, "colon layout");
  Run(layout, "colon layout");
  progress.Finish("colon layout");
  clock.Lap("colon_layout");
  vtkPolyData* skeleton = layout->GetOutput(0);
  vtkDataArray* resampledArc = layout->GetOutput(1)->GetPointData()->GetArray(names::ArcLength);
  if (!resampledArc || resampledArc->GetNumberOfTuples() != skeleton->GetNumberOfPoints() ||
    skeleton->GetNumberOfPoints() < 2)
  {
    throw std::runtime_error("colon layout: the laid-out skeleton has no arc length");
  }
  // The layout's 1 mm resampling shortens bends by a little: its arc is scaled to the label
  // centerline's, in which the segments' intervals are given.
  const double colonLength = colon["colon_length_mm"].get<double>();
  const std::size_t points = static_cast<std::size_t>(skeleton->GetNumberOfPoints());
  std::vector<double> arc(points), arc2(points, 0.0);
  for (std::size_t i = 0; i < points; ++i)
  {
    arc[i] = resampledArc->GetComponent(static_cast<vtkIdType>(i), 0);
    if (i > 0)
    {
      double p[3], q[3];
      skeleton->GetPoint(static_cast<vtkIdType>(i - 1), p);
      skeleton->GetPoint(static_cast<vtkIdType>(i), q);
      arc2[i] = arc2[i - 1] + std::hypot(q[0] - p[0], q[1] - p[1]);
    }
  }
  for (std::vector<double>* a : { &arc, &arc2 })
  {
    const double scale = colonLength / a->back();
    for (double& x : *a)
    {
      x *= scale;
    }
  }

  std::vector<SegmentMap> maps;
  const std::size_t count = colon["segments"].size();
  // Intervals that overlap (a segment abutting another part of the colon, tubemapColonSegments.h
  // step 3) would put two maps on one stretch of the skeleton: they meet at the overlap's
  // middle instead.
  std::vector<std::pair<double, double>> interval;
  for (const Json& segment : colon["segments"])
  {
    interval.emplace_back(segment["start_arc_mm"].get<double>(), segment["end_arc_mm"].get<double>());
    const std::size_t k = interval.size() - 1;
    if (k > 0 && interval[k].first < interval[k - 1].second)
    {
      const double middle = 0.5 * (interval[k].first + interval[k - 1].second);
      interval[k - 1].second = middle;
      interval[k].first = middle;
    }
  }
  for (std::size_t k = 0; k < count; ++k)
  {
    SegmentMap m;
    m.Index = k;
    m.Start = interval[k].first;
    m.End = interval[k].second;
    try
    {
      m.In = ExtractFromCT(args, o, volumeReader, progress, clock, { &colon, region, k });
      // The stretch runs the way the segment's own centerline does (its tips in either order).
      vtkPolyData* own = vtkPolyData::SafeDownCast(m.In.Centerline->GetOutputDataObject(0));
      vtkSmartPointer<vtkPolyData> stretch = SkeletonStretch(skeleton, arc2, arc, m.Start, m.End);
      vtkDataArray* p3 = stretch->GetPointData()->GetArray(names::Position3D);
      double first[3], last[3], a[3], b[3];
      own->GetPoint(0, first);
      own->GetPoint(own->GetNumberOfPoints() - 1, last);
      p3->GetTuple(0, a);
      p3->GetTuple(p3->GetNumberOfTuples() - 1, b);
      auto dist = [](const double* x, const double* y) {
        return std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
      };
      if (dist(first, b) + dist(last, a) < dist(first, a) + dist(last, b))
      {
        stretch = SkeletonStretch(skeleton, arc2, arc, m.End, m.Start);
      }
      vtkNew<vtkTrivialProducer> placed;
      placed->SetOutput(stretch);
      const auto map = ComputeMap(args, o, m.In, volumeReader, progress, clock, placed, layout);
      m.Map = vtkSmartPointer<vtkPolyData>::New();
      m.Map->DeepCopy(map->GetOutput(vtkTubeMapContextPreservingMap::MapPort));
      MarkSegment(m.Map, static_cast<int>(k));
      m.Surface = vtkSmartPointer<vtkPolyData>::New();
      m.Surface->DeepCopy(vtkPolyData::SafeDownCast(m.In.Mesh->GetOutputDataObject(0)));
      MarkSegment(m.Surface, static_cast<int>(k));
      m.In.Mesh = nullptr; // the pipelines' memory is freed; the copies are kept
      m.In.Centerline = nullptr;
    }
    catch (const UsageError&)
    {
      throw;
    }
    catch (const std::exception& e)
    {
      // One segment that cannot be mapped (not lumen in the CT, a surface the map refuses) is
      // left off the map and reported; the others are still mapped.
      m.Failure = e.what();
      m.Map = nullptr;
    }
    maps.push_back(std::move(m));
  }

  vtkNew<vtkAppendPolyData> mapAppend, surfaceAppend;
  Json segments = Json::array();
  const SegmentMap* firstMapped = nullptr;
  double mappedLength = 0.0, flipped = 0.0;
  std::vector<tubemap::MapDefect> defects;
  std::vector<double> mappedStart, mappedEnd;
  for (const SegmentMap& m : maps)
  {
    Json entry = { { "index", m.Index }, { "length_mm", Number(m.End - m.Start) },
      { "area_mm2", nullptr }, { "map_area_mm2", nullptr }, { "flipped_triangles", nullptr },
      { "start_arc_mm", Number(m.Start) }, { "end_arc_mm", Number(m.End) },
      { "mapped", m.Map != nullptr } };
    colon["segments"][m.Index]["mapped"] = m.Map != nullptr;
    if (!m.Map)
    {
      entry["failure"] = m.Failure;
      segments.push_back(entry);
      continue;
    }
    firstMapped = firstMapped ? firstMapped : &m;
    vtkFieldData* fd = m.Map->GetFieldData();
    const std::pair<double, double> areas = MapAreas(m.Map);
    entry["area_mm2"] = Number(areas.first);
    entry["map_area_mm2"] = Number(areas.second);
    entry["flipped_triangles"] = Number(FieldNumber(fd, names::MapFlippedTriangles));
    entry["valid"] = FieldNumber(fd, names::MapValid) == 1.0;
    entry["faces"] = Number(static_cast<double>(m.Map->GetNumberOfCells()));
    entry["segmentation"] = m.In.Segmentation;
    entry["centerline"] = m.In.CenterlineExtraction;
    segments.push_back(entry);
    mappedLength += m.End - m.Start;
    mappedStart.push_back(m.Start);
    mappedEnd.push_back(m.End);
    flipped += FieldNumber(fd, names::MapFlippedTriangles);
    for (tubemap::MapDefect& d : ReadMapDefects(fd))
    {
      d.Message = "colon segment " + std::to_string(m.Index + 1) + ": " + d.Message;
      defects.push_back(std::move(d));
    }
    mapAppend->AddInputData(m.Map);
    surfaceAppend->AddInputData(m.Surface);
  }
  if (!firstMapped)
  {
    throw InputError("whole colon: none of the " + std::to_string(count) +
      " colon segments could be mapped (segment 1: " + maps.front().Failure + ")");
  }
  mapAppend->Update();
  surfaceAppend->Update();
  auto wholeMap = vtkSmartPointer<vtkPolyData>::New();
  wholeMap->ShallowCopy(mapAppend->GetOutput());
  // The figures of the first mapped segment, then the whole map's own.
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(firstMapped->Map->GetFieldData());
  SetFigure(fd, names::MapFlippedTriangles, { flipped });
  SetFigure(fd, names::MapSkeletonLength3D, { colonLength });
  SetFigure(fd, names::MapSkeletonLength2D, { PolylineLength2D(skeleton) });
  // Map.Valid: every segment's map valid (each defect named with its segment).
  tubemap::vtkbridge::AddMapDefects(fd, defects);
  SetFigure(fd, names::ColonSegmentsStartArc, mappedStart);
  SetFigure(fd, names::ColonSegmentsEndArc, mappedEnd);

  // The gaps: the colon's own (collapsed or fluid-filled parts, its ends beyond the first and
  // last segment) and the stretches of segments that could not be mapped.
  struct Gap
  {
    double Start, End;
    bool Unmapped;
  };
  std::vector<Gap> gapList;
  for (const Json& g : colon["gaps"])
  {
    gapList.push_back({ g["start_arc_mm"].get<double>(), g["end_arc_mm"].get<double>(), false });
  }
  for (const SegmentMap& m : maps)
  {
    if (!m.Map)
    {
      gapList.push_back({ m.Start, m.End, true });
    }
  }
  std::sort(gapList.begin(), gapList.end(), [](const Gap& a, const Gap& b) { return a.Start < b.Start; });
  vtkNew<vtkAppendPolyData> gapAppend;
  Json gaps = Json::array();
  std::vector<double> gapStart, gapEnd;
  for (std::size_t g = 0; g < gapList.size(); ++g)
  {
    vtkSmartPointer<vtkPolyData> line = SkeletonStretch(skeleton, arc2, arc, gapList[g].Start, gapList[g].End);
    vtkNew<vtkIntArray> id;
    id->SetName(names::ColonSegmentId);
    id->InsertNextValue(-1);
    line->GetCellData()->AddArray(id);
    gapAppend->AddInputData(line);
    gapStart.push_back(gapList[g].Start);
    gapEnd.push_back(gapList[g].End);
    // How much of the gap is a bridge: with a label, straight between label pieces (a guess at
    // the colon's course, tubemapColonSegments.h step 1); with the CT course, the crossing's
    // path through tissue (tubemapColonCourse.h).
    double bridged = 0.0;
    for (const Json& b : colon["bridges"])
    {
      bridged += std::max(0.0, std::min(gapList[g].End, b["end_arc_mm"].get<double>()) -
          std::max(gapList[g].Start, b["start_arc_mm"].get<double>()));
    }
    gaps.push_back({ { "start_arc_mm", Number(gapList[g].Start) },
      { "end_arc_mm", Number(gapList[g].End) },
      { "length_mm", Number(gapList[g].End - gapList[g].Start) },
      { "map_length_mm", Number(PolylineLength2D(line)) },
      { "bridged_mm", Number(bridged) },
      { "kind", gapList[g].Unmapped ? "unmapped segment" : "no air" } });
  }
  auto gapLines = vtkSmartPointer<vtkPolyData>::New();
  if (!gapList.empty())
  {
    gapAppend->Update();
    gapLines->ShallowCopy(gapAppend->GetOutput());
  }
  SetFigure(fd, names::ColonGapsStartArc, gapStart);
  SetFigure(fd, names::ColonGapsEndArc, gapEnd);
  SetFigure(gapLines->GetFieldData(), names::ColonGapsStartArc, gapStart);
  SetFigure(gapLines->GetFieldData(), names::ColonGapsEndArc, gapEnd);
  wholeMap->SetFieldData(fd);

  const double fraction = colonLength > 0.0 ? mappedLength / colonLength : 0.0;
  colon["mapped_segment"] = nullptr;
  colon["mapped_length_fraction"] = Number(fraction);
  std::size_t mappedCount = 0;
  for (const SegmentMap& m : maps)
  {
    mappedCount += m.Map ? 1 : 0;
  }
  if (mappedCount < count)
  {
    PrintWarning("the whole-colon map shows " + std::to_string(mappedCount) + " of " +
      std::to_string(count) + " colon segments (report.json segments: failure)");
  }

  StagePolyData(output, "map.vtp", wholeMap);
  StagePolyData(output, "surface.vtp", surfaceAppend->GetOutput());
  StagePolyData(output, "centerline.vtp", vtkPolyData::SafeDownCast(colonLine->GetOutputDataObject(0)));
  StagePolyData(output, "gaps.vtp", gapLines);
  StagePNG(output, "skeleton.png", SkeletonFigure(layout->GetOutput(2), nullptr));
  clock.Lap("map_files");
  if (!args.Flag("no-render"))
  {
    MapRendering rendering(o, volumeReader, progress);
    vtkSmartPointer<vtkImageData> picture = rendering.Picture(wholeMap, "rendering map");
    DrawGapMarkers(picture, gapLines);
    StagePNG(output, "map.png", picture);
    clock.Lap("render");
  }
  MapInputs in = std::move(const_cast<SegmentMap*>(firstMapped)->In);
  in.ColonSegments = colon;
  Json whole = { { "colon_length_mm", Number(colonLength) },
    { "segments_total", count }, { "segments_mapped", mappedCount },
    { "mapped_length_mm", Number(mappedLength) }, { "mapped_length_fraction", Number(fraction) },
    { "skeleton_length_2d_mm", Number(PolylineLength2D(skeleton)) },
    { "flipped_triangles", Number(flipped) } };
  StageReport(output, args, o, in, volumeReader, clock, fd, { whole, segments, gaps });
  output.Commit();
  return MapExitCode(args, o, fd,
    "whole-colon map (" + std::to_string(mappedCount) + " of " + std::to_string(count) + " segments)");
}
}

int RunMap(const Arguments& args)
{
  const MapOptions o = CheckMapArguments(args);
  // The folder is checked, created and locked now, so a run that could not save its result, or
  // that would collide with another run, is refused before any work.
  OutputTransaction output(o.Out, MapOutputNames(args, o));
  Progress progress(args.Flag("quiet"));
  // Per-stage peaks reset the kernel's peak-RSS mark, which lowers the ru_maxrss a parent
  // (/usr/bin/time, a benchmark) sees: only when asked (report.json's peak_rss_mib stays true).
  tubemap::StageMemoryMeter::SetEnabled(args.Flag("stage-memory"));
  StageClock clock;

  const vtkSmartPointer<vtkAlgorithm> volumeReader = ReadCT(args, progress);
  if (o.WholeColon)
  {
    return RunWholeColonMap(args, o, output, progress, clock, volumeReader);
  }
  MapInputs in = o.FromCT ? ExtractFromCT(args, o, volumeReader, progress, clock)
                          : ReadMeshAndCenterline(o, clock);
  const auto map = ComputeMap(args, o, in, volumeReader, progress, clock);
  // The files and the straight maps at once where there are threads (MapFileEncoding), else the
  // files, map.png and straight.png one after the other (--threads 1). Either way the files are
  // staged in that order and a failure names what a serial run names: a failed straight map is
  // reported only after map.png (whose failure comes first), as it would come after it.
  // map_files_total is the wait for the encoding after the straight maps when concurrent.
  const bool render = !args.Flag("no-render");
  MapRendering rendering(o, volumeReader, progress);
  MapFileEncoding files(output, o, in, map, render && vtkSMPTools::GetEstimatedNumberOfThreads() > 1);
  vtkSmartPointer<vtkImageData> straight;
  std::exception_ptr straightFailure;
  if (files.Concurrent())
  {
    try
    {
      straight = rendering.Straight(map);
    }
    catch (...)
    {
      straightFailure = std::current_exception();
    }
    clock.Lap("render_straight");
  }
  files.Finish();
  clock.Lap("map_files");
  if (render)
  {
    rendering.Map(output, map);
    clock.Lap("render");
    if (straightFailure)
    {
      std::rethrow_exception(straightFailure);
    }
    if (!straight)
    {
      straight = rendering.Straight(map);
    }
    StagePNG(output, "straight.png", straight);
    if (!files.Concurrent())
    {
      clock.Lap("render_straight");
    }
  }
  vtkFieldData* mapFields = map->GetOutput(vtkTubeMapContextPreservingMap::MapPort)->GetFieldData();
  StageReport(output, args, o, in, volumeReader, clock, mapFields);
  output.Commit();
  return MapExitCode(args, o, mapFields, "map");
}

void CheckMapCommandLine(const Arguments& args)
{
  args.Integer("threads", 0, 1024); // as main() checks it for map
  try
  {
    CheckMapArguments(args);
  }
  catch (const InputError&)
  {
    // The input files are checked by the study's own run (its failure, not the manifest's):
    // CheckMapArguments checks them after every command-line check.
  }
}
}
}
