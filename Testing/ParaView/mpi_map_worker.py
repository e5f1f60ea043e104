"""The one-step map under ParaView's MPI server: run by pvbatch alone (--write REF: the serial
reference) or by `mpiexec -n N pvbatch` (--compare REF), through Testing/Scripts/run_mpi_pvbatch.py,
which also checks that no rank printed an error.

Pipeline: the surface (the coarse phantom, or the real 20k colon read with ParaView's legacy VTK
reader) and its centerline -> optionally RedistributeDataSet + ExtractSurface (the mesh spread
over the ranks as ParaView does for large data, optionally with GenerateGlobalIds first) ->
TubeMapContextPreservingMap -> TubeMapMapRayCaster (CPU, no CT). Rank 0's map and image are
written (reference) or compared bit for bit with the reference; the other ranks must hold none of
them (the data information summed over the ranks equals rank 0's own).

Not a test_*.py file: ctest registers it explicitly (Testing/CMakeLists.txt), with mpiexec."""
import argparse
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

# vtk modules of ParaView's VTK.
from paraview.vtk.util import numpy_support as ns  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
import numpy as np


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    sys.stdout.flush()
    if not cond:
        sys.exit(1)


p = argparse.ArgumentParser()
p.add_argument("--data", choices=["phantom", "colon", "imaging"], required=True,
               help="imaging: the phantom's CT -> lumen segmentation, lumen surface, centerline extraction")
p.add_argument("--redistribute", action="store_true")
p.add_argument("--global-ids", action="store_true", help="GenerateGlobalIds before RedistributeDataSet")
p.add_argument("--write", help="folder for the serial reference")
p.add_argument("--compare", help="folder of the serial reference")
p.add_argument("--connect", type=int, metavar="PORT",
               help="run as a pvpython client of a pvserver (started with mpiexec) on this port")
p.add_argument("--bad", action="store_true",
               help="give the surface as the centerline too: rank 0 alone must report the error")
p.add_argument("--screenshot", action="store_true",
               help="also show the ray-cast image and the map in render views and compare the screenshots")
p.add_argument("--unordered", action="store_true",
               help="the mesh's point order is lost (RedistributeDataSet without global ids): compare the "
               "map point by point through Position3D, within round-off, instead of bit for bit")
a = p.parse_args()

if a.connect:
    connection = Connect("localhost", a.connect)
    check(connection is not None and connection.IsRemote(), "connected to pvserver on port %d" % a.connect)
    ranks = connection.GetNumberOfDataPartitions()
else:
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("ranks: %d" % ranks)
LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=bool(a.connect), ns=globals())


def rank0(proxy):
    """Rank 0's output: its own object under pvbatch; under a client, the data fetched from the
    server (all ranks' pieces appended; the checks on the data information below show that the
    other ranks contribute nothing)."""
    if a.connect:
        return servermanager.Fetch(proxy)
    return proxy.GetClientSideObject().GetOutputDataObject(0)

if a.data == "imaging":
    pass
elif a.data == "colon":
    colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
    surface_file = os.path.join(colon, "large_intestine_20k.vtk")
    if not os.path.exists(surface_file):
        print("SKIP: the real colon is not at %s" % surface_file)
        sys.exit(77)
    mesh = LegacyVTKReader(FileNames=[surface_file])
    centerline = TubeMapMidlineJSONReader(FileName=os.path.join(colon, "large_intestine_path.json"))
else:
    src = TubeMapColonPhantom(Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=0)
    mesh, centerline = OutputPort(src, 0), OutputPort(src, 1)

if a.redistribute:
    if a.global_ids:
        mesh = GenerateGlobalIds(Input=mesh)
    red = RedistributeDataSet(Input=mesh)
    surf = ExtractSurface(Input=red)
    surf.UpdatePipeline()
    total = surf.GetDataInformation().GetNumberOfCells()
    if ranks > 1 and not a.connect:
        own = surf.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
        # Otherwise the test would not test the gathering of pieces.
        check(0 < own < total, "the mesh is spread over the ranks (rank 0 holds %d of %d cells)" % (own, total))
    mesh = surf

def screenshots(ray, cpm):
    """What ParaView shows (composited over the ranks): the ray-cast image, and the map mesh
    coloured by its side labels. Returns the pixels of each view."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    import tempfile
    out = {}
    for name, proxy, colour in (("ray-cast image", ray, ("POINTS", "RGBA")), ("map", cpm, ("POINTS", "SideLabel"))):
        view = CreateRenderView()
        view.ViewSize = [320, 320]
        view.OrientationAxesVisibility = 0
        if hasattr(view, "UseColorPaletteForBackground"):
            view.UseColorPaletteForBackground = 0
        view.Background = [0.2, 0.3, 0.4]
        view.InteractionMode = "2D"
        disp = Show(OutputPort(proxy, 0), view)
        ColorBy(disp, colour)
        if name == "ray-cast image":
            disp.MapScalars = 0
        ResetCamera(view)
        png = tempfile.mktemp(suffix=".png")
        SaveScreenshot(png, view, ImageResolution=[320, 320])
        r = vtkPNGReader()
        r.SetFileName(png)
        r.Update()
        os.unlink(png)
        pixels = ns.vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(320, 320, -1)
        background = int(np.all(pixels[:, :, :3] == pixels[0, 0, :3], axis=2).sum())
        check(background < pixels.shape[0] * pixels.shape[1] * 0.9,
              "the %s is shown (%d of %d pixels are background)" % (name, background, 320 * 320))
        out[name.replace(" ", "_").replace("-", "_")] = pixels
        Delete(view)
    return out


def bad_centerline():
    bad = TubeMapContextPreservingMap(Input=mesh, Centerline=mesh)
    bad.UpdatePipeline()
    check(bad.GetDataInformation().GetNumberOfPoints() == 0, "no rank holds a map made from a bad centerline")


def mapped():
    cpm = TubeMapContextPreservingMap(Input=mesh, Centerline=centerline)
    # The map alone first, as a user would (issue 19: rank 1 printed "the centerline input has no
    # points"), then a ray cast of it, which must not recompute it.
    t = time.time()
    cpm.UpdatePipeline()
    seconds = time.time() - t
    check(cpm.GetDataInformation().GetNumberOfCells() > 1000, "the map alone: %d triangles over all ranks (%.2f s)"
          % (cpm.GetDataInformation().GetNumberOfCells(), seconds))
    ray = TubeMapMapRayCasterCPU(Input=OutputPort(cpm, 0), Mode=2, LongerSidePixels=160)
    if not a.connect:
        executed = cpm.GetClientSideObject().GetOutputDataObject(0).GetMTime()
        ray.UpdatePipeline()
        check(cpm.GetClientSideObject().GetOutputDataObject(0).GetMTime() == executed,
              "the ray cast reused the map (not computed again)")
    ray.UpdatePipeline()
    m = rank0(cpm)
    # The image is shared out between the ranks by extent (as ParaView shows images): fetched whole.
    image = servermanager.Fetch(ray)
    check(m.GetNumberOfCells() > 1000, "rank 0 holds the map (%d triangles)" % m.GetNumberOfCells())
    check(m.GetFieldData().GetArray("Map.Valid").GetValue(0) == 1.0, "the map is valid (Map.Valid = 1)")
    info = cpm.GetDataInformation()
    check(info.GetNumberOfPoints() == m.GetNumberOfPoints() and info.GetNumberOfCells() == m.GetNumberOfCells(),
          "the other ranks hold no map (%d points over all ranks, %d on rank 0)"
          % (info.GetNumberOfPoints(), m.GetNumberOfPoints()))
    check(image.GetNumberOfPoints() > 1000, "the ray-cast image, fetched (%s)" % (image.GetDimensions(),))

    shots = screenshots(ray, cpm) if a.screenshot else {}
    if a.write:
        os.makedirs(a.write, exist_ok=True)
        for name, pixels in shots.items():
            np.save(os.path.join(a.write, name + ".npy"), pixels)
        for w, d, name in ((vtkXMLPolyDataWriter(), m, "map.vtp"), (vtkXMLImageDataWriter(), image, "image.vti")):
            w.SetInputData(d)
            w.SetDataModeToBinary()
            w.SetCompressorTypeToNone()
            w.SetFileName(os.path.join(a.write, name))
            check(w.Write() == 1, "wrote %s" % name)

    if a.compare:
        refmap = os.path.join(a.compare, "map.vtp")
        check(os.path.exists(refmap), "the serial reference exists (%s)" % refmap)
        r = vtkXMLPolyDataReader()
        r.SetFileName(refmap)
        r.Update()
        ref = r.GetOutput()
        check(info.GetNumberOfPoints() == ref.GetNumberOfPoints() and info.GetNumberOfCells() == ref.GetNumberOfCells(),
              "all ranks together hold one map, the serial run's size (%d points, %d triangles)"
              % (info.GetNumberOfPoints(), info.GetNumberOfCells()))
        if a.unordered:
            # Vertices matched through their 3D position (rounded, so that round-off does not change
            # the order; seam vertices share a position and are told apart by their map position).
            def by_position(d):
                pos = ns.vtk_to_numpy(d.GetPointData().GetArray("Position3D")).astype(np.float64)
                xy = ns.vtk_to_numpy(d.GetPoints().GetData()).astype(np.float64)
                keys = np.concatenate([np.round(pos, 4), np.round(xy, 2)], axis=1)
                order = np.lexsort(keys.T[::-1])
                return pos[order], xy[order]
            p1, x1 = by_position(m)
            p2, x2 = by_position(ref)
            check(p1.shape == p2.shape, "as many map vertices as the serial map (%s vs %s)" % (p1.shape, p2.shape))
            dp = float(np.abs(p1 - p2).max())
            check(dp <= 1e-6 * float(np.abs(p2).max()), "the map's vertices are the serial map's (max |diff| in 3D %.3g)" % dp)
            extent = float(np.abs(x2).max())
            diff = float(np.abs(x1 - x2).max())
            check(diff <= 1e-6 * extent, "the map's points match the serial run's within round-off (max |diff| %.3g)" % diff)
            check(m.GetNumberOfCells() == ref.GetNumberOfCells(), "as many triangles as the serial map")
        else:
            x = ns.vtk_to_numpy(m.GetPoints().GetData())
            y = ns.vtk_to_numpy(ref.GetPoints().GetData())
            same = x.shape == y.shape and x.dtype == y.dtype and np.array_equal(x.view(np.uint8), y.view(np.uint8))
            check(same, "the map's points are bit-identical to the serial run's (%s vs %s%s)"
                  % (x.shape, y.shape, "" if x.shape != y.shape else ", max |diff| %.3g" % float(np.abs(x - y).max())))
            cx = ns.vtk_to_numpy(m.GetPolys().GetConnectivityArray())
            cy = ns.vtk_to_numpy(ref.GetPolys().GetConnectivityArray())
            check(np.array_equal(cx, cy), "the map's triangles are the serial run's")
        for name, pixels in shots.items():
            ref_pixels = np.load(os.path.join(a.compare, name + ".npy"))
            differ = int(np.any(pixels != ref_pixels, axis=2).sum()) if pixels.shape == ref_pixels.shape else -1
            check(0 <= differ <= pixels.shape[0] * pixels.shape[1] // 200,
                  "ParaView shows the %s as in the serial run (%d of %d pixels differ)"
                  % (name, differ, pixels.shape[0] * pixels.shape[1]))
        ri = vtkXMLImageDataReader()
        ri.SetFileName(os.path.join(a.compare, "image.vti"))
        ri.Update()
        si = ns.vtk_to_numpy(image.GetPointData().GetScalars())
        sr = ns.vtk_to_numpy(ri.GetOutput().GetPointData().GetScalars())
        same = si.shape == sr.shape and np.array_equal(si, sr)
        if a.unordered:
            # The map differs from the serial one by round-off, so a pixel on an edge may too.
            differ = int(np.any(si != sr, axis=1).sum()) if si.shape == sr.shape else -1
            check(0 <= differ <= si.shape[0] // 100, "the ray-cast image is the serial run's (%d pixels differ)" % differ)
        else:
            check(same, "the ray-cast image equals the serial run's")


def imaging():
    """From CT to surface and centerline under MPI: the surface and centerline on rank 0 only, all
    three equal to the serial run's (point coordinates or voxel values summed, and counted)."""
    import json
    src = TubeMapColonPhantom(Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=1, VolumeSpacing=1.5)
    seg = TubeMapLumenSegmentation(Input=OutputPort(src, 3))
    surf = TubeMapLumenSurface(Input=seg, Volume=OutputPort(src, 3))
    cl = TubeMapCenterlineExtraction(Input=seg)
    got = {}
    for name, proxy in (("segmentation", seg), ("surface", surf), ("centerline", cl)):
        proxy.UpdatePipeline()
        if name == "segmentation":
            # An image is shared out by extent (here the whole mask on every rank, which the
            # surface filter asks for): fetched whole.
            d = servermanager.Fetch(proxy)
            n = d.GetNumberOfPoints()
            check(n > 0, "the %s, fetched (%s)" % (name, d.GetDimensions()))
        else:
            d = rank0(proxy)
            n = d.GetNumberOfPoints()
            check(n > 0, "rank 0 holds the %s (%d points)" % (name, n))
            check(proxy.GetDataInformation().GetNumberOfPoints() == n, "the other ranks hold no %s" % name)
        values = d.GetPoints().GetData() if d.IsA("vtkPointSet") else d.GetPointData().GetScalars()
        got[name] = [n, float(ns.vtk_to_numpy(values).astype(np.float64).sum())]
    if a.write:
        os.makedirs(a.write, exist_ok=True)
        with open(os.path.join(a.write, "imaging.json"), "w") as f:
            json.dump(got, f)
    if a.compare:
        with open(os.path.join(a.compare, "imaging.json")) as f:
            ref = json.load(f)
        for name in got:
            check(got[name] == ref[name], "the %s is the serial run's (%s vs %s)" % (name, got[name], ref[name]))


# (No sys.exit on success: pvbatch under mpiexec must end the script normally to finalize MPI.)
if a.bad:
    bad_centerline()
elif a.data == "imaging":
    imaging()
else:
    mapped()
print("ok: done")
