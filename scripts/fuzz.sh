#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz/fuzz_targets.hpp for a while
# (make -f Makefile.cases fuzz; docs/reliability.md "Fuzzing").
#
#   scripts/fuzz.sh FUZZ_BUILD SECONDS [TARGET ...]
#
# Each target starts from a corpus seeded with the shipped cases' files
# (case.yaml, SimVascular's .pth/.ctgr, waveform tables) and with a coarse
# run's outputs (faces.json, mesh.msh, fibers.h5, prestress.h5,
# results.xdmf) from runs/ when present; the corpus grows in
# FUZZ_BUILD/corpus/<target>/, inputs that crash go to
# FUZZ_BUILD/crashes/<target>/. To keep a finding: fix it, then copy its
# input into tests/fuzz/regressions/<target>/ (the ordinary tests replay it).
set -euo pipefail
build=$1 seconds=$2
shift 2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then  # every driver the build has (CMakeLists.txt lists them)
  for f in "$build"/bin/fuzz-*; do targets+=("${f##*/fuzz-}"); done
fi
here=$(cd "$(dirname "$0")/.." && pwd)

seed() {  # seed TARGET FILES...: copies the files that exist into the target's corpus
  local t=$1 d="$build/corpus/$1"
  shift
  mkdir -p "$d"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$d/seed-$(echo "$f" | sha256sum | cut -c1-12)"; done
  return 0
}
shopt -s nullglob
seed case_yaml "$here"/cases/*/case.yaml
seed simvascular_pth "$here"/cases/*/Paths/*.pth
seed simvascular_ctgr "$here"/cases/*/Segmentations/*.ctgr
seed waveform_table "$here"/cases/*/*.csv "$here"/cases/*/flows/*.csv "$here"/cases/*/flows/*.flow "$here"/cases/*/*.dat
seed faces_json "$here"/runs/*/*/lumen.faces.json "$here"/runs/*/*/exterior.faces.json
seed mesh_msh "$here"/runs/*/coarse/mesh.msh
seed fibers_h5 "$here"/runs/*/coarse/fibers.h5
seed prestress_h5 "$here"/runs/*/coarse/prestress.h5 "$here"/runs/*/coarse/variants/*/prestress.h5
seed results_xdmf "$here"/runs/*/coarse/solve/results.xdmf
for d in "$here"/tests/fuzz/regressions/*/; do seed "$(basename "$d")" "$d"*; done

# As in production, an allocation past the machine returns null (HDF5 then
# refuses the file) instead of ASan's abort; HDF5's own leaks on refused
# files are suppressed (tests/fuzz/lsan.supp says which and why).
export ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/tests/fuzz/lsan.supp}
failed=0
for t in "${targets[@]}"; do
  mkdir -p "$build/crashes/$t"
  echo "[tunica] fuzz: $t for $seconds s ($(ls "$build/corpus/$t" | wc -l) inputs in its corpus, and for the HDF5 files a seed of their own)"
  # -timeout: an input read for 10 s counts as a hang; -rss_limit_mb: a
  # reader that allocates without bound is a finding too.
  if ! TUNICA_FUZZ_H5_SEEDS="$build/corpus" "$build/bin/fuzz-$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
       -artifact_prefix="$build/crashes/$t/" "$build/corpus/$t" > "$build/fuzz-$t.log" 2>&1; then
    echo "[tunica] fuzz: $t found an input that fails: $(ls "$build/crashes/$t" | head -3) (log: $build/fuzz-$t.log)"
    failed=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-$t.log" | sed "s/^/[tunica] fuzz: $t /" || true
done
exit $failed
