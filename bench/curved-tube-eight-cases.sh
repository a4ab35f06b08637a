#!/usr/bin/env bash
# The paper's eight GOH cases (Sec. 3.2.2, Figs. 11-13; a report, not a
# test; issue 10): theta = 40 and 50 deg by kappa = 0, 1/9, 2/9, 1/3 (the
# case's variants goh-t<theta>-k<kappa>) on the trends test's mesh of the
# curved tube (16 edges around, size 0.5 radii, one boundary layer: ~21k
# tetrahedra), dt = 0.05 s through the prestretch and into the pulse to
# t = END (default 0.55 s, the step nearest the inflow's peak at 0.536 s).
# Renders the wall's displacement, von Mises stress and fibre invariant
# I = kappa I1 + (1 - 3 kappa) I4 - 1 at END for each case (tunica-render,
# one colour range per field for all eight) and tiles them as the paper
# does: docs/fsi-trends/eight-<field>.png, theta 40 deg on the top row,
# 50 deg below, kappa growing to the right. Ranges: U_MAX (cm), VM_MAX
# (dyn/cm^2), I_MIN and I_MAX.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/bin}
OUT=${OUT:-/tmp/tunica-bench-eight}
END=${END:-0.55}
U_MAX=${U_MAX:-0.4}
VM_MAX=${VM_MAX:-4e5}
I_MIN=${I_MIN:--0.02}
I_MAX=${I_MAX:-0.04}
KAPPAS="0 0.111 0.222 0.333"
VARIANTS=""
for t in 40 50; do for k in $KAPPAS; do VARIANTS="$VARIANTS goh-t$t-k$k"; done; done
mkdir -p docs/fsi-trends
. bench/curved-tube-variants.sh
curved_tube_copy 's/elements_per_circle: {coarse: 48/elements_per_circle: {coarse: 16/' \
                 's/size: {coarse: {relative: 0.25}/size: {coarse: {relative: 0.5}/' \
                 's/^  wall_elements: {coarse: 2/  layers: 1\n  wall_elements: {coarse: 2/' \
                 "s/^time:.*/time: {dt: 0.05 s, end_time: $END s, output_every: 1}/" \
                 's/newton: {rtol: 1e-6}}/newton: {rtol: 1e-6, max_iterations: 12}}/'
curved_tube_variants $VARIANTS
for v in $VARIANTS; do
  r="$OUT/runs/case/coarse/variants/$v/solve"
  "$BIN/tunica-render" --results "$r/results.xdmf" --time "$END" --field displacement --region 2 \
    --min 0 --max "$U_MAX" --title "$v: |u| (cm)" --out "$OUT/$v-displacement.png"
  "$BIN/tunica-render" --results "$r/results.xdmf" --time "$END" --field von_mises --region 2 \
    --min 0 --max "$VM_MAX" --title "$v: von Mises (dyn/cm^2)" --out "$OUT/$v-von_mises.png"
  "$BIN/tunica-render" --results "$r/results.xdmf" --time "$END" --field fiber_invariant_a0 --region 2 \
    --min "$I_MIN" --max "$I_MAX" --title "$v: I (fibre a0)" --out "$OUT/$v-fiber_invariant_a0.png"
done
/usr/bin/python3 - "$OUT" "$END" $VARIANTS <<'PY'
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
out, end, variants = sys.argv[1], sys.argv[2], sys.argv[3:]
for field, what in (("displacement", "displacement"), ("von_mises", "von Mises stress"),
                    ("fiber_invariant_a0", "fibre invariant I")):
    fig, axes = plt.subplots(2, 4, figsize=(16, 7))
    for ax, v in zip(axes.flat, variants):
        ax.imshow(mpimg.imread(f"{out}/{v}-{field}.png"))
        ax.set_axis_off()
    fig.suptitle(f"curved tube, GOH: {what} at t = {end} s (top theta 40 deg, bottom 50 deg; "
                 "kappa 0, 1/9, 2/9, 1/3 left to right)")
    fig.tight_layout()
    fig.savefig(f"docs/fsi-trends/eight-{field}.png", dpi=80)
    print(f"[bench] docs/fsi-trends/eight-{field}.png")
PY
