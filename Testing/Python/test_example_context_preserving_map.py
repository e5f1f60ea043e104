"""Examples/Python/context_preserving_map.py runs the whole pipeline: on the coarse phantom with
its CT (ray cast) and on the real colon surface + midline when the shared data is present. The
outputs are checked for content: map.vtp carries the arrays and the figures (no flipped
triangle in its field data, lengths kept), map.png shows the map (its non-background fraction), and the polyps are placed on the map within the map's bounds."""
import json
import os
import subprocess
import sys
import tempfile

import vtk
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check, real_colon

script = os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python", "context_preserving_map.py")
runs = [("phantom with CT", ["--rings", "4", "--ring-vertices", "32", "--volume-spacing", "1.5"])]
colon = real_colon("only the phantom is mapped")
if colon:
    runs.append(("real colon", ["--mesh", colon[0], "--centerline", colon[1]]))

with tempfile.TemporaryDirectory() as tmp:
    for name, extra in runs:
        out = os.path.join(tmp, name.replace(" ", "_"))
        res = subprocess.run([sys.executable, script, "--out", out, "--resolution", "512"] + extra,
                             capture_output=True, text=True)
        check(res.returncode == 0, "%s: the example runs (%s)" % (name, res.stderr.strip()[-300:]))
        rep = json.loads(res.stdout.strip().splitlines()[-1])
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(out, "map.vtp"))
        r.Update()
        m = r.GetOutput()
        check(m.GetNumberOfCells() == rep["triangles"] > 1000, "%s: map.vtp has the %d triangles" % (name, rep["triangles"]))
        for a in ("Position3D", "CameraPosition", "SkeletonParameter"):
            check(m.GetPointData().GetArray(a) is not None, "%s: map.vtp carries %s" % (name, a))
        flips = m.GetFieldData().GetArray("Map.FlippedTriangles").GetValue(0)
        check(flips == rep["flipped_triangles"], "%s: the printed flip count is the field data's (%d)" % (name, flips))
        check(flips == 0, "%s: %d flipped triangles of %d (0 expected)" % (name, flips, m.GetNumberOfCells()))
        l3, l2 = rep["skeleton_length_3d"], rep["skeleton_length_2d"]
        check(abs(l3 - l2) < 1e-6 * l3, "%s: the 2D skeleton keeps the 3D length (%.4f vs %.4f mm)" % (name, l2, l3))
        check(rep["map_aspect"] < 0.25 * rep["straight_aspect"], "%s: the map is compact (aspect %.2f vs strip %.2f)"
              % (name, rep["map_aspect"], rep["straight_aspect"]))
        png = vtk.vtkPNGReader()
        png.SetFileName(rep["map_png"])
        png.Update()
        img = png.GetOutput()
        dims = img.GetDimensions()
        check(max(dims[:2]) == 512, "%s: map.png is 512 pixels along its longer side (%s)" % (name, dims[:2]))
        px = vtk_to_numpy(img.GetPointData().GetScalars())
        check(px.shape[1] == 4, "%s: map.png is RGBA" % name)
        inside = px[:, 3] > 0
        frac = inside.mean()
        check(0.08 < frac < 0.9, "%s: %.0f %% of map.png is map, not background" % (name, 100 * frac))
        lum = px[inside, :3].astype(float).mean(axis=1)
        check(lum.std() > 5, "%s: the map is shaded, not flat (luminance std %.1f)" % (name, lum.std()))
        if "polyps" in rep:
            b = m.GetBounds()
            check(len(rep["polyps"]) == 3, "%s: three polyps placed on the map" % name)
            for p in rep["polyps"]:
                u, v = p["map"]
                check(b[0] <= u <= b[1] and b[2] <= v <= b[3] and p["surface_distance"] < 5.0,
                      "%s: polyp %d at map (%.1f, %.1f), %.2f mm from the surface" % (name, p["id"], u, v, p["surface_distance"]))

    # Bad input: one clear line.
    res = subprocess.run([sys.executable, script, "--out", tmp, "--mesh", "/nonexistent.vtk",
                          "--centerline", "/nonexistent.json"], capture_output=True, text=True)
    check(res.returncode != 0 and "does not exist" in res.stderr, "a missing mesh is named (%r)" % res.stderr.strip())
