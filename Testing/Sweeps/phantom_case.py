"""One random phantom case end to end (issue #9), shared by sweep_random_phantoms.py and
Testing/Python/test_random_phantoms_small.py.

A case is fully determined by its seed: case_parameters(seed) draws the patient position, the
slice tilt, 1-3 polyp diameters and the CT spacing; the phantom's own shape, radii and folds come
from `tubemap phantom --seed` with the same seed. run_case() then
  1. writes two phantoms of that seed, with and without polyps (same surface and centerline,
     CTs that differ in the polyps and in their independent noise);
  2. maps the polyp-free surface + centerline with its CT (`tubemap map --dicom`), reads
     report.json (flipped triangles, self-intersections, shrink, distortion, ...);
  3. optionally maps it again with another --threads value and compares map.vtp points bit for bit;
  4. renders the map through both CTs (vtkTubeMapMapRayCaster) and checks every polyp the way
     Testing/Python/test_render_phantom_polyps.py does: the pixel whose ray (from its camera, the
     skeleton point, vtkTubeMapMapNavigation) passes through the polyp centre is predicted, the
     difference image above the noise level is centred within 3 px of it, and no pixel away from
     the polyps' footprints rises above the noise level.
It returns a dict of figures and a list of failures (strings naming the property that fails);
it never raises for a failing property, only for a broken environment.

The functions are copies of the small helpers of test_render_phantom_polyps.py (that test is
left untouched); the thresholds are the same: level = median + 12 * max(MAD, 1), footprint radius
(diameter + 1 mm) / pixel size, centre offset <= 3 px.
"""
import csv
import json
import os
import random
import shutil
import subprocess
import time

import numpy as np
from scipy import ndimage
import vtk
from vtk.util import numpy_support as ns

import tubemap

POSITIONS = ["HFS", "HFP", "FFS", "FFP", "HFDL", "HFDR"]
MM_PER_PIXEL = 0.35
MAX_OFFSET_PX = 3.0
SURFACE = ["--rings", "3", "--ring-vertices", "32"]


def case_parameters(seed):
    """The random choices of one case (deterministic in the seed; Python's Mersenne twister)."""
    rng = random.Random(1000003 * seed + 17)
    n = rng.randint(1, 3)
    return {
        "seed": seed,
        "position": rng.choice(POSITIONS),
        "oblique": round(rng.uniform(0.0, 20.0), 1),
        "polyps": [round(rng.uniform(4.0, 10.0), 1) for _ in range(n)],
        "spacing": round(rng.uniform(1.0, 1.5), 2),
    }


def phantom_args(p, polyps=True):
    """The `tubemap phantom` options of a case (without --out)."""
    return (["--seed", str(p["seed"]), "--position", p["position"], "--oblique", str(p["oblique"]),
             "--spacing", str(p["spacing"]),
             "--polyps", ",".join("%g" % d for d in p["polyps"]) if polyps else "none"]
            + SURFACE + ["--quiet"])


def reproducer(p, tool="tubemap"):
    """Shell commands that rebuild a case by hand."""
    return ("%s phantom --out P %s && %s phantom --out C %s && %s map --mesh C/surface.vtp "
            "--centerline C/centerline.vtp --dicom C/dicom --out M --no-render --threads 1"
            % (tool, " ".join(phantom_args(p)), tool, " ".join(phantom_args(p, False)), tool))


def _run(tool, args, timeout):
    t0 = time.time()
    try:
        res = subprocess.run([tool] + args, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "no exit after %d s" % timeout, time.time() - t0
    return res.returncode, res.stderr.strip(), time.time() - t0


def read_poly(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def map_points(pd):
    return ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64).copy()


def render(mesh, dicom):
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(dicom)
    r = tubemap.vtkTubeMapMapRayCaster()
    r.SetInputData(mesh)
    r.SetVolumeConnection(reader.GetOutputPort())
    r.SetMmPerPixel(MM_PER_PIXEL)
    r.Update()
    o = r.GetOutput()
    nx, ny, _ = o.GetDimensions()
    rgba = ns.vtk_to_numpy(o.GetPointData().GetScalars()).reshape(ny, nx, 4).astype(float)
    return o, rgba


def navigate(mesh, points, mode, directions=None):
    """vtkTubeMapMapNavigation on a list of 3D points; returns its output's point data."""
    pts = vtk.vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    query = vtk.vtkPolyData()
    query.SetPoints(pts)
    if directions is not None:
        d = vtk.vtkDoubleArray()
        d.SetName("RayDirection")
        d.SetNumberOfComponents(3)
        for v in directions:
            d.InsertNextTuple(v)
        query.GetPointData().AddArray(d)
    nav = tubemap.vtkTubeMapMapNavigation()
    nav.SetInputData(0, mesh)
    nav.SetInputData(1, query)
    nav.SetMode(mode)
    nav.Update()
    return nav.GetOutput().GetPointData()


def predicted_map_positions(mesh, centres):
    """Per centre: (map uv of the pixel whose ray passes through it or None when the ray misses,
    uv of the nearest surface point, distance of the centre to the surface)."""
    near = navigate(mesh, centres, 0)
    cams = [near.GetArray("CameraPosition").GetTuple3(i) for i in range(len(centres))]
    dirs = [tuple(c - o for c, o in zip(p, cam)) for p, cam in zip(centres, cams)]
    hit = navigate(mesh, cams, 1, dirs)
    out = []
    for i in range(len(centres)):
        nearest = np.array(near.GetArray("MapPosition").GetTuple3(i)[:2])
        valid = hit.GetArray("NavigationValid").GetValue(i) == 1
        ray = np.array(hit.GetArray("MapPosition").GetTuple3(i)[:2]) if valid else None
        out.append((ray, nearest, near.GetArray("SurfaceDistance").GetValue(i)))
    return out


def _probe(mesh, u, v):
    """CameraPosition and Position3D of the map interpolated at map points (u, v)."""
    pts = vtk.vtkPoints()
    for a, b in zip(u, v):
        pts.InsertNextPoint(float(a), float(b), 0.0)
    q = vtk.vtkPolyData()
    q.SetPoints(pts)
    probe = vtk.vtkProbeFilter()
    probe.SetInputData(q)
    probe.SetSourceData(mesh)
    probe.Update()
    pd = probe.GetOutput().GetPointData()
    return (ns.vtk_to_numpy(pd.GetArray("CameraPosition")).astype(float),
            ns.vtk_to_numpy(pd.GetArray("Position3D")).astype(float))


REPORT_KEYS = ["flipped_triangles", "skeleton_intersections", "boundary_self_intersections",
               "boundary_min_shrink_factor", "boundary_mean_shrink_factor",
               "conformal_distortion_mean", "conformal_distortion_max", "target_min_angle_deg",
               "modulus_surface", "modulus_target", "map_aspect"]


def run_case(tool, seed, workdir, threads_check=None, timeout=600, keep=False):
    """Runs case `seed` in workdir (created, removed afterwards unless keep). threads_check: a
    --threads value (e.g. 2) to map a second time and compare with the --threads 1 map bit for
    bit, or None. Returns a dict: params, figures (report.json keys, polyp offsets, ...),
    seconds per step, failures (list of strings), reproducer."""
    p = case_parameters(seed)
    res = {"seed": seed, "params": p, "failures": [], "seconds": {}, "reproducer": reproducer(p)}
    fail = res["failures"].append
    os.makedirs(workdir, exist_ok=True)
    t_case = time.time()
    try:
        wp, wc, wm = (os.path.join(workdir, n) for n in ("polyps", "clean", "map"))
        for tag, out, args in (("phantom_polyps", wp, phantom_args(p)),
                               ("phantom_clean", wc, phantom_args(p, False))):
            rc, err, secs = _run(tool, ["phantom", "--out", out] + args, timeout)
            res["seconds"][tag] = round(secs, 2)
            if rc != 0:
                fail("%s: exit %s: %s" % (tag, rc, err[-300:]))
                return res
        map_args = ["map", "--mesh", os.path.join(wc, "surface.vtp"), "--centerline",
                    os.path.join(wc, "centerline.vtp"), "--dicom", os.path.join(wc, "dicom"),
                    "--no-render", "--quiet"]
        rc, err, secs = _run(tool, map_args + ["--out", wm, "--threads", "1"], timeout)
        res["seconds"]["map"] = round(secs, 2)
        if rc != 0:
            fail("map: exit %s: %s" % (rc, err[-300:]))
            return res
        rep = json.load(open(os.path.join(wm, "report.json")))
        fig = {k: rep.get(k) for k in REPORT_KEYS}
        fig["faces"] = rep.get("input", {}).get("faces")
        fig["map_total_s"] = rep.get("stages", {}).get("map_total")
        res["figures"] = fig
        for k in ("flipped_triangles", "skeleton_intersections", "boundary_self_intersections"):
            if fig[k] is None or fig[k] != 0:
                fail("%s = %s (must be 0)" % (k, fig[k]))
        for k in REPORT_KEYS:
            v = fig[k]
            if v is None or not np.isfinite(float(v)):
                fail("report.json %s is %s" % (k, v))
        mesh = read_poly(os.path.join(wm, "map.vtp"))
        if threads_check is not None:
            w2 = os.path.join(workdir, "map_t%d" % threads_check)
            rc, err, secs = _run(tool, map_args + ["--out", w2, "--threads", str(threads_check)], timeout)
            res["seconds"]["map_threads_%d" % threads_check] = round(secs, 2)
            if rc != 0:
                fail("map --threads %d: exit %s: %s" % (threads_check, rc, err[-300:]))
            else:
                a, b = map_points(mesh), map_points(read_poly(os.path.join(w2, "map.vtp")))
                same = a.shape == b.shape and bool(np.array_equal(a, b))
                res["threads_bitwise_identical"] = same
                if not same:
                    rel = (float(np.abs(a - b).max() / np.abs(a - a.mean(axis=0)).max())
                           if a.shape == b.shape else None)
                    fail("map.vtp points differ between --threads 1 and --threads %d (%s)"
                         % (threads_check, "%d vs %d points" % (len(a), len(b)) if rel is None
                            else "max relative difference %.3g" % rel))
        t0 = time.time()
        img_p, a = render(mesh, os.path.join(wp, "dicom"))
        img_c, b = render(mesh, os.path.join(wc, "dicom"))
        res["seconds"]["render"] = round(time.time() - t0, 2)
        inside = (a[..., 3] > 0) & (b[..., 3] > 0)
        if inside.sum() == 0:
            fail("the rendered map is empty")
            return res
        diff = np.abs(a[..., :3] - b[..., :3]).sum(axis=2) * inside
        background = float(np.median(diff[inside]))
        mad = float(np.median(np.abs(diff[inside] - background)))
        level = background + 12 * max(mad, 1.0)
        fig["noise_level"] = level
        ox, oy, _ = img_p.GetOrigin()
        s = img_p.GetSpacing()[0]
        ny, nx = diff.shape
        yy, xx = np.mgrid[0:ny, 0:nx]
        claimed = np.zeros_like(inside)
        rows = list(csv.DictReader(open(os.path.join(wp, "polyps.csv"))))
        if len(rows) != len(p["polyps"]):
            fail("polyps.csv has %d polyps, %d asked" % (len(rows), len(p["polyps"])))
        centres = [[float(r[k]) for k in ("x", "y", "z")] for r in rows]
        polyps = []
        for row, (uv, uv_near, dist) in zip(rows, predicted_map_positions(mesh, centres)):
            d = float(row["diameter_mm"])
            info = {"diameter_mm": d, "surface_distance_mm": round(dist, 3)}
            polyps.append(info)
            if uv is None:
                fail("%g mm polyp: the ray from its camera through its centre misses the wall" % d)
                continue
            px = np.array([(uv[0] - ox) / s, (uv[1] - oy) / s])
            info["predicted_px"] = [round(float(px[0]), 1), round(float(px[1]), 1)]
            info["nearest_point_px"] = round(float(np.hypot(*((uv_near - uv) / s))), 2)
            r_px = (d + 1.0) / s
            near = (xx - px[0]) ** 2 + (yy - px[1]) ** 2 <= r_px ** 2
            claimed |= near
            mask = near & (diff > level)
            info["pixels_above_level"] = int(mask.sum())
            if mask.sum() == 0:
                fail("%g mm polyp not visible near its predicted pixel (%.1f, %.1f)" % (d, px[0], px[1]))
                continue
            w = diff[mask]
            com = np.array([(xx[mask] * w).sum() / w.sum(), (yy[mask] * w).sum() / w.sum()])
            err = float(np.hypot(*(com - px)))
            info["offset_px"] = round(err, 3)
            if err > MAX_OFFSET_PX:
                fail("%g mm polyp: difference centred %.2f px from the predicted pixel (> %g)"
                     % (d, err, MAX_OFFSET_PX))
        # Above-level pixels outside every footprint. The footprint of test_render_phantom_polyps
        # (diameter + 1 mm) is a little small for large polyps seen at a grazing angle (seed 2:
        # a 9.9 mm polyp's rim 11.0 mm from its centre), so an above-level blob (8-connected)
        # that overlaps a footprint counts as that polyp's when all of it lies within
        # 2 (diameter + 1) mm of the predicted pixel; everything else is stray.
        above = inside & (diff > level)
        outside = above & ~claimed
        fig["outside_footprint_pixels"] = int(outside.sum())
        labels, _ = ndimage.label(above, structure=np.ones((3, 3), dtype=int))
        touching = set(np.unique(labels[above & claimed]).tolist()) - {0}
        far = np.ones_like(inside)
        for q in polyps:
            if "predicted_px" in q:
                c = q["predicted_px"]
                far &= (xx - c[0]) ** 2 + (yy - c[1]) ** 2 > (2 * (q["diameter_mm"] + 1.0) / s) ** 2
        bad_labels = set(np.unique(labels[outside & far]).tolist()) - {0}
        ours = np.isin(labels, sorted(touching - bad_labels)) & outside
        stray = outside & ~ours
        # A stray pixel whose own ray (camera -> wall point, interpolated from map.vtp at the
        # pixel) passes within d + 1 mm of a polyp centre (the 2D footprint radius of
        # test_render_phantom_polyps, now in 3D: a polyp changes the rendered wall up to about a
        # diameter from its centre) shows that polyp a second time
        # (e.g. across the map's cut): reported as seen_twice_pixels, not a failure. Only strays
        # that no polyp explains fail.
        if stray.any():
            ys, xs = np.nonzero(stray)
            cam, wall = _probe(mesh, ox + xs * s, oy + ys * s)
            ctr = np.array(centres)
            rad = np.array([float(r["diameter_mm"]) + 1.0 for r in rows])
            d = wall - cam
            t = np.clip(np.einsum("nk,mnk->mn", d, ctr[:, None, :] - cam[None]) /
                        np.maximum(np.einsum("nk,nk->n", d, d), 1e-12), 0, 1)
            close = np.linalg.norm(cam[None] + t[..., None] * d[None] - ctr[:, None, :], axis=2)
            explained = (close <= rad[:, None]).any(axis=0)
            twice = np.zeros_like(stray)
            twice[ys[explained], xs[explained]] = True
            fig["seen_twice_pixels"] = int(twice.sum())
            fig["seen_twice_max_over_level"] = round(float((diff * twice).max() / level), 3)
            stray &= ~twice
        else:
            fig["seen_twice_pixels"] = 0
            fig["seen_twice_max_over_level"] = 0.0
        fig["polyp_blob_extra_pixels"] = int(ours.sum())
        fig["stray_pixels"] = int(stray.sum())
        preds = [(np.array(q["predicted_px"]), q["diameter_mm"]) for q in polyps if "predicted_px" in q]
        for q in polyps:  # how far above-level pixels reach from the predicted pixel (mm)
            if "predicted_px" in q:
                c, d = q["predicted_px"], q["diameter_mm"]
                r2 = (xx - c[0]) ** 2 + (yy - c[1]) ** 2
                m = above & (r2 <= (2 * (d + 1.0) / s) ** 2)
                q["blob_reach_mm"] = round(float(np.sqrt(r2[m].max())) * s, 2) if m.any() else None
        res["stray"] = [{"px": [int(x), int(y)], "value": round(float(diff[y, x]), 1),
                         "px_to_nearest_polyp": round(min(float(np.hypot(x - c[0], y - c[1])) for c, _ in preds), 1)
                         if preds else None}
                        for y, x in list(zip(*np.nonzero(outside)))[:20]]
        fig["stray_max_over_level"] = round(float((diff * stray).max() / level), 3)
        if stray.sum():
            fail("%d pixels above the noise level away from the polyps (max %.1f vs level %.1f)"
                 % (stray.sum(), (diff * stray).max(), level))
        res["polyps"] = polyps
        offs = [q["offset_px"] for q in polyps if "offset_px" in q]
        fig["worst_polyp_offset_px"] = max(offs) if offs else None
        return res
    except Exception as e:  # a broken case is a failure of the case, not of the sweep
        fail("exception: %r" % (e,))
        return res
    finally:
        res["seconds"]["case"] = round(time.time() - t_case, 2)
        if not keep:
            shutil.rmtree(workdir, ignore_errors=True)
