"""A smooth wall from a real pipeline (issue 17.2): a noise-free S-shaped tube (two half circles,
tube radius 14 mm, bend radius 45 mm, 20 mm straight leads, hemispherical ends) is made as a CT
here, its lumen surface extracted with flying edges and decimated (vtkDecimatePro, 60 %), mapped
by `tubemap map` with the CT, and the map ray cast on the CPU with hit points. Measure: adjacent
pixel pairs whose shown wall points lie within 0.5 mm, and how many of them differ by more than
8/255 in a colour channel. Bar: at most 50 per million with the default lighting.

Measured on this scene (per million pairs): 18,751 with the former nearest-boundary cameras on a
coarser (80 %) decimation, 501 there with the continuous cameras; 96 here (60 %) until the
pipeline bisected long edges: vtkDecimatePro leaves needles up to 23 x the median edge (angles
0.2 / 177 degrees), on which the discrete conformal map is locally wrong (distortion up to
4,000, a vertex 13 mm out of place) and the interpolated cameras run back and forth. With the
edges over 4 x the median bisected (tubemapLongEdgeRefinement.h, the default): 27.4 here with
the default lighting, 0 with Specular 0.05, and the map is valid (it had a crushed triangle)."""
import json
import os
import subprocess
import tempfile

import numpy as np
import vtk
from vtk.util import numpy_support as ns

import tubemap
from tubemap_render_testing import brightness_steps, s_tube_scene
from tubemap_testing import check

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")

with tempfile.TemporaryDirectory() as tmp:
    surface, centerline, ct = s_tube_scene(tmp)
    out = os.path.join(tmp, "map")
    res = subprocess.run([tool, "map", "--mesh", surface, "--centerline", centerline, "--volume", ct,
                          "--out", out, "--resolution", "256", "--quiet"], capture_output=True, text=True)
    check(res.returncode == 0 and os.path.exists(os.path.join(out, "map.vtp")),
          "tubemap map of the S tube: exit 0, a valid map (exit %d: %s)" % (res.returncode, res.stderr.strip()))
    with open(os.path.join(out, "report.json")) as f:
        rep = json.load(f)
    split = rep["repair"].get("long_edges_split", 0)
    check(split > 0, "the decimated mesh's long edges were bisected (%d)" % split)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, "map.vtp"))
    reader.Update()
    volume = vtk.vtkMetaImageReader()
    volume.SetFileName(ct)
    volume.Update()

    def steps(specular=None):
        return brightness_steps(reader.GetOutput(), volume.GetOutputPort(), specular=specular)[:3]

    pairs, large, pm = steps()
    print("default lighting: %d pairs, %d steps > 8/255 (%.1f per million)" % (pairs, large, pm))
    check(pairs > 500000, "the map shows the wall over enough pixel pairs (%d)" % pairs)
    check(pm <= 50.0, "default lighting: at most 50 steps per million (%.1f)" % pm)
    pairs, large, pm = steps(0.05)
    print("specular 0.05: %d pairs, %d steps > 8/255 (%.1f per million)" % (pairs, large, pm))
    check(pm <= 50.0, "specular 0.05: at most 50 steps per million (%.1f)" % pm)
