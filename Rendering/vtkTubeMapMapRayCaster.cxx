// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapRayCaster.h"

#include "tubemapMapRayCaster.h"
#include "vtkTubeMapCoreBridge.h"

#include <vtkObjectFactory.h>
#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <atomic>

vtkStandardNewMacro(vtkTubeMapMapRayCaster);

bool vtkTubeMapMapRayCaster::RenderImage(const tubemap::MapRayCaster& caster,
  const tubemap::MapVolume*, std::uint8_t* rgba, float* hits, std::int32_t* triangleIds,
  tubemap::MapRenderStats& stats)
{
  tubemap::vtkbridge::EnsureThreadedBackend(); // STDThread unless Sequential was asked for
  const int height = caster.Geometry().Height;
  const int batches = std::max(1, std::min(32, height / 16));
  vtkSMPThreadLocal<tubemap::MapRenderStats> local;
  std::atomic<bool> failed{ false };
  for (int b = 0; b < batches; ++b)
  {
    const vtkIdType r0 = static_cast<vtkIdType>(height) * b / batches;
    const vtkIdType r1 = static_cast<vtkIdType>(height) * (b + 1) / batches;
    vtkSMPTools::For(r0, r1, 8, [&](vtkIdType begin, vtkIdType end) {
      try
      {
        local.Local() += caster.RenderRows(
          static_cast<int>(begin), static_cast<int>(end), rgba, hits, triangleIds);
      }
      catch (...)
      {
        failed = true;
      }
    });
    this->UpdateProgress(static_cast<double>(b + 1) / batches);
    if (this->GetAbortExecute())
    {
      return false;
    }
  }
  if (failed)
  {
    vtkErrorMacro(<< "rendering a row failed (out of memory?)");
    return false;
  }
  for (const tubemap::MapRenderStats& s : local)
  {
    stats += s;
  }
  return true;
}

void vtkTubeMapMapRayCaster::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
