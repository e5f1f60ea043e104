"""`tubemap batch` on one machine (issue 19): --jobs 2 from a JSON manifest (two studies at once,
each once, maps equal to a plain `tubemap map`); a batch killed with SIGKILL after its first
studies leaves no map process behind and, run again, finishes without redoing the complete
studies (mtimes, "starts" lines); a failed study is kept until --retry-failed, which replaces
its folder; a study that hangs is stopped at --timeout and one killed by a signal (as by the
OOM killer) is a failed study with its reason, never a failure of the batch; map options on
the batch's command line apply to every study."""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

from tubemap_testing import SKIP, check
import tubemap_batch_testing as bt

if not os.path.exists(bt.TOOL):
    print("SKIP: %s not built" % bt.TOOL)
    sys.exit(SKIP)


def batch(*args, timeout=300):
    return subprocess.run([bt.TOOL, "batch"] + list(args), capture_output=True, text=True, timeout=timeout)


def processes_mentioning(text):
    """Pids of the processes whose command line contains `text`."""
    pids = []
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open("/proc/%s/cmdline" % name, "rb") as f:
                    if text.encode() in f.read():
                        pids.append(int(name))
            except OSError:
                pass
    return pids


def complete(out):
    return sorted(n for n in os.listdir(out) if os.path.isfile(os.path.join(out, n, "study.json"))) \
        if os.path.isdir(out) else []


helped = subprocess.run([bt.TOOL, "help", "batch"], capture_output=True, text=True)
check(helped.returncode == 0 and all(o in helped.stdout for o in (
    "--out", "--jobs", "--retry-failed", "--timeout", "--threads", "--quiet", "mpiexec", "summary.csv")),
    "tubemap help batch documents every option")
check("tubemap batch" in subprocess.run([bt.TOOL, "--help"], capture_output=True, text=True).stdout,
      "tubemap --help lists batch")

with tempfile.TemporaryDirectory() as tmp:
    manifest, studies = bt.make_cohort(tmp)
    ids = list(studies)

    # --jobs 2 from the same studies as JSON (relative paths from the manifest's folder).
    rows = []
    import csv
    with open(manifest, newline="") as f:
        for r in csv.DictReader(f):
            row = {"id": r["id"], "mesh": r["mesh"], "centerline": r["centerline"],
                   "dicom": r["dicom"] or None, "resolution": int(r["resolution"])}
            rows.append(row)
    jmanifest = os.path.join(tmp, "manifest.json")
    with open(jmanifest, "w") as f:
        json.dump({"studies": rows}, f)
    out = os.path.join(tmp, "jobs2")
    t0 = time.time()
    res = batch(jmanifest, "--out", out, "--jobs", "2")
    print(res.stderr)
    print("--jobs 2: %.1f s" % (time.time() - t0))
    check(res.returncode == 1, "exit 1 (the broken study)")
    counts, _ = bt.started(res.stderr)
    check(counts == {sid: 1 for sid in ids}, "each study started once: %s" % counts)
    lines = res.stderr.splitlines()
    first_end = next(i for i, l in enumerate(lines) if " in " in l and " on rank " in l)
    check(sum(1 for l in lines[:first_end] if " starts study " in l) == 2,
          "two studies run at once before the first ends")
    summary = bt.read_summary(out)
    check([summary[s]["status"] for s in ids] == ["ok"] * 5 + ["failed"], "5 ok, the broken one failed")
    plain = os.path.join(tmp, "plain")
    check(bt.plain_map(studies[ids[0]], plain).returncode == 0, "plain map of %s" % ids[0])
    check(np.array_equal(bt.map_points(os.path.join(out, ids[0], "map.vtp")),
                         bt.map_points(os.path.join(plain, "map.vtp"))),
          "%s under --jobs 2 equals the plain map" % ids[0])
    with open(os.path.join(out, "summary.json")) as f:
        sj = json.load(f)
    check(sj["ok"] == 5 and sj["failed"] == 1 and sj["pending"] == 0 and sj["complete"],
          "summary.json counts: %s" % {k: sj[k] for k in ("ok", "failed", "pending", "complete")})

    # SIGKILL half way (map options on the batch's line: every study without rendering).
    out = os.path.join(tmp, "killed")
    proc = subprocess.Popen([bt.TOOL, "batch", manifest, "--out", out, "--no-render"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None and len(complete(out)) < 2:
        time.sleep(0.02)
    check(proc.poll() is None, "the batch is still running after 2 studies")
    proc.kill()
    proc.communicate()
    done = complete(out)
    check(2 <= len(done) < len(ids), "killed half way: %d of %d complete" % (len(done), len(ids)))
    t_end = time.time() + 15
    while processes_mentioning(out) and time.time() < t_end:
        time.sleep(0.1)
    check(not processes_mentioning(out), "no map process of the killed batch is left running")
    pending = [r for r in bt.read_summary(out).values() if r["status"] == "pending"]
    check(len(pending) == len(ids) - len(done), "the summary shows the %d studies not run as pending" % len(pending))
    check(not any(n in os.listdir(os.path.join(out, s)) for s in done for n in ("map.png", "straight.png")),
          "--no-render on the batch's line reached every study")
    mtimes = {s: os.stat(os.path.join(out, s, "map.vtp" if s != bt.BROKEN else "study.json")).st_mtime_ns
              for s in done}
    res = batch(manifest, "--out", out, "--no-render")
    print(res.stderr)
    counts, _ = bt.started(res.stderr)
    check(sorted(counts) == sorted(set(ids) - set(done)), "the restart runs only the others: %s" % sorted(counts))
    check(all(os.stat(os.path.join(out, s, "map.vtp" if s != bt.BROKEN else "study.json")).st_mtime_ns
              == mtimes[s] for s in done), "the complete studies are untouched (mtimes)")
    check(complete(out) == sorted(ids) and not [n for n in os.listdir(out) if n.endswith(".partial")],
          "all complete, no .partial left")

    # --retry-failed.
    shutil.copy(studies[ids[0]][1], os.path.join(tmp, "garbage.vtp"))  # the broken mesh, mended
    res = batch(manifest, "--out", out, "--no-render")
    counts, _ = bt.started(res.stderr)
    check(res.returncode == 1 and not counts and "--retry-failed" in res.stderr,
          "without --retry-failed the failed study is kept, nothing runs (exit %d)" % res.returncode)
    res = batch(manifest, "--out", out, "--no-render", "--retry-failed")
    print(res.stderr)
    counts, _ = bt.started(res.stderr)
    check(res.returncode == 0 and counts == {bt.BROKEN: 1},
          "--retry-failed runs the failed study only, now ok (exit %d)" % res.returncode)
    check(bt.record(out, bt.BROKEN)["status"] == "ok" and
          os.path.isfile(os.path.join(out, bt.BROKEN, "map.vtp")), "its folder was replaced by the new run")
    check(all(r["status"] == "ok" for r in bt.read_summary(out).values()), "the whole cohort ok")

    # A hung study stopped at --timeout, one killed by a signal.
    for name in ("hang.vtp", "oom.vtp"):
        os.mkfifo(os.path.join(tmp, name))  # reading it blocks: a study that hangs
    cl = studies[ids[0]][3]
    m2 = os.path.join(tmp, "hang.csv")
    with open(m2, "w") as f:
        f.write("id,mesh,centerline\nhang,hang.vtp,%s\noom,oom.vtp,%s\nfine,%s,%s\n"
                % (cl, cl, studies[ids[0]][1], cl))
    out = os.path.join(tmp, "hang")
    proc = subprocess.Popen([bt.TOOL, "batch", m2, "--out", out, "--jobs", "3", "--timeout", "4",
                             "--no-render"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    fifo = os.path.join(tmp, "oom.vtp")
    victim = []
    t_end = time.time() + 3
    while not victim and time.time() < t_end:
        victim = [p for p in processes_mentioning(fifo) if p != proc.pid]
        time.sleep(0.05)
    check(len(victim) == 1, "the study reading oom.vtp runs (pid %s)" % victim)
    time.sleep(0.5)
    os.kill(victim[0], signal.SIGKILL)
    _, err = proc.communicate(timeout=60)
    print(err)
    check(proc.returncode == 1, "the batch ends normally, exit 1 (two studies failed)")
    s = bt.read_summary(out)
    check(s["hang"]["status"] == "failed" and "timed out after 4 s" in s["hang"]["error"],
          "the hung study: %r" % s["hang"]["error"])
    check(s["oom"]["status"] == "failed" and "killed by signal 9" in s["oom"]["error"],
          "the killed study: %r" % s["oom"]["error"])
    check(s["fine"]["status"] == "ok", "the study beside them is ok")
    check(float(s["hang"]["seconds"]) < 4 + 11, "the hung study was stopped (%s s)" % s["hang"]["seconds"])
print("ok: done")
