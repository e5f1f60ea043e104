#!/usr/bin/env bash
# CI: the VTK-free geometry core (Filters/Core) built on its own with AddressSanitizer and
# UndefinedBehaviorSanitizer, and its whole ctest run under them. Any ASan/UBSan report aborts the
# test that triggered it, so the run fails.
#
#   bash scripts/ci-sanitizers.sh                  # build-asan/, all core tests but the slow ones
#   TUBEMAP_ASAN_BUILD_DIR=out bash scripts/ci-sanitizers.sh
#   TUBEMAP_ASAN_EXCLUDE='' bash scripts/ci-sanitizers.sh   # run every test, slow ones included
#
# Budget: <= 8 min build + tests on a 2-core machine (measured figures: Testing/Fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."

build="${TUBEMAP_ASAN_BUILD_DIR:-build-asan}"
jobs="$(nproc 2> /dev/null || echo 2)"
san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

# Tests left out under the sanitizers, and why (all of them still run in the Release build):
#   core.SkeletonUntangle.ThousandRandomTangledCurves: 1000 random curves; 2 min 56 s CPU under
#     ASan+UBSan (measured: passes, no report), more than the rest of Common/Skeleton/Surface
#     together (62 s); slow in Release too (over 28 s CPU). The 1000-curve property stays covered
#     in Release, and the untangling core by the fuzzer.
# Measured (2-core machine, other jobs running): build 490 s, 220 tests 193 s; the run found a
# use-after-free in a pipeline test (fixed). If it exceeds the budget, add the real-colon /
# whole-pipeline tests here with the measured time as the reason; keep the bad-input and unit
# tests in.
TUBEMAP_ASAN_EXCLUDE_DEFAULT="^core\.(SkeletonUntangle\.ThousandRandomTangledCurves)$"
exclude="${TUBEMAP_ASAN_EXCLUDE-$TUBEMAP_ASAN_EXCLUDE_DEFAULT}"

start=$(date +%s)
# -O1 -g1: the sanitizers' usual level, with line numbers in the reports; about half the build
# time of RelWithDebInfo (-O2 -g), which took ~17 min of CPU for the whole core.
cmake -S Filters/Core -B "$build" -G Ninja -DCMAKE_BUILD_TYPE= \
  "-DCMAKE_CXX_FLAGS=-O1 -g1 $san" "-DCMAKE_C_FLAGS=-O1 -g1 $san" \
  "-DCMAKE_EXE_LINKER_FLAGS=$san" "-DCMAKE_SHARED_LINKER_FLAGS=$san"
cmake --build "$build" -j "$jobs"
built=$(date +%s)
echo "ci-sanitizers: build took $((built - start)) s"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
args=(--test-dir "$build" --output-on-failure -j "$jobs" --timeout 900)
if [ -n "$exclude" ]; then
  echo "ci-sanitizers: excluded under the sanitizers (regex): $exclude"
  args+=(-E "$exclude")
fi
status=0
ctest "${args[@]}" || status=$?
echo "ci-sanitizers: tests took $(( $(date +%s) - built )) s (exit $status)"
exit $status
