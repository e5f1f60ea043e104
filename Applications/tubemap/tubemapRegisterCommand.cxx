// SPDX-License-Identifier: BSD-3-Clause
// `tubemap register`: supine-prone registration of one colon (issue 22), through the core's
// SupineProneRegistration (Filters/Core/Registration).
#include "tubemapCommands.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapMapCorrespondence.h"
#include "tubemapMapNavigation.h"
#include "tubemapOutputTransaction.h"
#include "tubemapSupineProneRegistration.h"
#include "vtkTubeMapCoreBridge.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace tubemap
{
namespace cli
{
namespace
{
using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

const char* const kRegisterHelp = R"(tubemap register --supine DIR --prone DIR --out DIR [options]

Registers the supine and the prone scan of one colon and predicts, for points of the supine
wall (polyps), where they are in the prone scan. Each DIR is either
  - a phantom-style folder: surface.vtp (the lumen surface) and centerline.vtp (anus -> cecum),
    polyps.csv optional (id,diameter_mm,x,y,z: as `tubemap phantom` writes), or
  - a map folder written by `tubemap map`: the surface and centerline named in its report.json
    when they are .vtp files that still exist, else the wall from map.vtp's Position3D and the
    centerline from its CameraPosition ordered by SkeletonParameter (less accurate: the map's
    skeleton is smoothed at the bends); polyps.csv optional.
  - a folder with only a CT, as `tubemap map` takes it: dicom/ (a DICOM series) or one volume
    file (.nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd); the lumen surface and centerline are
    extracted as `tubemap map --dicom/--volume` does (its default CT options), into a temporary
    folder removed afterwards; polyps.csv optional.

Method (first version): both walls in tube coordinates around their centerlines (arc length,
angle in a rotation-minimizing frame starting anterior at the anus, distance); the arc lengths
matched by dynamic time warping of the fold and radius profiles, the angles by windowed
circular cross-correlation of the walls' angular profiles (harmonics 1 and 2, the centerline's
place in the lumen, left out) along a smooth offset path; a supine point keeps its depth below
the wall. Confidence is low (registration.json "confidence": {"low": true, "reason": ...}, a
warning on stderr, exit 0) when the centerline lengths differ by more than a factor 1.25, when
the mean fold + radius warping cost exceeds 0.2 (z-scored profiles), when the fold profiles
correlate below 0.5 or the angular profiles below 0.5, or when the angle offset travels more
than 200 degrees along the path (measured figures: tubemapSupineProneRegistration.h).

Writes DIR/registration.json and, when both folders hold a map (map.vtp), DIR/side_by_side.png
(the supine map above the prone map, each supine polyp or point linked to its predicted prone
position) and DIR/supine_map.vtp, DIR/prone_map.vtp: copies of the two maps (every array kept;
the folders' map.vtp are not changed) with, for every map vertex, its registered counterpart in
the other scan: point data RegisteredPosition3D (the other wall's point, mm), RegisteredMapPosition
((u, v, 0) in the other map), RegisteredWallDistance (mm from the carried point to the other
wall) and RegistrationValid (1, or 0 with NaN values: carried farther than 5 mm from the other
wall), field data Registration.ValidFraction and the confidence figures. Supine -> prone is the
registration's prediction, prone -> supine its exact inverse (the same match, undone); each
carried point goes to the nearest point of the other map's wall and its (u, v) there. The
navigation filter's MapToMap mode (vtkTubeMapMapNavigation) reads these maps: a point on one
map to the other map and the other wall.

registration.json: "polyps" [{id, supine_lps, prone_predicted_lps, and when the prone
polyps.csv has the id: prone_true_lps, error_mm}], "points" (the same for --points), "residuals"
(warping cost, correlations, length ratio, polyp errors, and the dense wall error when the
supine surface has the ProneCorrespondence array of `tubemap phantom --prone-pair`), "confidence",
"map_correspondence" (with the maps: their files and valid fractions), "timing" (register_s, and
correspondence_s for the maps' arrays).

Options:
  --supine DIR      the supine scan's folder (required)
  --prone DIR       the prone scan's folder (required)
  --out DIR         output folder (created; required)
  --points FILE     more supine points: CSV with a header naming x, y, z (and optionally id)
  --quiet           no progress output
  --threads N       worker threads of the maps' correspondence (the registration is serial)
)";

struct Scan
{
  std::string Folder;
  std::string Kind; // "phantom" or "map"
  Polyline3 Centerline;
  Polyline3 Wall;
  vtkSmartPointer<vtkPolyData> Surface; // phantom-style folders only
  std::map<int, Vec3> Polyps;
};

vtkSmartPointer<vtkPolyData> ReadVTP(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  ClearVTKError();
  r->Update();
  const std::string err = LastVTKError();
  if (r->GetErrorCode() != 0 || !err.empty() || r->GetOutput()->GetNumberOfPoints() == 0)
  {
    throw InputError("cannot read '" + path + "'" + (err.empty() ? std::string(": no points") : ": " + err));
  }
  vtkSmartPointer<vtkPolyData> out = r->GetOutput();
  return out;
}

// The centerline in its first polyline's order (else the points' order).
Polyline3 CenterlinePoints(vtkPolyData* data)
{
  vtkCellArray* lines = data->GetLines();
  if (lines && lines->GetNumberOfCells() > 0)
  {
    vtkNew<vtkIdList> ids;
    lines->GetCellAtId(0, ids);
    if (ids->GetNumberOfIds() >= 2)
    {
      Polyline3 p(static_cast<std::size_t>(ids->GetNumberOfIds()));
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        data->GetPoint(ids->GetId(i), p[static_cast<std::size_t>(i)].data());
      }
      return p;
    }
  }
  return vtkbridge::PointsOf(data);
}

// A CSV with a header: the rows' (id, x, y, z); ids are the row numbers without an id column.
std::vector<std::pair<int, Vec3>> ReadPointsCSV(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw InputError("cannot read '" + path + "'");
  }
  std::string line;
  if (!std::getline(in, line))
  {
    throw InputError("'" + path + "' is empty (a header naming x, y, z is needed)");
  }
  auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::stringstream ss(s);
    std::string x;
    while (std::getline(ss, x, ','))
    {
      x.erase(0, x.find_first_not_of(" \t\r"));
      x.erase(x.find_last_not_of(" \t\r") + 1);
      f.push_back(x);
    }
    return f;
  };
  const std::vector<std::string> header = split(line);
  int cx = -1, cy = -1, cz = -1, cid = -1;
  for (std::size_t k = 0; k < header.size(); ++k)
  {
    const std::string& h = header[k];
    const int column = static_cast<int>(k);
    if (h == "x")
    {
      cx = column;
    }
    else if (h == "y")
    {
      cy = column;
    }
    else if (h == "z")
    {
      cz = column;
    }
    else if (h == "id")
    {
      cid = column;
    }
  }
  if (cx < 0 || cy < 0 || cz < 0)
  {
    throw InputError("'" + path + "': the header must name the columns x, y and z");
  }
  std::vector<std::pair<int, Vec3>> out;
  int row = 0;
  while (std::getline(in, line))
  {
    if (line.find_first_not_of(" \t\r") == std::string::npos)
    {
      continue;
    }
    ++row;
    const std::vector<std::string> f = split(line);
    auto number = [&](int c) {
      if (c >= static_cast<int>(f.size()))
      {
        throw InputError("'" + path + "' row " + std::to_string(row) + ": missing column");
      }
      char* end = nullptr;
      const double v = std::strtod(f[static_cast<std::size_t>(c)].c_str(), &end);
      if (end == f[static_cast<std::size_t>(c)].c_str() || *end != '\0' || !std::isfinite(v))
      {
        throw InputError("'" + path + "' row " + std::to_string(row) + ": '" +
          f[static_cast<std::size_t>(c)] + "' is not a finite number");
      }
      return v;
    };
    const Vec3 p(number(cx), number(cy), number(cz));
    const int id = cid >= 0 ? static_cast<int>(std::lround(number(cid))) : row - 1;
    out.emplace_back(id, p);
  }
  return out;
}

// Map folder: the wall from Position3D, the centerline from the skeleton points of the
// vertices (CameraPosition) averaged per 1 mm of SkeletonParameter.
void ReadMapFolder(Scan& scan, const std::string& file)
{
  vtkSmartPointer<vtkPolyData> map = ReadVTP(file);
  vtkDataArray* pos = map->GetPointData()->GetArray(ArrayNames::Position3D);
  vtkDataArray* cam = map->GetPointData()->GetArray(ArrayNames::CameraPosition);
  vtkDataArray* par = map->GetPointData()->GetArray(ArrayNames::SkeletonParameter);
  if (!pos || !cam || !par || pos->GetNumberOfComponents() != 3 || cam->GetNumberOfComponents() != 3)
  {
    throw InputError("'" + file + "' has no Position3D, CameraPosition and SkeletonParameter "
                     "point arrays (not a map of `tubemap map`)");
  }
  const vtkIdType n = map->GetNumberOfPoints();
  double lo = par->GetRange()[0], hi = par->GetRange()[1];
  if (!(hi - lo > 3.0))
  {
    throw InputError("'" + file + "': its skeleton is shorter than 3 mm");
  }
  const std::size_t bins = static_cast<std::size_t>(std::ceil(hi - lo)) + 1;
  std::vector<Vec3> sum(bins, Vec3::Zero());
  std::vector<double> count(bins, 0.0);
  scan.Wall.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    pos->GetTuple(i, scan.Wall[static_cast<std::size_t>(i)].data());
    Vec3 c;
    cam->GetTuple(i, c.data());
    const std::size_t b = std::min(bins - 1,
      static_cast<std::size_t>(std::lround(par->GetComponent(i, 0) - lo)));
    sum[b] += c;
    count[b] += 1.0;
  }
  Polyline3 raw;
  for (std::size_t b = 0; b < bins; ++b)
  {
    if (count[b] > 0.0)
    {
      raw.push_back(sum[b] / count[b]);
    }
  }
  // The bins see the skeleton at the rings' spacing, so the averaged points zigzag by a
  // fraction of a mm; a Gaussian of 3 points keeps that out of the curvature profile.
  constexpr int kReach = 9;
  constexpr double kSigma = 3.0;
  const int m = static_cast<int>(raw.size());
  for (int i = 0; i < m; ++i)
  {
    Vec3 acc = Vec3::Zero();
    double w = 0.0;
    for (int k = std::max(0, i - kReach); k <= std::min(m - 1, i + kReach); ++k)
    {
      const double g = std::exp(-0.5 * (k - i) * (k - i) / (kSigma * kSigma));
      acc += g * raw[static_cast<std::size_t>(k)];
      w += g;
    }
    scan.Centerline.push_back(acc / w);
  }
}

// A folder's CT when it holds only one: dicom/, or the one volume file; "" when none. Two
// volume files are refused (which one is meant is not known).
std::string CTOfFolder(const std::string& folder, const std::string& role)
{
  if (fs::is_directory(folder + "/dicom"))
  {
    return folder + "/dicom";
  }
  std::vector<std::string> volumes;
  for (const auto& e : fs::directory_iterator(folder))
  {
    const std::string name = e.path().filename().string();
    for (const char* ext : { ".nii", ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd" })
    {
      const std::string x = ext;
      if (e.is_regular_file() && name.size() > x.size() &&
        name.compare(name.size() - x.size(), x.size(), x) == 0)
      {
        volumes.push_back(e.path().string());
      }
    }
  }
  if (volumes.size() > 1)
  {
    throw InputError("the " + role + " folder '" + folder + "' holds " +
      std::to_string(volumes.size()) + " volume files: keep the CT only");
  }
  return volumes.empty() ? std::string() : volumes[0];
}

// A fresh folder under the system's temporary folder, removed with everything in it.
struct TemporaryFolder
{
  std::string Path;
  TemporaryFolder()
  {
    for (int attempt = 0; attempt < 100 && this->Path.empty(); ++attempt)
    {
      const fs::path p = fs::temp_directory_path() /
        ("tubemap-register-" + std::to_string(::getpid()) + "-" + std::to_string(attempt));
      if (fs::create_directory(p))
      {
        this->Path = p.string();
      }
    }
    if (this->Path.empty())
    {
      throw std::runtime_error("cannot create a temporary folder for the CT extraction");
    }
  }
  ~TemporaryFolder()
  {
    std::error_code ec;
    fs::remove_all(this->Path, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

Scan ReadScan(const std::string& folder, const std::string& role)
{
  Scan scan;
  scan.Folder = folder;
  if (!fs::is_directory(folder))
  {
    throw InputError("the " + role + " folder '" + folder + "' does not exist");
  }
  const std::string map = folder + "/map.vtp";
  const std::string surface = folder + "/surface.vtp";
  const std::string centerline = folder + "/centerline.vtp";
  if (fs::exists(surface) && fs::exists(centerline))
  {
    scan.Kind = "phantom";
    scan.Surface = ReadVTP(surface);
    scan.Wall = vtkbridge::PointsOf(scan.Surface);
    scan.Centerline = CenterlinePoints(ReadVTP(centerline));
  }
  else if (fs::exists(map))
  {
    // The surface and centerline the map was made from, when report.json names them and they
    // are still there: the map's own skeleton is smoothed at the bends, which blurs the wall's
    // profiles (measured on phantom pairs: fold + radius cost 0.15-0.38 and one polyp 22 mm off,
    // against 0.04-0.16 and <= 4 mm from the inputs).
    std::string mesh, line;
    try
    {
      std::ifstream in(folder + "/report.json");
      const Json report = Json::parse(in);
      mesh = report.at("input").at("mesh").get<std::string>();
      line = report.at("input").at("centerline").get<std::string>();
    }
    catch (const std::exception&)
    {
      mesh.clear();
    }
    auto isVTP = [](const std::string& f) {
      return f.size() > 4 && f.compare(f.size() - 4, 4, ".vtp") == 0 && fs::exists(f);
    };
    if (isVTP(mesh) && isVTP(line))
    {
      scan.Kind = "map (its input surface and centerline)";
      scan.Surface = ReadVTP(mesh);
      scan.Wall = vtkbridge::PointsOf(scan.Surface);
      scan.Centerline = CenterlinePoints(ReadVTP(line));
    }
    else
    {
      scan.Kind = "map";
      ReadMapFolder(scan, map);
    }
  }
  else if (const std::string ct = CTOfFolder(folder, role); !ct.empty())
  {
    // Only a CT: the surface and centerline of `tubemap map` from it (the same extraction,
    // run in-process into a temporary folder; the map itself is not needed).
    TemporaryFolder work;
    Arguments map = MapArguments();
    map.Parse({ fs::is_directory(ct) ? "--dicom" : "--volume", ct, "--out", work.Path + "/map",
      "--no-render", "--quiet" });
    const int rc = RunMap(map);
    if (rc != 0 && rc != 4) // 4: the map has defects; its surface and centerline are sound
    {
      throw std::runtime_error("the " + role + " CT: the surface and centerline extraction "
        "failed (tubemap map exit " + std::to_string(rc) + ")");
    }
    scan.Kind = "CT (surface and centerline extracted)";
    scan.Surface = ReadVTP(work.Path + "/map/surface.vtp");
    scan.Wall = vtkbridge::PointsOf(scan.Surface);
    scan.Centerline = CenterlinePoints(ReadVTP(work.Path + "/map/centerline.vtp"));
  }
  else
  {
    throw InputError("the " + role + " folder '" + folder + "' has neither surface.vtp and "
                     "centerline.vtp, nor map.vtp, nor a CT (dicom/ or a volume file)");
  }
  if (fs::exists(folder + "/polyps.csv"))
  {
    for (const auto& p : ReadPointsCSV(folder + "/polyps.csv"))
    {
      scan.Polyps[p.first] = p.second;
    }
  }
  return scan;
}

// The map of a map folder, for side_by_side.png: the 2D triangles, their 3D positions (for the
// shading and the navigation) and the navigation 3D -> map.
struct MapView
{
  Polyline2 UV;
  Polyline3 Position;
  Polyline3 Camera;
  std::vector<double> Arc; // SkeletonParameter
  double ArcMin = 0.0, ArcMax = 0.0;
  std::vector<Triangle> Triangles;
  std::unique_ptr<MapNavigation> Navigation;
  vtkSmartPointer<vtkPolyData> Data; // as read: the correspondence goes on a shallow copy
};

std::unique_ptr<MapView> ReadMapView(const std::string& folder)
{
  const std::string file = folder + "/map.vtp";
  if (!fs::exists(file))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> map = ReadVTP(file);
  vtkDataArray* pos = map->GetPointData()->GetArray(ArrayNames::Position3D);
  vtkDataArray* cam = map->GetPointData()->GetArray(ArrayNames::CameraPosition);
  vtkDataArray* par = map->GetPointData()->GetArray(ArrayNames::SkeletonParameter);
  if (!pos || !cam || !par || pos->GetNumberOfComponents() != 3 || cam->GetNumberOfComponents() != 3)
  {
    return nullptr;
  }
  auto view = std::make_unique<MapView>();
  view->ArcMin = par->GetRange()[0];
  view->ArcMax = par->GetRange()[1];
  if (!(view->ArcMax - view->ArcMin < 1e5))
  {
    return nullptr;
  }
  for (vtkIdType i = 0; i < map->GetNumberOfPoints(); ++i)
  {
    view->Arc.push_back(par->GetComponent(i, 0));
  }
  Polyline3 camera(static_cast<std::size_t>(map->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < map->GetNumberOfPoints(); ++i)
  {
    double p[3];
    map->GetPoint(i, p);
    view->UV.emplace_back(p[0], p[1]);
    Vec3 q;
    pos->GetTuple(i, q.data());
    view->Position.push_back(q);
    cam->GetTuple(i, camera[static_cast<std::size_t>(i)].data());
  }
  vtkCellArray* polys = map->GetPolys();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; polys && c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() == 3)
    {
      view->Triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
    }
  }
  if (view->Triangles.empty())
  {
    return nullptr;
  }
  view->Navigation = std::make_unique<MapNavigation>(view->UV, view->Position, camera, view->Triangles);
  view->Camera = camera;
  view->Data = map;
  return view;
}

// side_by_side.png: the supine map above the prone map at 1 pixel per mm, shaded by the wall's
// distance from its camera point high-passed over 20 mm along the skeleton (folds show as darker
// bands), each supine point (polyp)
// a red mark on the supine map linked by a yellow line to its predicted prone position on the
// prone map. Returns the image (null when the maps are too large to be a colon's) and the
// number of linked points.
vtkSmartPointer<vtkImageData> RenderSideBySide(const MapView& a, const MapView& b,
  const Polyline3& supinePoints, const Polyline3& pronePoints, int& linked)
{
  linked = 0;
  constexpr double kPixel = 1.0; // mm
  constexpr int kGap = 20;       // pixels between the maps
  auto box = [](const MapView& m, Vec2& lo, Vec2& hi) {
    lo = hi = m.UV[0];
    for (const Vec2& p : m.UV)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  };
  Vec2 loA, hiA, loB, hiB;
  box(a, loA, hiA);
  box(b, loB, hiB);
  const int width = static_cast<int>(std::ceil(std::max(hiA.x() - loA.x(), hiB.x() - loB.x()) / kPixel)) + 2;
  const int hA = static_cast<int>(std::ceil((hiA.y() - loA.y()) / kPixel)) + 2;
  const int hB = static_cast<int>(std::ceil((hiB.y() - loB.y()) / kPixel)) + 2;
  const int height = hA + kGap + hB;
  if (width > 20000 || height > 20000)
  {
    return nullptr; // not a colon's map (a caller's bug would otherwise allocate gigabytes)
  }
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3, 255);
  auto put = [&](int x, int y, unsigned char r, unsigned char g, unsigned char bl) {
    if (x >= 0 && y >= 0 && x < width && y < height)
    {
      // VTK images start at the bottom row: flip so the supine map is on top.
      const std::size_t k = (static_cast<std::size_t>(height - 1 - y) * width + x) * 3;
      rgb[k] = r;
      rgb[k + 1] = g;
      rgb[k + 2] = bl;
    }
  };
  auto toPixel = [&](const Vec2& uv, const Vec2& lo, int top) {
    return Vec2((uv.x() - lo.x()) / kPixel + 1.0, top + (uv.y() - lo.y()) / kPixel + 1.0);
  };
  auto paint = [&](const MapView& m, const Vec2& lo, int top) {
    // Shade: the wall's distance from its camera (skeleton) point, the local radius, which the
    // folds reduce.
    std::vector<double> shade(m.UV.size(), 0.0);
    double mn = 1e300, mx = -1e300;
    for (std::size_t i = 0; i < m.UV.size(); ++i)
    {
      shade[i] = (m.Position[i] - m.Camera[i]).norm();
    }
    // High-pass along the skeleton (SkeletonParameter, 1 mm bins, +-10 mm) so the gross
    // anatomy (a wide cecum) does not swamp the folds.
    const int bins = static_cast<int>(std::ceil(m.ArcMax - m.ArcMin)) + 1;
    std::vector<double> binSum(static_cast<std::size_t>(bins), 0.0), binCount(static_cast<std::size_t>(bins), 0.0);
    auto binOf = [&](std::size_t i) {
      return std::min(bins - 1, std::max(0, static_cast<int>(std::lround(m.Arc[i] - m.ArcMin))));
    };
    for (std::size_t i = 0; i < m.UV.size(); ++i)
    {
      binSum[static_cast<std::size_t>(binOf(i))] += shade[i];
      binCount[static_cast<std::size_t>(binOf(i))] += 1.0;
    }
    std::vector<double> trend(static_cast<std::size_t>(bins), 0.0);
    for (int k = 0; k < bins; ++k)
    {
      double su = 0.0, co = 0.0;
      for (int q = std::max(0, k - 10); q <= std::min(bins - 1, k + 10); ++q)
      {
        su += binSum[static_cast<std::size_t>(q)];
        co += binCount[static_cast<std::size_t>(q)];
      }
      trend[static_cast<std::size_t>(k)] = co > 0.0 ? su / co : 0.0;
    }
    std::vector<double> local(m.UV.size(), 0.0);
    for (std::size_t i = 0; i < m.UV.size(); ++i)
    {
      local[i] = shade[i] - trend[static_cast<std::size_t>(binOf(i))];
    }
    for (double v : local)
    {
      mn = std::min(mn, v);
      mx = std::max(mx, v);
    }
    const double span = std::max(1e-9, std::min(mx, 3.0) - std::max(mn, -3.0));
    for (const Triangle& t : m.Triangles)
    {
      const Vec2 p0 = toPixel(m.UV[t[0]], lo, top), p1 = toPixel(m.UV[t[1]], lo, top),
                 p2 = toPixel(m.UV[t[2]], lo, top);
      const double det = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
      if (std::abs(det) < 1e-12)
      {
        continue;
      }
      const int x0 = static_cast<int>(std::floor(std::min({ p0.x(), p1.x(), p2.x() })));
      const int x1 = static_cast<int>(std::ceil(std::max({ p0.x(), p1.x(), p2.x() })));
      const int y0 = static_cast<int>(std::floor(std::min({ p0.y(), p1.y(), p2.y() })));
      const int y1 = static_cast<int>(std::ceil(std::max({ p0.y(), p1.y(), p2.y() })));
      for (int y = y0; y <= y1; ++y)
      {
        for (int x = x0; x <= x1; ++x)
        {
          const Vec2 q(x + 0.5, y + 0.5);
          const double l1 = ((q - p0).x() * (p2 - p0).y() - (q - p0).y() * (p2 - p0).x()) / det;
          const double l2 = ((p1 - p0).x() * (q - p0).y() - (p1 - p0).y() * (q - p0).x()) / det;
          if (l1 < 0.0 || l2 < 0.0 || l1 + l2 > 1.0)
          {
            continue;
          }
          const double v = (1.0 - l1 - l2) * local[t[0]] + l1 * local[t[1]] + l2 * local[t[2]];
          const double g = std::min(1.0, std::max(0.0, (v - std::max(mn, -3.0)) / span));
          const auto c = static_cast<unsigned char>(60 + 170 * g);
          put(x, y, c, c, c);
        }
      }
    }
  };
  paint(a, loA, 0);
  paint(b, loB, hA + kGap);
  auto line = [&](Vec2 p, Vec2 q) {
    const int n = static_cast<int>(std::ceil((q - p).norm())) + 1;
    for (int k = 0; k <= n; ++k)
    {
      const Vec2 r = p + (q - p) * (static_cast<double>(k) / n);
      put(static_cast<int>(r.x()), static_cast<int>(r.y()), 255, 210, 0);
    }
  };
  auto mark = [&](const Vec2& p) {
    for (int d = -4; d <= 4; ++d)
    {
      put(static_cast<int>(p.x()) + d, static_cast<int>(p.y()), 230, 20, 20);
      put(static_cast<int>(p.x()), static_cast<int>(p.y()) + d, 230, 20, 20);
    }
  };
  for (std::size_t i = 0; i < supinePoints.size(); ++i)
  {
    const MapNavigationHit ha = a.Navigation->SurfaceToMap(supinePoints[i]);
    const MapNavigationHit hb = b.Navigation->SurfaceToMap(pronePoints[i]);
    if (!ha.Valid || !hb.Valid)
    {
      continue;
    }
    const Vec2 pa = toPixel(ha.Map, loA, 0), pb = toPixel(hb.Map, loB, hA + kGap);
    line(pa, pb);
    mark(pa);
    mark(pb);
    ++linked;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(rgb.begin(), rgb.end(), static_cast<unsigned char*>(image->GetScalarPointer()));
  return image;
}

// A copy of a map (every array kept) with its vertices' correspondence to the other scan.
vtkSmartPointer<vtkPolyData> WithCorrespondence(
  const MapView& view, const MapCorrespondence& c, const RegistrationQuality& q)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(view.Data); // new point and field data objects: the map read stays as it was
  const vtkIdType n = static_cast<vtkIdType>(c.Valid.size());
  auto vectors = [n](const char* name) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetNumberOfTuples(n);
    return a;
  };
  auto position = vectors(ArrayNames::RegisteredPosition3D);
  auto uv = vectors(ArrayNames::RegisteredMapPosition);
  vtkNew<vtkDoubleArray> distance;
  distance->SetName(ArrayNames::RegisteredWallDistance);
  distance->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(ArrayNames::RegistrationValid);
  valid->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const std::size_t k = static_cast<std::size_t>(i);
    position->SetTuple(i, c.Position3D[k].data());
    const Vec2& m = c.MapPosition[k];
    uv->SetTuple3(i, m.x(), m.y(), c.Valid[k] ? 0.0 : m.x()); // NaN throughout when invalid
    distance->SetValue(i, c.WallDistance[k]);
    valid->SetValue(i, c.Valid[k]);
  }
  vtkPointData* pd = copy->GetPointData();
  pd->AddArray(position);
  pd->AddArray(uv);
  pd->AddArray(distance);
  pd->AddArray(valid);
  vtkFieldData* fd = copy->GetFieldData();
  vtkbridge::AddFigure(fd, ArrayNames::RegistrationValidFraction, c.ValidFraction());
  vtkbridge::AddFigure(fd, ArrayNames::RegistrationFoldRadiusCost, q.FoldCost + q.RadiusCost);
  vtkbridge::AddFigure(fd, ArrayNames::RegistrationLowConfidence, q.LowConfidence ? 1.0 : 0.0);
  return copy;
}

Json Lps(const Vec3& p)
{
  return Json::array({ p.x(), p.y(), p.z() });
}

double Quantile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(x);
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
}
}

std::string RegisterCommandHelp()
{
  return kRegisterHelp;
}

Arguments RegisterArguments()
{
  Arguments a;
  a.AddOptions("supine prone out points threads=0");
  a.AddFlags("quiet");
  return a;
}

int RunRegister(const Arguments& args)
{
  for (const char* required : { "supine", "prone", "out" })
  {
    if (!args.Has(required))
    {
      throw UsageError(std::string("tubemap register needs --") + required + " DIR");
    }
  }
  const std::string out = args.String("out");
  const bool quiet = args.Flag("quiet");
  CheckOutputFolder(out);
  const auto t0 = std::chrono::steady_clock::now();
  const Scan supine = ReadScan(args.String("supine"), "supine");
  const Scan prone = ReadScan(args.String("prone"), "prone");
  std::vector<std::pair<int, Vec3>> extra;
  if (args.Has("points"))
  {
    extra = ReadPointsCSV(args.String("points"));
  }
  const auto t1 = std::chrono::steady_clock::now();
  std::unique_ptr<SupineProneRegistration> reg;
  try
  {
    reg = std::make_unique<SupineProneRegistration>(
      supine.Centerline, supine.Wall, prone.Centerline, prone.Wall);
  }
  catch (const Error& e)
  {
    throw InputError(e.what());
  }
  const RegistrationQuality& q = reg->Quality();

  Json doc;
  doc["supine"] = { { "folder", supine.Folder }, { "kind", supine.Kind },
    { "centerline_length_mm", reg->SupineTube().Length() },
    { "wall_points", supine.Wall.size() } };
  doc["prone"] = { { "folder", prone.Folder }, { "kind", prone.Kind },
    { "centerline_length_mm", reg->ProneTube().Length() }, { "wall_points", prone.Wall.size() } };
  doc["method"] = "tube coordinates; arc by dynamic time warping of fold and radius profiles; "
                  "angle by windowed circular cross-correlation (angular harmonics 1-2 left out) "
                  "on a Viterbi path";
  std::vector<double> polypErrors;
  Json polyps = Json::array();
  for (const auto& p : supine.Polyps)
  {
    Json e = { { "id", p.first }, { "supine_lps", Lps(p.second) },
      { "prone_predicted_lps", Lps(reg->Predict(p.second)) } };
    auto truth = prone.Polyps.find(p.first);
    if (truth != prone.Polyps.end())
    {
      const double err = (reg->Predict(p.second) - truth->second).norm();
      e["prone_true_lps"] = Lps(truth->second);
      e["error_mm"] = err;
      polypErrors.push_back(err);
    }
    polyps.push_back(e);
  }
  doc["polyps"] = polyps;
  Json points = Json::array();
  for (const auto& p : extra)
  {
    points.push_back({ { "id", p.first }, { "supine_lps", Lps(p.second) },
      { "prone_predicted_lps", Lps(reg->Predict(p.second)) } });
  }
  doc["points"] = points;

  Json residuals = { { "warping_cost", q.PathCost },
    { "warping_cost_terms", { { "fold", q.FoldCost }, { "radius", q.RadiusCost },
                              { "curvature", q.CurvatureCost } } },
    { "fold_profile_correlation", q.ProfileCorrelation },
    { "angular_correlation", q.AngularCorrelation }, { "length_ratio", q.LengthRatio },
    { "offset_travel_deg", q.OffsetTravel },
    { "prone_centerline_reversed", q.ProneReversed } };
  if (!polypErrors.empty())
  {
    residuals["polyp_error_median_mm"] = Quantile(polypErrors, 0.5);
    residuals["polyp_error_p95_mm"] = Quantile(polypErrors, 0.95);
    residuals["polyp_error_max_mm"] = *std::max_element(polypErrors.begin(), polypErrors.end());
  }
  // The dense wall error against the phantom's ground truth (every 7th vertex: the mean is
  // stable to 0.01 mm and it keeps the run short).
  vtkDataArray* truth = supine.Surface
    ? supine.Surface->GetPointData()->GetArray(ArrayNames::ProneCorrespondence)
    : nullptr;
  if (truth && truth->GetNumberOfComponents() == 3)
  {
    std::vector<double> e;
    for (std::size_t i = 0; i < supine.Wall.size(); i += 7)
    {
      Vec3 t;
      truth->GetTuple(static_cast<vtkIdType>(i), t.data());
      e.push_back((reg->Predict(supine.Wall[i]) - t).norm());
    }
    double m = 0.0;
    for (double x : e)
    {
      m += x;
    }
    residuals["dense_error_mean_mm"] = m / static_cast<double>(e.size());
    residuals["dense_error_p95_mm"] = Quantile(e, 0.95);
    residuals["dense_points"] = e.size();
  }
  doc["residuals"] = residuals;
  doc["confidence"] = { { "low", q.LowConfidence }, { "reason", q.Reason },
    { "rule", RegistrationQuality::Rule() } };
  const auto t2 = std::chrono::steady_clock::now();
  doc["timing"] = { { "read_s", std::chrono::duration<double>(t1 - t0).count() },
    { "register_s", reg->Seconds() },
    { "total_s", std::chrono::duration<double>(t2 - t0).count() } };

  // side_by_side.png and the maps' correspondence when both folders hold a map.
  std::unique_ptr<MapView> supineMap = ReadMapView(supine.Folder);
  std::unique_ptr<MapView> proneMap = supineMap ? ReadMapView(prone.Folder) : nullptr;
  std::vector<std::string> names = { "registration.json" };
  if (supineMap && proneMap)
  {
    names.insert(names.end(), { "side_by_side.png", "supine_map.vtp", "prone_map.vtp" });
  }
  OutputTransaction output(out, names);
  if (supineMap && proneMap)
  {
    Polyline3 from, to;
    for (const auto& p : supine.Polyps)
    {
      from.push_back(p.second);
      to.push_back(reg->Predict(p.second));
    }
    for (const auto& p : extra)
    {
      from.push_back(p.second);
      to.push_back(reg->Predict(p.second));
    }
    int linked = 0;
    const vtkSmartPointer<vtkImageData> image = RenderSideBySide(*supineMap, *proneMap, from, to, linked);
    if (!image)
    {
      throw InputError("the maps are too large for side_by_side.png (more than 20000 mm across): "
                       "not maps of a colon");
    }
    StagePNG(output, "side_by_side.png", image);
    doc["side_by_side"] = { { "file", "side_by_side.png" }, { "linked_points", linked } };

    const auto c0 = std::chrono::steady_clock::now();
    MapCorrespondenceOptions options;
    options.Threads = static_cast<int>(args.Integer("threads", 0, 1024));
    const MapCorrespondence toProne = CorrespondMapVertices(*reg,
      RegistrationDirection::SupineToProne, supineMap->Position, *proneMap->Navigation, options);
    const MapCorrespondence toSupine = CorrespondMapVertices(*reg,
      RegistrationDirection::ProneToSupine, proneMap->Position, *supineMap->Navigation, options);
    const double correspondenceSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    StagePolyData(output, "supine_map.vtp", WithCorrespondence(*supineMap, toProne, q));
    StagePolyData(output, "prone_map.vtp", WithCorrespondence(*proneMap, toSupine, q));
    doc["map_correspondence"] = { { "files", { "supine_map.vtp", "prone_map.vtp" } },
      { "supine_valid_fraction", toProne.ValidFraction() },
      { "prone_valid_fraction", toSupine.ValidFraction() },
      { "max_wall_distance_mm", options.MaxWallDistance },
      { "method", "supine -> prone: the prediction; prone -> supine: its exact inverse; each "
                  "carried vertex to the nearest point of the other map's wall" } };
    doc["timing"]["correspondence_s"] = correspondenceSeconds;
  }
  else
  {
    doc["side_by_side"] = { { "file", "" },
      { "note", "side_by_side.png needs a map folder (map.vtp) for both scans" } };
  }
  output.Stage("registration.json", doc.dump(2) + "\n");
  output.Commit();
  if (q.LowConfidence)
  {
    PrintWarning("low-confidence registration: " + q.Reason);
  }
  if (!quiet)
  {
    std::fprintf(stderr, "tubemap: registration written to %s/registration.json (%.2f s)\n",
      out.c_str(), std::chrono::duration<double>(t2 - t0).count());
  }
  return ExitOk;
}
}
}
