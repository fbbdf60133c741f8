#!/usr/bin/env bash
# The biaxial numbers of docs/validation.md: every particle kind's strength
# case (dense and loose, in-situ packings) at a chosen scaling ratio, and a
# small-strain set (four deposition frictions at 0.2, 1 and 10 kPa) for the
# eq 6.11 / 6.12 fits; then `rampart dem biaxial-study` over both.
#
#   bench/biaxial_kinds.sh [OUT_DIR] [WIDTH_PARTICLES] [JOBS]
#
# Defaults: out/biaxial_kinds, scaling ratio 20, 2 parallel runs. At 20 the
# strength set took about an hour and a half on one core (beside other
# work); 40 (the cases' own value) has four times the particles and twice
# the steps, so about eight times longer.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/biaxial_kinds}
width=${2:-20}
jobs=${3:-2}
bin=build/rampart
mkdir -p "$out"

strength_cases=(biaxial biaxial_dodecagon_loose biaxial_disc_dense
  biaxial_disc_loose biaxial_dodecagon_poly_dense biaxial_dodecagon_poly_loose
  biaxial_elongated_dense biaxial_elongated_loose biaxial_hexagon_dense
  biaxial_hexagon_loose biaxial_voronoi_dense biaxial_voronoi_loose
  biaxial_insitu biaxial_insitu_chamfered)

jobs_file=$(mktemp)
trap 'rm -f "$jobs_file"' EXIT
for c in "${strength_cases[@]}"; do
  echo "--case cases/$c.toml --set biaxial.width_particles=$width --out $out/strength/$c" >>"$jobs_file"
done
for p in 200 1000 10000; do
  for f in 0.05 0.2 0.5 1.0; do
    echo "--case cases/biaxial_small_strain.toml --set biaxial.width_particles=$width --set biaxial.confining_pressure=$p --set dem.deposition_friction=$f --out $out/small/p${p}_f${f}" >>"$jobs_file"
  done
done

# One run per line; a failed run is reported and the rest go on.
xargs -P "$jobs" -L 1 sh -c "$bin dem biaxial \"\$@\" 2>/dev/null || echo \"failed: \$*\" >&2" _ <"$jobs_file"

runs=()
for d in "$out"/strength/* "$out"/small/*; do
  [ -f "$d/summary.json" ] && runs+=("$d")
done
"$bin" dem biaxial-study "${runs[@]}" --out "$out/study"
cat "$out/study/shapes.md"
