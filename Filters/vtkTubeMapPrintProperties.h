// SPDX-License-Identifier: BSD-3-Clause
// The property lines of every TubeMap PrintSelf ("<indent>Name: value"), written once.
//
// Private to TubeMap's modules (not wrapped, not installed); header-only and VTK-core only, so
// that IO and Rendering can use it as well as the filters.
#ifndef vtkTubeMapPrintProperties_h
#define vtkTubeMapPrintProperties_h

#include <vtkIndent.h>

#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace tubemap
{
namespace vtkbridge
{
namespace detail
{
template <class T>
void PrintValue(std::ostream& os, const T& value)
{
  os << value;
}
// A vector property (vtkSetVector3Macro and the like, or a list): its components separated by
// spaces.
template <class T, std::size_t N>
void PrintValue(std::ostream& os, const T (&values)[N])
{
  for (std::size_t i = 0; i < N; ++i)
  {
    os << (i ? " " : "") << values[i];
  }
}
template <class T>
void PrintValue(std::ostream& os, const std::vector<T>& values)
{
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    os << (i ? " " : "") << values[i];
  }
}
}

// Prints "<indent>Name: value\n" for each value; `names` lists the properties' names separated
// by spaces, in the order of `values`, e.g.
//   PrintProperties(os, indent, "Iterations Factor", this->Iterations, this->Factor);
template <class... Values>
void PrintProperties(std::ostream& os, vtkIndent indent, const char* names, const Values&... values)
{
  std::istringstream list(names);
  std::string name;
  auto line = [&](const auto& value) {
    list >> name;
    os << indent << name << ": ";
    detail::PrintValue(os, value);
    os << "\n";
  };
  (line(values), ...);
}
}
}

#endif
