"""Benchmark: from a CT-sized phantom volume to the decimated lumen mesh and the centerline.

The phantom source samples its CT on a grid whose voxel count matches a 512 x 512 x 400 scan
(the paper's typical volume, section 6): the spacing is chosen from the phantom's box. Then
vtkTubeMapLumenSegmentation, vtkTubeMapLumenSurface (decimated to 5 % of the contour's faces,
as in the paper) and vtkTubeMapCenterlineExtraction run, each timed. Prints one line per stage,
the peak resident memory of the process (resource.getrusage, which includes the phantom's own
volume), and one JSON line. Targets: pipeline (segmentation + surface + centerline) <= 20 s on
2 cores, peak memory <= 3 GB; issue 21: <= 4 s (not met, see
Testing/Benchmarks/results-2026-12-25-pipeperf.json and results-2026-12-25-ct.json).

    . build-imaging/tubemap-env.sh
    /usr/bin/python3 Testing/Benchmarks/benchmark_imaging.py [--voxels N] [--spacing MM] [--threads T]
        [--dicom DIR]

--threads sets VTK_SMP_MAX_THREADS (the imaging filters' thread count) before TubeMap is loaded.
--dicom reads the CT from a DICOM series (e.g. `tubemap phantom --spacing 0.7362`'s) instead of
the phantom source, timed as the stage "read". Every stage also reports the process's CPU seconds
(all threads) and minor page faults (getrusage), which follow the other programs' load far less
than wall time on a shared machine. Stages run one after the other here: `tubemap map` runs the
surface and the centerline at once (Testing/Benchmarks/benchmark_ct.py measures that).
"""
import argparse
import json
import os
import resource
import sys
import time

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("--voxels", type=float, default=512 * 512 * 400,
                    help="voxel count of the phantom CT (default 512*512*400)")
parser.add_argument("--spacing", type=float, default=0.0, help="voxel size in mm (overrides --voxels)")
parser.add_argument("--threads", type=int, default=0, help="VTK_SMP_MAX_THREADS (default: unchanged)")
parser.add_argument("--noise", type=float, default=20.0, help="phantom noise, HU")
parser.add_argument("--dicom", help="read the CT from this DICOM series instead of the phantom source")
args = parser.parse_args()
if args.threads > 0:
    os.environ["VTK_SMP_MAX_THREADS"] = str(args.threads)
os.environ.setdefault("VTK_SMP_BACKEND_IN_USE", "STDThread")

import vtk  # noqa: E402
import tubemap  # noqa: E402


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def field(data, name):
    a = data.GetFieldData().GetAbstractArray(name)
    if a is None:
        return None
    return a.GetValue(0) if a.IsA("vtkStringArray") else a.GetTuple1(0)


spacing = args.spacing
if spacing <= 0 and not args.dicom:
    probe = tubemap.vtkTubeMapColonPhantomSource()
    probe.SetVolumeSpacing(2.0)
    probe.UpdateInformation()
    info = probe.GetOutputInformation(3)
    ext = info.Get(vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
    volume_mm3 = 1.0
    for a in range(3):
        volume_mm3 *= (ext[2 * a + 1] - ext[2 * a] + 1) * 2.0
    spacing = (volume_mm3 / args.voxels) ** (1.0 / 3.0)

stages = {}
cpu = {}
faults = {}


def usage():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime, r.ru_minflt


t = time.time()
c0, f0 = usage()
if args.dicom:
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(args.dicom)
    reader.Update()
    ct = reader.GetOutput()
    first = "read"
    spacing = ct.GetSpacing()[0]
else:
    src = tubemap.vtkTubeMapColonPhantomSource()
    src.SetVolumeSpacing(spacing)
    src.SetNoiseSigma(args.noise)
    src.Update(3)
    ct = src.GetVolume()
    first = "phantom"
stages[first] = time.time() - t
c1, f1 = usage()
cpu[first], faults[first] = c1 - c0, f1 - f0
dims = ct.GetDimensions()
print("%s CT: %d x %d x %d = %.1f M voxels at %.3f mm: %.2f s%s"
      % (first, dims[0], dims[1], dims[2], dims[0] * dims[1] * dims[2] / 1e6, spacing, stages[first],
         " (not part of the target)" if first == "phantom" else ""))
print("peak memory after the CT: %.0f MB" % peak_mb())


def run_stage(name, algorithm, data, produced):
    """Runs one imaging filter on data, timed into stages[name]; exits when its output is empty
    (produced(output) == 0)."""
    t = time.time()
    c0, f0 = usage()
    algorithm.SetInputData(data)
    algorithm.Update()
    output = algorithm.GetOutput()
    stages[name] = time.time() - t
    c1, f1 = usage()
    cpu[name], faults[name] = c1 - c0, f1 - f0
    if produced(output) == 0:
        sys.exit("%s failed" % name)
    return output


mask = run_stage("segmentation", tubemap.vtkTubeMapLumenSegmentation(), ct,
                 lambda d: d.GetNumberOfPoints())
print("segmentation: %.2f s (%s)" % (stages["segmentation"], field(mask, "LumenSegmentation.Summary")))

mesh = run_stage("surface", tubemap.vtkTubeMapLumenSurface(), mask, lambda d: d.GetNumberOfPolys())
print("surface: %.2f s: %d contour faces -> %d faces, genus %d; %s"
      % (stages["surface"], field(mesh, "LumenSurface.ContourFaces"), mesh.GetNumberOfPolys(),
         field(mesh, "LumenSurface.GenusAfter"), field(mesh, "LumenSurface.Timing")))

line = run_stage("centerline", tubemap.vtkTubeMapCenterlineExtraction(), mask,
                 lambda d: d.GetNumberOfPoints())
print("centerline: %.2f s (%s; %s)" % (stages["centerline"], field(line, "CenterlineExtraction.Summary"),
                                       field(line, "CenterlineExtraction.Timing")))

pipeline = stages["segmentation"] + stages["surface"] + stages["centerline"]
peak = peak_mb()
print("pipeline (segmentation + surface + centerline): %.2f s (target <= 20 s); peak memory %.0f MB "
      "(target <= 3072 MB)" % (pipeline, peak))
print(json.dumps({
    "benchmark": "imaging",
    "dimensions": list(dims),
    "spacing_mm": round(spacing, 4),
    "threads": int(os.environ.get("VTK_SMP_MAX_THREADS", "0") or 0) or os.cpu_count(),
    "seconds": {k: round(v, 3) for k, v in stages.items()},
    "cpu_seconds": {k: round(v, 3) for k, v in cpu.items()},
    "minor_faults": faults,
    "load_1_5_15": [round(x, 2) for x in os.getloadavg()],
    "pipeline_seconds": round(pipeline, 3),
    "peak_memory_mb": round(peak, 1),
    "contour_faces": int(field(mesh, "LumenSurface.ContourFaces")),
    "faces": mesh.GetNumberOfPolys(),
    "centerline_points": line.GetNumberOfPoints(),
    "centerline_length_mm": round(field(line, "CenterlineExtraction.Length"), 1),
    "surface_timing": field(mesh, "LumenSurface.Timing"),
    "centerline_timing": field(line, "CenterlineExtraction.Timing"),
}))
