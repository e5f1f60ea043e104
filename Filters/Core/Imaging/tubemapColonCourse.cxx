// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapColonCourse.h"

#include "tubemapLumenCenterline.h"
#include "tubemapLumenMask.h"
#include "tubemapVoxelRuns.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace tubemap
{
namespace
{
void CheckOptions(const ColonCourseOptions& o)
{
  auto finite = [](double v, const char* name) {
    if (!std::isfinite(v))
    {
      throw Error(std::string("colon course: ") + name + " must be finite");
    }
  };
  finite(o.AirThreshold, "AirThreshold");
  finite(o.SoftTissueHU, "SoftTissueHU");
  finite(o.BoneThreshold, "BoneThreshold");
  if (!(o.SoftTissueHU > o.AirThreshold && o.BoneThreshold > o.SoftTissueHU))
  {
    throw Error("colon course: AirThreshold < SoftTissueHU < BoneThreshold is needed");
  }
  RequireAtLeast(o.MinSegmentVolume, 0.0, "colon course", "MinSegmentVolume");
  if (!(o.MaxBridgeLength > 0.0 && o.MaxBridgeLength <= 1000.0))
  {
    throw Error("colon course: MaxBridgeLength must be in (0, 1000] mm");
  }
  if (!(o.AirCost > 0.0 && o.AirCost <= 1.0))
  {
    throw Error("colon course: AirCost must be in (0, 1]");
  }
  RequireAtLeast(o.DirectionWeight, 0.0, "colon course", "DirectionWeight");
  RequireAtLeast(o.TipReach, 0.0, "colon course", "TipReach");
  RequireAbove(o.MaxArcJump, 0.0, "colon course", "MaxArcJump");
  RequireAtLeast(o.MinGap, 0.0, "colon course", "MinGap");
}

// Voxel classes for the crossing search.
constexpr std::uint8_t Free = 0;      // cost from its HU
constexpr std::uint8_t Blocked = 1;   // outside air, lungs
constexpr std::uint8_t Candidate = 2; // a candidate's air: only its tips are entered
constexpr std::uint8_t Wall = 3;      // within WallMargin of a candidate: at least soft tissue's cost
// The partial-volume rim around a candidate's air is between air and tissue in HU, so it would
// be a cheap corridor around the lumen's side to its far end; within this of a candidate's air
// (DilateByMargin) a crossing costs at least as much as soft tissue.
constexpr double WallMargin = 3.0; // mm
constexpr double DirectionSpan = 10.0; // mm of centerline that give a tip's direction

struct Piece
{
  Index Component = 0; // in the body air's labelling
  LumenCenterline Line;
  bool HasLine = false;
  bool Used = false;
  // Line's first and last points off its tips' hooks (see Trim), and the unit directions into
  // the piece from there.
  std::size_t Head = 0, Tail = 0;
  Vec3 InFront = Vec3::Zero(), InBack = Vec3::Zero();
};

// Unit direction from point `from` of `points` to the point about `span` mm on, towards the
// higher indices (step +1) or the lower (-1).
Vec3 Into(const Polyline3& points, std::size_t from, int step, double span)
{
  const Vec3& tip = points[from];
  Vec3 inner = tip;
  double walked = 0.0;
  for (std::size_t q = from; walked < span;)
  {
    if ((step > 0 && q + 1 >= points.size()) || (step < 0 && q == 0))
    {
      break;
    }
    const std::size_t next = step > 0 ? q + 1 : q - 1;
    walked += (points[next] - points[q]).norm();
    inner = points[next];
    q = next;
  }
  const Vec3 d = inner - tip;
  return d.norm() > 1e-9 ? Vec3(d / d.norm()) : Vec3::Zero();
}

// A lumen centerline starts and ends on the wall at its tips (tubemapLumenCenterline.h): at a
// collapse's flat face the tip is on the face's rim, and the path hooks from there to the axis
// over about a radius. Where a crossing joins, the hook is cut: the piece starts (ends) at
// TrimRadii x its median radius of arc from the tip, at most a third of the way in; the
// crossing runs from there, straight through the piece's air to its face.
constexpr double TrimRadii = 1.5;
// A crossing leaves (enters) a piece through the voxels within (TrimRadii + 1) radii + TipReach
// of a trimmed tip and within 45 degrees of the piece's direction there: its end face, not the
// side of the lumen beside the tip (a neighbouring loop there is not the colon's course).
constexpr double FaceCone = 0.70710678118654752;

void Trim(Piece& p)
{
  const Polyline3& pts = p.Line.Points;
  std::vector<double> r = p.Line.Radius;
  const std::size_t n = pts.size();
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(n / 2), r.end());
  const double length = TrimRadii * r[n / 2];
  const std::size_t limit = (n - 1) / 3;
  auto cut = [&](int step) {
    std::size_t q = step > 0 ? 0 : n - 1;
    double walked = 0.0;
    for (std::size_t moved = 0; moved < limit && walked < length; ++moved)
    {
      const std::size_t next = step > 0 ? q + 1 : q - 1;
      walked += (pts[next] - pts[q]).norm();
      q = next;
    }
    return q;
  };
  p.Head = cut(+1);
  p.Tail = cut(-1);
  p.InFront = Into(pts, p.Head, +1, DirectionSpan);
  p.InBack = Into(pts, p.Tail, -1, DirectionSpan);
}

void Reverse(Piece& p)
{
  LumenCenterline& c = p.Line;
  std::reverse(c.Points.begin(), c.Points.end());
  std::reverse(c.Radius.begin(), c.Radius.end());
  std::reverse(c.VoxelPath.begin(), c.VoxelPath.end());
  const std::size_t last = c.Points.size() - 1, head = p.Head;
  p.Head = last - p.Tail;
  p.Tail = last - head;
  std::swap(p.InFront, p.InBack);
}

struct Hit
{
  bool Found = false;
  double Score = std::numeric_limits<double>::infinity();
  std::size_t PieceIndex = 0;
  bool AtBack = false;   // entered at the piece's tail
  Index Entry = -1;      // grid index of the piece's voxel reached
};

template <class T>
class CourseSearch
{
public:
  CourseSearch(const T* hu, const ImagingGrid& grid, const ColonCourseOptions& o,
    const std::vector<std::uint8_t>& cls, const BodyAir& body, const std::vector<Index>& pieceOf,
    std::vector<Piece>& pieces)
    : HU(hu)
    , Grid(grid)
    , O(o)
    , Class(cls)
    , Body(body)
    , PieceOf(pieceOf)
    , Pieces(pieces)
  {
    int q = 0;
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          if (di == 0 && dj == 0 && dk == 0)
          {
            continue;
          }
          this->D[q][0] = di;
          this->D[q][1] = dj;
          this->D[q][2] = dk;
          this->Length[q] = (grid.Direction *
            grid.Spacing.cwiseProduct(Vec3(di, dj, dk))).norm();
          ++q;
        }
  }

  // Cost per mm of voxel v of class c (Free or Wall; a candidate's voxel: air), < 0 where
  // impassable.
  double Cost(Index v, std::uint8_t c) const
  {
    if (c == Candidate)
    {
      return this->O.AirCost;
    }
    const double cost = this->Cost(v);
    return c == Wall && cost >= 0.0 ? std::max(1.0, cost) : cost;
  }

  // Cost per mm of voxel v from its HU, < 0 where impassable (step 2).
  double Cost(Index v) const
  {
    const double h = static_cast<double>(this->HU[v]);
    if (h < this->O.AirThreshold)
    {
      return this->O.AirCost;
    }
    if (h < this->O.SoftTissueHU)
    {
      return this->O.AirCost + (1.0 - this->O.AirCost) * (h - this->O.AirThreshold) /
        (this->O.SoftTissueHU - this->O.AirThreshold);
    }
    if (h < this->O.BoneThreshold)
    {
      return 1.0 + 2.0 * (h - this->O.SoftTissueHU) / (this->O.BoneThreshold - this->O.SoftTissueHU);
    }
    return -1.0;
  }

  // The best hit from the chain's end: point `end` of piece `current` (radius `radius`),
  // heading `heading`. The search starts from the piece's voxels within radius + TipReach of
  // `end`, each at the cost of a straight line from `end` through soft tissue (so that the
  // crossing leaves the face where the axis meets it); `path` receives the crossing's voxels,
  // from the piece's voxel it leaves to the last one before the hit.
  Hit Search(const Vec3& end, double radius, std::size_t current, const Vec3& heading,
    std::vector<Index>& path)
  {
    const auto& dims = this->Grid.Dimensions;
    const Vec3 ci = this->Grid.ContinuousIndex(end);
    const double reach = (TrimRadii + 1.0) * radius + this->O.TipReach;
    Index e[3], lo[3], hi[3], n[3], slo[3], shi[3];
    for (int a = 0; a < 3; ++a)
    {
      e[a] = std::clamp<Index>(static_cast<Index>(std::llround(ci[a])), 0, dims[a] - 1);
      const Index ext = static_cast<Index>(std::ceil((this->O.MaxBridgeLength + reach) / this->Grid.Spacing[a]));
      const Index sext = static_cast<Index>(std::ceil(reach / this->Grid.Spacing[a]));
      lo[a] = std::max<Index>(0, e[a] - ext);
      hi[a] = std::min<Index>(dims[a] - 1, e[a] + ext);
      slo[a] = std::max<Index>(0, e[a] - sext);
      shi[a] = std::min<Index>(dims[a] - 1, e[a] + sext);
      n[a] = hi[a] - lo[a] + 1;
    }
    const std::size_t boxCount = static_cast<std::size_t>(n[0] * n[1] * n[2]);
    this->Dist.assign(boxCount, std::numeric_limits<float>::infinity());
    this->Pred.assign(boxCount, 255);
    auto local = [&](Index i, Index j, Index k) {
      return static_cast<std::size_t>((i - lo[0]) + n[0] * ((j - lo[1]) + n[1] * (k - lo[2])));
    };
    using Item = std::pair<float, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (Index k = slo[2]; k <= shi[2]; ++k)
      for (Index j = slo[1]; j <= shi[1]; ++j)
        for (Index i = slo[0]; i <= shi[0]; ++i)
        {
          const Index v = this->Grid.Linear(i, j, k);
          const Vec3 x = this->Grid.Point(i, j, k) - end;
          const double d = x.norm();
          if (this->Class[static_cast<std::size_t>(v)] == Candidate && d <= reach &&
            x.dot(heading) >= FaceCone * d && this->PieceAt(i, j, k) == static_cast<Index>(current))
          {
            const float cost = static_cast<float>(this->O.AirCost * d);
            this->Dist[local(i, j, k)] = cost;
            queue.push({ cost, static_cast<std::uint32_t>(local(i, j, k)) });
          }
        }
    Hit best;
    std::size_t bestLast = 0;
    while (!queue.empty())
    {
      const Item top = queue.top();
      queue.pop();
      const std::size_t u = top.second;
      if (top.first > this->Dist[u])
      {
        continue;
      }
      if (top.first > std::min(this->O.MaxBridgeLength, best.Score))
      {
        break;
      }
      const Index ui = lo[0] + static_cast<Index>(u % n[0]);
      const Index uj = lo[1] + static_cast<Index>((u / n[0]) % n[1]);
      const Index uk = lo[2] + static_cast<Index>(u / (n[0] * n[1]));
      const Index uv = this->Grid.Linear(ui, uj, uk);
      const double cu = this->Cost(uv, this->Class[static_cast<std::size_t>(uv)]);
      for (int q = 0; q < 26; ++q)
      {
        const Index vi = ui + this->D[q][0], vj = uj + this->D[q][1], vk = uk + this->D[q][2];
        if (vi < lo[0] || vj < lo[1] || vk < lo[2] || vi > hi[0] || vj > hi[1] || vk > hi[2])
        {
          continue;
        }
        const Index vv = this->Grid.Linear(vi, vj, vk);
        const std::uint8_t c = this->Class[static_cast<std::size_t>(vv)];
        if (c == Blocked)
        {
          continue;
        }
        if (c == Candidate)
        {
          if (this->Consider(vi, vj, vk, vv, top.first + 0.5 * this->Length[q] * (cu + this->O.AirCost),
                end, heading, best))
          {
            bestLast = u;
          }
          continue;
        }
        const double cv = this->Cost(vv, c);
        if (cv < 0.0)
        {
          continue;
        }
        const float d = static_cast<float>(top.first + 0.5 * this->Length[q] * (cu + cv));
        const std::size_t v = local(vi, vj, vk);
        if (d < this->Dist[v])
        {
          this->Dist[v] = d;
          this->Pred[v] = static_cast<std::uint8_t>(q);
          queue.push({ d, static_cast<std::uint32_t>(v) });
        }
      }
    }
    path.clear();
    if (best.Found)
    {
      for (std::size_t v = bestLast;;)
      {
        const Index i = lo[0] + static_cast<Index>(v % n[0]);
        const Index j = lo[1] + static_cast<Index>((v / n[0]) % n[1]);
        const Index k = lo[2] + static_cast<Index>(v / (n[0] * n[1]));
        path.push_back(this->Grid.Linear(i, j, k));
        const int q = this->Pred[v];
        if (q == 255)
        {
          break;
        }
        v = local(i - this->D[q][0], j - this->D[q][1], k - this->D[q][2]);
      }
      std::reverse(path.begin(), path.end());
    }
    return best;
  }

private:
  Index PieceAt(Index i, Index j, Index k) const
  {
    const Index run = this->Body.Air.Find(i, j, k);
    return run < 0 ? -1 : this->PieceOf[this->Body.Components.RunComponent[static_cast<std::size_t>(run)]];
  }

  // A candidate's voxel (vi, vj, vk) reached at `cost`: a hit when its piece is unused, has a
  // centerline and the voxel lies within radius + TipReach of one of its trimmed tips, the cost
  // completed by a straight line to that tip (as the search's start). True when it is the best.
  bool Consider(Index vi, Index vj, Index vk, Index vv, double cost, const Vec3& end,
    const Vec3& heading, Hit& best) const
  {
    const Index p = this->PieceAt(vi, vj, vk);
    if (p < 0)
    {
      return false;
    }
    const Piece& piece = this->Pieces[static_cast<std::size_t>(p)];
    if (piece.Used || !piece.HasLine)
    {
      return false;
    }
    const Vec3 x = this->Grid.Point(vi, vj, vk);
    const Vec3& front = piece.Line.Points[piece.Head];
    const Vec3& back = piece.Line.Points[piece.Tail];
    // On the face beyond a trimmed tip: within its reach and its cone (as the search's start).
    auto onFace = [&](const Vec3& tip, double radius, const Vec3& into) {
      const Vec3 y = x - tip;
      const double d = y.norm();
      return d <= (TrimRadii + 1.0) * radius + this->O.TipReach && -y.dot(into) >= FaceCone * d;
    };
    const double df = (x - front).norm(), db = (x - back).norm();
    const bool inFront = onFace(front, piece.Line.Radius[piece.Head], piece.InFront);
    const bool inBack = onFace(back, piece.Line.Radius[piece.Tail], piece.InBack);
    if (!inFront && !inBack)
    {
      return false;
    }
    const bool atBack = inBack && (!inFront || db < df);
    const Vec3& tip = atBack ? back : front;
    const Vec3& into = atBack ? piece.InBack : piece.InFront;
    Vec3 d = tip - end;
    const double len = d.norm();
    double turn = 0.0;
    if (len > 1e-9)
    {
      d /= len;
      turn = (1.0 - heading.dot(d)) + (1.0 - d.dot(into));
    }
    const double score =
      (cost + this->O.AirCost * (atBack ? db : df)) * (1.0 + this->O.DirectionWeight * turn / 4.0);
    if (!(score < best.Score))
    {
      return false;
    }
    best.Found = true;
    best.Score = score;
    best.PieceIndex = static_cast<std::size_t>(p);
    best.AtBack = atBack;
    best.Entry = vv;
    return true;
  }

  const T* HU;
  const ImagingGrid& Grid;
  const ColonCourseOptions& O;
  const std::vector<std::uint8_t>& Class;
  const BodyAir& Body;
  const std::vector<Index>& PieceOf;
  std::vector<Piece>& Pieces;
  int D[26][3];
  double Length[26];
  std::vector<float> Dist;
  std::vector<std::uint8_t> Pred;
};

// Appends `next` from point `from` on to `chain` across the crossing `points` (from the chain's
// last point to next's point `from`, both included), smoothed as a centerline; returns the
// chain's point indices of the crossing's two ends.
std::pair<std::size_t, std::size_t> Append(LumenCenterline& chain, const Polyline3& points,
  const LumenCenterline& next, std::size_t from)
{
  const Polyline3 crossing = points.size() >= 2 && (points.back() - points.front()).norm() > 1e-9
    ? SmoothAndResample(points, 2.0, 1.0)
    : points;
  const std::size_t start = chain.Points.size() - 1;
  const double r0 = chain.Radius.back(), r1 = next.Radius[from];
  const std::size_t m = crossing.size();
  for (std::size_t q = 1; q + 1 < m; ++q)
  {
    const double t = static_cast<double>(q) / static_cast<double>(m - 1);
    chain.Points.push_back(crossing[q]);
    chain.Radius.push_back((1.0 - t) * r0 + t * r1);
  }
  const std::size_t to = chain.Points.size();
  chain.Points.insert(chain.Points.end(), next.Points.begin() + static_cast<std::ptrdiff_t>(from),
    next.Points.end());
  chain.Radius.insert(chain.Radius.end(), next.Radius.begin() + static_cast<std::ptrdiff_t>(from),
    next.Radius.end());
  chain.VoxelPath.insert(chain.VoxelPath.end(), points.begin() + 1, points.end() - 1);
  chain.VoxelPath.insert(chain.VoxelPath.end(), next.VoxelPath.begin(), next.VoxelPath.end());
  chain.LumenVoxels += next.LumenVoxels;
  chain.MaxDistance = std::max(chain.MaxDistance, next.MaxDistance);
  return { start, to };
}

template <class T>
ColonSegments CourseImpl(const T* hu, const ImagingGrid& grid, const ColonCourseOptions& options,
  const ProgressCallback& progress)
{
  grid.Validate();
  CheckOptions(options);
  if (!hu)
  {
    throw Error("colon course: no CT");
  }
  auto range = [&progress](double a, double b) -> ProgressCallback {
    if (!progress)
    {
      return {};
    }
    return [&progress, a, b](double f) { return progress(a + (b - a) * f); };
  };
  // 1. The air inside the body and the candidates.
  LumenSegmentationOptions lo;
  lo.AirThreshold = options.AirThreshold;
  lo.Connectivity = options.Connectivity;
  lo.Threads = options.Threads;
  LumenSegmentationReport bodyReport;
  BodyAir body;
  try
  {
    body = FindBodyAir(hu, grid, lo, bodyReport, range(0.0, 0.15));
  }
  catch (const Aborted&)
  {
    throw;
  }
  catch (const Error& e)
  {
    throw Error(std::string("colon course: ") + e.what());
  }
  const Index C = body.Components.Components;
  const double voxelVolume = grid.Spacing.prod() * std::abs(grid.Direction.determinant());
  ColonSegments out;
  std::vector<Piece> pieces;
  std::vector<Index> pieceOf(static_cast<std::size_t>(C), -1);
  for (Index c = 0; c < C; ++c)
  {
    if (!body.Inside[static_cast<std::size_t>(c)])
    {
      continue;
    }
    if (static_cast<double>(body.Components.ComponentVoxels[static_cast<std::size_t>(c)]) *
        voxelVolume < options.MinSegmentVolume)
    {
      ++out.SmallComponents;
      continue;
    }
    pieceOf[static_cast<std::size_t>(c)] = static_cast<Index>(pieces.size());
    Piece p;
    p.Component = c;
    pieces.push_back(p);
  }
  // One candidate is a colon without a collapse (one segment, no gap): nothing to chain, but
  // a valid course, so that a whole-colon map of a fully distended colon is its single map.
  if (pieces.empty())
  {
    std::ostringstream msg;
    msg << "colon course: no air component of at least " << options.MinSegmentVolume / 1000.0
        << " mL inside the body (" << out.SmallComponents << " smaller)";
    throw Error(msg.str());
  }

  // Each candidate's centerline, on a mask holding that candidate only.
  const int threads = options.Threads > 0 ? options.Threads : ImagingThreadCount();
  {
    std::vector<std::uint8_t> one(static_cast<std::size_t>(grid.VoxelCount()), 0);
    std::vector<std::uint8_t> selected(static_cast<std::size_t>(C), 0);
    CenterlineOptions co;
    co.Threads = options.Threads;
    for (std::size_t q = 0; q < pieces.size(); ++q)
    {
      Piece& p = pieces[q];
      selected[static_cast<std::size_t>(p.Component)] = 1;
      PaintRuns(body.Air, &body.Components, &selected, one.data(), 1, threads);
      try
      {
        p.Line = ExtractLumenCenterline(one.data(), grid, co,
          range(0.15 + 0.45 * q / pieces.size(), 0.15 + 0.45 * (q + 1) / pieces.size()));
        p.HasLine = p.Line.Points.size() >= 2;
      }
      catch (const Aborted&)
      {
        throw;
      }
      catch (const Error&)
      {
        p.HasLine = false; // too small or thin for a path: not chainable
      }
      PaintRuns(body.Air, &body.Components, &selected, one.data(), 0, threads);
      selected[static_cast<std::size_t>(p.Component)] = 0;
      if (p.HasLine)
      {
        Trim(p);
      }
    }
  }
  std::size_t first = pieces.size();
  for (std::size_t q = 0; q < pieces.size(); ++q)
  {
    if (pieces[q].HasLine &&
      (first == pieces.size() || pieces[q].Line.Points.front().z() < pieces[first].Line.Points.front().z()))
    {
      first = q;
    }
  }
  if (first == pieces.size())
  {
    throw Error("colon course: no air component inside the body has a centerline");
  }

  // 2. The chain.
  std::vector<std::uint8_t> cls(static_cast<std::size_t>(grid.VoxelCount()), Free);
  {
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(C), 0), candidate(static_cast<std::size_t>(C), 0);
    for (Index c = 0; c < C; ++c)
    {
      blocked[static_cast<std::size_t>(c)] = body.Inside[static_cast<std::size_t>(c)] ? 0 : 1;
      candidate[static_cast<std::size_t>(c)] = pieceOf[static_cast<std::size_t>(c)] >= 0 ? 1 : 0;
    }
    PaintRuns(body.Air, &body.Components, &blocked, cls.data(), Blocked, threads);
    std::vector<std::uint8_t> near(cls.size(), 0);
    PaintRuns(body.Air, &body.Components, &candidate, near.data(), 1, threads);
    DilateByMargin(near.data(), grid, WallMargin, threads);
    for (std::size_t v = 0; v < cls.size(); ++v)
    {
      if (near[v] && cls[v] == Free)
      {
        cls[v] = Wall;
      }
    }
    PaintRuns(body.Air, &body.Components, &candidate, cls.data(), Candidate, threads);
  }
  // The lowest tip first (the centerline runs from its lower tip). `dropEnd`: the points of
  // the chain's last piece beyond its trimmed tail, cut when a crossing joins there.
  std::vector<std::size_t> order{ first };
  pieces[first].Used = true;
  LumenCenterline chain = pieces[first].Line;
  std::size_t dropEnd = pieces[first].Line.Points.size() - 1 - pieces[first].Tail;
  // Per crossing: its first and last point in the chain, and where its tissue part begins and
  // ends, as fractions of its length.
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::pair<double, double>>> bridges;
  CourseSearch<T> search(hu, grid, options, cls, body, pieceOf, pieces);
  std::vector<Index> path;
  auto pointOf = [&grid](Index v) {
    const auto& d = grid.Dimensions;
    return grid.Point(v % d[0], (v / d[0]) % d[1], v / (d[0] * d[1]));
  };
  std::size_t steps = 1;
  // Chains from the chain's last piece on while a hit is found.
  auto extend = [&]() {
  for (; steps < pieces.size(); ++steps)
  {
    const std::size_t endIndex = chain.Points.size() - 1 - dropEnd;
    const Vec3 end = chain.Points[endIndex];
    const Vec3 heading = -Into(chain.Points, endIndex, -1, DirectionSpan);
    const Hit hit = search.Search(end, chain.Radius[endIndex], order.back(), heading, path);
    ReportProgress(progress, 0.6 + 0.3 * steps / pieces.size());
    if (!hit.Found)
    {
      break;
    }
    Piece& next = pieces[hit.PieceIndex];
    next.Used = true;
    if (hit.AtBack)
    {
      Reverse(next);
    }
    chain.Points.resize(endIndex + 1);
    chain.Radius.resize(endIndex + 1);
    // The crossing: through the piece's air to its face (path[0]), the tissue, the next piece's
    // face (hit.Entry) and its air to its trimmed head. The bridge is the tissue part, as the
    // fractions of the crossing's length where it leaves and enters air.
    Polyline3 crossing{ end };
    double walked = 0.0, leave = 0.0, enter = 0.0;
    auto add = [&](const Vec3& x) {
      if ((x - crossing.back()).norm() > 1e-9)
      {
        walked += (x - crossing.back()).norm();
        crossing.push_back(x);
      }
    };
    for (Index v : path)
    {
      add(pointOf(v));
      if (crossing.size() == 2 || v == path.front())
      {
        leave = walked;
      }
    }
    add(pointOf(hit.Entry));
    enter = walked;
    add(next.Line.Points[next.Head]);
    const auto ends = Append(chain, crossing, next.Line, next.Head);
    bridges.push_back({ ends, walked > 0.0 ? std::make_pair(leave / walked, enter / walked)
                                           : std::make_pair(0.0, 1.0) });
    dropEnd = next.Line.Points.size() - 1 - next.Tail;
    order.push_back(hit.PieceIndex);
  }
  };
  auto reverseChain = [&]() {
    const std::size_t n = chain.Points.size();
    std::reverse(chain.Points.begin(), chain.Points.end());
    std::reverse(chain.Radius.begin(), chain.Radius.end());
    std::reverse(chain.VoxelPath.begin(), chain.VoxelPath.end());
    for (auto& b : bridges)
    {
      b = { { n - 1 - b.first.second, n - 1 - b.first.first },
        { 1.0 - b.second.second, 1.0 - b.second.first } };
    }
    std::reverse(bridges.begin(), bridges.end());
    std::reverse(order.begin(), order.end());
  };
  extend();
  // Then backwards from the first piece's other tip (the lowest tip need not be an end of the
  // colon's air: a CT slab cuts the colon, a rectum may be collapsed), prepended.
  reverseChain();
  dropEnd = pieces[first].Head;
  extend();
  reverseChain();
  chain.ArcLength.assign(chain.Points.size(), 0.0);
  for (std::size_t i = 1; i < chain.Points.size(); ++i)
  {
    chain.ArcLength[i] = chain.ArcLength[i - 1] + (chain.Points[i] - chain.Points[i - 1]).norm();
  }
  chain.Length = chain.ArcLength.back();
  chain.Start = chain.Points.front();
  chain.End = chain.Points.back();
  chain.ComponentVoxels = 0;
  chain.Timing.clear();
  for (const auto& b : bridges)
  {
    const double a0 = chain.ArcLength[b.first.first], a1 = chain.ArcLength[b.first.second];
    out.Bridges.emplace_back(a0 + b.second.first * (a1 - a0), a0 + b.second.second * (a1 - a0));
  }
  out.Centerline = std::move(chain);

  // 3. The segments on the chain's centerline, as on a label's.
  std::vector<Index> segmentOf(static_cast<std::size_t>(C), -1);
  for (std::size_t q : order)
  {
    segmentOf[static_cast<std::size_t>(pieces[q].Component)] = static_cast<Index>(out.Segments.size());
    ColonSegment s;
    s.Voxels = body.Components.ComponentVoxels[static_cast<std::size_t>(pieces[q].Component)];
    s.Volume = static_cast<double>(s.Voxels) * voxelVolume;
    out.Segments.push_back(s);
  }
  for (const Piece& p : pieces)
  {
    if (!p.Used)
    {
      ++out.LeftOutComponents;
      out.LeftOutVolume +=
        static_cast<double>(body.Components.ComponentVoxels[static_cast<std::size_t>(p.Component)]) * voxelVolume;
    }
  }
  // The seed points as with a label; the intervals from the chain itself: a crossing may run
  // beside its segments' air (along a tapered end, through the fat beside a face), where their
  // voxels' nearest centerline points would stretch them over the crossing.
  ProjectColonSegments(body.Air, body.Components, segmentOf, grid, options.MaxArcJump, out,
    range(0.9, 1.0));
  for (std::size_t q = 0; q < out.Segments.size(); ++q)
  {
    out.Segments[q].StartArc = q == 0 ? 0.0 : out.Bridges[q - 1].second;
    out.Segments[q].EndArc = q + 1 == out.Segments.size() ? out.ColonLength() : out.Bridges[q].first;
  }
  OrderColonSegments(out, options.MinGap);
  ReportProgress(progress, 1.0);
  return out;
}
}

ColonSegments FindColonCourse(const float* hu, const ImagingGrid& grid,
  const ColonCourseOptions& options, const ProgressCallback& progress)
{
  return CourseImpl(hu, grid, options, progress);
}

ColonSegments FindColonCourse(const std::int16_t* hu, const ImagingGrid& grid,
  const ColonCourseOptions& options, const ProgressCallback& progress)
{
  return CourseImpl(hu, grid, options, progress);
}

ColonSegments FindColonCourse(const double* hu, const ImagingGrid& grid,
  const ColonCourseOptions& options, const ProgressCallback& progress)
{
  return CourseImpl(hu, grid, options, progress);
}
}
