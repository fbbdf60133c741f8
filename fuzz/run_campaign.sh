#!/usr/bin/env bash
# fuzz/run_campaign.sh [RUNS] [TARGET...]: the fuzz campaign of
# docs/benchmarks.md. Builds the targets with clang, libFuzzer and
# ASan + UBSan in build-fuzz/ (FUZZ_BUILD_DIR), then runs each target (all
# four by default, one after the other) for RUNS executions (default 10^6)
# with a 5 s limit per input (a validation slower than that is a hang), a
# 4 GB memory limit and inputs up to 16 KB (FUZZ_MAX_LEN; larger inputs
# cost ASan more than they add). New inputs go to
# build-fuzz/fuzz-corpus/<target>/ (the seed corpus fuzz/corpus/<target>/
# is only read); a finding is written to
# build-fuzz/fuzz-findings/<target>-crash-*, -timeout-*, -oom-*: replay it
# with build/fuzz/fuzz_<target> FILE, fix it, and add it to
# fuzz/corpus/<target>/. Each target's log (execs, time, the result) is
# build-fuzz/fuzz-<target>.log. Exit status: 0 when no target found
# anything.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-1000000}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(case_loader study_loader packing_reader cli_parser)
build=$(realpath -m "${FUZZ_BUILD_DIR:-$root/build-fuzz}")
cxx=${FUZZ_CXX:-clang++-14}

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$cxx" -DRAMPART_SANITIZE=address,undefined \
  -DRAMPART_FUZZ=ON >/dev/null || exit 1
cmake --build "$build" -j "$(nproc)" \
  --target "${targets[@]/#/fuzz_}" || exit 1

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
mkdir -p "$build/fuzz-findings"
for t in "${targets[@]}"; do
  mkdir -p "$build/fuzz-corpus/$t"
  log="$build/fuzz-$t.log"
  start=$(date +%s)
  "$build/fuzz/fuzz_$t" -runs="$runs" -timeout=5 -rss_limit_mb=4096 \
    -max_len="${FUZZ_MAX_LEN:-16384}" -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-findings/$t-" \
    "$build/fuzz-corpus/$t" "$root/fuzz/corpus/$t" >"$log" 2>&1
  code=$?
  seconds=$(($(date +%s) - start))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  echo "$t: exit $code, ${execs:-?} executions in ${seconds} s (log $log)"
  [ "$code" -eq 0 ] || status=1
done
exit $status
