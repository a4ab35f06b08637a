#!/usr/bin/env bash
# Assembly throughput (issue 30, Deliver 4; a report, not a test): the
# element kernels alone and Assembler::assemble() with and without the
# tangent, on a Kuhn box of N^3 cubes (lower half fluid, upper half wall),
# for the fluid VMS kernel, the GOH wall with fibres and the neo-Hookean
# wall, one rank (tests/fem/bench_assembly.cpp). Best of REPEATS runs.
# BASELINE=<other build's bin folder> runs that build's test_fem too, turn
# about with this one's, and puts both in the table, named BASELINE_NAME
# (that build needs tests/fem/bench_assembly.cpp: copy it there first).
# Writes bench/results/assembly-throughput.csv and the section
# "Assembly throughput" of docs/benchmarks.md.   N=24 REPEATS=3 bench/assembly-throughput.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
N=${N:-24}
REPEATS=${REPEATS:-3}
BASELINE=${BASELINE:-}
BASELINE_NAME=${BASELINE_NAME:-$BASELINE}  # how the table names it (a commit)
CSV=bench/results/assembly-throughput.csv
mkdir -p bench/results
log=$(mktemp)
for r in $(seq "$REPEATS"); do
  for build in ${BASELINE:+baseline} this; do
    bin=$BIN; [ "$build" = baseline ] && bin=$BASELINE
    TUNICA_BENCH_N=$N "$bin/test_fem" --gtest_also_run_disabled_tests --gtest_filter='assembly_bench.*' \
      | grep '^assembly' | sed "s/^/$build /" >> "$log"
  done
done
cat "$log"
/usr/bin/python3 - "$log" "$CSV" docs/benchmarks.md "$N" "$BASELINE_NAME" <<'PY'
import re, subprocess, sys, datetime
log, csv, doc, n, baseline = sys.argv[1:6]
names = ["fluid (ALE VMS)", "wall, GOH with fibres", "wall, neo-Hookean"]
best, seen = {}, {}
for line in open(log):
    build, rest = line.split(" ", 1)
    m = re.search(r"assembly \w+: (\d+) tets, kernel with tangent ([\d.e+]+) qp/s, assemble\(\) with tangent ([\d.e+]+) "
                  r"qp/s \(([\d.]+) s\), residual only ([\d.e+]+) qp/s", rest)
    i = seen.get(build, 0); seen[build] = i + 1
    key = (build, names[i % 3])
    row = [float(x) for x in m.groups()]
    if key not in best or row[2] > best[key][2]: best[key] = row
with open(csv, "w") as f:
    f.write("build,kernel,tets,kernel_qp_per_s,assemble_tangent_qp_per_s,assemble_tangent_s,assemble_residual_qp_per_s\n")
    for (b, k), r in best.items(): f.write(f"{b},{k},{int(r[0])},{r[1]:.3g},{r[2]:.3g},{r[3]},{r[4]:.3g}\n")
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
rev = subprocess.run("git rev-parse --short HEAD", shell=True, capture_output=True, text=True).stdout.strip()
lines = ["<!-- assembly-throughput:begin -->", "## Assembly throughput (bench/assembly-throughput.sh)", "",
         f"Measured on {cpu}, one rank, {datetime.date.today()}, best of the runs: a Kuhn box of {n}^3 cubes (6 tets each), "
         "the lower half fluid, the upper half wall; quadrature-point evaluations (5 per tetrahedron) per second of the "
         "element kernel alone (residual and tangent) and of `Assembler::assemble()` into a matrix whose pattern an "
         "earlier assembly set (as every Newton iteration after a solve's first), with the tangent and without it."
         + (f" `baseline`: a build of {baseline}, run in turn with this one ({rev})."
            if baseline else ""), "",
         "| build | kernel | tets | kernel (qp/s) | assemble() with tangent (qp/s) | time (s) | assemble() residual only (qp/s) |",
         "|---|---|---|---|---|---|---|"]
for name in names:
    for b in ["baseline", "this"]:
        if (b, name) not in best: continue
        r = best[(b, name)]
        label = "baseline" if b == "baseline" else rev
        lines.append(f"| {label} | {name} | {int(r[0])} | {r[1]:.3g} | {r[2]:.3g} | {r[3]:.3f} | {r[4]:.3g} |")
lines.append("<!-- assembly-throughput:end -->")
open(log + ".md", "w").write("\n".join(lines) + "\n")
subprocess.run(["/usr/bin/python3", "bench/lib/doc_section.py", "assembly-throughput", log + ".md", doc], check=True)
PY
rm -f "$log" "$log.md"
