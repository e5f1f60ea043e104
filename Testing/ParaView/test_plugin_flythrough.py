# pvbatch: the plugin's XML for TubeMap Fly-Through Path and Wall Coverage (issue 23) loads, and on the phantom its
# two outputs (Antegrade, Retrograde) are the fly-through cameras with their frame arrays.
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy

LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=False, ns=globals())


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)


src = TubeMapColonPhantom(GenerateVolume=0)
fly = TubeMapFlyThroughPath(Input=OutputPort(src, 1), Wall=OutputPort(src, 0), Step=2.0, FieldOfView=100)
fly.UpdatePipeline()
for port, name in ((0, "Antegrade"), (1, "Retrograde")):
    d = servermanager.Fetch(fly, idx=port)
    n = d.GetNumberOfPoints()
    check(n > 500 and d.GetNumberOfLines() == 1, "%s: one polyline of %d cameras" % (name, n))
    fov = vtk_to_numpy(d.GetPointData().GetArray("CameraFieldOfView"))
    check(np.all(fov == 100), "%s: the Field Of View property reaches the cameras" % name)
    clearance = vtk_to_numpy(d.GetPointData().GetArray("CameraClearance"))
    check(clearance.min() >= 1.0, "%s: clearance >= 1 mm (min %.2f)" % (name, clearance.min()))
    check(d.GetFieldData().GetArray("FlyThrough.Antegrade").GetValue(0) == (1 - port),
          "%s: FlyThrough.Antegrade" % name)

# TubeMap Wall Coverage on the phantom's own surface, from both paths.
cov = TubeMapWallCoverage(Input=OutputPort(src, 0), Antegrade=OutputPort(fly, 0),
                          Retrograde=OutputPort(fly, 1), MinPatchArea=5.0)
cov.UpdatePipeline()
c = servermanager.Fetch(cov)
vis = c.GetCellData().GetArray("Visibility")
check(vis is not None and vis.GetNumberOfTuples() == c.GetNumberOfCells() > 0,
      "Wall Coverage: Visibility on every face (%d)" % c.GetNumberOfCells())
fig = lambda n: c.GetFieldData().GetArray(n).GetValue(0)
ante, retro, both = fig("Coverage.Antegrade"), fig("Coverage.Retrograde"), fig("Coverage.Both")
check(0.5 < max(ante, retro) <= both <= 1.0,
      "Wall Coverage: both directions %.3f >= either (%.3f, %.3f)" % (both, ante, retro))
