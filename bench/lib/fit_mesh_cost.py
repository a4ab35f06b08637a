#!/usr/bin/env python3
"""Fits the mesher's cost model from bench/results/mesh-cost.csv: per step the
seconds per element of the count that drives it (input triangles for the steps
on the input surfaces, the classified triangles for gmsh's classification, the
forecast tetrahedra for the steps after it), as the geometric mean of seconds /
count over the runs where the step took 0.2 s or more (of a run meshed twice,
its last pass); prints the rates and writes the mesh-cost section of the given
Markdown file: the forecast counts beside those made, the time left the log
told as gmsh began beside the time it took.

    fit_mesh_cost.py CSV DOC
"""
import csv
import math
import subprocess
import sys
import tempfile

csv_file, doc_file = sys.argv[1:3]
rows = list(csv.DictReader(open(csv_file)))

STEPS = {  # step: what drives it
    "checks of the input surfaces": "input",
    "size field (local radius, wall thickness)": "input",
    "surface classification (gmsh)": "classified",
    "boundary layer, core and volume meshes (gmsh)": "tets",
    "wall columns": "wall",
    "tetrahedra and face tags": "tets",
    "elements across the wall, node relocation": "tets",
    "write the mesh": "tets",
}
BEFORE_GMSH = ("read the surfaces", "checks of the input surfaces", "size field (local radius, wall thickness)")


def count(r, what):
    lumen, exterior = float(r["lumen_triangles"]), float(r["exterior_triangles"])
    if what == "input":
        return lumen + exterior
    if what == "classified":  # the exterior too where the wall is a gmsh volume
        return lumen + (0 if r["extruded_wall"] == "1" else exterior)
    if what == "wall":
        return float(r["forecast_wall_tets"])
    return float(r["forecast_fluid_tets"]) + float(r["forecast_wall_tets"])


# The forecast in the CSV is the last pass's: a run's earlier passes (the
# columns that failed, their classification and volumes) are left out of the fit.
last_pass = {}
for i, r in enumerate(rows):
    if r["step"] == "surface classification (gmsh)":
        last_pass[(r["case"], r["level"])] = i
fitted = [r for i, r in enumerate(rows) if r["step"] in BEFORE_GMSH or i >= last_pass.get((r["case"], r["level"]), 0)]

rates = {}
for step, what in STEPS.items():
    logs = [math.log(float(r["seconds"]) / count(r, what)) for r in fitted
            if r["step"] == step and float(r["seconds"]) >= 0.2 and count(r, what) > 0]
    if logs:
        rates[step] = math.exp(sum(logs) / len(logs))
for step, rate in rates.items():
    print(f"{step}: {rate:.3g} s per {STEPS[step]}")

runs = {}
for r in rows:
    run = runs.setdefault((r["case"], r["level"]), {"row": r, "after": 0.0, "passes": 0})
    if r["step"] not in BEFORE_GMSH:
        run["after"] += float(r["seconds"])
    if r["step"] == "surface classification (gmsh)":
        run["passes"] += 1

with tempfile.NamedTemporaryFile("w", suffix=".md", delete=False) as block:
    w = block.write
    w("<!-- mesh-cost:begin -->\n## The mesher's forecast and its time left (bench/mesh-cost.sh)\n\n")
    w("Before gmsh runs, the size field foretells the counts (common/mesh/mesh_forecast.cpp: each lumen\n"
      "wall vertex stands for its share of the wall and, as on a tube of its local radius, for the\n"
      "lumen volume between it and the axis; the boundary layer and the wall are columns over the\n"
      "interface triangles); each step's expected time is a rate per element of the count that\n"
      "drives it, fitted here, and the log scales it by how fast the machine ran the steps before.\n"
      "Told: the time left in all that the log gave as gmsh began (the line of the surface\n"
      "classification), against the time the mesher then took. Passes: the mesher's tries; a\n"
      "second one (the wall by Delaunay after its columns failed, or a quality retry) runs every\n"
      "gmsh step again, which the first forecast cannot know, and the time left grows then.\n\n")
    w("| case | level | tetrahedra fluid: forecast / made | wall: forecast / made | wall | passes | time left: told / taken (s) |\n")
    w("|---|---|---|---|---|---|---|\n")
    for (c, l), run in runs.items():
        r = run["row"]
        ff, fm = float(r["forecast_fluid_tets"]), float(r["fluid_tets"])
        wf, wm = float(r["forecast_wall_tets"]), float(r["wall_tets"])
        w(f"| {c} | {l} | {ff:.0f} / {fm:.0f} ({ff / fm:.2f}) | {wf:.0f} / {wm:.0f} ({wf / max(wm, 1):.2f}) | "
          f"{r['wall_mesh']} | {run['passes']} | {r['told_left_s']} / {run['after']:.1f} |\n")
    w("\nFitted rates (seconds per element on this machine, the reference of the model):\n\n")
    w("| step | driven by | seconds per element |\n|---|---|---|\n")
    names = {"input": "input triangles", "classified": "classified triangles", "tets": "forecast tetrahedra",
             "wall": "forecast wall tetrahedra"}
    for step, rate in rates.items():
        w(f"| {step} | {names[STEPS[step]]} | {rate:.3g} |\n")
    w("<!-- mesh-cost:end -->\n")
subprocess.run(["/usr/bin/python3", "bench/lib/doc_section.py", "mesh-cost", block.name, doc_file], check=True)
