# Sourced by the benches of the pressure-wave tube (bench/fsi-wave-case.yaml).

# wave_case DIR [STEPS]: DIR/case.yaml (STEPS steps of dt 1e-4 s when given)
# and DIR/pulse.csv, the inlet pulse of the FSI acceptance test
# (tests/scene/wave_case.hpp): sin^2 up to 1.3332e4 dyn/cm^2 (10 mmHg) and
# back over 3 ms, then 0.
wave_case() {
  local dir=$1 steps=${2:-}
  mkdir -p "$dir"
  cp bench/fsi-wave-case.yaml "$dir/case.yaml"
  [ -n "$steps" ] && sed -i "s/^time: .*/time: {dt: 1e-4, steps: $steps}/" "$dir/case.yaml"
  /usr/bin/python3 - "$dir/pulse.csv" <<'PY'
import math, sys
rows = ["%g, %g" % (0.003 * k / 12, 1.3332e4 * math.sin(math.pi * k / 12) ** 2) for k in range(13)] + ["0.5, 0"]
open(sys.argv[1], "w").write("\n".join(rows) + "\n")
PY
}

# require_svmp: unless SVMP names an executable, says how to get one and
# exits 0 (how to build it: the header of bench/peers/svmultiphysics-load.sh).
require_svmp() {
  if [ -z "${SVMP:-}" ] || [ ! -x "${SVMP:-}" ]; then
    echo "[bench] svMultiPhysics: skipped: give SVMP=<the svmultiphysics executable> (how to build it: bench/peers/svmultiphysics-load.sh)"
    exit 0
  fi
}
