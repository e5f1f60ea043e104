"""Polyps on the colon phantom's own context preserving map (paper section 5.3, issue #6): the
map of the polyp-free phantom surface is rendered through two CTs of the same phantom, one with
polyps of 4, 6 and 10 mm and one without. Every polyp must be visible at its predicted place and
nothing else may rise above the noise level. The prediction is geometric (shared with the random
sweep, Testing/Sweeps/phantom_case.py): a polyp's footprint is the set of map pixels whose ray
(CameraPosition -> Position3D interpolated from map.vtp, the rays the ray caster casts) enters the
polyp's dome, the phantom's own definition, before reaching the wall. phantom_case.judge_polyps:
the above-noise pixels of each view of a polyp are centred in its footprint, within 2 mm of the
centroid of its visible part, and cover at least half of that part; no above-noise pixel lies
outside every polyp's reach (2 CT voxels in 3D). Negative control: the same rule against the
polyps moved +-3 mm along the centerline must fail."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk

from tubemap_testing import check

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
spacing = 0.8
common = ["--rings", "3", "--ring-vertices", "32", "--spacing", str(spacing), "--quiet"]


def run(args):
    res = subprocess.run([tool] + args, capture_output=True, text=True)
    check(res.returncode == 0, "tubemap %s (%s)" % (args[0], res.stderr.strip()))


# Rendering, the footprints and the rule are shared with the random sweep.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sweeps"))
import phantom_case as pc  # noqa: E402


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

    img_p, a = pc.render(mesh, os.path.join(with_polyps, "dicom"))
    img_c, b = pc.render(mesh, os.path.join(without, "dicom"))
    inside = (a[..., 3] > 0) & (b[..., 3] > 0)
    diff = np.abs(a[..., :3] - b[..., :3]).sum(axis=2) * inside
    # Noise level: the phantom CTs have independent noise of the same level; the rendered wall
    # differs a little everywhere. A robust scale of that background decides "above the noise".
    background = np.median(diff[inside])
    mad = np.median(np.abs(diff[inside] - background))
    level = background + 12 * max(mad, 1.0)
    above = inside & (diff > level)
    print("difference: background %.1f, MAD %.1f, level %.1f, max %.1f" % (background, mad, level, diff.max()))

    ox, oy, _ = img_p.GetOrigin()
    s = img_p.GetSpacing()[0]
    rows = list(csv.DictReader(open(os.path.join(with_polyps, "polyps.csv"))))
    check(len(rows) == 3, "the phantom has 3 polyps")
    diameters = [float(r["diameter_mm"]) for r in rows]
    centerline = pc.read_centerline(os.path.join(with_polyps, "centerline.vtp"))
    delta = pc.DELTA_VOXELS * spacing
    feet = pc.polyp_footprints(mesh, inside, (ox, oy), s, centerline, rows, delta)
    infos, fails, stray = pc.judge_polyps(diff, above, feet, diameters, s)
    for info in infos:
        print("polyp %g mm: footprint %d px (visible part %d), %d px above the level in its reach, %d view(s), "
              "coverage %s, centroid %s mm from the visible part's" % (
                  info["diameter_mm"], info["footprint_px"], info["visible_px"], info["observed_px"],
                  info["views"], info.get("coverage"), info.get("centroid_offset_mm")))
    for f in fails:
        print("FAIL: " + f)
    check(not fails, "every polyp visible at its predicted place (%d failures)" % len(fails))
    for y, x in list(zip(*np.nonzero(stray)))[:20]:
        print("stray difference %.0f at (%d, %d)" % (diff[y, x], x, y))
    check(stray.sum() == 0, "no difference above the noise level outside the polyps' reach (%d stray pixels, "
          "max %.1f vs level %.1f)" % (stray.sum(), (diff * stray).max(), level))
    for shift in (pc.SHIFT_MM, -pc.SHIFT_MM):
        feet_c = pc.polyp_footprints(mesh, inside, (ox, oy), s, centerline, rows, delta, shift)
        _, cf, cs = pc.judge_polyps(diff, above, feet_c, diameters, s)
        print("negative control, polyps moved %+g mm: %d polyp failures, %d stray pixels" % (shift, len(cf), cs.sum()))
        check(len(cf) > 0 or cs.sum() > 0, "the rule fails for the polyps moved %+g mm" % shift)
