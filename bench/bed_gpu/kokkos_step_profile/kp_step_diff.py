#!/usr/bin/env python3
"""Per-step cost of each Kokkos operation, from two kp_step_profile.so tables of runs that differ only
in their number of steps (same deck, same restart): the setup, read_restart and the first
neighbour build cancel in the difference.

    kp_step_diff.py SHORT.tsv LONG.tsv STEPS_SHORT STEPS_LONG [--top 30] [--markdown]

Prints, per operation, calls and microseconds per step (and bytes per step for copies), sorted by
time, then the wall time per step and the share outside every recorded Kokkos operation (host code,
MPI, fences and, on CUDA without CUDA_LAUNCH_BLOCKING=1, the kernels' own run time).
"""
import argparse
import csv


def read(path):
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f, delimiter="\t"):
            rows[(r["kind"], r["name"])] = (int(r["count"]), float(r["seconds"]), float(r["bytes"]))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("short")
    ap.add_argument("long")
    ap.add_argument("steps_short", type=int)
    ap.add_argument("steps_long", type=int)
    ap.add_argument("--top", type=int, default=30)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    s, l = read(a.short), read(a.long)
    n = a.steps_long - a.steps_short
    if n <= 0:
        raise SystemExit("kp_step_diff: STEPS_LONG must exceed STEPS_SHORT")
    rows = []
    for key in set(s) | set(l):
        c0, t0, b0 = s.get(key, (0, 0.0, 0.0))
        c1, t1, b1 = l.get(key, (0, 0.0, 0.0))
        rows.append((key, (c1 - c0) / n, (t1 - t0) / n * 1e6, (b1 - b0) / n))
    wall = next(r for r in rows if r[0][0] == "wall")
    ops = [r for r in rows if r[0][0] != "wall" and (abs(r[1]) > 1e-9 or abs(r[2]) > 1e-3)]
    ops.sort(key=lambda r: -r[2])
    timed = sum(r[2] for r in ops if r[0][0] != "sync")
    if a.markdown:
        print("| kind | operation | calls/step | us/step | bytes/step |")
        print("|---|---|---|---|---|")
    for (kind, name), calls, us, nbytes in ops[: a.top]:
        name = name if len(name) < 110 else name[:107] + "..."
        if a.markdown:
            print(f"| {kind} | `{name}` | {calls:.2f} | {us:.1f} | {nbytes:.3g} |")
        else:
            print(f"{kind:7s} {calls:7.2f}/step {us:9.1f} us/step {nbytes:10.3g} B/step  {name}")
    rest = len(ops) - a.top
    if rest > 0:
        print(f"({rest} more operations, {sum(r[2] for r in ops[a.top:]):.1f} us/step in all)")
    print(f"wall per step {wall[2]:.1f} us; in recorded Kokkos operations {timed:.1f} us "
          f"({100 * timed / wall[2]:.0f} %); outside them {wall[2] - timed:.1f} us")


if __name__ == "__main__":
    main()
