// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMapRayCaster
 * @brief The CPU map renderer (paper section 5.3): volumetric ray casting from the skeleton
 * through the flattened surface into the CT, multi-threaded over image rows.
 *
 * Inputs, output, parameters and failure modes: see vtkTubeMapMapRendererBase (port 0 the
 * flattened mesh with Position3D and CameraPosition, optional port 1 the CT volume; output an
 * RGBA image in map mm that overlays the mesh). The per-pixel work is tubemap::MapRayCaster in
 * the core (Filters/Core/Rendering/tubemapMapRayCaster.h).
 *
 * Threads: rows are split with vtkSMPTools::For (grain 8 rows); when VTK's SMP backend is
 * Sequential the filter selects STDThread (unless VTK_SMP_BACKEND_IN_USE asks for Sequential),
 * and the number of threads follows VTK_SMP_MAX_THREADS. The rows are rendered in about 32 batches so that progress is reported
 * (UpdateProgress) and abort is checked from the calling thread between batches; an aborted run
 * leaves an empty output.
 */
#ifndef vtkTubeMapMapRayCaster_h
#define vtkTubeMapMapRayCaster_h

#include "tubemapRenderingModule.h"
#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapMapRendererBase.h"

class TUBEMAPRENDERING_EXPORT vtkTubeMapMapRayCaster : public vtkTubeMapMapRendererBase
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapMapRayCaster, vtkTubeMapMapRendererBase);

protected:
  vtkTubeMapMapRayCaster() = default;
  ~vtkTubeMapMapRayCaster() override = default;

#ifndef __VTK_WRAP__
  bool RenderImage(const tubemap::MapRayCaster& caster, const tubemap::MapVolume* volume,
    std::uint8_t* rgba, float* hits, std::int32_t* triangleIds,
    tubemap::MapRenderStats& stats) override;
#endif
};

#endif
