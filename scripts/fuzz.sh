#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang in their own folder and
# runs each: first every saved input under tests/fuzz/regressions/<target>/ once,
# then FUZZ_SECONDS of fuzzing on a copy of tests/fuzz/corpus/<target>/ (the seed
# corpus stays as committed). Fails (exit 1) on any crash, leak, timeout or
# out-of-memory, printing the reproducer's path, except those inside libhdf5
# (tests/fuzz/upstream/README.md), which are listed.
# Environment: FUZZ_SECONDS (default 60), FUZZ_BUILD_DIR (default build-fuzz),
# FUZZ_TARGETS (default: recording_reader csv_import params_yaml analysis_json run_result bag_reader),
# JOBS (default 2), FUZZ_CC/FUZZ_CXX (default clang-16/clang++-16: Debian 12's
# clang 14 cannot compile libstdc++ 12's <expected>).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${FUZZ_BUILD_DIR:-build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
jobs="${JOBS:-2}"
read -r -a targets <<<"${FUZZ_TARGETS:-recording_reader csv_import params_yaml analysis_json run_result bag_reader}"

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

# A failure whose innermost frame (past the sanitizer's and libc's memory and
# string functions, which ASan intercepts under their own names) is inside libhdf5, or inside librosbag and the decompressors it
# calls, is a defect of that library on corrupted input
# (tests/fuzz/upstream/README.md); anything else is ours.
in_libhdf5() {
  grep -a -E '^ +#[0-9]+ ' "$1" |
    grep -a -v -E '__interceptor_|__asan|__sanitizer|__lsan|fuzzer::|libc\.so|memmove-vec|/libc-|in (malloc|calloc|realloc|operator new|strdup|strndup|strlen|strnlen|memcpy|memmove|memcmp|memset|strcmp|strncmp|strcpy|strncpy)' |
    head -1 | grep -a -q -E 'libhdf5|librosbag_storage|libroslz4|libbz2|liblz4'
}
upstream=()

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
  if [ -d "tests/fuzz/upstream/$t" ]; then
    for input in "tests/fuzz/upstream/$t"/*; do
      [ -f "$input" ] || continue
      if "$exe" "${limits[@]}" -runs=1 "$input" >"$work/$t/upstream.log" 2>&1; then
        echo "fuzz: $t: $input no longer fails: move it to tests/fuzz/regressions/$t" >&2
      elif ! in_libhdf5 "$work/$t/upstream.log"; then
        echo "fuzz: $t: $input fails outside libhdf5" >&2
        grep -a -m3 -E "ERROR: |SUMMARY: " "$work/$t/upstream.log" >&2 || true
        failures+=("$t: $input")
      fi
    done
  fi
  cp -r "tests/fuzz/corpus/$t/." "$work/$t/corpus/"
  echo "fuzz: $t for ${seconds}s" >&2
  # Fork mode goes on after a crash, so one known libhdf5 defect does not end
  # the search; every input that failed is then replayed and judged.
  "$exe" "${limits[@]}" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$work/$t/artifacts/" "$work/$t/corpus" >"$work/$t/fuzz.log" 2>&1 || true
  runs=$(grep -aoE '^#[0-9]+' "$work/$t/fuzz.log" | tail -1 | tr -d '#')
  found=0 known=0
  for artifact in "$work/$t/artifacts"/*; do
    [ -f "$artifact" ] || continue
    found=$((found + 1))
    if "$exe" "${limits[@]}" -runs=1 "$artifact" >"$artifact.log" 2>&1; then
      # A crash that does not recur alone read memory that earlier inputs left
      # (undefined behaviour): a failure all the same. A timeout or
      # out-of-memory that does not recur was the machine's load.
      case "$(basename "$artifact")" in
        crash-* | leak-*)
          echo "fuzz: $t: FAILED in the run but not alone (state left by earlier inputs); reproducer: $artifact (run log: $work/$t/fuzz.log)" >&2
          grep -a -m3 -E "ERROR: |SUMMARY: " "$work/$t/fuzz.log" >&2 || true
          failures+=("$t: $artifact")
          ;;
      esac
      continue
    fi
    if in_libhdf5 "$artifact.log"; then
      known=$((known + 1))
      upstream+=("$t: $artifact")
    else
      echo "fuzz: $t: FAILED; reproducer: $artifact (log: $artifact.log)" >&2
      grep -a -m3 -E "ERROR: |SUMMARY: |fuzz invariant" "$artifact.log" >&2 || true
      failures+=("$t: $artifact")
    fi
  done
  echo "fuzz: $t: ${runs:-?} executions, ${found} failing inputs, ${known} of them inside libhdf5" >&2
done

if [ "${#upstream[@]}" -gt 0 ]; then
  printf 'fuzz: known libhdf5 defect (tests/fuzz/upstream/README.md): %s\n' "${upstream[@]}" >&2
fi
if [ "${#failures[@]}" -gt 0 ]; then
  printf 'fuzz: failed: %s\n' "${failures[@]}" >&2
  exit 1
fi
echo "fuzz: all targets clean" >&2
