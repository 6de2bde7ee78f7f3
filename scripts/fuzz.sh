#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang in their own folder and
# runs each: first every saved input under tests/fuzz/regressions/<target>/ once,
# then FUZZ_SECONDS of fuzzing on a copy of tests/fuzz/corpus/<target>/ (the seed
# corpus stays as committed). Fails (exit 1) on any crash, leak, timeout or
# out-of-memory, printing the reproducer's path.
# Environment: FUZZ_SECONDS (default 60), FUZZ_BUILD_DIR (default build-fuzz),
# FUZZ_TARGETS (default: recording_reader csv_import params_yaml analysis_json),
# JOBS (default 2), FUZZ_CC/FUZZ_CXX (default clang-16/clang++-16: Debian 12's
# clang 14 cannot compile libstdc++ 12's <expected>).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${FUZZ_BUILD_DIR:-build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
jobs="${JOBS:-2}"
read -r -a targets <<<"${FUZZ_TARGETS:-recording_reader csv_import params_yaml analysis_json}"

CC="${FUZZ_CC:-clang-16}" CXX="${FUZZ_CXX:-clang++-16}" cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSN_FUZZ=ON \
  -DSN_BUILD_TESTS=OFF -DSN_BUILD_BENCH=OFF </dev/null >/dev/null
cmake --build "$build_dir" -j "$jobs" --target "${targets[@]/#/fuzz_}" </dev/null

# allocator_may_return_null: a C malloc too large fails with NULL as in production
# (libhdf5 sizes buffers from header fields and checks the result); C++ new still
# reports. Leaks inside libhdf5 itself are suppressed (tests/fuzz/lsan.supp).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:${LSAN_OPTIONS:-}"
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && command -v llvm-symbolizer >/dev/null; then
  export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer)"
fi
limits=(-timeout=10 -rss_limit_mb=2048 -detect_leaks=1)
work="$build_dir/fuzz-work"
failures=()

for t in "${targets[@]}"; do
  exe="$build_dir/tests/fuzz/fuzz_$t"
  rm -rf "${work:?}/$t"
  mkdir -p "$work/$t/artifacts" "$work/$t/corpus"
  # Saved findings first, each once: a fixed one must stay fixed.
  if [ -d "tests/fuzz/regressions/$t" ]; then
    for input in "tests/fuzz/regressions/$t"/*; do
      [ -f "$input" ] || continue
      if ! "$exe" "${limits[@]}" -runs=1 "$input" >"$work/$t/regression.log" 2>&1; then
        echo "fuzz: $t: regression input fails: $input" >&2
        grep -a -m3 -E "ERROR: |SUMMARY: |fuzz invariant" "$work/$t/regression.log" >&2 || true
        failures+=("$t: $input")
      fi
    done
  fi
  cp -r "tests/fuzz/corpus/$t/." "$work/$t/corpus/"
  echo "fuzz: $t for ${seconds}s" >&2
  if "$exe" "${limits[@]}" -max_total_time="$seconds" -print_final_stats=1 \
      -artifact_prefix="$work/$t/artifacts/" "$work/$t/corpus" >"$work/$t/fuzz.log" 2>&1; then
    runs=$(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "$work/$t/fuzz.log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $t: ok, $runs executions" >&2
  else
    reproducer=$(grep -o 'Test unit written to .*' "$work/$t/fuzz.log" | tail -1 | sed 's/Test unit written to //')
    runs=$(grep -aoE '^#[0-9]+' "$work/$t/fuzz.log" | tail -1 | tr -d '#')
    echo "fuzz: $t: FAILED after ${runs:-?} executions; reproducer: ${reproducer:-none written} (log: $work/$t/fuzz.log)" >&2
    grep -a -m3 -E "ERROR: |SUMMARY: |fuzz invariant" "$work/$t/fuzz.log" >&2 || true
    failures+=("$t: ${reproducer:-$work/$t/fuzz.log}")
  fi
done

if [ "${#failures[@]}" -gt 0 ]; then
  printf 'fuzz: failed: %s\n' "${failures[@]}" >&2
  exit 1
fi
echo "fuzz: all targets clean" >&2
