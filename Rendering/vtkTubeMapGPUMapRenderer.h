// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapGPUMapRenderer
 * @brief The map renderer of paper section 5.3 on the GPU (OpenGL 3.2 core, GLSL 1.50): the
 * same rays, threshold, refinement and shading as vtkTubeMapMapRayCaster, so the two give the
 * same image.
 *
 * Inputs, output and parameters: see vtkTubeMapMapRendererBase (port 0 the flattened mesh with
 * Position3D and CameraPosition, optional port 1 the CT volume; output an RGBA image in map mm).
 * The Isosurface and DirectVolume modes run on the GPU; the mesh modes (and a missing volume)
 * are rendered by the CPU core, as in vtkTubeMapMapRayCaster.
 *
 * How (and why this design): the filter owns an offscreen vtkRenderWindow and uses VTK's OpenGL
 * classes directly (vtkTextureObject, vtkOpenGLFramebufferObject, vtkOpenGLVertexArrayObject,
 * vtkOpenGLBufferObject, vtkOpenGLShaderCache, vtkOpenGLQuadHelper):
 * 1. the flattened mesh is drawn orthographically into two RGBA32F textures holding, per pixel,
 *    the interpolated ray origin C (with the triangle id in alpha) and ray target X (alpha = 1
 *    inside the map); pixel (i, j) of the texture is the output pixel (i, j): its centre is the
 *    map point Origin + Spacing (i, j), exactly as in the CPU renderer;
 * 2. a full-screen pass marches each pixel's ray through the volume (an R32F 3D texture read with
 *    texelFetch and interpolated in the shader with the CPU's trilinear formula, clamped the same
 *    way), at the CPU's sample positions t_k = k h, finds the first crossing of WallValue,
 *    refines it with the same regula falsi, and shades it with the same central-difference normal
 *    and Phong terms (or composites front to back with the CPU's 4096-entry transfer-function
 *    tables, uploaded as textures);
 * 3. the colours (RGBA8) and the hit points and status (RGBA32F) are read back.
 * VTK's vtkOpenGLGPUVolumeRayCastMapper was not used: its rays come from the camera and the
 * volume's bounding box, and replacing them means replacing several of its internal shader
 * tags, whose text differs between VTK 9.1 and 9.2; it also clips, jitters and samples with its
 * own step and hardware-filtered lookups, which would make exact agreement with the CPU renderer
 * much harder. The direct approach uses only API present in VTK 9.1 and 9.2, runs on Mesa's
 * llvmpipe (OpenGL 4.5 core) under xvfb-run and on real GPUs.
 * Large images are rendered in tiles of at most TileSize pixels (default 2048, and at most the
 * GPU's texture size); progress is reported and abort is checked between bands of 128 rows.
 * Differences from the CPU image: single instead of double precision along the ray (hit points
 * agree to about 1e-3 mm), and the GPU rasterizer's own tie rule for pixel centres exactly on the
 * map's outer boundary (inside, both cover every pixel centre exactly once).
 *
 * Requirements and failure modes (vtkErrorMacro, empty output), besides the base class's: no X
 * display (the DISPLAY variable is empty: run under xvfb-run), no OpenGL 3.2 context, a volume
 * larger than the GPU's 3D texture size, a map with 2^24 triangles or more (ids are stored in a
 * float), shader compilation failure (the driver's log is printed).
 */
#ifndef vtkTubeMapGPUMapRenderer_h
#define vtkTubeMapGPUMapRenderer_h

#include "tubemapRenderingModule.h"
#include "vtkTubeMapMapRendererBase.h"

#include <string>

class vtkRenderWindow;

class TUBEMAPRENDERING_EXPORT vtkTubeMapGPUMapRenderer : public vtkTubeMapMapRendererBase
{
public:
  static vtkTubeMapGPUMapRenderer* New();
  vtkTypeMacro(vtkTubeMapGPUMapRenderer, vtkTubeMapMapRendererBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Largest tile (pixels per side) rendered at once; default 2048.
  vtkSetClampMacro(TileSize, int, 64, 16384);
  vtkGetMacro(TileSize, int);

  /// The OpenGL renderer and version of the last run (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const char* GetOpenGLRenderer() { return this->OpenGLRenderer.c_str(); }

  /// Seconds of the last run spent uploading the volume (included in LastRenderSeconds).
  vtkGetMacro(LastUploadSeconds, double);

  /// Releases the offscreen window and its OpenGL resources.
  void ReleaseGraphicsResources();

protected:
  vtkTubeMapGPUMapRenderer();
  ~vtkTubeMapGPUMapRenderer() override;

#ifndef __VTK_WRAP__
  bool RenderImage(const tubemap::MapRayCaster& caster, const tubemap::MapVolume* volume,
    std::uint8_t* rgba, float* hits, std::int32_t* triangleIds,
    tubemap::MapRenderStats& stats) override;
#endif

private:
  vtkTubeMapGPUMapRenderer(const vtkTubeMapGPUMapRenderer&) = delete;
  void operator=(const vtkTubeMapGPUMapRenderer&) = delete;

  int TileSize = 2048;
  std::string OpenGLRenderer;
  double LastUploadSeconds = 0.0;
  vtkRenderWindow* Window = nullptr;
};

#endif
