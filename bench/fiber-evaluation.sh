#!/usr/bin/env bash
# Evaluation of the fibre generator's local basis (a report, not a test; issue
# 6 item 6, paper Sec. 3.1): on t-junction the angle between e_a and the true
# vessel axis outside and inside the junction region, and the smoothness, for
# every method (morphology, Algorithm 1 alone, absolute distance, stress); on
# parallel-branches and abdominal-aorta the share of wall points associated
# with another branch's centerline (absolute distance, Algorithm 1, Algorithms
# 1 + 2). The truth comes from the cases' analytic geometry (tests/fiber/
# fiber_testing.hpp). Writes docs/fiber-evaluation.md and its PNG figures in
# docs/fiber-evaluation/, the per-point CSV files in $OUT, and the speed line
# of docs/benchmarks.md (section fiber-throughput).
#   LEVEL=coarse (default) | medium | fine;  RENDER_ONLY=1: only rewrite the
#   report from the CSV files of the last run in $OUT.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
BIN=$BUILD/bin
LEVEL=${LEVEL:-coarse}
RUNS=${RUNS:-runs}
OUT=${OUT:-/tmp/tunica-fiber-evaluation}
PY=${PY:-/usr/bin/python3}
mkdir -p "$OUT" docs/fiber-evaluation

methods_for() {
  case $1 in
    t-junction) echo "morphology relative-distance absolute-distance stress" ;;
    *) echo "absolute-distance relative-distance morphology" ;;
  esac
}

if [ "${RENDER_ONLY:-0}" != 1 ]; then
  runs=""
  for c in t-junction parallel-branches abdominal-aorta; do
    make --no-print-directory -f Makefile.cases CASE=$c LEVEL=$LEVEL NO_BUILD=1 BUILD=$BUILD RUNS=$RUNS fibers \
      > "$OUT/$c-make.log" 2>&1
    R=$RUNS/$c/$LEVEL
    runs="$runs $c=$R"
    fibers=""
    for m in $(methods_for $c); do
      "$BIN/tunica-fiber" --mesh $R/mesh.msh --centerlines $R/centerlines.vtp --out "$OUT/$c/$m" --method $m \
        > "$OUT/$c-$m.log" 2>&1
      tail -1 "$OUT/$c-$m.log"
      fibers="$fibers $m=$OUT/$c/$m/fibers.h5"
    done
    TUNICA_BENCH_RUN=$R TUNICA_BENCH_CASE=$c TUNICA_BENCH_DIR=$OUT TUNICA_BENCH_FIBERS="$fibers" \
      "$BIN/test_fiber" --gtest_also_run_disabled_tests --gtest_filter=fiber_bench.DISABLED_evaluation | grep '^evaluation'
    cp $R/centerlines.vtp "$OUT/$c-centerlines.vtp"
  done
  # Speed: the morphology method's quadrature-point loop on 1 and 2 threads.
  TUNICA_BENCH_RUNS="$runs" "$BIN/test_fiber" --gtest_also_run_disabled_tests \
    --gtest_filter=fiber_bench.DISABLED_throughput | grep '^throughput' > "$OUT/throughput.csv"
  cat "$OUT/throughput.csv"
  uptime > "$OUT/load.txt"
fi
"$PY" bench/fiber-evaluation.py "$OUT" "$LEVEL"
