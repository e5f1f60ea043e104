// SPDX-License-Identifier: BSD-3-Clause
// The property lines of every TubeMap PrintSelf ("<indent>Name: value"), written once, and the
// .cxx side of vtkTubeMapSetGet.h's class opening: vtkTubeMapDefineAlgorithmMacro.
//
// Private to TubeMap's modules (not wrapped, not installed); header-only and VTK-core only, so
// that IO and Rendering can use it as well as the filters.
#ifndef vtkTubeMapPrintProperties_h
#define vtkTubeMapPrintProperties_h

#include <vtkIndent.h>
#include <vtkObjectFactory.h>

#include <algorithm>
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
// by spaces or commas, in the order of `values`, e.g.
//   PrintProperties(os, indent, "Iterations Factor", this->Iterations, this->Factor);
template <class... Values>
void PrintProperties(std::ostream& os, vtkIndent indent, const char* names, const Values&... values)
{
  std::string spaced(names);
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream list(spaced);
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

// The definitions that go with vtkTubeMapSetGet.h's vtkTubeMapDeclareAbstractMacro and
// vtkTubeMapDeclareAlgorithmMacro: PrintSelf prints the superclass's lines, then
// "<indent>Name: value" for each member listed (one or more, by name: RadiusMethod, not
// this->RadiusMethod); vtkTubeMapDefineAlgorithmMacro adds New() (vtkStandardNewMacro), e.g.
//   vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonRadius, RadiusMethod, SmoothingIterations);
// A class whose PrintSelf prints anything else writes it out instead.
#define vtkTubeMapDefinePrintSelfMacro(thisClass, ...)                                             \
  void thisClass::PrintSelf(ostream& os, vtkIndent indent)                                         \
  {                                                                                                \
    this->Superclass::PrintSelf(os, indent);                                                       \
    ::tubemap::vtkbridge::PrintProperties(os, indent, #__VA_ARGS__, __VA_ARGS__);                  \
  }

#define vtkTubeMapDefineAlgorithmMacro(thisClass, ...)                                             \
  vtkStandardNewMacro(thisClass);                                                                  \
  vtkTubeMapDefinePrintSelfMacro(thisClass, __VA_ARGS__)

// A filter whose properties are its core options of the same names lists them once, as an
// X-macro, e.g.  #define tubemapSpacingOptions(X) X(Iterations) X(Factor)  and copies them
// with these, between its members and the core options struct, which is the local `o`:
//   constructor:  const tubemap::SpacingOptions o; tubemapSpacingOptions(vtkTubeMapOptionFromCore)
//   RequestData:  tubemap::SpacingOptions o; tubemapSpacingOptions(vtkTubeMapOptionToCore)
#define vtkTubeMapOptionFromCore(name) this->name = o.name;
#define vtkTubeMapOptionToCore(name) o.name = this->name;

#endif
