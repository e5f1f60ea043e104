#!/usr/bin/env bash
# TubeMap set-up on Debian 12 (bookworm): installs the Debian packages the build and the tests
# need (idempotent: only what is missing), configures a Release build in build/ against
# ParaView 5.11's VTK, and builds it.
#
#   bash scripts/setup.sh            # install, configure, build
#   TUBEMAP_BUILD_DIR=out bash scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  # toolchain and test tools
  cmake ninja-build g++ pkg-config googletest libgtest-dev git python3-matplotlib
  strace  # fault injection into the CLI's renames (test_map_outputs_atomic)
  # VTK and ParaView (the plugin is built against ParaView's bundled VTK 9.2)
  paraview paraview-dev python3-paraview python3-numpy python3-scipy
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev libqt5x11extras5-dev
  qtxmlpatterns5-dev-tools  # xmlpatterns: ParaView turns the plugin's XML into its help pages
  mpi-default-dev libutfcpp-dev libglew-dev liblz4-dev
  # ITK with GDCM (DICOM), Eigen, GDCM's command-line tools (gdcmdump in the tests)
  libinsighttoolkit5-dev libgdcm-dev libgdcm-tools libeigen3-dev
  # rendering tests without a display
  xvfb xauth
  # hardening jobs of .ci/run: clang with libFuzzer and the sanitizer runtimes
  clang libclang-rt-14-dev
  # SuiteSparse (CHOLMOD): the default sparse solver of the Ricci flow when found (Eigen's LDLT
  # otherwise), with OpenBLAS for its supernodal kernels (a third less CPU than Eigen's LDLT at
  # 1.6M faces; see Filters/Core/Conformal/tubemapSparseSolver.h)
  libsuitesparse-dev libopenblas0-pthread
  # benchmarks only, never a library dependency: CGAL for the side-by-side conformal-map
  # comparison (Testing/Benchmarks/CGAL)
  libcgal-dev
  # nlohmann-json (header-only): the midline JSON reader and the CLI's report.json
  nlohmann-json3-dev
)

if ! command -v apt-get > /dev/null || ! command -v dpkg-query > /dev/null; then
  echo "setup.sh: this script needs Debian's apt-get and dpkg-query (Debian 12 'bookworm')." >&2
  echo "setup.sh: elsewhere install VTK >= 9.1 (or ParaView 5.11 for the plugin), ITK 5 with GDCM," >&2
  echo "setup.sh: Eigen 3.4, GoogleTest, then: cmake -S . -B build && cmake --build build" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#packages[@]} Debian packages are installed"
fi

build="${TUBEMAP_BUILD_DIR:-build}"
# /usr/bin/python3 is Debian's Python, the one that sees ParaView's VTK (a pyenv python3 on
# PATH would not).
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DTUBEMAP_REQUIRE_ALL_TESTS="${TUBEMAP_REQUIRE_ALL_TESTS:-OFF}"
cmake --build "$build" -j "$(nproc)"
echo "setup.sh: built into $build/ (source $build/tubemap-env.sh to use it)"
