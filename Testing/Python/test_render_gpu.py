# tubemap-test: render
"""The GPU map renderer (vtkTubeMapGPUMapRenderer) gives the CPU renderer's image: isosurface and
direct volume rendering, float and short volumes, a bent tube on a rotated grid, tiled images;
polyps appear where their centres map; bad input gives the same clear errors."""
import math
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap
from tubemap_render_testing import dvr_functions, flat_tube, render
from tubemap_render_testing import images as render_images
from tubemap_testing import SKIP, ErrorCapture, check

if not os.environ.get("DISPLAY"):
    print("SKIP: no X display (run under xvfb-run)")
    sys.exit(SKIP)


def images(r):
    rgba, hit, _ = render_images(r)
    return rgba, hit


def compare(name, mesh_port, volume_port, **kw):
    cpu = render(tubemap.vtkTubeMapMapRayCaster, mesh_port, volume_port, **kw)
    gpu = render(tubemap.vtkTubeMapGPUMapRenderer, mesh_port, volume_port, **kw)
    check(gpu.GetOutput().GetNumberOfPoints() > 0, "%s: the GPU renderer produced an image (%s)" % (name, gpu.GetOpenGLRenderer()))
    a, ha = images(cpu)
    b, hb = images(gpu)
    check(a.shape == b.shape and cpu.GetOutput().GetOrigin() == gpu.GetOutput().GetOrigin()
          and cpu.GetOutput().GetSpacing() == gpu.GetOutput().GetSpacing(), "%s: same image geometry" % name)
    ina, inb = a[..., 3] == 255, b[..., 3] == 255
    both = ina & inb
    mismatch = int((ina != inb).sum())
    check(mismatch <= 0.01 * both.sum(), "%s: coverage differs on %d of %d map pixels" % (name, mismatch, both.sum()))
    d = np.abs(a[..., :3] - b[..., :3])[both]
    mean = d.mean() / 255.0
    within = (d.max(axis=1) <= 0.05 * 255).mean()
    check(mean <= 0.02, "%s: mean absolute difference %.5f of the range (<= 2 %%)" % (name, mean))
    check(within >= 0.99, "%s: %.4f of the map pixels within 5 %% (>= 99 %%)" % (name, within))
    hd = np.abs(ha[both] - hb[both]).max()
    check(hd < 0.05, "%s: hit points agree to %.5f mm" % (name, hd))
    check(cpu.GetNumberOfFallbackPixels() == gpu.GetNumberOfFallbackPixels() or
          abs(cpu.GetNumberOfFallbackPixels() - gpu.GetNumberOfFallbackPixels()) <= 0.001 * both.sum(),
          "%s: fallback pixels %d (CPU) vs %d (GPU)" % (name, cpu.GetNumberOfFallbackPixels(), gpu.GetNumberOfFallbackPixels()))
    print("   %s: CPU %.3f s, GPU %.3f s (upload %.3f s)" % (name, cpu.GetLastRenderSeconds(), gpu.GetLastRenderSeconds(), gpu.GetLastUploadSeconds()))
    return cpu, gpu


polyps = [(30.0, 1.0, 4.0), (60.0, 3.0, 6.0), (90.0, 5.0, 10.0)]
noisy = flat_tube(polyps, NoiseAmplitude=25.0)
compare("isosurface", noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600)

ctf, otf = dvr_functions()
compare("direct volume rendering", noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=400,
        Mode=1, ColorTransferFunction=ctf, ScalarOpacity=otf)

# A bent tube on a rotated, anisotropic grid, as a short volume.
c, s_ = math.cos(0.5), math.sin(0.5)
bent = flat_tube([(50.0, 2.0, 6.0)], BendRadius=70.0, Length=100.0, Jitter=0.3, Spacing=(0.7, 0.9, 0.6),
                 Direction=(c, -s_, 0.0, s_, c, 0.0, 0.0, 0.0, 1.0), NoiseAmplitude=15.0)
short = vtk.vtkImageData()
short.DeepCopy(bent.GetVolume())  # (vtkImageCast would drop the direction matrix in VTK 9.2)
hu = ns.vtk_to_numpy(short.GetPointData().GetScalars())
sa = ns.numpy_to_vtk(np.round(hu).astype(np.int16), deep=1, array_type=vtk.VTK_SHORT)
sa.SetName("ImageScalars")
short.GetPointData().SetScalars(sa)
producer = vtk.vtkTrivialProducer()
producer.SetOutput(short)
check(short.GetDirectionMatrix().GetElement(0, 1) != 0.0 and short.GetScalarType() == vtk.VTK_SHORT,
      "a short volume on a rotated grid")
compare("bent tube, rotated grid, short voxels", bent.GetOutputPort(0), producer.GetOutputPort(), LongerSidePixels=500)

# Tiles: a 600-pixel image in 128-pixel tiles equals the one-tile image.
one = render(tubemap.vtkTubeMapGPUMapRenderer, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600)
tiled = render(tubemap.vtkTubeMapGPUMapRenderer, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=600, TileSize=128)
ia, _ = images(one)
ib, _ = images(tiled)
check(np.abs(ia - ib).max() <= 1, "tiled rendering gives the same image (max difference %d)" % np.abs(ia - ib).max())

# Polyps in the GPU image, where their centres map.
plain = flat_tube()
poly = flat_tube(polyps)
a = render(tubemap.vtkTubeMapGPUMapRenderer, plain.GetOutputPort(0), plain.GetOutputPort(1), LongerSidePixels=600)
b = render(tubemap.vtkTubeMapGPUMapRenderer, poly.GetOutputPort(0), poly.GetOutputPort(1), LongerSidePixels=600)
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

# Bad input: the same errors as the CPU renderer.
errors = ErrorCapture()
vol = vtk.vtkImageData()
vol.DeepCopy(plain.GetVolume())
vol.GetPointData().SetActiveScalars(None)
r = tubemap.vtkTubeMapGPUMapRenderer()
r.SetInputConnection(0, plain.GetOutputPort(0))
r.SetVolumeData(vol)
r.Update()
check("the volume has no point scalars" in errors.text() and r.GetOutput().GetNumberOfPoints() == 0,
      "GPU: a volume without scalars is refused")
errors.clear()
mesh = vtk.vtkPolyData()
mesh.DeepCopy(plain.GetOutput(0))
mesh.GetPointData().RemoveArray("CameraPosition")
r = tubemap.vtkTubeMapGPUMapRenderer()
r.SetInputData(0, mesh)
r.SetVolumeConnection(plain.GetOutputPort(1))
r.Update()
check("no CameraPosition point array" in errors.text(), "GPU: a mesh without the camera array is refused")
