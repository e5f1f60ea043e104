#!/usr/bin/env python3
"""The context preserving map built filter by filter, one VTK filter per step of the paper,
every intermediate written to a folder.

    /usr/bin/python3 Examples/Python/step_by_step.py --mesh surface.vtp --centerline centerline.vtp --out DIR
    /usr/bin/python3 Examples/Python/step_by_step.py --out DIR        # the default phantom

The chain (each name is a vtkTubeMap filter; the one-step vtkTubeMapContextPreservingMap runs
the same core functions with the same defaults, so DIR/map.vtp equals `tubemap map`'s map.vtp):

    InputFrame (mm, near the origin) -> MeshValidation (non-manifold repair) -> TopologyRepair -> LongEdgeRefinement   (section 4.1: clean, genus 0, no needles)
    centerline -> CenterlineFit (inside the surface, in order; tails trimmed, a zigzag smoothed)
               -> CenterlineRadius (when it has none: measured, 4.3)
               -> SkeletonLayout (resample, project, lengthen, untangle, smooth, space: section 3)
    SurfaceSlicing -> SkeletalCorrespondence (4.2) -> SkeletonRadius (4.3)
                   -> BoundaryPlacement (the 2D boundary, eq. 4: 4.4)
    SurfaceSlicing -> SurfaceRicciFlow (phi1, 5.1)
    BoundaryPlacement -> TargetTriangulation -> TargetRicciFlow (S2, phi2, 5.2)
    HarmonicRectangleMap (h: D2 -> D2') -> MapComposition (f = phi2^-1 o h o phi1)
    MapCameras (section 5.3) -> MapDefects (Map.Valid) -> OutputFrame (back in the input's units and frame) -> map.vtp

Written to DIR: validated.vtp, repaired.vtp, centerline.vtp (with Radius), skeleton2d.vtp, centerline3d.vtp, sliced.vtp
(the disk), correspondence.vtp (the disk with SkeletonIndex), skeleton_radius.vtp (the 3D
centerline with EstimatedRadius), boundary.vtp (the polygon), surface_rectangle.vtp (D1), target.vtp (S2),
target_rectangle.vtp (D2), deformed_target.vtp (D2'), composed.vtp, straight.vtp and map.vtp.
It prints one JSON line with the number of triangles and the seconds per step.

InputFrame and OutputFrame at both ends do the one-step filter's unit scaling (a mesh in metres)
and local frame (a mesh far from the origin), MeshValidation's RepairNonManifold its repair of
isolated non-manifold edges and vertices, and MapDefects its defect list (Map.Valid). The
intermediates other than map.vtp stay in the frame (mm, near the origin).
Environment: PYTHONPATH must hold the tubemap package (source build/tubemap-env.sh).
"""
import argparse
import functools
import json
import os
import sys
import time

import vtk
import tubemap
import tubemap_example


def build_chain(mesh_port, centerline_port):
    """The step filters connected into one pipeline; returns them by name (nothing is run).
    mesh_port: the closed surface (mm); centerline_port: its centerline (Radius optional)."""
    f = {}
    # The frame the map is computed in: mm near the origin (a mesh in metres is scaled, one far
    # away moved), as the one-step map; vtkTubeMapOutputFrame brings the map back at the end.
    f["frame"] = fr = tubemap.vtkTubeMapInputFrame()
    fr.SetInputConnection(0, mesh_port)
    fr.SetInputConnection(1, centerline_port)
    mesh_port, centerline_port = fr.GetOutputPort(0), fr.GetOutputPort(1)
    f["validation"] = v = tubemap.vtkTubeMapMeshValidation()
    v.SetInputConnection(mesh_port)
    v.SetRepairNonManifold(True)  # isolated non-manifold edges and vertices, as the one-step map
    f["repair"] = rep = tubemap.vtkTubeMapTopologyRepair()
    rep.SetInputConnection(v.GetOutputPort())
    # Needles of decimated meshes bisected (the one-step map does it after its repair).
    f["refinement"] = r = tubemap.vtkTubeMapLongEdgeRefinement()
    r.SetInputConnection(rep.GetOutputPort())
    # The centerline checked against the surface (tails outside trimmed, a zigzag smoothed).
    f["fit"] = fit = tubemap.vtkTubeMapCenterlineFit()
    fit.SetInputConnection(0, r.GetOutputPort())
    fit.SetInputConnection(1, centerline_port)
    # The radius for the layout's spacing: the centerline's own, or measured on the surface.
    f["radius"] = rad = tubemap.vtkTubeMapCenterlineRadius()
    rad.SetInputConnection(0, r.GetOutputPort())
    rad.SetInputConnection(1, fit.GetOutputPort())
    f["layout"] = lay = tubemap.vtkTubeMapSkeletonLayout()
    lay.SetInputConnection(rad.GetOutputPort())
    f["slicing"] = s = tubemap.vtkTubeMapSurfaceSlicing()
    s.SetInputConnection(0, r.GetOutputPort())
    s.SetInputConnection(1, lay.GetOutputPort(1))  # the resampled 3D centerline
    # Correspondence (4.2) and radius (4.3) as their own steps: a change of the boundary's
    # parameters re-runs neither.
    f["correspondence"] = co = tubemap.vtkTubeMapSkeletalCorrespondence()
    co.SetInputConnection(0, s.GetOutputPort())
    co.SetInputConnection(1, lay.GetOutputPort(1))
    f["skeleton_radius"] = sr = tubemap.vtkTubeMapSkeletonRadius()
    sr.SetInputConnection(0, co.GetOutputPort())
    sr.SetInputConnection(1, lay.GetOutputPort(1))
    f["boundary"] = b = tubemap.vtkTubeMapBoundaryPlacement()
    b.SetInputConnection(0, co.GetOutputPort())  # uses its correspondence
    b.SetInputConnection(1, sr.GetOutputPort())  # uses its EstimatedRadius
    b.SetInputConnection(2, lay.GetOutputPort(0))
    f["ricci_surface"] = phi1 = tubemap.vtkTubeMapSurfaceRicciFlow()
    # From the slicing, not the boundary placement: a boundary change must not re-run phi1.
    phi1.SetInputConnection(s.GetOutputPort())
    f["triangulation"] = t = tubemap.vtkTubeMapTargetTriangulation()
    t.SetInputConnection(b.GetOutputPort(1))
    f["ricci_target"] = phi2 = tubemap.vtkTubeMapTargetRicciFlow()
    phi2.SetInputConnection(t.GetOutputPort())
    f["harmonic"] = h = tubemap.vtkTubeMapHarmonicRectangleMap()
    h.SetInputConnection(0, phi2.GetOutputPort(0))
    h.SetInputConnection(1, phi1.GetOutputPort(0))
    f["composition"] = c = tubemap.vtkTubeMapMapComposition()
    c.SetInputConnection(0, phi1.GetOutputPort(0))
    c.SetInputConnection(1, h.GetOutputPort(0))
    f["cameras"] = cam = tubemap.vtkTubeMapMapCameras()
    cam.SetInputConnection(0, c.GetOutputPort())
    cam.SetInputConnection(1, b.GetOutputPort(2))  # 3D centerline and measured radius
    cam.SetInputConnection(2, b.GetOutputPort(1))  # the correspondence on the polygon
    # Map.Valid and the defect list, in the frame (arc lengths in mm), as the one-step map.
    f["defects"] = d = tubemap.vtkTubeMapMapDefects()
    d.SetInputConnection(0, cam.GetOutputPort(0))
    d.SetInputConnection(1, lay.GetOutputPort(0))
    d.SetInputConnection(2, b.GetOutputPort(1))
    d.SetInputConnection(3, h.GetOutputPort(0))
    f["output_frame"] = out = tubemap.vtkTubeMapOutputFrame()
    out.SetInputConnection(0, d.GetOutputPort(0))
    out.SetInputConnection(1, fr.GetOutputPort(1))  # the frame
    out.SetInputConnection(2, lay.GetOutputPort(0))  # the view plane
    return f


# (file name, filter name, output port) of every intermediate written by main().
INTERMEDIATES = [
    ("validated.vtp", "validation", 0), ("repaired.vtp", "refinement", 0), ("centerline.vtp", "radius", 0),
    ("skeleton2d.vtp", "layout", 0), ("centerline3d.vtp", "layout", 1),
    ("sliced.vtp", "boundary", 0), ("correspondence.vtp", "correspondence", 0),
    ("skeleton_radius.vtp", "skeleton_radius", 0), ("boundary.vtp", "boundary", 1),
    ("surface_rectangle.vtp", "ricci_surface", 1), ("target.vtp", "triangulation", 0),
    ("target_rectangle.vtp", "ricci_target", 1), ("deformed_target.vtp", "harmonic", 1),
    ("composed.vtp", "composition", 0), ("straight.vtp", "cameras", 1), ("map.vtp", "output_frame", 0),
]


# Updates an algorithm; exits with the filter's own error message when it fails.
run = functools.partial(tubemap_example.run, program="step_by_step")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", help="closed surface mesh, mm (.vtp .vtk .stl .obj .ply; default: the phantom)")
    ap.add_argument("--centerline", help="its centerline: a polyline file (Radius array optional) or a midline .json")
    ap.add_argument("--out", required=True, help="output folder")
    args = ap.parse_args()
    if bool(args.mesh) != bool(args.centerline):
        ap.error("--mesh and --centerline go together")
    if args.mesh:
        readers = []
        for path, what in ((args.mesh, "mesh"), (args.centerline, "centerline")):
            if not os.path.exists(path):
                sys.exit("step_by_step: %s file '%s' does not exist" % (what, path))
            rd = (tubemap.vtkTubeMapMidlineJSONReader() if path.lower().endswith(".json")
                  else tubemap.vtkTubeMapSurfaceReader())
            rd.SetFileName(path)
            run(rd, "reading the %s" % what)
            readers.append(rd)
        mesh_port, centerline_port = readers[0].GetOutputPort(), readers[1].GetOutputPort()
    else:
        phantom = tubemap.vtkTubeMapColonPhantomSource()
        phantom.SetGenerateVolume(False)
        run(phantom, "phantom")
        mesh_port = phantom.GetOutputPort(phantom.SurfacePort)
        centerline_port = phantom.GetOutputPort(phantom.CenterlinePort)
    chain = build_chain(mesh_port, centerline_port)
    seconds = {}
    for name, alg in chain.items():  # in pipeline order: each Update runs one step
        t = time.time()
        run(alg, name)
        seconds[name] = round(time.time() - t, 3)
    os.makedirs(args.out, exist_ok=True)
    for file_name, name, port in INTERMEDIATES:
        w = vtk.vtkXMLPolyDataWriter()
        w.SetInputData(chain[name].GetOutputDataObject(port))
        w.SetFileName(os.path.join(args.out, file_name))
        w.SetDataModeToBinary()
        if not w.Write():
            sys.exit("step_by_step: could not write %s" % w.GetFileName())
    m = chain["output_frame"].GetOutputDataObject(0)
    print(json.dumps({"triangles": m.GetNumberOfCells(), "seconds": seconds,
                      "files": [x[0] for x in INTERMEDIATES]}))


if __name__ == "__main__":
    main()
