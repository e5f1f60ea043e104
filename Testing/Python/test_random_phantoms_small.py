"""Random phantoms end to end, small (issue #9): the ctest version of
Testing/Sweeps/sweep_random_phantoms.py over 4 fixed seeds with different patient positions.
Each case (Testing/Sweeps/phantom_case.py; the seed draws position, slice tilt, 1-3 polyp
diameters in 4-10 mm and a CT spacing of 1.0-1.5 mm; coarse surface --rings 3 --ring-vertices 32)
runs `tubemap phantom` with and without polyps and `tubemap map --mesh --centerline --dicom` on
the polyp-free phantom, and must give: exit 0; report.json flipped_triangles,
skeleton_intersections and boundary_self_intersections 0 and every figure finite; every polyp
visible at its predicted place on the map rendered through the CT with polyps minus the one
without (phantom_case.judge_polyps: the above-noise pixels of each view of the polyp centred in
its geometric footprint, the pixels whose ray enters the polyp's dome, within 2 mm of its visible
part's centroid, >= 50 % of that part above the noise); no above-noise pixel outside every polyp's
reach. Negative control, every case: the same rule against the polyps moved +3 mm and -3 mm
along the centerline must fail. Seed 2 is also mapped with --threads 2 and its map.vtp points
must equal the --threads 1 map's bit for bit.
  seed 2: HFS, 1.7 deg, one 9.9 mm polyp (its rim reaches 11.3 mm from the centre)
  seed 7: FFP, no tilt, 4.8 + 6.2 mm, 1.13 mm voxels
  seed 12: HFDL, 7.9 deg, 4.5 + 9.9 + 6.0 mm
  seed 13: HFP, 1.5 deg, 5.6 + 6.6 + 9.2 mm: the 5.6 mm polyp on the inner side of a tight bend
           beside a fold, the 9.2 mm one seen at a grazing angle (the old centre-ray rule failed
           it by 4.1 px)
About 20 s per case on one free core.
"""
import os
import shutil
import sys
import tempfile
import time

from tubemap_testing import SKIP, finish

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sweeps"))
import phantom_case  # noqa: E402

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
CASES = [(2, 2), (7, None), (12, None), (13, None)]  # (seed, --threads value compared with --threads 1)

if not os.path.exists(TOOL):
    print("SKIP: %s not built" % TOOL)
    sys.exit(SKIP)

failures = []
tmp = tempfile.mkdtemp(prefix="tubemap-random-small-")
t0 = time.time()
try:
    positions = set()
    for seed, threads in CASES:
        r = phantom_case.run_case(TOOL, seed, os.path.join(tmp, "case_%d" % seed), threads_check=threads,
                                  control=True)
        p = r["params"]
        positions.add(p["position"])
        fg = r.get("figures", {})
        print("seed %d (%s, oblique %g, spacing %g, polyps %s): %.1f s; flips %s, skeleton %s, boundary %s "
              "intersections, shrink min %s, distortion mean %s max %s, min angle %s deg, polyp centroid offsets %s mm, "
              "coverages %s, stray pixels %s, control %s%s"
              % (seed, p["position"], p["oblique"], p["spacing"], p["polyps"], r["seconds"].get("case", 0),
                 fg.get("flipped_triangles"), fg.get("skeleton_intersections"),
                 fg.get("boundary_self_intersections"), fg.get("boundary_min_shrink_factor"),
                 fg.get("conformal_distortion_mean"), fg.get("conformal_distortion_max"),
                 fg.get("target_min_angle_deg"), [q.get("centroid_offset_mm") for q in r.get("polyps", [])],
                 [q.get("coverage") for q in r.get("polyps", [])], fg.get("stray_pixels"), r.get("control"),
                 ", threads 1 vs %d bitwise identical: %s" % (threads, r.get("threads_bitwise_identical"))
                 if threads else ""))
        if sorted(r.get("control", {})) != ["+3", "-3"]:
            r["failures"].append("the negative control did not run (%s)" % r.get("control"))
        if len(r.get("polyps", [])) != len(p["polyps"]):
            r["failures"].append("%d of %d polyps checked" % (len(r.get("polyps", [])), len(p["polyps"])))
        for f in r["failures"]:
            failures.append("seed %d: %s (reproduce: %s)" % (seed, f, r["reproducer"]))
        sys.stdout.flush()
    if len(positions) != len(CASES):
        failures.append("the cases should cover %d patient positions, got %s" % (len(CASES), sorted(positions)))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
print("total %.1f s" % (time.time() - t0))
finish(failures, "%d random phantoms: exit 0, zero flipped triangles, zero skeleton and boundary self-intersections, "
                 "every polyp visible in its predicted footprint, nothing above the noise level elsewhere, the rule fails "
                 "for polyps moved +-3 mm, --threads 1 and 2 bitwise identical" % len(CASES))
