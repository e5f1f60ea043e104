"""The machinery both sweeps share (sweep_random_phantoms.py, sweep_wild_corpus.py): finding the
tool, running one case in its own Python process, the job pool with its results log, and
reading a results log back. Each sweep keeps what is its own: the case, the line printed per
case and the summary."""
import concurrent.futures
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


def default_tool():
    b = os.environ.get("TUBEMAP_BIN")
    if b:
        return os.path.join(b, "tubemap")
    return shutil.which("tubemap") or "tubemap"


def add_sweep_arguments(ap, count, results):
    """The options both sweeps take: which seeds (--count from --start; `count` may be None for
    "all" when summarizing), how many at once, the time limit, the tool, the results file, the
    work folder, and --summarize FILE."""
    ap.add_argument("--count", type=int, default=count)
    ap.add_argument("--start", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=None)
    ap.add_argument("--tool", default=default_tool())
    ap.add_argument("--results", default=results)
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--summarize", default=None)


def check_tool(ap, tool):
    if not (os.path.exists(tool) or shutil.which(tool)):
        ap.error("tubemap not found at %s (source the build's tubemap-env.sh or pass --tool)" % tool)


def start_sweep(ap, args, label, prefix):
    """Checks --count, --jobs and the tool, makes the work folder (--workdir or a temporary one
    named prefix...) and prints the sweep's first line: (planned seeds, work folder, start time)."""
    if args.count < 1 or args.jobs < 1:
        ap.error("--count and --jobs must be at least 1")
    check_tool(ap, args.tool)
    planned = list(range(args.start, args.start + args.count))
    root = args.workdir or tempfile.mkdtemp(prefix=prefix)
    t0 = time.time()
    print("%s: seeds %d..%d, %d job(s), tool %s" % (label, planned[0], planned[-1], args.jobs, args.tool))
    sys.stdout.flush()
    return planned, root, t0


def launch(cmd, seed, timeout, died):
    """Runs one case (cmd: a Python command line that prints the case's JSON record as its last
    line) in its own process, so that a crash or hang of one case does not end the sweep. When
    no record comes back, the record is died(seed) with the failure appended. Adds the wall
    time to record["seconds"]."""
    t0 = time.time()
    p = None
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        out = p.stdout.strip().splitlines()
        res = json.loads(out[-1]) if out else None
    except (subprocess.TimeoutExpired, ValueError):
        res = None
    if res is None:
        res = died(seed)
        res["failures"] = ["the case process died: rc %s, %s" % (
            p.returncode if p else "timeout", (p.stderr if p else "")[-400:])]
    res["seconds"]["wall"] = round(time.time() - t0, 2)
    return res


def run_pool(planned, jobs, time_limit, results_path, launch_one, report):
    """Runs launch_one(seed) for the planned seeds on `jobs` threads, appending each record to
    results_path as one JSON line and calling report(record) as it comes; no new case starts
    once time_limit seconds (None: no limit) have passed. Returns the records by seed."""
    results = []
    t0 = time.time()
    with open(results_path, "a") as log, \
            concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        pending, it = set(), iter(planned)
        while True:
            while len(pending) < jobs:
                if time_limit is not None and time.time() - t0 > time_limit:
                    break
                seed = next(it, None)
                if seed is None:
                    break
                pending.add(pool.submit(launch_one, seed))
            if not pending:
                break
            done, pending = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
            for f in done:
                r = f.result()
                results.append(r)
                log.write(json.dumps(r) + "\n")
                log.flush()
                report(r)
                sys.stdout.flush()
    results.sort(key=lambda r: r["seed"])
    return results


def load_results(path):
    """The records of a results log by seed (the last record of a seed wins), and the seeds."""
    rs = {}
    for ln in open(path):
        if ln.strip():
            r = json.loads(ln)
            rs[r["seed"]] = r
    return [rs[k] for k in sorted(rs)], sorted(rs)
