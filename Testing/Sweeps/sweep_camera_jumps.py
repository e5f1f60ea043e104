"""Issue 17.1 on the random sweep: per seed 1-200, the clean phantom mapped with --no-render and
the largest camera jump along a map edge (phantom_case.camera_jump_max). One JSON line a seed.

    . build/tubemap-env.sh; TUBEMAP_BIN=build/bin python3 Testing/Sweeps/sweep_camera_jumps.py
"""
import sys, os, json, subprocess, tempfile, shutil
from multiprocessing import Pool
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import phantom_case as pc
tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
def one(seed):
    p = pc.case_parameters(seed)
    d = tempfile.mkdtemp(prefix="cj%d_" % seed)
    try:
        c, m = os.path.join(d, "c"), os.path.join(d, "m")
        r = subprocess.run([tool, "phantom", "--out", c] + pc.phantom_args(p, False), capture_output=True, text=True)
        if r.returncode: return {"seed": seed, "error": r.stderr[-200:]}
        r = subprocess.run([tool, "map", "--mesh", c + "/surface.vtp", "--centerline", c + "/centerline.vtp",
                            "--dicom", c + "/dicom", "--no-render", "--quiet", "--threads", "1", "--out", m],
                           capture_output=True, text=True)
        if r.returncode: return {"seed": seed, "error": r.stderr[-200:]}
        return {"seed": seed, "camera_jump_max_mm": pc.camera_jump_max(pc.read_polydata(m + "/map.vtp"))}
    finally:
        shutil.rmtree(d, ignore_errors=True)
if __name__ == "__main__":
    with Pool(2) as pool:
        for res in pool.imap_unordered(one, range(1, 201)):
            print(json.dumps(res)); sys.stdout.flush()
