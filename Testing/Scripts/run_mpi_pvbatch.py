"""Runs a pvbatch script alone (NPROCS 1) or under `mpiexec -n NPROCS` and checks what the ranks
print: no rank may print an error (VTK's "ERROR:" or loguru's "ERR|"), and rank 0 must end with
"ok: done". Exit 77 (skipped) passes through; --needs FILE skips when FILE is absent.

usage: run_mpi_pvbatch.py NPROCS [--needs FILE] -- SCRIPT ARGS...
Environment: TUBEMAP_MPIEXEC, TUBEMAP_PVBATCH (the programs), from ctest."""
import os
import re
import signal
import subprocess
import sys
import time


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        sys.exit(__doc__)
    sep = argv.index("--")
    opts, script = argv[:sep], argv[sep + 1:]
    nprocs = int(opts[0])
    needs = opts[opts.index("--needs") + 1] if "--needs" in opts else None
    if needs and not os.path.exists(needs):
        print("SKIP: %s not found" % needs)
        return 77
    pvbatch = os.environ.get("TUBEMAP_PVBATCH", "pvbatch")
    cmd = [pvbatch, "--force-offscreen-rendering"] + script
    env = dict(os.environ)
    if nprocs > 1:
        # Running as root on a machine with fewer cores than ranks (this one has 2): mpiexec
        # refuses both unless told. Waiting ranks yield their core instead of spinning on it.
        cmd = [os.environ.get("TUBEMAP_MPIEXEC", "mpiexec"), "--allow-run-as-root", "--oversubscribe",
               "--tag-output", "-n", str(nprocs)] + cmd
        env["OMPI_MCA_mpi_yield_when_idle"] = "1"
    # A plugin found through PV_PLUGIN_PATH as well as loaded by the script is loaded twice (an
    # ERR line): the scripts load it themselves.
    env.pop("PV_PLUGIN_PATH", None)
    print("running: %s" % " ".join(cmd))
    sys.stdout.flush()
    t = time.time()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                            start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=float(os.environ.get("TUBEMAP_MPI_TIMEOUT", "240")))
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        print(out)
        print("FAIL: timed out after %.0f s" % (time.time() - t))
        return 1
    print(out)
    print("%d rank(s), %.1f s, exit code %d" % (nprocs, time.time() - t, proc.returncode))
    if proc.returncode == 77 or re.search(r"^(\[\d+,0\]<stdout>:)?SKIP", out, re.M):
        return 77
    errors = [line for line in out.splitlines() if "ERROR" in line or "ERR|" in line]
    ok = True
    if errors:
        print("FAIL: %d error line(s), the first: %s" % (len(errors), errors[0]))
        ok = False
    if proc.returncode != 0:
        print("FAIL: exit code %d" % proc.returncode)
        ok = False
    if not re.search(r"^(\[\d+,0\]<stdout>:)?ok: done", out, re.M):
        print("FAIL: rank 0 did not finish (no 'ok: done')")
        ok = False
    if ok:
        print("ok: no rank printed an error")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
