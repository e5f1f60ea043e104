// SPDX-License-Identifier: BSD-3-Clause
// `tubemap map`: the whole pipeline from a surface mesh and its centerline (and optionally the
// CT) to the map, its pictures and a JSON report.
#include "tubemapCommands.h"

#include "vtkTubeMapContextPreservingMap.h"
#include "vtkTubeMapDICOMSeriesReader.h"
#include "vtkTubeMapMapRayCaster.h"
#include "vtkTubeMapMidlineJSONReader.h"
#include "vtkTubeMapSurfaceReader.h"
#include "vtkTubeMapVolumeReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkImageAppend.h>
#include <vtkImageCanvasSource2D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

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

bool EndsWith(const std::string& s, const std::string& e)
{
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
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

void WritePolyData(vtkPolyData* data, const std::string& path)
{
  const std::string tmp = TemporaryName(path);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(data);
  w->SetFileName(tmp.c_str());
  w->SetDataModeToBinary();
  if (w->Write() != 1)
  {
    std::remove(tmp.c_str());
    throw InputError("cannot write '" + path + "'");
  }
  CommitFile(tmp, path);
}

void WritePNG(vtkImageData* image, const std::string& path)
{
  const std::string tmp = TemporaryName(path);
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(image);
  w->SetFileName(tmp.c_str());
  w->Write();
  if (w->GetErrorCode() != 0)
  {
    std::remove(tmp.c_str());
    throw InputError("cannot write '" + path + "'");
  }
  CommitFile(tmp, path);
}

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

std::string Json(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

const char* const kMapHelp = R"(tubemap map --mesh FILE --centerline FILE [--dicom DIR | --volume FILE] --out DIR [options]

Runs the whole context preserving map: mesh validation and topology repair, skeleton layout
(projection, lengthening, untangling, smoothing, spacing), slicing and boundary placement, Ricci
flow to rectangles, harmonic map and composition, and rendering. Writes to DIR:
  map.vtp         the flattened mesh with every array (Position3D, CameraPosition, ...)
  map.png         the rendered map (ray cast through the CT when one is given, else the mesh)
  skeleton.png    the skeleton at each stage, and the map's boundary
  straight.png    the straightened maps for comparison (the rectangle, the radius strip)
  report.json     input, repair, per-stage seconds and the quality figures

Inputs:
  --mesh FILE         closed surface: .vtp, .vtk, .stl, .obj, .ply (mm)
  --centerline FILE   its centerline: .vtp/.vtk polyline (Radius array optional) or midline .json
  --dicom DIR         the CT as a DICOM series (gives the supine view plane and the rendering)
  --volume FILE       the CT as NIfTI / NRRD / MHA
  --out DIR           output folder (created)

Options:
  --view MODE         supine (default: the DICOM header's supine plane, or the coronal plane
                      of patient LPS coordinates), auto (search the plane with fewest
                      crossings), or rx,ry,rz,ux,uy,uz (right and up vectors)
  --no-repair         refuse a mesh of genus > 0 instead of removing its handles
  --resolution N      pixels along the map's longer side (default 2048)
  --no-render         skip map.png and straight.png
  --quiet             no progress output
  --threads N         worker threads
)";
}

std::string MapCommandHelp()
{
  return kMapHelp;
}

Arguments MapArguments()
{
  Arguments a;
  a.AddOption("mesh");
  a.AddOption("centerline");
  a.AddOption("dicom");
  a.AddOption("volume");
  a.AddOption("out");
  a.AddOption("view", "supine");
  a.AddOption("resolution", "2048");
  a.AddOption("threads", "0");
  a.AddFlag("no-repair");
  a.AddFlag("no-render");
  a.AddFlag("quiet");
  return a;
}

int RunMap(const Arguments& args)
{
  if (!args.Has("out"))
  {
    throw UsageError("tubemap map needs --out DIR");
  }
  if (!args.Has("mesh") || !args.Has("centerline"))
  {
    throw UsageError("tubemap map needs --mesh FILE and --centerline FILE");
  }
  if (args.Has("dicom") && args.Has("volume"))
  {
    throw UsageError("give either --dicom or --volume, not both");
  }
  const long long resolution = args.Integer("resolution", 16, 16384);
  const std::string out = args.String("out");
  const std::string meshFile = args.String("mesh");
  const std::string centerlineFile = args.String("centerline");
  for (const std::string& f : { meshFile, centerlineFile })
  {
    if (!std::filesystem::exists(f))
    {
      throw InputError("input file '" + f + "' does not exist");
    }
  }
  Progress progress(args.Flag("quiet"));
  std::vector<std::pair<std::string, double>> seconds;
  double t0 = Now();
  auto lap = [&](const std::string& name) {
    const double t = Now();
    seconds.emplace_back(name, t - t0);
    t0 = t;
  };

  // Inputs.
  vtkNew<vtkTubeMapSurfaceReader> meshReader;
  meshReader->SetFileName(meshFile.c_str());
  try
  {
    Run(meshReader, "mesh");
  }
  catch (const std::exception& e)
  {
    throw InputError(e.what());
  }
  vtkSmartPointer<vtkAlgorithm> centerlineReader;
  if (EndsWith(centerlineFile, ".json"))
  {
    auto r = vtkSmartPointer<vtkTubeMapMidlineJSONReader>::New();
    r->SetFileName(centerlineFile.c_str());
    centerlineReader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkTubeMapSurfaceReader>::New();
    r->SetFileName(centerlineFile.c_str());
    centerlineReader = r;
  }
  try
  {
    Run(centerlineReader, "centerline");
  }
  catch (const std::exception& e)
  {
    throw InputError(e.what());
  }
  vtkSmartPointer<vtkAlgorithm> volumeReader;
  if (args.Has("dicom"))
  {
    auto r = vtkSmartPointer<vtkTubeMapDICOMSeriesReader>::New();
    r->SetDirectoryName(args.String("dicom").c_str());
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
      throw InputError(e.what());
    }
    progress.Finish("reading CT");
  }
  lap("read");

  // The map.
  vtkNew<vtkTubeMapContextPreservingMap> map;
  map->SetInputConnection(0, meshReader->GetOutputPort());
  map->SetInputConnection(1, centerlineReader->GetOutputPort());
  map->SetRepair(!args.Flag("no-repair"));
  const std::string view = args.String("view");
  if (view == "supine")
  {
    if (volumeReader)
    {
      map->SetViewSourceConnection(volumeReader->GetOutputPort());
      map->SetViewMode(vtkTubeMapContextPreservingMap::FromInput);
    }
  }
  else if (view == "auto")
  {
    map->SetViewMode(vtkTubeMapContextPreservingMap::Automatic);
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
    map->SetViewMode(vtkTubeMapContextPreservingMap::RightUp);
    map->SetRight(vec[0], vec[1], vec[2]);
    map->SetUp(vec[3], vec[4], vec[5]);
  }
  progress.Watch(map, "flattening");
  Run(map, "map");
  progress.Finish("flattening");
  lap("map");
  vtkPolyData* mapMesh = map->GetOutput(vtkTubeMapContextPreservingMap::MapPort);
  if (mapMesh->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("map: the flattening produced no mesh");
  }
  MakeDirectories(out);
  WritePolyData(mapMesh, out + "/map.vtp");
  WritePNG(SkeletonFigure(map->GetOutput(vtkTubeMapContextPreservingMap::StagesPort),
             map->GetOutput(vtkTubeMapContextPreservingMap::BoundaryPort)),
    out + "/skeleton.png");

  // Rendering (paper section 5.3): through the CT when given, else the mesh's shading.
  if (!args.Flag("no-render"))
  {
    auto render = [&](vtkPolyData* mesh, const std::string& stage) {
      auto caster = vtkSmartPointer<vtkTubeMapMapRayCaster>::New();
      caster->SetInputData(0, mesh);
      if (volumeReader)
      {
        caster->SetInputConnection(1, volumeReader->GetOutputPort());
      }
      else
      {
        caster->SetMode(vtkTubeMapMapRayCaster::MeshShading);
      }
      caster->SetLongerSidePixels(static_cast<int>(resolution));
      progress.Watch(caster, stage);
      Run(caster, stage);
      progress.Finish(stage);
      auto image = vtkSmartPointer<vtkImageData>::New();
      image->DeepCopy(caster->GetOutput());
      return image;
    };
    WritePNG(render(mapMesh, "rendering map"), out + "/map.png");
    lap("render");
    vtkNew<vtkImageAppend> stack;
    stack->SetAppendAxis(1);
    stack->PreserveExtentsOff();
    stack->AddInputData(render(map->GetOutput(vtkTubeMapContextPreservingMap::StraightPort), "rendering strip"));
    stack->AddInputData(render(map->GetOutput(vtkTubeMapContextPreservingMap::RectanglePort), "rendering rectangle"));
    stack->Update();
    WritePNG(stack->GetOutput(), out + "/straight.png");
    lap("render_straight");
  }

  // report.json
  vtkFieldData* fd = mapMesh->GetFieldData();
  auto fig = [fd](const char* name) {
    vtkDataArray* a = fd->GetArray(name);
    return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0)
                                           : std::numeric_limits<double>::quiet_NaN();
  };
  std::ostringstream j;
  j << "{\n";
  j << "  \"input\": {\"mesh\": \"" << meshFile << "\", \"centerline\": \"" << centerlineFile
    << "\", \"faces\": " << Json(fig("Map.InputTriangles")) << ", \"vertices\": "
    << Json(fig("Map.InputPoints")) << ", \"genus\": " << Json(fig("Map.InputGenus")) << "},\n";
  j << "  \"repair\": {\"enabled\": " << (args.Flag("no-repair") ? "false" : "true")
    << ", \"handles\": " << Json(fig("Map.RepairHandles")) << ", \"faces_added\": "
    << Json(fig("Map.RepairFacesAdded")) << ", \"area_affected_mm2\": "
    << Json(fig("Map.RepairAreaAffected")) << "},\n";
  j << "  \"stages\": {";
  bool first = true;
  for (vtkIdType i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    const char* name = fd->GetArrayName(static_cast<int>(i));
    if (name && std::string(name).rfind("Stage.", 0) == 0)
    {
      j << (first ? "" : ", ") << "\"" << std::string(name).substr(6) << "\": " << Json(fig(name));
      first = false;
    }
  }
  for (const auto& s : seconds)
  {
    j << (first ? "" : ", ") << "\"" << s.first << "_total\": " << Json(s.second);
    first = false;
  }
  j << "},\n";
  const std::pair<const char*, const char*> keys[] = {
    { "skeleton_length_3d", "Map.SkeletonLength3D" },
    { "skeleton_length_2d", "Map.SkeletonLength2D" },
    { "skeleton_intersections", "Map.SkeletonIntersections" },
    { "boundary_self_intersections", "Map.BoundarySelfIntersections" },
    { "boundary_min_shrink_factor", "Map.BoundaryMinShrinkFactor" },
    { "boundary_mean_shrink_factor", "Map.BoundaryMeanShrinkFactor" },
    { "flipped_triangles", "Map.FlippedTriangles" },
    { "conformal_distortion_mean", "Map.DistortionMean" },
    { "conformal_distortion_max", "Map.DistortionMax" },
    { "modulus_surface", "Map.ModulusSurface" },
    { "modulus_target", "Map.ModulusTarget" },
    { "target_min_angle_deg", "Map.TargetMinAngle" },
    { "map_aspect", "Map.MapAspect" },
    { "straight_aspect", "Map.StraightAspect" },
  };
  for (size_t i = 0; i < sizeof(keys) / sizeof(keys[0]); ++i)
  {
    j << "  \"" << keys[i].first << "\": " << Json(fig(keys[i].second))
      << (i + 1 < sizeof(keys) / sizeof(keys[0]) ? ",\n" : "\n");
  }
  j << "}\n";
  WriteFileAtomically(out + "/report.json", j.str());
  if (!args.Flag("quiet"))
  {
    std::fprintf(stderr, "tubemap: map written to %s\n", out.c_str());
  }
  return ExitOk;
}
}
}
