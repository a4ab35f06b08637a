#!/usr/bin/env bash
# The curved-tube benchmark's trends (paper Sec. 3.2; a report, not a test;
# issue 10): the case's named variants (cases/curved-tube/case.yaml
# variants) on a small mesh of the tube (24 edges around, element size 0.35
# local radii, 2 elements across the wall: ~68k tetrahedra) at dt = DT,
# from t = 0 to END (default 0.1 s: the prestretch's cosine ramp to
# 3.0 mL/s against R = 35553.33, i.e. toward 80 mmHg; END = 1.2 s runs the
# hold and the pulse as well). Through `make compare`, so the variants share one
# mesh (JOBS of them at a time, default 2). Writes
# bench/results/curved-tube-trends.csv (per variant: the outlet area at t = 0
# and at END, its relative change, the outlet mean pressure at END, Newton
# iterations per step, the largest volume-balance error of a step in % of
# the largest inflow, wall time) and
# docs/fsi-trends/compare.png (outlet flow, area, mean pressure against time).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-trends}
DT=${DT:-1e-2}
END=${END:-0.1}
VARIANTS=${VARIANTS:-"nh-case1 goh-case3 goh-t40-k0 goh-t50-k0 goh-t40-k0.333 goh-t50-k0.333"}
CSV=bench/results/curved-tube-trends.csv
mkdir -p bench/results docs/fsi-trends
. bench/curved-tube-variants.sh
curved_tube_copy 's/elements_per_circle: {coarse: 48/elements_per_circle: {coarse: 24/' \
                 's/size: {coarse: {relative: 0.25}/size: {coarse: {relative: 0.35}/' \
                 "s/^time:.*/time: {dt: $DT s, end_time: $END s, output_every: 1}/"
# The shared stages first, then JOBS variants at a time (each a solve of
# its own), then `compare`, which finds them all done and plots.
curved_tube_variants $VARIANTS
"${MAKE_CASE[@]}" VARIANTS="$VARIANTS" compare > "$OUT/compare.log" 2>&1 || { tail -20 "$OUT/compare.log" >&2; exit 1; }
cp "$OUT/runs/case/coarse/compare.png" docs/fsi-trends/compare.png
echo "variant,area_0,area_end,area_change,pressure_end_mmHg,newton_per_step,volume_balance_pct,wall_s" > "$CSV"
for v in $VARIANTS; do
  /usr/bin/python3 - "$OUT/runs/case/coarse/variants/$v/solve" "$v" >> "$CSV" <<'PY'
import csv, json, sys
d, v = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(d + "/outlets.csv")))
a0, a1 = float(rows[0]["outlet_vessel_area"]), float(rows[-1]["outlet_vessel_area"])
p1 = float(rows[-1]["outlet_vessel_pressure"]) / 1333.22
log = json.load(open(d + "/solver-log.json"))
n = sum(s["newton_iterations"] for s in log["steps"]) / len(log["steps"])
# (V_{n+1} - V_n)/dt against the step's mean net inflow (trapezoidal), in %
# of the largest inflow of the run (issue 10's compliance check).
f = list(csv.DictReader(open(d + "/fsi.csv")))
t = [float(r["time"]) for r in f]
V = [float(r["lumen_volume"]) for r in f]
q = [float(r["net_inflow"]) for r in f]
q_in = max(-float(r["inlet_flow"]) for r in rows)
bal = max(abs((V[k + 1] - V[k]) / (t[k + 1] - t[k]) - 0.5 * (q[k] + q[k + 1])) for k in range(len(t) - 1))
print("%s,%.8g,%.8g,%.6g,%.4g,%.3g,%.3g,%.1f" % (v, a0, a1, (a1 - a0) / a0, p1, n, 100 * bal / q_in, log["wall_seconds"]))
PY
done
cat "$CSV"
