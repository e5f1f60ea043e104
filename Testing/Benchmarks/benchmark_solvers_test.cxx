// SPDX-License-Identifier: BSD-3-Clause
// Tests of the symmetric sparse solvers (tubemapSparseSolver.h) that benchmark_solvers compares:
// every solver this build offers solves the gauge-fixed cotangent Laplacian to round-off, refuses
// an indefinite or NaN matrix, reuses its analysis across Factorize calls, and gives the Ricci
// flow the same rectangle (analytic modulus H/W of a planar rectangle, equal between solvers).
#include "tubemapError.h"
#include "tubemapRicciFlow.h"
#include "tubemapSparseSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace tubemap;

namespace
{
// Planar W x H rectangle, nx x ny quads split along alternating diagonals; boundary loop
// counter-clockwise from (0, 0); corners in loop order.
struct Grid
{
  TriMesh Mesh;
  std::vector<Index> Loop;
  std::vector<Index> Corners;
};

Grid MakeGrid(int nx, int ny, double w, double h)
{
  Grid g;
  auto id = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      // A smooth interior perturbation so the grid is not already the conformal map's output.
      const double x = w * i / nx, y = h * j / ny;
      const double bump = (i > 0 && i < nx && j > 0 && j < ny) ? 0.2 * w / nx * std::sin(7.0 * x + 3.0 * y) : 0.0;
      g.Mesh.Points.push_back(Vec3(x + bump, y - 0.5 * bump, 0.0));
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0)
      {
        g.Mesh.Triangles.push_back({ a, b, c });
        g.Mesh.Triangles.push_back({ a, c, d });
      }
      else
      {
        g.Mesh.Triangles.push_back({ a, b, d });
        g.Mesh.Triangles.push_back({ b, c, d });
      }
    }
  }
  for (int i = 0; i < nx; ++i) g.Loop.push_back(id(i, 0));
  for (int j = 0; j < ny; ++j) g.Loop.push_back(id(nx, j));
  for (int i = nx; i > 0; --i) g.Loop.push_back(id(i, ny));
  for (int j = ny; j > 0; --j) g.Loop.push_back(id(0, j));
  g.Corners = { id(0, 0), id(nx, 0), id(nx, ny), id(0, ny) };
  return g;
}

// Lower triangle of the uniform-weight graph Laplacian of an n x n grid with vertex 0 removed
// (gauge), plus a small diagonal shift: SPD, the Ricci flow Hessian's structure.
SparseMatrix GridLaplacianLower(int n)
{
  std::vector<Eigen::Triplet<double>> t;
  auto id = [n](int i, int j) { return j * n + i - 1; }; // vertex 0 dropped
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (i == 0 && j == 0) continue;
      const int v = id(i, j);
      double diag = 1e-3;
      const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] < 0 || q[0] >= n || q[1] < 0 || q[1] >= n) continue;
        diag += 1.0;
        if (q[0] == 0 && q[1] == 0) continue;
        const int u = id(q[0], q[1]);
        if (u > v) t.emplace_back(u, v, -1.0);
      }
      t.emplace_back(v, v, diag);
    }
  }
  SparseMatrix a(n * n - 1, n * n - 1);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

std::vector<std::string> NamesWithDefault()
{
  std::vector<std::string> names = SymmetricSolverNames();
  names.push_back("default");
  // The factor-reusing wrapper (MakeReusingSolver): CG on a stale factor must give the same.
  names.push_back("ldlt-pcg");
  if (HaveCholmod())
  {
    names.push_back("cholmod-pcg");
  }
  return names;
}
}

TEST(SparseSolver, NamesMatchBuild)
{
  const std::vector<std::string> names = SymmetricSolverNames();
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names[0], "ldlt");
  EXPECT_EQ(names[1], "llt");
  EXPECT_EQ(names.size(), HaveCholmod() ? 5u : 2u);
#ifdef TUBEMAP_EXPECT_CHOLMOD
  EXPECT_TRUE(HaveCholmod()) << "CMake found CHOLMOD but the core was built without it";
#endif
  try
  {
    SymmetricSolverFactory("pardiso");
    FAIL() << "an unknown solver name was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("'pardiso'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ldlt"), std::string::npos) << e.what();
  }
  if (!HaveCholmod())
  {
    EXPECT_THROW(MakeCholmodSolver(), Error);
  }
  else
  {
    EXPECT_THROW(MakeCholmodSolver("colamd"), Error);
  }
}

TEST(SparseSolver, SolvesLaplacianToRoundOff)
{
  const SparseMatrix lower = GridLaplacianLower(60);
  const SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
  Eigen::MatrixXd b(lower.rows(), 2);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
  {
    b(i, 0) = std::sin(0.01 * i);
    b(i, 1) = 1.0;
  }
  Eigen::MatrixXd reference;
  for (const std::string& name : NamesWithDefault())
  {
    SCOPED_TRACE(name);
    auto s = SymmetricSolverFactory(name)();
    ASSERT_TRUE(s->LowerTriangleOnly());
    s->AnalyzePattern(lower);
    // Two numeric factorizations on one analysis, with different values (the Newton loop).
    ASSERT_TRUE(s->Factorize(2.0 * lower));
    ASSERT_TRUE(s->Factorize(lower));
    const Eigen::MatrixXd x = s->Solve(b);
    ASSERT_EQ(x.rows(), b.rows());
    ASSERT_EQ(x.cols(), 2);
    EXPECT_LT((full * x - b).norm() / b.norm(), 1e-12);
    if (reference.size() == 0)
    {
      reference = x;
    }
    else
    {
      EXPECT_LT((x - reference).norm() / reference.norm(), 1e-10);
    }
  }
}

TEST(SparseSolver, RefusesIndefiniteAndNaN)
{
  const SparseMatrix lower = GridLaplacianLower(20);
  SparseMatrix nan = lower;
  nan.valuePtr()[nan.nonZeros() / 2] = std::numeric_limits<double>::quiet_NaN();
  for (const std::string& name : NamesWithDefault())
  {
    SCOPED_TRACE(name);
    auto s = SymmetricSolverFactory(name)();
    s->AnalyzePattern(lower);
    EXPECT_FALSE(s->Factorize(-1.0 * lower)) << "negative definite accepted";
    EXPECT_FALSE(s->Factorize(nan)) << "NaN entry accepted";
    EXPECT_TRUE(s->Factorize(lower)) << "a refusal left the solver unusable";
  }
}

TEST(SparseSolver, RicciFlowSameRectangleWithEverySolver)
{
  // A planar 2 x 1 rectangle maps onto itself: the modulus H / W is exactly 0.5.
  const Grid g = MakeGrid(40, 20, 2.0, 1.0);
  double reference = 0;
  for (const std::string& name : NamesWithDefault())
  {
    SCOPED_TRACE(name);
    RicciFlowOptions options;
    options.Solver = SymmetricSolverFactory(name);
    options.Threads = 1;
    const RicciFlowResult r = RicciFlowToRectangle(g.Mesh, g.Loop, g.Corners, options);
    EXPECT_LE(r.CurvatureResidual, options.Tolerance);
    EXPECT_NEAR(r.Modulus, 0.5, 1e-6);
    EXPECT_EQ(r.FoldedTriangles, 0);
    if (reference == 0)
    {
      reference = r.Modulus;
    }
    else
    {
      EXPECT_NEAR(r.Modulus, reference, 1e-9 * reference);
    }
  }
}

TEST(SparseSolver, CholmodSupernodalAndSimplicialAgree)
{
  // MakeCholmodSolver switches from simplicial to supernodal at CholmodSupernodalMinimumRows
  // (issue 21); the test matrices are smaller, so both modes are forced here: threshold 0
  // (always supernodal) and one above every size (always simplicial).
  if (!HaveCholmod())
  {
    GTEST_SKIP() << "built without CHOLMOD";
  }
  const SparseMatrix lower = GridLaplacianLower(60);
  const SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
  Eigen::MatrixXd b(lower.rows(), 1);
  for (Eigen::Index i = 0; i < b.rows(); ++i)
  {
    b(i, 0) = std::cos(0.02 * i);
  }
  SparseMatrix nan = lower;
  nan.valuePtr()[nan.nonZeros() / 2] = std::numeric_limits<double>::quiet_NaN();
  const Grid g = MakeGrid(40, 20, 2.0, 1.0);
  Eigen::MatrixXd x[2];
  double modulus[2] = { 0, 0 };
  for (int mode = 0; mode < 2; ++mode)
  {
    SCOPED_TRACE(mode == 0 ? "supernodal" : "simplicial");
    const Eigen::Index threshold = mode == 0 ? 0 : std::numeric_limits<Eigen::Index>::max();
    auto s = MakeCholmodSolver("auto", threshold);
    s->AnalyzePattern(lower);
    EXPECT_FALSE(s->Factorize(-1.0 * lower)) << "negative definite accepted";
    EXPECT_FALSE(s->Factorize(nan)) << "NaN entry accepted";
    ASSERT_TRUE(s->Factorize(lower));
    x[mode] = s->Solve(b);
    EXPECT_LT((full * x[mode] - b).norm() / b.norm(), 1e-12);
    RicciFlowOptions options;
    options.Solver = [threshold] { return MakeCholmodSolver("auto", threshold); };
    options.Threads = 1;
    const RicciFlowResult r = RicciFlowToRectangle(g.Mesh, g.Loop, g.Corners, options);
    EXPECT_LE(r.CurvatureResidual, options.Tolerance);
    EXPECT_NEAR(r.Modulus, 0.5, 1e-6);
    modulus[mode] = r.Modulus;
  }
  EXPECT_LT((x[0] - x[1]).norm() / x[1].norm(), 1e-10);
  EXPECT_NEAR(modulus[0], modulus[1], 1e-9 * modulus[1]);
}
