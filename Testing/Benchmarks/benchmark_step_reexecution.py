#!/usr/bin/env python3
"""Re-execution benchmark of the step pipeline (issue 18.3): how long the chain of step filters
(Examples/Python/step_by_step.py's build_chain, followed by the mesh-shaded map render of
vtkTubeMapMapRayCaster) takes to update again after a late parameter changed, as a fraction of
the full run. Prints one line per figure and ONE JSON record.

Changes timed, each after the previous (so each re-execution starts from an up-to-date chain):
  boundary    BoundaryPlacement's Clearance 0.9 -> 0.8 (the boundary's width): re-runs the
              boundary placement, the target triangulation, its Ricci flow, the harmonic map,
              the composition, the cameras and the render; not the surface's Ricci flow.
  resolution  the render's LongerSidePixels 1024 -> 1536: re-runs the render only.
Steps that ran are counted (an observer on each filter's EndEvent) and listed per change.
Target: each re-execution <= 30 % of the full run on the real 100k colon.

Case: the real colon, $TUBEMAP_DATA_DIR/gca-colon/large_intestine_100k.vtk with its midline JSON
(radius measured on the surface); --phantom uses the default phantom instead.

Usage (after `source build/tubemap-env.sh`):
  /usr/bin/python3 Testing/Benchmarks/benchmark_step_reexecution.py [--phantom] [--repeat N]
Exits 77 when the real colon is absent (and --phantom not given).
"""
import argparse
import json
import os
import sys
import time

import vtk
import tubemap

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples", "Python"))
import step_by_step  # noqa: E402

TARGET = 0.30


def build(mesh_port, centerline_port, pixels):
    chain = step_by_step.build_chain(mesh_port, centerline_port)
    chain["render"] = render = tubemap.vtkTubeMapMapRayCaster()
    render.SetInputConnection(0, chain["output_frame"].GetOutputPort(0))
    render.SetModeToMeshShading()
    render.SetLongerSidePixels(pixels)
    counts = {name: 0 for name in chain}
    for name, alg in chain.items():
        alg.AddObserver(vtk.vtkCommand.EndEvent, lambda obj, event, name=name: counts.__setitem__(name, counts[name] + 1))
    return chain, counts


def timed_update(chain, counts):
    before = dict(counts)
    t = time.monotonic()
    if chain["render"].GetExecutive().Update() != 1:
        sys.exit("benchmark_step_reexecution: the chain failed to update")
    seconds = time.monotonic() - t
    return seconds, sorted(k for k in counts if counts[k] != before[k])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--phantom", action="store_true", help="the default phantom instead of the real colon")
    ap.add_argument("--repeat", type=int, default=1, help="full chains built and timed (the best is kept)")
    args = ap.parse_args()
    if args.phantom:
        phantom = tubemap.vtkTubeMapColonPhantomSource()
        phantom.SetGenerateVolume(False)
        phantom.Update()
        ports = (phantom.GetOutputPort(phantom.SurfacePort), phantom.GetOutputPort(phantom.CenterlinePort))
        case = "phantom"
    else:
        colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
        mesh_file = os.path.join(colon, "large_intestine_100k.vtk")
        if not os.path.exists(mesh_file):
            print("SKIP: the real colon is absent (%s)" % mesh_file)
            sys.exit(77)
        mesh = tubemap.vtkTubeMapSurfaceReader()
        mesh.SetFileName(mesh_file)
        midline = tubemap.vtkTubeMapMidlineJSONReader()
        midline.SetFileName(os.path.join(colon, "large_intestine_path.json"))
        mesh.Update()
        midline.Update()  # the readers are not timed
        ports = (mesh.GetOutputPort(), midline.GetOutputPort())
        case = "real colon 100k"
    best = None
    for _ in range(max(1, args.repeat)):
        chain, counts = build(ports[0], ports[1], 1024)
        full, _ = timed_update(chain, counts)
        chain["boundary"].SetClearance(0.8)
        boundary, ran_boundary = timed_update(chain, counts)
        chain["render"].SetLongerSidePixels(1536)
        resolution, ran_resolution = timed_update(chain, counts)
        rec = {
            "full_s": round(full, 3),
            "boundary_s": round(boundary, 3), "boundary_ratio": round(boundary / full, 4),
            "boundary_steps_run": ran_boundary,
            "resolution_s": round(resolution, 3), "resolution_ratio": round(resolution / full, 4),
            "resolution_steps_run": ran_resolution,
        }
        if best is None or rec["full_s"] < best["full_s"]:
            best = rec
    best["case"] = case
    best["triangles"] = chain["cameras"].GetOutput(0).GetNumberOfCells()
    best["target_ratio"] = TARGET
    best["meets_target"] = best["boundary_ratio"] <= TARGET and best["resolution_ratio"] <= TARGET
    best["threads"] = os.environ.get("VTK_SMP_MAX_THREADS", "default")
    print("%s: full run %.2f s" % (case, best["full_s"]))
    print("%s: after the boundary width change %.2f s (%.0f %% of the full run; ran: %s)"
          % (case, best["boundary_s"], 100 * best["boundary_ratio"], ", ".join(best["boundary_steps_run"])))
    print("%s: after the render resolution change %.2f s (%.0f %% of the full run; ran: %s)"
          % (case, best["resolution_s"], 100 * best["resolution_ratio"], ", ".join(best["resolution_steps_run"])))
    print(json.dumps(best, indent=1))


if __name__ == "__main__":
    main()
