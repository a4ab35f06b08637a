#!/usr/bin/env bash
# FSI speed (a report, not a test; issue 10): tunica-solve --scene fsi on the
# pressure-wave tube (bench/fsi-wave-case.yaml) meshed at 0.25 cm (coarse)
# and 0.1 cm (medium), dt = 1e-4, Newton to 1e-6 relative per block, the
# first STEPS steps of the pulse: time per step, Newton and linear iterations
# per step, assembly and linear-solve time, on 1 and 2 ranks; reused-lu and
# (1 rank) direct. Writes bench/results/fsi-speed.csv and the section
# "Solver throughput (tunica-solve, FSI)" of docs/benchmarks.md.
# RUNS lists level:linear:ranks.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-fsi}
STEPS=${STEPS:-10}
RUNS=${RUNS:-"coarse:reused-lu:1 coarse:direct:1 coarse:reused-lu:2 medium:reused-lu:1 medium:reused-lu:2"}
CSV=bench/results/fsi-speed.csv
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
source bench/lib/wave_case.sh
mkdir -p bench/results
wave_case "$OUT/case" "$STEPS"
echo "level,linear,ranks,nodes,twins,tets,steps,s_per_step,newton_per_step,linear_per_step,assembly_s,linear_s,wall_s" > "$CSV"
for run in $RUNS; do
  IFS=: read -r level linear ranks <<< "$run"
  make --no-print-directory -f Makefile.cases NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs" \
    CASE="$OUT/case" LEVEL="$level" mesh > "$OUT/mesh-$level.log"
  sed "s/linear: [a-z-]*/linear: $linear/" "$OUT/case/case.yaml" > "$OUT/case/$linear.yaml"
  out="$OUT/$level-$linear-np$ranks"
  launch=""
  [ "$ranks" -gt 1 ] && launch="mpirun --oversubscribe -np $ranks"
  echo "[bench] $level $linear $ranks rank(s)"
  $launch "$BIN/tunica-solve" --scene fsi --case "$OUT/case/$linear.yaml" --level "$level" \
    --mesh "$OUT/runs/case/$level/mesh.msh" --out "$out" > "$out.log" 2>&1
  /usr/bin/python3 bench/solver_log_row.py "$out/solver-log.json" "$level" "$linear" "$ranks" >> "$CSV"
  tail -1 "$CSV"
done

# The section of docs/benchmarks.md.
/usr/bin/python3 - "$CSV" docs/benchmarks.md "$OUT/runs/case" <<'PY'
import csv, json, re, subprocess, sys, datetime
rows = list(csv.DictReader(open(sys.argv[1])))
quality = {}
for level in sorted({r["level"] for r in rows}):
    q = json.load(open(f"{sys.argv[3]}/{level}/mesh-quality.json"))["regions"]
    quality[level] = (q["fluid"]["tetrahedra"], q["wall"]["tetrahedra"])
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
lines = ["<!-- solver-fsi:begin -->", "## Solver throughput (tunica-solve, FSI)", "",
         f"Measured by `bench/fsi-speed.sh` on {cpu}, 2 cores, {datetime.date.today()}: `--scene fsi` on the "
         "pressure-wave tube of the FSI acceptance test (R 0.5, L 5, wall 0.1 cm, neo-Hookean E 3e6 dyn/cm^2, "
         "nu 0.3; bench/fsi-wave-case.yaml), the first steps of the inlet pulse, dt = 1e-4 s, Newton to 1e-6 "
         "relative per block, harmonic mesh motion (a MUMPS LU factored once) after the predictor and every "
         "correction. `reused-lu` = Newton over the full Jacobian (the FSI scene's default with it: GMRES on "
         "differences of the residual, right-preconditioned by the MUMPS LU of an earlier tangent, refactored "
         "when GMRES needs more than 10 iterations; docs/fsi.md); `direct` = a fresh LU of the tangent every "
         "Newton iteration, Anderson mixing (docs/solver.md \"Linear solver\"). The linear solve's time includes "
         "the residuals of the Jacobian-free products. Fluid + wall tetrahedra: "
         + ", ".join(f"{l} {f} + {w}" for l, (f, w) in quality.items()) +
         ". The issue's aim: at most 3.5 s per step on one rank for the 0.1 cm mesh (svMultiPhysics: about 5 s).",
         "",
         "| level (size) | linear | ranks | nodes (+ twins) | tets | steps | s/step | Newton its/step | linear its/step | assembly (s) | linear solve (s) | wall (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]
size = {"coarse": "0.25 cm", "medium": "0.1 cm"}
for r in rows:
    lines.append(f'| {r["level"]} ({size.get(r["level"], "")}) | {r["linear"]} | {r["ranks"]} | {r["nodes"]} (+{r["twins"]}) | '
                 f'{r["tets"]} | {r["steps"]} | {float(r["s_per_step"]):.2f} | {r["newton_per_step"]} | '
                 f'{r["linear_per_step"]} | {r["assembly_s"]} | {r["linear_s"]} | {r["wall_s"]} |')
lines.append("<!-- solver-fsi:end -->")
doc = open(sys.argv[2]).read()
section = "\n".join(lines)
if "<!-- solver-fsi:begin -->" in doc:
    doc = re.sub(r"<!-- solver-fsi:begin -->.*?<!-- solver-fsi:end -->", lambda m: section, doc, flags=re.S)
else:
    doc = doc.replace("<!-- fiber-throughput:begin -->", section + "\n\n<!-- fiber-throughput:begin -->")
open(sys.argv[2], "w").write(doc)
PY
echo "[bench] wrote $CSV and docs/benchmarks.md (FSI section)"
