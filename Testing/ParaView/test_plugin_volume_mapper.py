# tubemap-test: render
# pvbatch: the map drawn by VTK's GPU volume mapper (TubeMapVolumeMapperMapRenderer) in ParaView,
# with ParaView's own colour and opacity transfer-function proxies (the ones its editor edits):
# an edit of the colour function shows in the re-executed image.
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtk.util import numpy_support as ns

LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=False, ns=globals())


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)


src = TubeMapFlatTubetestmap()  # (the name paraview.simple makes of its label)
lut = GetColorTransferFunction("TubeMapHU")
lut.RGBPoints = [-1000.0, 0.2, 0.2, 0.2, 0.0, 0.95, 0.7, 0.6]
pwf = GetOpacityTransferFunction("TubeMapHU")
pwf.Points = [-700.0, 0.0, 0.5, 0.0, -300.0, 0.9, 0.5, 0.0]
ren = TubeMapMapRendererVTKVolumeMapper(Input=OutputPort(src, 0), Volume=OutputPort(src, 1), Mode=1,
                                        LongerSidePixels=300, ColorTransferFunction=lut, ScalarOpacity=pwf)
ren.UpdatePipeline()
img = servermanager.Fetch(ren)
a = ns.vtk_to_numpy(img.GetPointData().GetScalars()).astype(float)
inside = a[:, 3] == 255
check(img.GetNumberOfPoints() > 0 and inside.sum() > 1000, "the map is rendered (%d map pixels)" % inside.sum())
lut.RGBPoints = [-1000.0, 0.1, 0.3, 0.1, 0.0, 0.2, 0.9, 0.3]
ren.UpdatePipeline()
b = ns.vtk_to_numpy(servermanager.Fetch(ren).GetPointData().GetScalars()).astype(float)
check(b[inside, 1].mean() > a[inside, 1].mean() + 20 and b[inside, 0].mean() < a[inside, 0].mean() - 40,
      "a colour edit shows: mean green %.1f -> %.1f" % (a[inside, 1].mean(), b[inside, 1].mean()))
