// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapCenterlineTree.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>

namespace tubemap
{
namespace
{
std::string Mm(double v)
{
  std::ostringstream s;
  s.precision(4);
  s << v << " mm";
  return s.str();
}

std::string Name(Index i)
{
  return "polyline " + std::to_string(i);
}

// Checks one input polyline and drops repeated consecutive points (with their radius).
CenterlinePolyline CleanPolyline(const CenterlinePolyline& in, Index i)
{
  const std::size_t n = in.Points.size();
  if (n < 2)
  {
    throw Error("centerline tree: " + Name(i) + " has " + std::to_string(n) +
      " point" + (n == 1 ? "" : "s") + "; at least 2 are needed");
  }
  if (!in.Radius.empty() && in.Radius.size() != n)
  {
    throw Error("centerline tree: " + Name(i) + " has " + std::to_string(n) + " points but " +
      std::to_string(in.Radius.size()) + " radius values");
  }
  CenterlinePolyline out;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!in.Points[k].allFinite())
    {
      throw Error("centerline tree: " + Name(i) + " point " + std::to_string(k) +
        " is not finite");
    }
    if (!in.Radius.empty() && !(std::isfinite(in.Radius[k]) && in.Radius[k] >= 0.0))
    {
      throw Error("centerline tree: " + Name(i) + " radius " + std::to_string(k) +
        " is negative or not finite");
    }
    if (k > 0 && in.Points[k] == out.Points.back())
    {
      continue;
    }
    out.Points.push_back(in.Points[k]);
    if (!in.Radius.empty())
    {
      out.Radius.push_back(in.Radius[k]);
    }
  }
  if (out.Points.size() < 2)
  {
    throw Error("centerline tree: " + Name(i) + " has zero length (all its points coincide)");
  }
  return out;
}

// Closest point of q on segment [a, b]: parameter in [0, 1] and distance.
double ClosestOnSegment(const Vec3& q, const Vec3& a, const Vec3& b, double& t)
{
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  t = dd > 0.0 ? std::clamp((q - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - q).norm();
}

// The tree while it is built: nodes and segments in creation order, linked both ways.
struct WorkTree
{
  std::vector<CenterlineTreeNode> Nodes;
  std::vector<CenterlineTreeSegment> Segments;

  Index AddNode(const Vec3& p)
  {
    CenterlineTreeNode n;
    n.Position = p;
    this->Nodes.push_back(n);
    return static_cast<Index>(this->Nodes.size()) - 1;
  }
  Index AddSegment(Index start, Index end, CenterlineTreeSegment seg)
  {
    seg.StartNode = start;
    seg.EndNode = end;
    seg.Points.front() = this->Nodes[start].Position;
    seg.Points.back() = this->Nodes[end].Position;
    this->Segments.push_back(std::move(seg));
    const Index s = static_cast<Index>(this->Segments.size()) - 1;
    this->Nodes[start].Children.push_back(s);
    this->Nodes[end].Parent = s;
    return s;
  }
};

// Breadth-first renumbering from `root`, parents first; sets Segment::Parent.
CenterlineTree Finalize(const WorkTree& w, Index root, CenterlineTreeFormat format, double tol)
{
  CenterlineTree t;
  t.Format = format;
  t.JunctionTolerance = tol;
  std::vector<Index> nodeMap(w.Nodes.size(), -1);
  std::deque<Index> queue{ root };
  nodeMap[root] = 0;
  t.Nodes.push_back(CenterlineTreeNode{ w.Nodes[root].Position, -1, {} });
  while (!queue.empty())
  {
    const Index old = queue.front();
    queue.pop_front();
    const Index node = nodeMap[old];
    for (const Index os : w.Nodes[old].Children)
    {
      CenterlineTreeSegment seg = w.Segments[os];
      const Index oldEnd = seg.EndNode;
      nodeMap[oldEnd] = static_cast<Index>(t.Nodes.size());
      t.Nodes.push_back(CenterlineTreeNode{ w.Nodes[oldEnd].Position, -1, {} });
      const Index s = static_cast<Index>(t.Segments.size());
      seg.StartNode = node;
      seg.EndNode = nodeMap[oldEnd];
      seg.Parent = t.Nodes[node].Parent;
      t.Nodes[node].Children.push_back(s);
      t.Nodes[seg.EndNode].Parent = s;
      t.Segments.push_back(std::move(seg));
      queue.push_back(oldEnd);
    }
  }
  ValidateCenterlineTree(t);
  return t;
}

// ---- shared prefix (VMTK) ------------------------------------------------------------------

class PrefixBuilder
{
public:
  PrefixBuilder(double tol)
    : Tol(tol)
  {
  }

  void Insert(const CenterlinePolyline& p, Index pi)
  {
    if (this->W.Segments.empty())
    {
      this->Root = this->W.AddNode(p.Points.front());
      const Index end = this->W.AddNode(p.Points.back());
      CenterlineTreeSegment seg;
      seg.Points = p.Points;
      seg.Radius = p.Radius;
      seg.SourcePolylines = { pi };
      this->W.AddSegment(this->Root, end, std::move(seg));
      return;
    }
    const double d0 = (p.Points.front() - this->W.Nodes[this->Root].Position).norm();
    if (d0 > this->Tol)
    {
      throw Error("centerline tree: " + Name(pi) + " does not start at the source point (its " +
        "first point is " + Mm(d0) + " from polyline 0's, junction tolerance " + Mm(this->Tol) +
        ")");
    }
    const Index n = static_cast<Index>(p.Points.size());
    Index node = this->Root;
    Index k = 0; // last point of p known to be within the tolerance of the tree
    for (;;)
    {
      // At `node`: skip the points still within the tolerance of it, then pick the child the
      // first point outside is nearest to.
      const Vec3 np = this->W.Nodes[node].Position;
      Index m = k + 1;
      while (m < n && (p.Points[m] - np).norm() <= this->Tol)
      {
        ++m;
      }
      if (m >= n)
      {
        this->NeverLeaves(pi);
      }
      Index best = -1;
      double bestDist = this->Tol;
      for (const Index c : this->W.Nodes[node].Children)
      {
        double t = 0.0;
        const Polyline3& cp = this->W.Segments[c].Points;
        const double d = ClosestOnSegment(p.Points[m], cp[0], cp[1], t);
        // Also look a little further along the child (a short first edge).
        double dmin = d;
        double arc = (cp[1] - cp[0]).norm();
        const double reach = (p.Points[m] - np).norm() + 2.0 * this->Tol;
        for (std::size_t e = 1; e + 1 < cp.size() && arc <= reach; ++e)
        {
          dmin = std::min(dmin, ClosestOnSegment(p.Points[m], cp[e], cp[e + 1], t));
          arc += (cp[e + 1] - cp[e]).norm();
        }
        if (dmin <= bestDist)
        {
          bestDist = dmin;
          best = c;
        }
      }
      if (best < 0)
      {
        if (this->W.Nodes[node].Children.empty() && node != this->Root)
        {
          throw Error("centerline tree: " + Name(pi) + " goes on past the end of " +
            Name(this->W.Segments[this->W.Nodes[node].Parent].SourcePolylines.front()) +
            " (an outlet would lie inside a branch)");
        }
        this->AddChild(node, p, m, pi);
        return;
      }
      // Follow child `best` from its start, the closest point searched forward.
      CenterlineTreeSegment& seg = this->W.Segments[best];
      seg.SourcePolylines.push_back(pi);
      const Polyline3& cp = seg.Points;
      std::vector<double> arc(cp.size(), 0.0);
      for (std::size_t e = 1; e < cp.size(); ++e)
      {
        arc[e] = arc[e - 1] + (cp[e] - cp[e - 1]).norm();
      }
      std::size_t edge = 0;
      double edgeT = 0.0;
      std::size_t lastEdge = 0;
      double lastT = 0.0;
      bool atEnd = false;
      for (; m < n; ++m)
      {
        const double reach = arc[edge] + edgeT * (arc[edge + 1] - arc[edge]) +
          (p.Points[m] - p.Points[m - 1]).norm() + 2.0 * this->Tol;
        double dmin = -1.0;
        std::size_t eMin = edge;
        double tMin = 0.0;
        for (std::size_t e = edge; e + 1 < cp.size() && (e == edge || arc[e] <= reach); ++e)
        {
          double t = 0.0;
          const double d = ClosestOnSegment(p.Points[m], cp[e], cp[e + 1], t);
          if (dmin < 0.0 || d < dmin)
          {
            dmin = d;
            eMin = e;
            tMin = t;
          }
        }
        if (eMin + 2 == cp.size() && tMin >= 1.0)
        {
          atEnd = true; // at or beyond the child's end node: its children decide
          break;
        }
        if (dmin > this->Tol)
        {
          break;
        }
        edge = eMin;
        edgeT = tMin;
        lastEdge = eMin;
        lastT = tMin;
      }
      if (m >= n && !atEnd)
      {
        this->NeverLeaves(pi);
      }
      if (atEnd)
      {
        node = seg.EndNode;
        k = m - 1;
        if (m + 1 >= n)
        {
          this->NeverLeaves(pi);
        }
        continue;
      }
      // p leaves the child between points m - 1 and m: the junction is the closest point on
      // the child of p[m - 1].
      const Index end = seg.EndNode;
      const Index j = this->Split(best, lastEdge, lastT);
      if (j == end)
      {
        node = end; // it leaves within the tolerance of the end: the children decide
        k = m - 1;
        continue;
      }
      this->AddChild(j, p, m, pi);
      return;
    }
  }

  CenterlineTree Result() const
  {
    return Finalize(this->W, this->Root, CenterlineTreeFormat::SharedPrefix, this->Tol);
  }

private:
  [[noreturn]] void NeverLeaves(Index pi) const
  {
    throw Error("centerline tree: " + Name(pi) + " never leaves the polylines before it (it " +
      "ends within the junction tolerance " + Mm(this->Tol) + " of them: a duplicate, or a " +
      "tolerance that merges it)");
  }

  // New child of `node`: the node's position, then p's points from m on.
  void AddChild(Index node, const CenterlinePolyline& p, Index m, Index pi)
  {
    CenterlineTreeSegment seg;
    seg.Points.push_back(this->W.Nodes[node].Position);
    seg.Points.insert(seg.Points.end(), p.Points.begin() + m, p.Points.end());
    if (!p.Radius.empty())
    {
      seg.Radius.push_back(this->NodeRadius(node, p, m));
      seg.Radius.insert(seg.Radius.end(), p.Radius.begin() + m, p.Radius.end());
    }
    seg.SourcePolylines = { pi };
    const Index end = this->W.AddNode(p.Points.back());
    this->W.AddSegment(node, end, std::move(seg));
  }

  // The tree's radius at a node (from a segment ending or starting there), else p's.
  double NodeRadius(Index node, const CenterlinePolyline& p, Index m) const
  {
    const CenterlineTreeNode& nd = this->W.Nodes[node];
    if (nd.Parent >= 0 && !this->W.Segments[nd.Parent].Radius.empty())
    {
      return this->W.Segments[nd.Parent].Radius.back();
    }
    if (!nd.Children.empty() && !this->W.Segments[nd.Children.front()].Radius.empty())
    {
      return this->W.Segments[nd.Children.front()].Radius.front();
    }
    return p.Radius[m - 1];
  }

  // Splits segment s at edge e, parameter t; returns the node there (an existing end node when
  // the split point is within 1e-9 of the segment's length of it).
  Index Split(Index s, std::size_t e, double t)
  {
    CenterlineTreeSegment& seg = this->W.Segments[s];
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < seg.Points.size(); ++i)
    {
      length += (seg.Points[i + 1] - seg.Points[i]).norm();
    }
    const Vec3 q = seg.Points[e] + t * (seg.Points[e + 1] - seg.Points[e]);
    // Junctions closer than the tolerance are one: the jitter of the shared parts would
    // otherwise leave a tiny segment between two copies of one junction.
    double arcQ = (q - seg.Points[e]).norm();
    for (std::size_t i = 0; i < e; ++i)
    {
      arcQ += (seg.Points[i + 1] - seg.Points[i]).norm();
    }
    if (arcQ <= this->Tol)
    {
      seg.SourcePolylines.pop_back(); // it leaves at the start: it never ran along s
      return seg.StartNode;
    }
    if (length - arcQ <= this->Tol)
    {
      return seg.EndNode;
    }
    const double eps = 1e-9 * length;
    std::size_t at = 0; // split at vertex `at`, or insert q after vertex e when at == 0
    bool insert = true;
    if ((q - seg.Points[e]).norm() <= eps)
    {
      at = e;
      insert = false;
    }
    else if ((q - seg.Points[e + 1]).norm() <= eps)
    {
      at = e + 1;
      insert = false;
    }
    if (!insert && at == 0)
    {
      seg.SourcePolylines.pop_back(); // it leaves at the start: it never ran along s
      return seg.StartNode;
    }
    if (!insert && at + 1 == seg.Points.size())
    {
      return seg.EndNode;
    }
    Polyline3 head(seg.Points.begin(), seg.Points.begin() + (insert ? e + 1 : at + 1));
    Polyline3 tail(seg.Points.begin() + (insert ? e + 1 : at), seg.Points.end());
    std::vector<double> headR, tailR;
    if (!seg.Radius.empty())
    {
      headR.assign(seg.Radius.begin(), seg.Radius.begin() + (insert ? e + 1 : at + 1));
      tailR.assign(seg.Radius.begin() + (insert ? e + 1 : at), seg.Radius.end());
    }
    if (insert)
    {
      head.push_back(q);
      tail.insert(tail.begin(), q);
      if (!seg.Radius.empty())
      {
        const double r = (1.0 - t) * seg.Radius[e] + t * seg.Radius[e + 1];
        headR.push_back(r);
        tailR.insert(tailR.begin(), r);
      }
    }
    const Index j = this->W.AddNode(insert ? q : seg.Points[at]);
    // The tail takes the segment's end node and children; `seg` becomes the head.
    CenterlineTreeSegment tailSeg;
    tailSeg.Points = std::move(tail);
    tailSeg.Radius = std::move(tailR);
    tailSeg.SourcePolylines = seg.SourcePolylines;
    tailSeg.SourcePolylines.pop_back(); // the polyline being inserted leaves at the junction
    const Index oldEnd = seg.EndNode;
    seg.Points = std::move(head);
    seg.Radius = std::move(headR);
    seg.EndNode = j;
    this->W.Nodes[j].Parent = s;
    this->W.Nodes[oldEnd].Parent = -1;
    this->W.AddSegment(j, oldEnd, std::move(tailSeg));
    return j;
  }

  double Tol;
  WorkTree W;
  Index Root = 0;
};

// ---- graph -----------------------------------------------------------------------------------

struct UnionFind
{
  explicit UnionFind(std::size_t n)
    : P(n)
  {
    std::iota(this->P.begin(), this->P.end(), std::size_t(0));
  }
  std::size_t Find(std::size_t i)
  {
    while (this->P[i] != i)
    {
      this->P[i] = this->P[this->P[i]];
      i = this->P[i];
    }
    return i;
  }
  bool Join(std::size_t a, std::size_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->P[b] = a;
    return true;
  }
  std::vector<std::size_t> P;
};

CenterlineTree BuildGraph(const std::vector<CenterlinePolyline>& lines, double tol)
{
  const std::size_t m = lines.size();
  // End point e = 2 i (first point of polyline i) or 2 i + 1 (last).
  auto endPoint = [&](std::size_t e) -> const Vec3& {
    const Polyline3& p = lines[e / 2].Points;
    return e % 2 == 0 ? p.front() : p.back();
  };
  UnionFind ends(2 * m);
  for (std::size_t a = 0; a < 2 * m; ++a)
  {
    for (std::size_t b = a + 1; b < 2 * m; ++b)
    {
      if ((endPoint(a) - endPoint(b)).norm() <= tol)
      {
        ends.Join(a, b);
      }
    }
  }
  std::vector<Index> nodeOf(2 * m, -1);
  std::vector<Index> clusterNode(2 * m, -1);
  std::vector<Vec3, Eigen::aligned_allocator<Vec3>> sum;
  std::vector<int> count;
  for (std::size_t e = 0; e < 2 * m; ++e)
  {
    const std::size_t c = ends.Find(e);
    if (clusterNode[c] < 0)
    {
      clusterNode[c] = static_cast<Index>(sum.size());
      sum.push_back(Vec3::Zero());
      count.push_back(0);
    }
    nodeOf[e] = clusterNode[c];
    sum[nodeOf[e]] += endPoint(e);
    ++count[nodeOf[e]];
  }
  const std::size_t nodes = sum.size();
  UnionFind comp(nodes);
  std::vector<std::vector<std::size_t>> incident(nodes); // end points at each node
  for (std::size_t i = 0; i < m; ++i)
  {
    const Index a = nodeOf[2 * i], b = nodeOf[2 * i + 1];
    if (a == b)
    {
      const double d = (lines[i].Points.front() - lines[i].Points.back()).norm();
      if (nodes == 1 && m > 1)
      {
        throw Error("centerline tree: the junction tolerance " + Mm(tol) +
          " merges every end point into one junction");
      }
      if (d <= tol)
      {
        throw Error("centerline tree: " + Name(i) + " is closed (its two ends meet): a cycle");
      }
      throw Error("centerline tree: the junction tolerance " + Mm(tol) + " merges the two " +
        "ends of " + Name(i) + " (" + Mm(d) + " apart) through other end points");
    }
    if (!comp.Join(a, b))
    {
      throw Error("centerline tree: the polylines form a cycle (" + Name(i) + " closes it)");
    }
    incident[a].push_back(2 * i);
    incident[b].push_back(2 * i + 1);
  }
  std::size_t pieces = 0;
  for (std::size_t v = 0; v < nodes; ++v)
  {
    pieces += comp.Find(v) == v ? 1 : 0;
  }
  if (pieces > 1)
  {
    throw Error("centerline tree: the centerline has " + std::to_string(pieces) +
      " disconnected pieces (polylines must meet at their end points, within the junction "
      "tolerance " + Mm(tol) + ")");
  }
  // The root: polyline 0's first point if it is an end, else the first end in input order.
  std::size_t root = static_cast<std::size_t>(nodeOf[0]);
  if (incident[root].size() != 1)
  {
    for (std::size_t e = 0; e < 2 * m; ++e)
    {
      if (incident[nodeOf[e]].size() == 1)
      {
        root = static_cast<std::size_t>(nodeOf[e]);
        break;
      }
    }
  }
  // Walk from the root; chains through degree-2 nodes become one segment.
  WorkTree w;
  std::vector<Index> workNode(nodes, -1);
  std::vector<bool> used(m, false);
  workNode[root] = w.AddNode(sum[root] / count[root]);
  std::deque<std::size_t> queue{ root };
  while (!queue.empty())
  {
    const std::size_t v = queue.front();
    queue.pop_front();
    for (const std::size_t e0 : incident[v])
    {
      if (used[e0 / 2])
      {
        continue;
      }
      CenterlineTreeSegment seg;
      std::size_t e = e0;
      std::size_t at = v;
      for (;;)
      {
        const std::size_t i = e / 2;
        used[i] = true;
        const CenterlinePolyline& p = lines[i];
        const bool forward = e % 2 == 0;
        const std::size_t n = p.Points.size();
        for (std::size_t k = seg.Points.empty() ? 0 : 1; k < n; ++k)
        {
          const std::size_t src = forward ? k : n - 1 - k;
          seg.Points.push_back(p.Points[src]);
          if (!p.Radius.empty())
          {
            seg.Radius.push_back(p.Radius[src]);
          }
        }
        seg.SourcePolylines.push_back(static_cast<Index>(i));
        at = static_cast<std::size_t>(nodeOf[forward ? 2 * i + 1 : 2 * i]);
        if (incident[at].size() != 2)
        {
          break;
        }
        e = incident[at][0] / 2 == i ? incident[at][1] : incident[at][0];
        seg.Points.back() = sum[at] / count[at]; // the joint moves onto the node too
      }
      workNode[at] = w.AddNode(sum[at] / count[at]);
      // Moving the ends onto the nodes may have made a neighbour equal to them.
      Polyline3& q = seg.Points;
      q.front() = w.Nodes[workNode[v]].Position;
      q.back() = w.Nodes[workNode[at]].Position;
      for (std::size_t k = 1; k < q.size();)
      {
        if (q[k] == q[k - 1])
        {
          const std::size_t drop = k + 1 == q.size() ? k - 1 : k;
          if (q.size() == 2)
          {
            break; // both ends equal: cannot happen (different nodes at distance > tol)
          }
          q.erase(q.begin() + drop);
          if (!seg.Radius.empty())
          {
            seg.Radius.erase(seg.Radius.begin() + drop);
          }
        }
        else
        {
          ++k;
        }
      }
      w.AddSegment(workNode[v], workNode[at], std::move(seg));
      queue.push_back(at);
    }
  }
  return Finalize(w, 0, CenterlineTreeFormat::Graph, tol);
}
}

Index CenterlineTree::JunctionCount() const
{
  Index n = 0;
  for (const auto& node : this->Nodes)
  {
    n += node.Children.size() > 1 ? 1 : 0;
  }
  return n;
}

Index CenterlineTree::LeafCount() const
{
  Index n = 0;
  for (const auto& seg : this->Segments)
  {
    n += this->Nodes[seg.EndNode].Children.empty() ? 1 : 0;
  }
  return n;
}

CenterlineTree BuildCenterlineTree(
  const std::vector<CenterlinePolyline>& polylines, const CenterlineTreeOptions& options)
{
  if (polylines.empty())
  {
    throw Error("centerline tree: no polylines");
  }
  std::vector<CenterlinePolyline> lines;
  lines.reserve(polylines.size());
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (std::size_t i = 0; i < polylines.size(); ++i)
  {
    lines.push_back(CleanPolyline(polylines[i], static_cast<Index>(i)));
    if (lines[i].Radius.empty() != lines[0].Radius.empty())
    {
      throw Error("centerline tree: " + Name(i) + (lines[i].Radius.empty() ? " has no" : " has a") +
        " radius but polyline 0 " + (lines[0].Radius.empty() ? "has none" : "has one"));
    }
    for (const Vec3& p : lines[i].Points)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  double tol = options.JunctionTolerance;
  if (!std::isfinite(tol))
  {
    throw Error("centerline tree: the junction tolerance is not finite");
  }
  if (tol < 0.0)
  {
    tol = 1e-3 * (hi - lo).norm();
  }
  // Shared prefixes may be given from the outlets to the source (all LAST points at one
  // point): then every polyline is reversed first.
  auto allMeet = [&](bool first) {
    bool meet = lines.size() > 1;
    const Vec3& p0 = first ? lines[0].Points.front() : lines[0].Points.back();
    for (std::size_t i = 1; i < lines.size() && meet; ++i)
    {
      meet = ((first ? lines[i].Points.front() : lines[i].Points.back()) - p0).norm() <= tol;
    }
    return meet;
  };
  const bool fromSource = allMeet(true);
  const bool toSource = !fromSource && allMeet(false);
  CenterlineTreeFormat format = options.Format;
  if (format == CenterlineTreeFormat::Auto)
  {
    format = fromSource || toSource ? CenterlineTreeFormat::SharedPrefix
                                    : CenterlineTreeFormat::Graph;
  }
  if (format == CenterlineTreeFormat::Graph)
  {
    return BuildGraph(lines, tol);
  }
  if (toSource)
  {
    for (CenterlinePolyline& p : lines)
    {
      std::reverse(p.Points.begin(), p.Points.end());
      std::reverse(p.Radius.begin(), p.Radius.end());
    }
  }
  PrefixBuilder b(tol);
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    b.Insert(lines[i], static_cast<Index>(i));
  }
  return b.Result();
}

void ValidateCenterlineTree(const CenterlineTree& tree, const std::string& what)
{
  auto fail = [&](const std::string& msg) { throw Error(what + ": " + msg); };
  const Index nn = static_cast<Index>(tree.Nodes.size());
  const Index ns = static_cast<Index>(tree.Segments.size());
  if (ns < 1 || nn != ns + 1)
  {
    fail("a tree of " + std::to_string(ns) + " segments needs " + std::to_string(ns + 1) +
      " nodes, it has " + std::to_string(nn));
  }
  if (tree.Nodes[0].Parent != -1)
  {
    fail("node 0 (the root) has a parent segment");
  }
  for (Index s = 0; s < ns; ++s)
  {
    const CenterlineTreeSegment& seg = tree.Segments[s];
    const std::string name = "segment " + std::to_string(s);
    if (seg.StartNode < 0 || seg.StartNode >= nn || seg.EndNode <= 0 || seg.EndNode >= nn)
    {
      fail(name + " has a node index out of range");
    }
    if (tree.Nodes[seg.EndNode].Parent != s || seg.Parent != tree.Nodes[seg.StartNode].Parent ||
      seg.Parent >= s)
    {
      fail(name + " is not linked to its nodes and parent (parents must come first)");
    }
    const auto& ch = tree.Nodes[seg.StartNode].Children;
    if (std::find(ch.begin(), ch.end(), s) == ch.end())
    {
      fail(name + " is not a child of its start node");
    }
    if (seg.Points.size() < 2)
    {
      fail(name + " has fewer than 2 points");
    }
    if (!seg.Radius.empty() && seg.Radius.size() != seg.Points.size())
    {
      fail(name + " has a radius array of the wrong size");
    }
    if (seg.Points.front() != tree.Nodes[seg.StartNode].Position ||
      seg.Points.back() != tree.Nodes[seg.EndNode].Position)
    {
      fail(name + "'s end points are not its nodes' positions");
    }
    for (std::size_t k = 0; k < seg.Points.size(); ++k)
    {
      if (!seg.Points[k].allFinite())
      {
        fail(name + " point " + std::to_string(k) + " is not finite");
      }
      if (k > 0 && seg.Points[k] == seg.Points[k - 1])
      {
        fail(name + " points " + std::to_string(k - 1) + " and " + std::to_string(k) +
          " coincide");
      }
    }
  }
  Index children = 0;
  for (const auto& node : tree.Nodes)
  {
    children += static_cast<Index>(node.Children.size());
  }
  if (children != ns)
  {
    fail("the nodes list " + std::to_string(children) + " children for " + std::to_string(ns) +
      " segments");
  }
}

double TreeLength(const CenterlineTree& tree)
{
  double L = 0.0;
  for (const auto& seg : tree.Segments)
  {
    for (std::size_t k = 0; k + 1 < seg.Points.size(); ++k)
    {
      L += (seg.Points[k + 1] - seg.Points[k]).norm();
    }
  }
  return L;
}
}
