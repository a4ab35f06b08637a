#!/usr/bin/env python3
"""One CSV row of per-step solver figures from a tunica-solve solver-log.json
(shared by bench/fsi-speed.sh and bench/curved-tube-speed.sh).

Usage: solver_log_row.py SOLVER_LOG.json FIELD... ; prints the FIELDs, then
nodes, interface twins, tetrahedra, steps, seconds / Newton / linear
iterations per step, tangent assembly, linear solve and wall seconds."""
import json
import sys

log = json.load(open(sys.argv[1]))
steps = log["steps"]
n = len(steps)
newton = sum(s["newton_iterations"] for s in steps) / n
linear = sum(s["linear_iterations"] for s in steps) / n
seconds = sum(s["seconds"] for s in steps) / n
print(",".join(sys.argv[2:]) + f',{log["nodes"]},{log["interface_twins"]},{log["tetrahedra"]},{n},'
      f'{seconds:.3f},{newton:.2f},{linear:.2f},{log["assembly"]["tangent_seconds"]:.2f},'
      f'{log["linear_solve_seconds"]:.2f},{log["wall_seconds"]:.2f}')
