// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapColonPhantom.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <utility>

namespace tubemap
{
// Members are declared in dependency order: the wall and the sampler keep references to the
// centerline (and the sampler to the wall), so the state lives at a fixed address on the heap.
struct ColonPhantom::State
{
  PhantomParameters Parameters;
  std::shared_ptr<const State> Supine; // a prone phantom's supine one, else null
  PhantomDeformation Deformation;
  double DeformationScale = 0.0;
  double RadiusScale = 0.0;
  PhantomCenterline Centerline;
  PhantomMaterialMap Map;
  PhantomWall Wall;
  PhantomVolumeSampler Sampler;
  Vec3 Lo, Hi;

  explicit State(const PhantomParameters& p)
    : Parameters(p)
    , Centerline(p)
    , Wall(this->Centerline, p)
    , Sampler(this->Centerline, this->Wall, p)
  {
    this->ComputeBounds();
  }

  // The prone scan of supine (the wall refers to the supine wall, kept alive by Supine).
  explicit State(const std::shared_ptr<const State>& supine)
    : Parameters(supine->Parameters)
    , Supine(supine)
    , Deformation(DrawProneDeformation(
        supine->Parameters.Seed, supine->Centerline.ControlPoints().size()))
    , Centerline(BuildProneCenterline(supine->Centerline, this->Deformation,
        supine->Parameters.WallThickness, this->DeformationScale, &this->RadiusScale))
    , Map(supine->Centerline, this->Centerline, this->Deformation)
    , Wall(this->Centerline, supine->Wall, this->Map)
    , Sampler(this->Centerline, this->Wall, supine->Parameters)
  {
    this->ComputeBounds();
  }

  void ComputeBounds()
  {
    // Bounds: every sweep sample's disc of radius R + wall thickness, and the two end caps'
    // spheres (a conservative box: discs are bounded by spheres).
    const double t = this->Parameters.WallThickness;
    const Polyline3& pts = this->Centerline.SamplePoints();
    const double h = this->Centerline.SampleSpacing();
    this->Lo = pts[0];
    this->Hi = pts[0];
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
      const double r = this->Centerline.RadiusAt(static_cast<double>(i) * h) + t;
      this->Lo = this->Lo.cwiseMin(pts[i] - Vec3::Constant(r));
      this->Hi = this->Hi.cwiseMax(pts[i] + Vec3::Constant(r));
    }
  }
};

ColonPhantom::ColonPhantom(const PhantomParameters& parameters)
  : Impl(std::make_shared<const State>(parameters))
{
}

const PhantomParameters& ColonPhantom::Parameters() const
{
  return this->Impl->Parameters;
}

const Polyline3& ColonPhantom::Centerline() const
{
  return this->Impl->Centerline.Points();
}

const std::vector<double>& ColonPhantom::Radius() const
{
  return this->Impl->Centerline.Radius();
}

const std::vector<double>& ColonPhantom::CenterlineArcLength() const
{
  return this->Impl->Centerline.ArcLength();
}

double ColonPhantom::Length() const
{
  return this->Impl->Centerline.Length();
}

const std::vector<PhantomSegment>& ColonPhantom::Segments() const
{
  return this->Impl->Centerline.Segments();
}

const PhantomCenterline& ColonPhantom::CenterlineModel() const
{
  return this->Impl->Centerline;
}

const std::vector<Polyp>& ColonPhantom::Polyps() const
{
  return this->Impl->Wall.Polyps();
}

const std::vector<HaustralFold>& ColonPhantom::Folds() const
{
  return this->Impl->Wall.Folds();
}

const PhantomWall& ColonPhantom::Wall() const
{
  return this->Impl->Wall;
}

const std::vector<PhantomCollapse>& ColonPhantom::Collapses() const
{
  return this->Impl->Sampler.Collapses();
}

const std::vector<PhantomFluidPool>& ColonPhantom::FluidPools() const
{
  return this->Impl->Sampler.FluidPools();
}

TriMesh ColonPhantom::Surface(const ProgressCallback& progress) const
{
  return this->SurfaceWithAttributes(progress).Mesh;
}

PhantomSurface ColonPhantom::SurfaceWithAttributes(const ProgressCallback& progress) const
{
  const PhantomParameters& p = this->Impl->Parameters;
  return this->SurfaceWithAttributes(p.RingSpacing, p.VerticesPerRing, progress);
}

PhantomSurface ColonPhantom::SurfaceWithAttributes(
  double ringSpacing, int verticesPerRing, const ProgressCallback& progress) const
{
  return BuildPhantomSurface(
    this->Impl->Centerline, this->Impl->Wall, ringSpacing, verticesPerRing, progress);
}

void ColonPhantom::SampleVolume(
  const VolumeGrid& grid, float* hu, double noiseSigma, const ProgressCallback& progress) const
{
  this->Impl->Sampler.Sample(grid, hu, noiseSigma, progress);
}

void ColonPhantom::SampleVolume(const VolumeGrid& grid, std::int16_t* hu, double noiseSigma,
  const ProgressCallback& progress) const
{
  this->Impl->Sampler.Sample(grid, hu, noiseSigma, progress);
}

std::vector<float> ColonPhantom::SampleVolume(
  const VolumeGrid& grid, double noiseSigma, const ProgressCallback& progress) const
{
  grid.Validate();
  std::vector<float> hu;
  try
  {
    hu.resize(static_cast<std::size_t>(grid.VoxelCount()));
  }
  catch (const std::bad_alloc&)
  {
    throw Error("phantom volume: a grid of " + std::to_string(grid.VoxelCount()) +
      " voxels does not fit in memory");
  }
  this->Impl->Sampler.Sample(grid, hu.data(), noiseSigma, progress);
  return hu;
}

double ColonPhantom::SampleHU(const Vec3& point, double voxelSize) const
{
  return this->Impl->Sampler.SampleHU(point, voxelSize);
}

double ColonPhantom::LumenDistance(const Vec3& point) const
{
  return this->Impl->Sampler.LumenDistance(point);
}

void ColonPhantom::Bounds(Vec3& lo, Vec3& hi) const
{
  lo = this->Impl->Lo;
  hi = this->Impl->Hi;
}

VolumeGrid ColonPhantom::DefaultGrid(double spacing, double margin) const
{
  return AxisAlignedVolumeGrid(this->Impl->Lo, this->Impl->Hi, spacing, margin);
}
}

namespace tubemap
{
ColonPhantom::ColonPhantom(std::shared_ptr<const State> state)
  : Impl(std::move(state))
{
}

ColonPhantom ColonPhantom::Prone() const
{
  if (this->IsProne())
  {
    throw Error("phantom: Prone() of a phantom that is already the prone scan");
  }
  if (this->Impl->Parameters.CollapsedSegments > 0 || this->Impl->Parameters.FluidPools > 0)
  {
    throw Error("phantom: the prone scan of a phantom with collapsed segments or fluid pools is "
                "not supported");
  }
  return ColonPhantom(std::make_shared<const State>(this->Impl));
}

double ColonPhantom::RadiusChangeScale() const
{
  return this->Impl->RadiusScale;
}

bool ColonPhantom::IsProne() const
{
  return this->Impl->Supine != nullptr;
}

double ColonPhantom::DeformationScale() const
{
  return this->Impl->DeformationScale;
}

const PhantomMaterialMap& ColonPhantom::MaterialMap() const
{
  return this->Impl->Map;
}

Vec3 ColonPhantom::CorrespondingPoint(double supineArc, double supineAngle, double offset) const
{
  const State& st = *this->Impl;
  const double sp = st.Map.ToProne(supineArc);
  const double theta = supineAngle + st.Map.Twist(supineArc);
  const PhantomFrame f = st.Centerline.FrameAt(sp);
  const double r = st.Wall.Radius(sp, theta);
  return f.Origin + (r + offset) * (std::cos(theta) * f.Normal + std::sin(theta) * f.Binormal);
}

Polyline3 ColonPhantom::CorrespondingSurfacePoints(const PhantomSurface& supine) const
{
  if (!this->IsProne())
  {
    throw Error("phantom: CorrespondingSurfacePoints needs the prone phantom");
  }
  const State& st = *this->Impl;
  const PhantomCenterline& sc = st.Supine->Centerline;
  const Index n = static_cast<Index>(supine.Mesh.Points.size());
  if (static_cast<Index>(supine.VertexArcLength.size()) != n ||
    static_cast<Index>(supine.VertexAngle.size()) != n)
  {
    throw Error("phantom: the supine surface has no arc length / angle per vertex");
  }
  Polyline3 out(static_cast<std::size_t>(n));
  const double L = sc.Length();
  for (Index i = 0; i < n; ++i)
  {
    const double s = supine.VertexArcLength[i];
    const double theta = supine.VertexAngle[i];
    if (i < supine.BodyVertexCount)
    {
      out[i] = this->CorrespondingPoint(s, theta);
      continue;
    }
    // Cap vertex: keep its place on the hemisphere, scaled by the end radius' change.
    const bool anus = s < 0.5 * L;
    const double end = anus ? 0.0 : L;
    const PhantomFrame f = sc.FrameAt(end);
    const Vec3 v = supine.Mesh.Points[i] - f.Origin;
    const double z = v.dot(f.Tangent);
    const double rho = (v - z * f.Tangent).norm();
    const double proneEnd = anus ? 0.0 : st.Centerline.Length();
    const PhantomFrame g = st.Centerline.FrameAt(proneEnd);
    const double k = st.Centerline.RadiusAt(proneEnd) / sc.RadiusAt(end);
    const double t = theta + st.Map.Twist(end);
    out[i] = g.Origin + k * (z * g.Tangent + rho * (std::cos(t) * g.Normal + std::sin(t) * g.Binormal));
  }
  return out;
}
}
