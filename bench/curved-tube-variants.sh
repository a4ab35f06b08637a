# Sourced by the curved-tube variant benches (curved-tube-trends.sh,
# curved-tube-eight-cases.sh): a copy of cases/curved-tube in $OUT/case with
# the sed expressions given (the first must match: case.yaml changed
# otherwise), its shared stages, then the variants JOBS at a time (default
# 2), each a fibres-and-solve of its own on the shared mesh, logs in $OUT.
# Needs BIN and OUT; sets MAKE_CASE (the make command line of the copy).
curved_tube_copy() {
  mkdir -p "$OUT/case"
  cp cases/curved-tube/pulse-flow.csv "$OUT/case/"
  local args=() e
  for e in "$@"; do args+=(-e "$e"); done
  sed "${args[@]}" cases/curved-tube/case.yaml > "$OUT/case/case.yaml"
  sed -e "$1" cases/curved-tube/case.yaml | cmp -s - cases/curved-tube/case.yaml &&
    { echo "cases/curved-tube/case.yaml changed: '$1' edits nothing" >&2; exit 1; }
  MAKE_CASE=(make --no-print-directory -f Makefile.cases NO_BUILD=1 BUILD="$(dirname "$BIN")" RUNS="$OUT/runs"
             CASE="$OUT/case" LEVEL=coarse)
}

curved_tube_variants() {  # the variants' names
  "${MAKE_CASE[@]}" mesh centerlines > "$OUT/shared.log" 2>&1 || { tail -20 "$OUT/shared.log" >&2; exit 1; }
  printf '%s\n' "$@" | xargs -P "${JOBS:-2}" -I{} sh -c \
    '"$@" VARIANT={} all > "'"$OUT"'/{}.log" 2>&1 || { echo "variant {} failed: '"$OUT"'/{}.log" >&2; exit 1; }' \
    sh "${MAKE_CASE[@]}"
}
