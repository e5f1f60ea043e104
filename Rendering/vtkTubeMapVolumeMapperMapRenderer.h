// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapVolumeMapperMapRenderer
 * @brief The map renderer of paper section 5.3 drawn by VTK's own GPU volume mapper
 * (vtkOpenGLGPUVolumeRayCastMapper): each map pixel's ray starts at its camera point C and
 * passes through its wall point X, and a vtkVolumeProperty (colour and opacity transfer
 * functions, shading, ambient / diffuse / specular, interpolation) drives the image exactly as
 * it drives an ordinary volume.
 *
 * Inputs, output and parameters: see vtkTubeMapMapRendererBase. The Isosurface mode uses the
 * mapper's isosurface blend mode (the isovalue is WallValue, or the property's first isosurface
 * value when a property is given: note that VTK's default is one value, 0; a property with
 * none gets WallValue, with a warning), DirectVolume its composite blend mode. The mesh
 * modes (and a missing volume) are rendered by the CPU core, as in vtkTubeMapMapRayCaster.
 *
 * How:
 * 1. On the CPU, the project's rasterizer (tubemapMapRasterizer.h) finds each pixel's triangle
 *    and barycentric weights; C and X are interpolated and the ray C + t d, d = (X - C)/|X - C|,
 *    is clipped to the volume's grid box exactly as in the CPU renderer (samples t_k = k h,
 *    k in [kLo, kHi], t_k <= FarFactor |X - C| + FarOffset). Per pixel, four RGBA32F texels
 *    go into one 2D texture (4 W x H): the first sample in the mapper's 3D texture
 *    coordinates and the number of steps; the step in texture coordinates; the light and view
 *    direction -d in the grid's axis frame (the frame of the mapper's gradient); X in texture
 *    coordinates (for the fallback of pixels whose ray never crosses the wall).
 * 2. The mapper renders the volume into an offscreen window of the tile's size, with an
 *    orthographic camera whose view lies inside the volume's box, so every window pixel gets
 *    one fragment. vtkShaderProperty fragment replacements (VTK 9.2 tags, each applied before
 *    the mapper's own code and keeping the tag):
 *    - //VTK::ComputeRayDirection::Dec: the texture sampler and the other tm_ uniforms, set
 *      on the mapper's shader program from a vtkCommand::UpdateShaderEvent observer;
 *    - //VTK::Terminate::Init (the end of initializeRayCast): g_rayOrigin, g_dataPos,
 *      g_dirStep, g_rayTermination, g_terminatePointMax and, when shading, g_ldir / g_vdir /
 *      g_h are replaced by the pixel's ray; pixels outside the map are discarded;
 *    - //VTK::RenderToImage::Impl (inside the ray-marching loop, after compositing): records
 *      the sample where the wall was crossed (Isosurface: the hit is refined by regula falsi
 *      and, for one isovalue, re-shaded there with the mapper's computeColor) or where the
 *      opacity passed 0.5 (DirectVolume);
 *    - //VTK::ComputeGradient::Dec, with SobelGradient on (the default), shading on and 1D
 *      transfer functions: the CPU renderer's Sobel gradient (27 trilinear texture samples)
 *      takes the place of the mapper's central differences (for lighting and a gradient
 *      opacity alike), by a #define after the mapper's own declaration; otherwise (2D
 *      transfer functions) the mapper's gradient is kept;
 *    - //VTK::Picking::Exit (the start of finalizeRayCast): the fallback of Isosurface pixels
 *      without a crossing (shaded at X with the property's colour and lighting, the gradient
 *      turned to face the camera) and, in a second pass run only for GenerateHitPoints, the
 *      output of the hit parameter (24-bit fixed point) instead of the colour.
 *    Everything else - sampling the 3D texture, the transfer-function tables, opacity
 *    correction for the step, lighting, compositing, early termination - is the
 *    mapper's own code.
 * 3. The colours (RGBA8, premultiplied, composited over Background on the CPU) are read back;
 *    triangle ids come from the rasterizer.
 * The ray texels (64 bytes per pixel) and triangle ids are kept for the next run while the
 * mesh, the volume, the image geometry, the step and the ray length parameters stay the same:
 * editing the property (e.g. its transfer functions, whose MTimes are part of this filter's)
 * only re-renders.
 *
 * Supported VTK: 9.2 (ParaView 5.11's VTK, tested with 9.2.20230111), whose raycasterfs.glsl
 * and vtkVolumeShaderComposer.h provide the tags and variables above. With another VTK
 * version, when the mapper's shader does not build with the replacements (then no
 * UpdateShaderEvent comes), or when the volume exceeds the GPU's 3D texture size (the ray
 * texels address one texture; VTK's partitioned textures are not used), the filter warns
 * (vtkWarningMacro, naming the reason) and renders with the CPU core instead (UsedFallback()
 * is then true). The environment variable TUBEMAP_TEST_BREAK_VOLUME_SHADER (tests only) breaks
 * the shader on purpose to exercise that path.
 *
 * Differences from the CPU reference (vtkTubeMapMapRayCaster), all from the mapper's own
 * code: VTK's Phong specular term is (r.v)^n where the CPU uses (n.l)^n, so the default
 * property uses SpecularPower / 4 (equal to first order at the highlight); the transfer
 * functions are sampled into the mapper's tables; the mapper's isosurface crossings count in
 * either direction (the CPU takes only lumen -> wall; they differ only for cameras inside the
 * wall); compositing stops at the mapper's opacity 1 - 1/255 (EarlyTermination is used by the
 * CPU fallback only); lighting is one-sided (the internal renderer turns VTK's two-sided
 * default off, as the CPU renderer clamps n.l at 0); single precision. The mapper itself would
 * shade an isosurface at the first sample past the crossing (up to one step, 0.4 mm or more,
 * off the wall: 3/255 mean difference on a 2.8 mm grid); the loop replacement refines the hit
 * and calls the mapper's computeColor there instead (one isovalue; with several, the mapper's
 * own shading is kept). Measured on llvmpipe (Testing/Python/test_render_volume_mapper.py
 * states the tolerances): with the Sobel gradient on both, mean absolute difference 0.019/255
 * (flat-tube isosurface), 1.3/255 (DVR), 0.024/255 (bent tube on a rotated grid of short
 * voxels), 0.10/255 on the colon phantom's map (test_map_cli_renderers.py); with central
 * differences on both 0.04/255 (flat tube); hit points within 0.001 mm at the 99th
 * percentile. The Sobel gradient's 27 texture samples cost the mapper 1.1-1.6 x the time per
 * update on llvmpipe (tubemap_volume_mapper_benchmark.py --gradient sobel|central).
 *
 * Results: NumberOfFallbackPixels is counted in the hit pass, i.e. only with
 * GenerateHitPoints (otherwise -1); NumberOfLowOpacityPixels (DirectVolume) always.
 *
 * Requirements and failure modes (vtkErrorMacro, empty output), besides the base class's: no X
 * display (DISPLAY empty: run under xvfb-run), no OpenGL context, a ray of more than 65535
 * samples when hit points are asked for (the hit parameter's encoding).
 */
#ifndef vtkTubeMapVolumeMapperMapRenderer_h
#define vtkTubeMapVolumeMapperMapRenderer_h

#include "tubemapRenderingModule.h"
#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapMapRendererBase.h"

#include <string>

class vtkVolumeProperty;
class vtkTubeMapVolumeMapperInternals;

class TUBEMAPRENDERING_EXPORT vtkTubeMapVolumeMapperMapRenderer : public vtkTubeMapMapRendererBase
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapVolumeMapperMapRenderer, vtkTubeMapMapRendererBase);

  /// The volume property that drives the image. When none is set (default), one is built from
  /// the base class's parameters (SurfaceColor, lighting, WallValue; ColorTransferFunction,
  /// ScalarOpacity, OpacityUnitDistance, ShadeVolume in DirectVolume). A property's colour and
  /// opacity functions also become the base class's ColorTransferFunction and ScalarOpacity
  /// (so the checks and a CPU fallback see the same functions).
  void SetVolumeProperty(vtkVolumeProperty* p);
  vtkVolumeProperty* GetVolumeProperty();

  /// Largest tile width (pixels) and band height (rows) rendered at once; progress is reported
  /// and abort checked after each band. Defaults 2048 and 256.
  vtkTubeMapSetGetClampMacro(TileSize, int, 16, 16384);
  vtkTubeMapSetGetClampMacro(BandRows, int, 1, 16384);

  /// True when the last run fell back to the CPU core (another VTK version, or the shader did
  /// not build); the warning names the reason.
  vtkGetMacro(UsedFallback, bool);

  /// The OpenGL renderer and version of the last run.
  const char* GetOpenGLRenderer() { return this->OpenGLRenderer.c_str(); }

  /// Seconds of the last run spent in the mapper's renders (included in LastRenderSeconds).
  vtkGetMacro(LastGPUSeconds, double);

  /// The VTK version whose shader template the replacements were written for ("9.2").
  static const char* GetSupportedVTKVersion() { return "9.2"; }

  /// Releases the offscreen window and its OpenGL resources.
  void ReleaseGraphicsResources();

  vtkMTimeType GetMTime() override;

protected:
  vtkTubeMapVolumeMapperMapRenderer();
  ~vtkTubeMapVolumeMapperMapRenderer() override;

  // Gives the user property's transfer functions to the base class (its checks and the CPU
  // fallback use them), then renders.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ShareTransferFunctions();

#ifndef __VTK_WRAP__
  bool RenderImage(const tubemap::MapRayCaster& caster, const tubemap::MapVolume* volume,
    std::uint8_t* rgba, float* hits, std::int32_t* triangleIds,
    tubemap::MapRenderStats& stats) override;
#endif

private:
  bool CPUFallback(const tubemap::MapRayCaster& caster, std::uint8_t* rgba, float* hits,
    std::int32_t* triangleIds, tubemap::MapRenderStats& stats, const std::string& why);

  int TileSize = 2048;
  int BandRows = 256;
  bool UsedFallback = false;
  std::string OpenGLRenderer;
  double LastGPUSeconds = 0.0;
  vtkVolumeProperty* UserProperty = nullptr;
  vtkTubeMapVolumeMapperInternals* Internals = nullptr;
};

#endif
