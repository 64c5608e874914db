#!/usr/bin/env python3
"""Merges several runs of bench_narrow_phase into one table.

Usage: python3 bench/narrow_phase/merge_runs.py OUT_DIR RUN_DIR [RUN_DIR ...]

Each RUN_DIR holds a narrow_phase.csv of one bench_narrow_phase run (same shapes, pairs and seeds). On
the shared development VM a slow spell of a few seconds (frequency, a neighbour on the core) covers a
whole shape pair of one run, so one run's medians can be 1.5x off: each cell of the merged table is the
median over the runs of the run medians, with the smallest and largest run median as its range.
Writes OUT_DIR/narrow_phase.csv (the columns of one run, *_median/_min/_max as just said, plus `runs`)
and OUT_DIR/narrow_phase.md.
"""
import csv
import os
import statistics
import sys

VARIANTS = [("full", "full"), ("volume", "volume-only"), ("rejected", "rejected"), ("cached", "rejected, cached"),
            ("cold", "step, cold"), ("warm", "step, warm")]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, runs = sys.argv[1], sys.argv[2:]
    tables = []
    for d in runs:
        with open(os.path.join(d, "narrow_phase.csv")) as f:
            tables.append(list(csv.DictReader(f)))
    n = len(tables[0])
    if any(len(t) != n for t in tables):
        sys.exit("merge_runs: the runs cover different shape pairs")
    fields = list(tables[0][0].keys()) + ["runs"]
    rows = []
    for i in range(n):
        r = dict(tables[0][i])
        for t in tables[1:]:
            if (t[i]["shape_a"], t[i]["shape_b"], t[i]["touching_frac"]) != (r["shape_a"], r["shape_b"], r["touching_frac"]):
                sys.exit("merge_runs: the runs differ in shapes or poses (row %d)" % i)
        for v, _ in VARIANTS:
            meds = [float(t[i][v + "_ns_median"]) for t in tables]
            r[v + "_ns_median"] = "%.1f" % statistics.median(meds)
            r[v + "_ns_min"] = "%.1f" % min(meds)
            r[v + "_ns_max"] = "%.1f" % max(meds)
        r["runs"] = str(len(tables))
        rows.append(r)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "narrow_phase.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    head = "| A | B | touching | " + " | ".join("%s ns (range)" % label for _, label in VARIANTS) + " |"
    lines = [head, "|" + "---|" * (3 + len(VARIANTS))]
    for r in rows:
        cells = []
        for v, _ in VARIANTS:
            if float(r[v + "_ns_median"]) == 0.0:
                cells.append("-")  # not measured for this pair (compound or sphere)
            else:
                cells.append("%.0f (%.0f-%.0f)" % tuple(float(r[v + k]) for k in ("_ns_median", "_ns_min", "_ns_max")))
        lines.append("| %s | %s | %.3f | %s |" % (r["shape_a"], r["shape_b"], float(r["touching_frac"]), " | ".join(cells)))
    with open(os.path.join(runs[0], "narrow_phase.md")) as f:
        intro = f.read().split("\n| A |")[0].rstrip()
    with open(os.path.join(out, "narrow_phase.md"), "w") as f:
        f.write(intro + "\n\nMerged from %d runs (bench/narrow_phase/merge_runs.py): each cell is the median over the "
                "runs of the run medians, the range the smallest and largest run median.\n\n" % len(tables))
        f.write("\n".join(lines) + "\n")
    print("merge_runs: %d runs -> %s/narrow_phase.{csv,md}" % (len(tables), out))


if __name__ == "__main__":
    main()
