"""What the map renderer tests (test_render_cpu.py, test_render_gpu.py,
test_render_volume_mapper.py) and the render benchmarks (Rendering/Benchmarks) share: the
flat-tube phantom, one render of a map renderer class, its output as arrays, and the direct
volume rendering transfer functions they all use."""
import vtk
from vtk.util import numpy_support as ns

import tubemap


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
