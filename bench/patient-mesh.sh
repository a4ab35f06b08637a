#!/usr/bin/env bash
# Patient-scale meshing (issue 24; a report, not a test): lumen, wall and mesh
# of the SimVascular demo and the 12-branch visceral-aorta case, each stage's
# wall time and peak memory, the mesher's own steps (mesh-log.json), the
# tetrahedra, the elements across the wall and the smallest angles.
# Writes bench/results/patient-mesh.csv and the marked section of
# docs/benchmarks.md.   LEVELS="coarse medium" bench/patient-mesh.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-patient}
LEVELS=${LEVELS:-coarse}
CSV=bench/results/patient-mesh.csv
mkdir -p bench/results "$OUT"
echo "case,level,lumen_s,wall_s,mesh_s,peak_mb,classification_s,volumes_s,lumen_triangles,fluid_tets,wall_tets,wall_mesh,across_min,min_dihedral_fluid,min_dihedral_wall" > "$CSV"

timed() {  # log command...: runs it, leaves "seconds peak_kb" in log.time
  local log=$1; shift
  /usr/bin/time -f "%e %M" -o "$log.time" "$@" > "$log" 2>&1
}

for c in simvascular-demo visceral-aorta; do
  for l in $LEVELS; do
    d="$OUT/$c/$l"; rm -rf "$d"; mkdir -p "$d"
    "$BIN/tunica-case" --from-case "cases/$c/case.yaml" --out "$d/input" > /dev/null
    timed "$d/spline.log" "$BIN/tunica-spline" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d"
    timed "$d/wall.log" "$BIN/tunica-wall" --case "cases/$c/case.yaml" --level "$l" --input "$d/input" --out "$d"
    timed "$d/mesh.log" "$BIN/tunica-mesh" --case "cases/$c/case.yaml" --level "$l" --lumen "$d/lumen.vtp" \
      --exterior "$d/exterior.vtp" --out "$d"
    /usr/bin/python3 - "$c" "$l" "$d" >> "$CSV" <<'PY'
import json, re, sys
c, l, d = sys.argv[1:4]
t = {s: open(f"{d}/{s}.log.time").read().split() for s in ("spline", "wall", "mesh")}
q = json.load(open(f"{d}/mesh-quality.json"))
steps = json.load(open(f"{d}/mesh-log.json"))["steps"]
def total(name): return round(sum(s["seconds"] for s in steps if s["step"].startswith(name)), 1)
tris = re.search(r"(\d+) triangles", open(f"{d}/spline.log").read()).group(1)
peak = max(int(v[1]) for v in t.values()) // 1024
r = q["regions"]
print(",".join(map(str, [c, l, t["spline"][0], t["wall"][0], t["mesh"][0], peak, total("surface classification"),
                         total("boundary layer"), tris, r["fluid"]["tetrahedra"], r["wall"]["tetrahedra"], q["wall_mesh"],
                         q["wall_elements_across"]["min"], round(r["fluid"]["min_dihedral_deg"], 2),
                         round(r["wall"]["min_dihedral_deg"], 2)])))
PY
    echo "[bench] $(tail -1 "$CSV")"
  done
done

block=$(mktemp)
{
  echo "<!-- patient-mesh:begin -->"
  echo "## Patient-scale meshing (bench/patient-mesh.sh)"
  echo
  echo "Measured on $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d);"
  echo "each case's own level settings (case.yaml). Times in seconds; classification and volumes: the"
  echo "mesher's steps of those names in mesh-log.json, summed over its tries; peak: the largest of the three stages."
  echo
  echo "| case | level | lumen / wall / mesh (s) | peak (MB) | classification / volumes (s) | lumen triangles | tetrahedra fluid + wall | wall | across min | smallest angle fluid / wall (deg) |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  tail -n +2 "$CSV" | while IFS=, read -r c l ls ws ms pk cl vo tr ft wt wm am af aw; do
    echo "| $c | $l | $ls / $ws / $ms | $pk | $cl / $vo | $tr | $ft + $wt | $wm | $am | $af / $aw |"
  done
  echo "<!-- patient-mesh:end -->"
} > "$block"
/usr/bin/python3 bench/lib/doc_section.py patient-mesh "$block" docs/benchmarks.md
rm -f "$block"
echo "[bench] wrote $CSV and the patient-mesh section of docs/benchmarks.md"
