// SPDX-License-Identifier: BSD-3-Clause
// The declaration lines that every TubeMap VTK class repeats, written once (as vtkSetGet.h does
// for VTK's): the New/type/PrintSelf opening of a class and its property accessors. Before
// these, each of the ~40 headers spelled the same lines out, and they were most of the
// repeated code `duplicates` lists (issue 20).
//
// VTK's wrappers (vtkWrapHierarchy, vtkWrapPython, vtkWrapClientServer) preprocess the headers
// they wrap with the module's include path, so they expand these macros like VTK's own: the
// Python and ParaView methods are the same as with the lines written out (checked by comparing
// dir() of every wrapped class, and by the ParaView XML tests, whose properties name the
// accessors). A parameter's documentation (meaning, units, default) stays in the class comment
// or in a comment on the line above its macro.
//
// The opening (public section, first line):
//   vtkTubeMapDeclareAlgorithmMacro(thisClass, superclass);
//     static thisClass* New(); vtkTypeMacro(thisClass, superclass);
//     void PrintSelf(ostream& os, vtkIndent indent) override;
//   vtkTubeMapDeclareAbstractMacro(thisClass, superclass);
//     the same without New(), for the abstract bases.
// The .cxx side, vtkStandardNewMacro plus a PrintSelf of "Name: value" lines, is
// vtkTubeMapDefineAlgorithmMacro in vtkTubeMapPrintProperties.h.
//
// The properties, each for a member `name` of type `type` (the member itself is declared in the
// private section, with its default):
//   vtkTubeMapSetGetMacro(name, type);              vtkSetMacro + vtkGetMacro
//   vtkTubeMapSetGetClampMacro(name, type, lo, hi); vtkSetClampMacro + vtkGetMacro
//   vtkTubeMapSetGetBooleanMacro(name);             vtkSetMacro, vtkGetMacro, vtkBooleanMacro
//                                                   of a bool (nameOn / nameOff)
//   vtkTubeMapSetGetVector3Macro(name, type);       vtkSetVector3Macro + vtkGetVector3Macro
//   vtkTubeMapSetGetStringMacro(name);              vtkSetStdStringFromCharMacro +
//                                                   vtkGetCharFromStdStringMacro of a std::string
#ifndef vtkTubeMapSetGet_h
#define vtkTubeMapSetGet_h

#include <vtkSetGet.h>

#define vtkTubeMapDeclareAbstractMacro(thisClass, superclass)                                      \
  vtkTypeMacro(thisClass, superclass);                                                             \
  void PrintSelf(ostream& os, vtkIndent indent) override

#define vtkTubeMapDeclareAlgorithmMacro(thisClass, superclass)                                     \
  static thisClass* New();                                                                         \
  vtkTubeMapDeclareAbstractMacro(thisClass, superclass)

#define vtkTubeMapSetGetMacro(name, type)                                                          \
  vtkSetMacro(name, type);                                                                         \
  vtkGetMacro(name, type)

#define vtkTubeMapSetGetClampMacro(name, type, lo, hi)                                             \
  vtkSetClampMacro(name, type, lo, hi);                                                            \
  vtkGetMacro(name, type)

#define vtkTubeMapSetGetBooleanMacro(name)                                                         \
  vtkSetMacro(name, bool);                                                                         \
  vtkGetMacro(name, bool);                                                                         \
  vtkBooleanMacro(name, bool)

#define vtkTubeMapSetGetVector3Macro(name, type)                                                   \
  vtkSetVector3Macro(name, type);                                                                  \
  vtkGetVector3Macro(name, type)

#define vtkTubeMapSetGetStringMacro(name)                                                          \
  vtkSetStdStringFromCharMacro(name);                                                              \
  vtkGetCharFromStdStringMacro(name)

#endif
