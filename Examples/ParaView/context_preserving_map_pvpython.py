"""The context preserving map in ParaView's Python (pvpython or pvbatch), with the TubeMap plugin:
the 3D surface and the rendered map side by side, the phantom's polyps placed on the map by the
navigation filter, and a screenshot.

    pvpython Examples/ParaView/context_preserving_map_pvpython.py --plugin PATH/TubeMap.so --out map.png
    pvpython ... --mesh large_intestine_100k.vtk --midline large_intestine_path.json --out colon.png
    pvpython ... --server localhost:11111 ...     # run everything on a pvserver (client-server)

Without --mesh/--midline it uses the synthetic phantom (coarse: 4 mm rings, 32 vertices per ring,
with its CT at 1.5 mm; the map then takes a few seconds). --plugin defaults to $TUBEMAP_PLUGIN
(source build-*/tubemap-env.sh sets PV_PLUGIN_PATH; then LoadDistributedPlugin finds it too).
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--plugin", default=os.environ.get("TUBEMAP_PLUGIN"), help="path of TubeMap.so")
ap.add_argument("--mesh", help="closed surface (.vtk legacy polydata)")
ap.add_argument("--midline", help="GCA midline JSON")
ap.add_argument("--server", help="host:port of a running pvserver (default: run here)")
ap.add_argument("--resolution", type=int, default=1024, help="map image pixels along its longer side")
ap.add_argument("--out", default="map.png", help="screenshot to write")
args = ap.parse_args()
if not args.plugin:
    sys.exit("context_preserving_map_pvpython: give --plugin or set TUBEMAP_PLUGIN")
if args.server:
    host, port = args.server.rsplit(":", 1)
    Connect(host, int(port))
# On a server connection the plugin must be loaded there (remote=True): the filters run there.
LoadPlugin(args.plugin, remote=bool(args.server), ns=globals())

polyps = volume = None
if args.mesh:
    surface = LegacyVTKReader(FileNames=[args.mesh])
    centerline = TubeMapMidlineJSONReader(FileName=args.midline)
    cpm = TubeMapContextPreservingMap(Input=surface, Centerline=centerline)
    surface_port = surface
else:
    phantom = TubeMapColonPhantom(Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=1, VolumeSpacing=1.5)
    surface_port, volume, polyps = OutputPort(phantom, 0), OutputPort(phantom, 3), OutputPort(phantom, 2)
    # Supine view plane from the CT's header (ViewMode "From Input").
    cpm = TubeMapContextPreservingMap(Input=surface_port, Centerline=OutputPort(phantom, 1),
                                      ViewSource=volume, ViewMode=4)
cpm.UpdatePipeline()
print("map: %d triangles" % cpm.GetDataInformation().GetNumberOfCells())

# The rendered map (paper section 5.3): through the CT when there is one, else the shaded mesh.
if volume is not None:
    ray = TubeMapMapRayCasterCPU(Input=OutputPort(cpm, 0), Volume=volume, LongerSidePixels=args.resolution)
else:
    ray = TubeMapMapRayCasterCPU(Input=OutputPort(cpm, 0), Mode=2, LongerSidePixels=args.resolution)

layout = CreateLayout("TubeMap")
left = CreateRenderView()
right = CreateRenderView()
AssignViewToLayout(view=left, layout=layout, hint=0)
layout.SplitHorizontal(0, 0.5)
AssignViewToLayout(view=right, layout=layout, hint=2)
for v in (left, right):
    v.OrientationAxesVisibility = 0
    if hasattr(v, "UseColorPaletteForBackground"):
        v.UseColorPaletteForBackground = 0
    v.Background = [0.1, 0.1, 0.12]

s = Show(surface_port, left)
s.ColorArrayName = ["POINTS", ""]
s.DiffuseColor = [0.93, 0.66, 0.58]
s.Opacity = 0.6
m = Show(ray, right)
ColorBy(m, ("POINTS", "RGBA"))
m.MapScalars = 0
right.InteractionMode = "2D"

if polyps is not None:
    # The navigation link: where each polyp is on the map (and, Mode "Map To Surface", back).
    nav = TubeMapMapNavigation(Input=OutputPort(cpm, 0), Points=polyps, Mode=0)
    lifted = Transform(Input=nav)
    lifted.Transform.Translate = [0, 0, 1]  # above the map image
    for src, view in ((polyps, left), (lifted, right)):
        d = Show(src, view)
        d.SetRepresentationType("Points")
        d.RenderPointsAsSpheres = 1
        d.PointSize = 12
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = [1.0, 0.9, 0.1]
    placed = servermanager.Fetch(nav)  # three points: cheap even from a server
    for i in range(placed.GetNumberOfPoints()):
        print("polyp %d on the map at (%.1f, %.1f) mm" % ((i,) + placed.GetPoint(i)[:2]))

# The 3D view from the patient's front (LPS: the viewer at -y, head up), the map from above.
left.CameraPosition, left.CameraFocalPoint, left.CameraViewUp = [0, -1, 0], [0, 0, 0], [0, 0, 1]
ResetCamera(left)
ResetCamera(right)
SaveScreenshot(args.out, layout, ImageResolution=[1600, 700])
print("wrote %s" % args.out)
