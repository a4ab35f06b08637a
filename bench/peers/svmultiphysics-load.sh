#!/usr/bin/env bash
# The exported cases in svMultiPhysics itself (issue 29, acceptance 1; a
# report, not a test): `tunica-export --to svmultiphysics` of the curved
# tube (coarse, GOH wall with its fibres) and of the pressure-wave tube
# (bench/fsi-wave-case.yaml at 0.1 cm, neo-Hookean wall), each run by
# svMultiPhysics for its first time step as exported (only the step count
# set to 1): its XML parser must take solver.xml, its readers the meshes,
# faces, fibres and .flow, and its first step must converge (no NaN).
# Writes bench/results/svmultiphysics-load.csv and the section
# "svMultiPhysics reads the export" of docs/solver-io.md.
#
#   SVMP=/path/to/svmultiphysics bench/peers/svmultiphysics-load.sh
#
# Without SVMP it says how to get one and exits 0. To build svMultiPhysics
# from its public source (github.com/SimVascular/svMultiPhysics) with
# Debian's packages: apt-get install qtbase5-dev libqt5opengl5-dev
# qttools5-dev (Debian's VTK 9.1 CMake config asks for Qt), then
# `cmake <src> -DCMAKE_BUILD_TYPE=Release && make -j2` (no PETSc: its own
# FSILS solver, what its users run; 4.5 min on 2 cores); the executable is
# svMultiPhysics-build/bin/svmultiphysics.
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/lib/wave_case.sh
require_svmp
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-svmp-load}
CSV=bench/results/svmultiphysics-load.csv
mkdir -p bench/results "$OUT/wave"
runs() { make --no-print-directory -f Makefile.cases NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs" "$@"; }

echo "[bench] the curved tube at coarse, to its fibres; the wave tube at medium (0.1 cm), its mesh"
runs CASE=curved-tube LEVEL=coarse fibers > "$OUT/curved-tube.log"
wave_case "$OUT/wave"
runs CASE="$OUT/wave" LEVEL=medium mesh > "$OUT/wave.log"

echo "case,fluid_tets,wall_tets,exit,newton_iterations,first_residual_drop_dB,nan,result_file,seconds" > "$CSV"
load() {  # load NAME CASE_YAML LEVEL RUN_DIR [--fibers FILE]
  local name=$1 case_yaml=$2 level=$3 run=$4
  shift 4
  local dir="$OUT/export-$name"
  rm -rf "$dir"
  "$BIN/tunica-export" --to svmultiphysics --case "$case_yaml" --level "$level" --mesh "$run/mesh.msh" "$@" \
    --out "$dir" > "$OUT/export-$name.log" 2>&1
  sed -i 's#<Number_of_time_steps> *[0-9]* *</Number_of_time_steps>#<Number_of_time_steps> 1 </Number_of_time_steps>#' \
    "$dir/solver.xml"
  echo "[bench] svMultiPhysics: $name, its first step"
  local start=$SECONDS rc=0
  (cd "$dir" && timeout 900 "$SVMP" solver.xml > svmultiphysics.log 2>&1) || rc=$?
  /usr/bin/python3 - "$name" "$run/mesh-quality.json" "$dir" "$rc" "$((SECONDS - start))" >> "$CSV" <<'PY'
import glob, json, re, sys
name, quality, folder, rc, seconds = sys.argv[1:]
q = json.load(open(quality))["regions"]
log = open(folder + "/svmultiphysics.log").read()
# Its Newton lines: " FS 1-3  3.958e+01  [-161 8.858e-09 ...]": equation, step-iteration, time, [dB, ...]
newton = re.findall(r"^ (?:FS|FL) 1-(\d+)s?\s+\S+\s+\[(-?\d+)", log, re.M)
results = sorted(glob.glob(folder + "/**/result_*.vtu", recursive=True))
print(",".join([name, str(q["fluid"]["tetrahedra"]), str(q.get("wall", {}).get("tetrahedra", 0)), rc,
                str(len(newton)), newton[-1][1] if newton else "", str("nan" in log.lower()),
                results[-1].split("/")[-1] if results else "", seconds]))
PY
  tail -1 "$CSV"
}
load curved-tube cases/curved-tube/case.yaml coarse "$OUT/runs/curved-tube/coarse" \
  --fibers "$OUT/runs/curved-tube/coarse/fibers.h5"
load wave-tube "$OUT/wave/case.yaml" medium "$OUT/runs/wave/medium"

/usr/bin/python3 - "$CSV" "$SVMP" > "$OUT/section.md" <<'PY'
import csv, datetime, subprocess, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cpu = subprocess.run("lscpu | sed -n 's/^Model name: *//p'", shell=True, capture_output=True, text=True).stdout.strip()
print("<!-- svmp-load:begin -->")
print("## svMultiPhysics reads the export\n")
print(f"Measured by `bench/peers/svmultiphysics-load.sh` ({datetime.date.today()}, {cpu}, one rank): each "
      "exported folder run by svMultiPhysics (built from its public source, FSILS, no PETSc) as written, "
      "but for its step count set to 1. `exit` 0 and a result file: its XML parser took solver.xml and its "
      "readers the mesh-complete folders, fibre files and .flow; `Newton`: its first step's nonlinear "
      "iterations; `dB`: the residual's drop at the last (svMultiPhysics' own column).\n")
print("| case | fluid + wall tets | exit | Newton | dB | NaN | result | s |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {r['case']} | {r['fluid_tets']} + {r['wall_tets']} | {r['exit']} | {r['newton_iterations']} | "
          f"{r['first_residual_drop_dB']} | {r['nan']} | {r['result_file']} | {r['seconds']} |")
print("\nBefore the export wrote `Spectral_radius_of_infinite_time_step` 0.001 for Tunica's rho_inf 0 (the "
      "curved tube's), svMultiPhysics' first FSI iteration gave NaN residuals and ran its linear solver to "
      "its iteration bound (300 s, stopped); with 0.001 it converges (the README of the export says so). "
      "Its parser reads `Effective_direction` as integers (a mask of coordinate directions): the wave tube's "
      "fixed_axial outlet, exported as the unit vector (1.9e-16, 2.4e-16, -1), stopped it at once ('the size "
      "of the effective direction (1) does not equal the number of space dimensions (3)'); the export now "
      "writes (0, 0, 1) for a cap on a coordinate axis and holds any other fixed, saying so in its README.")
print("<!-- svmp-load:end -->")
PY
/usr/bin/python3 bench/lib/doc_section.py svmp-load "$OUT/section.md" docs/solver-io.md
ok=$(awk -F, 'NR > 1 && $4 == 0 && $7 == "False" && $8 != "" {n++} END {print n + 0}' "$CSV")
echo "[bench] svMultiPhysics: $ok of $(($(wc -l < "$CSV") - 1)) exported cases loaded and took their first step"
[ "$ok" -eq "$(($(wc -l < "$CSV") - 1))" ]
