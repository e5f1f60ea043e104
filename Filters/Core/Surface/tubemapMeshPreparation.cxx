// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMeshPreparation.h"

#include <string>

namespace tubemap
{
PreparedMesh ValidateAndRepairNonManifold(const TriMesh& mesh, bool repairNonManifold,
  const MeshValidationOptions& options, const ProgressCallback& progress)
{
  PreparedMesh out;
  out.Validation = ValidateMesh(mesh, options, progress);
  out.Input = out.Validation.Report;
  if (repairNonManifold && NeedsNonManifoldRepair(out.Input))
  {
    try
    {
      out.NonManifold = RepairNonManifold(out.Validation.Mesh);
    }
    catch (const Error& e)
    {
      throw Error(std::string("input mesh: ") + e.what());
    }
    out.Validation = ValidateMesh(out.NonManifold.Mesh, options);
  }
  return out;
}
}
