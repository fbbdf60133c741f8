#!/usr/bin/env bash
# The run-time model against finished runs: for each DEM run folder given
# (a wall or a biaxial test), the prediction its resolved case gets now
# (`--dry-run`, the plan's predicted_seconds) beside the time its stages
# took, and the steps each stage took. Folders without a summary.json (a
# run not finished) are skipped. Prints a table.
#
#   bench/run_time_check.sh RUN_DIR...
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/rampart
printf "%-40s %10s %10s %8s   %s\n" run "predicted s" "measured s" ratio "stage steps"
for run in "$@"; do
  [ -f "$run/summary.json" ] || continue
  scene=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['scene'])" "$run/summary.json")
  plan=$("$bin" dem "$scene" --case "$run/case.resolved.toml" --dry-run --json \
    --out "$(mktemp -d)/dry" 2>/dev/null)
  python3 - "$run" "$plan" <<'PY'
import json, sys
run, plan = sys.argv[1], json.loads(sys.argv[2])
s = json.load(open(run + "/summary.json"))
cost = plan["cost"]["predicted_seconds"]
predicted = cost["value"]
measured = sum(st["seconds"] for st in s["stages"])
parts = []
for st in s["stages"]:
    if st["steps"]:
        parts.append("%s %d" % (st["stage"], st["steps"]))
print("%-40s %10.1f %10.1f %8.2f   %s" % (run[-40:], predicted, measured,
      predicted / measured, ", ".join(parts)))
PY
done
