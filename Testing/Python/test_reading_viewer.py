# tubemap-test: render
"""TubeMapViewer --reading (issue 23 item 4; Examples/Cxx/vtkTubeMapReadingViews.h): the map, the
endoluminal view and the three CT planes, linked, on the coarse phantom with its CT, rendered
offscreen. The viewer's scripted hooks call what its clicks and keys call, and --state reads the
views back as rendered (the map marker's input, the reslices' axes and output, the cameras).
Checked:
- a map pick (--pick-map at a point of the map): each CT plane's centre and its camera's focal
  point lie on the surface point (within half a voxel), the endoluminal camera looks at it, and
  the surface point maps back to the picked map point (within 1 mm); the planes are the three
  orthogonal ones and show the CT (not a constant image);
- a 3D pick (--pick-surface at a wall point): the same agreement, at that wall point;
- the unseen patches (--next-patch K): the views sit at patch K-1 of the coverage, largest first
  (its wall point, its camera, its map position); K past the end wraps to the first;
- the window image: each of the 5 viewports has content, and they differ from one another;
- the CT each plane shows at its centre is the phantom's CT at the surface point (an independent
  trilinear probe of the same phantom's volume);
- keys n / p (--keys, through the interactor's key binding) step through the patches both ways;
- clicks (--click at a window pixel, a right click through the interactor: the picker, then the
  link): on the
  map at a patch's map position, the picked map point is within a pixel of it; at the centre of
  the endoluminal view or of a CT plane, the current point stays where it was (within 1.5 mm:
  the click hits the point's marker or the plane beside the wall);
- the real 20k colon (when ../shared/data has it), without a CT: no planes, the patch linked;
- bad hooks: a map point off the map, --next-patch without patches, a click that picks no map
  point, a hook without --reading exit 2 with one line naming the problem."""
import json
import os
import subprocess
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import tubemap
from tubemap_testing import check, real_colon, phantom_source

viewer = os.path.join(os.environ["TUBEMAP_BIN"], "TubeMapViewer")
check(os.path.exists(viewer), "the viewer is built (%s)" % viewer)
PHANTOM = ["--rings", "4", "--ring-vertices", "32", "--volume-spacing", "1.5"]
W, H = 900, 600
BACKGROUND = np.array([0.1, 0.1, 0.12]) * 255
# The reading layout's viewports (vtkTubeMapReadingViews::Build), as (x0, y0, x1, y1) fractions.
VIEWPORTS = {"map": (0.0, 0.5, 0.6, 1.0), "endoluminal": (0.6, 0.5, 1.0, 1.0),
             "axial": (0.0, 0.0, 1 / 3, 0.5), "coronal": (1 / 3, 0.0, 2 / 3, 0.5),
             "sagittal": (2 / 3, 0.0, 1.0, 0.5)}


def run(tmp, name, hooks, code=0):
    png, state = os.path.join(tmp, name + ".png"), os.path.join(tmp, name + ".json")
    res = subprocess.run([viewer, "--reading", "--offscreen", png, "--state", state, "--size", "%dx%d" % (W, H),
                          "--resolution", "384"] + PHANTOM + hooks, capture_output=True, text=True, timeout=300)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    if code != 0:
        return res.returncode, lines
    check(res.returncode == 0, "%s: the viewer runs (%s)" % (name, res.stderr.strip()[-300:]))
    return json.load(open(state)), png


def dist(a, b):
    return float(np.linalg.norm(np.asarray(a, float) - np.asarray(b, float)))


def phantom_ct():
    """The viewer's phantom CT, made again here (the same source and options)."""
    src = phantom_source(Seed=1, RingSpacing=4.0, VerticesPerRing=32, VolumeSpacing=1.5,
                         GenerateVolume=True)
    return src.GetOutputDataObject(3)


CT = phantom_ct()


def ct_at(p):
    pts = vtk.vtkPoints()
    pts.InsertNextPoint(p)
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    probe = vtk.vtkProbeFilter()
    probe.SetInputData(pd)
    probe.SetSourceData(CT)
    probe.Update()
    return probe.GetOutput().GetPointData().GetScalars().GetTuple1(0)


def linked(s, name, where):
    """The views agree on one surface point `where` (3D)."""
    half = 0.5 * min(s["voxel_spacing"])
    check(dist(s["surface_point"], where) < 1e-6, "%s: the surface marker is at %s" % (name, np.round(where, 2)))
    check(len(s["slices"]) == 3, "%s: three CT planes" % name)
    normals = np.array([p["normal"] for p in s["slices"]])
    check(np.allclose(np.abs(normals), np.eye(3)[[2, 1, 0]]), "%s: axial, coronal, sagittal normals %s"
          % (name, normals.tolist()))
    for p in s["slices"]:
        d, f = dist(p["centre"], where), dist(p["camera_focal_point"], where)
        check(d <= half and f <= half, "%s: the %s plane's centre (%.2g mm) and its view's focus (%.2g mm) "
              "are on the point (half a voxel: %.2f mm)" % (name, p["name"], d, f, half))
        lo, hi = p["value_range"]
        check(hi - lo > 200, "%s: the %s plane shows the CT (values %.0f to %.0f)" % (name, p["name"], lo, hi))
        ref = ct_at(where)
        check(abs(p["centre_value"] - ref) < 1e-3 * (hi - lo), "%s: the %s plane's centre pixel is the CT at the "
              "point (%.2f, probe %.2f)" % (name, p["name"], p["centre_value"], ref))
    cam = s["camera"]
    check(dist(cam["focal_point"], where) < 1e-6, "%s: the endoluminal camera looks at the point" % name)
    check(dist(cam["position"], where) > 1.0, "%s: the camera is %.1f mm off the wall"
          % (name, dist(cam["position"], where)))


def viewports(png):
    r = vtk.vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h = img.GetDimensions()[:2]
    check((w, h) == (W, H), "the window image is %dx%d (%dx%d)" % (W, H, w, h))
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].reshape(h, w, 3).astype(float)  # row 0: bottom
    crops = {}
    for n, (x0, y0, x1, y1) in VIEWPORTS.items():
        c = px[int(y0 * h) + 2:int(y1 * h) - 2, int(x0 * w) + 2:int(x1 * w) - 2]
        crops[n] = c
        content = (np.abs(c - BACKGROUND).max(axis=2) > 12).mean()
        check(content > 0.05, "the %s viewport has content (%.0f %% of its pixels)" % (n, 100 * content))
    names = list(crops)
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            a, b = crops[names[i]], crops[names[j]]
            hh, ww = min(a.shape[0], b.shape[0]), min(a.shape[1], b.shape[1])
            diff = np.abs(a[:hh, :ww] - b[:hh, :ww]).mean()
            check(diff > 3, "the %s and %s viewports differ (mean %.1f)" % (names[i], names[j], diff))


with tempfile.TemporaryDirectory() as tmp:
    # The patches, as the viewer's coverage lists them (vtkTubeMapWallCoverage's UnseenPatches,
    # equal to tubemap coverage's list: test_wall_coverage_filter), at the second one.
    s, png = run(tmp, "patch2", ["--next-patch", "2"])
    patches = s["patches"]
    check(len(patches) >= 3, "the coverage finds unseen patches (%d)" % len(patches))
    areas = [p["area_mm2"] for p in patches]
    check(areas == sorted(areas, reverse=True) and min(areas) >= 10, "largest first, all >= 10 mm2: %s"
          % np.round(areas, 1).tolist())
    check(s["patch"] is not None and s["patch"]["index"] == 1, "--next-patch 2: at the second patch")
    p = patches[1]
    linked(s, "patch 2", p["position_3d"])
    check(dist(s["camera"]["position"], p["camera_position"]) < 1e-6, "patch 2: the camera is the patch's camera")
    check(dist(s["map_marker"][:2], p["map_xy"]) < 1.0, "patch 2: the map marker is at its map position (%.3f mm)"
          % dist(s["map_marker"][:2], p["map_xy"]))
    viewports(png)

    s, _ = run(tmp, "wrap", ["--next-patch", str(len(patches) + 1)])
    check(s["patch"]["index"] == 0, "--next-patch past the last wraps to the first")
    # The keys, as the interactor delivers them: n, n, p, p ends one before the first (wrapped).
    s, _ = run(tmp, "keys", ["--keys", "nnpp"])
    check(s["patch"]["index"] == len(patches) - 1, "keys n n p p: at the last patch (%d)" % s["patch"]["index"])
    linked(s, "keys", patches[-1]["position_3d"])

    # A map pick, at another patch's map position (a point inside the map) moved 2 mm.
    uv = np.asarray(patches[2]["map_xy"]) + [2.0, 0.0]
    s, png = run(tmp, "pickmap", ["--pick-map", "%.6f,%.6f" % tuple(uv)])
    check(s["picked_map_point"] is not None and dist(s["picked_map_point"], uv) < 1e-6, "the map pick is recorded")
    linked(s, "map pick", s["surface_point"])
    back = dist(s["map_marker"][:2], uv)
    check(back < 1.0, "map pick: the surface point maps back to the picked map point (%.2g mm)" % back)
    check(dist(s["surface_point"], patches[2]["position_3d"]) < 15,
          "map pick: the surface point is near the patch it was picked beside (%.1f mm)"
          % dist(s["surface_point"], patches[2]["position_3d"]))
    check(s["patch"] is None, "a pick leaves the patch list")

    # A 3D pick (a click in the endoluminal view or on a plane) at a wall point.
    wall = patches[0]["position_3d"]
    s, _ = run(tmp, "picksurface", ["--pick-surface", "%.6f,%.6f,%.6f" % tuple(wall)])
    linked(s, "3D pick", s["surface_point"])
    check(dist(s["surface_point"], wall) < 1.0, "3D pick: the surface point is the picked wall point (%.2g mm)"
          % dist(s["surface_point"], wall))
    check(dist(s["map_marker"][:2], s["picked_map_point"]) < 1.0,
          "3D pick: the map marker and the map point agree")
    check(dist(s["map_marker"][:2], patches[0]["map_xy"]) < 5.0,
          "3D pick: on the map at the patch's map position (%.2f mm)" % dist(s["map_marker"][:2], patches[0]["map_xy"]))

    # Clicks. On the map at patch 4's map position (the pixel from the map view's camera).
    mv = s["map_view"]
    x0, y0, x1, y1 = mv["viewport"]
    mm_per_px = 2 * mv["parallel_scale"] / ((y1 - y0) * H)
    target = patches[3]["map_xy"]
    px = [(x0 + x1) / 2 * W + (target[0] - mv["focal_point"][0]) / mm_per_px,
          (y0 + y1) / 2 * H + (target[1] - mv["focal_point"][1]) / mm_per_px]
    s, _ = run(tmp, "clickmap", ["--click", "%d,%d" % (round(px[0]), round(px[1]))])
    off = dist(s["picked_map_point"], target)
    check(off < 1.5 * mm_per_px, "a click on the map at patch 4: picked %.2f mm from it (a pixel: %.2f mm)"
          % (off, mm_per_px))
    linked(s, "map click", s["surface_point"])
    check(dist(s["map_marker"][:2], s["picked_map_point"]) < 1.0, "map click: the marker is at the click")
    for view in ("endoluminal", "coronal"):
        x0, y0, x1, y1 = VIEWPORTS[view]
        s, _ = run(tmp, "click" + view, ["--next-patch", "2", "--click",
                                         "%d,%d" % (round((x0 + x1) / 2 * W), round((y0 + y1) / 2 * H))])
        linked(s, view + " click", s["surface_point"])
        moved = dist(s["surface_point"], patches[1]["position_3d"])
        check(moved < 1.5, "a click at the centre of the %s view keeps the point (moved %.2f mm)" % (view, moved))

    # The real colon without a CT: no planes, the rest linked as on the phantom.
    colon = real_colon("the reading views are checked on the phantom only")
    if colon:
        state = os.path.join(tmp, "colon.json")
        res = subprocess.run([viewer, "--reading", "--mesh", colon[0], "--centerline", colon[1], "--next-patch", "1",
                              "--offscreen", os.path.join(tmp, "colon.png"), "--state", state, "--size", "600x400",
                              "--resolution", "256"], capture_output=True, text=True, timeout=300)
        check(res.returncode == 0, "real colon: the viewer runs (%s)" % res.stderr.strip()[-300:])
        s = json.load(open(state))
        p = s["patch"]
        check(p is not None and p["index"] == 0 and s["slices"] == [], "real colon: at the largest of %d patches, "
              "no CT planes" % p["count"])
        check(dist(s["camera"]["focal_point"], p["position_3d"]) < 1e-6 and
              dist(s["camera"]["position"], p["camera_position"]) < 1e-6, "real colon: the camera is the patch's")
        check(dist(s["map_marker"][:2], p["map_xy"]) < 1.0, "real colon: the map marker is at its map position")

    # Bad hooks: exit 2, one line naming the problem.
    for hooks, phrase, what in ((["--pick-map", "99999,99999"], "not on the map", "a map point off the map"),
                                (["--pick-map", "1;2"], "--pick-map needs 2 numbers", "a malformed map point"),
                                (["--next-patch", "1", "--no-coverage"], "no unseen patch", "--next-patch, no coverage"),
                                (["--click", "3,%d" % (H - 3)], "--click:", "a click beside the map")):
        code, lines = run(tmp, "bad", hooks, code=2)
        check(code == 2 and lines and lines[0].startswith("TubeMapViewer: error:") and phrase in lines[0],
              "%s: exit 2 naming '%s' (%d, %r)" % (what, phrase, code, lines[:1]))
    res = subprocess.run([viewer, "--pick-map", "0,0"], capture_output=True, text=True, timeout=60)
    check(res.returncode == 2 and "needs --reading" in res.stderr, "a hook without --reading: exit 2 (%r)"
          % res.stderr.strip()[:120])
print("OK: the reading views are linked (map, endoluminal, 3 CT planes, unseen patches)")
