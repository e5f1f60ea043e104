// SPDX-License-Identifier: BSD-3-Clause
// TubeMapViewer: builds the whole pipeline and shows the context preserving map beside the 3D
// surface, linked by the navigation filter ("you are here"):
//   - left: the 3D surface (the polyps as red markers when the input is the phantom);
//   - right: the rendered map (ray cast through the CT when there is one, else the shaded mesh)
//     with the same markers placed on it by vtkTubeMapMapNavigation.
// Interaction (right mouse button; the left one rotates): click the map to jump there in 3D (the 3D camera moves to the map point's camera,
// the skeleton point of section 5.3, and looks at the surface point); click the surface to see
// where that point is on the map. Both show a yellow marker.
//
// --reading: the reading layout (issue 23; vtkTubeMapReadingViews.h): the map, the endoluminal
// view at the current point's camera and the axial, coronal and sagittal CT planes through it,
// linked (right click in any of them moves all); the fly-through's unseen patches
// (vtkTubeMapWallCoverage, largest first) listed on the map, keys n / p jump to the next /
// previous one. Scripted (for the test, with --offscreen), in this order: --pick-map U,V,
// --pick-surface X,Y,Z, --next-patch K (K times NextPatch), --keys STR (key presses through the
// interactor, e.g. nnp), --click X,Y (a right click at that window pixel, origin bottom left,
// through the interactor), --state OUT.json (the views as rendered).
//
//   TubeMapViewer                                   the phantom (seed 1) with its CT
//   TubeMapViewer --mesh S.vtk --centerline C.json [--volume CT.nii.gz | --dicom DIR]
//   options: --seed N --rings MM --ring-vertices N --volume-spacing MM --no-volume (phantom)
//            --resolution PX (map image, default 1024) --size WxH (window, default 1400x700)
//            --offscreen OUT.png (render once offscreen, write the window to OUT.png, exit)
//            --reading [--min-patch MM2 (default 10)] [--no-coverage] [--pick-map U,V]
//            [--pick-surface X,Y,Z] [--next-patch K] [--keys STR] [--click X,Y] [--state OUT.json]
// Exit codes: 0 success, 1 a pipeline error (the filter's message on stderr), 2 bad arguments.
#include <tubemapArrayNames.h>
#include <vtkTubeMapColonPhantomSource.h>
#include <vtkTubeMapContextPreservingMap.h>
#include <vtkTubeMapDICOMSeriesReader.h>
#include <vtkTubeMapFlyThroughPath.h>
#include <vtkTubeMapMapNavigation.h>
#include <vtkTubeMapMapRayCaster.h>
#include <vtkTubeMapMidlineJSONReader.h>
#include "vtkTubeMapReadingViews.h"
#include <vtkTubeMapSurfaceReader.h>
#include <vtkTubeMapVolumeReader.h>
#include <vtkTubeMapWallCoverage.h>

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCell.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkStringOutputWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

namespace
{
struct Args
{
  std::map<std::string, std::string> Values;
  bool Has(const std::string& k) const { return Values.count(k) > 0; }
  std::string Get(const std::string& k, const std::string& d = "") const
  {
    auto it = Values.find(k);
    return it == Values.end() ? d : it->second;
  }
};

[[noreturn]] void Usage(const std::string& problem)
{
  std::fprintf(stderr, "TubeMapViewer: error: %s\n", problem.c_str());
  std::fprintf(stderr,
    "usage: TubeMapViewer [--mesh FILE --centerline FILE [--volume FILE | --dicom DIR]]\n"
    "       [--seed N] [--rings MM] [--ring-vertices N] [--volume-spacing MM] [--no-volume]\n"
    "       [--resolution PX] [--size WxH] [--offscreen OUT.png]\n"
    "       [--reading [--min-patch MM2] [--no-coverage] [--pick-map U,V] [--pick-surface X,Y,Z]\n"
    "        [--next-patch K] [--keys STR] [--click X,Y] [--state OUT.json]]\n");
  std::exit(2);
}

double Number(const Args& a, const std::string& k, double d)
{
  if (!a.Has(k))
    return d;
  char* end = nullptr;
  const std::string s = a.Get(k);
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    Usage("--" + k + " needs a number, got '" + s + "'");
  return v;
}

// "--k A,B[,C]": exactly n comma-separated finite numbers.
void Numbers(const Args& a, const std::string& k, int n, double* out)
{
  const std::string s = a.Get(k);
  const char* c = s.c_str();
  for (int i = 0; i < n; ++i)
  {
    char* end = nullptr;
    out[i] = std::strtod(c, &end);
    if (end == c || !std::isfinite(out[i]) || *end != (i + 1 < n ? ',' : '\0'))
      Usage("--" + k + " needs " + std::to_string(n) + " numbers separated by commas, got '" + s + "'");
    c = end + 1;
  }
}

// Updates an algorithm; on failure prints the filter's message as one line and exits 1.
void Run(vtkAlgorithm* alg, const char* what, vtkStringOutputWindow* log)
{
  const std::string before = log->GetOutput();
  if (!alg->GetExecutive()->Update())
  {
    std::string text = log->GetOutput();
    text = text.substr(before.size());
    // The VTK message is "ERROR: In file, line N\nvtkClass (0x...): message"; keep the message.
    std::string msg = "failed";
    const size_t p = text.find("): ");
    if (p != std::string::npos)
    {
      msg = text.substr(p + 3);
      msg = msg.substr(0, msg.find('\n'));
    }
    std::fprintf(stderr, "TubeMapViewer: error: %s: %s\n", what, msg.c_str());
    std::exit(1);
  }
}

// What an (updated) output port holds.
template <class T>
T* DataOf(vtkAlgorithmOutput* port)
{
  return T::SafeDownCast(port->GetProducer()->GetOutputDataObject(port->GetIndex()));
}

// Spheres at the points of `points` (the polyps, the "you are here" marker), as the reading
// views draw them; the data object is the filter's output, updated in place by Run().
vtkSmartPointer<vtkActor> Markers(vtkAlgorithmOutput* points, double radius, double r, double g, double b)
{
  const double rgb[3] = { r, g, b };
  return vtkTubeMapReadingViews::NewMarkers(DataOf<vtkPolyData>(points), radius, rgb);
}

// What the click callback needs.
struct Viewer
{
  vtkRenderer* Surface3D = nullptr;
  vtkRenderer* Map2D = nullptr;
  vtkRenderWindowInteractor* Interactor = nullptr;
  vtkCellPicker* Picker = nullptr;
  vtkTubeMapMapNavigation* ToSurface = nullptr; // map -> 3D
  vtkTubeMapMapNavigation* ToMap = nullptr;     // 3D -> map
  vtkPolyData* MapQuery = nullptr;
  vtkPolyData* SurfaceQuery = nullptr;
  vtkStringOutputWindow* Log = nullptr;
  vtkCallbackCommand* Command = nullptr;
};

void SetSinglePoint(vtkPolyData* pd, const double p[3])
{
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(p);
  pd->SetPoints(pts);
  pd->Modified();
}

void OnClick(vtkObject*, unsigned long, void* clientData, void*)
{
  Viewer* v = static_cast<Viewer*>(clientData);
  v->Command->SetAbortFlag(1); // the click navigates; the style does not also zoom
  int xy[2];
  v->Interactor->GetEventPosition(xy);
  vtkRenderer* ren = v->Interactor->FindPokedRenderer(xy[0], xy[1]);
  if (!v->Picker->Pick(xy[0], xy[1], 0, ren))
    return;
  double p[3];
  v->Picker->GetPickPosition(p);
  if (ren == v->Map2D)
  {
    // Map -> 3D: put the 3D camera at the map point's camera, looking at its surface point.
    p[2] = 0;
    SetSinglePoint(v->MapQuery, p);
    Run(v->ToSurface, "navigation", v->Log);
    vtkPolyData* out = v->ToSurface->GetOutput();
    if (out->GetNumberOfPoints() == 1 &&
      out->GetPointData()->GetArray("NavigationValid")->GetComponent(0, 0) > 0)
    {
      double s[3], c[3];
      out->GetPoint(0, s);
      out->GetPointData()->GetArray("CameraPosition")->GetTuple(0, c);
      SetSinglePoint(v->SurfaceQuery, s);
      Run(v->ToMap, "navigation", v->Log);
      vtkCamera* cam = v->Surface3D->GetActiveCamera();
      cam->SetPosition(c);
      cam->SetFocalPoint(s);
      cam->SetViewAngle(80);
      v->Surface3D->ResetCameraClippingRange();
    }
  }
  else if (ren == v->Surface3D)
  {
    // 3D -> map: the picked surface point is shown on the map.
    SetSinglePoint(v->SurfaceQuery, p);
    Run(v->ToMap, "navigation", v->Log);
    double s[3];
    if (v->ToMap->GetOutput()->GetNumberOfPoints() == 1)
    {
      v->ToMap->GetOutput()->GetPointData()->GetArray("SurfacePoint")->GetTuple(0, s);
      SetSinglePoint(v->MapQuery, v->ToMap->GetOutput()->GetPoint(0));
      Run(v->ToSurface, "navigation", v->Log);
    }
  }
  v->Interactor->Render();
}

// The map's middle triangle's centre: where the "you are here" marker starts.
void MapStart(vtkPolyData* map, double c[3])
{
  double a[3];
  c[0] = c[1] = c[2] = 0.0;
  vtkCell* cell = map->GetCell(map->GetNumberOfCells() / 2);
  for (int k = 0; k < 3; ++k)
  {
    map->GetPoint(cell->GetPointId(k), a);
    for (int j = 0; j < 2; ++j)
      c[j] += a[j] / 3.0;
  }
}

// What the reading layout's click and key callbacks need.
struct Reading
{
  vtkTubeMapReadingViews* Views = nullptr;
  vtkRenderWindowInteractor* Interactor = nullptr;
  vtkCallbackCommand* Click = nullptr;
  vtkCallbackCommand* Key = nullptr;
  bool LastClickMoved = false; // for --click: whether the click moved the views
};

void OnReadingClick(vtkObject*, unsigned long, void* clientData, void*)
{
  Reading* r = static_cast<Reading*>(clientData);
  r->Click->SetAbortFlag(1);
  int xy[2];
  r->Interactor->GetEventPosition(xy);
  // A miss, or a point off the map or the wall, moves nothing.
  r->LastClickMoved = r->Views->ClickAt(xy[0], xy[1]);
  r->Interactor->Render();
}

void OnReadingKey(vtkObject*, unsigned long, void* clientData, void*)
{
  Reading* r = static_cast<Reading*>(clientData);
  const char key = r->Interactor->GetKeyCode();
  if (key != 'n' && key != 'p')
    return;
  r->Key->SetAbortFlag(1); // the style's own 'p' (pick) is not wanted here
  if (key == 'n')
    r->Views->NextPatch();
  else
    r->Views->PreviousPatch();
  r->Interactor->Render();
}

// --offscreen: writes the rendered window to the PNG; the exit code (1: it cannot).
int WriteOffscreen(vtkRenderWindow* window, const Args& args)
{
  const std::string path = args.Get("offscreen");
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->SetFileName(path.c_str());
  png->Write();
  if (png->GetErrorCode() != 0)
  {
    std::fprintf(stderr, "TubeMapViewer: error: cannot write '%s'\n", path.c_str());
    return 1;
  }
  const int* size = window->GetSize();
  std::printf("wrote %s (%dx%d)\n", path.c_str(), size[0], size[1]);
  return 0;
}

// The reading layout (--reading): coverage, the five linked views, the scripted hooks, then the
// offscreen image or the interactive window.
int RunReading(const Args& args, vtkTubeMapContextPreservingMap* cpm, vtkAlgorithmOutput* meshPort,
  vtkAlgorithmOutput* centerlinePort, vtkAlgorithmOutput* polypPort, vtkAlgorithmOutput* volumePort,
  vtkImageData* mapImage, int width, int height, vtkStringOutputWindow* log)
{
  vtkAlgorithmOutput* mapPort = cpm->GetOutputPort(vtkTubeMapContextPreservingMap::MapPort);
  vtkNew<vtkTubeMapReadingViews> views;
  views->SetMap(cpm->GetOutput(vtkTubeMapContextPreservingMap::MapPort));
  views->SetMapImage(mapImage);
  if (volumePort)
    views->SetVolume(DataOf<vtkImageData>(volumePort));
  // The fly-through both ways and what it does not show.
  vtkNew<vtkTubeMapFlyThroughPath> fly;
  vtkNew<vtkTubeMapWallCoverage> coverage;
  if (!args.Has("no-coverage"))
  {
    fly->SetInputConnection(0, centerlinePort);
    fly->SetWallConnection(meshPort);
    coverage->SetInputConnection(0, mapPort);
    coverage->SetAntegradeConnection(fly->GetOutputPort(vtkTubeMapFlyThroughPath::AntegradePort));
    coverage->SetRetrogradeConnection(fly->GetOutputPort(vtkTubeMapFlyThroughPath::RetrogradePort));
    coverage->SetMinPatchArea(Number(args, "min-patch", 10.0));
    Run(coverage, "coverage", log);
    views->SetCoverage(coverage->GetOutput(vtkTubeMapWallCoverage::WallPort),
      coverage->GetOutput(vtkTubeMapWallCoverage::UnseenPatchesPort));
    vtkFieldData* figures = coverage->GetOutput()->GetFieldData();
    std::printf("coverage: both directions %.1f %%, %d unseen patches\n",
      100 * figures->GetArray(tubemap::ArrayNames::CoverageEither)->GetComponent(0, 0),
      views->GetNumberOfPatches());
  }
  vtkNew<vtkTubeMapMapNavigation> polypsOnMap;
  if (polypPort)
  {
    polypsOnMap->SetInputConnection(0, mapPort);
    polypsOnMap->SetInputConnection(1, polypPort);
    Run(polypsOnMap, "navigation", log);
    views->SetLandmarks(DataOf<vtkPolyData>(polypPort), polypsOnMap->GetOutput());
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->SetWindowName("TubeMap reading: map | endoluminal | axial, coronal, sagittal");
  double start[3];
  MapStart(cpm->GetOutput(vtkTubeMapContextPreservingMap::MapPort), start);
  if (!views->Build(window, start[0], start[1]))
  {
    std::fprintf(stderr, "TubeMapViewer: error: reading views: %s\n", views->GetErrorMessage().c_str());
    return 1;
  }
  // The interactor's bindings (also offscreen, where --keys and --click go through them; it is
  // started only on screen).
  if (args.Has("offscreen"))
    window->SetOffScreenRendering(1);
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  vtkNew<vtkCallbackCommand> click, key;
  Reading r{ views, interactor, click, key };
  click->SetCallback(OnReadingClick);
  click->SetClientData(&r);
  key->SetCallback(OnReadingKey);
  key->SetClientData(&r);
  interactor->AddObserver(vtkCommand::RightButtonPressEvent, click, 1.0);
  interactor->AddObserver(vtkCommand::CharEvent, key, 1.0);

  // The scripted hooks, in this order; a point off the map (or far from the wall) is refused.
  double q[3];
  if (args.Has("pick-map"))
  {
    Numbers(args, "pick-map", 2, q);
    if (!views->PickMap(q[0], q[1]))
      Usage("--pick-map: " + views->GetErrorMessage());
  }
  if (args.Has("pick-surface"))
  {
    Numbers(args, "pick-surface", 3, q);
    if (!views->PickSurface(q))
      Usage("--pick-surface: " + views->GetErrorMessage());
  }
  if (args.Has("next-patch"))
  {
    const double k = Number(args, "next-patch", 1);
    if (k < 1 || k != std::floor(k) || k > 1e6)
      Usage("--next-patch needs a whole number of at least 1");
    if (views->GetNumberOfPatches() == 0)
      Usage("--next-patch: there is no unseen patch (of at least --min-patch mm2, coverage on)");
    for (int i = 0; i < static_cast<int>(k); ++i)
      views->NextPatch();
  }

  for (char c : args.Get("keys"))
  {
    // Key presses as the interactor delivers them (n / p: the patches).
    interactor->SetKeyCode(c);
    interactor->InvokeEvent(vtkCommand::CharEvent);
  }
  window->Render();
  if (args.Has("click"))
  {
    // A right click at that window pixel (origin bottom left) through the interactor; the
    // picker needs the rendered window.
    Numbers(args, "click", 2, q);
    interactor->SetEventPosition(static_cast<int>(q[0]), static_cast<int>(q[1]));
    interactor->InvokeEvent(vtkCommand::RightButtonPressEvent);
    if (!r.LastClickMoved)
      Usage("--click: " + views->GetErrorMessage());
    window->Render();
  }
  if (args.Has("state"))
  {
    std::ofstream f(args.Get("state"));
    f << views->StateJSON();
    if (!f)
    {
      std::fprintf(stderr, "TubeMapViewer: error: cannot write '%s'\n", args.Get("state").c_str());
      return 1;
    }
  }
  if (args.Has("offscreen"))
    return WriteOffscreen(window, args);
  interactor->Initialize();
  window->Render();
  interactor->Start();
  return 0;
}
}

int main(int argc, char* argv[])
{
  Args args;
  for (int i = 1; i < argc; ++i)
  {
    std::string k = argv[i];
    if (k.rfind("--", 0) != 0)
      Usage("unexpected argument '" + k + "'");
    k = k.substr(2);
    if (k == "help")
    {
      std::printf("TubeMapViewer: the context preserving map beside the 3D surface; see the "
                  "comment at the top of Examples/Cxx/TubeMapViewer.cxx.\n");
      return 0;
    }
    if (k == "no-volume" || k == "reading" || k == "no-coverage")
    {
      args.Values[k] = "1";
      continue;
    }
    static const char* known[] = { "mesh", "centerline", "volume", "dicom", "seed", "rings",
      "ring-vertices", "volume-spacing", "resolution", "size", "offscreen", "min-patch", "pick-map",
      "pick-surface", "next-patch", "keys", "click", "state" };
    bool ok = false;
    for (const char* n : known)
      ok = ok || k == n;
    if (!ok)
      Usage("unknown option --" + k);
    if (i + 1 >= argc)
      Usage("--" + k + " needs a value");
    args.Values[k] = argv[++i];
  }
  if (args.Has("mesh") != args.Has("centerline"))
    Usage("--mesh and --centerline go together");
  for (const char* k :
    { "min-patch", "no-coverage", "pick-map", "pick-surface", "next-patch", "keys", "click", "state" })
    if (args.Has(k) && !args.Has("reading"))
      Usage(std::string("--") + k + " needs --reading");
  int width = 1400, height = 700;
  if (args.Has("size") && std::sscanf(args.Get("size").c_str(), "%dx%d", &width, &height) != 2)
    Usage("--size needs WxH, e.g. 1400x700");
  if (width < 64 || height < 64 || width > 16384 || height > 16384)
    Usage("--size out of range");

  vtkNew<vtkStringOutputWindow> log; // errors are reported as one line by Run()
  vtkOutputWindow::SetInstance(log);
  // VTK 9 also logs errors through vtkLogger straight to stderr; Run() reports them instead.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  // Inputs: a mesh + centerline (+ CT), or the phantom.
  vtkSmartPointer<vtkAlgorithm> meshSource, centerlineSource, volumeSource;
  vtkAlgorithmOutput *meshPort = nullptr, *centerlinePort = nullptr, *volumePort = nullptr,
                     *polypPort = nullptr;
  if (args.Has("mesh"))
  {
    auto mesh = vtkSmartPointer<vtkTubeMapSurfaceReader>::New();
    mesh->SetFileName(args.Get("mesh").c_str());
    meshSource = mesh;
    const std::string c = args.Get("centerline");
    centerlineSource = vtkSmartPointer<vtkPolyDataAlgorithm>::Take(vtkTubeMapMidlineJSONReader::NewCenterlineReader(c.c_str()));
    if (args.Has("volume"))
    {
      auto r = vtkSmartPointer<vtkTubeMapVolumeReader>::New();
      r->SetFileName(args.Get("volume").c_str());
      volumeSource = r;
    }
    else if (args.Has("dicom"))
    {
      auto r = vtkSmartPointer<vtkTubeMapDICOMSeriesReader>::New();
      r->SetDirectoryName(args.Get("dicom").c_str());
      volumeSource = r;
    }
    Run(meshSource, "reading the mesh", log);
    Run(centerlineSource, "reading the centerline", log);
    meshPort = meshSource->GetOutputPort();
    centerlinePort = centerlineSource->GetOutputPort();
    if (volumeSource)
    {
      Run(volumeSource, "reading the volume", log);
      volumePort = volumeSource->GetOutputPort();
    }
  }
  else
  {
    auto phantom = vtkSmartPointer<vtkTubeMapColonPhantomSource>::New();
    phantom->SetSeed(static_cast<unsigned int>(Number(args, "seed", 1)));
    phantom->SetRingSpacing(Number(args, "rings", 2.0));
    phantom->SetVerticesPerRing(static_cast<int>(Number(args, "ring-vertices", 48)));
    phantom->SetVolumeSpacing(Number(args, "volume-spacing", 1.0));
    phantom->SetGenerateVolume(!args.Has("no-volume"));
    Run(phantom, "phantom", log);
    meshSource = phantom;
    meshPort = phantom->GetOutputPort(vtkTubeMapColonPhantomSource::SurfacePort);
    centerlinePort = phantom->GetOutputPort(vtkTubeMapColonPhantomSource::CenterlinePort);
    polypPort = phantom->GetOutputPort(vtkTubeMapColonPhantomSource::PolypsPort);
    if (!args.Has("no-volume"))
      volumePort = phantom->GetOutputPort(vtkTubeMapColonPhantomSource::VolumePort);
  }

  // The map; with a CT, its header gives the supine view plane.
  vtkNew<vtkTubeMapContextPreservingMap> cpm;
  cpm->SetInputConnection(0, meshPort);
  cpm->SetInputConnection(1, centerlinePort);
  if (volumePort)
  {
    cpm->SetInputConnection(2, volumePort);
    cpm->SetViewMode(vtkTubeMapContextPreservingMap::FromInput);
  }
  Run(cpm, "map", log);
  vtkPolyData* map = cpm->GetOutput(vtkTubeMapContextPreservingMap::MapPort);

  vtkNew<vtkTubeMapMapRayCaster> caster;
  caster->SetInputConnection(0, cpm->GetOutputPort(vtkTubeMapContextPreservingMap::MapPort));
  if (volumePort)
    caster->SetInputConnection(1, volumePort);
  else
    caster->SetModeToMeshShading();
  caster->SetLongerSidePixels(static_cast<int>(Number(args, "resolution", 1024)));
  Run(caster, "rendering the map", log);
  if (args.Has("reading"))
    return RunReading(args, cpm, meshPort, centerlinePort, polypPort, volumePort, caster->GetOutput(),
      width, height, log);

  // Left: the 3D surface.
  vtkNew<vtkRenderer> left, right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  left->SetBackground(0.1, 0.1, 0.12);
  right->SetBackground(0.1, 0.1, 0.12);
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(meshPort);
  surfaceMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surface;
  surface->SetMapper(surfaceMapper);
  surface->GetProperty()->SetColor(0.93, 0.66, 0.58);
  surface->GetProperty()->SetOpacity(0.6); // the markers inside stay visible
  left->AddActor(surface);

  // Right: the rendered map, in map mm (the image overlays the map mesh).
  vtkNew<vtkImageActor> image;
  image->GetMapper()->SetInputConnection(caster->GetOutputPort());
  right->AddActor(image);

  // The navigation link: polyps on both views, and the click marker.
  vtkNew<vtkTubeMapMapNavigation> polypsOnMap;
  if (polypPort)
  {
    polypsOnMap->SetInputConnection(0, cpm->GetOutputPort(vtkTubeMapContextPreservingMap::MapPort));
    polypsOnMap->SetInputConnection(1, polypPort);
    Run(polypsOnMap, "navigation", log);
    left->AddActor(Markers(polypPort, 6.0, 0.9, 0.1, 0.1));
    auto onMap = Markers(polypsOnMap->GetOutputPort(), 6.0, 0.9, 0.1, 0.1);
    onMap->SetPosition(0, 0, 1); // above the image
    right->AddActor(onMap);
    vtkPolyData* p = polypsOnMap->GetOutput();
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
    {
      double q[3];
      p->GetPoint(i, q);
      std::printf("polyp %lld on the map at (%.1f, %.1f) mm\n", static_cast<long long>(i), q[0], q[1]);
    }
  }
  vtkNew<vtkPolyData> mapQuery, surfaceQuery;
  {
    // Start the "you are here" marker at the centre of the map's middle triangle.
    double c[3];
    MapStart(map, c);
    SetSinglePoint(mapQuery, c);
  }
  vtkNew<vtkTubeMapMapNavigation> toSurface, toMap;
  toSurface->SetInputConnection(0, cpm->GetOutputPort(vtkTubeMapContextPreservingMap::MapPort));
  toSurface->SetInputData(1, mapQuery);
  toSurface->SetModeToMapToSurface();
  Run(toSurface, "navigation", log);
  double here[3];
  toSurface->GetOutput()->GetPoint(0, here);
  SetSinglePoint(surfaceQuery, here);
  toMap->SetInputConnection(0, cpm->GetOutputPort(vtkTubeMapContextPreservingMap::MapPort));
  toMap->SetInputData(1, surfaceQuery);
  Run(toMap, "navigation", log);
  left->AddActor(Markers(toSurface->GetOutputPort(), 5.0, 1.0, 0.9, 0.1));
  auto hereOnMap = Markers(toMap->GetOutputPort(), 5.0, 1.0, 0.9, 0.1);
  hereOnMap->SetPosition(0, 0, 1);
  right->AddActor(hereOnMap);

  // Views: the 3D surface from the front (the supine view plane when the map has it), the map
  // from above.
  left->ResetCamera();
  vtkDataArray* normal = map->GetFieldData()->GetArray("ViewNormal");
  vtkDataArray* up = map->GetFieldData()->GetArray("ViewUp");
  if (normal && up)
  {
    vtkCamera* cam = left->GetActiveCamera();
    double f[3], n[3], u[3];
    cam->GetFocalPoint(f);
    normal->GetTuple(0, n);
    up->GetTuple(0, u);
    const double d = cam->GetDistance();
    cam->SetPosition(f[0] + d * n[0], f[1] + d * n[1], f[2] + d * n[2]);
    cam->SetViewUp(u);
    left->ResetCamera();
  }
  right->ResetCamera();
  right->GetActiveCamera()->ParallelProjectionOn();
  right->ResetCamera();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->AddRenderer(left);
  window->AddRenderer(right);
  window->SetWindowName("TubeMap: 3D surface | context preserving map");

  if (args.Has("offscreen"))
  {
    window->SetOffScreenRendering(1);
    window->Render();
    return WriteOffscreen(window, args);
  }

  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  Viewer v;
  v.Surface3D = left;
  v.Map2D = right;
  v.Interactor = interactor;
  v.Picker = picker;
  v.ToSurface = toSurface;
  v.ToMap = toMap;
  v.MapQuery = mapQuery;
  v.SurfaceQuery = surfaceQuery;
  v.Log = log;
  vtkNew<vtkCallbackCommand> click;
  click->SetCallback(OnClick);
  click->SetClientData(&v);
  v.Command = click;
  // Right button (the trackball style keeps left for rotating): navigate.
  interactor->AddObserver(vtkCommand::RightButtonPressEvent, click, 1.0);
  window->Render();
  interactor->Start();
  return 0;
}
