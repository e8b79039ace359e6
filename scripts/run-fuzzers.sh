#!/usr/bin/env bash
# Runs every libFuzzer harness of the fuzz build on its seed corpus, two at a time (each harness
# is one process), and fails when any harness reports a finding (crash, sanitizer report, leak,
# timeout of one input, out-of-memory). Builds the fuzz preset and the corpus first.
#   scripts/run-fuzzers.sh [SECONDS [MAX_RUNS]]   default: 30 seconds each, no run limit
# Per harness it prints the executions and the result; logs and any crashing input are kept in
# build/fuzz/logs and build/fuzz/findings.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
runs=${2:--1}
jobs=${VOXLAB_FUZZ_JOBS:-2}

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "${VOXLAB_JOBS:-2}"
scripts/make-fuzz-corpus.sh build/fuzz/corpus
mkdir -p build/fuzz/logs build/fuzz/findings

run_one() {
  local name=$1 seconds=$2 runs=$3 corpus
  corpus=build/fuzz/corpus/${name#fuzz_}
  # -timeout: one input running 10 s is a hang; -rss_limit_mb: 2 GB is exhaustion.
  if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "build/fuzz/bin/$name" -max_total_time="$seconds" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="build/fuzz/findings/$name-" "$corpus" \
      > "build/fuzz/logs/$name.log" 2>&1; then
    result=ok
  else
    result=FINDING
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "build/fuzz/logs/$name.log" | tail -1)
  printf '%-26s %12s executions  %s\n' "$name" "${execs:-?}" "$result"
  [ "$result" = ok ] || { tail -40 "build/fuzz/logs/$name.log"; return 1; }
}
export -f run_one

if xargs -P "$jobs" -I{} bash -c 'run_one "$@"' _ {} "$seconds" "$runs" < build/fuzz/fuzzers.txt; then
  echo "run-fuzzers: every harness ran ${seconds}s without a finding"
else
  echo "run-fuzzers: FINDINGS (logs in build/fuzz/logs, inputs in build/fuzz/findings)" >&2
  exit 1
fi
