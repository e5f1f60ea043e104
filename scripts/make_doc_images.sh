#!/usr/bin/env bash
# Regenerates every picture that README.md and docs/*.md show, with the built tools, so that no
# picture outlives the code that draws it (issue 20.5):
#
#   bash scripts/make_doc_images.sh [BUILD_DIR]    # default build/; writes docs/images/*.png
#   bash scripts/make_doc_images.sh --list         # the pictures it writes, one a line
#
# Needs the build (tubemap, TubeMapViewer, the ParaView plugin), pvbatch, xvfb-run and the real
# colon in TUBEMAP_DATA_DIR (default: the build's CMake cache value). Everything is made in a
# scratch folder and copied into docs/images only when every picture exists, so a failure leaves
# the old set whole. About 1-1.5 minutes on 2 cores. Testing/Python/test_doc_images.py checks that
# IMAGES below and the pictures the docs name are the same set (it runs only --list).
# docs/images also holds pictures that README.md and docs/ do not show: scaling.png, the plot of
# a measurement (Testing/Benchmarks/benchmark_scaling.py --plot redraws it with that run), and
# two before/after records of past changes (camera-field-, sobel-gradient-before-after.png),
# which show code that no longer exists and so cannot be redrawn.
set -euo pipefail

# One line per picture: docs path, then the step that makes it (a function below).
IMAGES=(
  "docs/images/phantom-map.png           cli_phantom"
  "docs/images/colon-map.png             cli_colon"
  "docs/images/paraview-map-phantom.png  paraview"
  "docs/images/paraview-map-real-colon.png paraview"
  "docs/images/tubemap-viewer.png        viewer"
  "docs/images/tubemap-viewer-reading.png viewer"
  "docs/images/paraview-step-by-step.png steps"
  "docs/images/steps-sliced-disk.png     steps"
  "docs/images/steps-surface-rectangle.png steps"
  "docs/images/steps-boundary-polygon.png steps"
  "docs/images/steps-target-triangulation.png steps"
  "docs/images/steps-target-rectangle.png steps"
  "docs/images/steps-cameras.png         steps"
  "docs/images/steps-map.png             steps"
  "docs/images/long-edge-refinement-before-after.png long_edges"
  "docs/images/ribbon-width-phantom.png  ribbon_width"
)

if [ "${1:-}" = "--list" ]; then
  for entry in "${IMAGES[@]}"; do
    echo "${entry%% *}"
  done
  exit 0
fi

die() {
  echo "make_doc_images: error: $*" >&2
  exit 1
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" 2>/dev/null && pwd)" || die "no build folder ${1:-$root/build}"
bin="$build/bin"
plugin="$build/lib/paraview-5.11/plugins/TubeMap/TubeMap.so"
for tool in "$bin/tubemap" "$bin/TubeMapViewer" "$plugin"; do
  [ -e "$tool" ] || die "$tool not built (build the whole project first)"
done
for tool in pvbatch xvfb-run; do
  command -v "$tool" >/dev/null || die "$tool not found (scripts/setup.sh installs it)"
done
data="${TUBEMAP_DATA_DIR:-$(sed -n 's/^TUBEMAP_DATA_DIR:PATH=//p' "$build/CMakeCache.txt" 2>/dev/null)}"
colon="$data/gca-colon"
[ -e "$colon/large_intestine_100k.vtk" ] || die "the real colon is not at $colon (set TUBEMAP_DATA_DIR)"

source "$build/tubemap-env.sh"
# xvfb-run -a starts its search for a free display at :99 for every caller, so two started
# together can take the same one ("bad X server connection"); ctest's rendering tests start at
# :100, :110, ...: start the search at a random display in 300-899.
xvfb() {
  xvfb-run -a -n $((300 + ($$ + RANDOM) % 600)) -s "-screen 0 1280x1024x24" "$@"
}
scratch="$(mktemp -d "${TMPDIR:-/tmp}/tubemap-doc-images.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
out="$scratch/images"
mkdir -p "$out"

# The README's own commands: the default phantom with its CT, and the real colon (mesh shading),
# at 1024 pixels instead of the default 2048 (the picture stays under 500 KB).
cli_phantom() {
  tubemap phantom --out "$scratch/demo" --quiet &&
  tubemap map --mesh "$scratch/demo/surface.vtp" --centerline "$scratch/demo/centerline.vtp" \
    --dicom "$scratch/demo/dicom" --out "$scratch/demo/map" --resolution 1024 --quiet &&
  cp "$scratch/demo/map/map.png" "$out/phantom-map.png"
}
cli_colon() {
  tubemap map --mesh "$colon/large_intestine_100k.vtk" \
    --centerline "$colon/large_intestine_path.json" --out "$scratch/colon" --resolution 1024 --quiet &&
  cp "$scratch/colon/map.png" "$out/colon-map.png"
}
# The ParaView screenshot test draws both ParaView pictures and checks them (map content, wall
# colour, the polyp markers); TUBEMAP_SCREENSHOT_DIR keeps them. It loads the plugin itself, as
# under ctest: with PV_PLUGIN_PATH set as well pvbatch reports a failed second load.
paraview() {
  xvfb env -u PV_PLUGIN_PATH TUBEMAP_PLUGIN="$plugin" TUBEMAP_DATA_DIR="$data" \
    TUBEMAP_SCREENSHOT_DIR="$scratch/pv" pvbatch --force-offscreen-rendering \
    "$root/Testing/ParaView/test_pipeline_screenshot.py" &&
  cp "$scratch/pv/phantom.png" "$out/paraview-map-phantom.png" &&
  cp "$scratch/pv/real_colon.png" "$out/paraview-map-real-colon.png"
}
viewer() {
  xvfb TubeMapViewer --size 1200x600 --offscreen "$out/tubemap-viewer.png" &&
  xvfb TubeMapViewer --reading --next-patch 1 --size 1200x800 --offscreen "$out/tubemap-viewer-reading.png"
}
# The step-by-step chain's six intermediates (docs/paraview.md), drawn by its pvpython example:
# side by side, and (--each) each alone at 600 x 400 with the cameras (steps-*.png).
steps() {
  xvfb env -u PV_PLUGIN_PATH pvpython --force-offscreen-rendering \
    "$root/Examples/ParaView/step_by_step_pvpython.py" --plugin "$plugin" \
    --out "$out/paraview-step-by-step.png" --each "$out"
}

# The S tube mapped without and with the long-edge bisection (docs/picture.md), its brightness
# steps in red.
long_edges() {
  /usr/bin/python3 "$root/scripts/doc_image_long_edges.py" "$out/long-edge-refinement-before-after.png"
}
ribbon_width() {
  /usr/bin/python3 "$root/scripts/doc_image_ribbon_width.py" "$out/ribbon-width-phantom.png"
}

# Each step once, in the order listed. The steps chain their commands with && because set -e
# does not apply inside a function called as the left side of ||.
done_steps=" "
for entry in "${IMAGES[@]}"; do
  step="${entry##* }"
  case "$done_steps" in *" $step "*) continue ;; esac
  echo "make_doc_images: $step"
  "$step" >"$scratch/$step.log" 2>&1 || { grep -v "^ *[0-9]* *0x" "$scratch/$step.log" | tail -n 20 >&2; die "step $step failed"; }
  done_steps="$done_steps$step "
done

# Every listed picture was made, none is too large for the repository, then all are copied.
for entry in "${IMAGES[@]}"; do
  path="${entry%% *}"
  made="$out/$(basename "$path")"
  [ -s "$made" ] || die "step ${entry##* } did not write $(basename "$path")"
  size=$(stat -c %s "$made")
  [ "$size" -le 512000 ] || die "$(basename "$path") is $size bytes (over 500 KB)"
done
for entry in "${IMAGES[@]}"; do
  path="${entry%% *}"
  cp "$out/$(basename "$path")" "$root/$path"
  echo "make_doc_images: $path ($(stat -c %s "$root/$path") bytes)"
done
