"""tubemap map --ribbon-width K (issue 21): the boundary ribbon's half-width k r around the 2D
skeleton. The paper's k = 1 gives a ribbon 2r wide for a wall 2 pi r round: the target's modulus
is about a third of the surface rectangle's and the map stretches the wall about 3:1 across the
skeleton (mean |mu| ~ 0.47). At k = pi the two moduli come close and the map nearly conformal.

Checked on the phantom and, when present, the real colon (gca-colon in TUBEMAP_DATA_DIR):
  - report.json records ribbon_width_factor (1 by default, pi with --ribbon-width pi);
  - --ribbon-width 1 gives the default map bit for bit;
  - k = pi: still 0 skeleton and boundary self-intersections, 0 flipped triangles, a valid map;
    the modulus ratio target / surface and the mean |mu| (report.json conformal_mean_abs_mu,
    area-weighted (K - 1) / (K + 1)) much better than at k = 1, within the bounds below;
  - the step filters with the same k give the one-step filter's map bit for bit;
  - two random phantoms (seeds 7, 11) give valid maps at k = pi (figures printed);
  - the phantom's polyps (polyps.csv): the map's local stretch at each polyp's foot (the
    singular-value ratio of the least-squares affine map from the wall's tangent plane, a disc of
    8 mm, to the map), i.e. the aspect a round polyp takes on the map, nearer 1 at k = pi.
Issue 21 asks for the ratio within 10 % and mean |mu| <= 0.15 at k = pi, asserted on the phantom
(measured 2026-12-25: ratio 0.997, mean |mu| 0.145). The real colon reaches the ratio (0.952) but
not the |mu| (0.178, with a mean shrink factor of 0.92). Measured 2026-12-25 (helper ribbon2): a
half-width matched to the measured cross-section perimeter gives 0.179, a finer target 0.175, the
surface's own rectangle map has 0.048; the rest comes from the boundary correspondence (each
boundary vertex at its skeleton parameter: the two rectangles' coordinates along the tube drift
apart by up to one circumference, and the map between them stretches along or across the
skeleton; sliding the vertices to match gives 0.065, but moves them 29 mm on average). Its bounds
are what the method reaches, with a margin, and the issue's targets are printed.
--boundary-slide 1 (tubemapBoundarySlide.h: the ribbon's width scaled by the surface's conformal
rate, each cut-path vertex slid by at most one local radius towards its conformal coordinate)
reaches the issue's targets: asserted on the phantom (measured 2026-12-25: ratio 1.000, mean
|mu| 0.072, bound 0.10) and on the real colon's 20k and 100k meshes (ratio 0.935 and 0.916,
mean |mu| 0.111 and 0.140, bound 0.15; slides 7.3 and 9.2 mm on average, at most 22.7 mm)."""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_testing import check, read_polydata

TOOL = os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")
DATA = os.environ.get("TUBEMAP_DATA_DIR", "")


def run_map(out, mesh, centerline, *options):
    res = subprocess.run([TOOL, "map", "--mesh", mesh, "--centerline", centerline, "--out", out,
                          "--no-render", "--quiet"] + list(options), capture_output=True, text=True,
                         timeout=600)
    check(res.returncode == 0, "tubemap map %s runs (%s)" % (" ".join(options), res.stderr.strip()))
    return json.load(open(os.path.join(out, "report.json")))


def polyp_aspects(map_file, rows, disc=8.0):
    """Per polyp: the singular-value ratio of the affine map (least squares) from the wall's
    tangent plane at its foot (the surface vertices within `disc` mm of the vertex nearest its
    centre) to the map: the aspect a round spot there takes on the map."""
    m = read_polydata(map_file)
    X = vtk_to_numpy(m.GetPointData().GetArray("Position3D")).astype(float)
    U = vtk_to_numpy(m.GetPoints().GetData())[:, :2].astype(float)
    out = []
    for row in rows:
        c = np.array([float(row[k]) for k in "xyz"])
        foot = X[np.argmin(np.linalg.norm(X - c, axis=1))]
        sel = np.linalg.norm(X - foot, axis=1) <= disc
        P = X[sel] - X[sel].mean(axis=0)
        axes = np.linalg.svd(P, full_matrices=False)[2][:2]
        A = np.linalg.lstsq(np.c_[P @ axes.T, np.ones(int(sel.sum()))], U[sel], rcond=None)[0]
        s = np.linalg.svd(A[:2])[1]
        out.append(s[0] / s[1])
    return out


def compare(name, mesh, centerline, tmp, bounds):
    """Maps at k = 1 and pi; returns the two reports. bounds: (largest |ratio - 1| at pi, largest
    mean |mu| at pi)."""
    rep = {}
    for k in ("1", "pi"):
        rep[k] = run_map(os.path.join(tmp, name + "-" + k), mesh, centerline, "--ribbon-width", k)
    check(rep["1"]["ribbon_width_factor"] == 1 and abs(rep["pi"]["ribbon_width_factor"] - math.pi) < 1e-9,
          "%s: report.json records the ribbon width (%g, %g)"
          % (name, rep["1"]["ribbon_width_factor"], rep["pi"]["ribbon_width_factor"]))
    ratio = {k: r["modulus_target"] / r["modulus_surface"] for k, r in rep.items()}
    mu = {k: r["conformal_mean_abs_mu"] for k, r in rep.items()}
    for k, r in rep.items():
        print("%s, k = %s: modulus surface %.5f, target %.5f (ratio %.3f), mean |mu| %.3f, mean "
              "distortion %.3f, shrink mean %.3f min %.3f, map aspect %.2f"
              % (name, k, r["modulus_surface"], r["modulus_target"], ratio[k], mu[k],
                 r["conformal_distortion_mean"], r["boundary_mean_shrink_factor"],
                 r["boundary_min_shrink_factor"], r["map_aspect"]))
    wide = rep["pi"]
    check(wide["valid"] and wide["skeleton_intersections"] == 0 and wide["boundary_self_intersections"] == 0
          and wide["flipped_triangles"] == 0,
          "%s, k = pi: a valid map, 0 skeleton / boundary self-intersections, 0 flipped triangles "
          "(%d, %d, %d)" % (name, wide["skeleton_intersections"], wide["boundary_self_intersections"],
                            wide["flipped_triangles"]))
    check(ratio["1"] < 0.45, "%s, k = 1: the paper's ribbon gives a target modulus about a third of "
          "the surface's (ratio %.3f)" % (name, ratio["1"]))
    check(abs(ratio["pi"] - 1) <= bounds[0], "%s, k = pi: modulus ratio %.3f within %.0f %% of 1"
          % (name, ratio["pi"], 100 * bounds[0]))
    check(mu["pi"] <= bounds[1] and mu["pi"] < 0.6 * mu["1"],
          "%s, k = pi: mean |mu| %.3f <= %.2f (k = 1: %.3f)" % (name, mu["pi"], bounds[1], mu["1"]))
    met = abs(ratio["pi"] - 1) <= 0.10 and mu["pi"] <= 0.15
    print("%s: issue 21's targets at k = pi (ratio within 10 %%, mean |mu| <= 0.15): %s "
          "(ratio %.3f, mean |mu| %.3f, mean shrink %.3f)"
          % (name, "met" if met else "NOT reached", ratio["pi"], mu["pi"], wide["boundary_mean_shrink_factor"]))
    return rep


def conformal_boundary(name, mesh, centerline, tmp, bounds):
    """k = pi with --boundary-slide 1 (the boundary matched to the surface's conformal coordinate,
    tubemapBoundarySlide.h): a valid map with 0 self-intersections and 0 flipped triangles, the
    slide and width applied (no fallback), no slide longer than the wall's largest distance
    from its camera (the skeleton point it is seen from: above every local radius; the bound
    of each slide itself is checked by TestBoundarySlide), the modulus ratio within bounds[0]
    of 1 and mean |mu| <= bounds[1]."""
    out = os.path.join(tmp, name.replace(" ", "-") + "-slide")
    r = run_map(out, mesh, centerline, "--ribbon-width", "pi", "--boundary-slide", "1")
    m = read_polydata(os.path.join(out, "map.vtp"))
    reach = float(np.linalg.norm(vtk_to_numpy(m.GetPointData().GetArray("Position3D"))
                                 - vtk_to_numpy(m.GetPointData().GetArray("CameraPosition")), axis=1).max())
    ratio = r["modulus_target"] / r["modulus_surface"]
    print("%s, k = pi, --boundary-slide 1: ratio %.3f, mean |mu| %.3f, slide max %.1f mean %.1f mm, "
          "width factors %.2f .. %.2f, mean shrink %.3f"
          % (name, ratio, r["conformal_mean_abs_mu"], r["boundary_slide_max_mm"],
             r["boundary_slide_mean_mm"], r["boundary_width_factor_min"],
             r["boundary_width_factor_max"], r["boundary_mean_shrink_factor"]))
    check(r["valid"] and r["skeleton_intersections"] == 0 and r["boundary_self_intersections"] == 0
          and r["flipped_triangles"] == 0,
          "%s, --boundary-slide 1: a valid map, 0 skeleton / boundary self-intersections, 0 flipped "
          "triangles" % name)
    check(r["boundary_slide"] == 1 and r["boundary_slide_fallback"] == 0
          and 0 < r["boundary_slide_mean_mm"] <= r["boundary_slide_max_mm"] <= reach,
          "%s: the slide applied and bounded (fallback %d, max %.1f mm, wall to camera at most %.1f mm)"
          % (name, r["boundary_slide_fallback"], r["boundary_slide_max_mm"], reach))
    check(abs(ratio - 1) <= bounds[0] and r["conformal_mean_abs_mu"] <= bounds[1],
          "%s, --boundary-slide 1: modulus ratio %.3f within %.0f %% of 1, mean |mu| %.3f <= %.2f"
          % (name, ratio, 100 * bounds[0], r["conformal_mean_abs_mu"], bounds[1]))
    return r


def main():
    with tempfile.TemporaryDirectory() as tmp:
        ph = os.path.join(tmp, "phantom")
        res = subprocess.run([TOOL, "phantom", "--out", ph, "--quiet"], capture_output=True, text=True)
        check(res.returncode == 0, "phantom written (%s)" % res.stderr.strip())
        mesh, centerline = os.path.join(ph, "surface.vtp"), os.path.join(ph, "centerline.vtp")
        compare("phantom", mesh, centerline, tmp, (0.10, 0.15))
        conformal_boundary("phantom", mesh, centerline, tmp, (0.10, 0.10))

        # k = 1 is the default, bit for bit (the paper's map).
        default = os.path.join(tmp, "phantom-default")
        run_map(default, mesh, centerline)
        a = vtk_to_numpy(read_polydata(os.path.join(default, "map.vtp")).GetPoints().GetData())
        b = vtk_to_numpy(read_polydata(os.path.join(tmp, "phantom-1", "map.vtp")).GetPoints().GetData())
        check(np.array_equal(a, b), "--ribbon-width 1 is the default map bit for bit")

        rows = list(csv.DictReader(open(os.path.join(ph, "polyps.csv"))))
        check(len(rows) >= 3, "the phantom has its polyps (%d)" % len(rows))
        asp = {k: polyp_aspects(os.path.join(tmp, "phantom-" + k, "map.vtp"), rows) for k in ("1", "pi")}
        for row, a1, api in zip(rows, asp["1"], asp["pi"]):
            print("polyp %s mm: aspect on the map %.2f at k = 1, %.2f at k = pi" % (row["diameter_mm"], a1, api))
        check(np.mean(asp["1"]) > 2.0, "k = 1: a round polyp is elongated on the map (mean aspect %.2f)"
              % np.mean(asp["1"]))
        check(np.mean(asp["pi"]) < 1.6 and all(api < a1 for a1, api in zip(asp["1"], asp["pi"])),
              "k = pi: every polyp rounder, mean aspect %.2f (k = 1: %.2f)" % (np.mean(asp["pi"]), np.mean(asp["1"])))

        # The step filters with the same k (the layout's spacing and the placement) give the
        # one-step map bit for bit, as at k = 1 (test_step_filters_chain).
        sys.path.insert(0, os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python"))
        import step_by_step  # noqa: E402
        import tubemap
        source = tubemap.vtkTubeMapColonPhantomSource()
        source.SetGenerateVolume(False)
        chain = step_by_step.build_chain(source.GetOutputPort(source.SurfacePort),
                                         source.GetOutputPort(source.CenterlinePort))
        chain["layout"].SetRibbonWidthFactor(math.pi)
        chain["boundary"].SetRibbonWidthFactor(math.pi)
        chain["output_frame"].Update()
        one = tubemap.vtkTubeMapContextPreservingMap()
        one.SetInputConnection(0, source.GetOutputPort(source.SurfacePort))
        one.SetInputConnection(1, source.GetOutputPort(source.CenterlinePort))
        one.SetRibbonWidthFactor(math.pi)
        one.Update()
        a = vtk_to_numpy(chain["output_frame"].GetOutput(0).GetPoints().GetData())
        b = vtk_to_numpy(one.GetOutput(one.MapPort).GetPoints().GetData())
        check(a.shape == b.shape and np.array_equal(a, b),
              "k = pi: the step filters' chain gives the one-step map bit for bit (%d points)" % len(b))
        check(one.GetOutput(one.MapPort).GetFieldData().GetArray("Map.RibbonWidthFactor").GetValue(0) == math.pi,
              "the one-step map's field data records Map.RibbonWidthFactor")

        # Other phantoms (random seeds; 11 is the worst of 3, 7, 11, 19, 33, 34 measured): still a
        # valid map at k = pi, 0 self-intersections, 0 flipped triangles; the figures printed
        # (issue 21's targets are not met on every phantom: seed 11 ratio 0.69, mean |mu| 0.26).
        for seed in ("7", "11"):
            ps = os.path.join(tmp, "phantom-seed" + seed)
            res = subprocess.run([TOOL, "phantom", "--out", ps, "--seed", seed, "--quiet"],
                                 capture_output=True, text=True)
            check(res.returncode == 0, "phantom seed %s written (%s)" % (seed, res.stderr.strip()))
            r = run_map(os.path.join(ps, "map"), os.path.join(ps, "surface.vtp"),
                        os.path.join(ps, "centerline.vtp"), "--ribbon-width", "pi")
            check(r["valid"] and r["skeleton_intersections"] == 0 and r["boundary_self_intersections"] == 0
                  and r["flipped_triangles"] == 0,
                  "phantom seed %s, k = pi: valid, 0 self-intersections, 0 flipped triangles (modulus ratio "
                  "%.3f, mean |mu| %.3f, mean shrink %.3f)" % (seed, r["modulus_target"] / r["modulus_surface"],
                                                              r["conformal_mean_abs_mu"],
                                                              r["boundary_mean_shrink_factor"]))
        # Seed 11's tight bends: with slides of at most half a radius the slid polygon could not
        # be placed (its cut-path vertices too sparse for a bend; measured 2026-12-25: fallback
        # 1); whichever way, a valid map and a report that says which polygon it is on.
        r = run_map(os.path.join(ps, "map-slide"), os.path.join(ps, "surface.vtp"),
                    os.path.join(ps, "centerline.vtp"), "--ribbon-width", "pi", "--boundary-slide", "0.5")
        fb = r["boundary_slide_fallback"]
        consistent = ((fb == 0 and r["boundary_slide_max_mm"] > 0) or
                      (fb == 1 and r["boundary_slide_max_mm"] == 0 and r["boundary_width_factor_min"] < 1) or
                      (fb == 2 and r["boundary_slide_max_mm"] == 0 and r["boundary_width_factor_min"] == 1))
        check(r["valid"] and r["flipped_triangles"] == 0 and r["boundary_self_intersections"] == 0
              and consistent,
              "phantom seed 11, --boundary-slide 0.5: a valid map, report consistent with its fallback "
              "(fallback %d, slide max %.1f mm, width factors from %.2f, mean |mu| %.3f)"
              % (fb, r["boundary_slide_max_mm"], r["boundary_width_factor_min"], r["conformal_mean_abs_mu"]))

        colon_mesh = os.path.join(DATA, "gca-colon", "large_intestine_20k.vtk")
        colon_path = os.path.join(DATA, "gca-colon", "large_intestine_path.json")
        if os.path.exists(colon_mesh) and os.path.exists(colon_path):
            compare("real colon", colon_mesh, colon_path, tmp, (0.10, 0.21))
            # Issue 21's targets, reached with the boundary matched to the surface's conformal
            # coordinate: on the 20k and the 100k mesh.
            conformal_boundary("real colon 20k", colon_mesh, colon_path, tmp, (0.10, 0.15))
            colon_100k = os.path.join(DATA, "gca-colon", "large_intestine_100k.vtk")
            if os.path.exists(colon_100k):
                conformal_boundary("real colon 100k", colon_100k, colon_path, tmp, (0.10, 0.15))
            else:
                print("skipped: the real colon's 100k mesh (not under TUBEMAP_DATA_DIR)")
        else:
            print("skipped: the real colon (no gca-colon under TUBEMAP_DATA_DIR)")


if __name__ == "__main__":  # scripts/doc_image_ribbon_width.py imports polyp_aspects
    main()
