#!/usr/bin/env python3
"""The whole context preserving map in a VTK Python script: surface + centerline (+ CT) -> map
-> rendered map PNG, and the phantom's polyps placed on the map with the navigation filter.

    /usr/bin/python3 Examples/Python/context_preserving_map.py --out OUT            # the phantom
    /usr/bin/python3 Examples/Python/context_preserving_map.py --mesh surface.vtk \\
        --centerline path.json [--volume ct.nii.gz | --dicom DIR] --out OUT

Inputs: --mesh (.vtp .vtk .stl .obj .ply) and --centerline (.json GCA midline, or a polyline in
.vtp/.vtk), optionally the CT as --volume (NIfTI, NRRD, MetaImage) or --dicom (a folder); without
them the synthetic phantom (--seed, --rings mm, --ring-vertices; its CT unless --no-volume).
Writes OUT/map.vtp (the flattened mesh with every array), OUT/map.png (ray cast through the CT
when there is one, else the shaded mesh), and prints one JSON object with the figures
(triangles, flipped triangles, distortion, aspect ratios, seconds, polyps on the map).
Environment: PYTHONPATH must hold the tubemap package (source build-*/tubemap-env.sh).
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


def reader_for(path, what):
    """A reader for a surface or centerline file, chosen by extension."""
    if path.lower().endswith(".json"):
        r = tubemap.vtkTubeMapMidlineJSONReader()
    else:
        r = tubemap.vtkTubeMapSurfaceReader()
    if not os.path.exists(path):
        sys.exit("context_preserving_map: %s file '%s' does not exist" % (what, path))
    r.SetFileName(path)
    return r


# Updates an algorithm; exits with the filter's own error message when it fails.
run = functools.partial(tubemap_example.run, program="context_preserving_map")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", help="closed surface mesh (default: the phantom)")
    ap.add_argument("--centerline", help="centerline: GCA midline JSON or a polyline file")
    src = ap.add_mutually_exclusive_group()
    src.add_argument("--volume", help="CT volume (NIfTI, NRRD, MetaImage) for the rendering")
    src.add_argument("--dicom", help="CT as a DICOM series folder")
    ap.add_argument("--seed", type=int, default=1, help="phantom seed (default 1)")
    ap.add_argument("--rings", type=float, default=2.0, help="phantom ring spacing, mm (default 2)")
    ap.add_argument("--ring-vertices", type=int, default=48, help="phantom vertices per ring (default 48)")
    ap.add_argument("--volume-spacing", type=float, default=1.0, help="phantom CT voxel size, mm (default 1)")
    ap.add_argument("--no-volume", action="store_true", help="phantom: render the mesh, not its CT")
    ap.add_argument("--resolution", type=int, default=1024, help="pixels along the map's longer side")
    ap.add_argument("--out", required=True, help="output folder")
    args = ap.parse_args()
    if bool(args.mesh) != bool(args.centerline):
        ap.error("--mesh and --centerline go together")
    os.makedirs(args.out, exist_ok=True)
    t0 = time.time()
    seconds = {}

    volume_port = polyps = None
    if args.mesh:
        mesh, centerline = reader_for(args.mesh, "mesh"), reader_for(args.centerline, "centerline")
        mesh_port, centerline_port = mesh.GetOutputPort(), centerline.GetOutputPort()
        if args.volume or args.dicom:
            volume = tubemap.vtkTubeMapVolumeReader() if args.volume else tubemap.vtkTubeMapDICOMSeriesReader()
            (volume.SetFileName if args.volume else volume.SetDirectoryName)(args.volume or args.dicom)
            run(volume, "reading the volume")
            volume_port = volume.GetOutputPort()
    else:
        phantom = tubemap.vtkTubeMapColonPhantomSource()
        phantom.SetSeed(args.seed)
        phantom.SetRingSpacing(args.rings)
        phantom.SetVerticesPerRing(args.ring_vertices)
        phantom.SetGenerateVolume(not args.no_volume)
        phantom.SetVolumeSpacing(args.volume_spacing)
        run(phantom, "phantom")
        mesh_port = phantom.GetOutputPort(phantom.SurfacePort)
        centerline_port = phantom.GetOutputPort(phantom.CenterlinePort)
        polyps = phantom.GetOutputPort(phantom.PolypsPort)
        volume_port = None if args.no_volume else phantom.GetOutputPort(phantom.VolumePort)
    seconds["input"] = time.time() - t0

    # The map (sections 3-5). With a CT, its header gives the supine view plane.
    cpm = tubemap.vtkTubeMapContextPreservingMap()
    cpm.SetInputConnection(0, mesh_port)
    cpm.SetInputConnection(1, centerline_port)
    if volume_port is not None:
        cpm.SetInputConnection(2, volume_port)
        cpm.SetViewMode(cpm.FromInput)
    t = time.time()
    run(cpm, "map")
    seconds["map"] = time.time() - t
    m = cpm.GetOutput(cpm.MapPort)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetInputData(m)
    w.SetFileName(os.path.join(args.out, "map.vtp"))
    w.Write()

    # Rendering (section 5.3): rays from the cameras through the flattened surface into the CT.
    t = time.time()
    caster = tubemap.vtkTubeMapMapRayCaster()
    caster.SetInputData(0, m)
    if volume_port is not None:
        caster.SetInputConnection(1, volume_port)
    else:
        caster.SetModeToMeshShading()
    caster.SetLongerSidePixels(args.resolution)
    run(caster, "render")
    png = vtk.vtkPNGWriter()
    png.SetInputConnection(caster.GetOutputPort())
    png.SetFileName(os.path.join(args.out, "map.png"))
    png.Write()
    seconds["render"] = time.time() - t

    fd = m.GetFieldData()

    def fig(name):
        a = fd.GetArray(name)
        return a.GetValue(0) if a is not None else None

    report = {
        "triangles": m.GetNumberOfCells(),
        "flipped_triangles": int(fig("Map.FlippedTriangles")),
        "conformal_distortion_mean": fig("Map.DistortionMean"),
        "conformal_distortion_max": fig("Map.DistortionMax"),
        "map_aspect": fig("Map.MapAspect"),
        "straight_aspect": fig("Map.StraightAspect"),
        "skeleton_length_3d": fig("Map.SkeletonLength3D"),
        "skeleton_length_2d": fig("Map.SkeletonLength2D"),
        "map_png": os.path.join(args.out, "map.png"),
        "map_vtp": os.path.join(args.out, "map.vtp"),
        "image_size": list(caster.GetOutput().GetDimensions()[:2]),
    }
    # The navigation link: where the phantom's polyps are on the map.
    if polyps is not None:
        nav = tubemap.vtkTubeMapMapNavigation()
        nav.SetInputData(0, m)
        nav.SetInputConnection(1, polyps)
        run(nav, "navigation")
        o = nav.GetOutput()
        ids = o.GetPointData().GetArray("PolypId")
        dist = o.GetPointData().GetArray("SurfaceDistance")
        report["polyps"] = [{"id": int(ids.GetValue(i)), "map": list(o.GetPoint(i)[:2]),
                             "surface_distance": dist.GetValue(i)} for i in range(o.GetNumberOfPoints())]
    seconds["total"] = time.time() - t0
    report["seconds"] = seconds
    print(json.dumps(report))


if __name__ == "__main__":
    main()
