"""Benchmark (not a test) of the VTK map renderers: the CPU ray caster (vtkSMPTools threads) and
the GPU renderer (vtkTubeMapVolumeMapperMapRenderer, VTK's GPU volume mapper; Mesa llvmpipe under
xvfb-run here), on a 512 x 512 x 400 synthetic CT
(a bent tube of radius 20 mm, 0.7 x 0.7 x 1.0 mm voxels) and a map whose longer side is 2048
pixels. Frames per second: GPU re-renders with the rays cached (what an edit of the transfer
functions costs; the issue's target is >= 30 at 2048 px on a real GPU). Prints the timings and one
JSON line.

    xvfb-run -a python3 Rendering/Benchmarks/tubemap_render_benchmark.py [--repeat N] [--frames N] [--dvr]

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
ap.add_argument("--repeat", type=int, default=2)
ap.add_argument("--dvr", action="store_true")
ap.add_argument("--no-gpu", action="store_true")
ap.add_argument("--frames", type=int, default=3)
args = ap.parse_args()

t0 = time.time()
src = benchmark_tube((512, 512, 400), (0.7, 0.7, 1.0))  # 380 mm long, all three polyps
setup = time.time() - t0

functions = dvr_functions() if args.dvr else None


def run(cls):
    r = benchmark_renderer(cls, src, 2048, functions)
    best_total, best_render, _ = best_update_seconds(r, args.repeat)
    return r, best_total, best_render


cpu, cpu_total, cpu_render = run(tubemap.vtkTubeMapMapRayCaster)
dims = cpu.GetOutput().GetDimensions()
print("volume 512 x 512 x 400 (float, setup %.1f s), map %d x %d pixels, %d map pixels" %
      (setup, dims[0], dims[1], cpu.GetNumberOfMapPixels()))
print("CPU (%s, %d threads): %.3f s in the filter, %.3f s rendering" %
      (vtk.vtkSMPTools.GetBackend(), vtk.vtkSMPTools.GetEstimatedNumberOfThreads(), cpu_total, cpu_render))
result = {"benchmark": "tubemap_render_benchmark", "mode": "dvr" if args.dvr else "iso",
          "volume": [512, 512, 400], "image": [dims[0], dims[1]],
          "map_pixels": cpu.GetNumberOfMapPixels(),
          "cpu_threads": vtk.vtkSMPTools.GetEstimatedNumberOfThreads(),
          "cpu_filter_s": round(cpu_total, 4), "cpu_render_s": round(cpu_render, 4)}
if not args.no_gpu:
    gpu, gpu_total, gpu_render = run(tubemap.vtkTubeMapVolumeMapperMapRenderer)
    a = ns.vtk_to_numpy(cpu.GetOutput().GetPointData().GetScalars()).astype(int)
    b = ns.vtk_to_numpy(gpu.GetOutput().GetPointData().GetScalars()).astype(int)
    both = (a[:, 3] == 255) & (b[:, 3] == 255)
    d = np.abs(a[both, :3] - b[both, :3])
    t = time.time()
    for _ in range(args.frames):
        gpu.GetVolumeProperty().Modified() if gpu.GetVolumeProperty() else gpu.Modified()
        gpu.Update()
    fps = args.frames / max(time.time() - t, 1e-9)
    print("GPU (%s)%s: %.3f s in the filter, %.3f s rendering (%.3f s in the mapper's renders); "
          "%.2f frames per second re-rendering" % (gpu.GetOpenGLRenderer(),
          " [CPU FALLBACK]" if gpu.GetUsedFallback() else "", gpu_total, gpu_render, gpu.GetLastGPUSeconds(), fps))
    print("GPU vs CPU: mean |difference| %.5f of the range, %.4f of the pixels within 5 %%" %
          (d.mean() / 255.0, (d.max(axis=1) <= 12.75).mean()))
    result.update({"gpu": gpu.GetOpenGLRenderer(), "gpu_filter_s": round(gpu_total, 4),
                   "gpu_render_s": round(gpu_render, 4), "gpu_mapper_s": round(gpu.GetLastGPUSeconds(), 4),
                   "gpu_fps": round(fps, 3), "gpu_fallback": bool(gpu.GetUsedFallback()),
                   "gpu_cpu_mean_abs_diff": round(float(d.mean() / 255.0), 6)})
print(json.dumps(result))
