#!/usr/bin/env python3
"""Speed vs error (log-log) of the narrow-phase routes, from results/cgal.csv and results/narrow_phase.csv.

Usage: python3 bench/narrow_phase/plot.py [RESULTS_DIR] [OUT.png]
One point per shape pair and route: x = time per pair (µs), y = max relative V error against EPECK
(EPECK itself is the reference and has no error: it is drawn at y = 1e-17 for its timing). "kernel" is
overlap_shape from scratch; "kernel, warm cache" the same pairs after a settled-bed step through the warm
caches of pair_style polyhedron/volume (convex pairs; the same bits as the cold kernel, so its error).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    res = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "results")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(res, "speed_vs_error.png")
    with open(os.path.join(res, "cgal.csv")) as f:
        cg = {(r["shape_a"], r["shape_b"]): r for r in csv.DictReader(f)}
    kern, warm = {}, {}
    npath = os.path.join(res, "narrow_phase.csv")
    if os.path.exists(npath):
        with open(npath) as f:
            for r in csv.DictReader(f):
                key = (r["shape_a"], r["shape_b"])
                kern[key] = float(r["full_ns_median"]) * 1e-3
                if float(r.get("warm_ns_median") or 0.0) > 0.0:
                    warm[key] = float(r["warm_ns_median"]) * 1e-3
    fig, ax = plt.subplots(figsize=(6, 4.5))
    floor = 1e-17
    pts = {"kernel": ([], []), "kernel, warm cache": ([], []), "EPICK": ([], []), "EPECK": ([], []),
           "exact (Mpzf)": ([], [])}
    for key, r in cg.items():
        if key in kern:
            pts["kernel"][0].append(kern[key])
            pts["kernel"][1].append(max(float(r["kernel_v_err_max"]), floor))
        if key in warm:
            pts["kernel, warm cache"][0].append(warm[key])
            pts["kernel, warm cache"][1].append(max(float(r["kernel_v_err_max"]), floor))
        pts["EPICK"][0].append(float(r["epick_us"]))
        pts["EPICK"][1].append(max(float(r["epick_v_err_max"]), floor))
        pts["EPECK"][0].append(float(r["epeck_us"]))
        pts["EPECK"][1].append(floor)
        pts["exact (Mpzf)"][0].append(float(r["exact_us"]))
        pts["exact (Mpzf)"][1].append(floor)
    for (name, (x, y)), m in zip(pts.items(), "ovsD^"):
        if x:
            ax.scatter(x, y, label=name, marker=m, s=18)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("time per pair (µs, one core)")
    ax.set_ylabel("max relative V error vs EPECK")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
