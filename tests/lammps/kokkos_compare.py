#!/usr/bin/env python3
"""Run one deck twice, through the CPU styles and through the Kokkos (/kk) styles, and require the
same numbers (atom_style polyhedron/kk, fix nve/polyhedron/kk, ...: issue #6).

  kokkos_compare.py --out PREFIX [--ref "ARGS"] --kk "ARGS" [--np N] [--tag TAG]... [--file SUFFIX]...
                    [--rtol R] [--groups SPEC] [--expect-kk REGEX]... -- <common lmp arguments>

Each run gets -var out PREFIX.ref / PREFIX.kk (the deck writes its files as ${out}SUFFIX) plus its own
ARGS (e.g. --kk "-k on t 2 -sf kk"). Compared: every stdout line starting with TAG (same count, same
non-numeric words, numbers within R relative: |a-b| <= R max(|a|,|b|)), and every line of the files
${out}SUFFIX of both runs. --expect-kk: regexes the Kokkos run's output must contain (e.g. the atom
style that `info system` reports). Prints the largest relative difference seen.

--groups SPEC: the numbers of each TAG line are components of vectors, compared against the vector's
magnitude: |a_k - b_k| <= R max(|a|, |b|) over the group (e.g. "4*(3,3,4,3)": x, v, quat, angmom of
four atoms; numbers after the spec are groups of one). A component that is ~1e-17 of its vector (vz of
a particle at rest on a wall, a quaternion component that is zero by symmetry) carries only the
rounding of the other components; per component, FMA on a GPU alone makes it differ by O(1).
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


def parse_groups(spec):
    """'4*(3,3,4,3),1' -> [3, 3, 4, 3, 3, 3, 4, 3, 3, 3, 4, 3, 3, 3, 4, 3, 1]"""
    out = []
    for m in re.finditer(r"(\d+)\*\(([\d,]+)\)|(\d+)", spec or ""):
        if m.group(1):
            out += int(m.group(1)) * [int(k) for k in m.group(2).split(",")]
        else:
            out.append(int(m.group(3)))
    return out


def group_scales(vals, groups):
    """Per number: the larger magnitude of its group in either run (groups of one past the spec)."""
    scales, k = [], 0
    for g in groups + [1] * len(vals):
        if k >= len(vals):
            break
        chunk = vals[k:k + g]
        norm = max(sum(x * x for x in side) ** 0.5 for side in zip(*chunk))
        scales += [norm] * len(chunk)
        k += g
    return scales


def compare_lines(what, a, b, rtol, problems, worst, groups=None):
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
        pairs = []
        for x, y in zip(wa, wb):
            # key=value words: the same key, then the values as numbers
            if "=" in x and "=" in y and x.split("=", 1)[0] == y.split("=", 1)[0]:
                x, y = x.split("=", 1)[1], y.split("=", 1)[1]
            pairs.append((x, y))
        nums = [(float(x), float(y)) for x, y in pairs if NUM.match(x) and NUM.match(y)]
        scales = iter(group_scales(nums, groups) if groups else [max(abs(fx), abs(fy)) for fx, fy in nums])
        for x, y in pairs:
            if NUM.match(x) and NUM.match(y):
                fx, fy = float(x), float(y)
                d = abs(fx - fy)
                scale = next(scales)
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
    ap.add_argument("--groups", default="")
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
        compare_lines(tag, sel["ref"], sel["kk"], a.rtol, problems, worst, parse_groups(a.groups))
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
