"""The step pipeline pays: after a change of a late parameter only the steps downstream of it run
again. RequestData calls are counted per filter (an observer on EndEvent, which the executive
fires once per execution). In the chain of Examples/Python/step_by_step.py on the phantom:
- a first update runs every step once;
- a second update with nothing changed runs nothing;
- the boundary's width (BoundaryPlacement's Clearance) changed: the boundary placement and the
  section-5 steps after it run again, but not the surface's Ricci flow (phi1, the most
  expensive step), the correspondence, the skeleton radius, the slicing, the skeleton layout, the
  repair or the validation; and the map
  did change (the boundary moved);
- the render resolution changed (the mesh-shaded map image of vtkTubeMapMapRayCaster after the
  chain): only the rendering runs again;
- the target's minimum angle changed: from the target triangulation on, the boundary placement
  not either.
Prints the full run's and the re-execution's seconds (on the real 100k colon too when
../shared/data has it; the issue's target: re-execution <= 30 % of the full run there)."""
import os
import sys
import time

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import tubemap

from tubemap_testing import check, phantom_source

sys.path.insert(0, os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python"))
import step_by_step  # noqa: E402

EARLY = ("frame", "validation", "repair", "refinement", "fit", "radius", "layout", "slicing", "correspondence",
         "skeleton_radius", "ricci_surface")
AFTER_BOUNDARY = ("boundary", "triangulation", "ricci_target", "harmonic", "composition", "cameras", "defects", "output_frame",
                  "render")


def counted_chain(mesh_port, centerline_port):
    chain = step_by_step.build_chain(mesh_port, centerline_port)
    # The rendering after the map (section 5.3): the mesh-shaded map image.
    chain["render"] = render = tubemap.vtkTubeMapMapRayCaster()
    render.SetInputConnection(0, chain["output_frame"].GetOutputPort(0))
    render.SetModeToMeshShading()
    render.SetLongerSidePixels(256)
    counts = {name: 0 for name in chain}
    for name, alg in chain.items():
        def bump(obj, event, name=name):
            counts[name] += 1
        alg.AddObserver(vtk.vtkCommand.EndEvent, bump)
    return chain, counts


def update(chain):
    t = time.time()
    check(chain["render"].GetExecutive().Update() == 1, "the chain updates")
    return time.time() - t


def map_points(chain):
    return vtk_to_numpy(chain["cameras"].GetOutput(0).GetPoints().GetData()).copy()


def run(name, mesh_port, centerline_port, target_ratio=None):
    chain, counts = counted_chain(mesh_port, centerline_port)
    full = update(chain)
    check(all(c == 1 for c in counts.values()), "%s: the first update runs every step once (%s)" % (name, counts))
    before = map_points(chain)

    update(chain)
    check(all(c == 1 for c in counts.values()), "%s: an update with nothing changed runs nothing (%s)" % (name, counts))

    chain["boundary"].SetClearance(0.8)
    rerun = update(chain)
    for step in EARLY:
        check(counts[step] == 1, "%s: the boundary width change does not re-run %s (%d runs)" % (name, step, counts[step]))
    for step in AFTER_BOUNDARY:
        check(counts[step] == 2, "%s: the boundary width change re-runs %s (%d runs)" % (name, step, counts[step]))
    after = map_points(chain)
    check(before.shape == after.shape and not np.array_equal(before, after),
          "%s: the map changed with the boundary (largest move %.3f mm)"
          % (name, np.abs(after - before).max() if before.shape == after.shape else -1))
    print("figure: %s: full run %.2f s, re-execution after the boundary change %.2f s (%.0f %%)"
          % (name, full, rerun, 100 * rerun / full))
    if target_ratio is not None:
        check(rerun <= target_ratio * full, "%s: re-execution is at most %.0f %% of the full run (%.0f %%)"
              % (name, 100 * target_ratio, 100 * rerun / full))

    image = chain["render"].GetOutput()
    check(image.GetDimensions()[0] == 256 or image.GetDimensions()[1] == 256, "%s: the map image is 256 pixels long" % name)
    chain["render"].SetLongerSidePixels(384)
    update(chain)
    check(counts["render"] == 3 and all(counts[k] == 2 for k in AFTER_BOUNDARY[:-1]) and
          all(counts[k] == 1 for k in EARLY),
          "%s: a new render resolution re-runs only the rendering (%s)" % (name, counts))
    image = chain["render"].GetOutput()
    check(max(image.GetDimensions()[:2]) == 384, "%s: the image has the new resolution" % name)
    counts["render"] -= 1  # the counts below are those of the map's steps

    chain["triangulation"].SetMinAngle(18.0)
    update(chain)
    check(counts["boundary"] == 2 and counts["ricci_surface"] == 1,
          "%s: the target angle change re-runs neither the boundary nor phi1" % name)
    for step in AFTER_BOUNDARY[1:]:
        check(counts[step] == 3, "%s: the target angle change re-runs %s (%d runs)" % (name, step, counts[step]))


phantom = phantom_source(GenerateVolume=False)
run("phantom", phantom.GetOutputPort(phantom.SurfacePort), phantom.GetOutputPort(phantom.CenterlinePort))

colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
if os.path.exists(os.path.join(colon, "large_intestine_100k.vtk")):
    mesh = tubemap.vtkTubeMapSurfaceReader()
    mesh.SetFileName(os.path.join(colon, "large_intestine_100k.vtk"))
    midline = tubemap.vtkTubeMapMidlineJSONReader()
    midline.SetFileName(os.path.join(colon, "large_intestine_path.json"))
    run("real colon", mesh.GetOutputPort(), midline.GetOutputPort(), target_ratio=0.3)
else:
    print("note: the real colon is absent (%s); its timing was not measured" % colon)
