"""Helpers of the `tubemap batch` tests (test_batch_*.py) and benchmark: a small cohort of coarse
phantoms (several seeds and patient positions, one broken study), its manifest, and the checks
that a study folder is complete and equal to a plain `tubemap map` of the same inputs."""
import csv
import json
import os
import shutil
import subprocess

TOOL = os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")
# The coarsest phantom the map handles (as the bad-input catalogue's): about a second a map.
PHANTOM = ["--rings", "12", "--ring-vertices", "12", "--spacing", "4", "--noise", "0",
           "--polyps", "none", "--quiet"]
MAP_FILES = ["map.png", "map.vtp", "report.json", "skeleton.png", "straight.png"]
# (id, phantom seed, PatientPosition, with the CT): five good studies and a broken one.
COHORT = [("s1-hfs", 1, "HFS", True), ("s2-hfp", 2, "HFP", True), ("s3-ffs", 3, "FFS", True),
          ("s4-hfs-mesh", 4, "HFS", False), ("s5-ffp", 5, "FFP", True)]
BROKEN = "broken"


def mpiexec():
    """The mpiexec command prefix for -n ranks (None when mpiexec is missing)."""
    exe = os.environ.get("TUBEMAP_MPIEXEC") or shutil.which("mpiexec")
    if not exe:
        return None
    return lambda n: [exe, "--allow-run-as-root", "--oversubscribe", "-n", str(n)]


def mpi_env():
    env = dict(os.environ)
    # Ranks waiting for a message give their core to the studies (2 cores here, 3 ranks).
    env["OMPI_MCA_mpi_yield_when_idle"] = "1"
    return env


def make_cohort(tmp, cohort=COHORT, resolution=128):
    """Writes the phantoms, a garbage mesh and manifest.csv under tmp; returns (manifest path,
    {id: the study's `tubemap map` input arguments}, with the broken study's)."""
    studies = {}
    rows = []
    for sid, seed, position, with_ct in cohort:
        ph = os.path.join(tmp, "phantom-%d-%s" % (seed, position))
        if not os.path.isdir(ph):
            subprocess.run([TOOL, "phantom", "--out", ph, "--seed", str(seed), "--position", position]
                           + PHANTOM, check=True, capture_output=True)
        row = {"id": sid, "mesh": os.path.relpath(os.path.join(ph, "surface.vtp"), tmp),
               "centerline": os.path.relpath(os.path.join(ph, "centerline.vtp"), tmp),
               "dicom": os.path.relpath(os.path.join(ph, "dicom"), tmp) if with_ct else "",
               "resolution": str(resolution)}
        rows.append(row)
    garbage = os.path.join(tmp, "garbage.vtp")
    with open(garbage, "w") as f:
        f.write("this is not a mesh\n")
    rows.append({"id": BROKEN, "mesh": "garbage.vtp", "centerline": rows[0]["centerline"],
                 "dicom": "", "resolution": str(resolution)})
    manifest = os.path.join(tmp, "manifest.csv")
    with open(manifest, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["id", "mesh", "centerline", "dicom", "resolution"])
        w.writeheader()
        w.writerows(rows)
    for row in rows:
        args = ["--mesh", os.path.join(tmp, row["mesh"]), "--centerline", os.path.join(tmp, row["centerline"])]
        if row["dicom"]:
            args += ["--dicom", os.path.join(tmp, row["dicom"])]
        studies[row["id"]] = args + ["--resolution", row["resolution"]]
    return manifest, studies


def read_summary(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        return {r["id"]: r for r in csv.DictReader(f)}


def record(out, sid):
    with open(os.path.join(out, sid, "study.json")) as f:
        return json.load(f)


def started(output):
    """{id: number of "rank R starts study ID" lines} in a batch's stderr, and {id: [ranks]}."""
    counts, ranks = {}, {}
    for line in output.splitlines():
        parts = line.split()
        # "tubemap: batch: rank R starts study ID" (mpiexec may prefix a tag)
        if "starts" in parts and "batch:" in parts:
            i = parts.index("starts")
            if i >= 2 and parts[i - 2] == "rank" and i + 2 < len(parts) and parts[i + 1] == "study":
                sid = parts[i + 2]
                counts[sid] = counts.get(sid, 0) + 1
                ranks.setdefault(sid, []).append(int(parts[i - 1]))
    return counts, ranks


def map_points(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPoints().GetData()).copy()


def plain_map(args, out, extra=()):
    """`tubemap map` of the same inputs into `out`; returns the CompletedProcess."""
    return subprocess.run([TOOL, "map"] + list(args) + list(extra) + ["--out", out, "--quiet"],
                          capture_output=True, text=True)
