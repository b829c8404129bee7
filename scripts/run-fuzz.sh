#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for SECONDS each: run-fuzz.sh BUILD_DIR SECONDS [TARGET...]
# Each target starts from a scratch copy of tests/fuzz/<target>/corpus and regressions (the
# repository's corpus is not changed). Exits non-zero if any target found a crash, a sanitizer
# report, an uncaught exception, a timeout (> 10 s on one input) or an out-of-memory; the input
# is kept in BUILD_DIR/fuzz-artifacts/<target>/.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:?build dir}
seconds=${2:?seconds per target}
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(legend bench_config number point colour_map weight_raster mask_map dem)
failed=()
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/fuzz_$t"
  work="$build/fuzz-corpus/$t"
  artifacts="$build/fuzz-artifacts/$t"
  rm -rf "$work" && mkdir -p "$work" "$artifacts"
  for d in corpus regressions; do
    [ -d "tests/fuzz/$t/$d" ] && cp "tests/fuzz/$t/$d"/* "$work"/ 2>/dev/null
  done
  log="$build/fuzz-$t.log"
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
    "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -artifact_prefix="$artifacts/" -print_final_stats=1 "$work" >"$log" 2>&1
  rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  echo "fuzz_$t: ${runs:-?} runs, ${speed:-?} exec/s, corpus $(ls "$work" | wc -l) inputs, exit $rc (log $log)"
  if [ $rc -ne 0 ]; then
    failed+=("$t")
    grep -E "ERROR|runtime error|SUMMARY|Test unit written|terminate called|what\(\)" "$log" | head -20
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: crashes in ${failed[*]} (inputs in $build/fuzz-artifacts/)" >&2
  exit 1
fi
echo "fuzz: no crash in ${#targets[@]} targets, ${seconds} s each"
