#!/usr/bin/env bash
# Stage timings (a report, not a test): wall time and peak memory of each
# stage on curved-tube and on the SimVascular demo project at every level.
# Writes docs/benchmarks.md and bench/results/stage-times.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench}
CSV=bench/results/stage-times.csv
mkdir -p bench/results "$OUT"
echo "case,level,stage,wall_s,peak_rss_mb,triangles,tetrahedra,tets_per_s,min_dihedral_deg" > "$CSV"

run_stage() {  # case level stage command...
  local c=$1 l=$2 s=$3; shift 3
  local log="$OUT/$c-$l-$s.time"
  /usr/bin/time -f "%e %M" -o "$log" "$@" > "$OUT/$c-$l-$s.log" 2>&1
  read -r wall rss < "$log"
  local tris
  # The centerline reads the exterior surface: report the wall stage's triangles.
  local from=$s
  [ "$s" = centerline ] && from=wall
  tris=$(grep -o '[0-9]* triangles' "$OUT/$c-$l-$from.log" | head -1 | cut -d' ' -f1 || true)
  local tets="" rate="" angle=""
  if [ "$s" = mesh ]; then  # "N fluid and M wall tetrahedra", and the quality report
    tets=$(sed -n 's/.* \([0-9]*\) fluid and \([0-9]*\) wall tetrahedra.*/\1 \2/p' "$OUT/$c-$l-mesh.log" | awk '{print $1 + $2}')
    rate=$(awk -v n="$tets" -v t="$wall" 'BEGIN { printf "%.0f", n / t }')
    angle=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(round(min(r['min_dihedral_deg'] for r in j['regions'].values()), 2))" "$OUT/$c/$l/mesh-quality.json")
  fi
  echo "$c,$l,$s,$wall,$((rss / 1024)),${tris:-},$tets,$rate,$angle" >> "$CSV"
  echo "[bench] $c $l $s: ${wall} s, $((rss / 1024)) MB, ${tris:-?} triangles ${tets:+, $tets tets, $rate tets/s, min dihedral $angle deg}"
}

# `stage-times.sh mesh`: the mesh stage of curved-tube at every level only
# (tetrahedra per second, total time), into the marked mesh section of
# docs/benchmarks.md; the other sections stay as they are.
if [ "${1:-}" = mesh ]; then
  CSV=bench/results/mesh-times.csv
  echo "case,level,stage,wall_s,peak_rss_mb,triangles,tetrahedra,tets_per_s,min_dihedral_deg" > "$CSV"
  c=curved-tube
  for l in coarse medium fine; do
    d="$OUT/$c/$l"; rm -rf "$d"; mkdir -p "$d"
    "$BIN/tunica-case" --from-case "cases/$c/case.yaml" --out "$d/input" > /dev/null
    "$BIN/tunica-spline" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d" > "$OUT/$c-$l-spline.log" 2>&1
    "$BIN/tunica-wall" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d" > "$OUT/$c-$l-wall.log" 2>&1
    run_stage "$c" "$l" mesh "$BIN/tunica-mesh" --case "cases/$c/case.yaml" --level "$l" --lumen "$d/lumen.vtp" --exterior "$d/exterior.vtp" --out "$d"
    python3 -c "import json,sys; j=json.load(open(sys.argv[1])); r=j['regions']; w=j['wall_elements_across']; print('[bench]   fluid', r['fluid']['tetrahedra'], 'wall', r['wall']['tetrahedra'], 'tets; across min', w['min'], 'mean', round(w['mean'], 2))" "$d/mesh-quality.json"
  done
  block=$(mktemp)
  {
    echo "<!-- mesh-times:begin -->"
    echo "## Mesh stage (tunica-mesh, curved-tube)"
    echo
    echo "Measured by \`bench/stage-times.sh mesh\` on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d);"
    echo "the machine is shared with other jobs (equal work can differ in time by up to 2x). Levels: the"
    echo "\`mesh\` section of cases/curved-tube/case.yaml (size 0.25 / 0.2 / 0.18 local radii, 2 / 3 / 7"
    echo "extruded wall layers); tets/s counts both regions over the whole stage (checks, gmsh, the"
    echo "extruded wall, the quality report, the writers)."
    echo
    echo "| case | level | wall time (s) | peak memory (MB) | tetrahedra (fluid + wall) | tets/s | min dihedral (deg) | elements across min / mean |"
    echo "|---|---|---|---|---|---|---|---|"
    tail -n +2 "$CSV" | while IFS=, read -r c l s wall rss tris tets rate angle; do
      python3 -c "import json,sys; j=json.load(open(sys.argv[1])); r=j['regions']; w=j['wall_elements_across']; print('| %s | %s | %s | %s | %s (%d + %d) | %s | %s | %d / %.2f |' % (sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6], r['fluid']['tetrahedra'], r['wall']['tetrahedra'], sys.argv[7], sys.argv[8], w['min'], w['mean']))" "$OUT/$c/$l/mesh-quality.json" "$c" "$l" "$wall" "$rss" "$tets" "$rate" "$angle"
    done
    echo "<!-- mesh-times:end -->"
  } > "$block"
  python3 - "$block" docs/benchmarks.md <<'PY'
import re, sys
block = open(sys.argv[1]).read().rstrip("\n")
doc = open(sys.argv[2]).read()
pattern = re.compile(r"<!-- mesh-times:begin -->.*?<!-- mesh-times:end -->", re.S)
doc = pattern.sub(lambda m: block, doc) if pattern.search(doc) else doc.rstrip("\n") + "\n\n" + block + "\n"
open(sys.argv[2], "w").write(doc)
PY
  rm -f "$block"
  echo "[bench] wrote the mesh section of docs/benchmarks.md"
  exit 0
fi

for c in curved-tube simvascular-demo; do
  for l in coarse medium fine; do
    d="$OUT/$c/$l"; rm -rf "$d"; mkdir -p "$d"
    "$BIN/tunica-case" --from-case "cases/$c/case.yaml" --out "$d/input" > /dev/null
    run_stage "$c" "$l" spline "$BIN/tunica-spline" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d"
    run_stage "$c" "$l" wall "$BIN/tunica-wall" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d"
    run_stage "$c" "$l" mesh "$BIN/tunica-mesh" --case "cases/$c/case.yaml" --level "$l" --lumen "$d/lumen.vtp" --exterior "$d/exterior.vtp" --out "$d"
    run_stage "$c" "$l" centerline "$BIN/tunica-centerline" --case "cases/$c/case.yaml" --level "$l" --out "$d"
  done
done

{
  echo "# Benchmarks"
  echo
  echo "Measured by \`bench/stage-times.sh\` (\`make -f Makefile.cases bench\`) on $(nproc) cores,"
  echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d)."
  echo "A report, not a test: nothing fails on time. Levels differ by \`lumen.elements_per_circle\`"
  echo "(coarse 48, medium 64, fine 96 edges per circumference) in the cases' case.yaml."
  echo
  echo "## Stage times"
  echo
  echo "| case | level | stage | wall time (s) | peak memory (MB) | triangles | tetrahedra | tets/s | min dihedral (deg) |"
  echo "|---|---|---|---|---|---|---|---|---|"
  tail -n +2 "$CSV" | awk -F, '{printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9}'
  echo
  echo "\`spline\` is tunica-spline (sections, loft, union, tessellation, smoothing, checks);"
  echo "\`wall\` is tunica-wall (exterior contours, then the same chain on them);"
  echo "\`mesh\` is tunica-mesh (fluid with 3 boundary layers + wall, linear tets; the levels'"
  echo "\`mesh\` sections of case.yaml: curved-tube size 0.25 / 0.2 / 0.18 local radii, 2 / 3 / 7"
  echo "extruded wall layers); tets/s counts both regions over the whole stage."
  echo "\`centerline\` is tunica-centerline on the exterior surface (triangles: of that surface):"
  echo "Delaunay, internal Voronoi diagram, Eikonal by Dijkstra, backtracking, smoothing."
} > docs/benchmarks.md.new
# Sections written by other scripts (<!-- name:begin --> ... <!-- name:end -->) stay.
python3 - docs/benchmarks.md docs/benchmarks.md.new <<'PY'
import os, re, sys
old = open(sys.argv[1]).read() if os.path.exists(sys.argv[1]) else ""
new = open(sys.argv[2]).read().rstrip("\n")
for m in re.finditer(r"<!-- ([a-z-]+):begin -->.*?<!-- \1:end -->", old, re.S):
    new += "\n\n" + m.group(0)
open(sys.argv[1], "w").write(new + "\n")
PY
rm -f docs/benchmarks.md.new
echo "[bench] wrote docs/benchmarks.md"
