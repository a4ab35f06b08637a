#!/usr/bin/env python3
"""Runs the sample runs of every tool's header comment (tools/<stage>/main.cpp,
the lines under "// Sample runs:"), in the pipeline's order, as a user would
from a folder holding a copy of cases/: each must exit 0.

The samples form one chain on cases/curved-tube (and the SimVascular demo):
each stage's samples read what the earlier stages' wrote under runs/. To keep
the chain to about a minute the copy of curved-tube's case.yaml is meshed
coarser than the shipped coarse level (COARSER below); nothing else of the
case changes, and the commands run exactly as the headers print them.

  sample_runs.py --bin BUILD/bin --source SOURCE [--keep DIR] [--only STAGE]
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

# Stages in the order their samples depend on each other.
ORDER = ["case", "config", "spline", "wall", "centerline", "mesh", "fiber", "export", "prestress", "solve", "render", "plot", "report"]

# The copy's edits: (case, pattern, replacement), each must match once.
COARSER = [
    ("curved-tube", r"elements_per_circle: \{coarse: 48,", "elements_per_circle: {coarse: 24,"),
    ("curved-tube", r"size: \{coarse: \{relative: 0.25\},", "size: {coarse: {relative: 0.4},"),
    ("curved-tube", r"wall_elements: \{coarse: 2,", "wall_elements: {coarse: 1,"),
    ("curved-tube", r"tolerance: 1e-6 cm", "tolerance: 1e-5 cm"),
]


def samples(main_cpp):
    """The sample commands of a tool's header, continuation lines joined."""
    lines = pathlib.Path(main_cpp).read_text().splitlines()
    try:
        start = next(i for i, l in enumerate(lines) if l.strip() == "// Sample runs:")
    except StopIteration:
        return []
    commands, current = [], ""
    for line in lines[start + 1:]:
        if not line.startswith("//   "):
            break
        text = line[5:].strip()
        current += (" " if current else "") + text.rstrip("\\").strip()
        if not text.endswith("\\"):
            commands.append(current)
            current = ""
    return commands


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--keep", help="run in this folder and keep it (default: a temporary one, removed)")
    ap.add_argument("--only", action="append", help="only these stages (their inputs must be there)")
    a = ap.parse_args()
    source = pathlib.Path(a.source)
    tools = sorted(p.parent.name for p in (source / "tools").glob("*/main.cpp"))
    missing = [t for t in tools if t not in ORDER]
    if missing:
        print(f"sample runs: tools not in the order of this test: {missing}")
        return 1
    work = pathlib.Path(a.keep or tempfile.mkdtemp(prefix="tunica-samples-"))
    work.mkdir(parents=True, exist_ok=True)
    if not (work / "cases").exists():
        shutil.copytree(source / "cases", work / "cases")
        for case, pattern, replacement in COARSER:
            f = work / "cases" / case / "case.yaml"
            text, n = re.subn(pattern, replacement, f.read_text())
            if n != 1:
                print(f"sample runs: the edit {pattern!r} matches {n} times in {f}")
                return 1
            f.write_text(text)
    env = dict(os.environ, PATH=os.path.abspath(a.bin) + os.pathsep + os.environ.get("PATH", ""), OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    failures, count, passed = 0, 0, 0
    for stage in ORDER:
        if a.only and stage not in a.only:
            continue
        commands = samples(source / "tools" / stage / "main.cpp")
        if not commands:
            print(f"FAIL tunica-{stage}: no sample runs in its header")
            failures += 1
        for command in commands:
            count += 1
            t0 = time.time()
            r = subprocess.run(["bash", "-c", command], cwd=work, env=env, capture_output=True, text=True)
            seconds = time.time() - t0
            if r.returncode != 0:
                failures += 1
                tail = "\n".join((r.stdout + r.stderr).strip().splitlines()[-15:])
                print(f"FAIL (exit {r.returncode}, {seconds:.1f} s): {command}\n{tail}\n")
            else:
                passed += 1
                print(f"ok   ({seconds:5.1f} s) {command}")
    if not a.keep and failures == 0:
        shutil.rmtree(work)
    print(f"sample runs: {passed} of {count} ran" + ("" if failures == 0 else f"; kept {work}"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
