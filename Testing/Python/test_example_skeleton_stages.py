"""Examples/Python/skeleton_stages.py draws the stage figure for the phantom and the real
midline; the final stage has no intersection and keeps the 3D length of the lengthened one."""
import json
import os
import subprocess
import sys
import tempfile

from tubemap_testing import check

script = os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python", "skeleton_stages.py")
midline = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon", "large_intestine_path.json")
runs = [("phantom", [])]
if os.path.exists(midline):
    runs.append(("real midline", ["--midline", midline]))
else:
    print("note: real midline absent (%s), only the phantom is drawn" % midline)
with tempfile.TemporaryDirectory() as tmp:
    for name, extra in runs:
        png = os.path.join(tmp, "stages.png")
        res = subprocess.run([sys.executable, script, "--out", png] + extra, capture_output=True, text=True)
        check(res.returncode == 0, "%s: the example runs (%s)" % (name, res.stderr.strip()[-300:]))
        stages = {d["stage"]: d for d in map(json.loads, res.stdout.split("\n")[:-1])}
        check(os.path.getsize(png) > 10000, "%s: the figure is written" % name)
        check(stages["final"]["intersections"] == 0, "%s: final skeleton has no intersection" % name)
        check(abs(stages["final"]["length_mm"] - stages["lengthened"]["length_mm"]) < 1e-3,
              "%s: final length %.3f equals the lengthened (3D) length %.3f mm"
              % (name, stages["final"]["length_mm"], stages["lengthened"]["length_mm"]))
