#!/usr/bin/env bash
# FSI speed on the paper's benchmark (a report, not a test; issue 10):
# tunica-solve --scene fsi on cases/curved-tube (GOH case 3, its fibres) at
# each level of LEVELS, the first STEPS steps of the prestretch ramp at
# dt = 1 ms: time per step, Newton and linear iterations per step, assembly
# and linear-solve time, one rank. Writes bench/results/curved-tube-speed.csv
# and the section "Solver throughput (curved tube, FSI)" of docs/benchmarks.md.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-curved-tube}
STEPS=${STEPS:-3}
LEVELS=${LEVELS:-"coarse medium"}
CSV=bench/results/curved-tube-speed.csv
source bench/lib/curved-tube-case.sh
prepare_curved_tube
echo "level,wall,ranks,nodes,twins,tets,steps,s_per_step,newton_per_step,linear_per_step,assembly_s,linear_s,wall_s" > "$CSV"
for level in $LEVELS; do
  run="$OUT/runs/curved-tube/$level"
  curved_tube_fibers "$level"
  echo "[bench] curved-tube $level: $STEPS FSI steps"
  "$BIN/tunica-solve" --scene fsi --case "$OUT/curved-tube/case.yaml" --level "$level" --mesh "$run/mesh.msh" \
    --fibers "$run/fibers.h5" --out "$OUT/solve-$level" > "$OUT/solve-$level.log" 2>&1
  /usr/bin/python3 bench/solver_log_row.py "$OUT/solve-$level/solver-log.json" "$level" goh-case3 1 >> "$CSV"
  tail -1 "$CSV"
done

/usr/bin/python3 - "$CSV" docs/benchmarks.md "$OUT/runs/curved-tube" <<'PY'
import csv, json, re, subprocess, sys, datetime
rows = list(csv.DictReader(open(sys.argv[1])))
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
tets = {}
for r in rows:
    q = json.load(open(f"{sys.argv[3]}/{r['level']}/mesh-quality.json"))["regions"]
    tets[r["level"]] = (q["fluid"]["tetrahedra"], q["wall"]["tetrahedra"])
lines = ["<!-- solver-curved-tube:begin -->", "## Solver throughput (curved tube, FSI)", "",
         f"Measured by `bench/curved-tube-speed.sh` on {cpu}, 2 cores, {datetime.date.today()}: `--scene fsi` on "
         "cases/curved-tube (GOH case 3 with its fibres; the mesh, boundary conditions and solver of the case), the "
         "first steps of the prestretch's cosine ramp at dt = 1 ms, one rank, Newton to 1e-6 relative per block "
         "(`reused-lu`, docs/fsi.md). Fluid + wall tetrahedra: "
         + ", ".join(f"{l} {f} + {w}" for l, (f, w) in tets.items()) +
         ". The ramp's first steps carry little load: the pulse's steps need more Newton iterations "
         "(3.3 a step on the trends bench's small mesh, docs/fsi.md). Over so few steps the linear solve's time is "
         "mostly the MUMPS factorisation of the first tangent, which later steps reuse while GMRES needs at most "
         "10 iterations.",
         "",
         "| level | wall | nodes (+ twins) | tets | steps | s/step | Newton its/step | linear its/step | assembly (s) | linear solve (s) | wall (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append(f'| {r["level"]} | {r["wall"]} | {r["nodes"]} (+{r["twins"]}) | {r["tets"]} | {r["steps"]} | '
                 f'{float(r["s_per_step"]):.2f} | {r["newton_per_step"]} | {r["linear_per_step"]} | '
                 f'{r["assembly_s"]} | {r["linear_s"]} | {r["wall_s"]} |')
lines.append("<!-- solver-curved-tube:end -->")
doc = open(sys.argv[2]).read()
section = "\n".join(lines)
if "<!-- solver-curved-tube:begin -->" in doc:
    doc = re.sub(r"<!-- solver-curved-tube:begin -->.*?<!-- solver-curved-tube:end -->", lambda m: section, doc, flags=re.S)
else:
    doc = doc.replace("<!-- prestress:begin -->", section + "\n\n<!-- prestress:begin -->")
open(sys.argv[2], "w").write(doc)
PY
echo "[bench] wrote $CSV and docs/benchmarks.md (curved tube FSI section)"
