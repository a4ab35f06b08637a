#!/usr/bin/env bash
# FSI scaling (a report, not a test; issue 30): tunica-solve --scene fsi on
# cases/curved-tube (GOH case 3 with its fibres) at each level of LEVELS, the
# first STEPS steps of the prestretch ramp at dt = 1 ms, with each linear
# solver of LINEARS on each rank count of RANKS, one run after the other on
# the same machine: the first step (it carries the set-up: an LU's
# factorization, the block preconditioner's AMG hierarchies and wall factor),
# the later steps' mean, Newton and linear iterations per step, the mesh
# motion's time, peak resident memory of the largest rank. Writes
# bench/results/scaling.csv, bench/results/scaling.png (time per step and
# memory against tetrahedra, log-log, with fitted exponents) and the section
# "Scaling" of docs/benchmarks.md.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-scaling}
STEPS=${STEPS:-3}
LEVELS=${LEVELS:-"coarse medium fine"}
LINEARS=${LINEARS:-"reused-lu block"}
RANKS=${RANKS:-"1"}
CSV=bench/results/scaling.csv
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
source bench/lib/curved-tube-case.sh
prepare_curved_tube
echo "level,linear,ranks,fluid_tets,wall_tets,tets,steps,first_step_s,later_s_per_step,newton_per_step,linear_per_step,inner_per_newton,mesh_motion_s,peak_mb,wall_s" > "$CSV"
for level in $LEVELS; do
  run="$OUT/runs/curved-tube/$level"
  curved_tube_fibers "$level"
  for linear in $LINEARS; do
    sed "s/linear: [a-z-]*/linear: $linear/" "$OUT/curved-tube/case.yaml" > "$OUT/curved-tube/$linear.yaml"
    for ranks in $RANKS; do
      out="$OUT/solve-$level-$linear-np$ranks"
      launch=""
      [ "$ranks" -gt 1 ] && launch="mpirun -np $ranks"
      echo "[bench] curved-tube $level $linear $ranks rank(s): $STEPS FSI steps"
      if ! $launch "$BIN/tunica-solve" --scene fsi --case "$OUT/curved-tube/$linear.yaml" --level "$level" \
        --mesh "$run/mesh.msh" --fibers "$run/fibers.h5" --out "$out" > "$out.log" 2>&1; then
        echo "[bench]   failed (see $out.log)"; continue
      fi
      /usr/bin/python3 - "$out/solver-log.json" "$run/mesh-quality.json" "$level" "$linear" "$ranks" >> "$CSV" <<'PY'
import json, sys
log = json.load(open(sys.argv[1])); q = json.load(open(sys.argv[2]))["regions"]
s = log["steps"]; n = len(s)
later = [x["seconds"] for x in s[1:]] or [s[0]["seconds"]]
f, w = q["fluid"]["tetrahedra"], q["wall"]["tetrahedra"]
print(f'{sys.argv[3]},{sys.argv[4]},{sys.argv[5]},{f},{w},{f + w},{n},{s[0]["seconds"]:.2f},'
      f'{sum(later) / len(later):.2f},{sum(x["newton_iterations"] for x in s) / n:.2f},'
      f'{sum(x["linear_iterations"] for x in s) / n:.2f},'
      f'{sum(x.get("inner_linear_iterations", 0) for x in s) / sum(x["newton_iterations"] for x in s):.1f},'
      f'{log.get("mesh_motion", {}).get("seconds", 0):.2f},'
      f'{log["peak_memory_mb"]:.0f},{log["wall_seconds"]:.1f}')
PY
      tail -1 "$CSV"
    done
  done
done

/usr/bin/python3 - "$CSV" docs/benchmarks.md bench/results/scaling.png <<'PY'
import csv, math, re, subprocess, sys, datetime
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()

def slope(xs, ys):  # least-squares exponent of y ~ x^a
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    d = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / d if d > 0 else float("nan")

fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
exponents = []
for (linear, ranks) in sorted({(r["linear"], r["ranks"]) for r in rows}):
    rs = sorted((r for r in rows if r["linear"] == linear and r["ranks"] == ranks), key=lambda r: int(r["tets"]))
    if not rs:
        continue
    x = [int(r["tets"]) for r in rs]
    for ax, key, label in ((axes[0], "first_step_s", "first step (s)"), (axes[1], "later_s_per_step", "later steps (s/step)"),
                           (axes[2], "peak_mb", "peak memory per rank (MB)")):
        y = [float(r[key]) for r in rs]
        a = slope(x, y) if len(x) > 1 else float("nan")
        ax.loglog(x, y, "o-", label=f"{linear}, {ranks} rank(s): exponent {a:.2f}")
        ax.set_xlabel("tetrahedra"); ax.set_ylabel(label); ax.grid(True, which="both", alpha=0.3)
        exponents.append(f"{linear} on {ranks} rank(s), {label}: {a:.2f}")
for ax in axes:
    ax.legend(fontsize=8)
fig.suptitle("curved tube, GOH case 3, FSI at dt = 1 ms")
fig.tight_layout()
fig.savefig(sys.argv[3], dpi=110)

lines = ["<!-- scaling:begin -->", "## Scaling (curved tube, FSI)", "",
         f"Measured by `bench/scaling.sh` on {cpu}, 2 cores, {datetime.date.today()}, one run after the other: "
         "`--scene fsi` on cases/curved-tube (GOH case 3 with its fibres, the case's boundary conditions), the first "
         "steps of the prestretch ramp at dt = 1 ms, Newton to 1e-6 relative per block. Outer linear iterations: the "
         "Krylov iterations over the Jacobian-free operator (a residual and a mesh extension each); inner: the block "
         "preconditioner's GMRES iterations on the assembled tangent. `reused-lu` = GMRES on the "
         "Jacobian-free operator preconditioned by the MUMPS LU of the whole tangent, the mesh motion by its own LU; "
         "`block` = the block preconditioner (docs/solver.md \"Block preconditioner\": no factorization of the whole "
         "system, the mesh motion by CG + GAMG). The first step carries each set-up (the LU's factorization; the "
         "AMG hierarchies and the wall's factor). Peak memory: the largest rank's resident set (getrusage), the whole "
         "process. Plot: `bench/results/scaling.png`.", "",
         "| level | linear | ranks | tets (fluid + wall) | steps | first step (s) | later (s/step) | Newton its/step | outer linear its/step | inner its per Newton it | mesh motion (s) | peak memory (MB) | MB per M tets | wall (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    per_m = float(r["peak_mb"]) / (int(r["tets"]) / 1e6)
    lines.append(f'| {r["level"]} | {r["linear"]} | {r["ranks"]} | {r["tets"]} ({r["fluid_tets"]} + {r["wall_tets"]}) | '
                 f'{r["steps"]} | {r["first_step_s"]} | {r["later_s_per_step"]} | {r["newton_per_step"]} | '
                 f'{r["linear_per_step"]} | {r["inner_per_newton"]} | {r["mesh_motion_s"]} | {r["peak_mb"]} | {per_m:.0f} | '
                 f'{r["wall_s"]} |')
lines += ["", "Fitted exponents (time or memory ~ tetrahedra^a, least squares over the levels):", ""]
lines += [f"- {e}" for e in exponents]
lines.append("<!-- scaling:end -->")
doc = open(sys.argv[2]).read()
section = "\n".join(lines)
if "<!-- scaling:begin -->" in doc:
    doc = re.sub(r"<!-- scaling:begin -->.*?<!-- scaling:end -->", lambda m: section, doc, flags=re.S)
else:
    doc = doc.replace("<!-- prestress:begin -->", section + "\n\n<!-- prestress:begin -->")
open(sys.argv[2], "w").write(doc)
PY
echo "[bench] wrote $CSV, bench/results/scaling.png and docs/benchmarks.md (Scaling)"
