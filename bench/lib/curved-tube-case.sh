# Sourced by the curved-tube FSI benches (curved-tube-speed.sh, scaling.sh):
# a copy of cases/curved-tube in $OUT/curved-tube whose time section is
# STEPS steps of dt = 1 ms (the prestretch ramp's first), and the pipeline
# to its fibres at a level.
prepare_curved_tube() {
  mkdir -p bench/results "$OUT/curved-tube"
  cp cases/curved-tube/pulse-flow.csv "$OUT/curved-tube/"
  sed "s/^time: .*/time: {dt: 1e-3 s, steps: $STEPS, output_every: $STEPS}/" cases/curved-tube/case.yaml \
    > "$OUT/curved-tube/case.yaml"
}

# curved_tube_fibers LEVEL: lumen to fibres in $OUT/runs/curved-tube/LEVEL.
curved_tube_fibers() {
  echo "[bench] curved-tube $1: the pipeline to the fibres"
  make --no-print-directory -f Makefile.cases NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs" \
    CASE="$OUT/curved-tube" LEVEL="$1" fibers > "$OUT/pipeline-$1.log"
}
