"""What the map renderer tests (test_render_cpu.py, test_render_gpu.py,
test_render_volume_mapper.py) and the render benchmarks (Rendering/Benchmarks) share: the
flat-tube phantom, one render of a map renderer class, its output as arrays, and the direct
volume rendering transfer functions they all use."""
import vtk
from vtk.util import numpy_support as ns

import tubemap
from tubemap_testing import polyline_data, volume_image, write_metaimage


def flat_tube(polyps=(), **kw):
    """vtkTubeMapFlatTubeSource with the polyps (axial mm, angle, diameter) and Set<Name>(value)
    for each keyword (a tuple value is passed as separate arguments), updated."""
    s = tubemap.vtkTubeMapFlatTubeSource()
    for p in polyps:
        s.AddPolyp(*p)
    for k, v in kw.items():
        getattr(s, "Set" + k)(*v) if isinstance(v, tuple) else getattr(s, "Set" + k)(v)
    s.Update()
    return s


def render(cls, mesh_port, volume_port=None, hits=True, **kw):
    """One updated map renderer of class cls on the mesh (and volume, when given) with hit points
    (unless hits is False), triangle ids and Set<Name>(value) for each keyword."""
    r = cls()
    r.SetInputConnection(0, mesh_port)
    if volume_port is not None:
        r.SetVolumeConnection(volume_port)
    r.SetGenerateHitPoints(hits)
    r.GenerateTriangleIdsOn()
    for k, v in kw.items():
        getattr(r, "Set" + k)(v)
    r.Update()
    return r


def images(r, dtype=float):
    """The renderer's output as arrays: RGBA (ny, nx, 4) of dtype, hit points (ny, nx, 3) and
    triangle ids (ny, nx), each None when the output lacks it."""
    o = r.GetOutput()
    nx, ny, _ = o.GetDimensions()
    pd = o.GetPointData()
    rgba = ns.vtk_to_numpy(pd.GetScalars()).reshape(ny, nx, 4).astype(dtype)
    hit = pd.GetArray("HitPoint")
    hit = ns.vtk_to_numpy(hit).reshape(ny, nx, 3) if hit else None
    tri = pd.GetArray("TriangleId")
    tri = ns.vtk_to_numpy(tri).reshape(ny, nx) if tri else None
    return rgba, hit, tri


def dvr_functions():
    """The colour and opacity transfer functions of the direct volume rendering checks: grey air,
    a pink wall, opaque from -300 HU."""
    ctf = vtk.vtkColorTransferFunction()
    ctf.AddRGBPoint(-1000, 0.2, 0.2, 0.2)
    ctf.AddRGBPoint(0, 0.95, 0.7, 0.6)
    otf = vtk.vtkPiecewiseFunction()
    otf.AddPoint(-700, 0.0)
    otf.AddPoint(-300, 0.9)
    return ctf, otf


def benchmark_tube(dimensions, spacing):
    """The CT of the render benchmarks (Rendering/Benchmarks), updated: a bent tube of radius
    20 mm (bend radius 400 mm, 4 mm wall, 20 HU noise) over 0.95 of the grid's z extent, with
    the three polyps that lie within 0.9 of it."""
    nz = dimensions[2]
    polyps = [p for p in ((60.0, 1.0, 6.0), (200.0, 4.0, 10.0), (320.0, 2.5, 4.0))
              if p[0] < 0.9 * nz * spacing[2]]
    return flat_tube(polyps, Radius=20.0, Length=0.95 * nz * spacing[2], BendRadius=400.0,
                     WallThickness=4.0, Spacing=tuple(spacing), Dimensions=tuple(dimensions),
                     NoiseAmplitude=20.0)


def benchmark_renderer(cls, source, pixels, functions=None, **kw):
    """A map renderer of class cls (not updated) on benchmark_tube's mesh and CT, pixels on the
    longer side, Set<Name>(value) for each keyword; in direct volume rendering with the
    (colour, opacity) transfer functions when they are given."""
    r = cls()
    r.SetInputConnection(0, source.GetOutputPort(0))
    r.SetVolumeConnection(source.GetOutputPort(1))
    r.SetLongerSidePixels(pixels)
    for k, v in kw.items():
        getattr(r, "Set" + k)(v)
    if functions is not None:
        r.SetModeToDirectVolume()
        r.SetColorTransferFunction(functions[0])
        r.SetScalarOpacity(functions[1])
    return r


def best_update_seconds(r, repeat):
    """Best of repeat forced updates of the map renderer r: (seconds per update, rendering
    seconds, GPU-pass seconds; the last 1e300 where r has no GPU pass)."""
    import time
    best_total, best_render, best_gpu = 1e300, 1e300, 1e300
    for _ in range(repeat):
        r.Modified()
        t = time.time()
        r.Update()
        best_total = min(best_total, time.time() - t)
        best_render = min(best_render, r.GetLastRenderSeconds())
        if hasattr(r, "GetLastGPUSeconds"):
            best_gpu = min(best_gpu, r.GetLastGPUSeconds())
    return best_total, best_render, best_gpu


def s_tube_scene(folder, reduction=0.6):
    """The smooth-wall scene of test_render_smooth_wall.py (issue 17.2), written into folder: a
    noise-free S-shaped tube (two half circles in the coronal x-z plane, tube radius 14 mm, bend
    radius 45 mm, 20 mm straight leads, rounded ends) as a CT on a 0.8 mm grid with a smooth
    partial-volume edge, its lumen surface by flying edges at -500 HU decimated by
    vtkDecimatePro (reduction), and its 1 mm centerline. Returns the paths (surface.vtp,
    centerline.vtp, ct.mha)."""
    import os
    import numpy as np
    R, rho, lead, sp = 14.0, 45.0, 20.0, 0.8
    # Centerline, 1 mm points: lead, arc, arc, lead. Columns (x, z).
    pts = [(0.0, -lead + t) for t in np.arange(0.0, lead, 1.0)]
    pts += [(rho - rho * np.cos(a), rho * np.sin(a)) for a in np.arange(0.0, np.pi, 1.0 / rho)]
    pts += [(3 * rho - rho * np.cos(a), -rho * np.sin(a)) for a in np.arange(0.0, np.pi, 1.0 / rho)]
    pts += [(4 * rho, t) for t in np.arange(0.0, lead + 1e-9, 1.0)]
    P2 = np.array(pts)
    P = np.column_stack([P2[:, 0], np.zeros(len(P2)), P2[:, 1]])
    lo = P.min(0) - R - 8.0
    n = np.ceil((P.max(0) + R + 8.0 - lo) / sp).astype(int) + 1
    zz, yy, xx = np.meshgrid(lo[2] + sp * np.arange(n[2]), lo[1] + sp * np.arange(n[1]),
                             lo[0] + sp * np.arange(n[0]), indexing="ij")
    # Distance to the centerline: to the two straight leads (segments) and the two arcs.
    d = np.full(xx.shape, np.inf)
    for (ax, az), (bx, bz) in (((0.0, -lead), (0.0, 0.0)), ((4 * rho, 0.0), (4 * rho, lead))):
        t = np.clip(((xx - ax) * (bx - ax) + (zz - az) * (bz - az)) / ((bx - ax) ** 2 + (bz - az) ** 2), 0, 1)
        d = np.minimum(d, np.sqrt((xx - ax - t * (bx - ax)) ** 2 + yy ** 2 + (zz - az - t * (bz - az)) ** 2))
    for cx, sign in ((rho, 1.0), (3 * rho, -1.0)):
        angle = np.arctan2(sign * zz, -(xx - cx))  # 0 where the arc starts, pi where it ends
        on = (angle >= 0) & (angle <= np.pi)
        d = np.where(on, np.minimum(d, np.sqrt((np.hypot(xx - cx, zz) - rho) ** 2 + yy ** 2)), d)
    hu = (-1000.0 + 1040.0 / (1.0 + np.exp(-(d - R) / 0.5))).astype(np.float32)

    img = volume_image(hu, (sp, sp, sp), lo, name="HU")
    ct = write_metaimage(img, os.path.join(folder, "ct.mha"))
    fe = vtk.vtkFlyingEdges3D()
    fe.SetInputData(img)
    fe.SetValue(0, -500.0)
    fe.ComputeNormalsOff()
    dec = vtk.vtkDecimatePro()
    dec.SetInputConnection(fe.GetOutputPort())
    dec.SetTargetReduction(reduction)
    dec.PreserveTopologyOn()
    dec.SplittingOff()
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(dec.GetOutputPort())
    clean.Update()
    surface = os.path.join(folder, "surface.vtp")
    sw = vtk.vtkXMLPolyDataWriter()
    sw.SetFileName(surface)
    sw.SetInputData(clean.GetOutput())
    sw.Write()
    line = polyline_data(P)
    centerline = os.path.join(folder, "centerline.vtp")
    cw = vtk.vtkXMLPolyDataWriter()
    cw.SetFileName(centerline)
    cw.SetInputData(line)
    cw.Write()
    return surface, centerline, ct


def brightness_steps(map_mesh, volume_port, pixels=2048, specular=None, near_mm=0.5, step=8):
    """The smooth-wall measure of issue 17.2: the map ray cast on the CPU with hit points; among
    adjacent pixel pairs whose shown wall points lie within near_mm, those differing by more
    than step/255 in a colour channel. Returns (pairs, steps, steps per million, rgba (ny, nx, 4)
    int array, step mask (ny, nx): pixels in a step pair)."""
    import numpy as np
    rc = tubemap.vtkTubeMapMapRayCaster()
    rc.SetInputData(map_mesh)
    rc.SetVolumeConnection(volume_port)
    rc.GenerateHitPointsOn()
    rc.SetLongerSidePixels(pixels)
    if specular is not None:
        rc.SetSpecular(specular)
    rc.Update()
    o = rc.GetOutput()
    nx, ny, _ = o.GetDimensions()
    rgba = ns.vtk_to_numpy(o.GetPointData().GetScalars()).reshape(ny, nx, 4).astype(int)
    hit = ns.vtk_to_numpy(o.GetPointData().GetArray("HitPoint")).reshape(ny, nx, 3)
    inside = rgba[..., 3] == 255
    pairs = large = 0
    mask = np.zeros(inside.shape, bool)
    for p, q in (((slice(None), slice(0, -1)), (slice(None), slice(1, None))),
                 ((slice(0, -1), slice(None)), (slice(1, None), slice(None)))):
        near = inside[p] & inside[q] & (np.linalg.norm(hit[p] - hit[q], axis=-1) <= near_mm)
        diff = np.abs(rgba[p][..., :3] - rgba[q][..., :3]).max(-1)
        big = near & (diff > step)
        pairs += int(near.sum())
        large += int(big.sum())
        mask[p] |= big
        mask[q] |= big
    return pairs, large, 1e6 * large / max(pairs, 1), rgba, mask
