"""Benchmark (not a test) of the map drawn by VTK's GPU volume mapper
(vtkTubeMapVolumeMapperMapRenderer) against the CPU reference (vtkTubeMapMapRayCaster), with the
shading gradient of --gradient on both (sobel, the default, or central), on a synthetic CT of a bent tube with
polyps (vtkTubeMapFlatTubeSource) and a map whose longer side is --pixels pixels.

Figures: seconds per filter update for each renderer (best of --repeat); frames per second of the
volume mapper when only the transfer function changes (the interactive case: each frame edits the
vtkVolumeProperty's colour function and updates the filter); the difference of each GPU image to
the CPU reference (mean |difference| in 1/255 and the fraction of map pixels within 8/255). Prints
the figures and one JSON line.

    xvfb-run -a python3 Rendering/Benchmarks/tubemap_volume_mapper_benchmark.py \
        [--pixels 1024] [--volume 256 256 200] [--repeat 2] [--frames 5] [--dvr] [--gradient central]
        [--json out.json]

(with the build's Python package on PYTHONPATH and its lib/ on LD_LIBRARY_PATH, e.g. through
build/tubemap-env.sh).
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap

# The transfer functions of the render tests (one definition).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Testing", "Python"))
from tubemap_render_testing import benchmark_renderer, benchmark_tube, best_update_seconds, dvr_functions  # noqa: E402,E501

ap = argparse.ArgumentParser()
ap.add_argument("--pixels", type=int, default=1024)
ap.add_argument("--volume", type=int, nargs=3, default=[256, 256, 200])
ap.add_argument("--repeat", type=int, default=2)
ap.add_argument("--frames", type=int, default=5)
ap.add_argument("--dvr", action="store_true")
ap.add_argument("--gradient", choices=("sobel", "central"), default="sobel",
                help="the shading gradient of the CPU reference and the volume mapper (default sobel)")
ap.add_argument("--json", help="also write the JSON record to this file")
args = ap.parse_args()

t0 = time.time()
nx, ny, nz = args.volume
sp = (0.7 * 512 / nx, 0.7 * 512 / ny, 1.0 * 400 / nz)
src = benchmark_tube((nx, ny, nz), sp)
setup = time.time() - t0

ctf, otf = dvr_functions()


def make(cls):
    return benchmark_renderer(cls, src, args.pixels, (ctf, otf) if args.dvr else None,
                              SobelGradient=args.gradient == "sobel")


def timed(r):
    """Best of --repeat updates: (seconds per update, rendering seconds, GPU-pass seconds)."""
    best_total, best_render, timed.gpu = best_update_seconds(r, args.repeat)
    return best_total, best_render


def rgba(r):
    return ns.vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(int)


def difference(a, b):
    both = (a[:, 3] == 255) & (b[:, 3] == 255)
    d = np.abs(a[both, :3] - b[both, :3])
    return float(d.mean()), float((d.max(axis=1) <= 8).mean())


cpu = make(tubemap.vtkTubeMapMapRayCaster)
cpu_total, cpu_render = timed(cpu)
ref = rgba(cpu)
dims = cpu.GetOutput().GetDimensions()
print("volume %d x %d x %d (float, setup %.1f s), map %d x %d pixels, %d map pixels, mode %s" %
      (nx, ny, nz, setup, dims[0], dims[1], cpu.GetNumberOfMapPixels(), "dvr" if args.dvr else "iso"))
print("CPU reference (%s, %d threads): %.3f s per update (%.3f s rendering)" %
      (vtk.vtkSMPTools.GetBackend(), vtk.vtkSMPTools.GetEstimatedNumberOfThreads(), cpu_total, cpu_render))
result = {"benchmark": "tubemap_volume_mapper_benchmark", "mode": "dvr" if args.dvr else "iso",
          "gradient": args.gradient,
          "vtk": vtk.vtkVersion.GetVTKVersion(), "volume": [nx, ny, nz], "image": [dims[0], dims[1]],
          "map_pixels": cpu.GetNumberOfMapPixels(),
          "cpu_threads": vtk.vtkSMPTools.GetEstimatedNumberOfThreads(),
          "cpu_update_s": round(cpu_total, 4), "cpu_render_s": round(cpu_render, 4)}

vm = make(tubemap.vtkTubeMapVolumeMapperMapRenderer)
vm_total, vm_render = timed(vm)
vm_gpu = timed.gpu
mean, within = difference(ref, rgba(vm))
print("volume mapper (%s)%s: %.3f s per update (%.3f s in the mapper's renders)" %
      (vm.GetOpenGLRenderer(), " [CPU FALLBACK]" if vm.GetUsedFallback() else "", vm_total, vm_gpu))
print("volume mapper vs CPU: mean |difference| %.3f/255, %.4f of the map pixels within 8/255" % (mean, within))

# Frames: only the transfer function changes (a property given to the filter).
prop = vtk.vtkVolumeProperty()
pctf = vtk.vtkColorTransferFunction()
pctf.DeepCopy(ctf)
popf = vtk.vtkPiecewiseFunction()
if args.dvr:
    popf.DeepCopy(otf)
else:
    popf.AddPoint(-2000, 1.0)
    popf.AddPoint(4000, 1.0)
    prop.GetIsoSurfaceValues().SetValue(0, vm.GetWallValue())
prop.SetColor(pctf)
prop.SetScalarOpacity(popf)
prop.ShadeOn()
prop.SetInterpolationTypeToLinear()
vm.SetVolumeProperty(prop)
vm.Update()
t = time.time()
for f in range(args.frames):
    pctf.AddRGBPoint(-500 + f, 0.5 + 0.05 * f, 0.6, 0.5)
    vm.Update()
fps = args.frames / (time.time() - t)
print("volume mapper: %.2f frames per second at %d x %d (each frame a transfer-function edit)" % (fps, dims[0], dims[1]))
result.update({"opengl": vm.GetOpenGLRenderer(), "volume_mapper_fallback": bool(vm.GetUsedFallback()),
               "volume_mapper_update_s": round(vm_total, 4), "volume_mapper_gpu_s": round(vm_gpu, 4),
               "volume_mapper_fps": round(fps, 3),
               "volume_mapper_cpu_mean_abs_diff_255": round(mean, 4), "volume_mapper_cpu_within_8_255": round(within, 5)})

print(json.dumps(result))
if args.json:
    with open(args.json, "w") as f:
        json.dump(result, f, indent=1)
