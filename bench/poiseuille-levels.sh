#!/usr/bin/env bash
# Poiseuille on the pipeline's straight-tube meshes at the three levels (a
# report, not a test; tests/scene/test_fluid.cpp runs coarse and medium):
# steady rigid-wall flow, Q = 0.3 cm^3/s, mu = 0.04 P, rho = 1.06, pressure
# outlet 0; dP = inlet mean pressure - outlet mean pressure (outlets.csv)
# against Hagen-Poiseuille 8 mu L Q/(pi r^4), r = 0.3, L = 3, and against the
# same formula with the meshed section area A (pi r^2 -> A: the geometric
# part of the error). Prints a markdown table; writes
# bench/results/poiseuille-levels.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-poiseuille}
LEVELS=${LEVELS:-"coarse medium fine"}
mkdir -p "$OUT" bench/results
cp bench/poiseuille-case.yaml "$OUT/case.yaml"
CSV=bench/results/poiseuille-levels.csv
echo "level,fluid_tets,dP,rel_error,rel_error_meshed_area,solve_seconds" > "$CSV"
for level in $LEVELS; do
  make --no-print-directory -f Makefile.cases NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs" \
    CASE=straight-tube LEVEL="$level" mesh > "$OUT/mesh-$level.log"
  mesh="$OUT/runs/straight-tube/$level/mesh.msh"
  start=$(date +%s.%N)
  "$BIN/tunica-solve" --scene fluid --case "$OUT/case.yaml" --mesh "$mesh" --out "$OUT/$level" > "$OUT/solve-$level.log" 2>&1
  end=$(date +%s.%N)
  /usr/bin/python3 - "$OUT/$level/outlets.csv" "$OUT/runs/straight-tube/$level/mesh-quality.json" \
    "$level" "$(echo "$end - $start" | bc)" >> "$CSV" <<'PY'
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last = rows[-1]
dp = float(last["inlet_pressure"]) - float(last["outlet_tube_pressure"])
area = float(last["inlet_area"])
exact = 8 * 0.04 * 3 * 0.3 / (math.pi * 0.3**4)
exact_area = exact * (math.pi * 0.3**2 / area) ** 2
tets = json.load(open(sys.argv[2]))["regions"]["fluid"]["tetrahedra"]
print(f"{sys.argv[3]},{tets},{dp:.6g},{(dp-exact)/exact:.5f},{(dp-exact_area)/exact_area:.5f},{float(sys.argv[4]):.1f}")
PY
done
echo "| level | fluid tets | dP (dyn/cm^2) | error vs 8 mu L Q/(pi r^4) | error with the meshed area | solve (s) |"
echo "|---|---|---|---|---|---|"
tail -n +2 "$CSV" | while IFS=, read -r l t d e a s; do
  printf "| %s | %s | %s | %+.2f %% | %+.2f %% | %s |\n" "$l" "$t" "$d" "$(echo "$e*100" | bc -l)" "$(echo "$a*100" | bc -l)" "$s"
done
