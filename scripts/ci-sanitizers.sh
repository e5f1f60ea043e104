#!/usr/bin/env bash
# CI: AddressSanitizer + UndefinedBehaviorSanitizer over TubeMap's own code. One build from the
# top-level CMakeLists (no Python package, no ParaView plugin) of only what the run needs: the
# `tubemap` CLI with the TubeMap libraries it links, and the unit-test executables. Then, under
# the sanitizers: every unit test of the geometry core (core.*) and of the imaging core
# (imaging.*), and the bad-input catalogue (Testing/Python/test_bad_input_catalogue.py), which
# runs the instrumented CLI on every malformed input. VTK, ITK and the other system libraries
# stay uninstrumented. Any ASan/LSan/UBSan report fails the test that triggered it.
#
#   bash scripts/ci-sanitizers.sh                  # build-asan/, every such test but the slow ones
#   TUBEMAP_ASAN_BUILD_DIR=out bash scripts/ci-sanitizers.sh
#   TUBEMAP_ASAN_EXCLUDE='' bash scripts/ci-sanitizers.sh   # run every test, slow ones included
#
# Measured figures (build, tests, budget): Testing/Fuzz/README.md, "Sanitizers".
set -euo pipefail
cd "$(dirname "$0")/.."

build="${TUBEMAP_ASAN_BUILD_DIR:-build-asan}"
jobs="$(nproc 2> /dev/null || echo 2)"
san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# The exit code of a process with a sanitizer report: not 1, 2 or 3, the CLI's refusal codes
# (UBSan would exit 1 by default), so the catalogue cannot take a report for an expected refusal.
# The catalogue reads it back from ASAN_OPTIONS.
sanitizer_exit=99

# Tests left out under the sanitizers, and why (all of them still run in the Release build):
#   core.SkeletonUntangle.ThousandRandomTangledCurves: 1000 random curves; 2 min 56 s CPU under
#     ASan+UBSan (measured: passes, no report), more than the rest of Common/Skeleton/Surface
#     together (62 s); slow in Release too (over 28 s CPU). The 1000-curve property stays covered
#     in Release, and the untangling core by the fuzzer.
# If the run exceeds the budget, add the real-colon / whole-pipeline tests here with the measured
# time as the reason; keep the bad-input and unit tests in.
TUBEMAP_ASAN_EXCLUDE_DEFAULT="^core\.(SkeletonUntangle\.ThousandRandomTangledCurves)$"
exclude="${TUBEMAP_ASAN_EXCLUDE-$TUBEMAP_ASAN_EXCLUDE_DEFAULT}"
# What runs: the GoogleTest cases of the VTK-free cores, and the catalogue.
include='^(core|imaging)\.|^python\.test_bad_input_catalogue$'

start=$(date +%s)
# -O1 -g1: the sanitizers' usual level, with line numbers in the reports (set through the build
# type's flags: the top-level CMakeLists would otherwise default to Release, whose -O3 comes
# after CMAKE_CXX_FLAGS). Assertions stay on (no -DNDEBUG). ParaView's VTK, as in the Release
# build (the plugin itself is not built).
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  "-DCMAKE_CXX_FLAGS=$san" "-DCMAKE_C_FLAGS=$san" \
  "-DCMAKE_EXE_LINKER_FLAGS=$san" "-DCMAKE_SHARED_LINKER_FLAGS=$san" \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DTUBEMAP_WRAP_PYTHON=OFF \
  -DTUBEMAP_BUILD_PARAVIEW_PLUGIN=OFF -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
# The CLI and every unit-test executable (bin/tubemap*Tests, so a new one is picked up); not the
# benchmarks, the viewer or the VTK-level test programs.
mapfile -t targets < <(ninja -C "$build" -t targets all \
  | sed -n 's|^bin/\(tubemap[A-Za-z]*Tests\): .*|\1|p' | sort -u)
if [ ${#targets[@]} -eq 0 ]; then
  echo "ci-sanitizers: no unit-test executable found in $build" >&2
  exit 1
fi
cmake --build "$build" -j "$jobs" --target tubemap "${targets[@]}"
built=$(date +%s)
echo "ci-sanitizers: build took $((built - start)) s (tubemap and ${#targets[@]} test executables)"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=$sanitizer_exit"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=$sanitizer_exit"
# print_suppressions=0: the statistics LSan prints otherwise would be a second stderr line in
# the catalogue's refusals, which must print exactly one.
export LSAN_OPTIONS="suppressions=$PWD/Testing/Sanitizers/lsan.supp:print_suppressions=0"
export TUBEMAP_SANITIZERS=1
args=(--test-dir "$build" --output-on-failure -j "$jobs" --timeout 900 -R "$include")
if [ -n "$exclude" ]; then
  echo "ci-sanitizers: excluded under the sanitizers (regex): $exclude"
  args+=(-E "$exclude")
fi
status=0
ctest "${args[@]}" || status=$?
echo "ci-sanitizers: tests took $(( $(date +%s) - built )) s (exit $status)"
exit $status
