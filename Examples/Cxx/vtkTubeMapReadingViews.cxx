// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapReadingViews.h"

#include <tubemapArrayNames.h>
#include <vtkTubeMapMapNavigation.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkImageProperty.h>
#include <vtkImageReslice.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

vtkStandardNewMacro(vtkTubeMapReadingViews);

namespace
{
namespace names = tubemap::ArrayNames;
const char* const kCameraPosition = names::CameraPosition;
const char* const kNavigationValid = names::NavigationValid;
const char* const kPosition3D = names::Position3D;
const char* const kVisibility = names::Visibility;
const char* const kPatchArea = names::UnseenPatchArea;
const char* const kMapPosition = names::MapPosition;

const char* const kPlaneNames[3] = { "axial", "coronal", "sagittal" };
// Each plane's in-plane x and y axes; the normal is x cross y (axial: z, coronal: -y, sagittal: x).
const double kPlaneAxes[3][2][3] = { { { 1, 0, 0 }, { 0, 1, 0 } }, { { 1, 0, 0 }, { 0, 0, 1 } },
  { { 0, 1, 0 }, { 0, 0, 1 } } };
const double kHalfFieldMM = 80.0;     // each CT plane shows 160 mm around the point
const double kEndoluminalAngle = 80.0; // degrees, a wide endoscope-like view
const double kBackground[3] = { 0.1, 0.1, 0.12 };

void SetSinglePoint(vtkPolyData* pd, const double p[3])
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble(); // the state reads it back exactly
  pts->InsertNextPoint(p);
  pd->SetPoints(pts);
  pd->Modified();
}


void Vector(std::ostringstream& o, const double* v, int n)
{
  o << "[";
  for (int i = 0; i < n; ++i)
  {
    o << (i ? ", " : "");
    if (std::isfinite(v[i]))
      o << v[i];
    else
      o << "null";
  }
  o << "]";
}

// The wall in 3D: a map's triangles at their Position3D (the coverage output is the map, so its
// Visibility cell data colours the faces one for one).
vtkSmartPointer<vtkPolyData> WallIn3D(vtkPolyData* map)
{
  auto wall = vtkSmartPointer<vtkPolyData>::New();
  wall->ShallowCopy(map);
  vtkNew<vtkPoints> p;
  p->SetData(map->GetPointData()->GetArray(kPosition3D));
  wall->SetPoints(p);
  // The map's normals are the flat map's; the mapper computes the 3D wall's own.
  wall->GetPointData()->SetNormals(nullptr);
  return wall;
}
}

vtkTubeMapReadingViews::vtkTubeMapReadingViews()
{
  this->ToSurface->SetModeToMapToSurface();
  this->ToSurface->SetInputData(1, this->MapQuery);
  this->ToMap->SetModeToSurfaceToMap();
  this->ToMap->SetInputData(1, this->SurfaceQuery);
  this->Picked[0] = this->Picked[1] = 0.0;
  this->Picker->SetTolerance(0.0005);
}

vtkTubeMapReadingViews::~vtkTubeMapReadingViews() = default;

void vtkTubeMapReadingViews::SetMap(vtkPolyData* map)
{
  this->Map = map;
}
void vtkTubeMapReadingViews::SetMapImage(vtkImageData* image)
{
  this->MapImage = image;
}
void vtkTubeMapReadingViews::SetVolume(vtkImageData* ct)
{
  this->Volume = ct;
}
void vtkTubeMapReadingViews::SetCoverage(vtkPolyData* wall, vtkPolyData* patches)
{
  this->Wall = wall;
  this->Patches = patches;
}
void vtkTubeMapReadingViews::SetLandmarks(vtkPolyData* points3D, vtkPolyData* onMap)
{
  this->Landmarks3D = points3D;
  this->LandmarksOnMap = onMap;
}

vtkRenderer* vtkTubeMapReadingViews::GetMapRenderer() const
{
  return this->MapView;
}
vtkRenderer* vtkTubeMapReadingViews::GetEndoluminalRenderer() const
{
  return this->Endoluminal;
}
vtkRenderer* vtkTubeMapReadingViews::GetSliceRenderer(int plane) const
{
  return plane >= 0 && plane < 3 ? this->SliceViews[static_cast<size_t>(plane)].GetPointer() : nullptr;
}
int vtkTubeMapReadingViews::GetNumberOfPatches() const
{
  return this->Patches ? static_cast<int>(this->Patches->GetNumberOfPoints()) : 0;
}

vtkSmartPointer<vtkActor> vtkTubeMapReadingViews::NewMarkers(
  vtkPolyData* points, double radius, const double rgb[3])
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(points);
  mapper->SetSourceConnection(sphere->GetOutputPort());
  mapper->ScalingOff();
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  return actor;
}

bool vtkTubeMapReadingViews::Build(vtkRenderWindow* window, double u, double v)
{
  auto Marker = [](vtkPolyData* p, double radius, double r, double g, double b) {
    const double rgb[3] = { r, g, b };
    return NewMarkers(p, radius, rgb);
  };
  if (!this->Map || !this->Map->GetPointData()->GetArray(kPosition3D))
  {
    this->ErrorMessage = "the reading views need a map with Position3D";
    return false;
  }
  this->ToSurface->SetInputData(0, this->Map);
  this->ToMap->SetInputData(0, this->Map);

  // Top: the map (left, the wider part: a colon's map is long) and the endoluminal view.
  this->MapView->SetViewport(0.0, 0.5, 0.6, 1.0);
  this->Endoluminal->SetViewport(0.6, 0.5, 1.0, 1.0);
  for (int k = 0; k < 3; ++k)
  {
    this->SliceViews[static_cast<size_t>(k)]->SetViewport(k / 3.0, 0.0, (k + 1) / 3.0, 0.5);
  }
  for (vtkRenderer* r : { this->MapView.GetPointer(), this->Endoluminal.GetPointer(),
         this->SliceViews[0].GetPointer(), this->SliceViews[1].GetPointer(),
         this->SliceViews[2].GetPointer() })
  {
    r->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    window->AddRenderer(r);
  }

  // The map, with the markers above it (z = 1).
  if (this->MapImage)
  {
    vtkNew<vtkImageActor> image;
    image->GetMapper()->SetInputData(this->MapImage);
    this->MapView->AddActor(image);
  }
  auto addOnMap = [&](vtkSmartPointer<vtkActor> a) {
    a->SetPosition(0, 0, 1);
    this->MapView->AddActor(a);
  };
  addOnMap(Marker(this->ToMap->GetOutput(), 8.0, 1.0, 0.9, 0.1));
  vtkSmartPointer<vtkPolyData> patchesOnMap;
  if (this->Patches && this->Patches->GetNumberOfPoints() > 0)
  {
    // The patches' map positions (coverage.json's map_xy) as points.
    patchesOnMap = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->SetData(this->Patches->GetPointData()->GetArray(kMapPosition));
    patchesOnMap->SetPoints(pts);
    addOnMap(Marker(patchesOnMap, 3.0, 0.95, 0.2, 0.2));
    this->Endoluminal->AddActor(Marker(this->Patches, 1.0, 0.95, 0.2, 0.2));
  }
  if (this->Landmarks3D && this->LandmarksOnMap)
  {
    addOnMap(Marker(this->LandmarksOnMap, 6.0, 0.9, 0.1, 0.1));
    this->Endoluminal->AddActor(Marker(this->Landmarks3D, 6.0, 0.9, 0.1, 0.1));
  }

  // The endoluminal view: the wall, opaque, coloured as coverage.png when there is a coverage.
  vtkNew<vtkPolyDataMapper> wallMapper;
  const bool colour = this->Wall && this->Wall->GetCellData()->GetArray(kVisibility);
  wallMapper->SetInputData(WallIn3D(colour ? this->Wall : this->Map));
  vtkNew<vtkActor> wall;
  wall->SetMapper(wallMapper);
  if (colour)
  {
    vtkNew<vtkLookupTable> lut; // 0 unseen, 1 antegrade, 2 retrograde, 3 both (coverage.png)
    lut->SetNumberOfTableValues(4);
    lut->SetTableValue(0, 0.86, 0.12, 0.12);
    lut->SetTableValue(1, 0.27, 0.51, 0.86);
    lut->SetTableValue(2, 0.92, 0.78, 0.16);
    lut->SetTableValue(3, 0.93, 0.66, 0.58); // seen both ways: the wall's own colour
    lut->SetTableRange(0, 3);
    lut->Build();
    wallMapper->SetLookupTable(lut);
    wallMapper->SetScalarModeToUseCellFieldData();
    wallMapper->SelectColorArray(kVisibility);
    wallMapper->SetScalarRange(0, 3);
    wallMapper->SetColorModeToMapScalars(); // unsigned char would be taken as colours
    wallMapper->ScalarVisibilityOn();
  }
  else
  {
    wallMapper->ScalarVisibilityOff();
    wall->GetProperty()->SetColor(0.93, 0.66, 0.58);
  }
  this->Endoluminal->AddActor(wall);
  this->Endoluminal->AddActor(Marker(this->SurfaceMarker, 1.0, 1.0, 0.9, 0.1));

  // The CT planes, in world coordinates (the image actor carries the reslice axes).
  for (size_t k = 0; k < 3; ++k)
  {
    vtkRenderer* r = this->SliceViews[k];
    r->GetActiveCamera()->ParallelProjectionOn();
    r->AddActor(Marker(this->SurfaceMarker, 1.5, 1.0, 0.9, 0.1));
    vtkNew<vtkTextActor> label;
    const std::string name = std::string(kPlaneNames[k]) + (this->Volume ? "" : " (no CT)");
    label->SetInput(name.c_str());
    label->GetTextProperty()->SetFontSize(14);
    label->GetTextProperty()->SetColor(1.0, 0.9, 0.1);
    label->GetTextProperty()->SetBackgroundColor(0.0, 0.0, 0.0); // readable on the light CT too
    label->GetTextProperty()->SetBackgroundOpacity(0.7);
    label->SetPosition(8, 8);
    r->AddActor2D(label);
    if (!this->Volume)
    {
      continue;
    }
    vtkImageReslice* s = this->Reslices[k];
    s->SetInputData(this->Volume);
    double n[3];
    vtkMath::Cross(kPlaneAxes[k][0], kPlaneAxes[k][1], n);
    s->SetResliceAxesDirectionCosines(kPlaneAxes[k][0], kPlaneAxes[k][1], n);
    s->SetOutputDimensionality(2);
    s->SetInterpolationModeToLinear();
    const double* sp = this->Volume->GetSpacing();
    const double step = std::min({ sp[0], sp[1], sp[2] });
    const int half = static_cast<int>(std::ceil(kHalfFieldMM / step));
    s->SetOutputSpacing(step, step, step);
    // Pixel (half, half) is the reslice origin: the current point.
    s->SetOutputOrigin(-half * step, -half * step, 0.0);
    s->SetOutputExtent(0, 2 * half, 0, 2 * half, 0, 0);
    double range[2];
    this->Volume->GetScalarRange(range);
    s->SetBackgroundLevel(range[0]);
    vtkImageActor* a = this->SliceActors[k];
    a->GetMapper()->SetInputConnection(s->GetOutputPort());
    a->SetUserMatrix(s->GetResliceAxes());
    a->GetProperty()->SetColorWindow(range[1] - range[0]);
    a->GetProperty()->SetColorLevel(0.5 * (range[0] + range[1]));
    r->AddActor(a);
  }

  this->PatchText->GetTextProperty()->SetFontSize(14);
  this->PatchText->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  this->PatchText->SetPosition(8, 8);
  this->MapView->AddActor2D(this->PatchText);

  this->MapView->ResetCamera();
  this->MapView->GetActiveCamera()->ParallelProjectionOn();
  this->MapView->ResetCamera();
  if (!this->PickMap(u, v))
  {
    return false;
  }
  return true;
}

bool vtkTubeMapReadingViews::RunNavigation(vtkTubeMapMapNavigation* navigation, const double query[3])
{
  SetSinglePoint(navigation == this->ToMap.GetPointer() ? this->SurfaceQuery : this->MapQuery, query);
  if (!navigation->GetExecutive()->Update())
  {
    this->ErrorMessage = "the navigation failed";
    return false;
  }
  vtkPolyData* out = navigation->GetOutput();
  vtkDataArray* valid = out->GetPointData()->GetArray(kNavigationValid);
  if (out->GetNumberOfPoints() != 1 || !valid || valid->GetComponent(0, 0) <= 0)
  {
    char msg[160];
    std::snprintf(msg, sizeof(msg), "(%g, %g, %g) is not %s", query[0], query[1], query[2],
      navigation == this->ToMap.GetPointer() ? "near the wall" : "on the map");
    this->ErrorMessage = msg;
    return false;
  }
  return true;
}

bool vtkTubeMapReadingViews::PickMap(double u, double v)
{
  const double q[3] = { u, v, 0.0 };
  if (!this->RunNavigation(this->ToSurface, q))
  {
    return false;
  }
  double s[3], c[3];
  this->ToSurface->GetOutput()->GetPoint(0, s);
  this->ToSurface->GetOutput()->GetPointData()->GetArray(kCameraPosition)->GetTuple(0, c);
  this->Picked[0] = u;
  this->Picked[1] = v;
  this->HasPicked = true;
  return this->MoveTo(s, c);
}

bool vtkTubeMapReadingViews::PickSurface(const double p[3])
{
  // Through the map: the nearest wall point's map position, then that map point as a map pick
  // (its camera is the map's, so a 3D pick and a map pick of one point look alike).
  if (!this->RunNavigation(this->ToMap, p))
  {
    return false;
  }
  double m[3];
  this->ToMap->GetOutput()->GetPoint(0, m);
  return this->PickMap(m[0], m[1]);
}

bool vtkTubeMapReadingViews::Pick(vtkRenderer* renderer, const double p[3])
{
  return renderer == this->MapView.GetPointer() ? this->PickMap(p[0], p[1]) : this->PickSurface(p);
}

bool vtkTubeMapReadingViews::ClickAt(int x, int y)
{
  for (vtkRenderer* r : { this->MapView.GetPointer(), this->Endoluminal.GetPointer(),
         this->SliceViews[0].GetPointer(), this->SliceViews[1].GetPointer(),
         this->SliceViews[2].GetPointer() })
  {
    if (r->IsInViewport(x, y))
    {
      if (!this->Picker->Pick(x, y, 0, r))
      {
        this->ErrorMessage = "nothing under the click";
        return false;
      }
      double p[3];
      this->Picker->GetPickPosition(p);
      return this->Pick(r, p);
    }
  }
  this->ErrorMessage = "the click is outside the window";
  return false;
}

bool vtkTubeMapReadingViews::GoToPatch(int k)
{
  if (k < 0 || k >= this->GetNumberOfPatches())
  {
    this->ErrorMessage = "no unseen patch " + std::to_string(k + 1);
    return false;
  }
  double s[3], c[3];
  this->Patches->GetPoint(k, s);
  this->Patches->GetPointData()->GetArray(kCameraPosition)->GetTuple(k, c);
  this->CurrentPatch = k;
  this->HasPicked = false;
  return this->MoveTo(s, c);
}

bool vtkTubeMapReadingViews::NextPatch()
{
  const int n = this->GetNumberOfPatches();
  return n > 0 && this->GoToPatch(this->CurrentPatch < 0 ? 0 : (this->CurrentPatch + 1) % n);
}

bool vtkTubeMapReadingViews::PreviousPatch()
{
  const int n = this->GetNumberOfPatches();
  return n > 0 && this->GoToPatch(this->CurrentPatch < 0 ? n - 1 : (this->CurrentPatch + n - 1) % n);
}

bool vtkTubeMapReadingViews::MoveTo(const double s[3], const double c[3])
{
  // The map marker: where the surface point is on the map.
  if (!this->RunNavigation(this->ToMap, s))
  {
    return false;
  }
  SetSinglePoint(this->SurfaceMarker, s);

  // The endoluminal camera at c looking at s; up: the world's z made perpendicular to the view
  // (y when the view is along z).
  vtkCamera* cam = this->Endoluminal->GetActiveCamera();
  double d[3] = { s[0] - c[0], s[1] - c[1], s[2] - c[2] };
  if (vtkMath::Normalize(d) == 0.0)
  {
    d[0] = 1.0; // a camera on the wall: look along x rather than fail
  }
  double up[3] = { 0, 0, 1 };
  if (std::fabs(vtkMath::Dot(up, d)) > 0.9)
  {
    up[1] = 1.0;
    up[2] = 0.0;
  }
  cam->SetPosition(c);
  cam->SetFocalPoint(s);
  cam->SetViewUp(up);
  cam->OrthogonalizeViewUp();
  cam->SetViewAngle(kEndoluminalAngle);
  this->Endoluminal->ResetCameraClippingRange();

  // The CT planes through s, each camera centred on it, looking along the plane's normal.
  for (size_t k = 0; k < 3; ++k)
  {
    double n[3];
    vtkMath::Cross(kPlaneAxes[k][0], kPlaneAxes[k][1], n);
    if (this->Volume)
    {
      this->Reslices[k]->SetResliceAxesOrigin(s[0], s[1], s[2]);
      this->Reslices[k]->Update();
    }
    vtkCamera* sc = this->SliceViews[k]->GetActiveCamera();
    sc->SetFocalPoint(s);
    sc->SetPosition(s[0] + 500 * n[0], s[1] + 500 * n[1], s[2] + 500 * n[2]);
    sc->SetViewUp(kPlaneAxes[k][1]);
    sc->SetParallelScale(kHalfFieldMM);
    this->SliceViews[k]->ResetCameraClippingRange();
  }
  this->UpdateText();
  return true;
}

void vtkTubeMapReadingViews::UpdateText()
{
  const int n = this->GetNumberOfPatches();
  std::ostringstream t;
  t.precision(0);
  t << std::fixed;
  if (!this->Patches)
  {
    t << "no coverage computed";
  }
  else if (n == 0)
  {
    t << "no unseen patch";
  }
  else
  {
    vtkDataArray* area = this->Patches->GetPointData()->GetArray(kPatchArea);
    t << n << " unseen patches (n / p: next / previous)";
    if (this->CurrentPatch >= 0)
    {
      t << ", at " << this->CurrentPatch + 1 << ": " << area->GetComponent(this->CurrentPatch, 0) << " mm2";
    }
    // A window of the list around the current patch.
    const int first = std::max(0, std::min(this->CurrentPatch - 2, n - 5));
    for (int k = first; k < std::min(n, first + 5); ++k)
    {
      t << "\n" << (k == this->CurrentPatch ? "> " : "   ") << k + 1 << ". "
        << area->GetComponent(k, 0) << " mm2";
    }
  }
  this->PatchText->SetInput(t.str().c_str());
}

std::string vtkTubeMapReadingViews::StateJSON() const
{
  std::ostringstream o;
  o.precision(17);
  double p[3];
  o << "{\n  \"picked_map_point\": ";
  if (this->HasPicked)
    Vector(o, this->Picked, 2);
  else
    o << "null";
  // The map marker's input (what the map shows).
  this->ToMap->GetOutput()->GetPoint(0, p);
  o << ",\n  \"map_marker\": ";
  Vector(o, p, 3);
  this->SurfaceMarker->GetPoint(0, p);
  o << ",\n  \"surface_point\": ";
  Vector(o, p, 3);
  vtkCamera* cam = this->Endoluminal->GetActiveCamera();
  o << ",\n  \"camera\": {\"position\": ";
  Vector(o, cam->GetPosition(), 3);
  o << ", \"focal_point\": ";
  Vector(o, cam->GetFocalPoint(), 3);
  o << ", \"view_up\": ";
  Vector(o, cam->GetViewUp(), 3);
  o << ", \"view_angle\": " << cam->GetViewAngle() << "}";
  o << ",\n  \"slices\": [";
  for (size_t k = 0; k < 3 && this->Volume; ++k)
  {
    // The centre of the resliced image as displayed: its bounds' centre through the actor's
    // matrix (the reslice axes).
    vtkImageData* img = this->Reslices[k]->GetOutput();
    double b[6];
    img->GetBounds(b);
    double local[4] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]), 1.0 };
    double world[4];
    this->SliceActors[k]->GetMatrix()->MultiplyPoint(local, world);
    double n[3];
    vtkMath::Cross(kPlaneAxes[k][0], kPlaneAxes[k][1], n);
    vtkCamera* sc = this->SliceViews[k]->GetActiveCamera();
    o << (k ? ",\n    " : "\n    ") << "{\"name\": \"" << kPlaneNames[k] << "\", \"normal\": ";
    Vector(o, n, 3);
    o << ", \"centre\": ";
    Vector(o, world, 3);
    o << ", \"camera_focal_point\": ";
    Vector(o, sc->GetFocalPoint(), 3);
    double range[2];
    img->GetScalarRange(range);
    o << ", \"value_range\": ";
    Vector(o, range, 2);
    // The CT value the plane shows at its centre pixel (the reslice origin).
    int e[6];
    img->GetExtent(e);
    o << ", \"centre_value\": "
      << img->GetScalarComponentAsDouble((e[0] + e[1]) / 2, (e[2] + e[3]) / 2, e[4], 0) << "}";
  }
  o << "]";
  vtkCamera* mc = this->MapView->GetActiveCamera();
  o << ",\n  \"map_view\": {\"focal_point\": ";
  Vector(o, mc->GetFocalPoint(), 3);
  o << ", \"parallel_scale\": " << mc->GetParallelScale() << ", \"viewport\": ";
  Vector(o, this->MapView->GetViewport(), 4);
  o << "}";
  o << ",\n  \"voxel_spacing\": ";
  if (this->Volume)
    Vector(o, this->Volume->GetSpacing(), 3);
  else
    o << "null";
  const int n = this->GetNumberOfPatches();
  auto patch = [&](int k) {
    double s[3];
    this->Patches->GetPoint(k, s);
    o << "{\"index\": " << k << ", \"count\": " << n << ", \"area_mm2\": "
      << this->Patches->GetPointData()->GetArray(kPatchArea)->GetComponent(k, 0) << ", \"position_3d\": ";
    Vector(o, s, 3);
    o << ", \"map_xy\": ";
    Vector(o, this->Patches->GetPointData()->GetArray(kMapPosition)->GetTuple3(k), 2);
    o << ", \"camera_position\": ";
    Vector(o, this->Patches->GetPointData()->GetArray(kCameraPosition)->GetTuple3(k), 3);
    o << "}";
  };
  o << ",\n  \"patch\": ";
  if (this->CurrentPatch >= 0)
    patch(this->CurrentPatch);
  else
    o << "null";
  o << ",\n  \"patches\": [";
  for (int k = 0; k < n; ++k)
  {
    o << (k ? ",\n    " : "\n    ");
    patch(k);
  }
  o << "]\n}\n";
  return o.str();
}
