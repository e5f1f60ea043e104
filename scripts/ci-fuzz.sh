#!/usr/bin/env bash
# CI: builds the libFuzzer targets of Testing/Fuzz (clang++, -fsanitize=fuzzer,address,undefined)
# into build-fuzz/, replays every saved regression input, then fuzzes each target for a bounded
# time starting from its committed seed corpus.
#
#   bash scripts/ci-fuzz.sh                     # 60 s per target
#   FUZZ_SECONDS=600 bash scripts/ci-fuzz.sh    # longer
#   FUZZ_TARGETS="untangle" bash scripts/ci-fuzz.sh
#   FUZZ_SAVE_REGRESSIONS=1 bash scripts/ci-fuzz.sh   # copy new crash inputs into regressions/
#   FUZZ_TIMEOUT=30 bash scripts/ci-fuzz.sh     # per-input limit in s (default 10; raise it only
#                                               # on a machine so loaded that wall time says little)
#
# A finding is anything but a normal return: a crash, an ASan/UBSan report, a broken property
# (the targets abort with "FUZZ FINDING: ..."), one input running longer than 10 s, a leak, or
# more than 2 GB of memory. libFuzzer then writes the input to build-fuzz/artifacts/<target>/,
# the script prints it and exits non-zero. Save it under Testing/Fuzz/regressions/<target>/ so
# that every later run replays it first. Corpus growth stays in build-fuzz/corpus/ (not committed).
set -euo pipefail
cd "$(dirname "$0")/.."

build="${TUBEMAP_FUZZ_BUILD_DIR:-build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
targets=(${FUZZ_TARGETS:-midline_json mesh_validation untangle})
jobs="$(nproc 2> /dev/null || echo 2)"
cxx="${CXX_FUZZ:-$(command -v clang++ || command -v clang++-14 || true)}"
cc="${CC_FUZZ:-$(command -v clang || command -v clang-14 || true)}"
if [ -z "$cxx" ] || [ -z "$cc" ]; then
  echo "ci-fuzz: clang/clang++ not found (apt-get install clang)" >&2
  exit 2
fi

exe_of() {
  case "$1" in
    midline_json) echo tubemapFuzzMidlineJSON ;;
    mesh_validation) echo tubemapFuzzMeshValidation ;;
    untangle) echo tubemapFuzzUntangle ;;
    *) echo "ci-fuzz: unknown target $1" >&2; exit 2 ;;
  esac
}

start=$(date +%s)
cmake -S Testing/Fuzz -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_COMPILER=$cxx" "-DCMAKE_C_COMPILER=$cc"
exes=()
for t in "${targets[@]}"; do exes+=("$(exe_of "$t")"); done
cmake --build "$build" -j "$jobs" --target "${exes[@]}"
echo "ci-fuzz: build took $(( $(date +%s) - start )) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
common=(-timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=8192 -print_final_stats=1)
status=0
for t in "${targets[@]}"; do
  exe="$build/$(exe_of "$t")"
  files=()
  for f in Testing/Fuzz/regressions/"$t"/*; do
    if [ -f "$f" ] && [[ "$f" != *README* ]]; then files+=("$f"); fi
  done
  if [ ${#files[@]} -gt 0 ]; then
    echo "ci-fuzz: $t: replaying ${#files[@]} regression inputs"
    if ! "$exe" "${common[@]}" "${files[@]}"; then
      echo "ci-fuzz: $t: a saved regression input still fails" >&2
      status=1
      continue
    fi
  fi
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t"
  echo "ci-fuzz: $t: fuzzing for $seconds s"
  t0=$(date +%s)
  if ! "$exe" "${common[@]}" -max_total_time="$seconds" -artifact_prefix="$build/artifacts/$t/" \
      "$build/corpus/$t" "Testing/Fuzz/corpus/$t"; then
    echo "ci-fuzz: $t: FINDING; inputs:" >&2
    ls -l "$build/artifacts/$t/" >&2
    if [ "${FUZZ_SAVE_REGRESSIONS:-0}" = 1 ]; then
      mkdir -p "Testing/Fuzz/regressions/$t"
      cp "$build/artifacts/$t/"* "Testing/Fuzz/regressions/$t/"
    fi
    status=1
  fi
  echo "ci-fuzz: $t: ran $(( $(date +%s) - t0 )) s"
done
echo "ci-fuzz: total $(( $(date +%s) - start )) s (exit $status)"
exit $status
