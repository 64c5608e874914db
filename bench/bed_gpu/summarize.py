#!/usr/bin/env python3
"""Table and plot of the GPU bed benchmark (issue #6) from the logs run_gpu_bench.sh wrote.

Reads every bench-summary.txt under the given log folders (bench/gpu_logs/<session>/callN/bed-*/),
one row per (card, shape, atom count), the most settled bed (lowest KE; first call in folder order on
a tie): the 3 measure runs'
particle-steps/s (mean, sample sd), the settle steps before them, the kinetic energy per particle
after them, the Pair share of the time. Spheres rows (pair gran/hooke/history/kk, same box) are the
baseline: each polyhedral row gets its cost factor against the spheres row of the same card and the
nearest atom count (within 30 %). Writes results/bed_gpu.{csv,md,png}.

  build/venv/bin/python bench/bed_gpu/summarize.py bench/gpu_logs/20261214-h200-session6 \
      bench/gpu_logs/20261213-h100-session5
"""
import argparse
import csv
import glob
import os
import re
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MEASURE = re.compile(r"^measure (\w+): (\d+) atoms (\d+) steps loop (\S+) s -> (\S+) particle-steps/s")
SHARE = re.compile(r"^measure (\w+): (Pair|Comm|Modify) +\|.*\| +([\d.]+)$")
STATE = re.compile(r"^measure (\w+): BED_STATE atoms (\d+) ke_per_particle (\S+) J")
SPHERE_KE = re.compile(r"^SPHERES_SETTLED ke_per_particle (\S+) J")
SETTLE = re.compile(r"^settle (\w+): Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms")
RESUMED = re.compile(r"^settle (\w+): resumed from")
LOOP = re.compile(r"^Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms")


def sphere_settle_steps(folder, atoms):
    for log in glob.glob(os.path.join(folder, "bed-spheres-*.txt")):
        with open(log) as f:
            for line in f:
                m = LOOP.match(line)
                if m and int(m.group(2)) == atoms:
                    return int(m.group(1))    # the first loop of the deck is the settle run
    return None


def parse(folder, card):
    rows, cur = [], None
    pending_ke = None
    settle = {}
    with open(os.path.join(folder, "bench-summary.txt")) as f:
        for line in f:
            line = line.rstrip()
            if m := SPHERE_KE.match(line):
                pending_ke = float(m.group(1))
            elif m := RESUMED.match(line):
                settle[m.group(1)] = "resumed"
            elif m := SETTLE.match(line):
                # a resumed bed (RESUME=1): the steps of this call only; earlier calls' logs have the rest
                prev = settle.get(m.group(1))
                settle[m.group(1)] = f"{m.group(2)} more (resumed)" if prev == "resumed" else int(m.group(2))
            elif m := MEASURE.match(line):
                shape, atoms = m.group(1), int(m.group(2))
                if cur is None or cur["shape"] != shape or cur["atoms"] != atoms:
                    cur = {"shape": shape, "atoms": atoms, "steps": int(m.group(3)), "rates": [],
                           "card": card, "log": os.path.relpath(folder, os.path.dirname(os.path.dirname(HERE)))}
                    if shape == "spheres":
                        cur["ke"], pending_ke = pending_ke, None
                        cur["settle"] = sphere_settle_steps(folder, atoms)
                    else:
                        cur["settle"] = settle.get(shape)
                    rows.append(cur)
                cur["rates"].append(float(m.group(5)))
            elif (m := SHARE.match(line)) and cur is not None and m.group(1) == cur["shape"]:
                cur[m.group(2).lower()] = float(m.group(3))
            elif (m := STATE.match(line)) and cur is not None and m.group(1) == cur["shape"]:
                cur["ke"] = float(m.group(3))
    return [r for r in rows if len(r["rates"]) >= 2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sessions", nargs="+", help="bench/gpu_logs/<session> folders")
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    a = ap.parse_args()
    rows = []
    for s in a.sessions:
        card = "?"
        for mfile in glob.glob(os.path.join(s, "**", "bench-machine.txt"), recursive=True):
            card = open(mfile).read().split(",")[0].strip() or card
            break
        for summ in sorted(glob.glob(os.path.join(s, "**", "bench-summary.txt"), recursive=True)):
            rows += parse(os.path.dirname(summ), card)
    if not rows:
        sys.exit("summarize: no measure lines found")
    # one row per (card, shape, atoms): the most settled bed (lowest KE per particle: a bed resumed
    # in a later call, RESUME=1), the first call in folder order on a tie
    best = {}
    for r in rows:
        k = (r["card"], r["shape"], r["atoms"])
        ke = r.get("ke") if r.get("ke") is not None else float("inf")
        if k not in best or ke < best[k][0]:
            best[k] = (ke, r)
    uniq = [v[1] for v in best.values()]
    spheres = [r for r in uniq if r["shape"] == "spheres"]
    for r in uniq:
        r["mean"] = statistics.mean(r["rates"])
        r["sd"] = statistics.stdev(r["rates"]) if len(r["rates"]) > 1 else 0.0
    for r in uniq:
        # a baseline from the same card and of about the same size (within 30 %) only
        same = [s for s in spheres if s["card"] == r["card"] and abs(s["atoms"] / r["atoms"] - 1) < 0.3]
        if r["shape"] != "spheres" and same:
            base = min(same, key=lambda s: abs(s["atoms"] / r["atoms"] - 1))
            r["cost"] = base["mean"] / r["mean"]
            r["base_atoms"] = base["atoms"]
    uniq.sort(key=lambda r: (r["card"], r["shape"] != "spheres", r["shape"], r["atoms"]))
    os.makedirs(a.out, exist_ok=True)
    cols = ["shape", "atoms", "settle", "steps", "mean", "sd", "ke", "pair", "comm", "modify", "cost",
            "base_atoms", "card", "log"]
    with open(os.path.join(a.out, "bed_gpu.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in uniq:
            w.writerow([r.get(c, "") for c in cols])
    cards = sorted({r["card"] for r in uniq})
    with open(os.path.join(a.out, "bed_gpu.md"), "w") as f:
        f.write("# Bed throughput on one GPU (issue #6)\n\n")
        f.write(f"Card: {', '.join(cards)}. `-k on g 1 -sf kk -pk kokkos neigh half newton off`, one rank. "
                "Polyhedra: bench/bed_cpu/in.settle_polyhedra + in.measure_polyhedra (lattice release, settle, "
                "then 3 measure runs from the restart); spheres: bench/bed_gpu/in.spheres_kk (gran/hooke/history/kk, "
                "same box and count plus a frozen floor layer). Rate = atoms x steps / loop time; mean (sample sd) "
                "of the 3 runs. KE = kinetic energy per particle after the runs (at rest: < 1e-6 J; 1e-4 J: "
                "still falling). Cost = spheres' rate / this rate at the nearest spheres count on the same card "
                "(none within 30 % of the count: blank). "
                "Rows of different cards (and sessions: the kernel changed between them, see the logs' README) "
                "do not compare. Generated by "
                "bench/bed_gpu/summarize.py from the logs named in the last column.\n\n")
        f.write("| card | shape | atoms | settle steps | measure steps | particle-steps/s | sd | KE/particle (J) | "
                "Pair % | Comm % | Modify % | cost vs spheres | log |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in uniq:
            cost = (f"{r['cost']:.2f} (spheres {r['base_atoms']})" if "cost" in r
                    else "1 (baseline)" if r["shape"] == "spheres" else "no spheres run")
            ke = f"{r['ke']:.1e}" if r.get("ke") is not None else ""
            f.write(f"| {r['card']} | {r['shape']} | {r['atoms']} | {r.get('settle') or ''} | {r['steps']} | {r['mean']:.3e} | "
                    f"{r['sd']:.1e} | {ke} | {r.get('pair', '')} | {r.get('comm', '')} | {r.get('modify', '')} | "
                    f"{cost} | {r['log']} |\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        shapes = sorted({r["shape"] for r in uniq})
        colour = {sh: f"C{k}" for k, sh in enumerate(shapes)}    # one colour per shape, a marker per card
        for card, shape in sorted({(r["card"], r["shape"]) for r in uniq}):
            pts = sorted((r["atoms"], r["mean"], r["sd"], (r.get("ke") or 0) > 1e-5) for r in uniq
                         if r["shape"] == shape and r["card"] == card)
            short = card.replace("NVIDIA ", "").split(" ")[0]
            ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts],
                        marker="o" if "H100" in card else "s", ls="-" if "H100" in card else "--",
                        capsize=3, color=colour[shape], label=f"{shape} ({short})")
            for p in pts:
                if p[3]:
                    ax.annotate("not at rest", (p[0], p[1]), textcoords="offset points", xytext=(4, -10), fontsize=7)
        ax.axhline(3e8, color="grey", ls="--", lw=0.8)
        ax.text(1.1e4, 3.3e8, "issue #6 target, 1e5 cubes", fontsize=7, color="grey")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("particles")
        ax.set_ylabel("particle-steps / s")
        ax.set_title(f"Beds on one GPU ({', '.join(cards)})", fontsize=9)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "bed_gpu.png"), dpi=120)
    except ImportError:
        print("summarize: matplotlib not available, no plot")
    print(open(os.path.join(a.out, "bed_gpu.md")).read())


if __name__ == "__main__":
    main()
