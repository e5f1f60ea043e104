// SPDX-License-Identifier: BSD-3-Clause
// `tubemap flythrough` (issue 23): the endoluminal fly-through of a map folder's colon in both
// directions.
#include "tubemapCommands.h"
#include "tubemapOutputTransaction.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapFlyThrough.h"

#include "vtkTubeMapFlyThroughPath.h"
#include "vtkTubeMapMidlineJSONReader.h"
#include "vtkTubeMapSurfaceReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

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

Options:
  --map DIR            a `tubemap map` output folder (required)
  --out DIR            output folder (created; required)
  --fov DEG            full angle of the view cone, 1 to 179 (default 90)
  --step MM            camera spacing, 0.05 to 50 (default 1)
  --max-turn DEG       largest change of view direction per mm, 0.01 to 90 (default 3)
  --look-ahead MM      0 to 500 (default 15)
  --quiet              no progress output
  --threads N          worker threads
)";

// What a map folder gives the reading commands, in mm.
struct MapFolder
{
  vtkSmartPointer<vtkPolyData> Map;       // map.vtp as read
  vtkSmartPointer<vtkPolyData> Wall;      // its triangles at Position3D x scale
  vtkSmartPointer<vtkPolyData> Centerline; // x scale
  double UnitScale = 1.0;
};

vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* in, double scale)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(in);
  if (scale != 1.0)
  {
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    p->SetNumberOfPoints(in->GetNumberOfPoints());
    for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
    {
      double x[3];
      in->GetPoint(i, x);
      p->SetPoint(i, scale * x[0], scale * x[1], scale * x[2]);
    }
    out->SetPoints(p);
  }
  return out;
}

vtkSmartPointer<vtkPolyData> ReadCenterline(const std::string& path)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0)
  {
    auto r = vtkSmartPointer<vtkTubeMapMidlineJSONReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkTubeMapSurfaceReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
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
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(p3->GetNumberOfTuples());
    for (vtkIdType i = 0; i < p3->GetNumberOfTuples(); ++i)
    {
      double x[3];
      p3->GetTuple(i, x);
      pts->SetPoint(i, m.UnitScale * x[0], m.UnitScale * x[1], m.UnitScale * x[2]);
    }
    wall->SetPoints(pts);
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

void AddFlyThroughOptions(Arguments& a)
{
  a.AddOption("map");
  a.AddOption("out");
  a.AddOption("fov", "90");
  a.AddOption("step", "1");
  a.AddOption("max-turn", "3");
  a.AddOption("look-ahead", "15");
  a.AddOption("threads", "0");
  a.AddFlag("quiet");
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

Arguments FlyThroughArguments()
{
  Arguments a;
  AddFlyThroughOptions(a);
  return a;
}

int RunFlyThrough(const Arguments& args)
{
  FlyThroughRun run = MakeFlyThrough(args, "flythrough");
  OutputTransaction output(args.String("out"), { "antegrade.vtp", "retrograde.vtp" });
  RunFilter(run.Filter);
  StagePolyData(output, "antegrade.vtp", run.Filter->GetOutput(0));
  StagePolyData(output, "retrograde.vtp", run.Filter->GetOutput(1));
  output.Commit();
  char line[256];
  std::snprintf(line, sizeof(line), "flythrough: %lld + %lld cameras written to %s",
    static_cast<long long>(run.Filter->GetOutput(0)->GetNumberOfPoints()),
    static_cast<long long>(run.Filter->GetOutput(1)->GetNumberOfPoints()), output.Folder().c_str());
  Summary(args.Flag("quiet"), line);
  return ExitOk;
}

}
}
