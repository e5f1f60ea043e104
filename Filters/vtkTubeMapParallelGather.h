// SPDX-License-Identifier: BSD-3-Clause
// TubeMap's filters under ParaView's MPI server (pvserver -n N, pvbatch under mpiexec).
//
// ParaView runs every filter on every rank, each with its own piece of the data (piece r of N
// requested on rank r). TubeMap's method is global (one skeleton, one conformal map of the whole
// surface), so a filter cannot work on a piece: ParallelInputs gathers every input's pieces to
// rank 0, rank 0 computes once, and the other ranks return empty outputs without a message.
// Polydata pieces are merged into one surface whose duplicated boundary points are welded (by the
// GlobalIds attribute when every piece has one, restoring the original point and cell order;
// otherwise by exact coordinates); a mesh held by one rank alone is passed on unchanged, so the
// map is bit-identical to the serial run. Image pieces are assembled into one image. An image
// computed on rank 0 is delivered to the ranks by extent (~ParallelInputs).
//
// Progress and abort under MPI: the work, and so the progress, is rank 0's. Its filter reports
// ProgressEvents rising from 0 to 1 as in a serial run; the other ranks report only the
// executive's 0 and 1 around their (immediate) return. AbortExecute is acted on where it is set:
// an observer of rank 0's filter that sets it stops the computation at the next progress report,
// rank 0 empties its outputs and returns 1 without a message, and, the other ranks' outputs being
// empty already, every rank has returned from the same collectives (the gather before the work,
// the image broadcast of ~ParallelInputs after it) so no rank waits. An abort on another rank
// has nothing left to stop. ParaView's VTK (9.2) neither re-executes an aborted filter by itself
// nor clears AbortExecute, so each request clears it first (here and in RunRequest): after an
// abort, Modified() on every rank (as a property change in ParaView does) re-runs the filter,
// and its result is bit-identical to an un-aborted run. The executive still reports progress 1
// after an aborted run (VTK's behaviour, not ours); a filter downstream of an aborted one gets
// its empty output (the map renderers then stop without an error and set their own
// AbortExecute: vtkbridge::UpstreamAborted).
// Testing/ParaView/mpi_abort_worker.py checks this under mpiexec -n 2 and -n 3.
//
// Not handled: an upstream that gives every rank the whole mesh while asked for pieces (no such
// source in TubeMap or ParaView's readers) would be merged into doubled triangles.
//
// Gathering happens only when the pipeline asks for more than one piece under a controller with
// more than one process: a program that runs whole, independent pipelines on each MPI rank (a
// cohort) requests one piece and is left alone. Without VTK::ParallelCore (a VTK built without
// it) ParallelInputs is a pass-through.
//
// Private to TubeMap's modules (not wrapped, not installed).
#ifndef vtkTubeMapParallelGather_h
#define vtkTubeMapParallelGather_h

#include <vtkSmartPointer.h>

#include <functional>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkInformationVector;

namespace tubemap
{
namespace vtkbridge
{
class ParallelInputs
{
public:
  // Collective when gathering: every rank's RequestData must construct it, first thing, before
  // any early return (ParaView updates a pipeline on all ranks together, so they all do).
  ParallelInputs(vtkAlgorithm* algorithm, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

  // Whether RequestData gathers: a controller with more than one process and a request for more
  // than one piece on the first output. A filter whose RequestUpdateExtent asks its inputs for
  // the whole data (piece 0 of 1) must pass the request on unchanged instead when this holds, or
  // every rank would compute the whole result.
  static bool Applies(vtkInformationVector* outputVector);

  // False on ranks > 0 when gathering: their outputs have been emptied, RequestData returns 1.
  bool ComputesHere() const { return this->Computes; }
  // The inputs to compute with: the gathered ones on rank 0, the pipeline's own otherwise.
  vtkInformationVector** Inputs() { return this->Pointers.data(); }
  // Collective when gathering, so on every rank and at every return of RequestData (rank 0's
  // errors included): rank 0's image outputs are sent to every rank and each keeps the extent
  // its pipeline asked for, as ParaView splits an image between the ranks by extent to show it
  // (an image held whole by rank 0 alone hung ParaView's image representation).
  ~ParallelInputs();
  ParallelInputs(const ParallelInputs&) = delete;
  ParallelInputs& operator=(const ParallelInputs&) = delete;

  // Whether the pieces were gathered (more than one rank).
  bool Gathered() const { return this->DidGather; }

private:
  bool Computes = true;
  bool DidGather = false;
  std::vector<vtkSmartPointer<vtkInformationVector>> Vectors;
  std::vector<vtkInformationVector*> Pointers;
  vtkInformationVector* Outputs = nullptr;
};

// The RequestData of a filter whose method is global, written once: constructs ParallelInputs
// first (as it must be), returns 1 on the ranks that do not compute, and otherwise runs `body`
// with the inputs to compute with (the gathered ones on rank 0, the pipeline's own when not
// gathering) under RunRequest (vtkTubeMapCoreBridge.h: errors, abort, final progress) with the
// same `outputs`, `finalProgress` and `prefix`. The image outputs are shared out to the ranks
// after `body`, as ~ParallelInputs says.
int RunGlobalRequest(vtkAlgorithm* algorithm, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const std::vector<vtkDataObject*>& outputs,
  const std::function<void(vtkInformationVector** inputs)>& body, bool finalProgress = true,
  const char* prefix = "");
}
}

#endif
