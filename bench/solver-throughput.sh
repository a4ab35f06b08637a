#!/usr/bin/env bash
# Solver throughput (a report, not a test): tunica-solve on the quarter-tube
# inflation (tests/solver) for neo-Hookean and GOH walls at several mesh
# sizes, on 1 and 2 MPI ranks: assembly throughput in element-quadrature-point
# evaluations per second per core (assemble() wall time: kernels, matrix
# insertion, communication), the element kernel alone, Newton and linear
# iterations per step, linear-solve and total times.
# With CONVERGENCE=1 also the neo-Hookean inflation error down to h = 0.0125
# (the finest level of docs/verification.md, too slow for the test suite).
# Writes bench/results/solver-throughput.csv and its section of docs/benchmarks.md
# (RENDER_ONLY=1: only rewrite the section from the last run's files in $OUT).
# The fluid part: tunica-solve --scene fluid on the curved-tube lumen meshes
# (make lumen, tunica-mesh --lumen-only) at coarse and medium, a dynamic
# ramp-up of the inflow, direct and fieldsplit linear solvers, 1 and 2 ranks:
# time per step, Newton and linear iterations, assembly throughput; writes
# bench/results/fluid-throughput.csv and the fluid section of docs/benchmarks.md.
# PARTS="solid fluid" (default) chooses the parts; FLUID_RUNS lists
# level:linear:ranks, FLUID_STEPS the time steps of each run.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-solver}
H=${H:-"0.035 0.025 0.0177"}
STEPS=${STEPS:-10}
CSV=bench/results/solver-throughput.csv
PARTS=${PARTS:-"solid fluid"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p bench/results "$OUT"
export TUNICA_BENCH_DIR=$OUT TUNICA_BENCH_H=$H
if [[ " $PARTS " == *" solid "* ]]; then
if [ "${RENDER_ONLY:-0}" != 1 ]; then
"$BIN/test_solver" --gtest_also_run_disabled_tests --gtest_filter=solver_bench.DISABLED_prepare > "$OUT/prepare.log"
"$BIN/test_solver" --gtest_also_run_disabled_tests --gtest_filter=solver_bench.DISABLED_kernel_throughput \
  | grep '^kernel' > "$OUT/kernel.log"
cat "$OUT/kernel.log"

material() {
  case $1 in
    nh) echo "{model: neo-hookean, mu: 1e6, incompressible: true}" ;;
    goh) echo "{model: goh, mu: 41.4 kPa, k1: 2018.8 kPa, k2: 20, kappa: 0.226, theta: 47 deg, incompressible: true}" ;;
  esac
}

echo "h,material,ranks,nodes,tets,steps,newton_per_step,linear_per_step,tangent_qp_per_s_per_core,linear_s,wall_s" > "$CSV"
for h in $H; do
  stem=$(printf "%s/tube-h%.4f" "$OUT" "$h")
  for m in nh goh; do
    cat > "$stem-$m-bench.yaml" <<EOF
material:
  wall: $(material $m)
boundary_conditions:
  wall_inlet: {type: fixed_axial}
  wall_outlet: {type: fixed_axial}
  sym_x: {type: fixed_axial}
  sym_y: {type: fixed_axial}
  interface: {type: pressure, value: $([ $m = nh ] && echo 2e5 || echo 120 mmHg), ramp: 1 s}
time: {dt: $(python3 -c "print(1/$STEPS)") s, steps: $STEPS, quasi_static: true}
EOF
    for np in 1 2; do
      out="$stem-$m-np$np"
      fibers=""
      [ $m = goh ] && fibers="--fibers $stem-fibers.h5"
      mpirun --oversubscribe -np $np "$BIN/tunica-solve" --case "$stem-$m-bench.yaml" --mesh "$stem.msh" $fibers \
        --out "$out" > "$out.log" 2>&1
      python3 - "$out/solver-log.json" "$h" "$m" >> "$CSV" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); a = d["assembly"]
newton = [n for s in d["steps"] for n in s["newton"]]
its = sum(n["iterations"] for n in newton); lin = sum(sum(n.get("linear_iterations", [])) for n in newton)
steps = len(d["steps"]); ranks = d["ranks"]
qp = a["tangent_element_evaluations"] * a["quadrature_points_per_element"] / (a["tangent_seconds"] * ranks)
print(f'{sys.argv[2]},{sys.argv[3]},{ranks},{d["nodes"]},{d["tetrahedra"]},{steps},{its/steps:.2f},{lin/steps:.2f},'
      f'{qp:.3g},{d["linear_solve_seconds"]:.2f},{d["wall_seconds"]:.2f}')
EOF
      tail -1 "$CSV"
    done
  done
done

if [ "${CONVERGENCE:-0}" = 1 ]; then
  export TUNICA_BENCH_H="0.05 0.035 0.025 0.0177 0.0125" TUNICA_BENCH_STEPS=40
  "$BIN/test_solver" --gtest_also_run_disabled_tests --gtest_filter=solver_bench.DISABLED_prepare > /dev/null
  "$BIN/test_solver" --gtest_also_run_disabled_tests --gtest_filter=solver_bench.DISABLED_inflation_convergence \
    | grep '^convergence' > "$OUT/convergence.log"
  cat "$OUT/convergence.log"
fi
fi  # RENDER_ONLY

python3 - "$CSV" "$OUT" <<'EOF'
import os, re, subprocess, sys, datetime
csv, out = sys.argv[1], sys.argv[2]
rows = [l.strip().split(",") for l in open(csv)][1:]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
lines = ["<!-- solver-throughput:begin -->", "## Solver throughput (tunica-solve, solid)", "",
         f"Measured by `bench/solver-throughput.sh` on {os.cpu_count()} cores, {cpu}, "
         f"{datetime.date.today().isoformat()}: quasi-static inflation of the quarter tube of tests/solver "
         "(R_i 0.3, R_o 0.45, L 0.1 cm), incompressible neo-Hookean (mu 1 MPa, 150 mmHg) and GOH "
         "(paper's abdominal aorta, kappa 0.226, 120 mmHg), linear pressure ramp in the given steps, default "
         "solver (MUMPS LU, AIJ matrix). Throughput = element-quadrature-point evaluations (5 per element) per "
         "second per core of `assemble()` with the tangent (kernels, MatSetValuesBlocked, assembly "
         "communication); 2 ranks run oversubscribed on the same 2 cores. Linear its/step = Newton "
         "its/step: one direct solve per iteration. The machine is shared with other jobs: equal work "
         "can differ in time by up to 2x between rows. MUMPS runs on Debian's reference BLAS "
         "(libblas3, no OpenBLAS installed), which dominates the linear-solve time; `-mat_type baij` "
         "roughly doubles the assembly rate (block insertion) and works with MUMPS and ASM/ILU.", "",
         "| h (cm) | wall | ranks | nodes | tets | steps | Newton its/step | linear its/step | assembly (qp/s/core) | linear solve (s) | wall (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append("| " + " | ".join(r) + " |")
kernel = open(os.path.join(out, "kernel.log")).read().strip().splitlines()
lines += ["", "The element kernel alone (`SolidKernel::evaluate`, one core, no matrix insertion):", ""]
lines += ["    " + k for k in kernel]
conv = os.path.join(out, "convergence.log")
if os.path.exists(conv):
    lines += ["", "Incompressible neo-Hookean inflation error (40 load steps; docs/verification.md):", ""]
    lines += ["    " + k for k in open(conv).read().strip().splitlines()]
lines += ["<!-- solver-throughput:end -->"]
block = "\n".join(lines) + "\n"
doc = open("docs/benchmarks.md").read() if os.path.exists("docs/benchmarks.md") else "# Benchmarks\n"
pattern = re.compile(r"<!-- solver-throughput:begin -->.*?<!-- solver-throughput:end -->\n?", re.S)
doc = pattern.sub(block, doc) if pattern.search(doc) else doc.rstrip("\n") + "\n\n" + block
open("docs/benchmarks.md", "w").write(doc)
print("[bench] wrote the solver section of docs/benchmarks.md")
EOF
fi  # solid

if [[ " $PARTS " == *" fluid "* ]]; then
FLUID_RUNS=${FLUID_RUNS:-"coarse:direct:1 coarse:fieldsplit:1 coarse:fieldsplit:2 medium:fieldsplit:1 medium:fieldsplit:2"}
FLUID_STEPS=${FLUID_STEPS:-3}
FCSV=bench/results/fluid-throughput.csv
if [ "${RENDER_ONLY:-0}" != 1 ]; then
echo "level,linear,ranks,nodes,tets,steps,s_per_step,newton_per_step,linear_per_step,tangent_qp_per_s_per_core,assembly_s,linear_s,wall_s" > "$FCSV"
for run in $FLUID_RUNS; do
  IFS=: read -r level linear np <<< "$run"
  mesh="$OUT/fluid-$level/mesh.msh"
  if [ ! -f "$mesh" ]; then
    make -f Makefile.cases CASE=curved-tube LEVEL=$level NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs" lumen \
      > "$OUT/fluid-$level-lumen.log"
    "$BIN/tunica-mesh" --case cases/curved-tube/case.yaml --level $level \
      --lumen "$OUT/runs/curved-tube/$level/lumen.vtp" --lumen-only --out "$OUT/fluid-$level" > "$OUT/fluid-$level-mesh.log"
  fi
  # Coronary-like flow (r 0.15 cm): 0.5 cm^3/s (Re ~ 56) reached by a cosine ramp.
  cat > "$OUT/fluid-$linear.yaml" <<EOF
material:
  fluid: {density: 1.06, viscosity: 0.04}
fluid:
  inlet: {face: inlet, flow: 0.5, ramp: 0.02 s}
  walls: [interface]
  outlets:
    outlet_vessel: {type: pressure, value: 0}
time: {dt: 0.005 s, steps: $FLUID_STEPS}
solver:
  linear: $linear
  newton: {rtol: 1e-6, atol: 1e-10}
EOF
  out="$OUT/fluid-$level-$linear-np$np"
  mpirun --oversubscribe -np $np "$BIN/tunica-solve" --scene fluid --case "$OUT/fluid-$linear.yaml" --mesh "$mesh" \
    --out "$out" > "$out.log" 2>&1
  python3 - "$out/solver-log.json" "$level" "$linear" >> "$FCSV" <<'EOF'
import json, sys
d = json.load(open(sys.argv[1])); a = d["assembly"]; steps = d["steps"]; n = len(steps); ranks = d["ranks"]
qp = a["tangent_element_evaluations"] * a["quadrature_points_per_element"] / (a["tangent_seconds"] * ranks)
print(f'{sys.argv[2]},{sys.argv[3]},{ranks},{d["nodes"]},{d["tetrahedra"]},{n},'
      f'{sum(s["seconds"] for s in steps)/n:.2f},{sum(s["newton_iterations"] for s in steps)/n:.2f},'
      f'{sum(s["linear_iterations"] for s in steps)/n:.2f},{qp:.3g},{a["tangent_seconds"] + a["residual_seconds"]:.2f},'
      f'{d["linear_solve_seconds"]:.2f},{d["wall_seconds"]:.2f}')
EOF
  tail -1 "$FCSV"
done
fi  # RENDER_ONLY

python3 - "$FCSV" <<'EOF'
import os, re, sys, datetime
rows = [l.strip().split(",") for l in open(sys.argv[1])][1:]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
lines = ["<!-- solver-fluid:begin -->", "## Solver throughput (tunica-solve, fluid)", "",
         f"Measured by `bench/solver-throughput.sh` (PARTS=fluid) on {os.cpu_count()} cores, {cpu}, "
         f"{datetime.date.today().isoformat()}: the rigid-wall fluid scene on the curved-tube lumen meshes "
         "(`make lumen`, `tunica-mesh --lumen-only`: boundary layers split into tetrahedra), Newtonian blood "
         "(rho 1.06, mu 0.04), inflow 0.5 cm^3/s reached by a 0.02 s cosine ramp, pressure outlet, "
         "generalized-alpha (rho_inf 0), dt 5 ms, Newton rtol 1e-6 per block. `direct` = MUMPS LU (Debian's "
         "reference BLAS); `fieldsplit` = FGMRES + Schur (v | p) split, selfp, BoomerAMG on both blocks "
         "(docs/solver.md \"Linear solver\"), Krylov rtol 1e-8. s/step = wall time of a time step (assemblies, "
         "solves); assembly throughput = element-quadrature-point evaluations (5 per element) per second per "
         "core of `assemble()` with the tangent; linear its/step = Krylov iterations (the direct solve counts "
         "one per Newton iteration). 2 ranks share the same 2 cores with other jobs "
         f"(load average {os.getloadavg()[1]:.1f} over the 5 minutes before rendering): times vary by up to 2x.", "",
         "| level | linear | ranks | nodes | tets | steps | s/step | Newton its/step | linear its/step | assembly (qp/s/core) | assembly (s) | linear solve (s) | wall (s) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
lines += ["| " + " | ".join(r) + " |" for r in rows]
lines += ["<!-- solver-fluid:end -->"]
block = "\n".join(lines) + "\n"
doc = open("docs/benchmarks.md").read()
pattern = re.compile(r"<!-- solver-fluid:begin -->.*?<!-- solver-fluid:end -->\n?", re.S)
if pattern.search(doc):
    doc = pattern.sub(block, doc)
elif "<!-- solver-throughput:end -->\n" in doc:
    doc = doc.replace("<!-- solver-throughput:end -->\n", "<!-- solver-throughput:end -->\n\n" + block, 1)
else:
    doc = doc.rstrip("\n") + "\n\n" + block
open("docs/benchmarks.md", "w").write(doc)
print("[bench] wrote the fluid section of docs/benchmarks.md")
EOF
fi  # fluid
