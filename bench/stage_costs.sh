#!/usr/bin/env bash
# What each stage of a DEM run costs, by shape and size: the calibration
# data of a run-time model (steps x particles x µs per particle-step).
# Runs passive walls (cases/wall.toml, condition B) and strength tests
# (cases/biaxial.toml, 1 kPa) of discs, dodecagons, hexagons and Voronoi
# cells at the sizes given, and writes one CSV row per stage from each
# run's summary.json "stages".
#
#   bench/stage_costs.sh [WALL_HEIGHTS] [BIAXIAL_RATIOS] [OUT_DIR]
#   (defaults "8 12" "10 20" out/stage_costs)
set -euo pipefail
cd "$(dirname "$0")/.."
heights=${1:-8 12}
ratios=${2:-10 20}
out=${3:-out/stage_costs}
bin=build/rampart
mkdir -p "$out"
csv="$out/stage_costs.csv"
echo "scene,shape,size,stage,steps,particles,seconds,us_per_particle_step" >"$csv"
shape_sets() {
  case "$1" in
    voronoi) echo "--set particles.shape=voronoi --set packing.method=deposition" ;;
    *) echo "--set particles.shape=$1" ;;
  esac
}
record() {  # scene shape size run_dir
  python3 - "$4/summary.json" "$1" "$2" "$3" >>"$csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for st in s["stages"]:
    us = st["us_per_particle_step"]
    print("%s,%s,%s,%s,%d,%d,%.3f,%s" % (
        sys.argv[2], sys.argv[3], sys.argv[4], st["stage"], st["steps"],
        st["particles"], st["seconds"], "" if us is None else "%.3f" % us))
PY
}
for shape in disc dodecagon hexagon voronoi; do
  for h in $heights; do
    run="$out/wall_${shape}_$h"
    # shellcheck disable=SC2046
    "$bin" dem wall --case cases/wall.toml $(shape_sets "$shape") \
      --set wall.height_particles="$h" --set wall.travel_dH=0.2 \
      --set 'output.snapshots=[]' --out "$run" --force >/dev/null 2>&1
    record wall "$shape" "$h" "$run"
  done
  for r in $ratios; do
    run="$out/biaxial_${shape}_$r"
    # shellcheck disable=SC2046
    "$bin" dem biaxial --case cases/biaxial.toml $(shape_sets "$shape") \
      --set biaxial.width_particles="$r" --set biaxial.axial_strain_limit=0.03 \
      --out "$run" --force >/dev/null 2>&1
    record biaxial "$shape" "$r" "$run"
  done
done
echo "$csv"
