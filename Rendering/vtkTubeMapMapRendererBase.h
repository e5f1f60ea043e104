// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMapRendererBase
 * @brief Parameters, inputs and output shared by the map renderers (paper section 5.3):
 * vtkTubeMapMapRayCaster (CPU) and vtkTubeMapVolumeMapperMapRenderer (GPU: VTK's volume mapper).
 *
 * Inputs:
 * - port 0, vtkPolyData: the flattened map, points (u, v, 0) in mm, triangles only. Point data:
 *   Position3D (3 components: the point's original 3D wall position, patient mm) and
 *   CameraPosition (3 components: its skeleton point, the ray origin).
 * - port 1 (optional), vtkImageData: the CT volume, one-component point scalars in HU, with
 *   origin, spacing and direction matrix (world = origin + D * (ijk .* spacing)). float, short and
 *   unsigned short scalars are sampled in place; other types are converted to float. When no
 *   volume is connected, the renderers draw the mesh (Mode MeshShading, or MeshCurvature when
 *   that mode is chosen).
 *
 * Output: vtkImageData, Width x Height x 1, origin (u0, v0, 0) and spacing (s, s, 1) in map mm,
 * so it overlays the flattened mesh. Point data: "RGBA" (unsigned char, 4 components, the active
 * scalars; alpha 255 inside the map, (0, 0, 0, 0) outside), and optionally "HitPoint" (float, 3
 * components, the 3D point the pixel shows, NaN outside; GenerateHitPoints) and "TriangleId"
 * (int, the map triangle of the pixel, -1 outside; GenerateTriangleIds).
 *
 * Parameters (defaults; see tubemapMapRayCaster.h in the core for the exact definitions):
 * - Mode: Isosurface (0, default), DirectVolume (1), MeshShading (2), MeshCurvature (3).
 * - WallValue (-500 HU): the lumen / wall threshold of the Isosurface mode.
 * - MmPerPixel (0 = automatic), LongerSidePixels (2048: the image size along the map's longer
 *   side when automatic), MarginPixels (2).
 * - Supersampling (1): rays per pixel side, 1..4; each pixel is the coverage-weighted mean of
 *   Supersampling^2 rays (anti-aliased outline and shading; Supersampling^2 the cost). The CPU
 *   ray caster only: the GPU renderer refuses values above 1 with an error.
 * - StepFactor (0.5: the ray step in units of the smallest voxel spacing, in (0, 0.5]),
 *   RefineSteps (3), FarFactor (1.5) and FarOffset (10 mm: rays end at FarFactor |X - C| +
 *   FarOffset).
 * - Lighting (Phong, light at the camera): Ambient (0.15), Diffuse (0.75), Specular (0.25),
 *   SpecularPower (24); SurfaceColor (0.93, 0.66, 0.58).
 * - DirectVolume: ColorTransferFunction (vtkColorTransferFunction, HU -> rgb) and ScalarOpacity
 *   (vtkPiecewiseFunction, HU -> alpha per OpacityUnitDistance mm, default 1), both sampled at
 *   their nodes (VTK's own interpolation between nodes is linear, as here); ShadeVolume (on);
 *   EarlyTermination (0.99); Background (0, 0, 0).
 * - MeshCurvature: CurvatureRange (0 = automatic, 1/mm).
 * - MaxOutsideFraction (0.01): the fraction of Position3D points that may lie outside the
 *   volume before it is refused as not enclosing the surface.
 *
 * Results of the last run: NumberOfMapPixels, NumberOfFallbackPixels (isosurface pixels without a
 * crossing, shaded at X), NumberOfLowOpacityPixels (DVR), LastRenderSeconds.
 *
 * Failure modes (vtkErrorMacro, empty output): an empty mesh, a mesh without the Position3D or
 * CameraPosition array (or with one of the wrong size or component count), polygons other than
 * triangles, a volume without point scalars or with several components, a volume that does not
 * enclose the surface (more than MaxOutsideFraction of the Position3D points outside its
 * bounds), DirectVolume without transfer functions, invalid parameters; the message names the
 * problem.
 */
#ifndef vtkTubeMapMapRendererBase_h
#define vtkTubeMapMapRendererBase_h

#include "tubemapRenderingModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkImageAlgorithm.h>
#include <vtkSmartPointer.h>

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkImageData;
class vtkPolyData;

#ifndef __VTK_WRAP__
#include <cstdint>
#include <memory>
namespace tubemap
{
class MapRayCaster;
class MapVolume;
struct MapRenderStats;
}
#endif

class TUBEMAPRENDERING_EXPORT vtkTubeMapMapRendererBase : public vtkImageAlgorithm
{
public:
  vtkTubeMapDeclareAbstractMacro(vtkTubeMapMapRendererBase, vtkImageAlgorithm);

  enum Modes { Isosurface = 0, DirectVolume = 1, MeshShading = 2, MeshCurvature = 3 };

  /// The volume (port 1).
  void SetVolumeData(vtkImageData* volume);
  void SetVolumeConnection(vtkAlgorithmOutput* output);

  vtkTubeMapSetGetClampMacro(Mode, int, Isosurface, MeshCurvature);
  void SetModeToIsosurface() { this->SetMode(Isosurface); }
  void SetModeToDirectVolume() { this->SetMode(DirectVolume); }
  void SetModeToMeshShading() { this->SetMode(MeshShading); }
  void SetModeToMeshCurvature() { this->SetMode(MeshCurvature); }

  vtkTubeMapSetGetMacro(WallValue, double);
  vtkTubeMapSetGetClampMacro(MmPerPixel, double, 0.0, 1e6);
  vtkTubeMapSetGetClampMacro(LongerSidePixels, int, 2, 32768);
  vtkTubeMapSetGetClampMacro(Supersampling, int, 1, 4);
  vtkTubeMapSetGetClampMacro(MarginPixels, int, 0, 4096);
  vtkTubeMapSetGetClampMacro(StepFactor, double, 0.01, 0.5);
  vtkTubeMapSetGetClampMacro(RefineSteps, int, 0, 16);
  vtkTubeMapSetGetClampMacro(FarFactor, double, 0.0, 100.0);
  vtkTubeMapSetGetClampMacro(FarOffset, double, 0.0, 1e4);

  vtkTubeMapSetGetClampMacro(Ambient, double, 0.0, 10.0);
  vtkTubeMapSetGetClampMacro(Diffuse, double, 0.0, 10.0);
  vtkTubeMapSetGetClampMacro(Specular, double, 0.0, 10.0);
  vtkTubeMapSetGetClampMacro(SpecularPower, double, 0.0, 1000.0);
  vtkTubeMapSetGetVector3Macro(SurfaceColor, double);
  vtkTubeMapSetGetVector3Macro(Background, double);

  void SetColorTransferFunction(vtkColorTransferFunction* f);
  vtkColorTransferFunction* GetColorTransferFunction();
  void SetScalarOpacity(vtkPiecewiseFunction* f);
  vtkPiecewiseFunction* GetScalarOpacity();
  vtkTubeMapSetGetClampMacro(OpacityUnitDistance, double, 1e-6, 1e6);
  vtkTubeMapSetGetBooleanMacro(ShadeVolume);
  vtkTubeMapSetGetClampMacro(EarlyTermination, double, 0.01, 1.0);
  // Shading gradient: a Sobel gradient (on, default: smooth shading of a smooth wall) or central
  // differences (off: VTK's volume mapper's own, cheaper on the GPU). The volume-mapper renderer
  // replaces the mapper's gradient by the same Sobel gradient when shading with 1D transfer
  // functions; with 2D ones it keeps the mapper's central differences.
  vtkTubeMapSetGetBooleanMacro(SobelGradient);
  vtkTubeMapSetGetClampMacro(CurvatureRange, double, 0.0, 1e6);
  vtkTubeMapSetGetClampMacro(MaxOutsideFraction, double, 0.0, 1.0);

  vtkTubeMapSetGetBooleanMacro(GenerateHitPoints);
  vtkTubeMapSetGetBooleanMacro(GenerateTriangleIds);

  vtkGetMacro(NumberOfMapPixels, vtkIdType);
  vtkGetMacro(NumberOfFallbackPixels, vtkIdType);
  vtkGetMacro(NumberOfLowOpacityPixels, vtkIdType);
  vtkGetMacro(LastRenderSeconds, double);

  vtkMTimeType GetMTime() override;

protected:
  vtkTubeMapMapRendererBase();
  ~vtkTubeMapMapRendererBase() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

#ifndef __VTK_WRAP__
  /// Renders every row of the caster's image. rgba: Width*Height*4 bytes; hits and triangleIds
  /// may be null. Returns false after reporting an error. Subclasses implement it.
  virtual bool RenderImage(const tubemap::MapRayCaster& caster, const tubemap::MapVolume* volume,
    std::uint8_t* rgba, float* hits, std::int32_t* triangleIds, tubemap::MapRenderStats& stats) = 0;
#endif

  int Mode = Isosurface;
  double WallValue = -500.0;
  double MmPerPixel = 0.0;
  int LongerSidePixels = 2048;
  int Supersampling = 1;
  int MarginPixels = 2;
  double StepFactor = 0.5;
  int RefineSteps = 3;
  double FarFactor = 1.5;
  double FarOffset = 10.0;
  double Ambient = 0.15;
  double Diffuse = 0.75;
  double Specular = 0.25;
  double SpecularPower = 24.0;
  double SurfaceColor[3] = { 0.93, 0.66, 0.58 };
  double Background[3] = { 0.0, 0.0, 0.0 };
  double OpacityUnitDistance = 1.0;
  bool ShadeVolume = true;
  double EarlyTermination = 0.99;
  bool SobelGradient = true;
  double CurvatureRange = 0.0;
  double MaxOutsideFraction = 0.01;
  bool GenerateHitPoints = false;
  bool GenerateTriangleIds = false;

  vtkIdType NumberOfMapPixels = 0;
  vtkIdType NumberOfFallbackPixels = 0;
  vtkIdType NumberOfLowOpacityPixels = 0;
  double LastRenderSeconds = 0.0;

private:
  // Deleted here, so for every subclass too.
  vtkTubeMapMapRendererBase(const vtkTubeMapMapRendererBase&) = delete;
  void operator=(const vtkTubeMapMapRendererBase&) = delete;

  vtkSmartPointer<vtkColorTransferFunction> ColorTransferFunction;
  vtkSmartPointer<vtkPiecewiseFunction> ScalarOpacity;
};

#endif
