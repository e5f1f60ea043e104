"""The CPU map renderer (vtkTubeMapMapRayCaster) on synthetic unrolled tubes with known answers:
the image overlays the map, every pixel inside the map is rendered, polyps appear where their
centres map, the mesh modes need no volume, and bad input gives a clear error."""
import math

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap
import tubemap_render_testing as shared
from tubemap_render_testing import dvr_functions
from tubemap_testing import ErrorCapture, check


def flat_tube(polyps=(), noise=0.0, seed=1, **kw):
    return shared.flat_tube(polyps, NoiseAmplitude=noise, Seed=seed, **kw)


def render(source, cls=tubemap.vtkTubeMapMapRayCaster, volume=True, **kw):
    return shared.render(cls, source.GetOutputPort(0), source.GetOutputPort(1) if volume else None, **kw)


def arrays(r):
    rgba, hit, _ = shared.images(r, int)
    return r.GetOutput(), rgba, hit


def inside_rectangle(o, length, height, margin=1e-3):
    """Masks of pixel centres inside / outside [0, length] x [0, height] by > margin pixels."""
    nx, ny, _ = o.GetDimensions()
    ox, oy, _ = o.GetOrigin()
    s = o.GetSpacing()[0]
    u = ox + s * np.arange(nx)[None, :]
    v = oy + s * np.arange(ny)[:, None]
    d = np.minimum(np.minimum(u, length - u), np.minimum(v, height - v)) / s
    return d > margin, d < -margin


R, L = 12.0, 120.0
H = 2 * math.pi * R

# 1. Geometry: the image overlays the map, and no holes, also at awkward scales.
plain = flat_tube(Jitter=0.3)
for mm in (0.0, 0.3713, 1.37):
    r = render(plain, MmPerPixel=mm, LongerSidePixels=500)
    o, rgba, hit = arrays(r)
    ins, outs = inside_rectangle(o, L, H)
    check((rgba[..., 3][ins] == 255).all(), "%g mm/pixel: every pixel inside the map is rendered" % mm)
    check((rgba[..., 3][outs] == 0).all(), "%g mm/pixel: nothing outside the map" % mm)
    check(r.GetNumberOfMapPixels() == int((rgba[..., 3] == 255).sum()), "map pixel count reported")
    check(r.GetNumberOfFallbackPixels() == 0, "every ray crossed the wall")
    if mm == 0.0:
        check(max(o.GetDimensions()[:2]) == 500, "automatic scale: the longer side is 500 pixels")
        ox, oy, _ = o.GetOrigin()
        check(abs(ox + 2 * o.GetSpacing()[0]) < 1e-9 and abs(oy + 2 * o.GetSpacing()[0]) < 1e-9,
              "origin = map bounds minus the 2-pixel margin")
        # Each hit lies on the wall radius at the angle and axial position the pixel says.
        nx, ny, _ = o.GetDimensions()
        s = o.GetSpacing()[0]
        jj, ii = np.nonzero(rgba[..., 3] == 255)
        u, v = ox + s * ii, oy + s * jj
        h = hit[jj, ii]
        radial = np.hypot(h[:, 0], h[:, 1])
        ang = np.mod(np.arctan2(h[:, 1], h[:, 0]), 2 * math.pi)
        dv = np.abs(np.angle(np.exp(1j * (ang - v / R)))) * R
        check(np.abs(h[:, 2] - u).max() < 0.05, "hit z = u (%.4f mm)" % np.abs(h[:, 2] - u).max())
        check(dv.max() < 0.05, "hit angle = v / R (%.4f mm)" % dv.max())
        check(np.abs(radial - R).max() < 0.3, "hit radius ~ R (%.3f mm)" % np.abs(radial - R).max())

# 2. Polyps of 4, 6 and 10 mm appear where their centres map.
polyps = [(30.0, 1.0, 4.0), (60.0, 3.0, 6.0), (90.0, 5.0, 10.0)]
a = render(flat_tube(), LongerSidePixels=600)
b_src = flat_tube(polyps)
b = render(b_src, LongerSidePixels=600)
o, rgb_a, hit_a = arrays(a)
_, rgb_b, hit_b = arrays(b)
s = o.GetSpacing()[0]
ox, oy, _ = o.GetOrigin()
uv = ns.vtk_to_numpy(b_src.GetOutput(0).GetFieldData().GetArray("PolypMapPosition"))
check(uv.shape == (3, 2), "the source reports the polyps' map positions")
depth = np.linalg.norm(hit_a - hit_b, axis=2)
depth[np.isnan(depth)] = 0.0
ny, nx = depth.shape
jj, ii = np.mgrid[0:ny, 0:nx]
away = np.ones_like(depth, dtype=bool)
for (su, sv), (_, _, dia) in zip(uv, polyps):
    ci, cj = (su - ox) / s, (sv - oy) / s
    near = np.hypot(ii - ci, jj - cj) <= (dia / 2 + 3.0) / s
    away &= ~near
    k = np.argmax(np.where(near, depth, -1))
    pj, pi = divmod(k, nx)
    dist = math.hypot(pi - ci, pj - cj)
    check(dist <= 3.0, "%g mm polyp: the hit moves most %.2f pixels from its predicted place" % (dia, dist))
    check(abs(depth[pj, pi] - dia / 2) < 0.2, "%g mm polyp: it rises %.2f mm" % (dia, depth[pj, pi]))
diff = np.abs(rgb_a[..., :3] - rgb_b[..., :3]).sum(axis=2)
check(diff[away].max() == 0, "no difference away from the polyps (noise-free volumes)")

# With CT-like noise: the difference away from the polyps stays below the noise level (the
# difference between two volumes with different noise).
noisy = render(flat_tube(noise=25.0), LongerSidePixels=600)
other = render(flat_tube(noise=25.0, seed=7), LongerSidePixels=600)
noisy_p = render(flat_tube(polyps, noise=25.0), LongerSidePixels=600)
_, n1, _ = arrays(noisy)
_, n2, _ = arrays(other)
_, n3, _ = arrays(noisy_p)
level = np.abs(n1[..., :3] - n2[..., :3]).sum(axis=2).max()
pd = np.abs(n1[..., :3] - n3[..., :3]).sum(axis=2)
check(level > 0 and pd[away].max() <= level,
      "with noise: nothing above the noise level %d away from the polyps (%d)" % (level, pd[away].max()))
check(pd[~away].max() > 2 * level, "with noise: the polyps stand out (%d > 2 x %d)" % (pd[~away].max(), level))

# 3. The mesh modes need no volume.
for mode in (2, 3):
    r = render(plain, volume=False, Mode=mode, LongerSidePixels=400)
    o, rgba, _ = arrays(r)
    ins, outs = inside_rectangle(o, L, H)
    check((rgba[..., 3][ins] == 255).all() and (rgba[..., 3][outs] == 0).all(), "mode %d renders the whole map without a volume" % mode)
r = render(plain, volume=False, LongerSidePixels=400)
check(r.GetNumberOfMapPixels() > 0, "no volume connected: the mesh is rendered")

# 4. Direct volume rendering with VTK transfer functions.
ctf, otf = dvr_functions()
r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputConnection(0, plain.GetOutputPort(0))
r.SetVolumeConnection(plain.GetOutputPort(1))
r.SetModeToDirectVolume()
r.SetColorTransferFunction(ctf)
r.SetScalarOpacity(otf)
r.SetLongerSidePixels(300)
r.Update()
rgba = ns.vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())
check(r.GetNumberOfMapPixels() > 0 and r.GetNumberOfLowOpacityPixels() == 0, "DVR: every ray became opaque at the wall")
before = rgba.copy()
otf.AddPoint(-300, 0.3)  # a change of the transfer function re-executes the filter
r.Update()
check(np.abs(ns.vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(int) - before).max() > 0,
      "DVR: changing the opacity function changes the image")

# 5. Abort from a progress observer leaves an empty output.
r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputConnection(0, plain.GetOutputPort(0))
r.SetVolumeConnection(plain.GetOutputPort(1))
r.SetLongerSidePixels(400)
r.AddObserver("ProgressEvent", lambda o, e: o.SetAbortExecute(1) if o.GetProgress() > 0.2 else None)
r.Update()
check(r.GetOutput().GetNumberOfPoints() == 0, "abort: empty output")

# 6. Bad input gives a clear error.
errors = ErrorCapture()

# 5b. A renderer downstream of an aborted map stops without an error ("the flattened mesh is
# empty" would blame the input for the user's abort) and passes the abort on.
phantom = tubemap.vtkTubeMapColonPhantomSource()
phantom.SetRingSpacing(6.0)
phantom.SetVerticesPerRing(24)
phantom.SetGenerateVolume(False)
cpm = tubemap.vtkTubeMapContextPreservingMap()
cpm.SetInputConnection(0, phantom.GetOutputPort(0))
cpm.SetInputConnection(1, phantom.GetOutputPort(1))
cpm.AddObserver("ProgressEvent", lambda o, e: o.SetAbortExecute(1) if o.GetProgress() > 0.05 else None)
r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputConnection(0, cpm.GetOutputPort(0))
r.SetVolumeConnection(plain.GetOutputPort(1))
errors.clear()
r.Update()
check(cpm.GetOutput().GetNumberOfPoints() == 0 and r.GetOutput().GetNumberOfPoints() == 0
      and errors.text() == "" and r.GetAbortExecute() == 1,
      "after the map's abort the renderer stops quietly: %r" % errors.text()[-120:])


def fails(r, text, what):
    errors.clear()
    r.Update()
    check(text in errors.text() and r.GetOutput().GetNumberOfPoints() == 0,
          "%s: error says '%s'" % (what, text))


vol = vtk.vtkImageData()
vol.DeepCopy(plain.GetVolume())
vol.GetPointData().SetActiveScalars(None)
r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputConnection(0, plain.GetOutputPort(0))
r.SetVolumeData(vol)
fails(r, "the volume has no point scalars", "volume without scalars")

mesh = vtk.vtkPolyData()
mesh.DeepCopy(plain.GetOutput(0))
mesh.GetPointData().RemoveArray("CameraPosition")
r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputData(0, mesh)
r.SetVolumeConnection(plain.GetOutputPort(1))
fails(r, "no CameraPosition point array", "mesh without the camera array")

mesh = vtk.vtkPolyData()
mesh.DeepCopy(plain.GetOutput(0))
mesh.GetPointData().RemoveArray("Position3D")
r.SetInputData(0, mesh)
fails(r, "no Position3D point array", "mesh without Position3D")

moved = vtk.vtkImageData()
moved.ShallowCopy(plain.GetVolume())
ox, oy, oz = moved.GetOrigin()
moved.SetOrigin(ox + 400, oy, oz)
r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputConnection(0, plain.GetOutputPort(0))
r.SetVolumeData(moved)
fails(r, "does not enclose the surface", "a volume that does not enclose the surface")

r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputData(0, vtk.vtkPolyData())
r.SetVolumeConnection(plain.GetOutputPort(1))
fails(r, "the flattened mesh is empty", "an empty mesh")

r = tubemap.vtkTubeMapMapRayCaster()
r.SetInputConnection(0, plain.GetOutputPort(0))
r.SetVolumeConnection(plain.GetOutputPort(1))
r.SetModeToDirectVolume()
fails(r, "opacity transfer function", "DVR without transfer functions")
