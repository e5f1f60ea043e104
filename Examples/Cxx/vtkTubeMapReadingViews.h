// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapReadingViews
 * @brief The reading layout of TubeMapViewer (issue 23 item 4): the map, the endoluminal view and
 * the three CT planes through the current point, linked, with the unseen patches to step through.
 *
 * Five renderers in one window: the rendered map (top left), the endoluminal 3D view (top
 * right), the axial, coronal and sagittal planes of the CT (bottom row). All of them show one
 * "current point" on the wall:
 *  - the map marker at SurfaceToMap(surface point);
 *  - the endoluminal camera at the point's camera (the map's CameraPosition, the skeleton point of
 *    section 5.3, or an unseen patch's camera), looking at the surface point;
 *  - each CT plane resliced through the surface point (vtkImageReslice, axes of the world frame).
 * PickMap (map -> MapToSurface) and PickSurface (a 3D or slice point -> SurfaceToMap, then the
 * map point's camera) move all of them; GoToPatch / NextPatch / PreviousPatch jump to an unseen
 * patch of vtkTubeMapWallCoverage's UnseenPatches output (largest first).
 *
 * No interactor is needed: TubeMapViewer's clicks and keys call these methods, and its scripted
 * hooks (--pick-map, --pick-surface, --next-patch, --state) call the same ones, so its test
 * checks the linkage the user gets. StateJSON() reads the views back from what is rendered (the
 * marker's input, the reslice's axes and output, the cameras), not from the values set.
 */
#ifndef vtkTubeMapReadingViews_h
#define vtkTubeMapReadingViews_h

#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkActor;
class vtkCellPicker;
class vtkImageActor;
class vtkImageData;
class vtkImageReslice;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;
class vtkTubeMapMapNavigation;

class vtkTubeMapReadingViews : public vtkObject
{
public:
  static vtkTubeMapReadingViews* New();
  vtkTypeMacro(vtkTubeMapReadingViews, vtkObject);

  /// Inputs, set before Build(): the map (vtkTubeMapContextPreservingMap's Map output), its
  /// rendered image (vtkTubeMapMapRayCaster), the CT (may be null: the planes stay empty), the
  /// unseen patches (vtkTubeMapWallCoverage's output 1; may be null) and the wall coloured by
  /// coverage (its output 0; may be null: the map's triangles at Position3D, uncoloured).
  void SetMap(vtkPolyData* map);
  void SetMapImage(vtkImageData* image);
  void SetVolume(vtkImageData* ct);
  void SetCoverage(vtkPolyData* wall, vtkPolyData* patches);
  /// Extra markers (the phantom's polyps): 3D points, shown in 3D and, through `onMap`, on the map.
  void SetLandmarks(vtkPolyData* points3D, vtkPolyData* onMap);

  /// Adds the five renderers to `window` and puts the current point at the map point (u, v).
  /// False (ErrorMessage says why) when the map has no such point.
  bool Build(vtkRenderWindow* window, double u, double v);

  /// Map -> all views; false (nothing moves) when (u, v) is not on the map.
  bool PickMap(double u, double v);
  /// A 3D point (picked on the wall or on a CT plane) -> its nearest wall point -> all views.
  bool PickSurface(const double p[3]);
  /// A pick in `renderer` at world point p (the viewer's right click): the map's renderer picks
  /// the map, any other the surface.
  bool Pick(vtkRenderer* renderer, const double p[3]);
  /// A click at window pixel (x, y) (origin bottom left): picks the prop under it (vtkCellPicker:
  /// the map image, the wall, a CT plane) in the viewport there, then Pick(). The window must
  /// have been rendered. False: nothing picked, or the point is not on the map / near the wall.
  bool ClickAt(int x, int y);
  /// Unseen patch k (0 = largest); Next/Previous step cyclically from the current one (before
  /// the first step Next goes to 0, Previous to the last). False when there is none.
  bool GoToPatch(int k);
  bool NextPatch();
  bool PreviousPatch();
  int GetNumberOfPatches() const;
  int GetCurrentPatch() const { return this->CurrentPatch; }

  /// Spheres of `radius` mm at the points of `points` (markers).
  static vtkSmartPointer<vtkActor> NewMarkers(vtkPolyData* points, double radius, const double rgb[3]);

  vtkRenderer* GetMapRenderer() const;
  vtkRenderer* GetEndoluminalRenderer() const;
  /// 0 axial, 1 coronal, 2 sagittal.
  vtkRenderer* GetSliceRenderer(int plane) const;
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /// The views as rendered, as a JSON object: picked_map_point, map_marker, surface_point,
  /// camera {position, focal_point, view_up, view_angle}, slices [{name, normal, centre,
  /// camera_focal_point, value_range, centre_value}], map_view {focal_point, parallel_scale,
  /// viewport}, voxel_spacing, patch (null or {index, count, area_mm2, position_3d,
  /// map_xy, camera_position}), patches [the same for each].
  std::string StateJSON() const;

protected:
  vtkTubeMapReadingViews();
  ~vtkTubeMapReadingViews() override;

private:
  vtkTubeMapReadingViews(const vtkTubeMapReadingViews&) = delete;
  void operator=(const vtkTubeMapReadingViews&) = delete;

  // Moves every view to the wall point `s` seen from `camera`, the map marker to the map point
  // of `s`.
  bool MoveTo(const double s[3], const double camera[3]);
  bool RunNavigation(vtkTubeMapMapNavigation* navigation, const double query[3]);
  void UpdateText();

  vtkSmartPointer<vtkPolyData> Map, Wall, Patches, Landmarks3D, LandmarksOnMap;
  vtkSmartPointer<vtkImageData> MapImage, Volume;
  vtkNew<vtkRenderer> MapView, Endoluminal;
  std::array<vtkNew<vtkRenderer>, 3> SliceViews;
  std::array<vtkNew<vtkImageReslice>, 3> Reslices;
  std::array<vtkNew<vtkImageActor>, 3> SliceActors;
  vtkNew<vtkTubeMapMapNavigation> ToSurface, ToMap;
  vtkNew<vtkPolyData> MapQuery, SurfaceQuery, MapMarker, SurfaceMarker;
  vtkNew<vtkTextActor> PatchText;
  vtkNew<vtkCellPicker> Picker;
  double Picked[2];
  bool HasPicked = false;
  int CurrentPatch = -1;
  std::string ErrorMessage;
};

#endif
