"""A smooth wall from a real pipeline (issue 17.2): a noise-free S-shaped tube (two half circles,
tube radius 14 mm, bend radius 45 mm, 20 mm straight leads, hemispherical ends) is made as a CT
here, its lumen surface extracted with flying edges and decimated (vtkDecimatePro, 60 %), mapped
by `tubemap map` with the CT, and the map ray cast on the CPU with hit points. Measure: adjacent
pixel pairs whose shown wall points lie within 0.5 mm, and how many of them differ by more than
8/255 in a colour channel. Bar: at most 50 per million with the default lighting.

Measured on this scene (per million pairs): 18,751 with the former nearest-boundary cameras on a
coarser (80 %) decimation, 501 there with the continuous cameras; 96 here (60 %) until the
pipeline bisected long edges: vtkDecimatePro leaves needles up to 23 x the median edge (angles
0.2 / 177 degrees), on which the discrete conformal map is locally wrong (distortion up to
4,000, a vertex 13 mm out of place) and the interpolated cameras run back and forth. With the
edges over 4 x the median bisected (tubemapLongEdgeRefinement.h, the default): 27.4 here with
the default lighting, 0 with Specular 0.05, and the map is valid (it had a crushed triangle)."""
import json
import os
import subprocess
import tempfile

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap
from tubemap_testing import check

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
R, rho, lead, sp = 14.0, 45.0, 20.0, 0.8

# Centerline in the coronal (x-z) plane, 1 mm points: lead, arc, arc, lead. Columns (x, z).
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
hu = (-1000.0 + 1040.0 / (1.0 + np.exp(-(d - R) / 0.5))).astype(np.float32)  # smooth partial volume

with tempfile.TemporaryDirectory() as tmp:
    img = vtk.vtkImageData()
    img.SetDimensions(*[int(v) for v in n])
    img.SetOrigin(*lo)
    img.SetSpacing(sp, sp, sp)
    a = ns.numpy_to_vtk(hu.ravel(), deep=1)
    a.SetName("HU")
    img.GetPointData().SetScalars(a)
    ct = os.path.join(tmp, "ct.mha")
    w = vtk.vtkMetaImageWriter()
    w.SetFileName(ct)
    w.SetInputData(img)
    w.SetCompression(False)
    w.Write()
    fe = vtk.vtkFlyingEdges3D()
    fe.SetInputData(img)
    fe.SetValue(0, -500.0)
    fe.ComputeNormalsOff()
    dec = vtk.vtkDecimatePro()
    dec.SetInputConnection(fe.GetOutputPort())
    dec.SetTargetReduction(0.6)
    dec.PreserveTopologyOn()
    dec.SplittingOff()
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(dec.GetOutputPort())
    clean.Update()
    surface = os.path.join(tmp, "surface.vtp")
    sw = vtk.vtkXMLPolyDataWriter()
    sw.SetFileName(surface)
    sw.SetInputData(clean.GetOutput())
    sw.Write()
    line = vtk.vtkPolyData()
    vp = vtk.vtkPoints()
    vp.SetData(ns.numpy_to_vtk(P, deep=1))
    line.SetPoints(vp)
    cells = vtk.vtkCellArray()
    cells.InsertNextCell(len(P))
    for i in range(len(P)):
        cells.InsertCellPoint(i)
    line.SetLines(cells)
    centerline = os.path.join(tmp, "centerline.vtp")
    cw = vtk.vtkXMLPolyDataWriter()
    cw.SetFileName(centerline)
    cw.SetInputData(line)
    cw.Write()

    out = os.path.join(tmp, "map")
    res = subprocess.run([tool, "map", "--mesh", surface, "--centerline", centerline, "--volume", ct,
                          "--out", out, "--resolution", "256", "--quiet"], capture_output=True, text=True)
    check(res.returncode == 0 and os.path.exists(os.path.join(out, "map.vtp")),
          "tubemap map of the S tube: exit 0, a valid map (exit %d: %s)" % (res.returncode, res.stderr.strip()))
    with open(os.path.join(out, "report.json")) as f:
        rep = json.load(f)
    split = rep["repair"].get("long_edges_split", 0)
    check(split > 0, "the decimated mesh's long edges were bisected (%d)" % split)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, "map.vtp"))
    reader.Update()
    volume = vtk.vtkMetaImageReader()
    volume.SetFileName(ct)
    volume.Update()

    def steps(specular=None):
        rc = tubemap.vtkTubeMapMapRayCaster()
        rc.SetInputData(reader.GetOutput())
        rc.SetVolumeConnection(volume.GetOutputPort())
        rc.GenerateHitPointsOn()
        rc.SetLongerSidePixels(2048)
        if specular is not None:
            rc.SetSpecular(specular)
        rc.Update()
        o = rc.GetOutput()
        nx, ny, _ = o.GetDimensions()
        rgba = ns.vtk_to_numpy(o.GetPointData().GetScalars()).reshape(ny, nx, 4).astype(int)
        hit = ns.vtk_to_numpy(o.GetPointData().GetArray("HitPoint")).reshape(ny, nx, 3)
        inside = rgba[..., 3] == 255
        pairs = large = 0
        for p, q in (((slice(None), slice(0, -1)), (slice(None), slice(1, None))),
                     ((slice(0, -1), slice(None)), (slice(1, None), slice(None)))):
            near = inside[p] & inside[q] & (np.linalg.norm(hit[p] - hit[q], axis=-1) <= 0.5)
            diff = np.abs(rgba[p][..., :3] - rgba[q][..., :3]).max(-1)
            pairs += int(near.sum())
            large += int((near & (diff > 8)).sum())
        return pairs, large, 1e6 * large / max(pairs, 1)

    pairs, large, pm = steps()
    print("default lighting: %d pairs, %d steps > 8/255 (%.1f per million)" % (pairs, large, pm))
    check(pairs > 500000, "the map shows the wall over enough pixel pairs (%d)" % pairs)
    check(pm <= 50.0, "default lighting: at most 50 steps per million (%.1f)" % pm)
    pairs, large, pm = steps(0.05)
    print("specular 0.05: %d pairs, %d steps > 8/255 (%.1f per million)" % (pairs, large, pm))
    check(pm <= 50.0, "specular 0.05: at most 50 steps per million (%.1f)" % pm)
