// SPDX-License-Identifier: BSD-3-Clause
// The centerline tree from both formats (graph, VMTK's shared prefixes) and its errors.
#include "../../Common/Testing/tubemapTestSupport.h"
#include "TreeTestUtils.h"
#include "tubemapError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tubemap
{
namespace
{
using treetest::RandomTree;

Polyline3 Line(const Vec3& a, const Vec3& b, int n)
{
  Polyline3 p;
  for (int k = 0; k < n; ++k)
  {
    p.push_back(a + (b - a) * (static_cast<double>(k) / (n - 1)));
  }
  return p;
}

CenterlinePolyline Piece(const Polyline3& p)
{
  CenterlinePolyline c;
  c.Points = p;
  return c;
}

// A Y: trunk (0,0,0)-(0,0,30), branches to (-15,0,50) and (15,5,50).
RandomTree YTree()
{
  RandomTree t;
  t.Segments = { Line(Vec3(0, 0, 0), Vec3(0, 0, 30), 16),
    Line(Vec3(0, 0, 30), Vec3(-15, 0, 50), 11), Line(Vec3(0, 0, 30), Vec3(15, 5, 50), 13) };
  t.Parent = { -1, 0, 0 };
  return t;
}

// Three levels: trunk, two branches, each splitting again (7 segments, 4 ends).
RandomTree ThreeLevelTree()
{
  RandomTree t = YTree();
  const Vec3 a = t.Segments[1].back(), b = t.Segments[2].back();
  t.Segments.push_back(Line(a, a + Vec3(-12, 3, 10), 9));
  t.Segments.push_back(Line(a, a + Vec3(2, -4, 14), 8));
  t.Segments.push_back(Line(b, b + Vec3(10, 0, 12), 10));
  t.Segments.push_back(Line(b, b + Vec3(-3, 6, 15), 7));
  t.Parent = { -1, 0, 0, 1, 1, 2, 2 };
  return t;
}

double Len(const Polyline3& p)
{
  return PolylineLength(p);
}

// The tree has the generated topology: same number of segments and ends, and the multiset of
// segment lengths.
void ExpectSameTree(const CenterlineTree& tree, const RandomTree& t, double lengthTol)
{
  ASSERT_EQ(tree.Segments.size(), t.Segments.size());
  // Branch ends (nodes of degree 1): the generated leaves and the root's start.
  Index ends = 1, treeEnds = tree.Nodes[0].Children.size() == 1 ? 1 : 0;
  for (const auto& node : tree.Nodes)
  {
    treeEnds += node.Children.empty() ? 1 : 0;
  }
  std::vector<double> a, b;
  for (std::size_t s = 0; s < t.Segments.size(); ++s)
  {
    ends += std::find(t.Parent.begin(), t.Parent.end(), static_cast<int>(s)) == t.Parent.end();
    a.push_back(Len(t.Segments[s]));
    b.push_back(Len(tree.Segments[s].Points));
  }
  EXPECT_EQ(treeEnds, ends);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (std::size_t s = 0; s < a.size(); ++s)
  {
    EXPECT_NEAR(a[s], b[s], lengthTol) << "segment length " << s;
  }
  EXPECT_NO_THROW(ValidateCenterlineTree(tree));
}

// VMTK's format: one polyline per end, from the source, repeating the shared parts (their
// points jittered by up to `jitter` mm, independently per polyline, except the source point).
std::vector<CenterlinePolyline> SharedPrefixPolylines(
  const RandomTree& t, double jitter, skeltest::Random& rng)
{
  std::vector<CenterlinePolyline> out;
  for (std::size_t s = 0; s < t.Segments.size(); ++s)
  {
    if (std::find(t.Parent.begin(), t.Parent.end(), static_cast<int>(s)) != t.Parent.end())
    {
      continue;
    }
    std::vector<int> path;
    for (int v = static_cast<int>(s); v >= 0; v = t.Parent[v])
    {
      path.insert(path.begin(), v);
    }
    CenterlinePolyline p;
    for (std::size_t i = 0; i < path.size(); ++i)
    {
      const Polyline3& q = t.Segments[path[i]];
      const bool shared = i + 1 < path.size();
      for (std::size_t k = i == 0 ? 0 : 1; k < q.size(); ++k)
      {
        Vec3 x = q[k];
        if (shared && !(i == 0 && k == 0))
        {
          const Vec3 u(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
          x += jitter * u / std::sqrt(3.0);
        }
        p.Points.push_back(x);
        p.Radius.push_back(2.0 + 0.01 * k);
      }
    }
    out.push_back(p);
  }
  return out;
}
}

TEST(CenterlineTree, GraphY)
{
  skeltest::Random rng(1);
  const RandomTree y = YTree();
  // Given in any direction and order.
  std::vector<CenterlinePolyline> in = { Piece(y.Segments[1]), Piece(y.Segments[0]),
    Piece(y.Segments[2]) };
  std::reverse(in[0].Points.begin(), in[0].Points.end());
  CenterlineTreeOptions o;
  o.Format = CenterlineTreeFormat::Graph;
  const CenterlineTree t = BuildCenterlineTree(in, o);
  EXPECT_EQ(t.Format, CenterlineTreeFormat::Graph);
  ExpectSameTree(t, y, 1e-12);
  EXPECT_EQ(t.JunctionCount(), 1);
  // Polyline 0 starts at the branch end (-15, 0, 50): a degree-1 node, so it is the root.
  EXPECT_EQ(t.Nodes[0].Position, Vec3(-15, 0, 50));
  // From there: the branch, then the junction with two children (trunk and other branch).
  EXPECT_EQ(t.Nodes[t.Segments[0].EndNode].Children.size(), 2u);
  EXPECT_EQ(t.Segments[0].SourcePolylines, std::vector<Index>{ 0 });
}

TEST(CenterlineTree, GraphThreeLevelsJoinsChainsAndSnapsEnds)
{
  skeltest::Random rng(2);
  RandomTree t3 = ThreeLevelTree();
  std::vector<CenterlinePolyline> in = treetest::GraphPolylines(rng, t3);
  // Split the trunk in two pieces (a degree-2 node: joined back into one segment) and jitter
  // the ends by 1e-4 mm (snapped onto the nodes).
  CenterlinePolyline a, b;
  const Polyline3 trunk = t3.Segments[0];
  a.Points.assign(trunk.begin(), trunk.begin() + 8);
  b.Points.assign(trunk.begin() + 7, trunk.end());
  in[0] = b;
  in.push_back(a);
  in[3].Points.back() += Vec3(1e-4, 0, 0);
  CenterlineTreeOptions o;
  o.JunctionTolerance = 0.01;
  const CenterlineTree t = BuildCenterlineTree(in, o);
  ExpectSameTree(t, t3, 2e-4);
  EXPECT_EQ(t.JunctionCount(), 3);
  EXPECT_EQ(t.LeafCount(), 4);
  // The root (polyline 0's first point is the degree-2 joint): the first end in input order.
  EXPECT_EQ(t.Nodes[0].Children.size(), 1u);
  // Parents before children.
  for (std::size_t s = 0; s < t.Segments.size(); ++s)
  {
    EXPECT_LT(t.Segments[s].Parent, static_cast<Index>(s));
  }
}

TEST(CenterlineTree, GraphRandomTreesKeepTheirTopology)
{
  skeltest::Random rng(3);
  for (int i = 0; i < 50; ++i)
  {
    const RandomTree r = treetest::MakeRandomTree(rng, rng.Int(2, 12));
    const CenterlineTree t =
      BuildCenterlineTree(treetest::GraphPolylines(rng, r), treetest::GraphOptions());
    ExpectSameTree(t, r, 1e-9);
  }
}

TEST(CenterlineTree, SharedPrefixY)
{
  skeltest::Random rng(4);
  const RandomTree y = YTree();
  const std::vector<CenterlinePolyline> in = SharedPrefixPolylines(y, 0.0, rng);
  ASSERT_EQ(in.size(), 2u);
  const CenterlineTree t = BuildCenterlineTree(in); // auto: shared prefix
  EXPECT_EQ(t.Format, CenterlineTreeFormat::SharedPrefix);
  ExpectSameTree(t, y, 1e-9);
  EXPECT_EQ(t.Nodes[0].Position, Vec3::Zero());
  EXPECT_NEAR((t.Nodes[t.Segments[0].EndNode].Position - Vec3(0, 0, 30)).norm(), 0.0, 1e-9);
  EXPECT_EQ(t.Segments[0].SourcePolylines, (std::vector<Index>{ 0, 1 }));
  ASSERT_EQ(t.Segments[0].Radius.size(), t.Segments[0].Points.size());
}

TEST(CenterlineTree, SharedPrefixFromTheOutlets)
{
  skeltest::Random rng(8);
  const RandomTree t3 = ThreeLevelTree();
  std::vector<CenterlinePolyline> in = SharedPrefixPolylines(t3, 0.0, rng);
  for (CenterlinePolyline& p : in)
  {
    std::reverse(p.Points.begin(), p.Points.end());
    std::reverse(p.Radius.begin(), p.Radius.end());
  }
  for (const auto format : { CenterlineTreeFormat::Auto, CenterlineTreeFormat::SharedPrefix })
  {
    CenterlineTreeOptions o;
    o.Format = format;
    const CenterlineTree t = BuildCenterlineTree(in, o);
    EXPECT_EQ(t.Format, CenterlineTreeFormat::SharedPrefix);
    ExpectSameTree(t, t3, 1e-9);
    EXPECT_EQ(t.Nodes[0].Position, Vec3::Zero()); // the source
    EXPECT_EQ(t.Segments[0].Radius.front(), 2.0);
  }
}

TEST(CenterlineTree, SharedPrefixSampledDifferently)
{
  // VMTK traces each centerline on its own: the shared trunk need not have the same points.
  const RandomTree y = YTree();
  CenterlinePolyline a, b;
  a.Points = y.Segments[0];
  a.Points.insert(a.Points.end(), y.Segments[1].begin() + 1, y.Segments[1].end());
  b.Points = Line(Vec3(0, 0, 0), Vec3(0, 0, 30), 23);
  b.Points.insert(b.Points.end(), y.Segments[2].begin() + 1, y.Segments[2].end());
  CenterlineTreeOptions o;
  o.JunctionTolerance = 0.05;
  const CenterlineTree t = BuildCenterlineTree({ a, b }, o);
  ExpectSameTree(t, y, 1e-9);
  EXPECT_NEAR((t.Nodes[t.Segments[0].EndNode].Position - Vec3(0, 0, 30)).norm(), 0.0, 1e-9);
}

TEST(CenterlineTree, SharedPrefixThreeLevelsJittered)
{
  skeltest::Random rng(5);
  const RandomTree t3 = ThreeLevelTree();
  const double jitter = 0.05;
  const std::vector<CenterlinePolyline> in = SharedPrefixPolylines(t3, jitter, rng);
  ASSERT_EQ(in.size(), 4u);
  CenterlineTreeOptions o;
  o.JunctionTolerance = 0.3;
  const CenterlineTree t = BuildCenterlineTree(in, o);
  EXPECT_EQ(t.Format, CenterlineTreeFormat::SharedPrefix);
  // The junctions move by up to about the tolerance along the branches.
  ExpectSameTree(t, t3, 1.0);
  EXPECT_EQ(t.JunctionCount(), 3);
  // Every junction within the tolerance of a true one.
  const Vec3 truth[] = { t3.Segments[0].back(), t3.Segments[1].back(), t3.Segments[2].back() };
  for (const auto& node : t.Nodes)
  {
    if (node.Children.size() < 2)
    {
      continue;
    }
    double best = 1e9;
    for (const Vec3& q : truth)
    {
      best = std::min(best, (node.Position - q).norm());
    }
    EXPECT_LT(best, 0.5);
  }
  EXPECT_NEAR(TreeLength(t), [&] {
    double L = 0;
    for (const auto& s : t3.Segments)
      L += Len(s);
    return L;
  }(), 1.0);
}

TEST(CenterlineTree, SharedPrefixRandomTrees)
{
  skeltest::Random rng(6);
  for (int i = 0; i < 30; ++i)
  {
    const RandomTree r = treetest::MakeRandomTree(rng, rng.Int(2, 12));
    CenterlineTreeOptions o;
    o.JunctionTolerance = 0.1;
    o.Format = CenterlineTreeFormat::SharedPrefix;
    const CenterlineTree t = BuildCenterlineTree(SharedPrefixPolylines(r, 0.02, rng), o);
    EXPECT_EQ(t.Segments.size(), r.Segments.size()) << "tree " << i;
    EXPECT_NO_THROW(ValidateCenterlineTree(t));
  }
}

namespace
{
void ExpectError(const std::vector<CenterlinePolyline>& in, const std::string& phrase,
  CenterlineTreeOptions o = {})
{
  const std::string m = testsupport::ErrorMessage([&] { BuildCenterlineTree(in, o); });
  EXPECT_NE(m.find(phrase), std::string::npos) << m;
}
}

TEST(CenterlineTree, Errors)
{
  const Vec3 a(0, 0, 0), b(10, 0, 0), c(10, 10, 0), d(30, 0, 0), e(40, 0, 0);
  ExpectError({}, "no polylines");
  ExpectError({ Piece({ a }) }, "polyline 0 has 1 point; at least 2");
  ExpectError({ Piece(Line(a, b, 3)), Piece({ b }) }, "polyline 1 has 1 point");
  ExpectError({ Piece({ a, a, a }) }, "zero length");
  ExpectError({ Piece({ a, Vec3(1, std::nan(""), 0), b }) }, "polyline 0 point 1 is not finite");
  // A cycle: a triangle of three polylines, and one closed polyline.
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(b, c, 4)), Piece(Line(c, a, 4)) }, "cycle");
  ExpectError({ Piece({ a, b, c, a }) }, "is closed (its two ends meet): a cycle");
  // Disconnected pieces.
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(d, e, 4)) }, "2 disconnected pieces");
  // A tolerance that merges everything.
  CenterlineTreeOptions big;
  big.JunctionTolerance = 1000.0;
  big.Format = CenterlineTreeFormat::Graph;
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(b, c, 4)) }, "merges every end point", big);
  big.Format = CenterlineTreeFormat::SharedPrefix;
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(a, c, 4)) }, "never leaves", big);
  // Radius problems.
  CenterlinePolyline r = Piece(Line(a, b, 3));
  r.Radius = { 1, 2 };
  ExpectError({ r }, "3 points but 2 radius values");
  r.Radius = { 1, -2, 1 };
  ExpectError({ r }, "radius 1 is negative or not finite");
  r.Radius = { 1, 1, 1 };
  ExpectError({ r, Piece(Line(b, c, 3)) }, "polyline 1 has no radius");
  // Shared prefix: a polyline from elsewhere; a duplicate.
  CenterlineTreeOptions sp;
  sp.Format = CenterlineTreeFormat::SharedPrefix;
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(c, d, 4)) }, "does not start at the source", sp);
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(a, b, 7)) }, "never leaves", sp);
  ExpectError({ Piece(Line(a, b, 4)), Piece(Line(a, d, 7)) }, "goes on past the end", sp);
  CenterlineTreeOptions nan;
  nan.JunctionTolerance = std::numeric_limits<double>::quiet_NaN();
  ExpectError({ Piece(Line(a, b, 4)) }, "tolerance is not finite", nan);
}

TEST(CenterlineTree, SinglePolylineIsOneSegment)
{
  const CenterlineTree t = BuildCenterlineTree({ Piece(Line(Vec3(0, 0, 0), Vec3(5, 0, 0), 6)) });
  EXPECT_EQ(t.Segments.size(), 1u);
  EXPECT_EQ(t.JunctionCount(), 0);
  EXPECT_EQ(t.LeafCount(), 1);
}
}
