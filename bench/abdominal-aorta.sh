#!/usr/bin/env bash
# The paper's Sec. 3.3 set-up end to end at coarse (a bench, not CI): a copy
# of cases/abdominal-aorta (or CASE=simvascular-demo) whose FSI run lasts
# FSI_TIME (default 10 ms of the first cycle), through `make` stage by stage
# (mesh, fibers, prestress with its steady initialization flow, the FSI
# solve): wall time and peak memory of each, then the run's summaries
# (outlets-cycle.json, slices.json, the prestress's iterations).
# Usage: [CASE=abdominal-aorta] [VARIANT=goh-k0] [FSI_TIME=0.01] [OUT=/tmp/tunica-aa] bench/abdominal-aorta.sh
set -euo pipefail
cd "$(dirname "$0")/.."
CASE=${CASE:-abdominal-aorta}
FSI_TIME=${FSI_TIME:-0.01}
OUT=${OUT:-/tmp/tunica-aa}
VARIANT=${VARIANT:-}
mkdir -p "$OUT"
rm -rf "$OUT/$CASE"
cp -r "cases/$CASE" "$OUT/$CASE"
python3 - "$OUT/$CASE/case.yaml" "$FSI_TIME" <<'PY'
import sys
path, end = sys.argv[1], sys.argv[2]
text = open(path).read()
old = "time: {dt: 1e-3 s, end_time: 2 s,"
assert old in text, "the case's time section changed"
open(path, "w").write(text.replace(old, "time: {dt: 1e-3 s, end_time: %s s," % end, 1))
PY
CSV="$OUT/$CASE-stages.csv"
echo "stage,wall_s,peak_rss_mb" > "$CSV"
for stage in mesh fibers prestress solve; do
  /usr/bin/time -f "%e %M" -o "$OUT/$stage.time" make -f Makefile.cases RUNS="$OUT/runs" CASE="$OUT/$CASE" LEVEL=coarse \
    ${VARIANT:+VARIANT=$VARIANT} "$stage" > "$OUT/$stage.log" 2>&1 || { tail -30 "$OUT/$stage.log"; exit 1; }
  read -r wall rss < "$OUT/$stage.time"
  echo "$stage,$wall,$((rss / 1024))" >> "$CSV"
  echo "[bench] $CASE $stage: $wall s, $((rss / 1024)) MB"
done
RUN="$OUT/runs/$CASE/coarse${VARIANT:+/variants/$VARIANT}"
python3 - "$RUN" <<'PY'
import json, os, sys
run = sys.argv[1]
for name in ("solve/outlets-cycle.json", "solve/slices.json", "prestress-log.json"):
    path = os.path.join(run, name)
    if os.path.exists(path):
        j = json.load(open(path))
        print("[bench] %s: %s" % (name, json.dumps(j)[:1500]))
PY
