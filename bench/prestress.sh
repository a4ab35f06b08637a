#!/usr/bin/env bash
# The prestress stage (tunica-prestress, Algorithm 3; docs/prestress.md) on
# the curved tube at 80 mmHg (case.yaml's prestress section), for the
# paper's GOH case 3 and neo-Hookean case 1 walls: iterations, |u|_inf at
# the end, wall time. A report, not a test. Writes bench/results/prestress.csv
# and the "Prestress" section of docs/benchmarks.md.
#   bench/prestress.sh [levels...]      (default: coarse)
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-runs}
CSV=bench/results/prestress.csv
LEVELS=${*:-coarse}
mkdir -p bench/results
VARIANTS=${VARIANTS:-nh-case1 goh-case3}
echo "level,variant,relaxation,converged,iterations,newton_iterations,displacement_inf_cm,first_displacement_cm,seconds" > "$CSV"
for level in $LEVELS; do
  for variant in $VARIANTS; do
    rm -f "$RUNS/curved-tube/$level/variants/$variant/prestress.h5"
    log="$RUNS/curved-tube/$level/variants/$variant/prestress-bench.log"
    mkdir -p "$(dirname "$log")"
    start=$(date +%s.%N)
    ok=yes
    make -f Makefile.cases NO_BUILD=1 RUNS="$RUNS" CASE=curved-tube LEVEL="$level" VARIANT="$variant" prestress > "$log" 2>&1 || ok=no
    seconds=$(/usr/bin/python3 -c "import time; print(time.time() - $start)")
    # The iterations from the progress lines (a run that does not converge writes no prestress-log.json).
    build/bin/tunica-config --case cases/curved-tube/case.yaml --variant "$variant" --section prestress \
      --out /tmp/tunica-prestress-section.yaml
    omega=$(sed -n 's/.*relaxation: *\([0-9.]*\).*/\1/p' /tmp/tunica-prestress-section.yaml)
    /usr/bin/python3 - "$log" "$level" "$variant,${omega:-1}" "$ok" "$seconds" >> "$CSV" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
its = re.findall(r"prestress iteration \d+: \|u\|_inf ([0-9.e+-]+) cm, (\d+) Newton", text)
u = [float(a) for a, _ in its]
print(f'{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{len(u)},{sum(int(n) for _, n in its)},'
      f'{u[-1] if u else float("nan"):.3e},{u[0] if u else float("nan"):.3e},{float(sys.argv[5]):.0f}')
PY
    tail -1 "$CSV"
  done
done
/usr/bin/python3 - "$CSV" docs/benchmarks.md <<'PY'
import csv, re, subprocess, sys, datetime
rows = list(csv.DictReader(open(sys.argv[1])))
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
lines = ["<!-- prestress:begin -->", "## Prestress (tunica-prestress)", "",
         f"Measured by `bench/prestress.sh` on {cpu}, 2 cores, {datetime.date.today()}, one rank: Algorithm 3 on the "
         "curved tube's wall at 80 mmHg (case.yaml `prestress`: tolerance 1e-6 cm on |u|_inf; backward-Euler "
         "pseudo-steps of 0.1 s; the wall's constraints of the benchmark: axial components of both annuli and the "
         "inlet's radial line), fibres of `tunica-fiber` for GOH. Each iteration is one Newton solve of the wall "
         "from rest with the current sigma0 (docs/prestress.md).", "",
         "| level | wall | relaxation | converged | iterations | Newton its (all) | first \\|u\\|_inf (cm) | last \\|u\\|_inf (cm) | wall time (s) |",
         "|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append(f'| {r["level"]} | {r["variant"]} | {r["relaxation"]} | {r["converged"]} | {r["iterations"]} | {r["newton_iterations"]} | '
                 f'{r["first_displacement_cm"]} | {r["displacement_inf_cm"]} | {r["seconds"]} |')
lines.append("<!-- prestress:end -->")
doc = open(sys.argv[2]).read()
section = "\n".join(lines)
if "<!-- prestress:begin -->" in doc:
    doc = re.sub(r"<!-- prestress:begin -->.*?<!-- prestress:end -->", lambda m: section, doc, flags=re.S)
else:
    doc = doc.replace("<!-- fiber-throughput:begin -->", section + "\n\n<!-- fiber-throughput:begin -->")
open(sys.argv[2], "w").write(doc)
PY
echo "[bench] wrote $CSV and docs/benchmarks.md (Prestress section)"
