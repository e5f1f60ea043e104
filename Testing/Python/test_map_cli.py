"""tubemap phantom + tubemap map end to end: every output is written, the report holds the
figures the method promises (lengths kept, zero skeleton and boundary intersections, map far
more compact than the straight strip), the map mesh carries the arrays the renderers need, and
bad input gives one line on stderr with the documented exit code."""
import json
import os
import subprocess
import tempfile

import vtk
from tubemap_testing import check

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    res = subprocess.run([tool, "phantom", "--out", ph, "--rings", "4", "--ring-vertices", "32",
                          "--spacing", "1.5", "--quiet"], capture_output=True, text=True)
    check(res.returncode == 0, "phantom written (%s)" % res.stderr.strip())
    def phantom_map(out, *options):
        """tubemap map of the phantom written above into `out`."""
        return subprocess.run([tool, "map", "--mesh", os.path.join(ph, "surface.vtp"),
                               "--centerline", os.path.join(ph, "centerline.vtp"),
                               "--dicom", os.path.join(ph, "dicom"), "--out", out, "--quiet"]
                              + list(options), capture_output=True, text=True)

    out = os.path.join(tmp, "map")
    res = phantom_map(out, "--resolution", "512", "--stage-memory")
    check(res.returncode == 0, "tubemap map runs (%s)" % res.stderr.strip())
    names = sorted(os.listdir(out))
    check(names == ["map.png", "map.vtp", "report.json", "skeleton.png", "straight.png"],
          "all outputs written, no temporary left: %s" % names)
    rep = json.load(open(os.path.join(out, "report.json")))
    for key in ("input", "repair", "stages", "skeleton_length_3d", "skeleton_length_2d",
                "skeleton_intersections", "boundary_self_intersections", "flipped_triangles",
                "conformal_distortion_mean", "conformal_distortion_max", "modulus_surface",
                "modulus_target", "map_aspect", "straight_aspect"):
        check(key in rep, "report.json has %s" % key)
    check(rep["input"]["genus"] == 0, "input genus 0 reported")
    # Resident memory per stage, keyed like the seconds; measured where Linux lets the process
    # reset its peak-RSS mark (-1 elsewhere).
    for key in ("stage_start_mib", "stage_peak_mib"):
        check(sorted(rep.get(key, {})) == sorted(rep["stages"]), "report.json has %s per stage" % key)
    if os.access("/proc/self/clear_refs", os.W_OK):
        start, peak = rep["stage_start_mib"], rep["stage_peak_mib"]
        check(all(start[s] > 0 and peak[s] >= start[s] for s in rep["stages"]),
              "every stage's resident memory is known, peak >= start: %s"
              % {s: (start[s], peak[s]) for s in rep["stages"]})
        check(rep["peak_rss_mib"] >= max(peak.values()), "the process peak (%.1f MiB) bounds the stages'"
              % rep["peak_rss_mib"])
    else:
        print("note: /proc/self/clear_refs not writable here; per-stage memory not checked")
    check(abs(rep["skeleton_length_2d"] - rep["skeleton_length_3d"]) < 1e-6 * rep["skeleton_length_3d"],
          "2D skeleton keeps the 3D length (%.6f vs %.6f)" % (rep["skeleton_length_2d"], rep["skeleton_length_3d"]))
    check(rep["skeleton_intersections"] == 0, "no skeleton self-intersection")
    check(rep["boundary_self_intersections"] == 0, "the boundary polygon is simple")
    check(rep["map_aspect"] < 0.25 * rep["straight_aspect"],
          "the map is far squarer than the straight strip (%.2f vs %.2f)" % (rep["map_aspect"], rep["straight_aspect"]))
    check(0 < rep["modulus_surface"] < 1 and 0 < rep["modulus_target"] < 1, "both conformal moduli in (0, 1)")
    faces = rep["input"]["faces"]
    check(rep["flipped_triangles"] == 0, "no flipped triangle in the map (%d of %d)" % (rep["flipped_triangles"], faces))
    check(rep["boundary_min_shrink_factor"] > 0.5,
          "the ribbon keeps its radius (min shrink %.3f)" % rep["boundary_min_shrink_factor"])
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out, "map.vtp"))
    r.Update()
    m = r.GetOutput()
    for name in ("Position3D", "CameraPosition", "SkeletonParameter", "SideLabel", "OriginalVertexId"):
        check(m.GetPointData().GetArray(name) is not None, "map.vtp has point array %s" % name)
    check(m.GetCellData().GetArray("ConformalDistortion") is not None, "map.vtp has ConformalDistortion")
    zmax = max(abs(m.GetPoint(i)[2]) for i in range(0, m.GetNumberOfPoints(), 37))
    check(zmax == 0.0, "the map lies in z = 0")
    png = vtk.vtkPNGReader()
    png.SetFileName(os.path.join(out, "map.png"))
    png.Update()
    img = png.GetOutput()
    dims = img.GetDimensions()
    check(max(dims[0], dims[1]) == 512, "map.png has the asked resolution along its longer side (%s)" % (dims,))
    alpha = img.GetPointData().GetScalars()
    inside = sum(1 for i in range(0, alpha.GetNumberOfTuples(), 11) if alpha.GetComponent(i, 3) > 0)
    check(inside > 0.05 * alpha.GetNumberOfTuples() / 11, "map.png shows the map (%d sampled pixels)" % inside)

    # Bad input: one line on stderr, documented exit codes.
    for argv, code, what in (([ "map", "--out", out], 2, "missing --mesh"),
                             (["map", "--mesh", "/nonexistent.vtp", "--centerline", "/nonexistent.vtp", "--out", out], 3, "missing files"),
                             (["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline", os.path.join(ph, "surface.vtp"), "--out", out], 1, "a surface given as centerline")):
        res = subprocess.run([tool] + argv + ["--quiet"], capture_output=True, text=True)
        lines = [l for l in res.stderr.splitlines() if l.strip()]
        check(res.returncode == code and len(lines) == 1 and lines[0].startswith("tubemap: error:"),
              "%s: exit %d and one line (%r)" % (what, res.returncode, res.stderr.strip()[:200]))

    # --solver: the report names the solver the flows used ("default" resolved: CHOLMOD where
    # this build has it); another solver gives the same map to the solvers' tolerance, but not
    # bit for bit (round-off of another factorization), which shows the option reached the flows.
    # An unknown name is a usage error naming the available ones.
    helped = subprocess.run([tool, "help", "map"], capture_output=True, text=True).stdout
    has_cholmod = "cholmod" in helped
    check(rep.get("solver") == ("cholmod" if has_cholmod else "ldlt"),
          "report.json names the default's solver (%r)" % rep.get("solver"))
    solved = os.path.join(tmp, "map_ldlt")
    res = phantom_map(solved, "--no-render", "--solver", "ldlt")
    check(res.returncode == 0, "tubemap map --solver ldlt runs (%s)" % res.stderr.strip())
    plain = json.load(open(os.path.join(solved, "report.json")))
    check(plain.get("solver") == "ldlt", "report.json names the solver asked for (%r)" % plain.get("solver"))
    # Without --stage-memory the kernel's peak mark is left alone: stage peaks unknown (-1), the
    # process peak known.
    check(all(v == -1 for v in plain["stage_peak_mib"].values()) and plain["peak_rss_mib"] > 0,
          "without --stage-memory: stage peaks -1, process peak %.1f MiB" % plain["peak_rss_mib"])

    def map_points(path):
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        p = r.GetOutput().GetPoints()
        return [p.GetPoint(i) for i in range(p.GetNumberOfPoints())]

    a, b = map_points(os.path.join(out, "map.vtp")), map_points(os.path.join(solved, "map.vtp"))
    extent = max(max(q[k] for q in a) - min(q[k] for q in a) for k in (0, 1))
    worst = max(max(abs(p[k] - q[k]) for k in (0, 1)) for p, q in zip(a, b)) if len(a) == len(b) else None
    check(worst is not None and worst < 1e-6 * extent,
          "--solver ldlt gives the default's map (largest difference %s of the extent %.1f mm)"
          % (None if worst is None else "%.2g" % (worst / extent), extent))
    if has_cholmod:
        check(worst > 0.0, "--solver ldlt is not bit-identical to the default (CHOLMOD): the option "
              "reaches the flows")
    res = phantom_map(solved, "--solver", "bogus")
    check(res.returncode == 2 and "ldlt" in res.stderr and "bogus" in res.stderr,
          "--solver bogus: exit 2 naming the solvers (%r)" % res.stderr.strip()[:200])

    # --refine-edges: 0 turns the long-edge bisection off (the report counts no split edge);
    # between 0 and 1 x the median edge it is a usage error.
    plain = os.path.join(tmp, "no-refine")
    res = phantom_map(plain, "--refine-edges", "0", "--no-render")
    with open(os.path.join(plain, "report.json")) as f:
        split = json.load(f)["repair"].get("long_edges_split")
    check(res.returncode == 0 and split == 0, "--refine-edges 0: exit %d, %s edges split" % (res.returncode, split))
    res = phantom_map(os.path.join(tmp, "bad-refine"), "--refine-edges", "0.5")
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 2 and len(lines) == 1 and "--refine-edges" in lines[0]
          and not os.path.exists(os.path.join(tmp, "bad-refine")),
          "--refine-edges 0.5: exit 2, one line naming the option, nothing written (%d, %r)"
          % (res.returncode, lines))
