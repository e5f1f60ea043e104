// SPDX-License-Identifier: BSD-3-Clause
// Retired: the helper constrained Delaunay triangulator that lived here was merged into the
// one the pipeline uses, Conformal/tubemapTargetTriangulation.h (TriangulateTargetPolygon).
// This header only forwards to it, for Pipeline/Testing/TestContextPreservingMap.cxx, which
// still includes it (without using it). Once that include is gone, delete this folder and
// remove "Triangulation" from _tubemap_core_parts in Filters/Core/CMakeLists.txt.
#ifndef tubemapConstrainedDelaunay_h
#define tubemapConstrainedDelaunay_h

#include "tubemapTargetTriangulation.h"

#endif
