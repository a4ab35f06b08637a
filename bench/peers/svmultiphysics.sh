#!/usr/bin/env bash
# Head-to-head with svMultiPhysics (issue 30, Deliver 7; a report, not a
# test): the pressure-wave tube (bench/fsi-wave-case.yaml) meshed at 0.1 cm,
# the same mesh for both (`tunica-export --to svmultiphysics`: its
# mesh-complete folders and an FSI input with the same neo-Hookean wall,
# inlet pressure pulse, outlet resistance, fixed wall rings, dt, step count
# and Newton tolerance), run back to back on 1 and 2 ranks (Tunica with the
# LU of the whole system, `reused-lu`, and with the block preconditioner,
# `block`; svMultiPhysics with its FSILS): time per step
# (the first apart: Tunica factors its LU there), Newton iterations per
# step, peak memory (/usr/bin/time, the largest rank), and the wall's
# largest displacement at the last step (Tunica's fsi.csv
# max_displacement_wall; svMultiPhysics' Displacement range in its last
# result file, the mesh motion of the fluid nodes included, which is never
# larger than the wall's). Writes bench/results/svmultiphysics.csv and the
# section "Head-to-head with svMultiPhysics" of docs/benchmarks.md.
#
#   SVMP=/path/to/svmultiphysics [STEPS=10] [RANKS="1 2"] [LINEARS="reused-lu block"] \
#     bench/peers/svmultiphysics.sh
#
# Without SVMP it says how to get one and exits 0 (how to build it: the
# header of bench/peers/svmultiphysics-load.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib/wave_case.sh
require_svmp
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-svmp}
STEPS=${STEPS:-10}
RANKS=${RANKS:-"1 2"}
LINEARS=${LINEARS:-"reused-lu block"}
LEVELS=${LEVELS:-"medium"}  # the wave case's levels: medium 0.1 cm, fine 0.047 cm
CSV=bench/results/svmultiphysics.csv
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p bench/results
wave_case "$OUT/wave" "$STEPS"

echo "level,solver,linear,ranks,fluid_tets,wall_tets,steps,first_step_s,s_per_step,newton_per_step,peak_mb,max_displacement_wall" > "$CSV"
for level in $LEVELS; do
make --no-print-directory -f Makefile.cases NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs" \
  CASE="$OUT/wave" LEVEL="$level" mesh > "$OUT/mesh-$level.log" 2>&1
mesh="$OUT/runs/wave/$level/mesh.msh"
quality="$OUT/runs/wave/$level/mesh-quality.json"
"$BIN/tunica-export" --to svmultiphysics --case "$OUT/wave/case.yaml" --level "$level" --mesh "$mesh" \
  --out "$OUT/export-$level" > "$OUT/export-$level.log" 2>&1
for ranks in $RANKS; do
  launch=""
  [ "$ranks" -gt 1 ] && launch="mpirun --oversubscribe -np $ranks"
  for linear in $LINEARS; do
  out="$OUT/tunica-$level-$linear-np$ranks"
  sed "s/linear: [a-z-]*/linear: $linear/" "$OUT/wave/case.yaml" > "$OUT/wave/$linear.yaml"
  echo "[bench] $level: Tunica ($linear), $ranks rank(s)"
  /usr/bin/time -f "%M" -o "$out.time" $launch "$BIN/tunica-solve" --scene fsi --case "$OUT/wave/$linear.yaml" \
    --level "$level" --mesh "$mesh" --out "$out" > "$out.log" 2>&1
  /usr/bin/python3 - "$out" "$ranks" "$quality" "$linear" "$level" >> "$CSV" <<'PY'
import csv, json, sys
out, ranks, quality, linear, level = sys.argv[1:]
q = json.load(open(quality))["regions"]
steps = json.load(open(f"{out}/solver-log.json"))["steps"]
last = list(csv.DictReader(open(f"{out}/fsi.csv")))[-1]
later = steps[1:] or steps
print(",".join(map(str, [level, "tunica", linear, ranks, q["fluid"]["tetrahedra"], q["wall"]["tetrahedra"], len(steps),
                         round(steps[0]["seconds"], 3), round(sum(s["seconds"] for s in later) / len(later), 3),
                         round(sum(s["newton_iterations"] for s in steps) / len(steps), 2),
                         int(open(f"{out}.time").read().split()[-1]) // 1024, last["max_displacement_wall"]])))
PY
  tail -1 "$CSV"
  done
  dir="$OUT/svmp-$level-np$ranks"
  rm -rf "$dir"; cp -r "$OUT/export-$level" "$dir"
  echo "[bench] $level: svMultiPhysics, $ranks rank(s)"
  (cd "$dir" && /usr/bin/time -f "%M" -o svmp.time $launch "$SVMP" solver.xml > svmultiphysics.log 2>&1)
  /usr/bin/python3 - "$dir" "$ranks" "$quality" "$STEPS" "$level" >> "$CSV" <<'PY'
import glob, json, re, sys
folder, ranks, quality, steps, level = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), sys.argv[5]
q = json.load(open(quality))["regions"]
log = open(folder + "/svmultiphysics.log").read()
# Its FSI Newton lines, " FS <step>-<iteration>[s]  <elapsed s>  [dB ...]": the last of each step ends it.
lines = re.findall(r"^ FS (\d+)-(\d+)s?\s+(\S+)\s+\[", log, re.M)
end = {}
iterations = {}
for step, it, t in lines:
    end[int(step)] = float(t)
    iterations[int(step)] = max(iterations.get(int(step), 0), int(it))
n = max(end)
later = (end[n] - end[1]) / (n - 1) if n > 1 else end[1]
result = sorted(glob.glob(folder + "/*-procs/result_*.vtu"))[-1]
head = open(result, "rb").read(4000).decode("latin-1")
u = re.search(r'Name="Displacement"[^>]*RangeMax="([^"]+)"', head).group(1)
print(",".join(map(str, [level, "svmultiphysics", "fsils", ranks, q["fluid"]["tetrahedra"], q["wall"]["tetrahedra"], n,
                         round(end[1], 3), round(later, 3), round(sum(iterations.values()) / n, 2),
                         int(open(folder + "/svmp.time").read().split()[-1]) // 1024, float(u)])))
PY
  tail -1 "$CSV"
done
done

/usr/bin/python3 - "$CSV" > "$OUT/section.md" <<'PY'
import csv, datetime, subprocess, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
print("<!-- svmp-head-to-head:begin -->")
print("## Head-to-head with svMultiPhysics\n")
r0 = rows[0]
print(f"Measured by `bench/peers/svmultiphysics.sh` ({datetime.date.today()}, {cpu}, 2 cores), one run: the "
      f"pressure-wave tube meshed at 0.1 cm (medium) and 0.047 cm (fine), the same "
      "mesh and physics for both (`tunica-export --to svmultiphysics`), the first "
      f"{r0['steps']} steps of the inlet pulse at dt = 1e-4 s. Tunica: `reused-lu` (GMRES preconditioned by "
      "the MUMPS LU of the whole system, reused over steps) and `block` (the block preconditioner, no "
      "factorization of the whole system; docs/solver.md); svMultiPhysics: built from its public source, its "
      "own FSILS linear solver and defaults. First step: "
      "its wall time (Tunica factors its LU there; svMultiPhysics' figure includes its set-up); s/step: the "
      "mean of the later steps. Peak: /usr/bin/time's largest resident set (of one rank under mpirun). "
      "Displacement: the wall's largest |u| at the last step.\n")
print("| mesh | tets fluid + wall | solver | linear | ranks | first step (s) | s/step | Newton/step | peak (MB) | max wall displacement (cm) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['level']} | {r['fluid_tets']} + {r['wall_tets']} | {r['solver']} | {r['linear']} | {r['ranks']} | {r['first_step_s']} | {r['s_per_step']} | {r['newton_per_step']} | "
          f"{r['peak_mb']} | {float(r['max_displacement_wall']):.4g} |")
by = {(r["level"], r["linear"], r["ranks"]): r for r in rows}
notes = []
for level, ranks in sorted({(r["level"], r["ranks"]) for r in rows}):
    s = by.get((level, "fsils", ranks))
    for linear in sorted({r["linear"] for r in rows if r["solver"] == "tunica"}):
        t = by.get((level, linear, ranks))
        if t and s:
            du = float(t["max_displacement_wall"]) / float(s["max_displacement_wall"]) - 1
            notes.append(f"{level}, {ranks} rank(s), `{linear}`: time per step {float(t['s_per_step']) / float(s['s_per_step']):.2f}x "
                         f"svMultiPhysics', peak memory {float(t['peak_mb']) / float(s['peak_mb']):.1f}x, "
                         f"the wall's displacement {100 * du:+.1f} %")
print("\n" + "; ".join(notes) + ".")
print("\nThe first run of this bench put the displacements 7.9 % apart at the last step and 1.2 % at the one "
      "before: svMultiPhysics fits a linear trend and Fourier modes to a temporal values file over its span "
      "and wraps the time by that span, so the exported inlet table, which ended at the run's last time, gave "
      "its starting value (0) there. The export's tables now run a tenth past the run (at least 2 steps); "
      "the first step still differs most (the start of the generalized-alpha schemes).")
print("<!-- svmp-head-to-head:end -->")
PY
/usr/bin/python3 bench/lib/doc_section.py svmp-head-to-head "$OUT/section.md" docs/benchmarks.md
echo "[bench] wrote $CSV and the head-to-head section of docs/benchmarks.md"
