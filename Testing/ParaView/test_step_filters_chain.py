# pvbatch: the plugin's XML for every step filter (frame, validation ... cameras, defects), the surface
# reader and the DICOM writer loads; the step filters chained as ParaView proxies give the
# one-step TubeMap Context Preserving Map's map bit for bit on the phantom (points and every
# point and cell array); the surface reader reads the phantom surface back; the DICOM writer
# writes the phantom's CT as one file per slice.
import os
import sys
import tempfile

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy

LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=False, ns=globals())


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)


src = TubeMapColonPhantom(GenerateVolume=1, VolumeSpacing=2.0)
surface, centerline = OutputPort(src, 0), OutputPort(src, 1)
frame = TubeMapInputFrame(Input=surface, Centerline=centerline)
validation = TubeMapMeshValidation(Input=OutputPort(frame, 0), RepairNonManifold=1)
repair = TubeMapLongEdgeRefinement(Input=TubeMapTopologyRepair(Input=validation))
fit = TubeMapCenterlineFit(Input=repair, Centerline=OutputPort(frame, 1))
radius = TubeMapCenterlineRadius(Input=repair, Centerline=fit)
layout = TubeMapSkeletonLayout(Input=radius)
slicing = TubeMapSurfaceSlicing(Input=repair, Centerline=OutputPort(layout, 1))
correspondence = TubeMapSkeletalCorrespondence(Input=slicing, Centerline3D=OutputPort(layout, 1))
skeleton_radius = TubeMapSkeletonRadius(Input=correspondence, Centerline3D=OutputPort(layout, 1))
boundary = TubeMapBoundaryPlacement(Input=correspondence, Centerline3D=skeleton_radius,
                                    Skeleton2D=OutputPort(layout, 0))
phi1 = TubeMapSurfaceRicciFlow(Input=slicing)
target = TubeMapTargetTriangulation(Input=OutputPort(boundary, 1))
phi2 = TubeMapTargetRicciFlow(Input=target)
h = TubeMapHarmonicRectangleMap(Input=OutputPort(phi2, 0), Surface=OutputPort(phi1, 0))
f = TubeMapMapComposition(Input=OutputPort(phi1, 0), Target=OutputPort(h, 0))
cameras = TubeMapMapCameras(Input=f, Skeleton=OutputPort(boundary, 2), Boundary=OutputPort(boundary, 1))
defects = TubeMapMapDefects(Input=cameras, Skeleton2D=OutputPort(layout, 0), Boundary=OutputPort(boundary, 1),
                            DeformedTarget=OutputPort(h, 0))
output = TubeMapOutputFrame(Input=defects, Frame=OutputPort(frame, 1), Skeleton2D=OutputPort(layout, 0))
output.UpdatePipeline()
chained = servermanager.Fetch(output, idx=0)

one = TubeMapContextPreservingMap(Input=surface, Centerline=centerline)
one.UpdatePipeline()
ref = servermanager.Fetch(one, idx=0)

check(ref.GetNumberOfCells() > 5000, "the one-step map has %d triangles" % ref.GetNumberOfCells())
check(chained.GetNumberOfPoints() == ref.GetNumberOfPoints(), "the chained map has the one-step's %d points" % ref.GetNumberOfPoints())
check(np.array_equal(vtk_to_numpy(chained.GetPoints().GetData()), vtk_to_numpy(ref.GetPoints().GetData())),
      "the chained map's points equal the one-step's bit for bit")
for attr in ("GetPointData", "GetCellData"):
    a, b = getattr(chained, attr)(), getattr(ref, attr)()
    check(a.GetNumberOfArrays() == b.GetNumberOfArrays(), "%s: as many arrays (%d)" % (attr[3:], b.GetNumberOfArrays()))
    for i in range(b.GetNumberOfArrays()):
        n = b.GetArrayName(i)
        check(a.GetArray(n) is not None and np.array_equal(vtk_to_numpy(a.GetArray(n)), vtk_to_numpy(b.GetArray(n))),
              "%s %s equals the one-step's bit for bit" % (attr[3:], n))
check(chained.GetFieldData().GetArray("Map.Valid").GetValue(0) == ref.GetFieldData().GetArray("Map.Valid").GetValue(0) == 1,
      "the chain's defect step gives the one-step's Map.Valid (1)")
for proxy, port, what in ((phi1, 1, "D1"), (phi2, 1, "D2"), (h, 1, "D2'"), (cameras, 1, "the straight strip")):
    d = servermanager.Fetch(proxy, idx=port)
    check(d.GetNumberOfPoints() > 1000 and d.GetNumberOfCells() > 1000, "%s is shown (%d points)" % (what, d.GetNumberOfPoints()))

with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "surface.vtp")
    SaveData(path, proxy=surface)
    reader = TubeMapSurfaceReader(FileName=path)
    reader.UpdatePipeline()
    back = servermanager.Fetch(reader)
    orig = servermanager.Fetch(src, idx=0)
    check(back.GetNumberOfPoints() == orig.GetNumberOfPoints() and back.GetNumberOfCells() == orig.GetNumberOfCells(),
          "TubeMap Surface Reader reads the phantom surface back (%d points)" % back.GetNumberOfPoints())
    dicom = os.path.join(tmp, "dicom")
    writer = servermanager.writers.TubeMapDICOMSeriesWriter(Input=OutputPort(src, 3), FileName=dicom)
    writer.UpdatePipeline()
    vol = servermanager.Fetch(src, idx=3)
    files = sorted(os.listdir(dicom)) if os.path.isdir(dicom) else []
    check(len(files) == vol.GetDimensions()[2] and all(x.endswith(".dcm") for x in files),
          "TubeMap DICOM Series Writer writes one file per slice (%d of %d)" % (len(files), vol.GetDimensions()[2]))
