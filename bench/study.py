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
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def output_paths(base):
    """docs/accuracy-vs-cost.md, its figure folder and bench/results under `base`."""
    global DOC, FIG, RESULTS
    DOC = os.path.join(base, "docs", "accuracy-vs-cost.md")
    FIG = os.path.join(base, "docs", "accuracy-vs-cost")
    RESULTS = os.path.join(base, "bench", "results")


output_paths(ROOT)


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

    def __call__(self, args, cwd=ROOT, env=None, capture=None):
        stats = tempfile.mktemp(prefix="tunica-study-time-")
        cmd = ["/usr/bin/time", "-o", stats, "-f", "%e %M"] + args
        with open(self.log, "a") as log:
            log.write("$ " + " ".join(args) + "\n")
            log.flush()
            out = open(capture, "w") if capture else log
            code = subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, env=env)
            if capture:
                out.close()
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
    pressure drop against 8 mu L Q / (pi r^4) with the meshed area."""
    name, ladder, parameter = "poiseuille", "mesh", "relative size h/r"
    note = """Against the plain formula (area pi r^2) the same runs are within
    0.4-1.9 %: the polygonal section's smaller area raises the drop, the
    discretization lowers it, and the two partly cancel. The discretization
    error falls slowly (observed order about 0.6): the mean pressure on the
    caps carries the P1 pressure's O(h) layer at the cap faces
    (docs/verification.md)."""
    reference = "analytic: Hagen-Poiseuille 8 mu L Q/(pi r^4) at the meshed section area A (r^4 -> A^2/pi^2)"

    def rungs(self):
        return [0.35, 0.28, 0.22, 0.18, 0.14]

    def run(self, h, folder, runner):
        lumen_dir = os.path.join(folder, "lumen")
        runner.make(lumen_dir, "CASE=straight-tube", "LEVEL=coarse", "lumen")
        lumen = os.path.join(lumen_dir, "straight-tube", "coarse", "lumen.vtp")
        runner.tool("tunica-mesh", "--lumen", lumen, "--lumen-only", "--relative-size", h, "--out", folder)
        runner.tool("tunica-solve", "--scene", "fluid", "--case", os.path.join(ROOT, "bench", "poiseuille-case.yaml"),
                    "--mesh", os.path.join(folder, "mesh.msh"), "--out", os.path.join(folder, "solve"))
        row = last_row(os.path.join(folder, "solve", "outlets.csv"))
        dp = row["inlet_pressure"] - row["outlet_tube_pressure"]
        # The meshed section is a polygon of area A < pi r^2: against the
        # formula at that area (exact * (pi r^2/A)^2) the error is the
        # discretization's alone (at the pipeline's levels the geometric
        # +1.5 % and the discretization's -3.4 % partly cancel).
        exact = 8 * 0.04 * 3 * 0.3 / (math.pi * 0.3 ** 4) * (math.pi * 0.3 ** 2 / row["inlet_area"]) ** 2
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


def fibers_on_mesh(case, h, folder, runner):
    """A case's surfaces and centerlines made once (beside the rungs), then
    its FSI mesh at relative size h and the fibres into `folder` (centerlines.vtp
    copied there, as a run folder holds it)."""
    shared = os.path.join(os.path.dirname(folder), "shared")
    run = os.path.join(shared, case, "coarse")
    if not os.path.exists(os.path.join(run, "centerlines.vtp")):
        Runner(runner.bin, os.path.join(folder, "shared-log.txt")).make(
            shared, "CASE=" + case, "LEVEL=coarse", "lumen", "wall", "centerlines")
    shutil.copy(os.path.join(run, "centerlines.vtp"), folder)
    runner.tool("tunica-mesh", "--lumen", os.path.join(run, "lumen.vtp"), "--exterior",
                os.path.join(run, "exterior.vtp"), "--relative-size", h, "--out", folder)
    runner.tool("tunica-fiber", "--mesh", os.path.join(folder, "mesh.msh"), "--centerlines",
                os.path.join(folder, "centerlines.vtp"), "--out", folder)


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
    size_label = "quadrature points"
    note = """The ladder varies the volume mesh only: e_a follows the centerline
    tangent and e_r the lumen's normals, both fixed by the lumen surface and
    its centerline (computed once), so the error need not fall with h; what
    limits it is the surface (see the centerline study)."""

    def rungs(self):
        return [0.35, 0.25, 0.18, 0.12]

    def run(self, h, folder, runner):
        fibers_on_mesh("straight-tube", h, folder, runner)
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


class CenterlineCurvedTube:
    """tunica-centerline on curved-tube (lumen r 0.15, wall delta 0.4: the
    centerlines run in the exterior surface, radius R = 0.21; straight 1 cm
    along +x, a quarter arc of bend radius 1.5 cm, straight 1 cm along +y),
    the surfaces tessellated at edge lengths h (elements_per_circle = 2 pi /
    (h/r)): per centerline point farther than 2 R from either cap, the
    distance to the exact path and the error of the maximum-inscribed-sphere
    radius; error = the larger of the two largest, relative to R (value: the
    largest distance, cm)."""
    name, ladder, parameter = "centerline-curved-tube", "surface", "edge length h/r"
    size_label = "centerline points"
    reference = "analytic: the generator's path and radius"
    note = """The error does not fall with the surface's edge length: it is set
    by the input, 64-point contours (their B-spline loft lies inside the
    circle by up to 1 - cos(pi/64) = 0.12 % of the radius), which every rung
    shares; tessellating that loft finer does not bring it closer to the
    circle."""
    r, R = 0.15, 0.15 * 1.4

    def rungs(self):
        return [0.4, 0.26, 0.2, 0.13, 0.1]

    def distance_to_path(self, p):
        x, y = p[0], p[1]
        d1 = math.hypot(y, p[2]) if 0 <= x <= 1 else math.hypot(math.hypot(x - min(max(x, 0), 1), y), p[2])
        ang = math.atan2(y - 1.5, x - 1.0)
        if -math.pi / 2 <= ang <= 0:
            d2 = math.hypot(math.hypot(x - 1.0, y - 1.5) - 1.5, p[2])
        else:
            d2 = min(math.dist(p, (1.0, 0.0, 0.0)), math.dist(p, (2.5, 1.5, 0.0)))
        yc = min(max(y, 1.5), 2.5)
        d3 = math.dist(p, (2.5, yc, 0.0))
        return min(d1, d2, d3)

    def run(self, h, folder, runner):
        n = max(8, round(2 * math.pi / h))
        case_dir = os.path.join(folder, "case")
        os.makedirs(case_dir)
        text = open(os.path.join(ROOT, "cases", "curved-tube", "case.yaml")).read()
        text = re.sub(r"elements_per_circle: \{[^}]*\}", f"elements_per_circle: {{coarse: {n}}}", text)
        open(os.path.join(case_dir, "case.yaml"), "w").write(text)
        runs = os.path.join(folder, "runs")
        runner.make(runs, "CASE=" + case_dir, "LEVEL=coarse", "centerlines")
        import vtk
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(runs, "case", "coarse", "centerlines.vtp"))
        reader.Update()
        lines = reader.GetOutput()
        radius = lines.GetPointData().GetArray("MaximumInscribedSphereRadius")
        worst_d, worst_r = 0.0, 0.0
        for i in range(lines.GetNumberOfPoints()):
            p = lines.GetPoint(i)
            if math.dist(p, (0, 0, 0)) < 2 * self.R or math.dist(p, (2.5, 2.5, 0)) < 2 * self.R:
                continue
            worst_d = max(worst_d, self.distance_to_path(p))
            worst_r = max(worst_r, abs(radius.GetValue(i) - self.R))
        return dict(value=worst_d, error=max(worst_d, worst_r) / self.R, unknowns=lines.GetNumberOfPoints(),
                    newton=0, linear=0)


class GtestRung:
    """A rung measured by a DISABLED_ test of a test binary (the analytic
    references live with the tests): it prints `study: error E unknowns N
    newton K linear L`."""
    binary, test = "", ""

    def env(self, rung):
        return {}

    def run(self, rung, folder, runner):
        log = os.path.join(folder, "rung.txt")
        env = dict(os.environ, TMPDIR=folder, **self.env(rung))
        runner([os.path.join(runner.bin, self.binary), "--gtest_also_run_disabled_tests", "--gtest_filter=" + self.test],
               env=env, capture=log)
        line = [l for l in open(log) if l.startswith("study:")][-1].split()
        values = dict(zip(line[1::2], line[2::2]))
        return dict(value=rung, error=float(values["error"]), unknowns=int(values["unknowns"]),
                    newton=int(values["newton"]), linear=int(values["linear"]))


class InflationGoh(GtestRung):
    """Plane-strain inflation of a thick incompressible GOH tube (quarter
    section, R_i 0.3, R_o 0.45; the paper's abdominal-aorta constants mu
    41.4 kPa, k1 2018.8 kPa, k2 20, kappa 0, fibres at +-47 deg; 120 mmHg in
    40 quasi-static steps), tetrahedra of size h: the largest error of the
    inner radial displacement over the load steps, relative to it, against
    the semi-analytic solution (tests/scene/test_inflation.cpp, whose
    DISABLED_GohStudyRung runs each rung)."""
    name, ladder, parameter = "inflation-goh", "mesh", "element size h (cm)"
    reference = "semi-analytic: radial equilibrium of the GOH tube integrated (Gauss-Legendre)"
    binary, test = "test_scene", "solver_inflation.DISABLED_GohStudyRung"

    def rungs(self):
        return [0.06, 0.045, 0.035, 0.025, 0.018]

    def env(self, h):
        return {"TUNICA_STUDY_H": str(h)}


class WomersleySteps(GtestRung):
    """Womersley flow in the rigid straight-tube (r 0.3, L 3, alpha 3.87,
    Q = Q1 (sin wt - sin 2wt/2), zero-pressure outlet) on the pipeline's
    medium mesh, time steps T/16 to T/80: the largest nodal velocity error
    in the middle third at t = T/8, T/4, 3T/8, T/2 as a fraction of the peak
    velocity, against the analytic Bessel-function solution with its start-up
    transient (tests/scene/test_womersley.cpp, whose DISABLED_StudyRung runs
    each rung)."""
    name, ladder, parameter = "womersley-dt", "time step", "dt / T"
    reference = "analytic: Womersley's solution plus the exact start-up transient"
    note = """The error grows as dt shrinks: the C_T/dt^2 term of tau_M makes
    tau_M ~ dt/2 and weakens the PSPG pressure stabilization, and the spatial
    error of the medium mesh dominates the temporal one at every rung."""

    def rungs(self):
        return [1 / 16, 1 / 24, 1 / 40, 1 / 80]

    binary, test = "test_scene", "Womersley.DISABLED_StudyRung"

    def env(self, dt):
        return {"TUNICA_STUDY_LEVEL": "medium", "TUNICA_STUDY_STEPS": str(round(1 / dt))}


class WomersleyMesh(GtestRung):
    """Womersley flow as in womersley-dt, on gmsh's Delaunay tube (r 0.3,
    L 1.5, no boundary layer) of element size h, dt = T/40: the largest nodal
    velocity error in the middle third at the four phases, relative to the
    peak velocity (tests/scene/test_womersley.cpp, DISABLED_StudyRung)."""
    name, ladder, parameter = "womersley-mesh", "mesh", "element size h (cm)"
    reference = "analytic: Womersley's solution plus the exact start-up transient"
    binary, test = "test_scene", "Womersley.DISABLED_StudyRung"
    note = """The largest errors sit next to the wall at the peak phases, where
    the Stokes layer (thickness sqrt(2 nu/omega) = 0.11 cm) is resolved by a
    few elements only: the pipeline's boundary-layer mesh of the medium size
    does better than any rung here (study womersley-dt)."""

    def rungs(self):
        return [0.08, 0.065, 0.054, 0.045, 0.035]

    def env(self, h):
        return {"TUNICA_STUDY_H": str(h), "TUNICA_STUDY_STEPS": "40"}


class FibersTJunction:
    """The fibre generator (Algorithms 1 + 2) on t-junction, the pipeline's
    wall meshes at element sizes relative to the local radius (surfaces and
    centerlines computed once): per wall quadrature point the angle of e_a to
    the analytic axis of its branch (tests/fiber/fiber_testing.hpp, through
    fiber_bench.DISABLED_evaluation); error = the mean angle in radians over
    all points (value: the mean in the junction region, degrees). Wall time:
    meshing and fibres, not the evaluation."""
    name, ladder, parameter = "fibers-t-junction", "mesh", "relative size h/r"
    reference = "analytic: the branches' axes of the t-junction generator"
    size_label = "quadrature points"
    note = """Near the junction the local basis follows the centerline, which
    bends through the junction where the analytic axes meet at a corner: the
    junction-region error stays at a few degrees whatever h (docs/fiber-evaluation.md)."""

    def rungs(self):
        return [0.35, 0.3, 0.25, 0.2]

    def run(self, h, folder, runner):
        fibers_on_mesh("t-junction", h, folder, runner)
        env = dict(os.environ, TUNICA_BENCH_RUN=folder, TUNICA_BENCH_CASE="t-junction", TUNICA_BENCH_DIR=folder,
                   TUNICA_BENCH_FIBERS="morphology=" + os.path.join(folder, "fibers.h5"),
                   TUNICA_BENCH_CASE_FILE=os.path.join(ROOT, "cases", "t-junction", "case.yaml"))
        Runner(runner.bin, os.path.join(folder, "evaluation-log.txt"))(
            [os.path.join(runner.bin, "test_fiber"), "--gtest_also_run_disabled_tests",
             "--gtest_filter=fiber_bench.DISABLED_evaluation"], env=env)
        total, n, junction, nj = 0.0, 0, 0.0, 0
        with open(os.path.join(folder, "t-junction-morphology.csv")) as f:
            for row in csv.DictReader(f):
                a = float(row["axis_angle_deg"])
                if math.isnan(a):
                    continue
                total, n = total + math.radians(a), n + 1
                if row["junction"] not in ("0", "-1"):
                    junction, nj = junction + a, nj + 1
        return dict(value=junction / max(nj, 1), error=total / n, unknowns=n, newton=0, linear=0)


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


class CurvedTubePulsatile:
    """Rigid-wall pulsatile flow in curved-tube's lumen (r 0.15 cm, a 90 deg
    bend of radius 1.5 cm; blood 1.0 g/cm^3, 0.04 P): the inflow ramps to
    3 mL/s in 50 ms, then Q = 3 + 2 sin(2 pi t/T) mL/s, T = 0.2 s, one period,
    dt = 10 ms, against the benchmark's resistance outlet (R 7720.86). Lumen
    meshes at sizes relative to the radius (3 boundary layers 0.03 cm thick
    in all, 0.2 radii, on every rung; the case's surface made once). The measure: the pressure drop inlet - outlet over
    the period, and the wall-averaged TAWSS of the period; the error is the
    larger of max_t |dp - dp_ref| / max_t |dp_ref| and the TAWSS's relative
    difference, against the finest run (h/r = 0.25, not a rung; the time
    step is the same on every rung, so this is the spatial error alone)."""
    name, ladder, parameter = "curved-tube-pulsatile", "mesh", "relative size h/r"
    reference = "the finest run (h/r = 0.25): pressure drop over the period and wall-averaged TAWSS"
    finest, bl_thickness = 0.25, 0.03
    note = """The reference is only 1.3 times finer than the finest rung (its
    run costs 347 s here, 93k tetrahedra): errors against it shrink faster
    than the true ones near it, so the observed orders (3-6) overstate the
    method's; the rungs' pressure drops (9934, 9692, 9587, 9517 dyn/cm^2)
    still fall toward it monotonically. "value" is the peak pressure drop,
    dyn/cm^2."""
    case = """material:
  fluid: {density: 1.0, viscosity: 0.04}
fluid:
  inlet:
    face: inlet
    flow: {type: fourier, a0: 3 mL/s, b: [2 mL/s], period: 0.2 s}
    ramp: {duration: 0.05 s, shape: cosine, to: 3 mL/s}
  walls: [interface]
  outlets:
    outlet_vessel: {type: resistance, R: 7720.86}
time: {dt: 1e-2 s, end_time: 0.25 s, period: 0.2 s}
solver: {linear: reused-lu, newton: {rtol: 1e-6}}
"""

    def rungs(self):
        return [0.6, 0.5, 0.4, 0.33]

    def measure(self, h, folder, runner):
        lumen_dir = os.path.join(os.path.dirname(folder), "lumen")
        if not os.path.exists(os.path.join(lumen_dir, "curved-tube", "coarse", "lumen.vtp")):
            runner.make(lumen_dir, "CASE=curved-tube", "LEVEL=coarse", "lumen")
        lumen = os.path.join(lumen_dir, "curved-tube", "coarse", "lumen.vtp")
        runner.tool("tunica-mesh", "--lumen", lumen, "--lumen-only", "--relative-size", h, "--bl-thickness",
                    self.bl_thickness, "--out", folder)
        case = os.path.join(folder, "case.yaml")
        with open(case, "w") as f:
            f.write(self.case)
        out = os.path.join(folder, "solve")
        runner.tool("tunica-solve", "--scene", "fluid", "--case", case, "--mesh", os.path.join(folder, "mesh.msh"),
                    "--out", out)
        with open(os.path.join(out, "outlets.csv")) as f:
            rows = [r for r in csv.DictReader(f) if float(r["time"]) >= 0.05 - 1e-9]  # the period after the ramp
        dp = [float(r["inlet_pressure"]) - float(r["outlet_vessel_pressure"]) for r in rows]
        import vtk
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, "wall_shear_cycle.vtp"))
        reader.Update()
        integrate = vtk.vtkIntegrateAttributes()
        integrate.SetInputData(reader.GetOutput())
        integrate.Update()
        result = integrate.GetOutput()
        area = result.GetCellData().GetArray("Area").GetValue(0)
        tawss = result.GetPointData().GetArray("TAWSS").GetValue(0) / area
        return dict(dp=dp, tawss=tawss, **solver_log(out))

    def run(self, h, folder, runner):
        m, ref = self.measure(h, folder, runner), self.reference_result
        if len(m["dp"]) != len(ref["dp"]):
            raise RuntimeError(f"{len(m['dp'])} pressure samples against the reference's {len(ref['dp'])}")
        scale = max(abs(v) for v in ref["dp"])
        e_dp = max(abs(a - b) for a, b in zip(m["dp"], ref["dp"])) / scale
        e_wss = abs(m["tawss"] - ref["tawss"]) / ref["tawss"]
        return dict(value=max(m["dp"]), error=max(e_dp, e_wss), unknowns=m["unknowns"], newton=m["newton"],
                    linear=m["linear"])


class CurvedTubeFsi:
    """The paper's curved-tube FSI benchmark (Sec. 3.2, GOH case 3: mu 21.4 kPa,
    k1 1018.8 kPa, k2 20, kappa 0, theta 47 deg) through the whole pipeline
    (spline, wall, mesh, centerlines, fibres, the FSI solve) over the
    prestretch: the cosine ramp to 3.0 mL/s in 0.1 s and its hold to
    t = 0.2 s against R = 35553.33 (80 mmHg), dt = 0.05 s (the test-size
    setting of tests/scene's trends test: one boundary layer, 2 elements
    across the wall), at element sizes relative to the radius, 8/h edges
    around. The measures at t = 0.2 s: the outlet-area change A/A_0 - 1 and
    the wall's peak von Mises stress as the value exceeded in 1 % of the
    wall's volume (fsi.csv p99_von_mises_wall; its largest element value is
    reported beside it); the error is the larger of their relative
    differences against the finest run (h/r = 0.25, not a rung). The time step is the same on every rung: the spatial error alone.
    The wall time is the whole pipeline's."""
    name, ladder, parameter = "curved-tube-fsi", "mesh", "relative size h/r"
    reference = ("the finest run (h/r = 0.25): outlet-area change and the wall's peak (99th-percentile) von Mises "
                 "stress at t = 0.2 s")
    finest = 0.25
    note = """"value" is the outlet-area change at t = 0.2 s in per cent. Both
    measures converge: the area change +14.39, +14.34, +15.01, +15.05 %
    against +14.96 % (3.8, 4.2, 0.3, 0.6 %), the 99th-percentile von Mises
    stress 9.29e5, 9.24e5, 9.18e5, 9.12e5 against 9.04e5 dyn/cm^2 (2.8, 2.3,
    1.5, 0.9 %, monotone). The largest element value does not: 1.157e6,
    1.167e6, 1.074e6, 1.241e6 against 1.133e6 (2.1-9.5 %), the noise of the
    linear tetrahedra's piecewise-constant stresses in the most loaded
    element; it is 1.2-1.4 times the 99th percentile, so the high stress is a
    region (the bore; the outer surface carries 0.5e5-1.5e5), not one
    element. A first run of this ladder used the largest value and its
    error rose with cost (to 9.5 %). The pulse (t = 0.2-1.2 s) is not in the
    ladder: at the case's coarse level it is several seconds per 1 ms step
    here (docs/benchmarks.md), hours a rung."""

    def rungs(self):
        return [0.6, 0.5, 0.4, 0.33]

    def case_text(self, h):
        with open(os.path.join(ROOT, "cases", "curved-tube", "case.yaml")) as f:
            text = f.read()
        edits = [("elements_per_circle: {coarse: 48", f"elements_per_circle: {{coarse: {round(8 / h)}"),
                 ("size: {coarse: {relative: 0.25}", f"size: {{coarse: {{relative: {h:g}}}"),
                 ("  wall_elements: {coarse: 2", "  layers: 1\n  wall_elements: {coarse: 2"),
                 ("time: {dt: 1e-3 s, end_time: {coarse: 0.005 s", "time: {dt: 0.05 s, end_time: {coarse: 0.2 s"),
                 ("solver: {linear: reused-lu, newton: {rtol: 1e-6}}",
                  "solver: {linear: reused-lu, newton: {rtol: 1e-6, max_iterations: 12}}")]
        for old, new in edits:
            if old not in text:
                raise RuntimeError(f"cases/curved-tube/case.yaml changed: no '{old}'")
            text = text.replace(old, new)
        return text

    def measure(self, h, folder, runner):
        case_dir = os.path.join(folder, "curved-tube")
        os.makedirs(case_dir)
        with open(os.path.join(case_dir, "case.yaml"), "w") as f:
            f.write(self.case_text(h))
        shutil.copy(os.path.join(ROOT, "cases", "curved-tube", "pulse-flow.csv"), case_dir)
        runs = os.path.join(folder, "runs")
        runner.make(runs, "CASE=" + case_dir, "LEVEL=coarse", "solve")
        out = os.path.join(runs, "curved-tube", "coarse", "solve")
        with open(os.path.join(out, "outlets.csv")) as f:
            rows = list(csv.DictReader(f))
        if abs(float(rows[-1]["time"]) - 0.2) > 1e-9:
            raise RuntimeError(f"{out}/outlets.csv ends at t = {rows[-1]['time']}, not 0.2 s")
        area = float(rows[-1]["outlet_vessel_area"]) / float(rows[0]["outlet_vessel_area"]) - 1
        last = last_row(os.path.join(out, "fsi.csv"))
        return dict(area=area, von_mises=last["p99_von_mises_wall"], peak=last["max_von_mises_wall"],
                    **solver_log(out))

    def run(self, h, folder, runner):
        m, ref = self.measure(h, folder, runner), self.reference_result
        error = max(abs(m["area"] - ref["area"]) / abs(ref["area"]),
                    abs(m["von_mises"] - ref["von_mises"]) / ref["von_mises"])
        print(f"[tunica]   area change {100 * m['area']:+.3f} % (finest {100 * ref['area']:+.3f} %), von Mises "
              f"99th percentile {m['von_mises']:.4g} (finest {ref['von_mises']:.4g}), largest {m['peak']:.4g} "
              f"(finest {ref['peak']:.4g}) dyn/cm^2", flush=True)
        return dict(value=100 * m["area"], error=error, unknowns=m["unknowns"], newton=m["newton"],
                    linear=m["linear"])


STUDIES = {s.name: s for s in (Poiseuille(), InflationNeoHookean(), FibersStraightTube(), CenterlineCurvedTube(), WomersleySteps(), WomersleyMesh(), InflationGoh(), FibersTJunction(), CurvedTubePulsatile(),
                                CurvedTubeFsi())}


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
             f"| {study.parameter} | value | error | observed order | wall time (s) | peak memory (MB) | "
             f"{getattr(study, 'size_label', 'unknowns')} | Newton | linear |",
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
    if getattr(study, "note", ""):
        lines += ["", " ".join(study.note.split())]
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
    ap.add_argument("--output", default=ROOT, help="where docs/ and bench/results/ are written (default: the source tree)")
    a = ap.parse_args()
    output_paths(os.path.abspath(a.output))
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
    if getattr(study, "finest", None):  # the reference: the finest run, beside the rungs
        folder = os.path.join(work, "reference")
        os.makedirs(folder)
        print(f"[tunica] study {study.name}: the reference ({study.parameter} = {study.finest:g}) ...", flush=True)
        runner = Runner(a.bin, os.path.join(folder, "log.txt"))
        study.reference_result = study.measure(study.finest, folder, runner)
        print(f"[tunica]   {runner.seconds:.1f} s, {runner.peak_mb:.0f} MB", flush=True)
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


def _terminate(signum, frame):
    raise KeyboardInterrupt


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, _terminate)  # kill: as Ctrl-C
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        print("[tunica] study interrupted: the previous outputs are kept as they were", file=sys.stderr)
        sys.exit(130)
