#!/usr/bin/env python3
"""Builds the flow waveforms of the abdominal-aorta and simvascular-demo cases
(paper Sec. 3.3; issue 26 Deliver 3). The paper gives its subject's PC-MRI
waveforms only as a figure, so these are ours: one-second cycles with the
systolic peak at 0.25 s, mean flows from published resting values, shapes
written here (see README.md beside this file for every number's source).

- Visceral outlets (celiac, SMA, renals): forward flow through the whole
  cycle (arteries to internal organs show no retrograde flow, Bogren and
  Buonocore 1994), a systolic bump, pulsatility index (max - min)/mean = 1.2.
- Infrarenal aorta: a systolic peak and an early-diastolic retrograde dip
  (Mostbeck et al. 1993: retrograde flow is largest just below the renals).
  Its mean and amplitude are solved here so that the paper's RCR (C =
  0.000452 cm^5/dyn, R_p = 330.69, R_d = 7708.28 dyn s/cm^5), driven by it,
  swings between the subject's 72 and 103 mmHg, as the paper tuned it.
- The inlet is the sum of the outlets (the paper's mass balance): case.yaml
  gives it as {type: sum, of: [...]}, no file here.
- simvascular-demo (aorta to the iliacs, no visceral branches): its two
  outlets share the infrarenal flow by area; its inlet is their sum.

Usage: make_flows.py [--out DIR]   (default: this folder; same bytes each run)
"""
import argparse
import math
import os

PERIOD, ROWS = 1.0, 100          # s; rows per cycle (plus the closing row)
MMHG = 1333.22                   # dyn/cm^2
C, RP, RD = 0.000452, 330.69, 7708.28
P_SYS, P_DIA = 103 * MMHG, 72 * MMHG
# Mean flows (cm^3/s = mL/s). Celiac and SMA: Burkart et al. 1993, 9.9 and
# 6.0 mL/min per kg, for 70 kg. Renals: the supraceliac-minus-infrarenal
# difference of Les et al. 2010 (51.2 - 17.5 mL/s) less the celiac and SMA,
# halved. The infrarenal mean is solved below (Les et al.: 17.5 +- 5.4).
CELIAC, SMA = 9.9 * 70 / 60, 6.0 * 70 / 60
RENAL = (51.2 - 17.5 - CELIAC - SMA) / 2
PULSATILITY = 1.2
# simvascular-demo's outlet radii (cm, its lumen.faces.json at coarse).
DEMO_OUTLETS = {"outlet_aorta": 0.5024, "outlet_right_iliac": 0.5592}


def bump(t, centre, width):
    """A periodic Gaussian bump of unit height at `centre`."""
    return sum(math.exp(-0.5 * ((t - centre + k * PERIOD) / width) ** 2) for k in (-1, 0, 1))


def times():
    return [PERIOD * i / ROWS for i in range(ROWS)]


def zero_mean(values):
    m = sum(values) / len(values)
    return [v - m for v in values]


def visceral(mean):
    b = zero_mean([bump(t, 0.25, 0.08) for t in times()])
    span = max(b) - min(b)
    return [mean * (1 + PULSATILITY * v / span) for v in b]


def infrarenal_shape():
    """Zero mean, peak - trough of order 1: systolic peak, retrograde dip."""
    return zero_mean([bump(t, 0.25, 0.065) - 0.25 * bump(t, 0.43, 0.05) for t in times()])


def rcr_pressure(q):
    """Periodic RCR pressure P = P_c + R_p Q, C dP_c/dt = Q - P_c/R_d, for
    the piecewise-linear q over one period: RK4 with 20 substeps a row,
    cycles until the start repeats to 1e-9 (tau = R_d C = 3.5 s)."""
    h, n = PERIOD / ROWS, 20
    qa = lambda s: q[int(s // h) % ROWS] + (q[(int(s // h) + 1) % ROWS] - q[int(s // h) % ROWS]) * (s / h - int(s // h))
    f = lambda s, pc: (qa(s) - pc / RD) / C
    pc = RD * sum(q) / len(q)
    for _ in range(200):
        start, out = pc, []
        for i in range(ROWS):
            out.append(pc + RP * q[i])
            for j in range(n):
                s, dt = i * h + j * h / n, h / n
                k1 = f(s, pc)
                k2 = f(s + dt / 2, pc + dt / 2 * k1)
                k3 = f(s + dt / 2, pc + dt / 2 * k2)
                k4 = f(s + dt, pc + dt * k3)
                pc += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if abs(pc - start) < 1e-9 * start:
            break
    return out


def infrarenal():
    """Mean and amplitude (Newton on both) such that the RCR spans P_dia..P_sys."""
    shape = infrarenal_shape()
    mean, amp = 13.0, 40.0
    for _ in range(30):
        def residual(m, a):
            p = rcr_pressure([m + a * s for s in shape])
            return max(p) - P_SYS, min(p) - P_DIA
        r = residual(mean, amp)
        if max(abs(x) for x in r) < 1e-6 * P_DIA:
            break
        e = 1e-4
        rm, ra = residual(mean + e, amp), residual(mean, amp + e)
        j = [[(rm[0] - r[0]) / e, (ra[0] - r[0]) / e], [(rm[1] - r[1]) / e, (ra[1] - r[1]) / e]]
        det = j[0][0] * j[1][1] - j[0][1] * j[1][0]
        mean -= (j[1][1] * r[0] - j[0][1] * r[1]) / det
        amp -= (-j[1][0] * r[0] + j[0][0] * r[1]) / det
    return [mean + amp * s for s in shape]


def write(path, name, values, note):
    with open(path, "w") as f:
        f.write("# %s: %s (cases/abdominal-aorta/flows/make_flows.py)\n" % (name, note))
        f.write("time_s, flow_mL_per_s\n")
        for t, v in zip(times() + [PERIOD], values + values[:1]):
            f.write("%.2f, %.6f\n" % (t, v))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=here, help="folder for the abdominal-aorta CSVs (default: this folder)")
    ap.add_argument("--demo-out", default=os.path.join(here, "..", "..", "simvascular-demo", "flows"),
                    help="folder for the simvascular-demo CSVs")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.demo_out, exist_ok=True)
    ir = infrarenal()
    p = rcr_pressure(ir)
    flows = {"infrarenal": (ir, "infrarenal aorta (RCR outlet; its flow enters the inlet's sum)"),
             "celiac": (visceral(CELIAC), "celiac trunk, prescribed outflow"),
             "sma": (visceral(SMA), "superior mesenteric artery, prescribed outflow"),
             "renal": (visceral(RENAL), "each renal artery, prescribed outflow")}
    for name, (q, note) in flows.items():
        write(os.path.join(args.out, name + ".csv"), name, q, note)
    area = {k: math.pi * r * r for k, r in DEMO_OUTLETS.items()}
    for face, a in area.items():
        share = a / sum(area.values())
        write(os.path.join(args.demo_out, face + ".csv"), face, [share * v for v in ir],
              "the infrarenal flow's share by outlet area (%.4f)" % share)
    inlet = [sum(q[i] for q, _ in flows.values()) + flows["renal"][0][i] for i in range(ROWS)]
    print("infrarenal: mean %.4f mL/s, %.3f to %.3f; RCR pressure %.3f to %.3f mmHg (mean %.3f)" %
          (sum(ir) / ROWS, min(ir), max(ir), min(p) / MMHG, max(p) / MMHG, sum(p) / ROWS / MMHG))
    for name in ("celiac", "sma", "renal"):
        q = flows[name][0]
        print("%s: mean %.4f mL/s, %.3f to %.3f" % (name, sum(q) / ROWS, min(q), max(q)))
    print("inlet (sum, two renals): mean %.4f mL/s, %.3f to %.3f" % (sum(inlet) / ROWS, min(inlet), max(inlet)))


if __name__ == "__main__":
    main()
