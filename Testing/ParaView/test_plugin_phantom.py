# pvbatch loads the TubeMap plugin from the build tree and produces the phantom.
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=False, ns=globals())

src = TubeMapColonPhantom(Seed=3, PolypDiameters=[5.0, 8.0], GenerateVolume=0)
src.UpdatePipeline()
surface = servermanager.Fetch(src, idx=0)
centerline = servermanager.Fetch(src, idx=1)
polyps = servermanager.Fetch(src, idx=2)

def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)

check(surface.GetNumberOfCells() > 1000, "surface has %d triangles" % surface.GetNumberOfCells())
check(centerline.GetPointData().GetArray("Radius") is not None, "centerline carries Radius")
check(polyps.GetNumberOfPoints() == 2, "two polyps as asked (%d)" % polyps.GetNumberOfPoints())
d = sorted(polyps.GetPointData().GetArray("PolypDiameter").GetValue(i) for i in range(2))
check(d == [5.0, 8.0], "polyp diameters passed through the repeatable property (%s)" % d)

# The skeleton layout filter in ParaView on the phantom's centerline: zero intersections, length kept.
layout = TubeMapSkeletonLayout(Input=OutputPort(src, 1))
layout.UpdatePipeline()
skel = servermanager.Fetch(layout, idx=0)
fd = skel.GetFieldData()
check(fd.GetArray("Layout.IntersectionsAfter").GetValue(0) == 0, "skeleton layout leaves no intersection")
l3, l2 = fd.GetArray("Layout.Length3D").GetValue(0), fd.GetArray("Layout.Length2D").GetValue(0)
check(abs(l3 - l2) <= 1e-6 * l3, "2D length equals 3D length (%.3f vs %.3f mm)" % (l2, l3))
