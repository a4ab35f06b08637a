#!/usr/bin/env bash
# Assembly throughput (issue 30, Deliver 4; a report, not a test): the
# element kernels alone and Assembler::assemble() with and without the
# tangent, on a Kuhn box of N^3 cubes (lower half fluid, upper half wall),
# for the fluid VMS kernel, the GOH wall with fibres and the neo-Hookean
# wall, one rank (tests/fem/bench_assembly.cpp). Best of REPEATS runs.
# Writes bench/results/assembly-throughput.csv and the section
# "Assembly throughput" of docs/benchmarks.md.   N=24 REPEATS=3 bench/assembly-throughput.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
N=${N:-24}
REPEATS=${REPEATS:-3}
CSV=bench/results/assembly-throughput.csv
mkdir -p bench/results
log=$(mktemp)
for r in $(seq "$REPEATS"); do
  TUNICA_BENCH_N=$N "$BIN/test_fem" --gtest_also_run_disabled_tests --gtest_filter='assembly_bench.*' | grep '^assembly' >> "$log"
done
cat "$log"
/usr/bin/python3 - "$log" "$CSV" docs/benchmarks.md "$N" <<'PY'
import re, subprocess, sys, datetime
log, csv, doc, n = sys.argv[1:5]
names = ["fluid (ALE VMS)", "wall, GOH with fibres", "wall, neo-Hookean"]
best = {}
for i, line in enumerate(open(log)):
    m = re.search(r"assembly \w+: (\d+) tets, kernel with tangent ([\d.e+]+) qp/s, assemble\(\) with tangent ([\d.e+]+) "
                  r"qp/s \(([\d.]+) s\), residual only ([\d.e+]+) qp/s", line)
    name = names[i % 3]
    row = [float(x) for x in m.groups()]
    if name not in best or row[2] > best[name][2]: best[name] = row
with open(csv, "w") as f:
    f.write("kernel,tets,kernel_qp_per_s,assemble_tangent_qp_per_s,assemble_tangent_s,assemble_residual_qp_per_s\n")
    for k, r in best.items(): f.write(f"{k},{int(r[0])},{r[1]:.3g},{r[2]:.3g},{r[3]},{r[4]:.3g}\n")
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
lines = ["<!-- assembly-throughput:begin -->", "## Assembly throughput (bench/assembly-throughput.sh)", "",
         f"Measured on {cpu}, one rank, {datetime.date.today()}, best of the runs: a Kuhn box of {n}^3 cubes (6 tets each), "
         "the lower half fluid, the upper half wall; quadrature-point evaluations (5 per tetrahedron) per second of the "
         "element kernel alone (residual and tangent) and of `Assembler::assemble()` into a matrix whose pattern an "
         "earlier assembly set (as every Newton iteration after a solve's first), with the tangent and without it.", "",
         "| kernel | tets | kernel (qp/s) | assemble() with tangent (qp/s) | time (s) | assemble() residual only (qp/s) |",
         "|---|---|---|---|---|---|"]
for k, r in best.items():
    lines.append(f"| {k} | {int(r[0])} | {r[1]:.3g} | {r[2]:.3g} | {r[3]:.3f} | {r[4]:.3g} |")
lines.append("<!-- assembly-throughput:end -->")
open(log + ".md", "w").write("\n".join(lines) + "\n")
subprocess.run(["/usr/bin/python3", "bench/lib/doc_section.py", "assembly-throughput", log + ".md", doc], check=True)
PY
rm -f "$log" "$log.md"
