#!/usr/bin/env bash
# The long versions of the extremes (tests/extremes/ holds the quick ones):
# every run's exit code and its K (or the message it stopped with), for
# docs/validation.md. About an hour on two cores, most of it the 10^4-node
# DLO.
#
#   bench/extremes_long.sh [OUT_DIR]
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/extremes_long}
bin=build/rampart
mkdir -p "$out"
wall="dem wall --case cases/wall.toml --set wall.height_particles=4 --set wall.travel_dH=0.12"

field() {  # field NAME FILE: a number or boolean of a summary.json
  grep -o "\"$1\": [^,}]*" "$2" 2>/dev/null | head -1 | sed 's/.*: //'
}

run() {  # run LABEL ARGS...: one line of results
  local label=$1
  shift
  local dir="$out/$label" t0 t1 code
  rm -rf "$dir"
  t0=$(date +%s.%N)
  "$bin" "$@" --out "$dir" >"$out/$label.log" 2>&1
  code=$?
  t1=$(date +%s.%N)
  local s
  s=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.1f", b - a}')
  if [ "$code" = 0 ]; then
    printf '%-28s exit 0  %7s s  K_peak %-10s K_crit %-10s K %-10s quasi_static %s\n' \
      "$label" "$s" "$(field K_peak "$dir/summary.json")" \
      "$(field K_critical "$dir/summary.json")" "$(field K "$dir/summary.json")" \
      "$(field quasi_static "$dir/summary.json")"
  else
    printf '%-28s exit %s  %7s s  %s\n' "$label" "$code" "$s" \
      "$(grep -m1 'rampart:' "$out/$label.log")"
  fi
}

echo "# DEM, 4-size passive wall in condition B unless said"
for seed in 1 2 3 4 5; do
  for rho in 2660 1 100000; do
    run "rho${rho}_seed$seed" $wall --set scene.seed=$seed --set particles.density=$rho
  done
done
for g in 0.01 1 10 30; do run "gravity$g" $wall --set dem.gravity=$g; done
run "dt1_960_full" $wall --set dem.dt=0.00104167
run "velocity0.0005" $wall --set wall.velocity=0.0005
run "size100m" $wall --set particles.size=100 --set particles.size_max=100
run "size0.05m" $wall --set particles.size=0.05 --set particles.size_max=0.05
run "friction0" $wall --set particles.friction=0
run "friction1" $wall --set particles.friction=1
run "active_dt15" $wall --set wall.mode=active --set dem.dt=0.0666667

echo "# DLO"
run "dlo_phi50_delta50_2000" dlo wall --condition B --phi 50 --delta 50 --height 20 --mode passive --nodes 2000
run "dlo_phi1_2000" dlo wall --condition B --phi 1 --delta 1 --height 20 --mode passive --nodes 2000
run "dlo_10000_nodes" dlo wall --condition B --phi 30 --delta 0 --height 20 --mode passive --nodes 10000

echo "# biaxial, scaling ratio 10"
bx="dem biaxial --case cases/biaxial.toml --set biaxial.width_particles=10 --set biaxial.axial_strain_limit=0.03"
for p in 10 100000; do run "biaxial_p$p" $bx --set biaxial.confining_pressure=$p; done
