#!/usr/bin/env bash
# What a wall run's outputs cost: the same 8-size passive wall with every
# output (series rows every 0.1 % of d/H, three snapshots with contacts
# and void-ratio grids) and with K alone (one row per 1 % of d/H, no
# snapshot), alternated REPEATS times; medians and the ratio.
#
#   bench/work_on_demand.sh [REPEATS] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-3}
out=${2:-out/work_on_demand}
bin=build/rampart
mkdir -p "$out"
wall=(dem wall --case cases/wall.toml --set wall.height_particles=8 --set wall.travel_dH=0.2)
seconds() { grep -o '"seconds": [^,}]*' "$1/summary.json" | sed 's/.*: //'; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
full="" bare=""
for r in $(seq "$repeats"); do
  "$bin" "${wall[@]}" --out "$out/full" >/dev/null 2>&1
  full+="$(seconds "$out/full")"$'\n'
  "$bin" "${wall[@]}" --set 'output.snapshots=[]' --set output.interval=0.01 \
    --out "$out/bare" >/dev/null 2>&1
  bare+="$(seconds "$out/bare")"$'\n'
done
f=$(printf '%s' "$full" | median)
b=$(printf '%s' "$bare" | median)
printf '%-34s %9s\n' "outputs" "median s"
printf '%-34s %9.2f\n' "every row and three snapshots" "$f"
printf '%-34s %9.2f\n' "K alone (1 % rows, no snapshot)" "$b"
awk -v a="$f" -v b="$b" 'BEGIN {printf "overhead of the outputs: %.1f %%\n", 100 * (a - b) / b}'
h1=$(grep -o '"state_hash": [^,}]*' "$out/full/summary.json")
h2=$(grep -o '"state_hash": [^,}]*' "$out/bare/summary.json")
echo "(the same physics: final $h1 with every output, $h2 with K alone;"
echo " K_peak differs only because K is averaged over each row's interval; $repeats repeats, medians)"
