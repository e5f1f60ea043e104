"""`mpiexec -n 3 tubemap batch` (issue 19): a manifest of six studies (coarse phantoms of five
seeds and four patient positions, four with their CT, and one broken study with a garbage mesh)
is shared by the three ranks: every study is started exactly once (one "rank R starts study ID"
line each, and its study.json names the rank), more than one rank works, the broken study is
failed with the map's own reason, the others are complete and their map.vtp equal to a plain
`tubemap map` of the same inputs; with -n 2 --jobs 2 as well, each once. Then the batch is killed (SIGTERM to mpiexec) after its first
studies are complete and run again: the complete studies are not redone (their files keep
their mtimes, no "starts" line for them) and the rest is finished.
Skipped (77) when mpiexec is missing or tubemap was built without MPI."""
import os
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

from tubemap_testing import SKIP, check
import tubemap_batch_testing as bt

launcher = bt.mpiexec()
if launcher is None:
    print("SKIP: mpiexec not found (mpi-default-dev)")
    sys.exit(SKIP)

with tempfile.TemporaryDirectory() as tmp:
    manifest, studies = bt.make_cohort(tmp)
    out = os.path.join(tmp, "out")
    t0 = time.time()
    res = subprocess.run(launcher(3) + [bt.TOOL, "batch", manifest, "--out", out],
                         capture_output=True, text=True, env=bt.mpi_env(), timeout=300)
    print("mpiexec -n 3 tubemap batch: exit %d in %.1f s" % (res.returncode, time.time() - t0))
    if "built without MPI" in res.stderr:
        print("SKIP: this tubemap was built without MPI")
        sys.exit(SKIP)
    print(res.stderr)
    check(res.returncode == 1, "the batch exits 1: one study failed")
    errors = [l for l in res.stderr.splitlines() if l.startswith("tubemap: error: ")]
    check(len(errors) == 1 and "1 of 6 studies failed" in errors[0] and bt.BROKEN in errors[0],
          "one error line (rank 0's) names the failed study: %r" % errors)
    counts, ranks = bt.started(res.stderr)
    check(counts == {sid: 1 for sid in studies}, "each of the 6 studies started exactly once: %s" % counts)
    recorded = {sid: bt.record(out, sid)["rank"] for sid in studies}
    check(all(recorded[sid] == ranks[sid][0] for sid in studies),
          "study.json names the rank that started it: %s" % recorded)
    check(len(set(recorded.values())) >= 2, "the studies were shared by several ranks: %s" % recorded)
    summary = bt.read_summary(out)
    check(list(summary) == list(studies), "summary.csv lists the 6 studies in manifest order")
    broken = summary[bt.BROKEN]
    check(broken["status"] == "failed" and broken["exit_code"] == "3" and
          "could not be parsed" in broken["error"],
          "the broken study is failed with the map's reason: %r" % broken["error"])
    check(sorted(os.listdir(os.path.join(out, bt.BROKEN))) == ["study.json", "study.log"],
          "the broken study's folder holds its record and log only")
    left = [n for n in os.listdir(out) if n.endswith(".partial")]
    check(not left, "no .partial folder is left: %s" % left)
    for sid, args in studies.items():
        if sid == bt.BROKEN:
            continue
        row = summary[sid]
        check(row["status"] == "ok" and row["flipped_triangles"] == "0" and row["defects"] == "0",
              "%s ok, no flipped triangle, no defect (%s s on rank %s)" % (sid, row["seconds"], row["rank"]))
        names = sorted(os.listdir(os.path.join(out, sid)))
        check(names == sorted(bt.MAP_FILES + ["study.json", "study.log"]), "%s complete: %s" % (sid, names))
        plain = os.path.join(tmp, "plain-" + sid)
        p = bt.plain_map(args, plain)
        check(p.returncode == 0, "plain tubemap map of %s (%s)" % (sid, p.stderr.strip()))
        a = bt.map_points(os.path.join(out, sid, "map.vtp"))
        b = bt.map_points(os.path.join(plain, "map.vtp"))
        check(a.shape == b.shape and np.array_equal(a, b),
              "%s: map.vtp points equal to the plain map's (%d points)" % (sid, len(b)))

    # Two ranks with two slots each (a rank asks again while its first study runs).
    out3 = os.path.join(tmp, "jobs2")
    res = subprocess.run(launcher(2) + [bt.TOOL, "batch", manifest, "--out", out3, "--jobs", "2",
                                        "--no-render"], capture_output=True, text=True,
                         env=bt.mpi_env(), timeout=300)
    counts, ranks = bt.started(res.stderr)
    check(res.returncode == 1 and counts == {sid: 1 for sid in studies},
          "mpiexec -n 2 --jobs 2: each study started once (%s)" % counts)
    check(sorted(r["status"] for r in bt.read_summary(out3).values()) == ["failed"] + ["ok"] * 5,
          "mpiexec -n 2 --jobs 2: 5 ok, the broken one failed")

    # Killed half way, run again.
    out2 = os.path.join(tmp, "out2")
    proc = subprocess.Popen(launcher(2) + [bt.TOOL, "batch", manifest, "--out", out2],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=bt.mpi_env(), start_new_session=True)
    deadline = time.time() + 120
    done = []
    while time.time() < deadline and proc.poll() is None:
        done = [n for n in os.listdir(out2) if os.path.isfile(os.path.join(out2, n, "study.json"))] \
            if os.path.isdir(out2) else []
        if len(done) >= 2:
            break
        time.sleep(0.05)
    check(proc.poll() is None and len(done) >= 2,
          "the second batch is still running with %d studies complete" % len(done))
    os.kill(proc.pid, signal.SIGTERM)  # mpiexec passes it to the ranks
    first, _ = proc.communicate(timeout=60)
    print(first)
    done = sorted(n for n in os.listdir(out2) if os.path.isfile(os.path.join(out2, n, "study.json")))
    check(0 < len(done) < len(studies), "killed half way: %d of %d studies complete (%s)"
          % (len(done), len(studies), done))
    mtimes = {sid: os.stat(os.path.join(out2, sid, "study.json")).st_mtime_ns for sid in done}
    res = subprocess.run(launcher(3) + [bt.TOOL, "batch", manifest, "--out", out2],
                         capture_output=True, text=True, env=bt.mpi_env(), timeout=300)
    print(res.stderr)
    check(res.returncode == 1, "the resumed batch ends (exit 1: the broken study)")
    counts, _ = bt.started(res.stderr)
    check(not set(counts) & set(done), "no complete study is started again: %s" % sorted(counts))
    check(sorted(counts) == sorted(set(studies) - set(done)),
          "exactly the others are run: %s" % sorted(counts))
    check(all(v == 1 for v in counts.values()), "each once: %s" % counts)
    check(all(os.stat(os.path.join(out2, sid, "study.json")).st_mtime_ns == mtimes[sid] for sid in done),
          "the complete studies' files are untouched (mtimes)")
    summary = bt.read_summary(out2)
    check(sorted(r["status"] for r in summary.values()) == ["failed"] + ["ok"] * 5,
          "the resumed cohort is complete: 5 ok, 1 failed")
    left = [n for n in os.listdir(out2) if n.endswith(".partial")]
    check(not left, "no .partial folder is left after the resumed run: %s" % left)
print("ok: done")
