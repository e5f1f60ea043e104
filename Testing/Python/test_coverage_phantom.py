"""Issue 23, item 3, on the default phantom (`tubemap phantom`, then `tubemap map`): both
directions together cover more than either alone, coverage grows with the field of view, and
every unseen patch is really unseen: an independent brute-force ray test (numpy, every wall
triangle, no BVH) from every camera of both paths that has a sample of the patch in view
(within the view distance, inside the cone, facing it) finds a triangle in between."""
import json
import os
import shutil
import tempfile

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_reading_testing import camera_path, phantom_map, tubemap
from tubemap_testing import finish, read_polydata

VIEW = 60.0  # coverage's default --view-distance
tmp = tempfile.mkdtemp(prefix="tubemap-coverage-phantom-")
failures = []


def blocked(origin, targets, v0, e1, e2, skip):
    """For each target: does a triangle other than skip[i] cross the open segment origin ->
    target (parameter in (1e-7, 1 - 1e-7))? Moller-Trumbore over every triangle at once."""
    out = []
    for q, s in zip(targets, skip):
        d = q - origin
        p = np.cross(d, e2)
        det = (e1 * p).sum(1)
        ok = np.abs(det) > 1e-300
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        t0 = origin - v0
        u = (t0 * p).sum(1) * inv
        qq = np.cross(t0, e1)
        v = (qq @ d) * inv
        t = (e2 * qq).sum(1) * inv
        hit = ok & (u >= 0) & (u <= 1) & (v >= 0) & (u + v <= 1) & (t > 1e-7) & (t < 1 - 1e-7)
        hit[s] = False
        out.append(bool(hit.any()))
    return np.array(out)


def brute_force(out, j, failures):
    """Checks the patches of coverage.json `j` (run folder `out`); returns (samples, rays)."""
    wall = read_polydata(os.path.join(out, "coverage.vtp"))
    pts = vtk_to_numpy(wall.GetPoints().GetData()).astype(np.float64)
    tri = vtk_to_numpy(wall.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    v0, e1, e2 = pts[tri[:, 0]], pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]]
    cen = v0 + (e1 + e2) / 3
    nrm = np.cross(e1, e2)
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1), 1e-300)[:, None]
    cams = [camera_path(os.path.join(out, n + ".vtp")) for n in ("antegrade", "retrograde")]
    allpos = np.vstack([c[0] for c in cams])
    alldir = np.vstack([c[1] for c in cams])
    cosh = np.cos(np.radians(np.concatenate([c[3] for c in cams]) / 2))
    # Orientation, decided here on its own: most wall area faces its nearest camera.
    near = np.array([np.argmin(np.linalg.norm(allpos - c, axis=1)) for c in cen[::50]])
    area = 0.5 * np.linalg.norm(np.cross(e1, e2), axis=1)
    s = np.sign(((allpos[near] - cen[::50]) * nrm[::50]).sum(1))
    if (s * area[::50]).sum() < 0:
        nrm = -nrm
    pid = vtk_to_numpy(wall.GetCellData().GetArray("UnseenPatchId")).astype(int)
    checked = rays = inview_samples = 0
    for k, p in enumerate(j["unseen_patches"]):
        faces = np.nonzero(pid == k)[0]
        sample = faces[np.linspace(0, len(faces) - 1, min(len(faces), 8)).astype(int)]
        for f in sample:
            v = cen[f] - allpos
            dist = np.linalg.norm(v, axis=1)
            inview = (dist <= VIEW) & ((v * nrm[f]).sum(1) < 0) & ((v * alldir).sum(1) >= dist * cosh)
            inview_samples += 1 if inview.any() else 0
            for c in np.nonzero(inview)[0]:
                rays += 1
                if not blocked(allpos[c], [cen[f]], v0, e1, e2, [f])[0]:
                    failures.append("fov %s: patch %d face %d is visible from camera %d (%.1f mm away)"
                                    % (j["fov_deg"], k, f, c, dist[c]))
            checked += 1
        # Its camera has a line of sight to it.
        cam = p["camera"]
        if cam["line_of_sight"]:
            fpos = np.argmin(np.linalg.norm(cen[faces] - np.array(p["position_3d"]), axis=1))
            if blocked(np.array(cam["position"]), [np.array(p["position_3d"])], v0, e1, e2, [faces[fpos]])[0]:
                failures.append("fov %s: patch %d: its camera's line of sight is blocked" % (j["fov_deg"], k))
    print("brute force, fov %s: %d samples of %d patches (%d in view of some camera, hidden by "
          "occlusion), %d in-view camera rays, each against %d triangles"
          % (j["fov_deg"], checked, len(j["unseen_patches"]), inview_samples, rays, len(tri)))
    return checked, rays


try:
    ph, mapdir = phantom_map(tmp)
    results = {}
    for fov in (60, 90, 120):
        out = os.path.join(tmp, "cov%d" % fov)
        rc, lines, secs = tubemap(["coverage", "--map", mapdir, "--out", out, "--fov", str(fov),
                                   "--min-patch", "5", "--quiet"])
        if rc != 0:
            raise SystemExit(finish(["coverage --fov %d: exit %d %r" % (fov, rc, lines)], ""))
        results[fov] = json.load(open(os.path.join(out, "coverage.json")))
        j = results[fov]
        print("fov %3d: antegrade %.4f retrograde %.4f both %.4f, %d patches >= 5 mm2, %.2f s"
              % (fov, j["coverage_antegrade"], j["coverage_retrograde"], j["coverage_both"],
                 len(j["unseen_patches"]), j["seconds"]))
        if not j["coverage_both"] > max(j["coverage_antegrade"], j["coverage_retrograde"]):
            failures.append("fov %d: both %.4f not above antegrade %.4f and retrograde %.4f"
                            % (fov, j["coverage_both"], j["coverage_antegrade"], j["coverage_retrograde"]))
    for key in ("coverage_antegrade", "coverage_retrograde", "coverage_both"):
        seq = [results[f][key] for f in (60, 90, 120)]
        if not seq[0] < seq[1] < seq[2]:
            failures.append("%s does not grow with the field of view: %s" % (key, seq))

    # Brute force at 60 and 90 degrees (at 120 there may be no patch of 5 mm2 left).
    checked = rays = 0
    for fov in (60, 90):
        c_, r_ = brute_force(os.path.join(tmp, "cov%d" % fov), results[fov], failures)
        checked += c_
        rays += r_
    if checked == 0:
        failures.append("no unseen patch to check")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
finish(failures, "phantom coverage: both > either, grows with the field of view, unseen patches really unseen")
