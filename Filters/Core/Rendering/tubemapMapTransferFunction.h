// SPDX-License-Identifier: BSD-3-Clause
// Piecewise-linear transfer functions for direct volume rendering of the map, and the lookup
// table both renderers (CPU and GPU) evaluate them through.
//
// A function is a list of nodes (x, value...) with x in HU. Between nodes it is linear; below the
// first and above the last node it is constant (the end values), as VTK's transfer functions
// with clamping on. Nodes are sorted by x on construction; equal x values are allowed (a step).
//
// Lookup table: renderers do not evaluate the nodes per sample; they sample the function at
// `size` evenly spaced x from the first to the last node (entries 0 .. size-1) and interpolate
// linearly between entries (so a step becomes a ramp one entry wide). VTK's volume mapper (the GPU
// renderer) samples the same functions into its own tables.
//
// Failure modes (tubemap::Error): no nodes where a function is required, a non-finite node, an
// opacity outside [0, 1], a colour component outside [0, 1], a lookup table of fewer than 2
// entries.
#ifndef tubemapMapTransferFunction_h
#define tubemapMapTransferFunction_h

#include "tubemapTypes.h"

#include <array>
#include <vector>

namespace tubemap
{
// HU -> (r, g, b) in [0, 1]: nodes (HU, r, g, b).
// HU -> alpha in [0, 1] per OpacityUnitDistance of ray: nodes (HU, alpha).
class MapTransferFunction
{
public:
  MapTransferFunction() = default;
  // Colour function from (HU, r, g, b) nodes.
  static MapTransferFunction Color(const std::vector<std::array<double, 4>>& nodes);
  // Opacity function from (HU, alpha) nodes.
  static MapTransferFunction Opacity(const std::vector<std::array<double, 2>>& nodes);

  bool Empty() const { return this->X.empty(); }
  int Components() const { return this->NumberOfComponents; }
  std::size_t NumberOfNodes() const { return this->X.size(); }
  double MinX() const { return this->X.empty() ? 0.0 : this->X.front(); }
  double MaxX() const { return this->X.empty() ? 0.0 : this->X.back(); }

  // The exact piecewise-linear value (components 0..Components()-1 written to out).
  void Evaluate(double x, double* out) const;

  // The lookup table: `size` entries of 4 floats (r, g, b, a; the colour function fills rgb and
  // a = 1, the opacity function fills a and rgb = a), spanning [MinX(), MaxX()].
  std::vector<float> Table(int size) const;

private:
  std::vector<double> X;
  std::vector<double> Values; // NumberOfComponents per node
  int NumberOfComponents = 0;
};

namespace rendering
{
// A transfer-function lookup table as the renderers use it.
struct TransferTable
{
  double Min = 0.0;
  double Max = 1.0;
  int Size = 0;
  std::vector<float> RGBA; // Size * 4

  TransferTable() = default;
  TransferTable(const MapTransferFunction& f, int size);

  // Linear interpolation between entries; x is clamped to [Min, Max]. Writes 4 floats.
  void Lookup(double x, float* rgba) const
  {
    double t = (this->Max > this->Min) ? (x - this->Min) / (this->Max - this->Min) : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    if (!(t == t))
    {
      t = 0.0;
    }
    const double pos = t * (this->Size - 1);
    int i = static_cast<int>(pos);
    i = i > this->Size - 2 ? this->Size - 2 : i;
    const float f = static_cast<float>(pos - i);
    const float* a = &this->RGBA[static_cast<std::size_t>(i) * 4];
    for (int c = 0; c < 4; ++c)
    {
      rgba[c] = a[c] + f * (a[c + 4] - a[c]);
    }
  }
};
}
}

#endif
