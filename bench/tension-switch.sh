#!/usr/bin/env bash
# Tension-only fibres and Newton's convergence (issue 28 D3; a report, not a
# test): the curved tube's tension variants (cases/curved-tube/case.yaml:
# case 3 with kappa 0, and kappa 2/9; each criterion sharp and smooth) beside
# the paper's law (and case 3's on Newton's assembled tangent), on the trends bench's small mesh of the tube (24 edges
# around, 0.35 local radii, 2 across the wall), through the prestretch's
# first steps: t = 0 to END (default 0.1 s, the cosine ramp to 3.0 mL/s
# toward 80 mmHg) at dt = DT (default 1e-2 s). Writes
# bench/results/tension-switch.csv: per variant the Newton iterations of
# each step, their mean, the outlet area change at END, the exit status (2:
# Newton failed) and the wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-tension}
DT=${DT:-1e-2}
END=${END:-0.1}
VARIANTS=${VARIANTS:-"goh-case3 goh-tension-sharp goh-tension-smooth goh-k0.222 goh-k0.222-tension-I4-sharp
goh-k0.222-tension-I4-smooth goh-k0.222-tension-E-sharp goh-k0.222-tension-E-smooth
goh-case3-assembled goh-tension-sharp-assembled goh-tension-smooth-assembled"}
CSV=bench/results/tension-switch.csv
mkdir -p bench/results
. bench/curved-tube-variants.sh
curved_tube_copy 's/elements_per_circle: {coarse: 48/elements_per_circle: {coarse: 24/' \
                 's/size: {coarse: {relative: 0.25}/size: {coarse: {relative: 0.35}/' \
                 "s/^time:.*/time: {dt: $DT s, end_time: $END s, output_every: 1}/"
# Newton on the assembled tangent (the FSI scene's default is Jacobian-free:
# GMRES over a difference of the residual, which a sharp switch at rest
# makes non-linear in the direction), for case 3 and its two forms.
cat >> "$OUT/case/case.yaml" <<'YAML'
  goh-case3-assembled: {solver.newton.jacobian_free: false}
  goh-tension-sharp-assembled: {material.wall.tension_only: {criterion: I4}, solver.newton.jacobian_free: false}
  goh-tension-smooth-assembled: {material.wall.tension_only: {criterion: I4, form: smooth}, solver.newton.jacobian_free: false}
YAML
"${MAKE_CASE[@]}" mesh centerlines > "$OUT/shared.log" 2>&1 || { tail -20 "$OUT/shared.log" >&2; exit 1; }
# Each variant on its own (a failed Newton is a result here, not a stop), JOBS at a time.
printf '%s\n' $VARIANTS | xargs -P "${JOBS:-2}" -I{} sh -c \
  '"$@" VARIANT={} solve > "'"$OUT"'/{}.log" 2>&1; echo $? > "'"$OUT"'/{}.rc"' sh "${MAKE_CASE[@]}"
echo "variant,exit,newton_per_step,newton_mean,area_change,wall_s" > "$CSV"
for v in $VARIANTS; do
  /usr/bin/python3 - "$OUT/runs/case/coarse/variants/$v/solve" "$v" "$(cat "$OUT/$v.rc")" >> "$CSV" <<'PY'
import csv, json, os, sys
d, v, rc = sys.argv[1], sys.argv[2], int(sys.argv[3])
if not os.path.exists(d + "/solver-log.json"):
    print("%s,%d,,,,"% (v, rc)); sys.exit()
log = json.load(open(d + "/solver-log.json"))
its = [s["newton_iterations"] for s in log["steps"]]
rows = list(csv.DictReader(open(d + "/outlets.csv")))
a0, a1 = float(rows[0]["outlet_vessel_area"]), float(rows[-1]["outlet_vessel_area"])
print("%s,%d,%s,%.2f,%.5g,%.1f" % (v, rc, " ".join(map(str, its)), sum(its) / len(its), (a1 - a0) / a0,
                                   log["wall_seconds"]))
PY
done
cat "$CSV"
