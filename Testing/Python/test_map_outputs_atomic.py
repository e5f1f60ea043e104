"""All or nothing on disk for `tubemap map` (issue 16, item 4): every output is staged in a
folder inside --out and moved into place only when all are complete, so a failure at any stage
leaves --out exactly as it was.

One case per observation of the issue, each on a coarse phantom, asserting: the exit code, one
non-empty stderr line starting "tubemap: error: " that names the problem, --out unchanged (the
recursive listing with every file's SHA-256 and every link's target, taken before and after; a
folder that did not exist still does not), no temporary left (no .tubemap-staging-* or .part-*
anywhere under the test folder). No case times the tool (issue 20: speed is the benchmarks'
figure): a run that does not end within TIMEOUT is a hang, and a signal exit (negative return
code) or a hang is a failure, never a pass. "Refused at once" is checked by order, not by the
clock: the second of two runs must be refused while the first is still running.

  rendering stage refusal   --volume of a CT that does not enclose the surface: the map is
                            computed, the ray caster refuses (exit 1); a pre-existing map.vtp,
                            skeleton.png and report.json of an earlier run stay byte-identical
  folder in the way         report.json a folder in --out: refused before any work (exit 3);
                            and a folder made while the run computes: refused at the commit,
                            before the first rename
  SIGINT / SIGTERM          during writing (map.vtp staged, map.png rendering): exit 130 / 143
  two runs into one --out   a second run while the folder is locked (by this test, and by a
                            real first run) is refused at once (exit 3); the first completes
                            and its map.vtp reads back
  full disk                 RLIMIT_FSIZE (EFBIG) and a 200 KiB tmpfs (ENOSPC, skipped where
                            mount is not allowed): exit 3 naming map.vtp, no crash
  --out a dangling symlink  or a link to a file: refused up front (exit 3)
  the commit itself         (strace fault injection; skipped without a usable strace) the
                            second rename failing with EIO: exit 3, the file already moved is
                            put back; SIGINT while the first rename is held 1.5 s: the renames
                            finish, exit 130, every output in place
  controls                  a successful run over an earlier run's outputs replaces them and
                            keeps unrelated files; a staging folder of a killed (SIGKILL) run is
                            removed by the next run; a failed run into a missing --out creates
                            nothing
"""
import fcntl
import hashlib
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import vtk

from tubemap_testing import SKIP, CaseFailure, read_polydata, run_case, write_metaimage

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
TIMEOUT = 120         # hang guard per run: a coarse map takes about 1 s, 3-4 s rendered at 4096
STAGING = ".tubemap-staging-"
SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


def require(cond, message):
    if not cond:
        raise CaseFailure(message)


def default_signals():
    """The child starts with the signals this test sends at their defaults (ctest or a shell
    may have them ignored, and an ignored SIGINT stays ignored in tubemap by design)."""
    for s in SIGNALS:
        signal.signal(s, signal.SIG_DFL)


def run(args, timeout=TIMEOUT, preexec=default_signals):
    """Runs the CLI; returns (exit code, non-empty stderr lines, seconds)."""
    t0 = time.time()
    try:
        res = subprocess.run([TOOL] + args, capture_output=True, text=True, timeout=timeout,
                             errors="replace", preexec_fn=preexec)
    except subprocess.TimeoutExpired:
        raise CaseFailure("hang: no exit after %d s" % timeout)
    if res.returncode < 0:
        raise CaseFailure("crash: signal %d; stderr %r" % (-res.returncode, res.stderr[-500:]))
    return res.returncode, [l for l in res.stderr.splitlines() if l.strip()], time.time() - t0


def start(args):
    return subprocess.Popen([TOOL] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, errors="replace", preexec_fn=default_signals)


def finish(proc, timeout=TIMEOUT):
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        raise CaseFailure("hang: no exit after %d s" % timeout)
    if proc.returncode < 0:
        raise CaseFailure("crash: signal %d; stderr %r" % (-proc.returncode, err[-500:]))
    return proc.returncode, [l for l in err.splitlines() if l.strip()]


def snapshot(folder):
    """What is on disk at `folder`: None when nothing is there; else every entry below it (the
    folder itself for a link) with its type and its content's SHA-256 or its link target."""
    if not os.path.lexists(folder):
        return None
    if os.path.islink(folder) or not os.path.isdir(folder):
        return {".": ("link", os.readlink(folder)) if os.path.islink(folder) else ("file",)}
    found = {}
    for root, dirs, files in os.walk(folder):
        for d in dirs:
            p = os.path.join(root, d)
            found[os.path.relpath(p, folder)] = ("link", os.readlink(p)) if os.path.islink(p) else ("dir",)
        for f in files:
            p = os.path.join(root, f)
            if os.path.islink(p):
                found[os.path.relpath(p, folder)] = ("link", os.readlink(p))
            else:
                with open(p, "rb") as fh:
                    found[os.path.relpath(p, folder)] = ("file", hashlib.sha256(fh.read()).hexdigest())
    return found


def temporaries(folder):
    """Staging folders and old-style .part- files anywhere below `folder`."""
    left = []
    for root, dirs, files in os.walk(folder):
        left += [os.path.join(root, n) for n in dirs + files
                 if n.startswith(STAGING) or n.startswith(".part-")]
    return left


def check_error_line(lines, phrases):
    require(len(lines) == 1, "%d lines on stderr, expected one: %r" % (len(lines), lines[:4]))
    require(lines[0].startswith("tubemap: error: "), "stderr does not start 'tubemap: error: ': %r" % lines[0])
    for p in phrases:
        require(p.lower() in lines[0].lower(), "the message lacks %r: %r" % (p, lines[0]))
    print("  " + lines[0][:300])


def check_unchanged(out, before):
    after = snapshot(out)
    if before is None or after is None:
        require(after == before, "--out changed: before %s, after %s" % (
            sorted(before) if before else before, sorted(after) if after else after))
    else:
        changed = sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))
        require(not changed, "--out changed (added, removed or rewritten): %s" % changed)
    left = temporaries(C.tmp)
    require(not left, "temporaries left: %s" % left)


def expect_refusal(args, out, code, phrases, preexec=default_signals):
    """A refused run into `out`: code, one error line with every phrase, `out` unchanged."""
    before = snapshot(out)
    rc, lines, _ = run(args + ["--out", out, "--quiet"], preexec=preexec)
    require(rc == code, "exit %d, expected %d; stderr %r" % (rc, code, lines[-3:]))
    check_error_line(lines, phrases)
    check_unchanged(out, before)


class Context:
    pass


C = Context()
CASES = []


def case(name):
    def register(fn):
        CASES.append((name, fn))
        return fn
    return register


def path(name):
    C.n += 1
    return os.path.join(C.tmp, "%02d_%s" % (C.n, name))


def map_args(*extra):
    return ["map", "--mesh", C.mesh, "--centerline", C.centerline] + list(extra)


def earlier_run():
    """An --out holding a complete earlier (unrendered) run and an unrelated file of the user's."""
    out = path("out")
    rc, lines, _ = run(map_args("--no-render", "--quiet", "--out", out))
    require(rc == 0, "earlier run: exit %d %r" % (rc, lines))
    with open(os.path.join(out, "notes.txt"), "w") as f:
        f.write("the user's own file\n")
    return out


def far_volume():
    """A small CT 5 m away from the phantom: read fine, but it does not enclose the surface, so
    the renderer (after the map is computed) refuses it."""
    f = path("far.mha")
    img = vtk.vtkImageData()
    img.SetDimensions(8, 8, 8)
    img.SetOrigin(5000, 5000, 5000)
    img.AllocateScalars(vtk.VTK_SHORT, 1)
    write_metaimage(img, f)
    require(os.path.exists(f), "far volume written")
    return f


def wait_for(predicate, proc, what, timeout=60):
    """Polls every 2 ms until `predicate()`; fails if the run ends first or time runs out."""
    t0 = time.time()
    while not predicate():
        if proc.poll() is not None:
            raise CaseFailure("the run ended (exit %s) before %s" % (proc.returncode, what))
        if time.time() - t0 > timeout:
            proc.kill()
            raise CaseFailure("no %s after %d s" % (what, timeout))
        time.sleep(0.002)


def staged(out, proc, name=None):
    folder = os.path.join(out, STAGING + str(proc.pid))
    return lambda: os.path.isdir(folder) and (name is None or os.path.exists(os.path.join(folder, name)))


@case("refused at the rendering stage (a CT that does not enclose the surface)")
def _():
    out = earlier_run()
    expect_refusal(map_args("--volume", far_volume()), out, 1,
                   ("rendering map", "does not enclose the surface"))


@case("refused at the rendering stage into a missing --out: nothing created")
def _():
    out = os.path.join(path("new"), "a", "b")
    expect_refusal(map_args("--volume", far_volume()), out, 1, ("rendering map",))
    require(not os.path.lexists(os.path.dirname(os.path.dirname(out))), "no parent folder created")


@case("a folder named report.json in --out: refused before any work")
def _():
    out = earlier_run()
    os.remove(os.path.join(out, "report.json"))
    os.mkdir(os.path.join(out, "report.json"))
    expect_refusal(map_args(), out, 3, ("report.json", "a folder of that name is in the way"))


@case("a folder named map.png made while the run computes: refused at the commit")
def _():
    out = earlier_run()
    proc = start(map_args("--resolution", "4096", "--quiet", "--out", out))
    wait_for(staged(out, proc), proc, "the staging folder")
    os.mkdir(os.path.join(out, "map.png"))
    before = {k: v for k, v in snapshot(out).items()  # with the folder, without the staging
              if not k.startswith(STAGING)}
    rc, lines = finish(proc)
    require(rc == 3, "exit %d, expected 3; stderr %r" % (rc, lines[-3:]))
    check_error_line(lines, ("map.png", "a folder of that name is in the way"))
    check_unchanged(out, before)


def interrupt(sig, code, name):
    out = earlier_run()
    before = snapshot(out)
    proc = start(map_args("--resolution", "4096", "--quiet", "--out", out))
    # map.vtp and skeleton.png are staged, the 4096-pixel map.png is rendering (about 2 s).
    wait_for(staged(out, proc, "skeleton.png"), proc, "skeleton.png staged")
    proc.send_signal(sig)
    rc, lines = finish(proc)
    require(rc == code, "exit %d, expected %d; stderr %r" % (rc, code, lines[-3:]))
    check_error_line(lines, ("interrupted by " + name, "left as it was"))
    check_unchanged(out, before)


@case("SIGINT while writing: exit 130, nothing left")
def _():
    interrupt(signal.SIGINT, 130, "SIGINT")


@case("SIGTERM while writing: exit 143, nothing left")
def _():
    interrupt(signal.SIGTERM, 143, "SIGTERM")


@case("SIGTERM during the computation into a missing --out: the folder goes too")
def _():
    out = os.path.join(path("new"), "out")
    proc = start(map_args("--resolution", "4096", "--quiet", "--out", out))
    wait_for(staged(out, proc), proc, "the staging folder")
    proc.send_signal(signal.SIGTERM)
    rc, lines = finish(proc)
    require(rc == 143, "exit %d, expected 143; stderr %r" % (rc, lines[-3:]))
    check_error_line(lines, ("interrupted by SIGTERM",))
    require(not os.path.lexists(os.path.dirname(out)), "created folders removed")
    require(not temporaries(C.tmp), "temporaries left: %s" % temporaries(C.tmp))


@case("a second run into a locked --out: refused at once")
def _():
    out = earlier_run()
    fd = os.open(out, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)  # what a running tubemap holds
        expect_refusal(map_args(), out, 3, ("in use by another tubemap run",))
    finally:
        os.close(fd)


@case("two runs into one --out at the same time: the second refused, the first complete")
def _():
    out = earlier_run()
    first = start(map_args("--resolution", "4096", "--quiet", "--out", out))
    wait_for(staged(out, first), first, "the first run's staging folder")
    rc, lines, _ = run(map_args("--quiet", "--out", out))
    still_running = first.poll() is None
    require(rc == 3, "second run: exit %d, expected 3 (first run still running: %s); stderr %r"
            % (rc, still_running, lines[-3:]))
    check_error_line(lines, ("in use by another tubemap run",))
    # Refused, not queued: a second run that waited for the lock would return only after the
    # first one ended.
    require(still_running, "the second run returned only after the first one had ended")
    rc, lines = finish(first)
    require(rc == 0 and not lines, "first run: exit %d %r" % (rc, lines))
    names = sorted(os.listdir(out))
    require(names == ["map.png", "map.vtp", "notes.txt", "report.json", "skeleton.png", "straight.png"],
            "outputs %s" % names)
    m = read_polydata(os.path.join(out, "map.vtp"))
    require(m.GetNumberOfPoints() == C.map_points and m.GetNumberOfPolys() > 0,
            "map.vtp reads back: %d points (expected %d)" % (m.GetNumberOfPoints(), C.map_points))
    require(not temporaries(C.tmp), "temporaries left: %s" % temporaries(C.tmp))


@case("full disk, as a file size limit (EFBIG): exit 3 naming map.vtp")
def _():
    out = earlier_run()

    def limit():
        default_signals()
        # SIGXFSZ keeps its default (kill): tubemap ignores it itself, so the write fails.
        resource.setrlimit(resource.RLIMIT_FSIZE, (64 * 1024, 64 * 1024))
    expect_refusal(map_args(), out, 3, ("cannot write", "map.vtp", "file too large"), preexec=limit)


@case("full disk, a 200 KiB tmpfs (ENOSPC): exit 3 naming map.vtp")
def _():
    mnt = path("tmpfs")
    os.mkdir(mnt)
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=200k", "tmpfs", mnt],
                         capture_output=True, text=True)
    if res.returncode != 0:
        C.skipped.append("tmpfs case (mount: %s)" % res.stderr.strip()[:100])
        print("  SKIP: cannot mount a tmpfs: %s" % res.stderr.strip()[:200])
        return
    try:
        out = os.path.join(mnt, "out")
        os.mkdir(out)
        with open(os.path.join(out, "notes.txt"), "w") as f:
            f.write("the user's own file\n")
        expect_refusal(map_args(), out, 3, ("cannot write", "map.vtp", "no space left on device"))
        st = os.statvfs(mnt)
        require(st.f_bfree * st.f_frsize > 150 * 1024, "the tmpfs is free again (%d bytes free)"
                % (st.f_bfree * st.f_frsize))
    finally:
        subprocess.run(["umount", mnt], capture_output=True)


def strace_prefix(injection, skipped):
    """strace injecting a fault into the tool's rename calls, or None where strace is missing or
    may not trace: the case is then skipped (reported as skipped, what it would have checked)."""
    strace = shutil.which("strace")
    if not strace or subprocess.run([strace, "-o", os.devnull, "true"], capture_output=True).returncode:
        C.skipped.append(skipped + " (no usable strace)")
        print("  SKIP: strace missing or not allowed to trace")
        return None
    return [strace, "-o", os.devnull, "-f", "-e", "trace=rename", "-e", "inject=rename:" + injection]


@case("a rename failing in the middle of the commit: the replaced files are put back")
def _():
    prefix = strace_prefix("error=EIO:when=2", "rename failure")  # map.vtp moves, skeleton.png fails
    if prefix is None:
        return
    out = earlier_run()
    before = snapshot(out)
    res = subprocess.run(prefix + [TOOL] + map_args("--no-render", "--quiet", "--out", out),
                         capture_output=True, text=True, timeout=TIMEOUT, preexec_fn=default_signals)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    require(res.returncode == 3, "exit %d, expected 3; stderr %r" % (res.returncode, lines[-3:]))
    check_error_line(lines, ("skeleton.png", "into place", "left as it was"))
    check_unchanged(out, before)


@case("SIGINT during the commit: the renames finish, exit 130, the outputs complete")
def _():
    prefix = strace_prefix("delay_enter=1500000:when=1", "signal during the commit")  # the first rename waits 1.5 s
    if prefix is None:
        return
    out = earlier_run()
    before = snapshot(out)
    proc = subprocess.Popen(prefix + [TOOL] + map_args("--no-render", "--quiet", "--out", out),
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_signals)
    # The backups are linked just before the renames: then the tool (strace's child) is in the
    # commit.
    t0 = time.time()
    tool_pid = None
    while tool_pid is None and time.time() - t0 < 60 and proc.poll() is None:
        for d in os.listdir(out):
            if d.startswith(STAGING) and os.path.exists(os.path.join(out, d, ".replaced-report.json")):
                tool_pid = int(d[len(STAGING):])
        time.sleep(0.002)
    require(tool_pid is not None, "the run reached the commit (exit %s)" % proc.poll())
    os.kill(tool_pid, signal.SIGINT)
    rc, lines = finish(proc)
    require(rc == 130, "exit %d, expected 130; stderr %r" % (rc, lines[-3:]))
    check_error_line(lines, ("interrupted by SIGINT", "complete and are in place"))
    after = snapshot(out)
    require(sorted(after) == sorted(before) and after["notes.txt"] == before["notes.txt"]
            and after["report.json"] != before["report.json"], "every output replaced, notes kept")
    require(not temporaries(C.tmp), "temporaries left: %s" % temporaries(C.tmp))


@case("--out a dangling symbolic link: refused up front")
def _():
    out = path("dangling")
    os.symlink(os.path.join(C.tmp, "nowhere", "out"), out)
    expect_refusal(map_args(), out, 3, ("symbolic link", "does not exist"))


@case("--out a symbolic link to a file: refused up front")
def _():
    target = path("a_file")
    with open(target, "w") as f:
        f.write("x\n")
    out = path("link_to_file")
    os.symlink(target, out)
    expect_refusal(map_args(), out, 3, ("symbolic link", "not a folder"))


@case("control: a successful run replaces an earlier run's outputs, keeps the user's files")
def _():
    out = earlier_run()
    before = snapshot(out)
    rc, lines, _ = run(map_args("--resolution", "256", "--quiet", "--out", out))
    require(rc == 0 and not lines, "exit %d %r" % (rc, lines))
    after = snapshot(out)
    require(after["notes.txt"] == before["notes.txt"], "notes.txt kept")
    require(after["report.json"] != before["report.json"], "report.json replaced")
    require(sorted(after) == ["map.png", "map.vtp", "notes.txt", "report.json", "skeleton.png",
                              "straight.png"], "outputs %s" % sorted(after))
    json.load(open(os.path.join(out, "report.json")))
    require(not temporaries(C.tmp), "temporaries left: %s" % temporaries(C.tmp))


@case("control: a run killed by SIGKILL leaves its staging folder; the next run removes it")
def _():
    out = earlier_run()
    proc = start(map_args("--resolution", "4096", "--quiet", "--out", out))
    wait_for(staged(out, proc, "map.vtp"), proc, "map.vtp staged")
    proc.kill()
    proc.communicate()
    require(temporaries(out), "SIGKILL leaves the staging folder (nothing can remove it)")
    rc, lines, _ = run(map_args("--no-render", "--quiet", "--out", out))
    require(rc == 0 and not lines, "next run: exit %d %r" % (rc, lines))
    require(not temporaries(C.tmp), "temporaries left: %s" % temporaries(C.tmp))


def main():
    if not os.path.exists(TOOL):
        print("SKIP: %s not built" % TOOL)
        sys.exit(SKIP)
    C.tmp = tempfile.mkdtemp(prefix="tubemap-atomic-")
    C.n = 0
    C.skipped = []
    failed, passed = [], 0
    t_start = time.time()
    try:
        ph = os.path.join(C.tmp, "phantom")
        rc, lines, _ = run(["phantom", "--out", ph, "--rings", "12", "--ring-vertices", "12",
                            "--spacing", "4", "--noise", "0", "--polyps", "none", "--quiet"])
        if rc != 0:
            print("FAIL: phantom: %r" % lines)
            sys.exit(1)
        C.mesh = os.path.join(ph, "surface.vtp")
        C.centerline = os.path.join(ph, "centerline.vtp")
        ref = path("reference")
        rc, lines, _ = run(map_args("--no-render", "--quiet", "--out", ref))
        if rc != 0:
            print("FAIL: reference map: %r" % lines)
            sys.exit(1)
        C.map_points = read_polydata(os.path.join(ref, "map.vtp")).GetNumberOfPoints()
        for name, fn in CASES:
            if run_case(name, fn):
                passed += 1
            else:
                failed.append(name)
            sys.stdout.flush()
    finally:
        for root, dirs, _ in os.walk(C.tmp):
            for d in dirs:
                if os.path.ismount(os.path.join(root, d)):
                    subprocess.run(["umount", os.path.join(root, d)], capture_output=True)
        shutil.rmtree(C.tmp, ignore_errors=True)
    print("%d cases: %d passed, %d failed, %.1f s" % (len(CASES), passed, len(failed),
                                                      time.time() - t_start))
    if C.skipped:
        print("SKIPPED checks: %s" % "; ".join(C.skipped))
    if failed:
        print("FAIL: %s" % "; ".join(failed))
        sys.exit(1)
    if C.skipped:
        # Reported to ctest as skipped, not passed: a check that could not run is not a pass.
        sys.exit(SKIP)


if __name__ == "__main__":
    main()
