"""Runs one rendering test under xvfb-run, and once more when the X server refused it.

    python3 run_under_xvfb.py XVFB_RUN DISPLAY_NUMBER -- COMMAND...

xvfb-run -a -n DISPLAY_NUMBER -s "-screen 0 1280x1024x24" COMMAND, its output passed through and its
exit code returned (77, a skip, included). Under load xvfb's server sometimes refuses the test's
first connection ("bad X server connection", a SIGABRT in pvbatch / pvpython): seen once in a few
full ctest runs on this 2-core machine, each time passing alone, although the display lock lets
only one rendering test run at a time. That message, and only it, earns one retry; the MPI
launcher (run_mpi_pvbatch.py) does the same. A test failing on its own merits fails as before."""
import subprocess
import sys

REFUSED = "bad X server connection"


def main(argv):
    if len(argv) < 4 or argv[2] != "--":
        print("usage: run_under_xvfb.py XVFB_RUN DISPLAY_NUMBER -- COMMAND...", file=sys.stderr)
        return 2
    cmd = [argv[0], "-a", "-n", argv[1], "-s", "-screen 0 1280x1024x24"] + argv[3:]
    for attempt in (1, 2):
        res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             errors="replace")
        sys.stdout.write(res.stdout)
        sys.stdout.flush()
        if res.returncode == 0 or REFUSED not in res.stdout or attempt == 2:
            return res.returncode
        print("run_under_xvfb: retrying once: the X server refused a connection")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
