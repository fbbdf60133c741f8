#!/usr/bin/env bash
# Parallel efficiency of `rampart sweep` on bench/sweep16.toml (16 quick
# wall runs): 1 and 2 local workers and 2 MPI ranks, each from an empty
# folder, repeated; prints the median wall-clock of each and the
# efficiency T1 / (p Tp) against the one-worker median of the same run.
#
#   bench/sweep_efficiency.sh [REPEATS] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
out=${2:-out/sweep_bench}
bin=$(pwd)/build/rampart
study=bench/sweep16.toml
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_mpi_warn_on_fork=0
mkdir -p "$out"

time_one() {  # label, command...: seconds of one run from an empty folder
  local dir="$out/$1"
  shift
  rm -rf "$dir"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" --out "$dir" >/dev/null 2>&1
  t1=$(date +%s.%N)
  # The same table every time, or the timing means nothing.
  cmp -s "$dir/study.csv" "$out/reference.csv" || {
    echo "sweep_efficiency: $dir/study.csv differs from the reference" >&2
    exit 1
  }
  awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}'
}

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

rm -rf "$out/reference"
"$bin" sweep "$study" --jobs 2 --out "$out/reference" >/dev/null 2>&1
cp "$out/reference/study.csv" "$out/reference.csv"

# The machine's own ceiling for this work: one run alone against two
# copies of it at once (Box2D runs share caches and memory bandwidth).
one_case() {
  "$bin" run cases/wall.toml --set wall.height_particles=6 \
    --set wall.travel_dH=0.12 --set wall.friction=0.3 --out "$out/ceiling_$1" \
    >/dev/null 2>&1
}
t0=$(date +%s.%N); one_case a; t1=$(date +%s.%N)
one_case b & one_case c & wait
t2=$(date +%s.%N)
alone=$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')
pair=$(awk -v a="$t1" -v b="$t2" 'BEGIN {print b - a}')

declare -A runs
for r in $(seq "$repeats"); do
  runs[local1]+="$(time_one local1 "$bin" sweep "$study" --jobs 1)"$'\n'
  runs[local2]+="$(time_one local2 "$bin" sweep "$study" --jobs 2)"$'\n'
  runs[mpi2]+="$(time_one mpi2 mpirun -n 2 "$bin" sweep "$study" --mpi)"$'\n'
done
t1=$(printf '%s' "${runs[local1]}" | median)
printf '%-22s %8s %9s %11s\n' "configuration" "workers" "median s" "efficiency"
for k in local1 local2 mpi2; do
  p=1
  [ "$k" != local1 ] && p=2
  tm=$(printf '%s' "${runs[$k]}" | median)
  eff=$(awk -v a="$t1" -v p="$p" -v b="$tm" 'BEGIN {print 100 * a / (p * b)}')
  printf '%-22s %8d %9.1f %10.1f%%\n' "$k" "$p" "$tm" "$eff"
done
printf '%-22s %8d %9.1f %10.1f%%\n' "ceiling: 2 copies of 1" 2 "$pair" \
  "$(awk -v a="$alone" -v b="$pair" 'BEGIN {print 100 * a / b}')"
echo "(16 runs of $study, $repeats repeats each, medians; efficiency = T1 / (p Tp);"
echo " the ceiling row: one run of the study alone took ${alone} s, two copies at once ${pair} s)"
