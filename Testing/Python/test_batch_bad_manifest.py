"""Bad input to `tubemap batch` (issue 19), with the bad-input catalogue's conventions
(test_bad_input_catalogue.py): every malformed manifest or command line is refused with exit 2,
an unusable output folder with exit 3; exactly one non-empty stderr line, starting
"tubemap: error: " and containing the case's phrase; nothing written (--out not created, or
left as it was); within a time limit, never a crash (a signal). Also under `mpiexec -n 2`: one
error line in all (rank 0's), the same exit code, nothing written (skipped without mpiexec)."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

from tubemap_testing import SKIP
import tubemap_batch_testing as bt

TIMEOUT = 30
failed, passed, skipped = [], 0, []


def snapshot(path):
    """Every path under `path` with its size and mtime ({} when absent)."""
    if not os.path.exists(path):
        return {}
    out = {}
    for root, dirs, files in os.walk(path):
        for n in dirs + files:
            p = os.path.join(root, n)
            st = os.lstat(p)
            out[p] = (st.st_size, st.st_mtime_ns)
    out[path] = None
    return out


def case(name, args, code, phrase, out, prefix=(), env=None):
    global passed
    before = snapshot(out)
    t0 = time.time()
    try:
        res = subprocess.run(list(prefix) + [bt.TOOL, "batch"] + args, capture_output=True, text=True,
                             timeout=TIMEOUT, env=env)
    except subprocess.TimeoutExpired:
        failed.append(name)
        print("FAIL: %s: hang (no exit after %d s)" % (name, TIMEOUT))
        return
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    if prefix:  # mpiexec adds its own notices: only tubemap's lines count
        lines = [l for l in lines if l.startswith("tubemap:")]
    problems = []
    if res.returncode < 0:
        problems.append("crash: signal %d" % -res.returncode)
    elif res.returncode != code:
        problems.append("exit %d, expected %d" % (res.returncode, code))
    if len(lines) != 1:
        problems.append("%d stderr lines, expected one: %r" % (len(lines), lines[:4]))
    elif not lines[0].startswith("tubemap: error: ") or phrase.lower() not in lines[0].lower():
        problems.append("the line lacks %r: %r" % (phrase, lines[0]))
    if snapshot(out) != before:
        problems.append("the output folder changed: %s" % sorted(set(snapshot(out)) ^ set(before)))
    if problems:
        failed.append(name)
        print("FAIL: %s: %s" % (name, "; ".join(problems)))
    else:
        passed += 1
        print("ok: %s (exit %d, %.1f s): %s" % (name, code, time.time() - t0, lines[0][:200]))


if not os.path.exists(bt.TOOL):
    print("SKIP: %s not built" % bt.TOOL)
    sys.exit(SKIP)

with tempfile.TemporaryDirectory() as tmp:
    manifest, studies = bt.make_cohort(tmp, cohort=bt.COHORT[:1])
    mesh, centerline = studies[bt.COHORT[0][0]][1], studies[bt.COHORT[0][0]][3]
    out = os.path.join(tmp, "out")
    n = [0]

    def write(text, ext=".csv"):
        n[0] += 1
        p = os.path.join(tmp, "m%02d%s" % (n[0], ext))
        with open(p, "w") as f:
            f.write(text)
        return p

    good = "id,mesh,centerline\na,%s,%s\n" % (mesh, centerline)
    csv_cases = [
        ("empty file", "", "is empty"),
        ("blank lines only", "\n \n", "is empty"),
        ("header only", "id,mesh,centerline\n", "lists no study"),
        ("no id column", "mesh,centerline\n%s,%s\n" % (mesh, centerline), "no 'id' column"),
        ("unknown column", "id,mesh,centerline,colour\na,%s,%s,red\n" % (mesh, centerline), "unknown column 'colour'"),
        ("unknown column, no rows", "id,mesh,frobnicate\n", "unknown column 'frobnicate'"),
        ("column out (the batch's)", "id,mesh,centerline,out\na,%s,%s,x\n" % (mesh, centerline), "unknown column 'out'"),
        ("column named twice", "id,mesh,mesh\na,%s,%s\n" % (mesh, mesh), "appears twice"),
        ("column without a name", "id,,mesh\na,b,%s\n" % mesh, "no name"),
        ("duplicate id", good + "a,%s,%s\n" % (mesh, centerline), "duplicate id 'a' (lines 2 and 3)"),
        ("empty id", "id,mesh,centerline\n,%s,%s\n" % (mesh, centerline), "has no id"),
        ("id with a slash", "id,mesh,centerline\na/b,%s,%s\n" % (mesh, centerline), "invalid id"),
        ("id starting with a dot", "id,mesh,centerline\n.a,%s,%s\n" % (mesh, centerline), "invalid id"),
        ("id summary.csv", "id,mesh,centerline\nsummary.csv,%s,%s\n" % (mesh, centerline), "invalid id"),
        ("row with too few fields", good + "b,%s\n" % mesh, "line 3 has 2 fields, the header has 3"),
        ("quote not closed", good + "\"b,%s,%s\n" % (mesh, centerline), "not closed"),
        ("bad flag value", "id,mesh,centerline,no-render\na,%s,%s,maybe\n" % (mesh, centerline), "is a flag"),
        ("bad option value", "id,mesh,centerline,resolution\na,%s,%s,big\n" % (mesh, centerline), "'--resolution' needs an integer"),
        ("option out of range", "id,mesh,centerline,resolution\na,%s,%s,5\n" % (mesh, centerline), "'--resolution' must be in"),
        ("mesh without centerline", "id,mesh\na,%s\n" % mesh, "together"),
        ("no input at all", "id,resolution\na,512\n", "needs a CT"),
        ("CT option with a mesh", "id,mesh,centerline,seed\na,%s,%s,\"1,2,3\"\n" % (mesh, centerline), "'--seed' applies"),
        ("--dicom and --volume", "id,dicom,volume\na,x,y\n", "not both"),
    ]
    for name, text, phrase in csv_cases:
        case("csv: " + name, [write(text), "--out", out], 2, phrase, out)
    json_cases = [
        ("not JSON", "{\"studies\": [}", "not valid JSON"),
        ("a number", "3", "JSON array"),
        ("object without studies", "{\"cases\": []}", "\"studies\""),
        ("empty array", "[]", "lists no study"),
        ("study not an object", "[1]", "not a JSON object"),
        ("study without id", json.dumps([{"mesh": mesh, "centerline": centerline}]), "no \"id\""),
        ("id not a string", json.dumps([{"id": [1], "mesh": mesh, "centerline": centerline}]), "\"id\" must be a string"),
        ("value an object", json.dumps([{"id": "a", "mesh": {"f": 1}, "centerline": centerline}]), "a value must be"),
        ("unknown key", json.dumps([{"id": "a", "mesh": mesh, "centerline": centerline, "colour": 1}]), "unknown column 'colour'"),
        ("duplicate id", json.dumps([{"id": "a", "mesh": mesh, "centerline": centerline}] * 2), "duplicate id 'a' (studies 1 and 2)"),
        ("bad value", json.dumps([{"id": "a", "mesh": mesh, "centerline": centerline, "resolution": 1.5}]), "'--resolution' needs an integer"),
    ]
    for name, text, phrase in json_cases:
        case("json: " + name, [write(text, ".json"), "--out", out], 2, phrase, out)
    m = write(good)
    case("manifest missing", [os.path.join(tmp, "nothing.csv"), "--out", out], 2, "does not exist", out)
    case("manifest is a folder", [tmp, "--out", out], 2, "is a folder", out)
    case("no manifest", ["--out", out], 2, "needs a MANIFEST", out)
    case("no --out", [m], 2, "needs --out", out)
    case("--jobs 0", [m, "--out", out, "--jobs", "0"], 2, "'--jobs' must be in", out)
    case("--timeout -1", [m, "--out", out, "--timeout", "-1"], 2, "'--timeout' must be in", out)
    case("--mesh on the batch's line", [m, "--out", out, "--mesh", mesh], 2, "study's input", out)
    case("unknown option", [m, "--out", out, "--frobnicate"], 2, "unknown option '--frobnicate'", out)
    case("bad default value", [m, "--out", out, "--resolution", "x"], 2, "'--resolution' needs an integer", out)
    afile = os.path.join(tmp, "a-file")
    open(afile, "w").close()
    case("--out is a file", [m, "--out", afile], 3, "not a folder", afile)
    case("--out below a file", [m, "--out", os.path.join(afile, "x")], 3, "not a folder", afile)
    foreign = os.path.join(tmp, "foreign")
    os.makedirs(os.path.join(foreign, "a"))
    with open(os.path.join(foreign, "a", "notes.txt"), "w") as f:
        f.write("not a study\n")
    case("DIR/ID not a study folder", [m, "--out", foreign], 3, "not a study folder", foreign)

    # DIR in use: a batch whose study hangs (a FIFO for a mesh) holds the lock.
    fifo = os.path.join(tmp, "hang.vtp")
    os.mkfifo(fifo)
    busy = os.path.join(tmp, "busy")
    hang = write("id,mesh,centerline\nh,%s,%s\n" % (fifo, centerline))
    first = subprocess.Popen([bt.TOOL, "batch", hang, "--out", busy, "--quiet"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t_end = time.time() + 10
    partial = os.path.join(busy, ".h.partial")
    # Until the study's map has made its staging folder (then it waits on the FIFO, writing nothing).
    while time.time() < t_end and not (os.path.isdir(partial) and
                                       any(n.startswith(".tubemap-staging-") for n in os.listdir(partial))):
        time.sleep(0.05)
    time.sleep(0.3)
    case("DIR in use by another batch", [m, "--out", busy], 3, "in use by another tubemap batch", busy)
    first.send_signal(signal.SIGTERM)
    first.wait(timeout=30)
    if first.returncode != 128 + signal.SIGTERM or os.path.exists(os.path.join(busy, ".h.partial")):
        failed.append("SIGTERM")
        print("FAIL: SIGTERM: exit %d (expected 143), partial folder left: %s"
              % (first.returncode, os.path.exists(os.path.join(busy, ".h.partial"))))
    else:
        passed += 1
        print("ok: SIGTERM stops the batch (exit 143) and removes the running study's folder")

    launcher = bt.mpiexec()
    if launcher is None:
        skipped.append("mpiexec not found: the cases under mpiexec -n 2 did not run")
    else:
        env = bt.mpi_env()
        case("mpiexec -n 2: duplicate id", [write(good + "a,%s,%s\n" % (mesh, centerline)), "--out", out],
             2, "duplicate id", out, prefix=launcher(2), env=env)
        case("mpiexec -n 2: --out is a file", [m, "--out", afile], 3, "not a folder", afile,
             prefix=launcher(2), env=env)
        case("mpiexec -n 2: bad option", [m, "--out", out, "--jobs", "x"], 2, "'--jobs' needs an integer",
             out, prefix=launcher(2), env=env)

print("%d cases: %d passed, %d failed" % (passed + len(failed), passed, len(failed)))
if failed:
    print("FAIL: %s" % "; ".join(failed))
    sys.exit(1)
if skipped:
    print("SKIP: " + "; ".join(skipped))
    sys.exit(SKIP)
