#!/usr/bin/env python3
"""Radius-adapted sizes against absolute ones on the curved tube (issue 24's
ladder; a report, not a test). The tube's radius is one constant 0.15 cm, so
a size of h local radii and a size of h * 0.15 cm ask for the same mesh: each
rung of the curved-tube-fsi study (bench/study.py, docs/accuracy-vs-cost.md)
runs twice, once with the study's relative sizes (the lumen surface at 0.15
radii, the volume at h radii) and once with the same sizes written in cm (the
settings before issue 24), through the whole pipeline to the FSI solve at
t = 0.2 s. Printed and written to bench/results/curved-tube-sizing.csv: the
tetrahedra, the outlet-area change and the wall's 99th-percentile von Mises
stress of each, and their difference, to set against the rung's error (its
distance to the finest rung, 0.25 radii).

    bench/curved-tube-sizing.py [--bin build/bin] [--out /tmp/tunica-bench-sizing]
"""
import argparse
import csv
import json
import os
import shutil
import sys

import importlib.util

spec = importlib.util.spec_from_file_location("study", os.path.join(os.path.dirname(__file__), "study.py"))
study = importlib.util.module_from_spec(spec)
spec.loader.exec_module(study)

RADIUS = 0.15  # cm, cases/curved-tube's generator parameter
SURFACE = 0.15  # the lumen's default surface size in local radii


class Absolute(study.CurvedTubeFsi):
    """The study's case with every relative size written in cm."""

    def case_text(self, h):
        text = super().case_text(h)
        old = f"size: {{coarse: {{relative: {h:g}}}"
        if old not in text:
            raise RuntimeError(f"no '{old}' in the study's case")
        text = text.replace(old, f"size: {{coarse: {h * RADIUS:g} cm")
        return text.replace("lumen:\n", f"lumen:\n  surface_size: {SURFACE * RADIUS:g} cm\n", 1)


def mesh_counts(folder):
    with open(os.path.join(folder, "runs", "curved-tube", "coarse", "mesh-quality.json")) as f:
        q = json.load(f)["regions"]
    return int(q["fluid"]["tetrahedra"]), int(q["wall"]["tetrahedra"])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", default=os.path.join(study.ROOT, "build", "bin"))
    p.add_argument("--out", default="/tmp/tunica-bench-sizing")
    # The study's rungs from 0.5 (at 0.6, 13 edges around, no inlet-ring node
    # lies on the case's radial line any more) and its reference, 0.25.
    p.add_argument("--rungs", type=float, nargs="*", default=[0.5, 0.4, 0.33, 0.25])
    a = p.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    rows = []
    for h in a.rungs:
        row = {"h_over_r": h}
        for label, s in (("relative", study.CurvedTubeFsi()), ("absolute", Absolute())):
            folder = os.path.join(a.out, f"{label}-{h:g}")
            os.makedirs(folder)
            runner = study.Runner(os.path.abspath(a.bin), os.path.join(folder, "log"))
            m = s.measure(h, folder, runner)
            fluid, wall = mesh_counts(folder)
            row.update({f"{label}_fluid_tets": fluid, f"{label}_wall_tets": wall,
                        f"{label}_area_change_percent": 100 * m["area"], f"{label}_p99_von_mises": m["von_mises"],
                        f"{label}_seconds": round(runner.seconds, 1)})
            print(f"[tunica] h/r {h:g} {label}: {fluid} + {wall} tets, area change {100 * m['area']:+.4f} %, "
                  f"von Mises p99 {m['von_mises']:.5g}, {runner.seconds:.1f} s", flush=True)
        rel, ab = row["relative_area_change_percent"], row["absolute_area_change_percent"]
        row["area_difference_percent_of_value"] = round(100 * abs(ab - rel) / abs(rel), 4)
        vr, va = row["relative_p99_von_mises"], row["absolute_p99_von_mises"]
        row["von_mises_difference_percent"] = round(100 * abs(va - vr) / vr, 4)
        rows.append(row)
    os.makedirs(os.path.join(study.ROOT, "bench", "results"), exist_ok=True)
    with open(os.path.join(study.ROOT, "bench", "results", "curved-tube-sizing.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(f"h/r {r['h_over_r']:g}: tets {r['relative_fluid_tets']}+{r['relative_wall_tets']} vs "
              f"{r['absolute_fluid_tets']}+{r['absolute_wall_tets']}; area change differs by "
              f"{r['area_difference_percent_of_value']} % of itself, von Mises by {r['von_mises_difference_percent']} %")


if __name__ == "__main__":
    main()
