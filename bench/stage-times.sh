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

for c in curved-tube simvascular-demo; do
  if [ "$c" = simvascular-demo ] && [ ! -d ../shared/data/simvascular-demo ]; then
    echo "[bench] skipping $c: ../shared/data/simvascular-demo is absent"; continue
  fi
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
  echo "\`mesh\` sections of case.yaml: curved-tube size 0.25 / 0.2 / 0.15 local radii, 0 / 3 / 5"
  echo "elements across the wall); tets/s counts both regions over the whole stage."
  echo "\`centerline\` is tunica-centerline on the exterior surface (triangles: of that surface):"
  echo "Delaunay, internal Voronoi diagram, Eikonal by Dijkstra, backtracking, smoothing."
} > docs/benchmarks.md
echo "[bench] wrote docs/benchmarks.md"
