# tubemap-test: render
"""The map drawn by VTK's GPU volume mapper (vtkTubeMapVolumeMapperMapRenderer, issue 17 item 3),
on Mesa llvmpipe under xvfb-run: it agrees with the CPU reference (vtkTubeMapMapRayCaster) on the
flat-tube phantom (isosurface, direct volume rendering, a rotated short-voxel grid) and on the
colon phantom's own map; a change of the vtkVolumeProperty's transfer functions shows in the
image; progress is reported per band and abort is honoured; the mesh modes are the CPU's.

Stated tolerance against the CPU reference (8-bit colours; the mapper's transfer-function tables,
gradients and Phong specular term differ a little, see the class header): identical coverage and
triangle ids; mean absolute difference <= 1/255 (isosurface, also on the colon phantom's map and on
a coarse grid) and <= 2/255 (direct volume rendering); at least 99 % of the map pixels within 8/255
in every channel; isosurface hit points (refined on the GPU) within 0.05 mm at the 99th
percentile."""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap
from tubemap_render_testing import dvr_functions, flat_tube, images, render
from tubemap_testing import SKIP, ErrorCapture, check

if not os.environ.get("DISPLAY"):
    print("SKIP: no X display (run under xvfb-run)")
    sys.exit(SKIP)

# Both at their defaults: the Sobel shading gradient (the mapper's by shader replacement);
# test_render_gpu.py also compares them with central differences on both.
CPU = tubemap.vtkTubeMapMapRayCaster
GPU = tubemap.vtkTubeMapVolumeMapperMapRenderer


def compare(name, mesh_port, volume_port, mean_tol, within_tol=0.99, **kw):
    cpu = render(CPU, mesh_port, volume_port, **kw)
    gpu = render(GPU, mesh_port, volume_port, **kw)
    check(gpu.GetOutput().GetNumberOfPoints() > 0 and not gpu.GetUsedFallback(),
          "%s: the volume mapper rendered the map (%s)" % (name, gpu.GetOpenGLRenderer()))
    a, ha, ta = images(cpu)
    b, hb, tb = images(gpu)
    check(a.shape == b.shape and cpu.GetOutput().GetOrigin() == gpu.GetOutput().GetOrigin()
          and cpu.GetOutput().GetSpacing() == gpu.GetOutput().GetSpacing(), "%s: same image geometry" % name)
    ina, inb = a[..., 3] == 255, b[..., 3] == 255
    check((ina == inb).all() and (ta == tb).all(),
          "%s: same coverage and triangle ids (%d map pixels)" % (name, ina.sum()))
    d = np.abs(a[..., :3] - b[..., :3])[ina]
    mean = d.mean()
    within = (d.max(axis=1) <= 8).mean()
    check(mean <= mean_tol, "%s: mean absolute difference %.3f/255 (<= %g/255)" % (name, mean, mean_tol))
    check(within >= within_tol, "%s: %.4f of the map pixels within 8/255 (>= %g)" % (name, within, within_tol))
    check((b[~inb] == 0).all(), "%s: pixels outside the map are (0, 0, 0, 0)" % name)
    if hb is None:
        print("   %s: CPU %.3f s, volume mapper %.3f s (%.3f s in the mapper's renders)"
              % (name, cpu.GetLastRenderSeconds(), gpu.GetLastRenderSeconds(), gpu.GetLastGPUSeconds()))
        return cpu, gpu, float("nan")
    hd = np.linalg.norm(ha - hb, axis=2)[ina]
    p99 = float(np.percentile(hd, 99))
    print("   %s: CPU %.3f s, volume mapper %.3f s (%.3f s in the mapper's renders); hit points: "
          "median %.4f mm, 99th percentile %.4f mm" % (name, cpu.GetLastRenderSeconds(),
                                                       gpu.GetLastRenderSeconds(), gpu.GetLastGPUSeconds(),
                                                       float(np.median(hd)), p99))
    return cpu, gpu, p99


polyps = [(30.0, 1.0, 4.0), (60.0, 3.0, 6.0), (90.0, 5.0, 10.0)]
noisy = flat_tube(polyps, NoiseAmplitude=25.0)

# 0. The supported version and the absence of a fallback on it.
check(GPU.GetSupportedVTKVersion() == "%d.%d" % (vtk.vtkVersion.GetVTKMajorVersion(), vtk.vtkVersion.GetVTKMinorVersion()),
      "the shader replacements are for this VTK (%s)" % vtk.vtkVersion.GetVTKVersion())

# 1. Isosurface (the default mode).
cpu, gpu, p99 = compare("isosurface", noisy.GetOutputPort(0), noisy.GetOutputPort(1), 1.0, LongerSidePixels=500)
check(p99 <= 0.05, "isosurface: hit points agree to %.4f mm at the 99th percentile (<= 0.05 mm)" % p99)
check(cpu.GetNumberOfFallbackPixels() == gpu.GetNumberOfFallbackPixels(),
      "isosurface: fallback pixels %d (CPU) and %d (mapper)" % (cpu.GetNumberOfFallbackPixels(), gpu.GetNumberOfFallbackPixels()))

# 1b. The fallback of rays that never cross the wall (they end before it): shaded at X, counted.
cpu, gpu, _ = compare("isosurface fallback", noisy.GetOutputPort(0), noisy.GetOutputPort(1), 1.0,
                      LongerSidePixels=300, FarFactor=0.9, FarOffset=0.0)
check(cpu.GetNumberOfFallbackPixels() == gpu.GetNumberOfFallbackPixels() > 0.9 * cpu.GetNumberOfMapPixels(),
      "isosurface fallback: %d (CPU) and %d (mapper) fallback pixels"
      % (cpu.GetNumberOfFallbackPixels(), gpu.GetNumberOfFallbackPixels()))

# 2. Direct volume rendering with the base class's transfer functions.
ctf, otf = dvr_functions()
cpu, gpu, _ = compare("direct volume rendering", noisy.GetOutputPort(0), noisy.GetOutputPort(1), 2.0,
                      LongerSidePixels=400, Mode=1, ColorTransferFunction=ctf, ScalarOpacity=otf)
check(cpu.GetNumberOfLowOpacityPixels() == gpu.GetNumberOfLowOpacityPixels(),
      "direct volume rendering: low-opacity pixels %d (CPU) and %d (mapper)"
      % (cpu.GetNumberOfLowOpacityPixels(), gpu.GetNumberOfLowOpacityPixels()))

# 3. A bent tube on a rotated, anisotropic grid, as a short volume.
c, s_ = math.cos(0.5), math.sin(0.5)
bent = flat_tube([(50.0, 2.0, 6.0)], BendRadius=70.0, Length=100.0, Jitter=0.3, Spacing=(0.7, 0.9, 0.6),
                 Direction=(c, -s_, 0.0, s_, c, 0.0, 0.0, 0.0, 1.0), NoiseAmplitude=15.0)
short = vtk.vtkImageData()
short.DeepCopy(bent.GetVolume())
hu = ns.vtk_to_numpy(short.GetPointData().GetScalars())
sa = ns.numpy_to_vtk(np.round(hu).astype(np.int16), deep=1, array_type=vtk.VTK_SHORT)
sa.SetName("ImageScalars")
short.GetPointData().SetScalars(sa)
producer = vtk.vtkTrivialProducer()
producer.SetOutput(short)
_, _, p99 = compare("bent tube, rotated grid, short voxels", bent.GetOutputPort(0), producer.GetOutputPort(), 1.0,
                    LongerSidePixels=400)
check(p99 <= 0.05, "rotated grid: hit points agree to %.4f mm at the 99th percentile" % p99)

# 4. Tiles and bands: a 400-pixel image in 96 x 40 pieces equals the one-piece image.
one = render(GPU, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=400)
tiled = render(GPU, noisy.GetOutputPort(0), noisy.GetOutputPort(1), LongerSidePixels=400, TileSize=96, BandRows=40)
ia, ha, _ = images(one)
ib, hb, _ = images(tiled)
check(np.abs(ia - ib).max() <= 1 and np.nanmax(np.abs(ha - hb)) < 1e-3,
      "tiles and bands give the same image (max difference %d)" % np.abs(ia - ib).max())

def on_noisy():
    """A mapper renderer (not updated) of the noisy tube, 300 pixels on the longer side."""
    r = GPU()
    r.SetInputConnection(0, noisy.GetOutputPort(0))
    r.SetVolumeConnection(noisy.GetOutputPort(1))
    r.SetLongerSidePixels(300)
    return r


# 5. The vtkVolumeProperty drives the image: a transfer-function change shows (and re-executes
# the filter without touching it).
prop = vtk.vtkVolumeProperty()
pctf, potf = dvr_functions()
prop.SetColor(pctf)
prop.SetScalarOpacity(potf)
prop.ShadeOn()
prop.SetInterpolationTypeToLinear()
r = on_noisy()
r.SetModeToDirectVolume()
r.SetVolumeProperty(prop)
r.Update()
before, _, _ = images(r)
inside = before[..., 3] == 255
pctf.RemoveAllPoints()
pctf.AddRGBPoint(-1000, 0.1, 0.3, 0.1)
pctf.AddRGBPoint(0, 0.2, 0.9, 0.3)
r.Update()
after, _, _ = images(r)
g0, g1 = before[..., 1][inside].mean(), after[..., 1][inside].mean()
r0, r1 = before[..., 0][inside].mean(), after[..., 0][inside].mean()
check(g1 > g0 + 20 and r1 < r0 - 40, "a colour transfer-function change shows: mean green %.1f -> %.1f, red %.1f -> %.1f"
      % (g0, g1, r0, r1))
# The edit re-rendered from the cached rays: a fresh filter with the same property agrees.
fresh = on_noisy()
fresh.SetModeToDirectVolume()
fresh.SetVolumeProperty(prop)
fresh.Update()
again, _, _ = images(fresh)
check((again == after).all(), "the re-render after the edit equals a fresh filter's image")
potf.RemoveAllPoints()
potf.AddPoint(-1000, 0.0)
potf.AddPoint(0, 0.0)
r.Update()
clear, _, _ = images(r)
check(clear[..., :3][inside].max() == 0 and r.GetNumberOfLowOpacityPixels() == inside.sum(),
      "a fully transparent opacity function gives the background everywhere")
iso_prop = vtk.vtkVolumeProperty()
iso_ctf = vtk.vtkColorTransferFunction()
iso_ctf.AddRGBPoint(-2000, 0.2, 0.4, 0.9)
iso_ctf.AddRGBPoint(2000, 0.2, 0.4, 0.9)
iso_otf = vtk.vtkPiecewiseFunction()
iso_otf.AddPoint(-2000, 1.0)
iso_otf.AddPoint(2000, 1.0)
iso_prop.SetColor(iso_ctf)
iso_prop.SetScalarOpacity(iso_otf)
iso_prop.ShadeOn()
iso_prop.GetIsoSurfaceValues().SetValue(0, -500.0)
ri = on_noisy()
ri.SetVolumeProperty(iso_prop)
ri.Update()
blue, _, _ = images(ri)
check(blue[..., 2][inside].mean() > blue[..., 0][inside].mean() + 60,
      "isosurface: the property's colour (blue) shows (mean rgb %s)" % np.round(blue[..., :3][inside].mean(axis=0), 1))

# A property without an isosurface value (VTK's default is one, at 0 HU; here none): WallValue is
# used, with a warning, and the user's property keeps having none.
errors = ErrorCapture()
bare = vtk.vtkVolumeProperty()
bare.SetColor(iso_ctf)
bare.SetScalarOpacity(iso_otf)
bare.ShadeOn()
bare.GetIsoSurfaceValues().SetNumberOfContours(0)
rb = on_noisy()
rb.SetVolumeProperty(bare)
rb.Update()
same, _, _ = images(rb)
check("no isosurface value; using WallValue -500" in errors.text() and np.abs(same - blue).max() <= 1
      and bare.GetIsoSurfaceValues().GetNumberOfContours() == 0,
      "a property without an isosurface value: WallValue, a warning, the property untouched")
errors.clear()

# 6. Progress per band, and abort from a progress observer.
seen = []
r = on_noisy()
r.SetBandRows(32)
r.AddObserver("ProgressEvent", lambda o, e: seen.append(o.GetProgress()))
r.Update()
inner = [p for p in seen if 0.0 < p < 1.0]
check(len(inner) >= 3 and seen == sorted(seen) and seen[-1] == 1.0,
      "progress: %d values between 0 and 1, increasing, ending at 1" % len(inner))
r = on_noisy()
r.SetBandRows(32)
r.AddObserver("ProgressEvent", lambda o, e: o.SetAbortExecute(1) if o.GetProgress() > 0.2 else None)
r.Update()
check(r.GetOutput().GetNumberOfPoints() == 0, "abort: empty output")

# 7. The mesh modes (no rays) are the CPU core's images.
plain = flat_tube()
for mode in (2, 3):
    a, _, _ = images(render(CPU, plain.GetOutputPort(0), plain.GetOutputPort(1), LongerSidePixels=200, Mode=mode))
    b, _, _ = images(render(GPU, plain.GetOutputPort(0), plain.GetOutputPort(1), LongerSidePixels=200, Mode=mode))
    check((a == b).all(), "mesh mode %d: the CPU core's image" % mode)

# 7b. A shader that does not build (broken on purpose): a warning and the CPU's image.
errors = ErrorCapture()
os.environ["TUBEMAP_TEST_BREAK_VOLUME_SHADER"] = "1"
broken = render(GPU, plain.GetOutputPort(0), plain.GetOutputPort(1), LongerSidePixels=200)
del os.environ["TUBEMAP_TEST_BREAK_VOLUME_SHADER"]
a, ha, _ = images(render(CPU, plain.GetOutputPort(0), plain.GetOutputPort(1), LongerSidePixels=200))
b, hb, _ = images(broken)
check(broken.GetUsedFallback() and "its shader did not build with TubeMap's replacements" in errors.text()
      and "rendering with the CPU ray caster instead" in errors.text() and (a == b).all(),
      "a shader that does not build: the warning and the CPU ray caster's image")
errors.clear()

# 8. Bad input: the base class's errors.
errors = ErrorCapture()
mesh = vtk.vtkPolyData()
mesh.DeepCopy(plain.GetOutput(0))
mesh.GetPointData().RemoveArray("CameraPosition")
r = GPU()
r.SetInputData(0, mesh)
r.SetVolumeConnection(plain.GetOutputPort(1))
r.Update()
check("no CameraPosition point array" in errors.text() and r.GetOutput().GetNumberOfPoints() == 0,
      "a mesh without the camera array is refused")
errors.clear()

# 8b. A coarse grid (2.8 x 2.8 x 4 mm voxels, steps of 1.4 mm): the isosurface is shaded at the
# refined hit, so the agreement holds there too.
coarse = flat_tube([(60.0, 3.0, 10.0)], Spacing=(2.8, 2.8, 4.0), NoiseAmplitude=10.0)
compare("coarse grid", coarse.GetOutputPort(0), coarse.GetOutputPort(1), 1.0, LongerSidePixels=400)

# 9. The colon phantom's own map (the CLI's phantom and map, as in test_render_phantom_polyps).
tool = os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")
if not os.path.exists(tool):
    print("SKIP (part): the phantom map (no tubemap CLI at %s)" % tool)
    sys.exit(SKIP)
with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    common = ["--rings", "3", "--ring-vertices", "32", "--spacing", "0.8", "--quiet"]
    for args in (["phantom", "--out", ph, "--polyps", "4,6,10"] + common,
                 ["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline", os.path.join(ph, "centerline.vtp"),
                  "--dicom", os.path.join(ph, "dicom"), "--out", os.path.join(tmp, "map"), "--no-render", "--quiet"]):
        res = subprocess.run([tool] + args, capture_output=True, text=True)
        check(res.returncode == 0, "tubemap %s (%s)" % (args[0], res.stderr.strip()))
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(tmp, "map", "map.vtp"))
    dicom = tubemap.vtkTubeMapDICOMSeriesReader()
    dicom.SetDirectoryName(os.path.join(ph, "dicom"))
    _, _, p99 = compare("colon phantom map", reader.GetOutputPort(), dicom.GetOutputPort(), 1.0,
                        LongerSidePixels=1024)
    check(p99 <= 0.05, "colon phantom map: hit points agree to %.4f mm at the 99th percentile" % p99)
    compare("colon phantom map, no specular term", reader.GetOutputPort(), dicom.GetOutputPort(), 1.0,
            LongerSidePixels=1024, hits=False, Specular=0.0)

