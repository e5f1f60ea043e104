# tubemap-test: render
"""tubemap map --renderer: the CPU reference and the GPU renderer (VTK's vtkGPUVolumeRayCastMapper
fed the map's rays, with the CPU's hit refinement and Sobel shading by shader replacement) render
the same phantom map to images that agree (run under xvfb-run on Mesa llvmpipe; single precision
and the mapper's transfer-function tables, hence the tolerance); 'volume-mapper' names the same
renderer as 'gpu'; a bad name is a usage error (exit 2)."""
import os
import subprocess
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
MEAN_TOLERANCE = 1.0     # mean |difference| of the RGB values, out of 255 (measured 0.10)
WITHIN_8 = 0.99          # fraction of values within 8/255 (measured 1.0)


def image(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    d = o.GetDimensions()
    return vtk_to_numpy(o.GetPointData().GetScalars()).reshape(d[1], d[0], -1)[..., :3].astype(float)


with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    res = subprocess.run([TOOL, "phantom", "--out", ph, "--rings", "4", "--ring-vertices", "32",
                          "--spacing", "1.5", "--quiet"], capture_output=True, text=True)
    check(res.returncode == 0, "phantom written (%s)" % res.stderr.strip())
    images = {}
    for name in ("cpu", "volume-mapper", "gpu"):
        out = os.path.join(tmp, name)
        res = subprocess.run([TOOL, "map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                              os.path.join(ph, "centerline.vtp"), "--dicom", os.path.join(ph, "dicom"),
                              "--out", out, "--quiet", "--resolution", "400", "--renderer", name],
                             capture_output=True, text=True, timeout=300)
        check(res.returncode == 0 and not res.stderr.strip(),
              "--renderer %s: exit %d, stderr %r" % (name, res.returncode, res.stderr.strip()[-300:]))
        images[name] = image(os.path.join(out, "map.png"))
    a, b = images["cpu"], images["gpu"]
    check(a.shape == b.shape, "gpu image %s, CPU %s" % (b.shape, a.shape))
    diff = np.abs(a - b)
    check(diff.mean() <= MEAN_TOLERANCE and (diff <= 8).mean() >= WITHIN_8,
          "gpu agrees with the CPU reference: mean |difference| %.3f/255, %.2f %% within 8/255"
          % (diff.mean(), 100.0 * (diff <= 8).mean()))
    check(images["volume-mapper"].shape == b.shape and (images["volume-mapper"] == b).all(),
          "--renderer volume-mapper is the gpu renderer (identical map.png)")
    res = subprocess.run([TOOL, "map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                          os.path.join(ph, "centerline.vtp"), "--out", os.path.join(tmp, "bad"),
                          "--renderer", "opengl"], capture_output=True, text=True)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 2 and len(lines) == 1 and "--renderer" in lines[0],
          "an unknown renderer is a usage error: exit %d, %r" % (res.returncode, lines))
    # --supersampling: the CPU renderer averages N x N rays per pixel (same image size, an
    # anti-aliased outline: pixels of partial coverage), the GPU renderer refuses it up front.
    out = os.path.join(tmp, "cpu-ss2")
    res = subprocess.run([TOOL, "map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                          os.path.join(ph, "centerline.vtp"), "--dicom", os.path.join(ph, "dicom"),
                          "--out", out, "--quiet", "--resolution", "400", "--supersampling", "2"],
                         capture_output=True, text=True, timeout=300)
    check(res.returncode == 0, "--supersampling 2: exit %d (%s)" % (res.returncode, res.stderr.strip()[-300:]))
    r = vtk.vtkPNGReader()
    r.SetFileName(os.path.join(out, "map.png"))
    r.Update()
    d = r.GetOutput().GetDimensions()
    rgba = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)
    check(rgba.shape[:2] == images["cpu"].shape[:2], "--supersampling 2 keeps the image size %s" % (rgba.shape[:2],))
    partial = int(((rgba[..., 3] > 0) & (rgba[..., 3] < 255)).sum()) if rgba.shape[2] == 4 else 0
    check(partial > 50, "--supersampling 2 anti-aliases the outline (%d pixels of partial coverage)" % partial)
    diff = np.abs(rgba[..., :3].astype(float) - images["cpu"])[rgba[..., 3] == 255]
    check(diff.mean() <= MEAN_TOLERANCE, "--supersampling 2 agrees with one ray per pixel inside the map "
          "(mean |difference| %.2f/255)" % diff.mean())
    res = subprocess.run([TOOL, "map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                          os.path.join(ph, "centerline.vtp"), "--out", os.path.join(tmp, "bad2"),
                          "--renderer", "gpu", "--supersampling", "2"], capture_output=True, text=True)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 2 and len(lines) == 1 and "--supersampling" in lines[0]
          and not os.path.exists(os.path.join(tmp, "bad2")),
          "--supersampling 2 with --renderer gpu is a usage error: exit %d, %r" % (res.returncode, lines))
