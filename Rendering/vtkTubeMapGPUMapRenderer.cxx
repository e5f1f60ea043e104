// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapGPUMapRenderer.h"

#include "tubemapMapRayCaster.h"
#include "vtkTubeMapOpenGLContext.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkRenderWindow.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTubeMapGPUMapRenderer);

namespace
{
// Pass 1: the flattened mesh into per-pixel ray origin C (alpha: triangle id) and ray target X
// (alpha: 1 inside the map). Positions are relative to the volume origin (float precision).
const char* MeshVS = R"(//VTK::System::Dec
in vec2 uv;
in vec3 camPos;
in vec3 wallPos;
uniform vec4 uvToNdc;
out vec3 camVS;
out vec3 wallVS;
void main()
{
  camVS = camPos;
  wallVS = wallPos;
  gl_Position = vec4(uv * uvToNdc.xy + uvToNdc.zw, 0.0, 1.0);
}
)";

const char* MeshFS = R"(//VTK::System::Dec
in vec3 camVS;
in vec3 wallVS;
//VTK::Output::Dec
void main()
{
  gl_FragData[0] = vec4(camVS, float(gl_PrimitiveID));
  gl_FragData[1] = vec4(wallVS, 1.0);
}
)";

// Pass 2: one ray per pixel; the same arithmetic as tubemap::MapRayCaster::CastRow.
const char* RayFS = R"(//VTK::System::Dec
in vec2 texCoord; // from vtkOpenGLQuadHelper's vertex shader; referenced so it stays linked
uniform sampler2D camTex;
uniform sampler2D wallTex;
uniform sampler3D volTex;
uniform sampler2D colorLut;
uniform sampler2D opacityLut;
uniform ivec3 dims;
uniform mat3 indexFromWorld;
uniform float stepMm;
uniform float wallValue;
uniform float farFactor;
uniform float farOffset;
uniform int refineSteps;
uniform int mode;
uniform vec3 surfaceColor;
uniform vec3 background;
uniform vec4 lighting;
uniform vec2 colorRange;
uniform vec2 opacityRange;
uniform int lutSize;
uniform int shadeVolume;
uniform float earlyTermination;
//VTK::Output::Dec

float sampleVolume(vec3 q)
{
  vec3 hi = vec3(dims - ivec3(1));
  q = clamp(q, vec3(0.0), hi);
  ivec3 i = min(ivec3(q), dims - ivec3(2));
  vec3 f = q - vec3(i);
  float p000 = texelFetch(volTex, i, 0).r;
  float p100 = texelFetch(volTex, i + ivec3(1, 0, 0), 0).r;
  float p010 = texelFetch(volTex, i + ivec3(0, 1, 0), 0).r;
  float p110 = texelFetch(volTex, i + ivec3(1, 1, 0), 0).r;
  float p001 = texelFetch(volTex, i + ivec3(0, 0, 1), 0).r;
  float p101 = texelFetch(volTex, i + ivec3(1, 0, 1), 0).r;
  float p011 = texelFetch(volTex, i + ivec3(0, 1, 1), 0).r;
  float p111 = texelFetch(volTex, i + ivec3(1, 1, 1), 0).r;
  float c00 = p000 + f.x * (p100 - p000);
  float c10 = p010 + f.x * (p110 - p010);
  float c01 = p001 + f.x * (p101 - p001);
  float c11 = p011 + f.x * (p111 - p011);
  float c0 = c00 + f.y * (c10 - c00);
  float c1 = c01 + f.y * (c11 - c01);
  return c0 + f.z * (c1 - c0);
}

vec3 worldGradient(vec3 q)
{
  vec3 g = 0.5 * vec3(
    sampleVolume(q + vec3(1.0, 0.0, 0.0)) - sampleVolume(q - vec3(1.0, 0.0, 0.0)),
    sampleVolume(q + vec3(0.0, 1.0, 0.0)) - sampleVolume(q - vec3(0.0, 1.0, 0.0)),
    sampleVolume(q + vec3(0.0, 0.0, 1.0)) - sampleVolume(q - vec3(0.0, 0.0, 1.0)));
  return transpose(indexFromWorld) * g;
}

vec3 phong(vec3 color, float ndotl)
{
  ndotl = max(ndotl, 0.0);
  float spec = lighting.z * (ndotl > 0.0 ? pow(ndotl, lighting.w) : 0.0);
  return color * (lighting.x + lighting.y * ndotl) + vec3(spec);
}

vec4 lookup(sampler2D table, vec2 range, float x)
{
  float t = range.y > range.x ? (x - range.x) / (range.y - range.x) : 0.0;
  t = clamp(t, 0.0, 1.0);
  float pos = t * float(lutSize - 1);
  int i = min(int(pos), lutSize - 2);
  float f = pos - float(i);
  vec4 a = texelFetch(table, ivec2(i, 0), 0);
  vec4 b = texelFetch(table, ivec2(i + 1, 0), 0);
  return a + f * (b - a);
}

void main()
{
  ivec2 pix = ivec2(gl_FragCoord.xy);
  if (texCoord.x < -1.0)
    discard;
  vec4 xw = texelFetch(wallTex, pix, 0);
  if (xw.w == 0.0)
  {
    gl_FragData[0] = vec4(0.0);
    gl_FragData[1] = vec4(0.0);
    return;
  }
  vec3 C = texelFetch(camTex, pix, 0).xyz;
  vec3 X = xw.xyz;
  vec3 D = X - C;
  float L = length(D);
  if (!(L > 1e-9))
  {
    gl_FragData[0] = vec4(clamp(phong(surfaceColor, 1.0), 0.0, 1.0), 1.0);
    gl_FragData[1] = vec4(X, 2.0);
    return;
  }
  vec3 d = D / L;
  vec3 q0 = indexFromWorld * C;
  vec3 dq = (indexFromWorld * d) * stepMm;
  float tEnd = farFactor * L + farOffset;
  float kLo = 0.0;
  float kHi = floor(tEnd / stepMm);
  for (int ax = 0; ax < 3; ++ax)
  {
    float hiIdx = float(dims[ax] - 1);
    if (dq[ax] == 0.0)
    {
      if (q0[ax] < 0.0 || q0[ax] > hiIdx)
        kHi = -1.0;
      continue;
    }
    float k0 = (0.0 - q0[ax]) / dq[ax];
    float k1 = (hiIdx - q0[ax]) / dq[ax];
    if (k0 > k1)
    {
      float tmp = k0;
      k0 = k1;
      k1 = tmp;
    }
    kLo = max(kLo, ceil(k0));
    kHi = min(kHi, floor(k1));
  }
  vec3 l = -d;

  if (mode == 0)
  {
    bool found = false;
    float tHit = 0.0;
    if (kLo <= kHi)
    {
      int k0 = int(kLo);
      int k1 = int(kHi);
      bool havePrev = false;
      float fprev = 0.0;
      for (int k = k0; k <= k1; ++k)
      {
        float kk = float(k);
        float f = sampleVolume(q0 + kk * dq);
        if (havePrev && f >= wallValue && fprev < wallValue)
        {
          float ta = (kk - 1.0) * stepMm;
          float tb = kk * stepMm;
          float fa = fprev;
          float fb = f;
          float t = ta + (wallValue - fa) / (fb - fa) * (tb - ta);
          for (int it = 0; it < refineSteps; ++it)
          {
            float ft = sampleVolume(q0 + (t / stepMm) * dq);
            if (ft < wallValue)
            {
              ta = t;
              fa = ft;
            }
            else
            {
              tb = t;
              fb = ft;
            }
            if (!(fb > fa))
              break;
            t = ta + (wallValue - fa) / (fb - fa) * (tb - ta);
          }
          tHit = t;
          found = true;
          break;
        }
        fprev = f;
        havePrev = true;
      }
    }
    vec3 n = l;
    vec3 hitPoint = X;
    float status = 2.0;
    if (found)
    {
      vec3 g = worldGradient(q0 + (tHit / stepMm) * dq);
      float gl = length(g);
      if (gl > 0.0)
        n = -g / gl;
      hitPoint = C + tHit * d;
      status = 1.0;
    }
    else
    {
      vec3 qx = q0 + (L / stepMm) * dq;
      vec3 hi = vec3(dims - ivec3(1));
      if (all(greaterThanEqual(qx, vec3(0.0))) && all(lessThanEqual(qx, hi)))
      {
        vec3 g = worldGradient(qx);
        float gl = length(g);
        if (gl > 0.0)
        {
          n = -g / gl;
          if (dot(n, l) < 0.0)
            n = -n;
        }
      }
    }
    gl_FragData[0] = vec4(clamp(phong(surfaceColor, dot(n, l)), 0.0, 1.0), 1.0);
    gl_FragData[1] = vec4(hitPoint, status);
    return;
  }

  // Direct volume rendering, front to back.
  vec3 acc = vec3(0.0);
  float A = 0.0;
  float tHalf = -1.0;
  if (kLo <= kHi)
  {
    int k0 = int(kLo);
    int k1 = int(kHi);
    for (int k = k0; k <= k1; ++k)
    {
      float kk = float(k);
      vec3 q = q0 + kk * dq;
      float f = sampleVolume(q);
      float alpha = lookup(opacityLut, opacityRange, f).a;
      if (!(alpha > 0.0))
        continue;
      vec3 rgb = lookup(colorLut, colorRange, f).rgb;
      if (shadeVolume != 0)
      {
        vec3 g = worldGradient(q);
        float gl = length(g);
        rgb = gl > 0.0 ? phong(rgb, -dot(g, l) / gl) : rgb * (lighting.x + lighting.y);
      }
      float w = (1.0 - A) * alpha;
      acc += w * rgb;
      A += w;
      if (tHalf < 0.0 && A >= 0.5)
        tHalf = kk * stepMm;
      if (A >= earlyTermination)
        break;
    }
  }
  gl_FragData[0] = vec4(clamp(acc + (1.0 - A) * background, 0.0, 1.0), 1.0);
  gl_FragData[1] = vec4(tHalf >= 0.0 ? C + tHalf * d : X, A < 0.5 ? 3.0 : 4.0);
}
)";

// Draw into colour attachments 0 and 1 of the bound framebuffer. Why glDrawBuffers directly:
// vtkOpenGLFramebufferObject::ActivateDrawBuffers goes through vtkOpenGLState's cache, which
// (seen with VTK 9.2) skips the call for the second of two framebuffers set up one after the
// other, so the second one drew into attachment 0 only. The call sets exactly the buffers VTK's
// cache believes active (ActivateDrawBuffers(2) was called on both), so the cache stays right.
void DrawIntoAttachments01(vtkOpenGLFramebufferObject* fbo)
{
  fbo->ActivateDrawBuffers(2);
  const GLenum buffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
  glDrawBuffers(2, buffers);
}

// Releases what was created in one run, whatever way it ends.
struct GLResources
{
  vtkOpenGLRenderWindow* Context = nullptr;
  std::vector<vtkSmartPointer<vtkTextureObject>> Textures;
  std::vector<vtkSmartPointer<vtkOpenGLFramebufferObject>> Framebuffers;
  std::vector<vtkSmartPointer<vtkOpenGLBufferObject>> Buffers;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;

  vtkTextureObject* NewTexture()
  {
    auto t = vtkSmartPointer<vtkTextureObject>::New();
    t->SetContext(this->Context);
    t->SetMinificationFilter(vtkTextureObject::Nearest);
    t->SetMagnificationFilter(vtkTextureObject::Nearest);
    t->SetWrapS(vtkTextureObject::ClampToEdge);
    t->SetWrapT(vtkTextureObject::ClampToEdge);
    t->SetWrapR(vtkTextureObject::ClampToEdge);
    this->Textures.push_back(t);
    return t;
  }
  vtkOpenGLFramebufferObject* NewFramebuffer()
  {
    auto f = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    f->SetContext(this->Context);
    this->Framebuffers.push_back(f);
    return f;
  }
  vtkOpenGLBufferObject* NewBuffer()
  {
    auto b = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Buffers.push_back(b);
    return b;
  }
  ~GLResources()
  {
    if (!this->Context)
    {
      return;
    }
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources(this->Context);
    }
    if (this->VAO)
    {
      this->VAO->ReleaseGraphicsResources();
    }
    for (auto& b : this->Buffers)
    {
      b->ReleaseGraphicsResources();
    }
    for (auto& f : this->Framebuffers)
    {
      f->ReleaseGraphicsResources(this->Context);
    }
    for (auto& t : this->Textures)
    {
      t->ReleaseGraphicsResources(this->Context);
    }
  }
};
}

vtkTubeMapGPUMapRenderer::vtkTubeMapGPUMapRenderer() = default;

vtkTubeMapGPUMapRenderer::~vtkTubeMapGPUMapRenderer()
{
  this->ReleaseGraphicsResources();
}

void vtkTubeMapGPUMapRenderer::ReleaseGraphicsResources()
{
  if (this->Window)
  {
    this->Window->Finalize();
    this->Window->Delete();
    this->Window = nullptr;
  }
}

bool vtkTubeMapGPUMapRenderer::RenderImage(const tubemap::MapRayCaster& caster,
  const tubemap::MapVolume* volume, std::uint8_t* rgba, float* hits, std::int32_t* triangleIds,
  tubemap::MapRenderStats& stats)
{
  using Clock = std::chrono::steady_clock;
  this->LastUploadSeconds = 0.0;
  const tubemap::MapRenderOptions& o = caster.Options();
  if (o.Supersampling > 1)
  {
    vtkErrorMacro(<< "Supersampling " << o.Supersampling
                  << " is not supported by this renderer (the CPU ray caster, "
                     "vtkTubeMapMapRayCaster, supersamples); set it to 1");
    return false;
  }
  if (!volume || (o.Mode != tubemap::MapRenderMode::Isosurface &&
                   o.Mode != tubemap::MapRenderMode::DirectVolume))
  {
    // The mesh modes have no rays: the CPU core renders them.
    stats = caster.Render(rgba, hits, triangleIds, 0);
    return true;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    vtkErrorMacro(<< "no X display for the OpenGL context (DISPLAY is empty); run under xvfb-run "
                     "or use vtkTubeMapMapRayCaster");
    return false;
  }
  const tubemap::TriMesh& map = caster.Map();
  if (map.Triangles.size() >= (std::size_t(1) << 24))
  {
    vtkErrorMacro(<< "the map has " << map.Triangles.size()
                  << " triangles; the GPU renderer handles fewer than 2^24");
    return false;
  }

  if (!this->Window)
  {
    this->Window = vtkRenderWindow::New();
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(16, 16);
    this->Window->SetMultiSamples(0);
  }
  std::string contextError;
  vtkOpenGLRenderWindow* ctx =
    tubemap::MakeMapContextCurrent(this->Window, this->OpenGLRenderer, contextError);
  if (!ctx)
  {
    vtkErrorMacro(<< contextError);
    return false;
  }
  vtkOpenGLState* state = ctx->GetState();
  const std::array<int, 3>& dims = volume->Dimensions();
  const int max3D = vtkTextureObject::GetMaximumTextureSize3D(ctx);
  if (max3D > 0 && (dims[0] > max3D || dims[1] > max3D || dims[2] > max3D))
  {
    vtkErrorMacro(<< "the volume (" << dims[0] << " x " << dims[1] << " x " << dims[2]
                  << ") exceeds the GPU's 3D texture size " << max3D);
    return false;
  }
  const int max2D = vtkTextureObject::GetMaximumTextureSize(ctx);
  const tubemap::MapImageGeometry& g = caster.Geometry();
  const int tile = std::max(64, std::min(this->TileSize, max2D > 0 ? max2D : 2048));
  const int tw = std::min(g.Width, tile), th = std::min(g.Height, tile);

  GLResources res;
  res.Context = ctx;
  state->PushFramebufferBindings();
  bool ok = true;
  try
  {
    // The volume as an R32F 3D texture (converted when it is not float).
    const auto t0 = Clock::now();
    vtkTextureObject* volTex = res.NewTexture();
    {
      std::vector<float> converted;
      const void* data = volume->Data();
      if (volume->Type() != tubemap::MapVoxelType::Float32)
      {
        converted.resize(static_cast<std::size_t>(volume->NumberOfVoxels()));
        for (tubemap::Index k = 0, id = 0; k < dims[2]; ++k)
          for (tubemap::Index j = 0; j < dims[1]; ++j)
            for (tubemap::Index i = 0; i < dims[0]; ++i, ++id)
              converted[static_cast<std::size_t>(id)] = static_cast<float>(volume->Value(i, j, k));
        data = converted.data();
      }
      state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      if (!volTex->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, const_cast<void*>(data)))
      {
        throw tubemap::Error("could not upload the volume as a 3D texture (out of GPU memory?)");
      }
    }
    glFinish();
    this->LastUploadSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

    // Transfer-function tables (the CPU's, step-corrected opacity included).
    vtkTextureObject* colorLut = res.NewTexture();
    vtkTextureObject* opacityLut = res.NewTexture();
    const bool dvr = o.Mode == tubemap::MapRenderMode::DirectVolume;
    std::vector<float> dummy(8, 0.0f);
    const tubemap::rendering::TransferTable& ct = caster.ColorTable();
    const tubemap::rendering::TransferTable& ot = caster.OpacityTable();
    colorLut->Create2DFromRaw(dvr ? ct.Size : 2, 1, 4, VTK_FLOAT,
      dvr ? const_cast<float*>(ct.RGBA.data()) : dummy.data());
    opacityLut->Create2DFromRaw(dvr ? ot.Size : 2, 1, 4, VTK_FLOAT,
      dvr ? const_cast<float*>(ot.RGBA.data()) : dummy.data());

    // Per-tile targets.
    vtkTextureObject* camTex = res.NewTexture();
    vtkTextureObject* wallTex = res.NewTexture();
    vtkTextureObject* colorTex = res.NewTexture();
    vtkTextureObject* hitTex = res.NewTexture();
    camTex->Create2D(tw, th, 4, VTK_FLOAT, false);
    wallTex->Create2D(tw, th, 4, VTK_FLOAT, false);
    colorTex->Create2D(tw, th, 4, VTK_UNSIGNED_CHAR, false);
    hitTex->Create2D(tw, th, 4, VTK_FLOAT, false);
    vtkOpenGLFramebufferObject* meshFbo = res.NewFramebuffer();
    vtkOpenGLFramebufferObject* rayFbo = res.NewFramebuffer();
    meshFbo->Bind();
    meshFbo->AddColorAttachment(0, camTex);
    meshFbo->AddColorAttachment(1, wallTex);
    meshFbo->ActivateDrawBuffers(2);
    if (meshFbo->CheckFrameBufferStatus(GL_FRAMEBUFFER) == 0)
    {
      throw tubemap::Error("the GPU cannot render into float textures (framebuffer incomplete)");
    }
    rayFbo->Bind();
    rayFbo->AddColorAttachment(0, colorTex);
    rayFbo->AddColorAttachment(1, hitTex);
    rayFbo->ActivateDrawBuffers(2);
    if (rayFbo->CheckFrameBufferStatus(GL_FRAMEBUFFER) == 0)
    {
      throw tubemap::Error("the GPU cannot render the ray-cast targets (framebuffer incomplete)");
    }

    // The mesh: positions relative to the volume origin, so floats keep their precision.
    const tubemap::Vec3& vo = volume->Origin();
    const tubemap::Polyline3& X = caster.Positions();
    const tubemap::Polyline3& C = caster.Cameras();
    std::vector<float> vertices(map.Points.size() * 8);
    for (std::size_t i = 0; i < map.Points.size(); ++i)
    {
      const tubemap::Vec2 px = g.ToPixel(map.Points[i].head<2>()); // pixel units: exact scale
      float* v = &vertices[i * 8];
      v[0] = static_cast<float>(px[0]);
      v[1] = static_cast<float>(px[1]);
      for (int c = 0; c < 3; ++c)
      {
        v[2 + c] = static_cast<float>(C[i][c] - vo[c]);
        v[5 + c] = static_cast<float>(X[i][c] - vo[c]);
      }
    }
    std::vector<unsigned int> indices;
    indices.reserve(map.Triangles.size() * 3);
    for (const tubemap::Triangle& t : map.Triangles)
    {
      for (tubemap::Index v : t)
      {
        indices.push_back(static_cast<unsigned int>(v));
      }
    }
    vtkShaderProgram* meshProgram = ctx->GetShaderCache()->ReadyShaderProgram(MeshVS, MeshFS, "");
    if (!meshProgram)
    {
      throw tubemap::Error("the map mesh shader did not compile (see the log above)");
    }
    vtkOpenGLBufferObject* vbo = res.NewBuffer();
    vtkOpenGLBufferObject* ibo = res.NewBuffer();
    res.VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    res.VAO->Bind();
    if (!vbo->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer) ||
      !ibo->Upload(indices, vtkOpenGLBufferObject::ElementArrayBuffer))
    {
      throw tubemap::Error("could not upload the map mesh to the GPU");
    }
    const size_t stride = 8 * sizeof(float);
    res.VAO->AddAttributeArray(meshProgram, vbo, "uv", 0, stride, VTK_FLOAT, 2, false);
    res.VAO->AddAttributeArray(meshProgram, vbo, "camPos", 2 * sizeof(float), stride, VTK_FLOAT, 3, false);
    res.VAO->AddAttributeArray(meshProgram, vbo, "wallPos", 5 * sizeof(float), stride, VTK_FLOAT, 3, false);
    res.VAO->Release();

    res.Quad.reset(new vtkOpenGLQuadHelper(ctx, nullptr, RayFS, ""));
    if (!res.Quad->Program)
    {
      throw tubemap::Error("the ray-casting shader did not compile (see the log above)");
    }

    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDepthMask(GL_FALSE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    const Eigen::Matrix3d& M = volume->IndexFromWorld();
    float m[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m[3 * c + r] = static_cast<float>(M(r, c)); // column-major for GLSL
    const int tilesX = (g.Width + tw - 1) / tw, tilesY = (g.Height + th - 1) / th;
    const int band = 128;
    const int bandsPerTile = (th + band - 1) / band;
    const int totalBands = tilesX * tilesY * bandsPerTile;
    int bandsDone = 0;
    std::vector<float> hitBuf(static_cast<std::size_t>(tw) * th * 4), camBuf(hitBuf.size());
    std::vector<std::uint8_t> colorBuf(static_cast<std::size_t>(tw) * th * 4);
    const std::size_t W = static_cast<std::size_t>(g.Width);

    for (int ty = 0; ty < tilesY && ok; ++ty)
    {
      for (int tx = 0; tx < tilesX && ok; ++tx)
      {
        const int x0 = tx * tw, y0 = ty * th;
        const int cw = std::min(tw, g.Width - x0), ch = std::min(th, g.Height - y0);
        // Pass 1: the mesh. Pixel p of the tile has its centre at NDC 2 (p + 0.5) / size - 1.
        meshFbo->Bind();
        DrawIntoAttachments01(meshFbo);
        state->vtkglViewport(0, 0, tw, th);
        state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
        state->vtkglClear(GL_COLOR_BUFFER_BIT);
        ctx->GetShaderCache()->ReadyShaderProgram(meshProgram);
        meshProgram->SetUniform4f("uvToNdc",
          std::array<float, 4>{ { 2.0f / tw, 2.0f / th, (1.0f - 2.0f * x0) / tw - 1.0f,
            (1.0f - 2.0f * y0) / th - 1.0f } }
            .data());
        res.VAO->Bind();
        ibo->Bind();
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
        res.VAO->Release();

        // Pass 2: the rays, in bands (progress and abort between them).
        rayFbo->Bind();
        DrawIntoAttachments01(rayFbo);
        state->vtkglViewport(0, 0, tw, th);
        state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
        state->vtkglClear(GL_COLOR_BUFFER_BIT);
        ctx->GetShaderCache()->ReadyShaderProgram(res.Quad->Program);
        vtkShaderProgram* p = res.Quad->Program;
        camTex->Activate();
        wallTex->Activate();
        volTex->Activate();
        colorLut->Activate();
        opacityLut->Activate();
        p->SetUniformi("camTex", camTex->GetTextureUnit());
        p->SetUniformi("wallTex", wallTex->GetTextureUnit());
        p->SetUniformi("volTex", volTex->GetTextureUnit());
        p->SetUniformi("colorLut", colorLut->GetTextureUnit());
        p->SetUniformi("opacityLut", opacityLut->GetTextureUnit());
        glUniform3i(p->FindUniform("dims"), dims[0], dims[1], dims[2]); // no SetUniform3i in 9.1
        p->SetUniformMatrix3x3("indexFromWorld", m);
        p->SetUniformf("stepMm", static_cast<float>(caster.Step()));
        p->SetUniformf("wallValue", static_cast<float>(o.WallValue));
        p->SetUniformf("farFactor", static_cast<float>(o.FarFactor));
        p->SetUniformf("farOffset", static_cast<float>(o.FarOffset));
        p->SetUniformi("refineSteps", o.RefineSteps);
        p->SetUniformi("mode", dvr ? 1 : 0);
        const float sc[3] = { float(o.SurfaceColor[0]), float(o.SurfaceColor[1]), float(o.SurfaceColor[2]) };
        const float bg[3] = { float(o.Background[0]), float(o.Background[1]), float(o.Background[2]) };
        p->SetUniform3f("surfaceColor", sc);
        p->SetUniform3f("background", bg);
        const float lighting[4] = { float(o.Lighting.Ambient), float(o.Lighting.Diffuse),
          float(o.Lighting.Specular), float(o.Lighting.SpecularPower) };
        p->SetUniform4f("lighting", lighting);
        const float cr[2] = { float(ct.Min), float(ct.Max) };
        const float orr[2] = { float(ot.Min), float(ot.Max) };
        p->SetUniform2f("colorRange", cr);
        p->SetUniform2f("opacityRange", orr);
        p->SetUniformi("lutSize", dvr ? ct.Size : 2);
        p->SetUniformi("shadeVolume", o.ShadeVolume ? 1 : 0);
        p->SetUniformf("earlyTermination", static_cast<float>(o.EarlyTermination));
        state->vtkglEnable(GL_SCISSOR_TEST);
        for (int b = 0; b < bandsPerTile; ++b)
        {
          const int r0 = b * band, r1 = std::min(ch, r0 + band);
          if (r0 < r1)
          {
            state->vtkglScissor(0, r0, cw, r1 - r0);
            res.Quad->Render();
            glFinish();
          }
          ++bandsDone;
          this->UpdateProgress(static_cast<double>(bandsDone) / totalBands);
          if (this->GetAbortExecute())
          {
            ok = false;
            break;
          }
        }
        state->vtkglDisable(GL_SCISSOR_TEST);
        camTex->Deactivate();
        wallTex->Deactivate();
        volTex->Deactivate();
        colorLut->Deactivate();
        opacityLut->Deactivate();
        if (!ok)
        {
          break;
        }

        // Read back.
        state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
        rayFbo->Bind(GL_READ_FRAMEBUFFER);
        rayFbo->ActivateReadBuffer(0);
        glReadPixels(0, 0, tw, th, GL_RGBA, GL_UNSIGNED_BYTE, colorBuf.data());
        rayFbo->ActivateReadBuffer(1);
        glReadPixels(0, 0, tw, th, GL_RGBA, GL_FLOAT, hitBuf.data());
        if (triangleIds)
        {
          meshFbo->Bind(GL_READ_FRAMEBUFFER);
          meshFbo->ActivateReadBuffer(0);
          glReadPixels(0, 0, tw, th, GL_RGBA, GL_FLOAT, camBuf.data());
        }
        for (int y = 0; y < ch; ++y)
        {
          const std::size_t row = static_cast<std::size_t>(y0 + y);
          for (int x = 0; x < cw; ++x)
          {
            const std::size_t src = static_cast<std::size_t>(y) * tw + x;
            const std::size_t dst = row * W + static_cast<std::size_t>(x0 + x);
            const float status = hitBuf[4 * src + 3];
            const bool inside = status > 0.5f;
            for (int c = 0; c < 4; ++c)
            {
              rgba[4 * dst + c] = inside ? colorBuf[4 * src + c] : 0;
            }
            if (inside)
            {
              ++stats.MapPixels;
              stats.FallbackPixels += status > 1.5f && status < 2.5f;
              stats.LowOpacityPixels += status > 2.5f && status < 3.5f;
            }
            if (hits)
            {
              for (int c = 0; c < 3; ++c)
              {
                hits[3 * dst + c] = inside ? static_cast<float>(hitBuf[4 * src + c] + vo[c])
                                           : std::numeric_limits<float>::quiet_NaN();
              }
            }
            if (triangleIds)
            {
              triangleIds[dst] = inside ? static_cast<std::int32_t>(std::lround(camBuf[4 * src + 3])) : -1;
            }
          }
        }
      }
    }
    const GLenum err = glGetError();
    if (err == GL_OUT_OF_MEMORY)
    {
      throw tubemap::Error("the GPU ran out of memory while rendering the map");
    }
  }
  catch (const tubemap::Error& e)
  {
    vtkErrorMacro(<< e.what());
    ok = false;
  }
  state->PopFramebufferBindings();
  return ok;
}

void vtkTubeMapGPUMapRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "OpenGLRenderer: " << this->OpenGLRenderer << "\n";
}
