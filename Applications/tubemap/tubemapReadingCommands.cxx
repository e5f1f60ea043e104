// SPDX-License-Identifier: BSD-3-Clause
// `tubemap flythrough` and `tubemap coverage` (issue 23): the endoluminal fly-through of a map
// folder's colon in both directions, and which parts of its wall that fly-through shows.
#include "tubemapCommands.h"
#include "tubemapOutputTransaction.h"

#include "tubemapArrayNames.h"
#include "tubemapCoverageImage.h"
#include "tubemapEndoluminalView.h"
#include "tubemapError.h"
#include "tubemapFlyThrough.h"
#include "tubemapWallCoverage.h"

#include "vtkTubeMapDICOMSeriesReader.h"
#include "vtkTubeMapFlyThroughPath.h"
#include "vtkTubeMapMidlineJSONReader.h"
#include "vtkTubeMapReadingBridge.h"
#include "vtkTubeMapVolumeReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkShortArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace tubemap
{
namespace cli
{
namespace
{
namespace fs = std::filesystem;
namespace names = tubemap::ArrayNames;
using Json = nlohmann::ordered_json;

const char* const kFlyThroughHelp = R"(tubemap flythrough --map DIR --out DIR [options]

The endoluminal fly-through of a `tubemap map` output folder's colon: cameras on the centerline
every --step mm, antegrade (in the centerline's point order) and retrograde. Each camera looks at
the centerline --look-ahead mm ahead, turning by at most --max-turn degrees per mm; its up is
carried by parallel transport (no roll); end cameras within 1 mm of the wall are dropped.

The map folder gives the wall (map.vtp's Position3D: the surface that was mapped) and the
centerline: DIR/centerline.vtp when the map was made from a CT, else the file report.json names
(input.centerline; a relative path is tried as given, then relative to DIR). Lengths are in mm
(the input x report.json's unit_scale).

Writes to --out:
  antegrade.vtp    one polyline through the camera positions, point data CameraDirection,
  retrograde.vtp   CameraUp, CameraFieldOfView (degrees), ArcLength (mm from the centerline's
                   first point), CameraClearance (mm to the wall)
  antegrade_NNNN.png, retrograde_NNNN.png
                   with --frames N: N endoluminal views per direction, evenly spaced along the
                   path (NNNN: the camera's index), ray cast through the map's CT (report.json
                   input.ct) to the -500 HU wall, headlight shading, black beyond 150 mm

Options:
  --map DIR            a `tubemap map` output folder (required)
  --out DIR            output folder (created; required)
  --fov DEG            full angle of the view cone, 1 to 179 (default 90)
  --step MM            camera spacing, 0.05 to 50 (default 1)
  --max-turn DEG       largest change of view direction per mm, 0.01 to 90 (default 3)
  --look-ahead MM      0 to 500 (default 15)
  --frames N           endoluminal views per direction, 0 to 1000 (default 0: none)
  --frame-size PX      their width and height, 32 to 2048 (default 256)
  --quiet              no progress output
  --threads N          worker threads
)";

const char* const kCoverageHelp = R"(tubemap coverage --map DIR --out DIR [--fov DEG] [--min-patch MM2] [options]

Which parts of the colon wall the fly-through (as `tubemap flythrough` makes it) shows. A face
is seen from a camera when its centroid is within --view-distance, inside the camera's view cone
(--fov), faces the camera, and no other wall triangle is in between (CPU ray casting against the
wall with a bounding volume hierarchy; the occlusion by folds). Unseen faces that share edges
form the unseen patches (across the map's seam).

Writes to --out:
  coverage.json    coverage_antegrade, coverage_retrograde (fractions of the wall area seen in
                   each direction), coverage_both (seen in at least one: the reading of both
                   directions), seen_in_both_directions, wall_area_mm2, unseen_area_mm2, and
                   unseen_patches (largest first, those of at least --min-patch mm2): area_mm2,
                   map_xy (on the map, map.vtp's coordinates), position_3d (a wall point of the
                   patch), faces, camera (a centerline camera that sees position_3d:
                   position, direction, up, fov_deg, path, index, arc_length_mm,
                   line_of_sight; false when no path position has a line of sight to it)
  coverage.png     the map painted by visibility: grey-green both directions, blue antegrade
                   only, yellow retrograde only, red unseen
  coverage.vtp     the wall in 3D (mm) with cell data Visibility (0 unseen, 1 antegrade,
                   2 retrograde, 3 both) and UnseenPatchId (index in unseen_patches, -1)
  antegrade.vtp, retrograde.vtp   the cameras used (see `tubemap help flythrough`)

Options:
  --map DIR            a `tubemap map` output folder (required)
  --out DIR            output folder (created; required)
  --fov DEG            full angle of the view cone, 1 to 179 (default 90)
  --min-patch MM2      smallest unseen patch listed, 0 to 1e9 (default 10)
  --view-distance MM   farthest wall that counts as seen, 1 to 1000 (default 60)
  --step MM            camera spacing, 0.05 to 50 (default 1)
  --max-turn DEG       largest change of view direction per mm, 0.01 to 90 (default 3)
  --look-ahead MM      0 to 500 (default 15)
  --image-size N       longer side of coverage.png in pixels, 64 to 8192 (default 2048)
  --quiet              no summary line
  --threads N          worker threads (default: all cores)
)";

// What a map folder gives the reading commands, in mm.
struct MapFolder
{
  vtkSmartPointer<vtkPolyData> Map;       // map.vtp as read
  vtkSmartPointer<vtkPolyData> Wall;      // its triangles at Position3D x scale
  vtkSmartPointer<vtkPolyData> Centerline; // x scale
  double UnitScale = 1.0;
};

// The 3-component tuples of `xyz` times scale, as double points.
vtkSmartPointer<vtkPoints> ScaledPoints(vtkDataArray* xyz, double scale)
{
  auto p = vtkSmartPointer<vtkPoints>::New();
  p->SetDataTypeToDouble();
  p->SetNumberOfPoints(xyz->GetNumberOfTuples());
  for (vtkIdType i = 0; i < xyz->GetNumberOfTuples(); ++i)
  {
    double x[3];
    xyz->GetTuple(i, x);
    p->SetPoint(i, scale * x[0], scale * x[1], scale * x[2]);
  }
  return p;
}

vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* in, double scale)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(in);
  if (scale != 1.0 && in->GetPoints())
  {
    out->SetPoints(ScaledPoints(in->GetPoints()->GetData(), scale));
  }
  return out;
}

vtkSmartPointer<vtkPolyData> ReadCenterline(const std::string& path)
{
  vtkSmartPointer<vtkAlgorithm> reader = vtkSmartPointer<vtkPolyDataAlgorithm>::Take(
    vtkTubeMapMidlineJSONReader::NewCenterlineReader(path.c_str()));
  ClearVTKError();
  reader->Update();
  const std::string err = LastVTKError();
  auto* out = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!err.empty() || !out || out->GetNumberOfPoints() == 0)
  {
    throw InputError("cannot read the centerline '" + path + "'" + (err.empty() ? std::string() : ": " + err));
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(out);
  return copy;
}

MapFolder ReadMapFolder(const std::string& dir)
{
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
  {
    throw InputError("--map '" + dir + "' is not a folder");
  }
  const std::string mapPath = (fs::path(dir) / "map.vtp").string();
  if (!fs::is_regular_file(mapPath, ec))
  {
    throw InputError("--map '" + dir + "' is not a tubemap map folder (no map.vtp)");
  }
  MapFolder m;
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(mapPath.c_str());
    ClearVTKError();
    r->Update();
    const std::string err = LastVTKError();
    if (!err.empty() || r->GetErrorCode() != 0 || r->GetOutput()->GetNumberOfPolys() == 0)
    {
      throw InputError("cannot read '" + mapPath + "'" +
        (err.empty() ? std::string(": no triangles") : ": " + err));
    }
    m.Map = vtkSmartPointer<vtkPolyData>::New();
    m.Map->ShallowCopy(r->GetOutput());
  }
  vtkDataArray* p3 = m.Map->GetPointData()->GetArray(names::Position3D);
  if (!p3 || p3->GetNumberOfComponents() != 3)
  {
    throw InputError("'" + mapPath + "' has no 3-component point array " +
      std::string(names::Position3D) + " (not a tubemap map)");
  }
  if (vtkDataArray* s = m.Map->GetFieldData()->GetArray(names::MapUnitScale))
  {
    m.UnitScale = s->GetNumberOfTuples() > 0 ? s->GetComponent(0, 0) : 1.0;
    if (!(m.UnitScale > 0) || !std::isfinite(m.UnitScale))
    {
      throw InputError("'" + mapPath + "' has an invalid " + std::string(names::MapUnitScale));
    }
  }
  {
    auto wall = vtkSmartPointer<vtkPolyData>::New();
    wall->SetPoints(ScaledPoints(p3, m.UnitScale));
    wall->SetPolys(m.Map->GetPolys());
    m.Wall = wall;
  }
  // The centerline: the extracted one (a CT run), else the input report.json names.
  const fs::path own = fs::path(dir) / "centerline.vtp";
  std::string centerline;
  if (fs::is_regular_file(own, ec))
  {
    centerline = own.string();
  }
  else
  {
    const std::string reportPath = (fs::path(dir) / "report.json").string();
    std::ifstream in(reportPath);
    if (!in)
    {
      throw InputError("--map '" + dir + "' has neither centerline.vtp nor report.json (not a tubemap map folder)");
    }
    nlohmann::json report;
    try
    {
      in >> report;
    }
    catch (const std::exception&)
    {
      throw InputError("cannot parse '" + reportPath + "'");
    }
    const auto input = report.find("input");
    if (input == report.end() || !input->is_object() || !input->contains("centerline") ||
      !(*input)["centerline"].is_string())
    {
      throw InputError("'" + reportPath + "' names no input centerline");
    }
    const std::string given = (*input)["centerline"].get<std::string>();
    const fs::path g(given);
    if (fs::is_regular_file(g, ec))
    {
      centerline = given;
    }
    else if (g.is_relative() && fs::is_regular_file(fs::path(dir) / g, ec))
    {
      centerline = (fs::path(dir) / g).string();
    }
    else
    {
      throw InputError("the map's centerline '" + given + "' (" + reportPath + ", input.centerline) is missing");
    }
  }
  m.Centerline = Scaled(ReadCenterline(centerline), m.UnitScale);
  return m;
}

// The map's CT (report.json input.ct: a DICOM folder or a volume file) as the renderer's grid;
// `keep` holds the image the grid points into.
MapVolume ReadMapCT(const std::string& dir, vtkSmartPointer<vtkImageData>& keep, std::vector<float>& converted)
{
  const std::string reportPath = (fs::path(dir) / "report.json").string();
  std::ifstream in(reportPath);
  nlohmann::json report;
  try
  {
    if (!in)
    {
      throw std::runtime_error("missing");
    }
    in >> report;
  }
  catch (const std::exception&)
  {
    throw InputError("--frames needs the map's CT, named in '" + reportPath + "', which cannot be read");
  }
  const auto input = report.find("input");
  if (input == report.end() || !input->is_object() || !input->contains("ct") || !(*input)["ct"].is_string())
  {
    throw InputError("--frames needs the map's CT, but '" + reportPath + "' names none (input.ct)");
  }
  std::string ct = (*input)["ct"].get<std::string>();
  std::error_code ec;
  if (!fs::exists(ct, ec) && fs::path(ct).is_relative() && fs::exists(fs::path(dir) / ct, ec))
  {
    ct = (fs::path(dir) / ct).string();
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (fs::is_directory(ct, ec))
  {
    auto r = vtkSmartPointer<vtkTubeMapDICOMSeriesReader>::New();
    r->SetDirectoryName(ct.c_str());
    reader = r;
  }
  else if (fs::is_regular_file(ct, ec))
  {
    auto r = vtkSmartPointer<vtkTubeMapVolumeReader>::New();
    r->SetFileName(ct.c_str());
    reader = r;
  }
  else
  {
    throw InputError("the map's CT '" + ct + "' (" + reportPath + ", input.ct) is missing");
  }
  ClearVTKError();
  reader->Update();
  const std::string err = LastVTKError();
  auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!err.empty() || !scalars)
  {
    throw InputError("cannot read the map's CT '" + ct + "'" + (err.empty() ? std::string() : ": " + err));
  }
  keep = image;
  int ext[6];
  image->GetExtent(ext);
  const std::array<int, 3> dims = { ext[1] - ext[0] + 1, ext[3] - ext[2] + 1, ext[5] - ext[4] + 1 };
  double origin[3];
  image->TransformIndexToPhysicalPoint(ext[0], ext[2], ext[4], origin);
  Eigen::Matrix3d direction;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction(r, c) = image->GetDirectionMatrix()->GetElement(r, c);
    }
  }
  const double* sp = image->GetSpacing();
  const Vec3 o(origin[0], origin[1], origin[2]), spacing(sp[0], sp[1], sp[2]);
  try
  {
    // DICOM CT is int16 (sampled in place); any other type is converted to float.
    if (auto* s16 = vtkShortArray::FastDownCast(scalars))
    {
      return MapVolume(dims, o, spacing, direction, s16->GetPointer(0), MapVoxelType::Int16);
    }
    converted.resize(static_cast<size_t>(scalars->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      converted[static_cast<size_t>(i)] = static_cast<float>(scalars->GetComponent(i, 0));
    }
    return MapVolume(dims, o, spacing, direction, converted.data(), MapVoxelType::Float32);
  }
  catch (const Error& e)
  {
    throw InputError("the map's CT '" + ct + "': " + e.what());
  }
}

void AddFlyThroughOptions(Arguments& a)
{
  a.AddOptions("map out fov=90 step=1 max-turn=3 look-ahead=15 threads=0");
  a.AddFlags("quiet");
}

// Reads the options and the map folder (no output yet), runs the fly-through filter.
struct FlyThroughRun
{
  MapFolder Folder;
  vtkSmartPointer<vtkTubeMapFlyThroughPath> Filter;
};

FlyThroughRun MakeFlyThrough(const Arguments& args, const char* command)
{
  for (const char* o : { "map", "out" })
  {
    if (!args.Has(o))
    {
      throw UsageError(std::string("tubemap ") + command + " needs --map DIR and --out DIR");
    }
  }
  const double fov = args.Double("fov", 1.0, 179.0);
  const double step = args.Double("step", 0.05, 50.0);
  const double maxTurn = args.Double("max-turn", 0.01, 90.0);
  const double lookAhead = args.Double("look-ahead", 0.0, 500.0);
  FlyThroughRun run;
  run.Folder = ReadMapFolder(args.String("map"));
  run.Filter = vtkSmartPointer<vtkTubeMapFlyThroughPath>::New();
  run.Filter->SetInputData(0, run.Folder.Centerline);
  run.Filter->SetWallData(run.Folder.Wall);
  run.Filter->SetFieldOfView(fov);
  run.Filter->SetStep(step);
  run.Filter->SetMaxTurn(maxTurn);
  run.Filter->SetLookAhead(lookAhead);
  return run;
}

void RunFilter(vtkTubeMapFlyThroughPath* f)
{
  ClearVTKError();
  f->Update();
  const std::string err = LastVTKError();
  if (!err.empty() || f->GetOutput(0)->GetNumberOfPoints() == 0)
  {
    // The centerline and the wall are the map folder's: a failure here is about that input.
    throw InputError("flythrough: " + (err.empty() ? std::string("no cameras") : err));
  }
}

Json Vector(const Vec3& v)
{
  return Json::array({ v.x(), v.y(), v.z() });
}

void Summary(bool quiet, const char* line)
{
  if (!quiet)
  {
    std::fprintf(stderr, "tubemap: %s\n", line);
  }
}
}

std::string FlyThroughCommandHelp()
{
  return kFlyThroughHelp;
}

std::string CoverageCommandHelp()
{
  return kCoverageHelp;
}

Arguments FlyThroughArguments()
{
  Arguments a;
  AddFlyThroughOptions(a);
  a.AddOption("frames", "0");
  a.AddOption("frame-size", "256");
  return a;
}

Arguments CoverageArguments()
{
  Arguments a;
  AddFlyThroughOptions(a);
  a.AddOptions("min-patch=10 view-distance=60 image-size=2048");
  return a;
}

int RunFlyThrough(const Arguments& args)
{
  const long long frames = args.Integer("frames", 0, 1000);
  const long long frameSize = args.Integer("frame-size", 32, 2048);
  FlyThroughRun run = MakeFlyThrough(args, "flythrough");
  CheckOutputFolder(args.String("out")); // before the computation, as every command
  vtkSmartPointer<vtkImageData> ctImage;
  std::vector<float> ctValues;
  MapVolume ct;
  if (frames > 0)
  {
    ct = ReadMapCT(args.String("map"), ctImage, ctValues);
  }
  // The frames' names depend on the camera counts: the paths are computed before the output
  // transaction opens (nothing is written before it either way).
  RunFilter(run.Filter);
  std::vector<std::string> names = { "antegrade.vtp", "retrograde.vtp" };
  std::vector<std::pair<std::string, reading::CameraFrame>> views;
  for (int port = 0; port < 2 && frames > 0; ++port)
  {
    const reading::CameraPath path = vtkbridge::ToCameraPath(run.Filter->GetOutput(port), port == 0);
    const long long n = static_cast<long long>(path.Frames.size());
    const long long count = std::min(frames, n);
    for (long long k = 0; k < count; ++k)
    {
      const long long index = count == 1 ? 0 : (k * (n - 1) + (count - 1) / 2) / (count - 1);
      char name[64];
      std::snprintf(name, sizeof(name), "%s_%04lld.png", port == 0 ? "antegrade" : "retrograde", index);
      if (std::find(names.begin(), names.end(), name) == names.end())
      {
        names.push_back(name);
        views.emplace_back(name, path.Frames[static_cast<size_t>(index)]);
      }
    }
  }
  OutputTransaction output(args.String("out"), names);
  StagePolyData(output, "antegrade.vtp", run.Filter->GetOutput(0));
  StagePolyData(output, "retrograde.vtp", run.Filter->GetOutput(1));
  reading::EndoluminalViewOptions vo;
  vo.Size = static_cast<int>(frameSize);
  vo.Threads = static_cast<int>(args.Integer("threads", 0, 1024));
  for (const auto& [name, camera] : views)
  {
    std::vector<std::uint8_t> rgba;
    try
    {
      rgba = reading::RenderEndoluminalView(ct, camera, vo);
    }
    catch (const Error& e)
    {
      throw std::runtime_error(std::string("endoluminal view: ") + e.what());
    }
    vtkNew<vtkImageData> png;
    png->SetDimensions(vo.Size, vo.Size, 1);
    png->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    // PNG rows go top down from VTK's row 0 = the bottom: flip so the camera's up is up.
    auto* dst = static_cast<std::uint8_t*>(png->GetScalarPointer());
    const size_t rowBytes = static_cast<size_t>(vo.Size) * 4;
    for (int r = 0; r < vo.Size; ++r)
    {
      std::memcpy(dst + static_cast<size_t>(vo.Size - 1 - r) * rowBytes, rgba.data() + static_cast<size_t>(r) * rowBytes, rowBytes);
    }
    StagePNG(output, name, png);
  }
  output.Commit();
  char line[256];
  std::snprintf(line, sizeof(line), "flythrough: %lld + %lld cameras%s written to %s",
    static_cast<long long>(run.Filter->GetOutput(0)->GetNumberOfPoints()),
    static_cast<long long>(run.Filter->GetOutput(1)->GetNumberOfPoints()),
    views.empty() ? "" : (", " + std::to_string(views.size()) + " endoluminal views").c_str(),
    output.Folder().c_str());
  Summary(args.Flag("quiet"), line);
  return ExitOk;
}

int RunCoverage(const Arguments& args)
{
  const double minPatch = args.Double("min-patch", 0.0, 1e9);
  const double viewDistance = args.Double("view-distance", 1.0, 1000.0);
  const long long imageSize = args.Integer("image-size", 64, 8192);
  const long long threads = args.Integer("threads", 0, 1024);
  FlyThroughRun run = MakeFlyThrough(args, "coverage");
  OutputTransaction output(args.String("out"),
    { "coverage.json", "coverage.png", "coverage.vtp", "antegrade.vtp", "retrograde.vtp" });
  RunFilter(run.Filter);
  const reading::CameraPath ante = vtkbridge::ToCameraPath(run.Filter->GetOutput(0), true);
  const reading::CameraPath retro = vtkbridge::ToCameraPath(run.Filter->GetOutput(1), false);

  // The wall as the core sees it: map.vtp's triangles at their 3D positions, the seam's
  // duplicated vertices identified through OriginalVertexId.
  vtkPolyData* map = run.Folder.Map;
  TriMesh wall, flat;
  {
    vtkPoints* p = run.Folder.Wall->GetPoints();
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
    {
      double x[3], u[3];
      p->GetPoint(i, x);
      map->GetPoint(i, u);
      wall.Points.emplace_back(x[0], x[1], x[2]);
      flat.Points.emplace_back(u[0], u[1], 0.0);
    }
    vtkCellArray* polys = map->GetPolys();
    vtkNew<vtkIdList> ids;
    polys->InitTraversal();
    while (polys->GetNextCell(ids))
    {
      if (ids->GetNumberOfIds() != 3)
      {
        throw InputError("map.vtp has a cell of " + std::to_string(ids->GetNumberOfIds()) +
          " points (a map has triangles only)");
      }
      wall.Triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
    }
    flat.Triangles = wall.Triangles;
  }
  std::vector<Index> identity;
  if (vtkDataArray* o = map->GetPointData()->GetArray(names::OriginalVertexId))
  {
    for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
    {
      identity.push_back(static_cast<Index>(o->GetComponent(i, 0)));
    }
  }
  reading::CoverageOptions co;
  co.ViewDistanceMM = viewDistance;
  co.MinPatchAreaMM2 = minPatch;
  co.Threads = static_cast<int>(threads);
  reading::CoverageResult r;
  reading::CoverageImage image;
  try
  {
    r = reading::ComputeWallCoverage(wall, ante, retro, co, identity);
    image = reading::PaintCoverageMap(flat, r.State, static_cast<int>(imageSize));
  }
  catch (const Error& e)
  {
    throw std::runtime_error(std::string("coverage: ") + e.what());
  }

  Json j;
  j["map"] = args.String("map");
  j["fov_deg"] = args.Double("fov", 1.0, 179.0);
  j["view_distance_mm"] = viewDistance;
  j["min_patch_mm2"] = minPatch;
  j["cameras_antegrade"] = ante.Frames.size();
  j["cameras_retrograde"] = retro.Frames.size();
  j["faces"] = wall.Triangles.size();
  j["wall_area_mm2"] = r.TotalArea;
  j["coverage_antegrade"] = r.FractionAntegrade;
  j["coverage_retrograde"] = r.FractionRetrograde;
  j["coverage_both"] = r.FractionEither;
  j["seen_in_both_directions"] = r.FractionBoth;
  j["unseen_area_mm2"] = r.TotalArea - r.AreaEither;
  j["rays"] = r.RaysCast;
  j["seconds"] = r.Seconds;
  Json patches = Json::array();
  for (size_t k = 0; k < r.Patches.size(); ++k)
  {
    const reading::UnseenPatch& p = r.Patches[k];
    const Triangle& t = flat.Triangles[static_cast<size_t>(p.Face)];
    const Vec3 xy = (flat.Points[static_cast<size_t>(t[0])] + flat.Points[static_cast<size_t>(t[1])] +
                      flat.Points[static_cast<size_t>(t[2])]) / 3.0;
    patches.push_back({ { "area_mm2", p.Area }, { "map_xy", Json::array({ xy.x(), xy.y() }) },
      { "position_3d", Vector(p.Position) }, { "faces", p.Faces.size() },
      { "camera",
        { { "position", Vector(p.Camera.Position) }, { "direction", Vector(p.Camera.Direction) },
          { "up", Vector(p.Camera.Up) }, { "fov_deg", p.Camera.FieldOfViewDegrees },
          { "path", p.CameraAntegrade ? "antegrade" : "retrograde" }, { "index", p.CameraIndex },
          { "arc_length_mm", p.Camera.ArcLength }, { "line_of_sight", p.LineOfSight } } } });
  }
  j["unseen_patches"] = std::move(patches);

  auto wallOut = vtkSmartPointer<vtkPolyData>::New();
  wallOut->ShallowCopy(run.Folder.Wall);
  vtkbridge::AddCoverageArrays(wallOut->GetCellData(), r);
  vtkNew<vtkImageData> png;
  png->SetDimensions(image.Geometry.Width, image.Geometry.Height, 1);
  png->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  std::memcpy(png->GetScalarPointer(), image.RGBA.data(), image.RGBA.size());

  output.Stage("coverage.json", j.dump(2) + "\n");
  StagePNG(output, "coverage.png", png);
  StagePolyData(output, "coverage.vtp", wallOut);
  StagePolyData(output, "antegrade.vtp", run.Filter->GetOutput(0));
  StagePolyData(output, "retrograde.vtp", run.Filter->GetOutput(1));
  output.Commit();
  char line[320];
  std::snprintf(line, sizeof(line),
    "coverage: antegrade %.1f %%, retrograde %.1f %%, both directions %.1f %%, %zu unseen patches "
    "of at least %g mm2 (%.2f s) written to %s",
    100 * r.FractionAntegrade, 100 * r.FractionRetrograde, 100 * r.FractionEither,
    r.Patches.size(), minPatch, r.Seconds, output.Folder().c_str());
  Summary(args.Flag("quiet"), line);
  return ExitOk;
}
}
}
