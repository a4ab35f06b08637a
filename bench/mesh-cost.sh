#!/usr/bin/env bash
# The mesher's cost model (issue 29, Deliver 4; a report, not a test): per
# case and level, the counts the size field foretold (mesh-quality.json's
# forecast) beside the counts gmsh made, and each step's seconds
# (mesh-log.json) beside its count; bench/lib/fit_mesh_cost.py fits the
# seconds per element of each step (common/mesh/mesh_forecast.cpp keeps them)
# and writes the mesh-cost section of docs/benchmarks.md.
#   CASES="curved-tube:coarse t-junction:coarse" bench/mesh-cost.sh
#   REUSE_SURFACES=1: the lumen and exterior of an earlier run in OUT, meshed again
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-mesh-cost}
CASES=${CASES:-"curved-tube:coarse curved-tube:medium curved-tube:fine t-junction:coarse \
parallel-branches:coarse abdominal-aorta:coarse simvascular-demo:coarse visceral-aorta:coarse"}
CSV=bench/results/mesh-cost.csv
mkdir -p bench/results "$OUT"
rows=$(mktemp)
for cl in $CASES; do
  c=${cl%%:*} l=${cl##*:}
  d="$OUT/$c/$l"
  if [ "${REUSE_SURFACES:-0}" != 1 ] || [ ! -f "$d/exterior.vtp" ]; then
    rm -rf "$d"; mkdir -p "$d"
    "$BIN/tunica-case" --from-case "cases/$c/case.yaml" --out "$d/input" > /dev/null
    "$BIN/tunica-spline" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d" > "$d/spline.log" 2>&1
    "$BIN/tunica-wall" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d" > "$d/wall.log" 2>&1
  fi
  "$BIN/tunica-mesh" --case "cases/$c/case.yaml" --level "$l" --lumen "$d/lumen.vtp" --exterior "$d/exterior.vtp" \
    --out "$d" > "$d/mesh.log" 2>&1
  /usr/bin/python3 - "$c" "$l" "$d" >> "$rows" <<'PY'
import json, re, sys
c, l, d = sys.argv[1:4]
q = json.load(open(f"{d}/mesh-quality.json"))
log = json.load(open(f"{d}/mesh-log.json"))
f, r = q["forecast"], q["regions"]
# What the log told the user as gmsh began: the time left in all.
def seconds(text):
    m = re.fullmatch(r"(?:(\d+) h (\d+) min|(\d+) min (\d+) s|([\d.]+) s)", text)
    h, hm, m_, s, x = m.groups()
    return int(h) * 3600 + int(hm) * 60 if h else int(m_) * 60 + int(s) if m_ else float(x)
told = re.search(r"surface classification \(gmsh\) \.\.\. \(expected .*?, (.*?) left in all\)", open(f"{d}/mesh.log").read())
for s in log["steps"]:
    print(",".join(map(str, [c, l, f["lumen_triangles"], f["exterior_triangles"], int(f["extruded_wall"]),
                             f["interface_triangles"], f["fluid_tetrahedra"], f["wall_tetrahedra"],
                             r["fluid"]["tetrahedra"], r["wall"]["tetrahedra"], q.get("wall_mesh", ""),
                             seconds(told.group(1)) if told else "", '"' + s["step"] + '"', s["seconds"],
                             s.get("expected_reference_seconds", "")])))
PY
  echo "[bench] $c $l: $(grep -m1 'expected' "$d/mesh.log" | sed 's/^\[tunica\] //'); $(tail -1 "$d/mesh.log" | sed 's/^\[tunica\] //')"
done
{
  echo "case,level,lumen_triangles,exterior_triangles,extruded_wall,forecast_interface_triangles,forecast_fluid_tets,forecast_wall_tets,fluid_tets,wall_tets,wall_mesh,told_left_s,step,seconds,expected_reference_seconds"
  cat "$rows"
} > "$CSV"
rm -f "$rows"
/usr/bin/python3 bench/lib/fit_mesh_cost.py "$CSV" docs/benchmarks.md
echo "[bench] wrote $CSV and the mesh-cost section of docs/benchmarks.md"
