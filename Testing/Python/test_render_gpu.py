# tubemap-test: render
"""The GPU map renderer (vtkTubeMapVolumeMapperMapRenderer, VTK's volume mapper) in its shipping
configuration, beside what test_render_volume_mapper.py compares: with both renderers' defaults
(the Sobel shading gradient on each) it gives the CPU renderer's image and hit points; tiled and
banded rendering gives the one-tile image; polyps appear where their centres map. (The hand-made
OpenGL ray caster this test used to check was removed in favour of the volume mapper.)"""
import math
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap
from tubemap_render_testing import flat_tube, render
from tubemap_render_testing import images as render_images
from tubemap_testing import SKIP, check

if not os.environ.get("DISPLAY"):
    print("SKIP: no X display (run under xvfb-run)")
    sys.exit(SKIP)

GPU = tubemap.vtkTubeMapVolumeMapperMapRenderer


def images(r):
    rgba, hit, _ = render_images(r)
    return rgba, hit


polyps = [(30.0, 1.0, 4.0), (60.0, 3.0, 6.0), (90.0, 5.0, 10.0)]
noisy = flat_tube(polyps, NoiseAmplitude=25.0)

# Defaults on both sides: the Sobel gradient is the mapper's too (shader replacement).
cpu = render(tubemap.vtkTubeMapMapRayCaster, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600)
gpu = render(GPU, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600)
check(cpu.GetSobelGradient() and gpu.GetSobelGradient() and not gpu.GetUsedFallback(),
      "both renderers at their defaults (Sobel gradient), the volume mapper without fallback (%s)"
      % gpu.GetOpenGLRenderer())
a, ha = images(cpu)
b, hb = images(gpu)
ina, inb = a[..., 3] == 255, b[..., 3] == 255
check(a.shape == b.shape and (ina == inb).all(), "same image geometry and coverage (%d map pixels)" % ina.sum())
d = np.abs(a[..., :3] - b[..., :3])[ina]
# Stated tolerance: mean <= 0.5/255 (single precision, the mapper's 1D tables), 99.5 % within 4/255.
check(d.mean() <= 0.5 and (d.max(axis=1) <= 4).mean() >= 0.995,
      "Sobel shading on both: mean |difference| %.3f/255 (<= 0.5), %.4f within 4/255 (>= 0.995)"
      % (d.mean(), (d.max(axis=1) <= 4).mean()))
hd = np.linalg.norm(ha - hb, axis=2)[ina]
check(float(np.percentile(hd, 99)) < 0.05, "hit points within 0.05 mm at the 99th percentile (%.4f)"
      % float(np.percentile(hd, 99)))
# Central differences on both: the mapper's own gradient, kept as the option.
cpu_c = render(tubemap.vtkTubeMapMapRayCaster, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600,
               SobelGradient=False)
gpu_c = render(GPU, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600, SobelGradient=False)
ac, _ = images(cpu_c)
bc, _ = images(gpu_c)
dc = np.abs(ac[..., :3] - bc[..., :3])[ina]
check(dc.mean() <= 1.0, "central differences on both: mean |difference| %.3f/255 (<= 1)" % dc.mean())
sg = np.abs(b[..., :3] - bc[..., :3])[ina]
check(sg.mean() > 0.2, "the gradient option changes the GPU image (mean %.3f/255 between Sobel and central)"
      % sg.mean())
print("   CPU %.3f s, volume mapper %.3f s (Sobel), %.3f s (central differences)"
      % (cpu.GetLastRenderSeconds(), gpu.GetLastRenderSeconds(), gpu_c.GetLastRenderSeconds()))

# Tiles: a 600-pixel image in 128-pixel tiles equals the one-tile image.
one = render(GPU, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600)
tiled = render(GPU, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600, TileSize=128, BandRows=40)
ia, _ = images(one)
ib, _ = images(tiled)
check(np.abs(ia - ib).max() <= 1, "tiled rendering gives the same image (max difference %d)" % np.abs(ia - ib).max())

# Polyps in the GPU image, where their centres map.
plain = flat_tube()
poly = flat_tube(polyps)
a = render(GPU, plain.GetOutputPort(0), plain.GetOutputPort(1), LongerSidePixels=600)
b = render(GPU, poly.GetOutputPort(0), poly.GetOutputPort(1), LongerSidePixels=600)
_, ha = images(a)
_, hb = images(b)
o = a.GetOutput()
sp = o.GetSpacing()[0]
ox, oy, _ = o.GetOrigin()
depth = np.linalg.norm(ha - hb, axis=2)
depth[np.isnan(depth)] = 0
ny, nx = depth.shape
jj, ii = np.mgrid[0:ny, 0:nx]
uv = ns.vtk_to_numpy(poly.GetOutput(0).GetFieldData().GetArray("PolypMapPosition"))
for (su, sv), (_, _, dia) in zip(uv, polyps):
    ci, cj = (su - ox) / sp, (sv - oy) / sp
    near = np.hypot(ii - ci, jj - cj) <= (dia / 2 + 3.0) / sp
    k = np.argmax(np.where(near, depth, -1))
    pj, pi = divmod(k, nx)
    check(math.hypot(pi - ci, pj - cj) <= 3.0, "GPU, %g mm polyp within 3 pixels of its predicted place (%.2f)"
          % (dia, math.hypot(pi - ci, pj - cj)))

