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
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-solver}
H=${H:-"0.035 0.025 0.0177"}
STEPS=${STEPS:-10}
CSV=bench/results/solver-throughput.csv
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p bench/results "$OUT"
export TUNICA_BENCH_DIR=$OUT TUNICA_BENCH_H=$H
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
