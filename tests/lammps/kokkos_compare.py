#!/usr/bin/env python3
"""Run one deck twice, through the CPU styles and through the Kokkos (/kk) styles, and require the
same numbers (atom_style polyhedron/kk, fix nve/polyhedron/kk, ...: issue #6).

  kokkos_compare.py --out PREFIX [--ref "ARGS"] --kk "ARGS" [--np N] [--tag TAG]... [--file SUFFIX]...
                    [--rtol R] [--expect-kk REGEX]... -- <common lmp arguments>

Each run gets -var out PREFIX.ref / PREFIX.kk (the deck writes its files as ${out}SUFFIX) plus its own
ARGS (e.g. --kk "-k on t 2 -sf kk"). Compared: every stdout line starting with TAG (same count, same
non-numeric words, numbers within R relative: |a-b| <= R max(|a|,|b|)), and every line of the files
${out}SUFFIX of both runs. --expect-kk: regexes the Kokkos run's output must contain (e.g. the atom
style that `info system` reports). Prints the largest relative difference seen.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NUM = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def run(args, np_):
    cmd = [os.path.join(REPO, "bin", "lmp"), "-log", "none"] + args
    if np_ > 0:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np_)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1", OMP_PROC_BIND="false")
    print("+", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=900)
    return p.returncode, p.stdout


def compare_lines(what, a, b, rtol, problems, worst):
    if len(a) != len(b):
        problems.append(f"{what}: {len(a)} lines (CPU) vs {len(b)} (Kokkos)")
        return
    if not a:
        problems.append(f"{what}: nothing to compare")
    for la, lb in zip(a, b):
        wa, wb = la.split(), lb.split()
        if len(wa) != len(wb):
            problems.append(f"{what}: '{la}' vs '{lb}'")
            continue
        for x, y in zip(wa, wb):
            # key=value words: the same key, then the values as numbers
            if "=" in x and "=" in y and x.split("=", 1)[0] == y.split("=", 1)[0]:
                x, y = x.split("=", 1)[1], y.split("=", 1)[1]
            if NUM.match(x) and NUM.match(y):
                fx, fy = float(x), float(y)
                d = abs(fx - fy)
                scale = max(abs(fx), abs(fy))
                rel = d / scale if scale > 0 else 0.0
                worst[0] = max(worst[0], rel)
                if d > rtol * scale:
                    problems.append(f"{what}: {x} vs {y} (rel {rel:.3e}) in '{la}'")
            elif x != y:
                problems.append(f"{what}: '{x}' vs '{y}' in '{la}'")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--ref", default="")
    ap.add_argument("--kk", required=True)
    ap.add_argument("--np", type=int, default=0)
    ap.add_argument("--tag", action="append", default=[])
    ap.add_argument("--file", action="append", default=[])
    ap.add_argument("--rtol", type=float, default=1e-12)
    ap.add_argument("--expect-kk", action="append", default=[])
    ap.add_argument("lmp_args", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    common = a.lmp_args[1:] if a.lmp_args[:1] == ["--"] else a.lmp_args
    problems = []
    outs = {}
    for side, extra in (("ref", a.ref), ("kk", a.kk)):
        rc, out = run(common + ["-var", "out", f"{a.out}.{side}"] + shlex.split(extra), a.np)
        sys.stdout.write(out)
        if rc != 0:
            problems.append(f"{side} run: exit code {rc}")
        outs[side] = out
    for rx in a.expect_kk:
        if not re.search(rx, outs["kk"], re.MULTILINE):
            problems.append(f"Kokkos run: missing expected output /{rx}/")
    worst = [0.0]
    for tag in a.tag:
        sel = {s: [l.strip() for l in outs[s].splitlines() if l.startswith(tag + " ")] for s in outs}
        compare_lines(tag, sel["ref"], sel["kk"], a.rtol, problems, worst)
    for suf in a.file:
        try:
            la = open(f"{a.out}.ref{suf}").read().splitlines()
            lb = open(f"{a.out}.kk{suf}").read().splitlines()
        except OSError as e:
            problems.append(f"file {suf}: {e}")
            continue
        compare_lines(f"file {suf}", la, lb, a.rtol, problems, worst)
    print(f"KOKKOS_COMPARE max relative difference {worst[0]:.3e} (tolerance {a.rtol:g})")
    if problems:
        print("FAILED:\n  " + "\n  ".join(problems[:30]))
        sys.exit(1)
    print("KOKKOS_COMPARE OK")


if __name__ == "__main__":
    main()
