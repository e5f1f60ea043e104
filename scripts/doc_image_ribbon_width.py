"""The side-by-side picture of the ribbon width (issue 21), for scripts/make_doc_images.sh: the
default phantom (its CT with polyps of 4, 6 and 10 mm) mapped by `tubemap map` with
--ribbon-width 1 (left, the paper's ribbon) and pi (right), each ray cast through the CT on the
CPU at the same --mm-per-pixel, the 10 mm polyp circled in red; below each map the polyp's
neighbourhood (--crop mm square around it) enlarged --zoom times. Prints each map's modulus
ratio, mean |mu| and the polyp's aspect on the map (test_map_ribbon_width.py's measure).

    python3 scripts/doc_image_ribbon_width.py OUT.png [--mm-per-pixel 0.9] [--crop 50] [--zoom 3]

(with build/tubemap-env.sh sourced: the tubemap package, TUBEMAP_BIN, Testing/Python helpers).
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing", "Python"))
from test_map_ribbon_width import polyp_aspects  # noqa: E402  (the test's measure)

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--mm-per-pixel", type=float, default=0.9)
ap.add_argument("--crop", type=float, default=50.0)
ap.add_argument("--zoom", type=int, default=3)
args = ap.parse_args()
tool = os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def ring(img, cx, cy, radius, colour=(220, 0, 0), width=2.0):
    yy, xx = np.mgrid[0:img.shape[0], 0:img.shape[1]]
    d = np.hypot(xx - cx, yy - cy)
    img[np.abs(d - radius) <= 0.5 * width] = colour


columns = []
with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    res = subprocess.run([tool, "phantom", "--out", ph, "--quiet"], capture_output=True, text=True)
    if res.returncode != 0:
        sys.exit("doc_image_ribbon_width: tubemap phantom failed: %s" % res.stderr.strip())
    rows = list(csv.DictReader(open(os.path.join(ph, "polyps.csv"))))
    big = max(rows, key=lambda r: float(r["diameter_mm"]))
    centre = np.array([float(big[k]) for k in "xyz"])
    for k in ("1", "pi"):
        out = os.path.join(tmp, "map-" + k)
        res = subprocess.run([tool, "map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                              os.path.join(ph, "centerline.vtp"), "--dicom", os.path.join(ph, "dicom"),
                              "--out", out, "--no-render", "--quiet", "--ribbon-width", k],
                             capture_output=True, text=True)
        if res.returncode != 0:
            sys.exit("doc_image_ribbon_width: tubemap map --ribbon-width %s failed: %s" % (k, res.stderr.strip()))
        rep = json.load(open(os.path.join(out, "report.json")))
        mesh = read(os.path.join(out, "map.vtp"))
        aspect = polyp_aspects(os.path.join(out, "map.vtp"), [big])[0]
        print("--ribbon-width %s: modulus ratio %.3f, mean |mu| %.3f, %s mm polyp aspect %.2f"
              % (k, rep["modulus_target"] / rep["modulus_surface"], rep["conformal_mean_abs_mu"],
                 big["diameter_mm"], aspect))
        reader = tubemap.vtkTubeMapDICOMSeriesReader()
        reader.SetDirectoryName(os.path.join(ph, "dicom"))
        caster = tubemap.vtkTubeMapMapRayCaster()
        caster.SetInputData(mesh)
        caster.SetVolumeConnection(reader.GetOutputPort())
        caster.SetMmPerPixel(args.mm_per_pixel)
        caster.Update()
        o = caster.GetOutput()
        nx, ny, _ = o.GetDimensions()
        rgba = ns.vtk_to_numpy(o.GetPointData().GetScalars()).reshape(ny, nx, 4)
        img = rgba[..., :3].astype(int)
        img[rgba[..., 3] == 0] = 255
        # The polyp's place on the map: the map position of the surface vertex nearest its centre.
        X = ns.vtk_to_numpy(mesh.GetPointData().GetArray("Position3D"))
        uv = ns.vtk_to_numpy(mesh.GetPoints().GetData())[np.argmin(np.linalg.norm(X - centre, axis=1)), :2]
        ox, oy, _ = o.GetOrigin()
        s = o.GetSpacing()[0]
        px, py = (uv[0] - ox) / s, (uv[1] - oy) / s
        half = int(round(0.5 * args.crop / s))
        x0, y0 = int(round(px)) - half, int(round(py)) - half
        crop = np.full((2 * half, 2 * half, 3), 255, dtype=int)
        ys, xs = slice(max(y0, 0), min(y0 + 2 * half, ny)), slice(max(x0, 0), min(x0 + 2 * half, nx))
        crop[ys.start - y0:ys.stop - y0, xs.start - x0:xs.stop - x0] = img[ys, xs]
        crop = np.kron(crop, np.ones((args.zoom, args.zoom, 1), dtype=int))
        ring(img, px, py, 1.5 * float(big["diameter_mm"]) / s, width=3.0)
        # Image rows run upwards (VTK); the page's downwards: flip when composing.
        columns.append((img[::-1], crop[::-1]))

w = max(max(a.shape[1], b.shape[1]) for a, b in columns)
top = max(a.shape[0] for a, _ in columns)
gap = 16


def pad(p, h, width):
    out = np.full((h, width, 3), 255, dtype=int)
    x = (width - p.shape[1]) // 2
    out[:p.shape[0], x:x + p.shape[1]] = p
    return out


cols = [np.vstack([pad(a, top, w), np.full((gap, w, 3), 255, dtype=int), pad(b, b.shape[0], w)])
        for a, b in columns]
h = max(c.shape[0] for c in cols)
cols = [np.vstack([c, np.full((h - c.shape[0], w, 3), 255, dtype=int)]) for c in cols]
both = np.hstack([cols[0], np.full((h, gap, 3), 255, dtype=int), cols[1]]).astype(np.uint8)[::-1]
image = vtk.vtkImageData()
image.SetDimensions(both.shape[1], both.shape[0], 1)
image.GetPointData().SetScalars(ns.numpy_to_vtk(both.reshape(-1, 3).copy(), deep=1, array_type=vtk.VTK_UNSIGNED_CHAR))
writer = vtk.vtkPNGWriter()
writer.SetFileName(args.out)
writer.SetInputData(image)
writer.Write()
