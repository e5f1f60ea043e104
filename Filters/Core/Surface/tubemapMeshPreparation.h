// SPDX-License-Identifier: BSD-3-Clause
// The mesh preparation the one-step map starts with, as one function that the mesh-validation
// step filter runs too: validation (tubemapMeshValidation.h) and, when it found isolated
// non-manifold edges or vertices and the repair is on, their repair (tubemapNonManifoldRepair.h)
// and a second validation of the repaired mesh.
// Input is the report of the mesh as given (before any repair); Validation is that of the mesh
// handed on (the repaired one when NonManifold.Changed). Whether it is usable is for the caller
// to say (DescribeMeshProblems). Throws tubemap::Error "input mesh: ..." when the repair refuses
// (more defects than it repairs, see tubemapNonManifoldRepair.h); tubemap::Aborted from progress.
#ifndef tubemapMeshPreparation_h
#define tubemapMeshPreparation_h

#include "tubemapMeshValidation.h"
#include "tubemapNonManifoldRepair.h"

namespace tubemap
{
struct PreparedMesh
{
  MeshReport Input;
  NonManifoldRepair NonManifold;
  MeshValidation Validation;
};

PreparedMesh ValidateAndRepairNonManifold(const TriMesh& mesh, bool repairNonManifold,
  const MeshValidationOptions& options = {}, const ProgressCallback& progress = {});
}

#endif
