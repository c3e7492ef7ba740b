#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every libFuzzer harness of a GHPF_FUZZ tree for a bounded time (docs/reliability.md):
#   bash scripts/fuzz.sh [BUILD_DIR [SECONDS_EACH [HARNESS...]]]    (default build/fuzz 20, all)
# Each starts from its seeds (tests/fuzz/corpus/<harness>) plus what earlier runs in this tree
# found (BUILD_DIR/corpus/<harness>); a crash, leak (but those of third-party libraries listed in
# tests/fuzz/lsan.supp), sanitizer report, uncaught exception, > 10 s on one input or > 2 GB of
# memory leaves an artifact in BUILD_DIR/artifacts/ and fails the run.
# The wall and CPU seconds, executions and coverage of each run are appended to
# BUILD_DIR/fuzz_runs.log.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
readonly DIR=${1:-build/fuzz}
readonly SECONDS_EACH=${2:-20}
shift $(( $# > 2 ? 2 : $# ))
harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then
  for f in tests/fuzz/fuzz_*.cpp; do h=${f#tests/fuzz/fuzz_}; harnesses+=("${h%.cpp}"); done
fi
mkdir -p "$DIR/artifacts"
failed=()
for h in "${harnesses[@]}"; do
  exe=$DIR/tests/fuzz/fuzz_$h
  [[ -x $exe ]] || { echo "fuzz: $exe not built" >&2; failed+=("$h"); continue; }
  mkdir -p "$DIR/corpus/$h"
  start=$(date +%s)
  # bash's `time` keyword: the CPU seconds (user + sys) of the fuzzer, into $DIR/fuzz_$h.cpu.
  TIMEFORMAT='%U %S'
  { time ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
      LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0} \
      UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1} \
      "$exe" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$DIR/artifacts/$h-" \
      "$DIR/corpus/$h" "tests/fuzz/corpus/$h" >"$DIR/fuzz_$h.log" 2>&1; } 2>"$DIR/fuzz_$h.cpu"
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$DIR/fuzz_$h.log" | grep -o '[0-9]*$' || echo 0)
  secs=$(( $(date +%s) - start ))
  cpu=$(awk '{printf "%.0f", $1 + $2}' "$DIR/fuzz_$h.cpu" 2>/dev/null || echo "?")
  # libFuzzer's last status line: edges covered (of the instrumented code: ghpf and the harness,
  # not the third-party libraries), features, and inputs in the corpus.
  last=$(grep -E '^#[0-9]+.*cov: ' "$DIR/fuzz_$h.log" | tail -n 1)
  cov=$(grep -o 'cov: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo 0)
  ft=$(grep -o 'ft: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo 0)
  corp=$(grep -o 'corp: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo 0)
  printf '%s %s %ss wall %ss cpu %s runs cov %s ft %s corpus %s rc=%s\n' "$(date -u +%FT%TZ)" \
    "$h" "$secs" "$cpu" "${runs:-0}" "${cov:-0}" "${ft:-0}" "${corp:-0}" "$rc" |
    tee -a "$DIR/fuzz_runs.log"
  if [[ $rc -ne 0 ]]; then
    failed+=("$h")
    grep -m 3 -E 'ERROR|SUMMARY|uncaught|deadly' "$DIR/fuzz_$h.log" >&2 || true
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: findings or failures in: ${failed[*]} (artifacts in $DIR/artifacts, logs $DIR/fuzz_*.log)" >&2
  exit 1
fi
echo "fuzz: ${#harnesses[@]} harnesses, ${SECONDS_EACH} s each, no findings"
