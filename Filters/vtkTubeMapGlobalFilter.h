// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapGlobalFilter
 * @brief Abstract base of the step filters whose method is global (it needs the whole surface or
 * centerline): their RequestData, written once.
 *
 * Under ParaView's MPI server rank 0 computes on the gathered pieces and the other ranks return
 * empty outputs (vtkTubeMapParallelGather.h, RunGlobalRequest). Subclasses implement Execute(),
 * which fills the vtkPolyData of every output port; a tubemap::Error it throws becomes a
 * vtkErrorMacro naming the problem and empty outputs; an abort request leaves empty outputs.
 */
#ifndef vtkTubeMapGlobalFilter_h
#define vtkTubeMapGlobalFilter_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>
#include <utility>
#include <vector>

class TUBEMAPFILTERS_EXPORT vtkTubeMapGlobalFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAbstractMacro(vtkTubeMapGlobalFilter, vtkPolyDataAlgorithm);

protected:
  // finalProgress false: the subclass reports its own progress to the end (RunRequest's
  // finalProgress, vtkTubeMapCoreBridge.h).
  explicit vtkTubeMapGlobalFilter(
    int numberOfInputPorts = 1, int numberOfOutputPorts = 1, bool finalProgress = true);
  ~vtkTubeMapGlobalFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) final;
  /// Marks input `port` optional, of `dataType` (the subclass's constructor calls it); every
  /// other port requires a vtkPolyData.
  void SetOptionalInputPort(int port, const char* dataType = "vtkDataObject");
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// Fills `outputs` (one vtkPolyData per output port) from `inputs` (the gathered ones on rank
  /// 0 under MPI); throws tubemap::Error (as std::exception) on bad input.
  virtual void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) = 0;

private:
  // Deleted here, so for every subclass too.
  vtkTubeMapGlobalFilter(const vtkTubeMapGlobalFilter&) = delete;
  void operator=(const vtkTubeMapGlobalFilter&) = delete;
  bool FinalProgress;
  std::vector<std::pair<int, std::string>> OptionalInputPorts;
};

#endif
