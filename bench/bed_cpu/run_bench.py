#!/usr/bin/env python3
"""CPU benchmark of issue #4: particle-steps/s of a settled bed of each shape on 1 and 2 MPI ranks,
against LAMMPS pair_style granular (hooke) spheres of the same count and volume in the same box.

  python3 bench/bed_cpu/run_bench.py [--shapes cube,sphenome,...] [--ranks 1,2] [--repeats 3]
                                     [--settle 30000] [--measure 2000] [--work DIR] [--reuse]
  build/venv/bin/python bench/bed_cpu/run_bench.py --plot-only     # the PNG (needs matplotlib)

Settles each bed once (in.settle_*; restart kept in --work), then times --measure steps of the settled
bed --repeats times per rank count (in.measure_*). Rate = atoms * steps / LAMMPS loop time; the table
gives mean and sample standard deviation over the repeats, the machine and its load. Writes
results/bed_cpu.csv, results/bed_cpu.md and results/bed_cpu.png.
"""
import argparse
import csv
import os
import platform
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
LMP = os.path.join(REPO, "bin", "lmp")
RADIUS = {  # bounding radius at 0.125 cm^3 (poly-shape SHAPE --volume 1.25e-7)
    "cube": 0.0043301270189221933, "ttet": 0.0042050144333848566, "biluna": 0.0048083350033930224,
    "sphenome": 0.0052705269063011307, "hexp": 0.008336861699178303, "crossp": 0.0084059152886253839,
    "sphere": 0.0031017524544970001}
LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", re.M)
KE = re.compile(r"^[ \t]+\d+[ \t]+\d+[ \t]+([0-9.eE+-]+)(?:[ \t]+\S+)*[ \t]*$", re.M)


def lmp(args, np_, cwd):
    cmd = [LMP, "-log", "none"] + args
    if np_ > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np_)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    p = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.stdout.write(p.stdout[-3000:])
        raise SystemExit(f"bench: {' '.join(cmd)} failed")
    return p.stdout


def loop_rate(out):
    m = LOOP.findall(out)[-1]
    t, steps, atoms = float(m[0]), int(m[2]), int(m[3])
    return atoms * steps / t, atoms


def plot(rows, ranks, res_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        names = list(dict.fromkeys(r["case"] for r in rows))
        for j, np_ in enumerate(ranks):
            sel = [next(r for r in rows if r["case"] == c and r["ranks"] == np_) for c in names]
            ax.bar([i + 0.4 * j for i in range(len(names))], [r["particle_steps_per_s"] for r in sel], 0.4,
                   yerr=[r["sd"] for r in sel], label=f"{np_} MPI rank(s)")
        ax.set_xticks([i + 0.2 for i in range(len(names))])
        ax.set_xticklabels(names, rotation=30)
        ax.set_ylabel("particle-steps / s")
        ax.set_yscale("log")
        ax.set_title("Settled bed, CPU")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(res_dir, "bed_cpu.png"), dpi=120)
    except ImportError:
        print("bench: matplotlib not available, no plot")


def plot_only(res_dir):
    with open(os.path.join(res_dir, "bed_cpu.csv")) as f:
        rows = [dict(r, ranks=int(r["ranks"]), particle_steps_per_s=float(r["particle_steps_per_s"]),
                     sd=float(r["sd"])) for r in csv.DictReader(f)]
    plot(rows, sorted({r["ranks"] for r in rows}), res_dir)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--shapes", default="cube,ttet,biluna,sphenome,hexp,crossp,sphere")
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--settle", type=int, default=30000)
    ap.add_argument("--measure", type=int, default=2000)
    ap.add_argument("--nx", type=int, default=7)
    ap.add_argument("--nz", type=int, default=41)
    ap.add_argument("--work", default=os.path.join(REPO, "build", "bench-bed-cpu"))
    ap.add_argument("--reuse", action="store_true", help="reuse settled restarts already in --work")
    ap.add_argument("--plot-only", action="store_true", help="redraw results/bed_cpu.png from the CSV")
    a = ap.parse_args()
    res_dir = os.path.join(HERE, "results")
    os.makedirs(res_dir, exist_ok=True)
    if a.plot_only:
        return plot_only(res_dir)
    os.makedirs(a.work, exist_ok=True)
    # Every bed: an nx*nx*nz lattice of pitch 2.05 R (R = the shape's bounding radius), so the count is
    # the same for all shapes; the spheres baseline fills the cube bed's box (same count, volume, box).
    # hexp and crossp beds are wider than the cube's (R is ~2x), hence lower.
    pitch = 2.05 * RADIUS["cube"]
    size = ["-var", "nx", str(a.nx), "-var", "nz", str(a.nz)]
    ranks = [int(r) for r in a.ranks.split(",")]
    rows = []
    cases = ["spheres_granular"] + [s for s in a.shapes.split(",") if s]
    for k, case in enumerate(cases, 1):
        rst = os.path.join(a.work, f"{case}.restart")
        t0 = time.time()
        if a.reuse and os.path.exists(rst):
            out = ""
        elif case == "spheres_granular":
            out = lmp(["-in", os.path.join(HERE, "in.settle_spheres"), "-var", "pitch", repr(pitch),
                       "-var", "settle", str(a.settle), "-var", "out", rst] + size, 1, a.work)
        else:
            r = RADIUS[case]
            out = lmp(["-in", os.path.join(HERE, "in.settle_polyhedra"), "-var", "shape", case,
                       "-var", "radius", repr(r), "-var", "settle", str(a.settle), "-var", "out", rst]
                      + size, 1, a.work)
        # kinetic energy on the last thermo line of the settle run (the line before "Loop time")
        ke = [m.group(1) for m in KE.finditer(out.split("Loop time")[0])] if "Loop time" in out else []
        print(f"[{k}/{len(cases)}] {case}: settled in {time.time() - t0:.0f} s" +
              (f", final KE {ke[-1]} J" if ke else " (restart reused)" if not out else ""), flush=True)
        for np_ in ranks:
            rates = []
            for _ in range(a.repeats):
                if case == "spheres_granular":
                    out = lmp(["-in", os.path.join(HERE, "in.measure_spheres"), "-var", "in", rst,
                               "-var", "measure", str(a.measure)], np_, a.work)
                else:
                    out = lmp(["-in", os.path.join(HERE, "in.measure_polyhedra"), "-var", "in", rst,
                               "-var", "radius", repr(RADIUS[case]), "-var", "measure", str(a.measure)],
                              np_, a.work)
                rate, atoms = loop_rate(out)
                rates.append(rate)
            mean = statistics.mean(rates)
            sd = statistics.stdev(rates) if len(rates) > 1 else 0.0
            rows.append({"case": case, "ranks": np_, "atoms": atoms, "steps": a.measure, "repeats": len(rates),
                         "particle_steps_per_s": mean, "sd": sd})
            print(f"    {np_} rank(s): {mean:.4g} +- {sd:.2g} particle-steps/s", flush=True)
    base = {r["ranks"]: r["particle_steps_per_s"] for r in rows if r["case"] == "spheres_granular"}
    for r in rows:
        r["cost_vs_spheres"] = base[r["ranks"]] / r["particle_steps_per_s"]
    with open(os.path.join(res_dir, "bed_cpu.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    cpu = "unknown"
    try:
        cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")][0]
    except (OSError, IndexError):
        pass
    with open(os.path.join(res_dir, "bed_cpu.md"), "w") as f:
        f.write(f"# Settled-bed throughput on CPU (issue #4)\n\nMachine: {cpu}, {os.cpu_count()} cores, "
                f"{platform.system()} {platform.release()}; load average before the run: "
                f"{os.getloadavg()[0]:.2f}. Beds of {a.nx}x{a.nx}x{a.nz} particles (0.125 cm^3, Table 1 "
                f"physics, dt 1e-5 s) settled {a.settle} steps, then {a.measure} steps timed "
                f"{a.repeats} times (mean +- sample sd). Lattice pitch 2.05 R per shape (same count; the spheres "
                "baseline in the cube bed's box). Cost = spheres' rate / this rate (target <= 5 for the "
                "near-isotropic shapes; hexp and crossp have ~7x the candidate pairs, SPEC 5).\n\n"
                "| case | ranks | atoms | particle-steps/s | sd | cost vs spheres |\n|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['case']} | {r['ranks']} | {r['atoms']} | {r['particle_steps_per_s']:.4g} | "
                    f"{r['sd']:.2g} | {r['cost_vs_spheres']:.2f} |\n")
    plot(rows, ranks, res_dir)
    print(f"bench: wrote {res_dir}/bed_cpu.md")


if __name__ == "__main__":
    main()
