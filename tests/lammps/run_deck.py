#!/usr/bin/env python3
"""Run a LAMMPS deck through bin/lmp and check what it printed.

  run_deck.py [--np N] [--expect REGEX]... [--reject REGEX]... [--fail] [--same NAME]...
              [--cwd DIR] -- <lmp arguments>

--expect   a regex that must occur in the output (multiline)
--reject   a regex that must not occur
--fail     the run must exit non-zero (bad-input tests); --expect then checks the message
--count N:REGEX  the regex must match exactly N lines
--same     lines 'NAME a b ...' printed by the deck: every number on the line must agree with the
           first to 1e-12 relative (a deck prints the same quantity computed two ways)
--identical NAME  at least two lines start with NAME and all are the same string (bitwise
           agreement of values printed with %.17g, e.g. before and after a restart)
--np N     run under mpirun -np N (with --oversubscribe: CI has 2 cores)
"""
import argparse
import os
import re
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=0)
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--reject", action="append", default=[])
    ap.add_argument("--same", action="append", default=[])
    ap.add_argument("--count", action="append", default=[])
    ap.add_argument("--identical", action="append", default=[])
    # NAME:TOL: every line starting with NAME agrees with the first one, value by value, within the
    # relative tolerance TOL (runs whose summation order is not fixed: atomics on a GPU)
    ap.add_argument("--close", action="append", default=[])
    ap.add_argument("--fail", action="store_true")
    ap.add_argument("--cwd", default=None)
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("lmp_args", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    lmp_args = a.lmp_args[1:] if a.lmp_args[:1] == ["--"] else a.lmp_args

    cmd = [os.path.join(REPO, "bin", "lmp"), "-log", "none"] + lmp_args
    if a.np > 0:
        cmd = ["mpirun", "--oversubscribe", "-np", str(a.np)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, cwd=a.cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=a.timeout)
    out = p.stdout
    sys.stdout.write(out)
    problems = []
    if a.fail and p.returncode == 0:
        problems.append("expected a non-zero exit, got 0")
    if not a.fail and p.returncode != 0:
        problems.append(f"exit code {p.returncode}")
    for rx in a.expect:
        if not re.search(rx, out, re.MULTILINE):
            problems.append(f"missing expected output /{rx}/")
    for rx in a.reject:
        if re.search(rx, out, re.MULTILINE):
            problems.append(f"unexpected output /{rx}/")
    for spec in a.count:
        n, rx = spec.split(":", 1)
        got = len(re.findall(rx, out, re.MULTILINE))
        if got != int(n):
            problems.append(f"/{rx}/ matched {got} lines, expected {n}")
    for name in a.same:
        lines = [ln for ln in out.splitlines() if ln.split()[:1] == [name]]
        if not lines:
            problems.append(f"no line starting with {name}")
        for ln in lines:
            vals = [float(v) for v in ln.split()[1:]]
            ref = vals[0]
            for v in vals[1:]:
                if abs(v - ref) > 1e-12 * max(abs(ref), abs(v), 1e-300):
                    problems.append(f"{name}: {v!r} differs from {ref!r}")
    for name in a.identical:
        lines = [ln.rstrip() for ln in out.splitlines() if ln.split()[:1] == [name]]
        if len(lines) < 2:
            problems.append(f"{name}: expected at least 2 lines, got {len(lines)}")
        elif len(set(lines)) != 1:
            problems.append(f"{name}: lines differ:\n    " + "\n    ".join(lines))
    for spec in a.close:
        name, tol = spec.rsplit(":", 1)
        rows = [[float(v) for v in ln.split()[1:]] for ln in out.splitlines() if ln.split()[:1] == [name]]
        if len(rows) < 2:
            problems.append(f"{name}: expected at least 2 lines, got {len(rows)}")
            continue
        worst = 0.0
        for row in rows[1:]:
            if len(row) != len(rows[0]):
                problems.append(f"{name}: {len(row)} values, expected {len(rows[0])}")
                continue
            for v, ref in zip(row, rows[0]):
                worst = max(worst, abs(v - ref) / max(abs(ref), abs(v), 1e-300))
        print(f"{name}: largest relative difference {worst:.3e} (tolerance {tol})")
        if worst > float(tol):
            problems.append(f"{name}: relative difference {worst:.3e} > {tol}")
    if problems:
        print("\nDECK CHECK FAILED:\n  " + "\n  ".join(problems))
        return 1
    print("\nDECK CHECK PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
