"""Progress and abort of the global TubeMap filters under MPI: run by `mpiexec -n N pvbatch
--symmetric` (or by `pvbatch --symmetric` alone: the same checks serially) through Testing/Scripts/run_mpi_pvbatch.py (which checks that no rank printed an
error and that rank 0 printed "ok: done"; its TUBEMAP_MPI_TIMEOUT is the hang guard).

Every rank builds the same plain VTK pipeline (the coarse phantom -> vtkTubeMapContextPreservingMap
-> vtkTubeMapMapRayCaster) and updates piece `rank` of N, as ParaView does, so the filters gather
to rank 0 under the global controller (Filters/vtkTubeMapParallelGather.h). Checked:
1. progress: rank 0 sees the map filter's ProgressEvents rise monotonely from 0 to 1 through
   several values; the other ranks return empty outputs;
2. abort: an observer on rank 0 sets AbortExecute once progress passes 0.2; every rank returns
   (a barrier after it) with empty outputs, well before the full run's time; then, after
   Modified() on every rank and without the observer, the map is bit-identical to the un-aborted
   one, which is bit-identical to a serial run on rank 0 (piece 0 of 1: no gathering);
3. the same abort on the CPU map ray caster.

Not a test_*.py file: ctest registers it explicitly (Testing/CMakeLists.txt), with mpiexec."""
import sys
import time

import numpy as np
from vtkmodules.vtkParallelCore import vtkMultiProcessController
from vtkmodules.util import numpy_support as ns
from tubemap.tubemapFilters import vtkTubeMapColonPhantomSource, vtkTubeMapContextPreservingMap
from tubemap.tubemapRendering import vtkTubeMapMapRayCaster

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
THRESHOLD = 0.2


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + "[rank %d] " % rank + msg)
    sys.stdout.flush()
    if not cond:
        # The other ranks may wait in a collective: run_mpi_pvbatch's timeout ends them.
        sys.exit(1)


# One rank (pvbatch alone) checks the same serially: no gathering, the abort and the recovery.
check(controller is not None, "%d rank(s) under the global controller (pvbatch --symmetric)" % ranks)


def pipeline():
    src = vtkTubeMapColonPhantomSource()
    src.SetSeed(1)
    src.SetRingSpacing(4.0)
    src.SetVerticesPerRing(32)
    src.SetGenerateVolume(0)
    cpm = vtkTubeMapContextPreservingMap()
    cpm.SetInputConnection(0, src.GetOutputPort(0))
    cpm.SetInputConnection(1, src.GetOutputPort(1))
    return src, cpm


class Progress:
    """Records an algorithm's ProgressEvents; aborts it once past `abort_at` when given."""

    def __init__(self, algorithm, abort_at=None):
        self.values = []
        self.aborted_at = None
        self.algorithm = algorithm
        self.abort_at = abort_at
        self.tag = algorithm.AddObserver("ProgressEvent", self)

    def __call__(self, obj, event):
        p = obj.GetProgress()
        self.values.append(p)
        if self.abort_at is not None and self.aborted_at is None and p > self.abort_at:
            self.aborted_at = p
            obj.SetAbortExecute(1)

    def remove(self):
        self.algorithm.RemoveObserver(self.tag)


def points(d):
    return ns.vtk_to_numpy(d.GetPoints().GetData()).copy() if d.GetPoints() else np.zeros((0, 3))


def empty(alg):
    for port in range(alg.GetNumberOfOutputPorts()):
        d = alg.GetOutputDataObject(port)
        if d.GetNumberOfPoints() != 0 or d.GetFieldData().GetNumberOfArrays() != 0:
            return False
    return True


# The serial reference, on rank 0 alone: piece 0 of 1 does not gather (no collective).
if rank == 0:
    _, serial = pipeline()
    serial.UpdatePiece(0, 1, 0)
    reference = points(serial.GetOutput())
    check(serial.GetOutput().GetNumberOfCells() > 1000, "the serial map (%d points)" % len(reference))
controller.Barrier()

# 1. Progress of an un-aborted run.
src, cpm = pipeline()
progress = Progress(cpm)
t = time.time()
cpm.UpdatePiece(rank, ranks, 0)
controller.Barrier()
full_seconds = time.time() - t  # every rank's, as the aborted run's below
progress.remove()
v = progress.values
if rank == 0:
    distinct = sorted(set(v))
    check(len(v) > 0 and v[0] == 0.0 and v[-1] == 1.0, "progress from %s to %s" % (v[:1], v[-1:]))
    check(all(b >= a for a, b in zip(v, v[1:])), "progress is monotone (%d events)" % len(v))
    check(len(distinct) >= 10, "progress takes %d distinct values" % len(distinct))
    check(np.array_equal(points(cpm.GetOutput()), reference),
          "the map under %d ranks is bit-identical to the serial one (%.2f s)" % (ranks, full_seconds))
    undisturbed = points(cpm.GetOutput())
else:
    check(empty(cpm), "no map on this rank (%.2f s; progress events %s)" % (full_seconds, sorted(set(v))))
controller.Barrier()

# 2. Abort the map on rank 0 past THRESHOLD.
cpm.Modified()
progress = Progress(cpm, THRESHOLD if rank == 0 else None)
t = time.time()
cpm.UpdatePiece(rank, ranks, 0)
aborted_seconds = time.time() - t
controller.Barrier()  # every rank came back
all_back = time.time() - t
progress.remove()
check(empty(cpm), "the aborted map's outputs are empty (%.2f s; all ranks back in %.2f s; full run %.2f s)"
      % (aborted_seconds, all_back, full_seconds))
if rank == 0:
    check(progress.aborted_at is not None, "aborted at progress %.3f" % (progress.aborted_at or -1))
    after = [p for p in progress.values[progress.values.index(progress.aborted_at) + 1:] if p < 1.0]
    check(len(after) <= 2, "no progress once aborted (%d more events below 1; the last %s)"
          % (len(after), progress.values[-2:]))
# The hang guard proper is run_mpi_pvbatch's timeout; this says the abort stopped the work early.
check(all_back < 0.8 * full_seconds + 1.0, "the abort returned early (%.2f s vs %.2f s)" % (all_back, full_seconds))

# The filter recovers: re-run (ParaView modifies a filter on every rank when a property changes).
cpm.Modified()
t = time.time()
cpm.UpdatePiece(rank, ranks, 0)
again = time.time() - t
if rank == 0:
    check(np.array_equal(points(cpm.GetOutput()), undisturbed),
          "after the abort the map is bit-identical to the un-aborted one (%.2f s)" % again)
else:
    check(empty(cpm), "no map on this rank after the re-run")
controller.Barrier()

# 3. The same abort on the CPU map ray caster (its input map is up to date: only it runs).
ray = vtkTubeMapMapRayCaster()
ray.SetInputConnection(cpm.GetOutputPort(0))
ray.SetMode(2)
ray.SetLongerSidePixels(1280)
t = time.time()
ray.UpdatePiece(rank, ranks, 0)
controller.Barrier()
ray_full = time.time() - t
image_points = ray.GetOutput().GetNumberOfPoints()
check(ray.GetOutput().GetNumberOfPoints() > 0 or rank > 0,
      "the ray-cast image (%d points here, %.2f s)" % (image_points, ray_full))
reference_image = ns.vtk_to_numpy(ray.GetOutput().GetPointData().GetScalars()).copy() if image_points else None
controller.Barrier()
ray.Modified()
progress = Progress(ray, THRESHOLD if rank == 0 else None)
t = time.time()
ray.UpdatePiece(rank, ranks, 0)
controller.Barrier()
ray_aborted = time.time() - t
progress.remove()
check(ray.GetOutput().GetNumberOfPoints() == 0, "the aborted ray cast is empty (all ranks back in %.2f s, full %.2f s)"
      % (ray_aborted, ray_full))
if rank == 0:
    check(progress.aborted_at is not None, "the ray cast aborted at progress %.3f" % (progress.aborted_at or -1))
check(ray_aborted < 0.8 * ray_full + 1.0, "the ray cast's abort returned early")
ray.Modified()
ray.UpdatePiece(rank, ranks, 0)
if image_points:
    check(np.array_equal(ns.vtk_to_numpy(ray.GetOutput().GetPointData().GetScalars()), reference_image),
          "after the abort the ray-cast image is the un-aborted one")
controller.Barrier()
if rank == 0:
    print("ok: done")
