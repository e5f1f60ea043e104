// SPDX-License-Identifier: BSD-3-Clause
// The view-plane properties of vtkTubeMapSkeletonProjection, vtkTubeMapSkeletonLayout and
// vtkTubeMapContextPreservingMap, declared once (vtkTubeMapSkeletonBridge.h's ViewProperties turns
// them into the core's layout options): ViewMode (the ViewModes enum: Supine, RightUp,
// Direction, Automatic, FromInput) and the vectors Right, Up, ViewDirection and UpHint.
// vtkTubeMapViewPlaneProperties(); goes in the class's public section (the wrappers see the enum
// and the accessors), vtkTubeMapViewPlaneMembers(); in its private section.
#ifndef vtkTubeMapViewPlane_h
#define vtkTubeMapViewPlane_h

#include "vtkTubeMapSetGet.h"

#define vtkTubeMapViewPlaneProperties()                                                            \
  enum ViewModes                                                                                   \
  {                                                                                                \
    Supine = 0,                                                                                    \
    RightUp = 1,                                                                                   \
    Direction = 2,                                                                                 \
    Automatic = 3,                                                                                 \
    FromInput = 4                                                                                  \
  };                                                                                               \
  vtkTubeMapSetGetClampMacro(ViewMode, int, Supine, FromInput);                                    \
  vtkTubeMapSetGetVector3Macro(Right, double);                                                     \
  vtkTubeMapSetGetVector3Macro(Up, double);                                                        \
  vtkTubeMapSetGetVector3Macro(ViewDirection, double);                                             \
  vtkTubeMapSetGetVector3Macro(UpHint, double)

#define vtkTubeMapViewPlaneMembers()                                                               \
  int ViewMode = Supine;                                                                           \
  double Right[3] = { 1, 0, 0 };                                                                   \
  double Up[3] = { 0, 0, 1 };                                                                      \
  double ViewDirection[3] = { 0, 1, 0 };                                                           \
  double UpHint[3] = { 0, 0, 1 }

#endif
