"""The reading layout in ParaView's Python (pvpython or pvbatch), with the TubeMap plugin (issue 23
item 4): the rendered map, the endoluminal 3D view and the axial, coronal and sagittal planes of
the CT in one layout, all set to one map point through the plugin's navigation filter, and a
screenshot. What TubeMapViewer --reading does interactively (Examples/Cxx/vtkTubeMapReadingViews.h).

    pvbatch Examples/ParaView/reading_layout_pvpython.py --plugin PATH/TubeMap.so --out reading.png
    pvbatch ... --map-point U,V         # that map point (mm, the map's coordinates)
    pvbatch ... --patch K               # the K-th largest unseen patch of the fly-through (1 = largest)
    pvbatch ... --state state.json      # the views as set: map point, surface point, cameras, planes

The current point: the map point goes through TubeMap Map Navigation (Map To Surface) to its
surface point and camera (the skeleton point); the 3D view's camera sits at that camera looking at
the surface point, each CT plane is a Slice through the surface point, the map marker is the
surface point taken back to the map (Surface To Map). With --patch the point is an unseen patch of
TubeMap Wall Coverage (its UnseenPatches output: wall point, camera, map position) on the
fly-through of TubeMap Fly Through Path. Without --map-point or --patch: the middle map triangle.

The input is the synthetic phantom with its CT (coarse: 4 mm rings, 32 vertices per ring, CT at
1.5 mm). --plugin defaults to $TUBEMAP_PLUGIN.
"""
import argparse
import json
import os
import sys

import paraview.simple
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--plugin", default=os.environ.get("TUBEMAP_PLUGIN"), help="path of TubeMap.so")
ap.add_argument("--map-point", help="U,V: the map point to show (mm)")
ap.add_argument("--patch", type=int, help="show the K-th largest unseen patch (1 = largest)")
ap.add_argument("--resolution", type=int, default=768, help="map image pixels along its longer side")
ap.add_argument("--out", default="reading.png", help="screenshot to write")
ap.add_argument("--state", help="JSON file for the views' state")
args = ap.parse_args()
if not args.plugin:
    sys.exit("reading_layout_pvpython: give --plugin or set TUBEMAP_PLUGIN")
if args.map_point and args.patch:
    sys.exit("reading_layout_pvpython: give --map-point or --patch, not both")
LoadPlugin(args.plugin, remote=False, ns=globals())
# The cameras are set below; the first render must not reset them.
paraview.simple._DisableFirstRenderCameraReset()

phantom = TubeMapColonPhantom(Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=1, VolumeSpacing=1.5)
surface, centerline, volume = OutputPort(phantom, 0), OutputPort(phantom, 1), OutputPort(phantom, 3)
cpm = TubeMapContextPreservingMap(Input=surface, Centerline=centerline, ViewSource=volume, ViewMode=4)
# Updated before the ray caster is made: its properties' defaults are read from the map then
# (made on an un-updated map, it draws nothing).
cpm.UpdatePipeline()
ray = TubeMapMapRayCasterCPU(Input=OutputPort(cpm, 0), Volume=volume, LongerSidePixels=args.resolution)


def navigate(points, mode):
    """TubeMap Map Navigation of `points` (a proxy): the fetched output's first point and its
    point data (SurfacePoint, MapPosition, CameraPosition, NavigationValid)."""
    nav = TubeMapMapNavigation(Input=OutputPort(cpm, 0), Points=points, Mode=mode)
    out = servermanager.Fetch(nav)
    pd = out.GetPointData()
    if out.GetNumberOfPoints() != 1 or pd.GetArray("NavigationValid").GetValue(0) != 1:
        sys.exit("reading_layout_pvpython: the point is not on the map")
    get = lambda n: list(pd.GetArray(n).GetTuple3(0))
    return nav, {"surface": get("SurfacePoint"), "map": get("MapPosition")[:2], "camera": get("CameraPosition")}


patch = None
if args.patch:
    fly = TubeMapFlyThroughPath(Input=centerline, Wall=surface)
    coverage = TubeMapWallCoverage(Input=OutputPort(cpm, 0), Antegrade=OutputPort(fly, 0),
                                   Retrograde=OutputPort(fly, 1), MinPatchArea=10.0)
    patches = servermanager.Fetch(coverage, idx=1)  # one point per patch: cheap
    n = patches.GetNumberOfPoints()
    if not 1 <= args.patch <= n:
        sys.exit("reading_layout_pvpython: --patch %d: there are %d unseen patches" % (args.patch, n))
    k = args.patch - 1
    pd = patches.GetPointData()
    patch = {"index": k, "count": n, "area_mm2": pd.GetArray("UnseenPatchArea").GetValue(k),
             "position_3d": list(patches.GetPoint(k)), "map_xy": list(pd.GetArray("MapPosition").GetTuple3(k))[:2],
             "camera_position": list(pd.GetArray("CameraPosition").GetTuple3(k))}
    uv = patch["map_xy"]
    print("unseen patch %d of %d: %.0f mm2" % (k + 1, n, patch["area_mm2"]))
elif args.map_point:
    uv = [float(x) for x in args.map_point.split(",")]
    if len(uv) != 2:
        sys.exit("reading_layout_pvpython: --map-point needs U,V")
else:
    m = servermanager.Fetch(OutputPort(cpm, 0))
    cell = m.GetCell(m.GetNumberOfCells() // 2)
    uv = [sum(m.GetPoint(cell.GetPointId(i))[j] for i in range(3)) / 3 for j in range(2)]

# Map -> surface point and camera; with a patch, its own wall point and camera.
query = PointSource(Center=[uv[0], uv[1], 0.0], NumberOfPoints=1, Radius=0.0)
_, here = navigate(query, 2)
if patch is not None:
    here["surface"], here["camera"] = patch["position_3d"], patch["camera_position"]
s = here["surface"]
# The map marker: the surface point back on the map.
marker = PointSource(Center=s, NumberOfPoints=1, Radius=0.0)
on_map, back = navigate(marker, 0)

layout = CreateLayout("TubeMap reading")
views = {name: CreateRenderView() for name in ("map", "endoluminal", "axial", "coronal", "sagittal")}
# Top: map (0.6) | endoluminal; bottom: the three planes. Cell ids of ParaView's binary layout tree.
layout.SplitVertical(0, 0.5)
layout.SplitHorizontal(1, 0.6)
layout.SplitHorizontal(2, 1.0 / 3)
layout.SplitHorizontal(6, 0.5)
for name, cell in (("map", 3), ("endoluminal", 4), ("axial", 5), ("coronal", 13), ("sagittal", 14)):
    v = views[name]
    AssignViewToLayout(view=v, layout=layout, hint=cell)
    v.OrientationAxesVisibility = 0
    if hasattr(v, "UseColorPaletteForBackground"):
        v.UseColorPaletteForBackground = 0
    v.Background = [0.1, 0.1, 0.12]


def dot(d, size, colour):
    d.SetRepresentationType("Points")
    d.RenderPointsAsSpheres = 1
    d.PointSize = size
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = colour


def marker_towards(view_from, radius, view, lift):
    """The current point's marker, a sphere `lift` mm from the point towards the camera at
    `view_from` (on the line of sight, so on the same pixel; on the wall or on the plane it
    would be half hidden by them)."""
    d = [view_from[i] - s[i] for i in range(3)]
    n = sum(x * x for x in d) ** 0.5
    ball = Show(Sphere(Center=[s[i] + lift * d[i] / n for i in range(3)], Radius=radius), view)
    ball.ColorArrayName = ["POINTS", ""]
    ball.AmbientColor = ball.DiffuseColor = [1.0, 0.9, 0.1]


# The map with the marker above it.
m = Show(ray, views["map"])
ColorBy(m, ("POINTS", "RGBA"))
m.MapScalars = 0
lifted = Transform(Input=on_map)
lifted.Transform.Translate = [0, 0, 1]
dot(Show(lifted, views["map"]), 20, [1.0, 0.9, 0.1])
views["map"].InteractionMode = "2D"

# The endoluminal view: the wall, the camera at the point's camera looking at the point.
e = Show(surface, views["endoluminal"])
e.ColorArrayName = ["POINTS", ""]
e.DiffuseColor = [0.93, 0.66, 0.58]
marker_towards(here["camera"], 1.0, views["endoluminal"], 1.0)
ev = views["endoluminal"]
ev.CameraPosition, ev.CameraFocalPoint, ev.CameraViewAngle = here["camera"], s, 80
d = [s[i] - here["camera"][i] for i in range(3)]
ev.CameraViewUp = [0, 1, 0] if abs(d[2]) > 0.9 * sum(x * x for x in d) ** 0.5 else [0, 0, 1]

# The CT planes through the point (Slice: exact, not snapped to a voxel), seen face on.
scalars = volume.PointData.keys()[0]
lo, hi = volume.PointData[scalars].GetRange()
planes = {}
for name, normal, up in (("axial", [0, 0, 1], [0, 1, 0]), ("coronal", [0, 1, 0], [0, 0, 1]),
                         ("sagittal", [1, 0, 0], [0, 0, 1])):
    cut = Slice(Input=volume)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = s
    cut.SliceType.Normal = normal
    planes[name] = cut
    v = views[name]
    c = Show(cut, v)
    ColorBy(c, ("POINTS", scalars))
    lut = GetColorTransferFunction(scalars)
    lut.ApplyPreset("Grayscale", True)
    lut.RescaleTransferFunction(lo, hi)
    v.CameraPosition = [s[i] + 500 * normal[i] for i in range(3)]
    marker_towards(v.CameraPosition, 1.5, v, 20.0)
    v.CameraFocalPoint, v.CameraViewUp = s, up
    v.CameraParallelProjection = 1
    v.CameraParallelScale = 80

# The map from above, fitted to its view (0.6 x 0.5 of the 1500 x 1000 layout: aspect 1.8).
b = ray.GetDataInformation().GetBounds()
mv = views["map"]
mv.CameraFocalPoint = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, 0.0]
mv.CameraPosition = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, 1000.0]
mv.CameraViewUp = [0, 1, 0]
mv.CameraParallelProjection = 1
mv.CameraParallelScale = 0.52 * max(b[3] - b[2], (b[1] - b[0]) / 1.8)
SaveScreenshot(args.out, layout, ImageResolution=[1500, 1000])
print("wrote %s" % args.out)

if args.state:
    state = {"map_point": uv, "surface_point": s, "map_marker": back["map"], "patch": patch,
             "camera": {"position": list(ev.CameraPosition), "focal_point": list(ev.CameraFocalPoint)},
             "slices": []}
    for name, cut in planes.items():
        # The plane as computed: its points (on the plane?) and bounds (around the point?).
        out = servermanager.Fetch(cut)
        pts = [out.GetPoint(i) for i in range(0, out.GetNumberOfPoints(), max(1, out.GetNumberOfPoints() // 500))]
        normal = list(cut.SliceType.Normal)
        off = max(abs(sum((p[i] - s[i]) * normal[i] for i in range(3))) for p in pts) if pts else None
        state["slices"].append({"name": name, "normal": normal, "points": out.GetNumberOfPoints(),
                                "max_distance_from_plane": off, "bounds": list(out.GetBounds()),
                                "camera_focal_point": list(views[name].CameraFocalPoint)})
    with open(args.state, "w") as f:
        json.dump(state, f, indent=2)
