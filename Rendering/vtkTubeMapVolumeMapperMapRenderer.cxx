// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapVolumeMapperMapRenderer.h"

#include "tubemapMapRayCaster.h"
#include "vtkTubeMapOpenGLContext.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkContourValues.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersionMacros.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

// The replacements below are written against VTK 9.2's raycasterfs.glsl and
// vtkVolumeShaderComposer.h (ParaView 5.11's VTK).
#if VTK_MAJOR_VERSION == 9 && VTK_MINOR_VERSION == 2
#define TUBEMAP_VOLUME_MAPPER_TAGS_KNOWN 1
#else
#define TUBEMAP_VOLUME_MAPPER_TAGS_KNOWN 0
#endif

namespace
{
// Texels per pixel in the ray texture (see the header: start, step, light, X).
constexpr int TexelsPerPixel = 4;
// Hit parameters are written as 24-bit fixed point with 8 fractional bits.
constexpr double HitScale = 256.0;
constexpr int MaxHitSteps = 65535;
// Hit-pass flags (alpha byte).
constexpr int FlagHit = 255, FlagFallback = 128, FlagNone = 64;

const char* DeclarationsCode = R"(//VTK::ComputeRayDirection::Dec
// TubeMap: the map pixel's ray (see vtkTubeMapVolumeMapperMapRenderer.h).
uniform sampler2D tm_rays;
uniform int tm_tileWidth;
uniform int tm_pass;
uniform int tm_iso;
uniform int tm_refineSteps;
uniform int tm_reshade;
float tm_hitT = -1.0;
float tm_hitRefined = -1.0;
vec4 tm_texel(int k)
{
  ivec2 p = ivec2(gl_FragCoord.xy);
  return texelFetch(tm_rays, ivec2(p.x + k * tm_tileWidth, p.y), 0);
}
float tm_value(vec3 p)
{
  return texture3D(in_volume[0], p).r * in_volume_scale[0].r + in_volume_bias[0].r;
}
// The crossing of iso (normalized as the mapper's scalars) between samples T - 1 and T: linear
// interpolation, then tm_refineSteps steps of regula falsi, as in the CPU renderer.
float tm_refine(float T, float iso)
{
  vec3 p0 = tm_texel(0).xyz;
  vec3 dp = tm_texel(1).xyz;
  float ta = T - 1.0, tb = T;
  float fa = tm_value(p0 + ta * dp), fb = tm_value(p0 + tb * dp);
  if (!(fb > fa))
  {
    return T; // not a rising crossing: keep the sample
  }
  float t = ta + (iso - fa) / (fb - fa) * (tb - ta);
  for (int it = 0; it < tm_refineSteps; ++it)
  {
    float ft = tm_value(p0 + t * dp);
    if (ft < iso) { ta = t; fa = ft; } else { tb = t; fb = ft; }
    if (!(fb > fa)) break;
    t = ta + (iso - fa) / (fb - fa) * (tb - ta);
  }
  return clamp(t, T - 1.0, T);
}
)";

// Shading variables exist only when the property shades.
std::string InitCode(bool shade)
{
  std::string s = R"(//VTK::Terminate::Init
  {
    vec4 tm_start = tm_texel(0);
    vec4 tm_step = tm_texel(1);
    if (tm_start.w < -0.75)
    {
      discard; // outside the map
    }
    g_rayOrigin = tm_start.xyz;
    g_dataPos = tm_start.xyz;
    g_dirStep = tm_step.xyz;
    g_lengthStep = length(tm_step.xyz);
    g_terminatePointMax = max(tm_start.w, 0.0);
    g_rayTermination = tm_start.xyz + g_terminatePointMax * tm_step.xyz;
    g_terminatePos = g_rayTermination;
    g_currentT = 0.0;
    g_exit = tm_start.w < 0.0; // no sample inside the volume
)";
  if (shade)
  {
    s += R"(    vec3 tm_light = tm_texel(2).xyz;
    g_ldir[0] = tm_light;
    g_vdir[0] = tm_light;
    g_h[0] = tm_light;
)";
  }
  s += "  }\n";
  return s;
}

// Isosurface: at the first crossing, the hit is refined and (one isovalue) the mapper's own
// computeColor / computeOpacity shade it there instead of at the sample past it.
std::string LoopCode(bool iso)
{
  if (!iso)
  {
    return R"(//VTK::RenderToImage::Impl
    if (tm_hitT < 0.0 && g_fragColor.a >= 0.5)
    {
      tm_hitT = g_currentT;
      tm_hitRefined = g_currentT;
    }
)";
  }
  return R"(//VTK::RenderToImage::Impl
    if (tm_hitT < 0.0 && g_fragColor.a > 0.0)
    {
      tm_hitT = g_currentT;
      tm_hitRefined = tm_refine(g_currentT, l_normValues[1]);
      if (tm_reshade == 1)
      {
        vec3 tm_saved = g_dataPos;
        g_dataPos = tm_texel(0).xyz + tm_hitRefined * tm_texel(1).xyz;
        vec4 tm_vs = vec4(l_normValues[1]);
        float tm_op = computeOpacity(tm_vs);
        vec4 tm_c = computeColor(tm_vs, tm_op);
        g_fragColor = vec4(tm_c.rgb * tm_op, tm_op);
        g_dataPos = tm_saved;
      }
    }
)";
}

std::string ExitCode(bool iso, bool shade)
{
  std::string s = "//VTK::Picking::Exit\n  {\n";
  if (iso)
  {
    // Fallback (as in the CPU renderer): no crossing, so shade the wall as if it were at X,
    // with the gradient turned to face the camera.
    s += R"(    if (tm_hitT < 0.0)
    {
      vec4 tm_x = tm_texel(3);
      g_dataPos = tm_x.xyz;
)";
    if (shade)
    {
      s += R"(      vec4 tm_g = computeGradient(g_dataPos, 0, in_volume[0], 0);
      if (length(tm_g.xyz) > 0.0 && dot(tm_g.xyz, -g_ldir[0]) < 0.0)
      {
        g_ldir[0] = -g_ldir[0];
        g_vdir[0] = -g_vdir[0];
        g_h[0] = -g_h[0];
      }
)";
    }
    s += R"(      vec4 tm_vs = vec4(l_normValues[1]);
      float tm_op = computeOpacity(tm_vs);
      vec4 tm_c = computeColor(tm_vs, tm_op);
      g_fragColor = vec4(tm_c.rgb * tm_op, tm_op);
    }
)";
  }
  s += R"(    if (tm_pass == 1)
    {
      float tm_flag = 64.0;
      float tm_T = 0.0;
      if (tm_hitT >= 0.0)
      {
        tm_flag = 255.0;
        tm_T = tm_hitRefined;
)";
  s += std::string(R"(      }
      else
      {
        tm_flag = )") +
    (iso ? "128.0" : "64.0") + R"(;
      }
      float v = floor(clamp(tm_T * 256.0, 0.0, 16777215.0) + 0.5);
      g_fragColor = vec4(floor(v / 65536.0), mod(floor(v / 256.0), 256.0), mod(v, 256.0),
        tm_flag) / 255.0;
    }
  }
)";
  return s;
}

// The Sobel shading gradient (the CPU renderer's, tubemapMapVolume.h SobelIndexGradient): 27
// trilinear samples at +-1 voxel on each texture axis, smoothing weights 1/4, 1/2, 1/4 across the
// derivative's axis. It keeps the tag, so the mapper's own computeGradient (central differences)
// is still declared there; the #define then sends every later call (computeLighting, and through
// computeColor the hit re-shading) to this one. It returns what the mapper's gradient-opacity
// version returns (the unit gradient in the texture frame, the magnitude scaled as the mapper
// scales it for the gradient-opacity table); the mapper's lighting-only version differs only in
// not normalizing, which its callers do. Used for one-component volumes with shading on and 1D
// transfer functions (with 2D ones the mapper's gradient feeds its own tables).
const char* SobelGradientCode = R"(//VTK::ComputeGradient::Dec
vec4 tm_sobelGradient(in vec3 texPos, in int c, in sampler3D volume, in int index)
{
  vec3 h = in_cellStep[index];
  float f[27];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        f[9 * k + 3 * j + i] = texture3D(volume, texPos + vec3(float(i - 1) * h.x,
          float(j - 1) * h.y, float(k - 1) * h.z))[c];
  float w[3] = float[3](0.25, 0.5, 0.25);
  vec3 g = vec3(0.0);
  for (int u = 0; u < 3; ++u)
    for (int v = 0; v < 3; ++v)
    {
      float wuv = w[u] * w[v];
      g.x += wuv * (f[9 * v + 3 * u + 2] - f[9 * v + 3 * u]);
      g.y += wuv * (f[9 * v + 6 + u] - f[9 * v + u]);
      g.z += wuv * (f[18 + 3 * v + u] - f[3 * v + u]);
    }
  // To scalar units (the bias cancels in the differences), then as the mapper's own version:
  // per voxel spacing relative to the mean spacing, and the magnitude over a quarter range.
  float range = in_scalarsRange[4 * index + c][1] - in_scalarsRange[4 * index + c][0];
  g *= in_volume_scale[index][c] * range;
  float avgSpacing = (in_cellSpacing[index].x + in_cellSpacing[index].y +
    in_cellSpacing[index].z) / 3.0;
  g /= in_cellSpacing[index] * 2.0 / avgSpacing;
  float mag = length(g);
  g = mag > 0.0 ? g / mag : vec3(0.0);
  range = range != 0.0 ? range : 1.0;
  return vec4(g, clamp(mag / (0.25 * range), 0.0, 1.0));
}
#define computeGradient tm_sobelGradient
)";

// Where the shader's uniforms come from: the UpdateShaderEvent observer.
struct UniformValues
{
  int Unit = 0;
  int TileWidth = 1;
  int Pass = 0;
  int Iso = 1;
  int RefineSteps = 3;
  int Reshade = 1;
  int Calls = 0;
};

void SetUniforms(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* u = static_cast<UniformValues*>(clientData);
  auto* prog = static_cast<vtkShaderProgram*>(callData);
  if (!prog)
  {
    return;
  }
  ++u->Calls;
  // Unused uniforms are optimized away by the driver; setting them then fails harmlessly.
  prog->SetUniformi("tm_rays", u->Unit);
  prog->SetUniformi("tm_tileWidth", u->TileWidth);
  prog->SetUniformi("tm_pass", u->Pass);
  prog->SetUniformi("tm_iso", u->Iso);
  prog->SetUniformi("tm_refineSteps", u->RefineSteps);
  prog->SetUniformi("tm_reshade", u->Reshade);
}

}

class vtkTubeMapVolumeMapperInternals
{
public:
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkSmartPointer<vtkVolumeProperty> DefaultProperty;
  vtkSmartPointer<vtkCallbackCommand> Observer;
  UniformValues Uniforms;
  std::string ShaderKey; // the replacements currently installed
  // The per-pixel rays of the last run (TexelsPerPixel RGBA32F texels per pixel, one vector
  // per band and tile), valid while RayKey matches.
  std::string RayKey;
  std::vector<std::vector<float>> Texels;
  std::vector<std::int32_t> TriangleIds;
  tubemap::Index MapPixels = 0;
};

vtkStandardNewMacro(vtkTubeMapVolumeMapperMapRenderer);

vtkTubeMapVolumeMapperMapRenderer::vtkTubeMapVolumeMapperMapRenderer()
  : Internals(new vtkTubeMapVolumeMapperInternals)
{
}

vtkTubeMapVolumeMapperMapRenderer::~vtkTubeMapVolumeMapperMapRenderer()
{
  this->ReleaseGraphicsResources();
  if (this->UserProperty)
  {
    this->UserProperty->UnRegister(this);
  }
  delete this->Internals;
}

void vtkTubeMapVolumeMapperMapRenderer::SetVolumeProperty(vtkVolumeProperty* p)
{
  if (p == this->UserProperty)
  {
    return;
  }
  if (this->UserProperty)
  {
    this->UserProperty->UnRegister(this);
  }
  this->UserProperty = p;
  if (p)
  {
    p->Register(this);
  }
  this->ShareTransferFunctions();
  this->Modified();
}

void vtkTubeMapVolumeMapperMapRenderer::ShareTransferFunctions()
{
  if (!this->UserProperty)
  {
    return;
  }
  // The setters only call Modified() when the object changes.
  vtkColorTransferFunction* c = this->UserProperty->GetRGBTransferFunction(0);
  if (c && c != this->GetColorTransferFunction())
  {
    this->SetColorTransferFunction(c);
  }
  vtkPiecewiseFunction* o = this->UserProperty->GetScalarOpacity(0);
  if (o && o != this->GetScalarOpacity())
  {
    this->SetScalarOpacity(o);
  }
}

int vtkTubeMapVolumeMapperMapRenderer::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ShareTransferFunctions();
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

vtkVolumeProperty* vtkTubeMapVolumeMapperMapRenderer::GetVolumeProperty()
{
  return this->UserProperty;
}

vtkMTimeType vtkTubeMapVolumeMapperMapRenderer::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->UserProperty)
  {
    // The property's own MTime does not follow its transfer functions: ask them too.
    t = std::max(t, this->UserProperty->GetMTime());
    if (vtkColorTransferFunction* c = this->UserProperty->GetRGBTransferFunction(0))
    {
      t = std::max(t, c->GetMTime());
    }
    if (vtkPiecewiseFunction* o = this->UserProperty->GetScalarOpacity(0))
    {
      t = std::max(t, o->GetMTime());
    }
    if (vtkContourValues* v = this->UserProperty->GetIsoSurfaceValues())
    {
      t = std::max(t, v->GetMTime());
    }
  }
  return t;
}

void vtkTubeMapVolumeMapperMapRenderer::ReleaseGraphicsResources()
{
  vtkTubeMapVolumeMapperInternals& in = *this->Internals;
  if (in.Window)
  {
    if (in.Volume)
    {
      in.Volume->ReleaseGraphicsResources(in.Window);
    }
    in.Window->Finalize();
  }
  in.Volume = nullptr;
  in.Mapper = nullptr;
  in.Renderer = nullptr;
  in.Window = nullptr;
  in.ShaderKey.clear();
  in.RayKey.clear();
}

bool vtkTubeMapVolumeMapperMapRenderer::CPUFallback(const tubemap::MapRayCaster& caster,
  std::uint8_t* rgba, float* hits, std::int32_t* triangleIds, tubemap::MapRenderStats& stats,
  const std::string& why)
{
  this->UsedFallback = true;
  vtkWarningMacro(<< "the GPU volume mapper cannot render the map: " << why
                  << "; rendering with the CPU ray caster instead");
  stats = caster.Render(rgba, hits, triangleIds, 0);
  return true;
}

bool vtkTubeMapVolumeMapperMapRenderer::RenderImage(const tubemap::MapRayCaster& caster,
  const tubemap::MapVolume* volume, std::uint8_t* rgba, float* hits, std::int32_t* triangleIds,
  tubemap::MapRenderStats& stats)
{
  using Clock = std::chrono::steady_clock;
  this->UsedFallback = false;
  this->LastGPUSeconds = 0.0;
  const tubemap::MapRenderOptions& o = caster.Options();
  if (o.Supersampling > 1)
  {
    vtkErrorMacro(<< "Supersampling " << o.Supersampling
                  << " is not supported by this renderer (the CPU ray caster, "
                     "vtkTubeMapMapRayCaster, supersamples); set it to 1");
    return false;
  }
  const bool iso = o.Mode == tubemap::MapRenderMode::Isosurface;
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(1, 0));
  if (!volume || !image || (!iso && o.Mode != tubemap::MapRenderMode::DirectVolume))
  {
    // The mesh modes have no rays: the CPU core renders them (not a fallback).
    stats = caster.Render(rgba, hits, triangleIds, 0);
    return true;
  }
#if !TUBEMAP_VOLUME_MAPPER_TAGS_KNOWN
  {
    std::ostringstream why;
    why << "its shader tags are known for VTK " << GetSupportedVTKVersion() << " only (this is "
        << VTK_VERSION << ")";
    return this->CPUFallback(caster, rgba, hits, triangleIds, stats, why.str());
  }
#endif
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    vtkErrorMacro(<< "no X display for the OpenGL context (DISPLAY is empty); run under xvfb-run "
                     "or use vtkTubeMapMapRayCaster");
    return false;
  }

  // The volume property: the user's, or one made from the base class's parameters.
  vtkTubeMapVolumeMapperInternals& in = *this->Internals;
  vtkVolumeProperty* prop = this->UserProperty;
  if (!prop)
  {
    if (!in.DefaultProperty)
    {
      in.DefaultProperty = vtkSmartPointer<vtkVolumeProperty>::New();
    }
    prop = in.DefaultProperty;
    double range[2];
    image->GetScalarRange(range);
    const double lo = std::min(range[0], o.WallValue) - 1.0;
    const double hi = std::max(range[1], o.WallValue) + 1.0;
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    if (iso)
    {
      color->AddRGBPoint(lo, o.SurfaceColor[0], o.SurfaceColor[1], o.SurfaceColor[2]);
      color->AddRGBPoint(hi, o.SurfaceColor[0], o.SurfaceColor[1], o.SurfaceColor[2]);
      opacity->AddPoint(lo, 1.0);
      opacity->AddPoint(hi, 1.0);
      prop->GetIsoSurfaceValues()->SetNumberOfContours(1);
      prop->GetIsoSurfaceValues()->SetValue(0, o.WallValue);
      prop->SetShade(1);
    }
    else
    {
      color->DeepCopy(this->GetColorTransferFunction());
      opacity->DeepCopy(this->GetScalarOpacity());
      prop->GetIsoSurfaceValues()->SetNumberOfContours(0);
      prop->SetShade(this->ShadeVolume ? 1 : 0);
    }
    prop->SetColor(color);
    prop->SetScalarOpacity(opacity);
    prop->SetScalarOpacityUnitDistance(o.OpacityUnitDistance);
    prop->SetInterpolationTypeToLinear();
    prop->SetAmbient(o.Lighting.Ambient);
    prop->SetDiffuse(o.Lighting.Diffuse);
    prop->SetSpecular(o.Lighting.Specular);
    // VTK's specular term is (r.v)^n = (2 (n.l)^2 - 1)^n with the light at the eye; the CPU's
    // is (n.l)^n: n / 4 makes them agree to first order at the highlight.
    prop->SetSpecularPower(o.Lighting.SpecularPower / 4.0);
  }
  else if (iso && prop->GetIsoSurfaceValues()->GetNumberOfContours() == 0)
  {
    // A copy, so that the user's property is not modified (its MTime is part of ours).
    vtkWarningMacro(<< "the volume property has no isosurface value; using WallValue "
                    << o.WallValue);
    if (!in.DefaultProperty)
    {
      in.DefaultProperty = vtkSmartPointer<vtkVolumeProperty>::New();
    }
    in.DefaultProperty->DeepCopy(prop);
    in.DefaultProperty->GetIsoSurfaceValues()->SetNumberOfContours(1);
    in.DefaultProperty->GetIsoSurfaceValues()->SetValue(0, o.WallValue);
    prop = in.DefaultProperty;
  }
  const bool shade = prop->GetShade() != 0;

  if (!in.Window)
  {
    in.Window = vtkSmartPointer<vtkRenderWindow>::New();
    in.Window->SetOffScreenRendering(1);
    in.Window->SetMultiSamples(0);
    in.Window->SetAlphaBitPlanes(1);
    in.Window->SetSize(16, 16);
    in.Renderer = vtkSmartPointer<vtkRenderer>::New();
    in.Renderer->SetBackground(0.0, 0.0, 0.0);
    in.Renderer->SetBackgroundAlpha(0.0);
    // One-sided lighting, as in the CPU renderer (VTK's default is two-sided).
    in.Renderer->SetTwoSidedLighting(false);
    in.Window->AddRenderer(in.Renderer);
    in.Mapper = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
    in.Volume = vtkSmartPointer<vtkVolume>::New();
    in.Volume->SetMapper(in.Mapper);
    in.Renderer->AddVolume(in.Volume);
    in.Observer = vtkSmartPointer<vtkCallbackCommand>::New();
    in.Observer->SetCallback(SetUniforms);
    in.Observer->SetClientData(&in.Uniforms);
    in.Mapper->AddObserver(vtkCommand::UpdateShaderEvent, in.Observer);
  }
  std::string contextError;
  vtkOpenGLRenderWindow* ctx =
    tubemap::MakeMapContextCurrent(in.Window, this->OpenGLRenderer, contextError);
  if (!ctx)
  {
    vtkErrorMacro(<< contextError);
    return false;
  }

  // One 3D texture (the ray texels address it directly; VTK's partitioned textures are not
  // used), and the ray texture's width within the 2D limit.
  const int max3D = vtkTextureObject::GetMaximumTextureSize3D(ctx);
  {
    const std::array<int, 3>& d = volume->Dimensions();
    if (max3D > 0 && (d[0] > max3D || d[1] > max3D || d[2] > max3D))
    {
      std::ostringstream why;
      why << "the volume (" << d[0] << " x " << d[1] << " x " << d[2]
          << ") exceeds the GPU's 3D texture size " << max3D;
      return this->CPUFallback(caster, rgba, hits, triangleIds, stats, why.str());
    }
  }
  const int max2D = vtkTextureObject::GetMaximumTextureSize(ctx);
  const int maxTileW = max2D > 0 ? std::max(16, max2D / TexelsPerPixel) : 4096;

  in.Mapper->SetInputData(image);
  in.Mapper->SetBlendMode(iso ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND);
  in.Mapper->SetAutoAdjustSampleDistances(0);
  in.Mapper->SetLockSampleDistanceToInputSpacing(0);
  in.Mapper->SetImageSampleDistance(1.0f);
  // The opacity correction of the mapper's table uses this distance: it is the ray step.
  in.Mapper->SetSampleDistance(static_cast<float>(caster.Step()));
  in.Mapper->SetUseJittering(0);
  in.Volume->SetProperty(prop);

  // The shader replacements (rebuilt when the mode or shading changes).
  // TUBEMAP_TEST_BREAK_VOLUME_SHADER (tests only) breaks the shader, to exercise the fallback.
  const char* breakShader = std::getenv("TUBEMAP_TEST_BREAK_VOLUME_SHADER");
  const bool broken = breakShader && *breakShader;
  // The Sobel gradient replaces the mapper's where it shades with 1D transfer functions.
  const bool sobel =
    o.SobelGradient && shade && prop->GetTransferFunctionMode() == vtkVolumeProperty::TF_1D;
  const std::string key = std::string(iso ? "iso" : "dvr") + (shade ? "+shade" : "") +
    (sobel ? "+sobel" : "") + (broken ? "+broken" : "");
  if (key != in.ShaderKey)
  {
    vtkShaderProperty* sp = in.Volume->GetShaderProperty();
    sp->ClearAllFragmentShaderReplacements();
    sp->AddFragmentShaderReplacement("//VTK::ComputeRayDirection::Dec", true,
      std::string(DeclarationsCode) + (broken ? "tm_not_a_declaration\n" : ""), false);
    sp->AddFragmentShaderReplacement("//VTK::Terminate::Init", true, InitCode(shade), false);
    sp->AddFragmentShaderReplacement("//VTK::RenderToImage::Impl", true, LoopCode(iso), false);
    sp->AddFragmentShaderReplacement("//VTK::Picking::Exit", true, ExitCode(iso, shade), false);
    if (sobel)
    {
      sp->AddFragmentShaderReplacement("//VTK::ComputeGradient::Dec", true, SobelGradientCode, false);
    }
    in.ShaderKey = key;
  }

  // The camera: orthographic, looking down -z at the volume's centre from outside its box,
  // with a view small enough to lie inside the box's projection (every pixel gets a fragment).
  const std::array<int, 3>& dims = volume->Dimensions();
  const tubemap::Vec3 spacing = volume->Spacing();
  double bounds[6];
  in.Volume->GetBounds(bounds);
  const double cx = 0.5 * (bounds[0] + bounds[1]), cy = 0.5 * (bounds[2] + bounds[3]),
               cz = 0.5 * (bounds[4] + bounds[5]);
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                        (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                        (bounds[5] - bounds[4]) * (bounds[5] - bounds[4])) + 1.0;
  double minExtent = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    minExtent = std::min(minExtent, (dims[a] - 1) * spacing[a]);
  }
  if (!(minExtent > 0.0))
  {
    return this->CPUFallback(caster, rgba, hits, triangleIds, stats,
      "the volume is flat (one voxel thick along an axis)");
  }
  vtkCamera* cam = in.Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(cx, cy, cz);
  cam->SetPosition(cx, cy, cz + 2.0 * diag);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetClippingRange(0.5 * diag, 4.0 * diag);

  // Per-pixel rays on the CPU, as in the CPU renderer; cached for the next run while the mesh,
  // the volume and the ray parameters stay the same (a transfer-function edit re-renders only).
  const tubemap::MapImageGeometry& g = caster.Geometry();
  const tubemap::Vec3 invDims(1.0 / dims[0], 1.0 / dims[1], 1.0 / dims[2]);
  const Eigen::Matrix3d& M = volume->IndexFromWorld();
  const Eigen::Matrix3d Minv = M.inverse();
  const tubemap::Vec3& origin = volume->Origin();
  const double h = caster.Step();
  const int tileW = std::min(std::min(g.Width, this->TileSize), maxTileW);
  const int bandH = std::min(g.Height, this->BandRows);
  const int tilesX = (g.Width + tileW - 1) / tileW;
  const int bands = (g.Height + bandH - 1) / bandH;
  std::ostringstream keyStream;
  keyStream.precision(17);
  {
    vtkDataObject* mesh = this->GetInputDataObject(0, 0);
    keyStream << (mesh ? mesh->GetMTime() : 0) << ' ' << mesh << ' ' << image->GetMTime() << ' '
              << image << ' ' << g.Width << ' ' << g.Height << ' ' << g.Origin[0] << ' '
              << g.Origin[1] << ' ' << g.Spacing << ' ' << h << ' ' << o.FarFactor << ' '
              << o.FarOffset << ' ' << tileW << ' ' << bandH;
  }
  if (keyStream.str() != in.RayKey)
  {
    in.RayKey.clear();
    in.Texels.assign(static_cast<std::size_t>(bands) * tilesX, std::vector<float>());
    in.TriangleIds.assign(static_cast<std::size_t>(g.Width) * g.Height, -1);
    in.MapPixels = 0;
    const tubemap::MapRasterizer& raster = caster.Rasterizer();
    const tubemap::TriMesh& map = caster.Map();
    const tubemap::Polyline3& Xs = caster.Positions();
    const tubemap::Polyline3& Cs = caster.Cameras();
    const Eigen::Matrix3d toGrid = spacing.asDiagonal() * M; // world direction -> grid axes
    auto toTex = [&](const tubemap::Vec3& q) {
      return tubemap::Vec3(
        (q[0] + 0.5) * invDims[0], (q[1] + 0.5) * invDims[1], (q[2] + 0.5) * invDims[2]);
    };
    std::vector<tubemap::MapPixelSample> row;
    for (int b = 0; b < bands; ++b)
    {
      const int j0 = b * bandH, th = std::min(bandH, g.Height - j0);
      for (int tx = 0; tx < tilesX; ++tx)
      {
        const int i0 = tx * tileW, tw = std::min(tileW, g.Width - i0);
        std::vector<float>& texels = in.Texels[static_cast<std::size_t>(b) * tilesX + tx];
        texels.assign(static_cast<std::size_t>(TexelsPerPixel) * tw * th * 4, 0.0f);
        for (std::size_t k = 0; k < static_cast<std::size_t>(tw) * th; ++k)
        {
          texels[4 * (k % tw + static_cast<std::size_t>(TexelsPerPixel) * tw * (k / tw)) + 3] = -1.0f;
        }
        for (int y = 0; y < th; ++y)
        {
          const int j = j0 + y;
          raster.RasterizeRow(j, row);
          for (const tubemap::MapPixelSample& px : row)
          {
            if (px.X < i0 || px.X >= i0 + tw)
            {
              continue;
            }
            const int x = px.X - i0;
            const tubemap::Triangle& tri = map.Triangles[static_cast<std::size_t>(px.Triangle)];
            const auto a = static_cast<std::size_t>(tri[0]), bb = static_cast<std::size_t>(tri[1]),
                       c = static_cast<std::size_t>(tri[2]);
            const tubemap::Vec3 X = px.B[0] * Xs[a] + px.B[1] * Xs[bb] + px.B[2] * Xs[c];
            const tubemap::Vec3 C = px.B[0] * Cs[a] + px.B[1] * Cs[bb] + px.B[2] * Cs[c];
            in.TriangleIds[static_cast<std::size_t>(j) * g.Width + px.X] =
              static_cast<std::int32_t>(px.Triangle);
            ++in.MapPixels;
            const tubemap::Vec3 D = X - C;
            const double L = D.norm();
            float* t0 = &texels[4 * (static_cast<std::size_t>(y) * TexelsPerPixel * tw + x)];
            float* t1 = t0 + 4 * static_cast<std::size_t>(tw);
            float* t2 = t1 + 4 * static_cast<std::size_t>(tw);
            float* t3 = t2 + 4 * static_cast<std::size_t>(tw);
            const tubemap::Vec3 xt = toTex(M * (X - origin));
            t3[0] = float(xt[0]), t3[1] = float(xt[1]), t3[2] = float(xt[2]), t3[3] = 1.0f;
            t0[3] = -0.5f; // until a ray with samples is set: the fallback at X
            if (!(L > 1e-9))
            {
              continue; // no ray
            }
            const tubemap::Vec3 d = D / L;
            const tubemap::Vec3 q0 = M * (C - origin);
            const tubemap::Vec3 dq = (M * d) * h;
            const double tEnd = o.FarFactor * L + o.FarOffset;
            double kLo = 0.0, kHi = 0.0;
            tubemap::ClipRayToGrid(q0, dq, dims, tEnd, h, kLo, kHi); // as the CPU caster clips
            const tubemap::Vec3 light = -(toGrid * d).normalized();
            t2[0] = float(light[0]), t2[1] = float(light[1]), t2[2] = float(light[2]);
            if (kLo > kHi)
            {
              continue; // no sample inside the volume: the fallback at X
            }
            const tubemap::Vec3 st = toTex(q0 + kLo * dq);
            const tubemap::Vec3 sd = dq.cwiseProduct(invDims);
            t0[0] = float(st[0]), t0[1] = float(st[1]), t0[2] = float(st[2]);
            t0[3] = float(kHi - kLo);
            t1[0] = float(sd[0]), t1[1] = float(sd[1]), t1[2] = float(sd[2]);
          }
        }
      }
    }
    in.RayKey = keyStream.str();
  }
  if (triangleIds)
  {
    std::copy(in.TriangleIds.begin(), in.TriangleIds.end(), triangleIds);
  }
  // A texture-coordinate point back to world mm.
  auto toWorld = [&](const float* t) {
    const tubemap::Vec3 q(t[0] * dims[0] - 0.5, t[1] * dims[1] - 0.5, t[2] * dims[2] - 0.5);
    return tubemap::Vec3(origin + Minv * q);
  };

  vtkNew<vtkUnsignedCharArray> pixels;
  vtkNew<vtkTextureObject> tex;
  tex->SetContext(ctx);
  stats = tubemap::MapRenderStats();
  stats.MapPixels = in.MapPixels;
  tubemap::Index fallback = 0;
  for (int b = 0; b < bands; ++b)
  {
    const int j0 = b * bandH, th = std::min(bandH, g.Height - j0);
    for (int tx = 0; tx < tilesX; ++tx)
    {
      const int i0 = tx * tileW, tw = std::min(tileW, g.Width - i0);
      const std::vector<float>& texels = in.Texels[static_cast<std::size_t>(b) * tilesX + tx];
      if (hits)
      {
        for (std::size_t k = 0; k < static_cast<std::size_t>(tw) * th; ++k)
        {
          const float steps = texels[4 * (k % tw + static_cast<std::size_t>(TexelsPerPixel) * tw * (k / tw)) + 3];
          if (steps > static_cast<float>(MaxHitSteps))
          {
            vtkErrorMacro(<< "a ray has " << steps << " samples; hit points are encoded for at most "
                          << MaxHitSteps << " (raise StepFactor)");
            return false;
          }
        }
      }

      // Upload and render: the colour pass, then (hit points) the hit pass.
      const auto g0 = Clock::now();
      in.Window->SetSize(tw, th);
      if (!tex->Create2DFromRaw(static_cast<unsigned int>(TexelsPerPixel * tw),
            static_cast<unsigned int>(th), 4, VTK_FLOAT, const_cast<float*>(texels.data())))
      {
        vtkErrorMacro(<< "could not create the " << TexelsPerPixel * tw << " x " << th
                      << " ray texture (RGBA32F)");
        return false;
      }
      tex->SetMinificationFilter(vtkTextureObject::Nearest);
      tex->SetMagnificationFilter(vtkTextureObject::Nearest);
      tex->Activate();
      in.Uniforms.Unit = tex->GetTextureUnit();
      in.Uniforms.TileWidth = tw;
      in.Uniforms.Iso = iso ? 1 : 0;
      in.Uniforms.RefineSteps = o.RefineSteps;
      // With several isovalues the crossed one is not known here: keep the mapper's shading.
      in.Uniforms.Reshade = iso && prop->GetIsoSurfaceValues()->GetNumberOfContours() == 1 ? 1 : 0;
      const int passes = hits ? 2 : 1;
      for (int pass = 0; pass < passes; ++pass)
      {
        in.Uniforms.Pass = pass;
        // The mapper sends UpdateShaderEvent once its program is bound; the very first render
        // of a new shader may come without it: render again then.
        bool drawn = false;
        for (int attempt = 0; attempt < 2 && !drawn; ++attempt)
        {
          const int before = in.Uniforms.Calls;
          in.Window->Render();
          drawn = in.Uniforms.Calls > before;
        }
        if (!drawn)
        {
          tex->Deactivate();
          in.RayKey.clear();
          return this->CPUFallback(caster, rgba, hits, triangleIds, stats,
            "its shader did not build with TubeMap's replacements (VTK " VTK_VERSION ")");
        }
        ctx->MakeCurrent();
        in.Window->GetRGBACharPixelData(0, 0, tw - 1, th - 1, 0, pixels);
        const std::uint8_t* p = pixels->GetPointer(0);
        for (int y = 0; y < th; ++y)
        {
          const int j = j0 + y;
          for (int x = 0; x < tw; ++x)
          {
            const float* t0 = &texels[4 * (static_cast<std::size_t>(y) * TexelsPerPixel * tw + x)];
            const std::uint8_t* s = p + 4 * (static_cast<std::size_t>(y) * tw + x);
            const std::size_t idx = static_cast<std::size_t>(j) * g.Width + (i0 + x);
            const bool inside = t0[3] > -0.75f;
            if (!inside)
            {
              if (pass == 0)
              {
                std::uint8_t* d = rgba + 4 * idx;
                d[0] = d[1] = d[2] = d[3] = 0;
              }
              else
              {
                float* hp = hits + 3 * idx;
                hp[0] = hp[1] = hp[2] = std::numeric_limits<float>::quiet_NaN();
              }
              continue;
            }
            if (pass == 0)
            {
              // Premultiplied colour over the background.
              const double alpha = s[3] / 255.0;
              std::uint8_t* d = rgba + 4 * idx;
              for (int k = 0; k < 3; ++k)
              {
                const double v = s[k] + (1.0 - alpha) * 255.0 * this->Background[k];
                d[k] = static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, v + 0.5)));
              }
              d[3] = 255;
              if (!iso && alpha < 0.5)
              {
                ++stats.LowOpacityPixels;
              }
            }
            else
            {
              float* hp = hits + 3 * idx;
              const float* t3 = t0 + 12 * static_cast<std::size_t>(tw);
              tubemap::Vec3 hit = toWorld(t3); // X
              if (s[3] >= (FlagHit + FlagFallback) / 2)
              {
                const double T = (65536.0 * s[0] + 256.0 * s[1] + s[2]) / HitScale;
                const float* t1 = t0 + 4 * static_cast<std::size_t>(tw);
                const float at[3] = { float(t0[0] + T * t1[0]), float(t0[1] + T * t1[1]),
                  float(t0[2] + T * t1[2]) };
                hit = toWorld(at);
              }
              else if (s[3] >= (FlagFallback + FlagNone) / 2)
              {
                ++fallback;
              }
              hp[0] = float(hit[0]), hp[1] = float(hit[1]), hp[2] = float(hit[2]);
            }
          }
        }
      }
      tex->Deactivate();
      this->LastGPUSeconds += std::chrono::duration<double>(Clock::now() - g0).count();
    }
    this->UpdateProgress(static_cast<double>(b + 1) / bands);
    if (this->GetAbortExecute())
    {
      return false;
    }
  }
  stats.FallbackPixels = hits ? fallback : -1;
  return true;
}

void vtkTubeMapVolumeMapperMapRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << ", BandRows: " << this->BandRows << "\n";
  os << indent << "VolumeProperty: " << this->UserProperty << "\n";
  os << indent << "UsedFallback: " << this->UsedFallback << "\n";
}
