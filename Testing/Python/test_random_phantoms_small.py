"""Random phantoms end to end, small (issue #9): the ctest version of
Testing/Sweeps/sweep_random_phantoms.py over 3 fixed seeds with different patient positions.
Each case (Testing/Sweeps/phantom_case.py; the seed draws position, slice tilt, 1-3 polyp
diameters in 4-10 mm and a CT spacing of 1.0-1.5 mm; coarse surface --rings 3 --ring-vertices 32)
runs `tubemap phantom` with and without polyps and `tubemap map --mesh --centerline --dicom` on
the polyp-free phantom, and must give: exit 0; report.json flipped_triangles,
skeleton_intersections and boundary_self_intersections 0 and every figure finite; every polyp
visible on the map rendered through the CT with polyps minus the one without, its difference
centred within 3 px of the pixel whose ray passes through its centre (vtkTubeMapMapNavigation);
no difference above the noise level away from the polyps. Seed 2 is also mapped with --threads 2
and its map.vtp points must equal the --threads 1 map's bit for bit.
  seed 2: HFS, 1.7 deg, one 9.9 mm polyp (its rim reaches 11.3 mm from the centre, beyond the
          diameter + 1 mm footprint: the connected-blob rule of phantom_case.py)
  seed 7: FFP, no tilt, 4.8 + 6.2 mm, 1.13 mm voxels
  seed 12: HFDL, 7.9 deg, 4.5 + 9.9 + 6.0 mm
(Seeds that fail today, e.g. 8 and 13 with a polyp centred 3.0 / 4.1 px from its predicted pixel,
are in the sweep's report, Testing/Sweeps/README.md, not here: this test guards what works.)
About 15 s per case on one free core.
"""
import os
import shutil
import sys
import tempfile
import time

from tubemap_testing import SKIP

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sweeps"))
import phantom_case  # noqa: E402

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
CASES = [(2, 2), (7, None), (12, None)]  # (seed, --threads value compared with --threads 1)

if not os.path.exists(TOOL):
    print("SKIP: %s not built" % TOOL)
    sys.exit(SKIP)

failures = []
tmp = tempfile.mkdtemp(prefix="tubemap-random-small-")
t0 = time.time()
try:
    positions = set()
    for seed, threads in CASES:
        r = phantom_case.run_case(TOOL, seed, os.path.join(tmp, "case_%d" % seed), threads_check=threads)
        p = r["params"]
        positions.add(p["position"])
        fg = r.get("figures", {})
        print("seed %d (%s, oblique %g, spacing %g, polyps %s): %.1f s; flips %s, skeleton %s, boundary %s "
              "intersections, shrink min %s, distortion mean %s max %s, min angle %s deg, polyp offsets %s px, "
              "stray pixels %s%s"
              % (seed, p["position"], p["oblique"], p["spacing"], p["polyps"], r["seconds"].get("case", 0),
                 fg.get("flipped_triangles"), fg.get("skeleton_intersections"),
                 fg.get("boundary_self_intersections"), fg.get("boundary_min_shrink_factor"),
                 fg.get("conformal_distortion_mean"), fg.get("conformal_distortion_max"),
                 fg.get("target_min_angle_deg"), [q.get("offset_px") for q in r.get("polyps", [])],
                 fg.get("stray_pixels"),
                 ", threads 1 vs %d bitwise identical: %s" % (threads, r.get("threads_bitwise_identical"))
                 if threads else ""))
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
for f in failures:
    print("FAIL: " + f)
if failures:
    sys.exit(1)
print("ok: %d random phantoms: exit 0, zero flipped triangles, zero skeleton and boundary self-intersections, "
      "every polyp centred within 3 px of its predicted pixel, nothing above the noise level elsewhere, "
      "--threads 1 and 2 bitwise identical" % len(CASES))
