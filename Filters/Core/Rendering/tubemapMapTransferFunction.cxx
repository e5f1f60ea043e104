// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapTransferFunction.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace tubemap
{
namespace
{
void CheckNode(const double* node, int n, bool opacity)
{
  for (int c = 0; c < n; ++c)
  {
    if (!std::isfinite(node[c]))
    {
      throw Error("a transfer function node has a non-finite value");
    }
  }
  for (int c = 1; c < n; ++c)
  {
    if (node[c] < 0.0 || node[c] > 1.0)
    {
      std::ostringstream msg;
      msg << "a " << (opacity ? "opacity" : "colour") << " transfer function node at " << node[0]
          << " HU has " << (opacity ? "opacity " : "a component ") << node[c]
          << "; values must lie in [0, 1]";
      throw Error(msg.str());
    }
  }
}

template <std::size_t N>
void Build(const std::vector<std::array<double, N>>& nodes, bool opacity,
  std::vector<double>& x, std::vector<double>& values)
{
  std::vector<std::size_t> order(nodes.size());
  std::iota(order.begin(), order.end(), 0);
  for (const auto& n : nodes)
  {
    CheckNode(n.data(), static_cast<int>(N), opacity);
  }
  // Stable: equal x keep their given order, so a step keeps its direction.
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return nodes[a][0] < nodes[b][0]; });
  for (std::size_t i : order)
  {
    x.push_back(nodes[i][0]);
    for (std::size_t c = 1; c < N; ++c)
    {
      values.push_back(nodes[i][c]);
    }
  }
}
}

MapTransferFunction MapTransferFunction::Color(const std::vector<std::array<double, 4>>& nodes)
{
  MapTransferFunction f;
  Build(nodes, false, f.X, f.Values);
  f.NumberOfComponents = 3;
  return f;
}

MapTransferFunction MapTransferFunction::Opacity(const std::vector<std::array<double, 2>>& nodes)
{
  MapTransferFunction f;
  Build(nodes, true, f.X, f.Values);
  f.NumberOfComponents = 1;
  return f;
}

void MapTransferFunction::Evaluate(double x, double* out) const
{
  const int nc = this->NumberOfComponents;
  if (this->X.empty())
  {
    std::fill(out, out + nc, 0.0);
    return;
  }
  if (!(x > this->X.front()))
  {
    std::copy(this->Values.begin(), this->Values.begin() + nc, out);
    return;
  }
  if (x >= this->X.back())
  {
    std::copy(this->Values.end() - nc, this->Values.end(), out);
    return;
  }
  // First node with X > x; x lies in [X[hi-1], X[hi]).
  const std::size_t hi =
    static_cast<std::size_t>(std::upper_bound(this->X.begin(), this->X.end(), x) - this->X.begin());
  const std::size_t lo = hi - 1;
  const double span = this->X[hi] - this->X[lo];
  const double t = span > 0.0 ? (x - this->X[lo]) / span : 1.0;
  for (int c = 0; c < nc; ++c)
  {
    const double a = this->Values[lo * nc + c];
    const double b = this->Values[hi * nc + c];
    out[c] = a + t * (b - a);
  }
}

std::vector<float> MapTransferFunction::Table(int size) const
{
  if (size < 2)
  {
    throw Error("a transfer function lookup table needs at least 2 entries");
  }
  std::vector<float> table(static_cast<std::size_t>(size) * 4, 0.0f);
  const double lo = this->MinX();
  const double hi = this->MaxX();
  for (int i = 0; i < size; ++i)
  {
    const double x = lo + (hi - lo) * i / (size - 1);
    double v[3] = { 0.0, 0.0, 0.0 };
    this->Evaluate(x, v);
    float* e = &table[static_cast<std::size_t>(i) * 4];
    if (this->NumberOfComponents == 3)
    {
      e[0] = static_cast<float>(v[0]);
      e[1] = static_cast<float>(v[1]);
      e[2] = static_cast<float>(v[2]);
      e[3] = 1.0f;
    }
    else
    {
      e[0] = e[1] = e[2] = e[3] = static_cast<float>(v[0]);
    }
  }
  return table;
}

namespace rendering
{
TransferTable::TransferTable(const MapTransferFunction& f, int size)
  : Min(f.MinX())
  , Max(f.MaxX())
  , Size(size)
  , RGBA(f.Table(size))
{
}
}
}
