#!/usr/bin/env python3
"""The study harness (issue 9): what accuracy costs in time.

    make -f Makefile.cases study STUDY=<name>        (or bench/study.py --study <name>)
    bench/study.py --list

A study is a ladder of runs (mesh sizes, time steps) of one problem. For
every rung the harness records the error against a reference (the analytic
solution of a verification problem, or the finest rung, said so), the wall
time and peak memory of the commands the rung ran (/usr/bin/time), the
unknowns and the Newton and linear iterations (solver-log.json). It writes

    bench/results/study-<name>.csv          one row per rung
    docs/accuracy-vs-cost/<name>.png        log10 error against log10 wall time (tunica-plot)
    docs/accuracy-vs-cost.md                the study's section: table, observed order,
                                            the cheapest rung under 1 % and 5 % error

Each output is written whole and renamed into place (an interrupted study
leaves the previous complete outputs); runs go to a work folder (--work).
Studies are small classes below: `rungs()` and `run(rung, folder)`.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "accuracy-vs-cost.md")
FIG = os.path.join(ROOT, "docs", "accuracy-vs-cost")
RESULTS = os.path.join(ROOT, "bench", "results")


def write_atomic(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".tmp-")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


class Runner:
    """Runs the commands of one rung, adding up wall time and keeping the peak RSS."""

    def __init__(self, bin_dir, log):
        self.bin, self.log = bin_dir, log
        self.seconds, self.peak_mb = 0.0, 0.0

    def __call__(self, args, cwd=ROOT):
        stats = tempfile.mktemp(prefix="tunica-study-time-")
        cmd = ["/usr/bin/time", "-o", stats, "-f", "%e %M"] + args
        with open(self.log, "a") as log:
            log.write("$ " + " ".join(args) + "\n")
            log.flush()
            code = subprocess.call(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
        with open(stats) as f:
            last = f.read().strip().splitlines()[-1].split()
        os.remove(stats)
        self.seconds += float(last[0])
        self.peak_mb = max(self.peak_mb, float(last[1]) / 1024)
        if code != 0:
            raise RuntimeError(f"{' '.join(args)} exited with {code} (log: {self.log})")

    def tool(self, name, *args):
        self([os.path.join(self.bin, name)] + [str(a) for a in args])

    def make(self, runs, *args):
        self(["make", "--no-print-directory", "-f", "Makefile.cases", "NO_BUILD=1",
              "BUILD=" + os.path.dirname(self.bin), "RUNS=" + runs] + list(args))


def solver_log(folder):
    with open(os.path.join(folder, "solver-log.json")) as f:
        log = json.load(f)
    return {"unknowns": 4 * log["nodes"],
            "newton": sum(s["newton_iterations"] for s in log["steps"]),
            "linear": sum(s["linear_iterations"] for s in log["steps"])}


def last_row(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: float(v) for k, v in rows[-1].items()}


# ---- studies ----------------------------------------------------------------------

class Poiseuille:
    """Steady Poiseuille flow in straight-tube (r 0.3, L 3, Q 0.3 mL/s, mu 0.04 P),
    the pipeline's lumen meshes at element sizes relative to the radius; the
    pressure drop against 8 mu L Q / (pi r^4)."""
    name, ladder, parameter = "poiseuille", "mesh", "relative size h/r"
    reference = "analytic: Hagen-Poiseuille 8 mu L Q/(pi r^4)"
    case_yaml = """material:
  fluid: {density: 1.06, viscosity: 0.04}
fluid:
  inlet: {face: inlet, flow: 0.3}
  walls: [interface]
  outlets:
    outlet_tube: {type: pressure, value: 0}
time: {dt: 1, steps: 1, quasi_static: true}
solver:
  newton: {rtol: 1e-10, atol: 1e-12}
"""

    def rungs(self):
        return [0.5, 0.35, 0.25, 0.18, 0.12]

    def run(self, h, folder, runner):
        lumen_dir = os.path.join(folder, "lumen")
        runner.make(lumen_dir, "CASE=straight-tube", "LEVEL=coarse", "lumen")
        lumen = os.path.join(lumen_dir, "straight-tube", "coarse", "lumen.vtp")
        runner.tool("tunica-mesh", "--lumen", lumen, "--lumen-only", "--relative-size", h, "--out", folder)
        with open(os.path.join(folder, "case.yaml"), "w") as f:
            f.write(self.case_yaml)
        runner.tool("tunica-solve", "--scene", "fluid", "--case", os.path.join(folder, "case.yaml"),
                    "--mesh", os.path.join(folder, "mesh.msh"), "--out", os.path.join(folder, "solve"))
        row = last_row(os.path.join(folder, "solve", "outlets.csv"))
        dp = row["inlet_pressure"] - row["outlet_tube_pressure"]
        exact = 8 * 0.04 * 3 * 0.3 / (math.pi * 0.3 ** 4)
        return dict(value=dp, error=abs(dp - exact) / exact, **solver_log(os.path.join(folder, "solve")))


class InflationNeoHookean:
    """Plane-strain inflation of a thick incompressible neo-Hookean tube (quarter
    section, R_i 0.3, R_o 0.45, mu 1e6 dyn/cm^2, inner pressure 2e5 in 40
    quasi-static steps: fewer let J drift by O(dt^2), 0.7 % of u_r at 5 steps), tetrahedra of size h (gmsh); the deformed inner
    radius from the inner face's area (faces.csv, 2A/(pi L)) against the
    exact radius of the Rivlin solution, as a fraction of the radial
    displacement."""
    name, ladder, parameter = "inflation-nh", "mesh", "element size h (cm)"
    reference = "analytic: incompressible neo-Hookean tube in plane strain (radial equilibrium integrated)"
    Ri, Ro, L, mu, P = 0.3, 0.45, 0.1, 1e6, 2e5

    def rungs(self):
        return [0.08, 0.05, 0.035, 0.025, 0.018]

    def exact_inner_radius(self):
        # P = int_{r_i}^{r_o} mu (lt^2 - 1/lt^2) dr/r, lt = r/R, R^2 = r^2 - c, c = r_i^2 - R_i^2
        def pressure(ri):
            c = ri * ri - self.Ri ** 2
            ro = math.sqrt(self.Ro ** 2 + c)
            n = 4000
            total = 0.0
            for k in range(n + 1):  # Simpson
                r = ri + (ro - ri) * k / n
                lt2 = r * r / (r * r - c)
                f = self.mu * (lt2 - 1 / lt2) / r
                total += f * (1 if k in (0, n) else 4 if k % 2 else 2)
            return total * (ro - ri) / (3 * n)
        lo, hi = self.Ri, 3 * self.Ri
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if pressure(mid) < self.P else (lo, mid)
        return 0.5 * (lo + hi)

    def geo(self, h):
        return f"""SetFactory("OpenCASCADE");
Cylinder(1) = {{0, 0, 0, 0, 0, {self.L}, {self.Ro}}};
Cylinder(2) = {{0, 0, 0, 0, 0, {self.L}, {self.Ri}}};
ring() = BooleanDifference{{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};
Box(3) = {{0, 0, 0, {1.1 * self.Ro}, {1.1 * self.Ro}, {self.L}}};
q() = BooleanIntersection{{ Volume{{ring()}}; Delete; }}{{ Volume{{3}}; Delete; }};
e = 1e-6;
Physical Volume("wall", 2) = {{q()}};
Physical Surface("wall_inlet", 10) = Surface In BoundingBox{{-1, -1, -e, 1, 1, e}};
Physical Surface("wall_outlet", 11) = Surface In BoundingBox{{-1, -1, {self.L}-e, 1, 1, {self.L}+e}};
Physical Surface("sym_x", 12) = Surface In BoundingBox{{-e, -1, -e, e, 1, {self.L}+e}};
Physical Surface("sym_y", 13) = Surface In BoundingBox{{-1, -e, -e, 1, e, {self.L}+e}};
Physical Surface("interface", 14) = Surface In BoundingBox{{-e, -e, -e, {self.Ri}+e, {self.Ri}+e, {self.L}+e}};
Mesh.MeshSizeMin = {h};
Mesh.MeshSizeMax = {h};
Mesh.Algorithm3D = 1;
Mesh.MshFileVersion = 4.1;
"""

    def run(self, h, folder, runner):
        geo = os.path.join(folder, "quarter.geo")
        with open(geo, "w") as f:
            f.write(self.geo(h))
        mesh = os.path.join(folder, "quarter.msh")
        runner(["gmsh", "-3", geo, "-o", mesh, "-v", "1"])
        case = os.path.join(folder, "case.yaml")
        with open(case, "w") as f:
            f.write(f"""material:
  wall: {{model: neo-hookean, mu: {self.mu}, incompressible: true}}
boundary_conditions:
  wall_inlet: {{type: fixed_axial}}
  wall_outlet: {{type: fixed_axial}}
  sym_x: {{type: fixed_axial}}
  sym_y: {{type: fixed_axial}}
  interface: {{type: pressure, value: {self.P}, ramp: 1.0}}
time: {{dt: 0.025, steps: 40, quasi_static: true}}
""")
        out = os.path.join(folder, "solve")
        runner.tool("tunica-solve", "--case", case, "--mesh", mesh, "--out", out)
        row = last_row(os.path.join(out, "faces.csv"))
        r = 2 * row["interface_area"] / (math.pi * self.L)
        exact = self.exact_inner_radius()
        return dict(value=r, error=abs(r - exact) / (exact - self.Ri), **solver_log(out))


class FibersStraightTube:
    """The fibre generator's local basis on straight-tube (r 0.3 along +z,
    wall delta 0.1), the pipeline's wall meshes at element sizes relative to
    the radius (the centerlines computed once): per wall tetrahedron the
    angle of e_a to the axis and of e_r to the radial direction through the
    tetrahedron's centroid (the exact basis of a straight tube); error = the
    rms over the tetrahedra of the larger of the two angles, in radians
    (value: the largest angle, degrees)."""
    name, ladder, parameter = "fibers-straight-tube", "mesh", "relative size h/r"
    reference = "analytic: e_a = e_z, e_r radial"

    def rungs(self):
        return [0.5, 0.35, 0.25, 0.18, 0.12]

    def run(self, h, folder, runner):
        shared = os.path.join(os.path.dirname(folder), "shared")
        run = os.path.join(shared, "straight-tube", "coarse")
        if not os.path.exists(os.path.join(run, "centerlines.vtp")):
            Runner(runner.bin, os.path.join(folder, "shared-log.txt")).make(
                shared, "CASE=straight-tube", "LEVEL=coarse", "lumen", "wall", "centerlines")
        runner.tool("tunica-mesh", "--lumen", os.path.join(run, "lumen.vtp"), "--exterior",
                    os.path.join(run, "exterior.vtp"), "--relative-size", h, "--out", folder)
        runner.tool("tunica-fiber", "--mesh", os.path.join(folder, "mesh.msh"), "--centerlines",
                    os.path.join(run, "centerlines.vtp"), "--out", folder)
        worst, sum2, n = 0.0, 0.0, 0
        for c, ea, er in cell_vectors(os.path.join(folder, "fibers.vtu"), ["e_a", "e_r"]):
            radial = (c[0], c[1], 0.0)
            rn = math.sqrt(radial[0] ** 2 + radial[1] ** 2)
            a_axis = math.acos(min(1.0, abs(ea[2])))
            a_rad = math.acos(min(1.0, abs(er[0] * radial[0] + er[1] * radial[1]) / rn))
            a = max(a_axis, a_rad)
            worst, sum2, n = max(worst, a), sum2 + a * a, n + 1
        wall_tets = json.load(open(os.path.join(folder, "mesh-quality.json")))["regions"]["wall"]["tetrahedra"]
        return dict(value=math.degrees(worst), error=math.sqrt(sum2 / n), unknowns=5 * wall_tets, newton=0, linear=0)


def cell_vectors(vtu, names):
    """(centroid, vectors...) per cell of a VTU (VTK's python module)."""
    import vtk
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu)
    reader.Update()
    grid = reader.GetOutput()
    arrays = [grid.GetCellData().GetArray(n) for n in names]
    points = grid.GetPoints()
    for i in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(i).GetPointIds()
        m = ids.GetNumberOfIds()
        c = [sum(points.GetPoint(ids.GetId(k))[d] for k in range(m)) / m for d in range(3)]
        yield (c, *[a.GetTuple3(i) for a in arrays])


STUDIES = {s.name: s for s in (Poiseuille(), InflationNeoHookean(), FibersStraightTube())}


# ---- the harness ------------------------------------------------------------------

def observed_orders(rows, key):
    """Slopes of log error against log of the rung parameter between neighbours."""
    orders = [""]
    for a, b in zip(rows, rows[1:]):
        if a["error"] > 0 and b["error"] > 0 and a[key] != b[key]:
            orders.append(f"{math.log(a['error'] / b['error']) / math.log(a[key] / b[key]):.2f}")
        else:
            orders.append("")
    return orders


def cheapest(rows, target):
    ok = [r for r in rows if r["error"] <= target]
    return min(ok, key=lambda r: r["wall_seconds"]) if ok else None


def section(study, rows, png_rel):
    orders = observed_orders(rows, "rung")
    lines = [f"<!-- study:{study.name} -->", f"## {study.name}", "", " ".join(study.__doc__.split()), "",
             f"Reference: {study.reference}. Ladder: {study.ladder} ({study.parameter}). "
             f"Generated by `make -f Makefile.cases study STUDY={study.name}` on {time.strftime('%Y-%m-%d')} "
             f"({os.cpu_count()} cores; wall time of the rung's commands, meshing included).", "",
             f"| {study.parameter} | value | error | observed order | wall time (s) | peak memory (MB) | unknowns | Newton | linear |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r, p in zip(rows, orders):
        lines.append(f"| {r['rung']:g} | {r['value']:.6g} | {100 * r['error']:.3f} % | {p} | {r['wall_seconds']:.1f} | "
                     f"{r['peak_mb']:.0f} | {r['unknowns']} | {r['newton']} | {r['linear']} |")
    lines.append("")
    for target in (0.05, 0.01):
        c = cheapest(rows, target)
        lines.append(f"- {100 * target:g} % error: " + (
            f"{study.parameter} = {c['rung']:g} is the cheapest rung that reaches it ({100 * c['error']:.2f} %), "
            f"{c['wall_seconds']:.1f} s wall time, {c['peak_mb']:.0f} MB." if c else
            "no rung of this ladder reaches it."))
    lines += ["", f"![{study.name}: error against wall time]({png_rel})", "", f"<!-- /study:{study.name} -->"]
    return "\n".join(lines)


def update_doc(name, text):
    head = ("# What accuracy costs in time\n\nEach section is written by the study harness (`bench/study.py`, "
            "`make -f Makefile.cases study STUDY=<name>`); re-running a study replaces its section.\n")
    doc = open(DOC).read() if os.path.exists(DOC) else head
    pattern = re.compile(rf"<!-- study:{re.escape(name)} -->.*?<!-- /study:{re.escape(name)} -->", re.S)
    doc = pattern.sub(lambda m: text, doc) if pattern.search(doc) else doc.rstrip() + "\n\n" + text + "\n"
    write_atomic(DOC, doc)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--study", help="study name (--list shows them)")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin"))
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "tunica-study"))
    ap.add_argument("--rungs", type=int, default=0, help="run only the first N rungs (coarsest first)")
    a = ap.parse_args()
    if a.list or not a.study:
        for s in STUDIES.values():
            print(f"{s.name:16s} {s.ladder} ladder; {s.reference}")
        return 0
    if a.study not in STUDIES:
        print(f"error: unknown study '{a.study}'; known: {', '.join(STUDIES)}", file=sys.stderr)
        return 1
    study = STUDIES[a.study]
    work = os.path.join(a.work, study.name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rungs = study.rungs()[: a.rungs or None]
    rows = []
    for k, rung in enumerate(rungs):
        folder = os.path.join(work, f"rung-{k}")
        os.makedirs(folder)
        runner = Runner(a.bin, os.path.join(folder, "log.txt"))
        print(f"[tunica] study {study.name}: rung {k + 1}/{len(rungs)} ({study.parameter} = {rung:g}) ...", flush=True)
        result = study.run(rung, folder, runner)
        rows.append(dict(rung=rung, wall_seconds=runner.seconds, peak_mb=runner.peak_mb, **result))
        print(f"[tunica]   error {100 * result['error']:.3f} %, {runner.seconds:.1f} s, {runner.peak_mb:.0f} MB", flush=True)
    fields = ["rung", "value", "error", "wall_seconds", "peak_mb", "unknowns", "newton", "linear"]
    csv_path = os.path.join(RESULTS, f"study-{study.name}.csv")
    write_atomic(csv_path, ",".join(fields) + "\n" + "".join(
        ",".join(f"{r[f]:.10g}" if isinstance(r[f], float) else str(r[f]) for f in fields) + "\n" for r in rows))
    png = os.path.join(FIG, f"{study.name}.png")
    os.makedirs(FIG, exist_ok=True)
    tmp_png = os.path.join(FIG, f".tmp-{study.name}.png")
    subprocess.check_call([os.path.join(a.bin, "tunica-plot"), "--csv", csv_path, "--x", "wall_seconds", "--y", "error",
                           "--log", "--title", f"{study.name}: relative error against wall time ({study.ladder} ladder)",
                           "--out", tmp_png])
    os.replace(tmp_png, png)
    update_doc(study.name, section(study, rows, f"accuracy-vs-cost/{study.name}.png"))
    print(f"[tunica] study {study.name}: {csv_path}, {png}, {DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
