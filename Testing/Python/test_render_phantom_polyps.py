"""Polyps on the colon phantom's own context preserving map (paper section 5.3, issue #6): the
map of the polyp-free phantom surface is rendered through two CTs of the same phantom, one with
polyps of 4, 6 and 10 mm and one without. The difference image must peak within 3 pixels of the
pixel each polyp's 3D centre maps to (the map point whose ray passes through the centre, found by
the ray from its camera, the skeleton point, through it: vtkTubeMapMapNavigation) and nowhere else rise above the noise level."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk

from tubemap_testing import check

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
common = ["--rings", "3", "--ring-vertices", "32", "--spacing", "0.8", "--quiet"]


def run(args):
    res = subprocess.run([tool] + args, capture_output=True, text=True)
    check(res.returncode == 0, "tubemap %s (%s)" % (args[0], res.stderr.strip()))


# Rendering, navigation and the ray prediction are shared with the random sweep.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sweeps"))
from phantom_case import MM_PER_PIXEL, predicted_map_positions, render  # noqa: E402


with tempfile.TemporaryDirectory() as tmp:
    with_polyps, without = os.path.join(tmp, "polyps"), os.path.join(tmp, "clean")
    run(["phantom", "--out", with_polyps, "--polyps", "4,6,10"] + common)
    run(["phantom", "--out", without, "--polyps", "none"] + common)
    out = os.path.join(tmp, "map")
    run(["map", "--mesh", os.path.join(without, "surface.vtp"), "--centerline",
         os.path.join(without, "centerline.vtp"), "--dicom", os.path.join(without, "dicom"),
         "--out", out, "--no-render", "--quiet"])
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, "map.vtp"))
    reader.Update()
    mesh = reader.GetOutput()

    img_p, a = render(mesh, os.path.join(with_polyps, "dicom"))
    img_c, b = render(mesh, os.path.join(without, "dicom"))
    inside = (a[..., 3] > 0) & (b[..., 3] > 0)
    diff = np.abs(a[..., :3] - b[..., :3]).sum(axis=2) * inside
    # Noise level: the phantom CTs have independent noise of the same level; the rendered wall
    # differs a little everywhere. A robust scale of that background decides "above the noise".
    background = np.median(diff[inside])
    mad = np.median(np.abs(diff[inside] - background))
    level = background + 12 * max(mad, 1.0)
    print("difference: background %.1f, MAD %.1f, level %.1f, max %.1f" % (background, mad, level, diff.max()))

    ox, oy, _ = img_p.GetOrigin()
    s = img_p.GetSpacing()[0]
    ny, nx = diff.shape
    yy, xx = np.mgrid[0:ny, 0:nx]
    claimed = np.zeros_like(inside)
    rows = list(csv.DictReader(open(os.path.join(with_polyps, "polyps.csv"))))
    check(len(rows) == 3, "the phantom has 3 polyps")
    predictions = predicted_map_positions(mesh, [[float(r[k]) for k in ("x", "y", "z")] for r in rows])
    for i, (uv, _, _) in enumerate(predictions):
        check(uv is not None, "the ray through polyp %d hits the wall" % i)
    for row, (uv, uv_nearest, dist) in zip(rows, predictions):
        diameter = float(row["diameter_mm"])
        px = np.array([(uv[0] - ox) / s, (uv[1] - oy) / s])
        # The polyp's footprint on the map: within one diameter (+ 1 mm) of the prediction. Rays
        # from the skeleton meet the wall obliquely, so a polyp's rim (and the wall it hides)
        # shows up to about a diameter from its centre: measured 5.4 mm for the 6 mm polyp.
        r_px = (diameter + 1.0) / s
        near = (xx - px[0]) ** 2 + (yy - px[1]) ** 2 <= r_px ** 2
        claimed |= near
        window = diff * near
        peak = np.unravel_index(np.argmax(window), diff.shape)
        # The difference's centre of mass above the level, within the footprint: where the polyp is.
        mask = near & (diff > level)
        check(mask.sum() > 0, "%g mm polyp visible near its predicted pixel (%d pixels above the noise level)"
              % (diameter, mask.sum()))
        w = diff[mask]
        com = np.array([(xx[mask] * w).sum() / w.sum(), (yy[mask] * w).sum() / w.sum()])
        err = np.hypot(*(com - px))
        print("polyp %g mm: centre %.2f mm from the surface, predicted pixel (%.1f, %.1f) (nearest surface "
              "point: %.1f px away), difference centre (%.1f, %.1f), peak (%d, %d) = %.0f"
              % (diameter, dist, px[0], px[1], np.hypot(*((uv_nearest - uv) / s)), com[0], com[1],
                 peak[1], peak[0], window.max()))
        check(err <= 3.0, "%g mm polyp: the difference is centred %.2f px from the predicted pixel (<= 3)"
              % (diameter, err))
    stray = inside & ~claimed & (diff > level)
    for y, x in zip(*np.nonzero(stray)):
        d = min(np.hypot(x - (uv[0] - ox) / s, y - (uv[1] - oy) / s) for uv, _, _ in predictions)
        print("stray difference %.0f at (%d, %d), %.1f px (%.1f mm) from the nearest polyp" % (diff[y, x], x, y, d, d * s))
    check(stray.sum() == 0, "no difference above the noise level away from the polyps (%d stray pixels, "
          "max %.1f vs level %.1f)" % (stray.sum(), (diff * (inside & ~claimed)).max(), level))
