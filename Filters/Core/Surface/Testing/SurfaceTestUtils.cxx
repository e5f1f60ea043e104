// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceTestUtils.h"

#include "../../Common/Testing/tubemapLegacyVtkTriangles.h"

#include "tubemapError.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapPredicates2D.h"
#include "tubemapConstants.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace tubemap
{
namespace surface_test
{
namespace
{
void OrientOutward(TriMesh& mesh)
{
  double vol = 0.0;
  for (const Triangle& t : mesh.Triangles)
  {
    vol += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]]));
  }
  if (vol < 0.0)
  {
    for (Triangle& t : mesh.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
}
}

std::map<std::string, long long> ReportCounts(const MeshReport& r)
{
  return { { "BoundaryEdges", r.BoundaryEdges }, { "BoundaryLoops", r.BoundaryLoops },
    { "NonManifoldEdges", r.NonManifoldEdges }, { "NonManifoldVertices", r.NonManifoldVertices },
    { "Components", r.Components }, { "EulerCharacteristic", r.EulerCharacteristic },
    { "Genus", r.Genus }, { "MergedPoints", r.MergedPoints }, { "FlippedTriangles", r.FlippedTriangles } };
}

std::string DataFile(const std::string& relative)
{
  const std::string path = std::string(TUBEMAP_DATA_DIR) + "/" + relative;
  std::ifstream f(path);
  return f.good() ? path : std::string();
}

TriMesh ReadLegacyVtkTriangles(const std::string& path)
{
  TriMesh mesh;
  if (!test_support::ReadLegacyVtkTriangles(path, mesh))
  {
    throw Error(path + ": not a legacy VTK file of points and triangles (missing, truncated, or "
      "with a non-triangle polygon)");
  }
  return mesh;
}

Polyline3 ReadMidlinePoints(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t pos = text.find("\"points\"");
  if (pos == std::string::npos)
  {
    throw Error(path + ": no \"points\"");
  }
  pos = text.find('[', pos);
  Polyline3 points;
  int depth = 0;
  std::vector<double> values;
  for (std::size_t i = pos; i < text.size(); ++i)
  {
    const char c = text[i];
    if (c == '[')
    {
      ++depth;
      values.clear();
    }
    else if (c == ']')
    {
      if (depth == 2)
      {
        if (values.size() != 3)
        {
          throw Error(path + ": a point without 3 coordinates");
        }
        points.emplace_back(values[0], values[1], values[2]);
      }
      if (--depth == 0)
      {
        break;
      }
    }
    else if (depth == 2 && (c == '-' || (c >= '0' && c <= '9')))
    {
      char* end = nullptr;
      values.push_back(std::strtod(text.c_str() + i, &end));
      i = static_cast<std::size_t>(end - text.c_str()) - 1;
    }
  }
  return points;
}

Polyline3 ResampleByArcLength(const Polyline3& line, std::size_t count)
{
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i)
  {
    s[i] = s[i - 1] + (line[i] - line[i - 1]).norm();
  }
  Polyline3 out(count);
  std::size_t k = 0;
  for (std::size_t j = 0; j < count; ++j)
  {
    const double target = s.back() * static_cast<double>(j) / static_cast<double>(count - 1);
    while (k + 2 < line.size() && s[k + 1] < target)
    {
      ++k;
    }
    const double len = s[k + 1] - s[k];
    const double a = len > 0.0 ? std::clamp((target - s[k]) / len, 0.0, 1.0) : 0.0;
    out[j] = (1.0 - a) * line[k] + a * line[k + 1];
  }
  out.front() = line.front();
  out.back() = line.back();
  return out;
}

Polyline3 ResampleEveryMillimetre(const Polyline3& line)
{
  double len = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i)
  {
    len += (line[i] - line[i - 1]).norm();
  }
  return ResampleByArcLength(line, static_cast<std::size_t>(std::lround(len)) + 1);
}

TriMesh MakeTube(
  const Polyline3& axis, const std::function<double(double)>& radius, int around, int capRings)
{
  const std::size_t n = axis.size();
  Polyline3 tangent(n), u(n), v(n);
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3 d = axis[std::min(i + 1, n - 1)] - axis[i == 0 ? 0 : i - 1];
    tangent[i] = d.normalized();
    if (i > 0)
    {
      s[i] = s[i - 1] + (axis[i] - axis[i - 1]).norm();
    }
  }
  // Parallel transport of the ring frame, so rings do not twist.
  Vec3 seed = std::abs(tangent[0].x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  u[0] = (seed - seed.dot(tangent[0]) * tangent[0]).normalized();
  for (std::size_t i = 1; i < n; ++i)
  {
    u[i] = (u[i - 1] - u[i - 1].dot(tangent[i]) * tangent[i]).normalized();
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    v[i] = tangent[i].cross(u[i]);
  }
  TriMesh mesh;
  std::vector<std::vector<Index>> rings;
  auto addRing = [&](const Vec3& c, const Vec3& uu, const Vec3& vv, double r) {
    std::vector<Index> ring;
    for (int a = 0; a < around; ++a)
    {
      const double th = 2.0 * Pi * a / around;
      ring.push_back(static_cast<Index>(mesh.Points.size()));
      mesh.Points.push_back(c + r * (std::cos(th) * uu + std::sin(th) * vv));
    }
    rings.push_back(ring);
  };
  const double r0 = radius(0.0), r1 = radius(s.back());
  const Index apex0 = 0;
  mesh.Points.push_back(axis[0] - r0 * tangent[0]);
  for (int k = capRings - 1; k >= 1; --k)
  {
    const double phi = 0.5 * Pi * k / capRings;
    addRing(axis[0] - r0 * std::sin(phi) * tangent[0], u[0], v[0], r0 * std::cos(phi));
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    addRing(axis[i], u[i], v[i], radius(s[i]));
  }
  for (int k = 1; k < capRings; ++k)
  {
    const double phi = 0.5 * Pi * k / capRings;
    addRing(axis[n - 1] + r1 * std::sin(phi) * tangent[n - 1], u[n - 1], v[n - 1],
      r1 * std::cos(phi));
  }
  const Index apex1 = static_cast<Index>(mesh.Points.size());
  mesh.Points.push_back(axis[n - 1] + r1 * tangent[n - 1]);
  for (int a = 0; a < around; ++a)
  {
    const int b = (a + 1) % around;
    mesh.Triangles.push_back({ apex0, rings.front()[b], rings.front()[a] });
    mesh.Triangles.push_back({ apex1, rings.back()[a], rings.back()[b] });
  }
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
  {
    for (int a = 0; a < around; ++a)
    {
      const int b = (a + 1) % around;
      mesh.Triangles.push_back({ rings[r][a], rings[r][b], rings[r + 1][b] });
      mesh.Triangles.push_back({ rings[r][a], rings[r + 1][b], rings[r + 1][a] });
    }
  }
  OrientOutward(mesh);
  return mesh;
}

TriMesh MakeTorus(double R, double r, int nu, int nv)
{
  TriMesh mesh;
  auto id = [&](int i, int j) { return static_cast<Index>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
  {
    const double uu = 2.0 * Pi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double vv = 2.0 * Pi * j / nv;
      mesh.Points.emplace_back(
        (R + r * std::cos(vv)) * std::cos(uu), (R + r * std::cos(vv)) * std::sin(uu), r * std::sin(vv));
    }
  }
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      mesh.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  OrientOutward(mesh);
  return mesh;
}

TriMesh MakeVoxelSurface(const std::vector<Voxel>& voxels, int sub)
{
  std::map<std::tuple<int, int, int>, char> filled;
  for (const Voxel& v : voxels)
  {
    filled[{ v.X, v.Y, v.Z }] = 1;
  }
  TriMesh mesh;
  std::map<std::tuple<int, int, int>, Index> ids;
  auto vertex = [&](int x, int y, int z) {
    const auto key = std::make_tuple(x, y, z);
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const Index id = static_cast<Index>(mesh.Points.size());
    mesh.Points.emplace_back(double(x) / sub, double(y) / sub, double(z) / sub);
    ids[key] = id;
    return id;
  };
  const int axisU[3] = { 1, 2, 0 }, axisV[3] = { 2, 0, 1 };
  for (const Voxel& vox : voxels)
  {
    const int c[3] = { vox.X, vox.Y, vox.Z };
    for (int a = 0; a < 3; ++a)
    {
      for (int sign = -1; sign <= 1; sign += 2)
      {
        int nb[3] = { c[0], c[1], c[2] };
        nb[a] += sign;
        if (filled.count({ nb[0], nb[1], nb[2] }))
        {
          continue;
        }
        const int ua = axisU[a], va = axisV[a];
        for (int i = 0; i < sub; ++i)
        {
          for (int j = 0; j < sub; ++j)
          {
            auto corner = [&](int di, int dj) {
              int p[3] = { c[0] * sub, c[1] * sub, c[2] * sub };
              p[a] += sign > 0 ? sub : 0;
              p[ua] += i + di;
              p[va] += j + dj;
              return vertex(p[0], p[1], p[2]);
            };
            const Index q0 = corner(0, 0), q1 = corner(1, 0), q2 = corner(1, 1), q3 = corner(0, 1);
            // u x v = +axis: counter-clockwise (q0 q1 q2 q3) faces +axis.
            if (sign > 0)
            {
              mesh.Triangles.push_back({ q0, q1, q2 });
              mesh.Triangles.push_back({ q0, q2, q3 });
            }
            else
            {
              mesh.Triangles.push_back({ q0, q2, q1 });
              mesh.Triangles.push_back({ q0, q3, q2 });
            }
          }
        }
      }
    }
  }
  return mesh;
}

TriMesh MakeHandlePlate(int genus, int sub)
{
  std::vector<Voxel> voxels;
  for (int x = 0; x <= 2 * genus; ++x)
  {
    for (int y = 0; y < 3; ++y)
    {
      if (y == 1 && x % 2 == 1)
      {
        continue;
      }
      voxels.push_back({ x, y, 0 });
    }
  }
  return MakeVoxelSurface(voxels, sub);
}

TriMesh MakeTetrahedron(const Vec3& at, double size)
{
  TriMesh m;
  m.Points = { at, at + size * Vec3(1, 0, 0), at + size * Vec3(0, 1, 0), at + size * Vec3(0, 0, 1) };
  m.Triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  OrientOutward(m);
  return m;
}

void AppendMesh(TriMesh& a, const TriMesh& b)
{
  const Index off = static_cast<Index>(a.Points.size());
  a.Points.insert(a.Points.end(), b.Points.begin(), b.Points.end());
  for (Triangle t : b.Triangles)
  {
    a.Triangles.push_back({ t[0] + off, t[1] + off, t[2] + off });
  }
}

Polyline2 RandomSmoothCurve(std::mt19937_64& rng, std::size_t count, double step, double maxTurn)
{
  for (int attempt = 0; attempt < 1000; ++attempt)
  {
    const int waves = 1 + static_cast<int>(Uniform(rng) * 4);
    std::vector<double> amp(waves), freq(waves), phase(waves);
    for (int k = 0; k < waves; ++k)
    {
      amp[k] = Uniform(rng) * 2.0 - 1.0;
      freq[k] = 0.5 + Uniform(rng) * 4.0;
      phase[k] = Uniform(rng) * 2.0 * Pi;
    }
    std::vector<double> kappa(count, 0.0);
    double turn = 0.0;
    for (std::size_t i = 0; i < count; ++i)
    {
      const double x = static_cast<double>(i) / static_cast<double>(count - 1);
      for (int k = 0; k < waves; ++k)
      {
        kappa[i] += amp[k] * std::sin(2.0 * Pi * freq[k] * x + phase[k]);
      }
      turn += std::abs(kappa[i]);
    }
    const double scale = turn > 0.0 ? maxTurn * (0.3 + 0.7 * Uniform(rng)) / turn : 0.0;
    Polyline2 p(count);
    double heading = Uniform(rng) * 2.0 * Pi;
    p[0] = Vec2(Uniform(rng) * 10.0, Uniform(rng) * 10.0);
    for (std::size_t i = 1; i < count; ++i)
    {
      heading += scale * kappa[i];
      p[i] = p[i - 1] + step * Vec2(std::cos(heading), std::sin(heading));
    }
    if (FindPolygonSelfIntersections(p, false, 0).Simple())
    {
      return p;
    }
  }
  throw Error("RandomSmoothCurve: no simple curve in 1000 attempts");
}

long long BruteForcePolygonIntersections(const Polyline2& q)
{
  const long long n = static_cast<long long>(q.size());
  long long count = 0;
  for (long long i = 0; i < n; ++i)
  {
    const Vec2 &a = q[i], &b = q[(i + 1) % n];
    if (a == b)
    {
      ++count;
    }
    for (long long j = i + 1; j < n; ++j)
    {
      const Vec2 &c = q[j], &d = q[(j + 1) % n];
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      if (!neighbours)
      {
        count += SegmentsIntersect(a, b, c, d) ? 1 : 0;
      }
      else
      {
        // Shared vertex: the one both use.
        const Vec2& s = (j == i + 1) ? b : a;
        const Vec2& x = (j == i + 1) ? a : b;
        const Vec2& y = (j == i + 1) ? d : c;
        if (x != s && y != s && Orient2DSign(x, s, y) == 0 && (x - s).dot(y - s) > 0)
        {
          ++count;
        }
      }
    }
  }
  return count;
}

// The radius given per point of a resampled centerline (equal arc-length steps along `input`),
// interpolated back to the input's own points.

TubeCase MakeArcTube(double R, double L, const std::function<double(double)>& radius,
  int around, double spacing)
{
  auto at = [&](double s) {
    if (R <= 0.0)
    {
      return Vec3(s, 0.0, 0.0);
    }
    return Vec3(R * std::sin(s / R), R * (1.0 - std::cos(s / R)), 0.0);
  };
  TubeCase c;
  c.Length = L;
  const double ds = 2.0 * Pi * radius(0.0) / around;
  const int rings = std::max(2, static_cast<int>(std::lround(L / ds)) + 1);
  Polyline3 axis;
  for (int i = 0; i < rings; ++i)
  {
    axis.push_back(at(L * i / (rings - 1)));
  }
  c.Mesh = MakeTube(axis, radius, around, 6);
  const double s0 = -0.7 * radius(0.0), s1 = L + 0.7 * radius(L);
  const int m = static_cast<int>(std::lround((s1 - s0) / spacing)) + 1;
  for (int j = 0; j < m; ++j)
  {
    const double s = s0 + (s1 - s0) * j / (m - 1);
    c.S.push_back(s);
    c.Centerline.push_back(at(s));
    c.Skeleton.emplace_back(c.Centerline.back().x(), c.Centerline.back().y());
    c.TrueRadius.push_back(s >= 0.0 && s <= L ? radius(s) : std::nan(""));
  }
  return c;
}

TriMesh Scaled(const TriMesh& mesh, double s)
{
  TriMesh m = mesh;
  for (Vec3& p : m.Points)
  {
    p *= s;
  }
  return m;
}
}
}
