#!/usr/bin/env bash
# What World::compact changes in a wall run: the same passive wall
# (cases/wall.toml, H = 10 sizes, travel 0.05 W, no snapshots), paired by
# seed, stepped as it fell (dem.compact = false) and compacted (true).
# Writes one CSV row per run: its size, H0, K_peak, K at 0.5 %,
# K_critical, the motion's cost per particle-step and the run's seconds.
#
#   bench/compact_pairs.sh [SEEDS] [OUT_DIR]   (defaults 5, out/compact_pairs)
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-5}
out=${2:-out/compact_pairs}
bin=build/rampart
mkdir -p "$out"
csv="$out/compact_pairs.csv"
echo "seed,compact,particles,H0,K_peak,K_at_0.5pct,K_critical,motion_us_per_particle_step,seconds" >"$csv"
for seed in $(seq "$seeds"); do
  for compact in false true; do
    run="$out/seed_${seed}_compact_$compact"
    "$bin" dem wall --case cases/wall.toml --set wall.height_particles=10 \
      --set wall.travel_dH=0.2 --set scene.seed="$seed" \
      --set dem.compact="$compact" --set 'output.snapshots=[]' \
      --out "$run" --force >/dev/null 2>&1
    python3 - "$run/summary.json" "$seed" "$compact" >>"$csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
motion = [x for x in s["stages"] if x["stage"] == "motion"][0]
print("%s,%s,%d,%.4f,%.4f,%.4f,%.4f,%.3f,%.1f" % (
    sys.argv[2], sys.argv[3], s["particles"], s["H0"], s["K_peak"],
    s["K_at_0.5pct"], s["K_critical"], motion["us_per_particle_step"],
    s["seconds"]))
PY
  done
done
echo "$csv"
