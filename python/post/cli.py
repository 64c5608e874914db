"""poly-post: post-processing of POLYHEDRON runs (python -m post COMMAND ..., or bin/poly-post).

Exit codes: 0 done, 1 bad input (missing file or column, unreadable format: the message names the
file and the column), 2 bad command line (argparse).
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

from . import __version__
from .io import PostError, count_atoms

PROG = "poly-post"


# ---------------------------------------------------------------------------------------------------
# output helpers

def _clean(o):
    if isinstance(o, dict):
        return {str(k): _clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_clean(v) for v in o]
    if isinstance(o, np.ndarray):
        return _clean(o.tolist())
    if isinstance(o, (np.floating, float)):
        v = float(o)
        return v if math.isfinite(v) else None
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, np.bool_):
        return bool(o)
    return o


def _prefix(args, default_stem):
    if args.out:
        pre = args.out
    else:
        stem = args.shape or default_stem
        pre = os.path.join(args.outdir, stem)
    d = os.path.dirname(pre)
    if d:
        os.makedirs(d, exist_ok=True)
    return pre


def _stem(path):
    b = os.path.basename(path)
    return b.split(".")[0] or b


def _write_json(path, d):
    with open(path, "w") as fh:
        json.dump(_clean(d), fh, indent=1, sort_keys=False)
        fh.write("\n")


def _write_csv(path, header, cols):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for row in zip(*cols):
            w.writerow(["" if (v is None or (isinstance(v, float) and not math.isfinite(v)))
                        else ("%.10g" % v if isinstance(v, float) else v) for v in row])


def _done(args, files, summary):
    if not args.quiet:
        print("%s %s: %s" % (PROG, args.command, summary))
        for f in files:
            print("  wrote %s" % f)


def _colmap(items):
    out = {}
    for it in items or []:
        if "=" not in it:
            raise PostError("--col expects QUANTITY=NAME, got '%s'" % it)
        k, v = it.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _num_or_col(v):
    try:
        return float(v), None
    except (TypeError, ValueError):
        return None, v


# ---------------------------------------------------------------------------------------------------
# commands

def _series_args(p):
    p.add_argument("input", help="fix ave/time file (mode scalar) or LAMMPS log")
    p.add_argument("--qtop", help="column of Q_top, the heat flow into the bed through the hot (top) "
                   "boundary, e.g. f_heat[2] (default: v_qtop/qtop if present)")
    p.add_argument("--qbot", help="column of Q_bot (bottom boundary), e.g. f_heat[1]")
    p.add_argument("--time", dest="time_col", help="column holding the time (e.g. Time of thermo)")
    p.add_argument("--dt", type=float, help="seconds per step: time = step * DT (frozen: DT_TH/every)")
    p.add_argument("--t0", type=float, default=0.0, help="time at which heating starts (default 0)")
    p.add_argument("--format", default="auto", choices=("auto", "avetime", "log"))
    p.add_argument("--tol", type=float, default=0.01, help="relaxation criterion (default 0.01)")


def cmd_etc(args):
    from . import heat, plots
    yt, ytc = _num_or_col(args.ytop)
    yb, ybc = _num_or_col(args.ybot)
    if (args.ytop is None) != (args.ybot is None):
        raise PostError("--ytop and --ybot go together (the two groups' mean centroid heights)")
    s = heat.load_series(args.input, args.qtop, args.qbot, args.time_col, args.dt, args.t0, args.format,
                         extra=[c for c in (ytc, ybc) if c], quiet=args.quiet)
    ytop = s.extra[ytc] if ytc else yt
    ybot = s.extra[ybc] if ybc else yb
    res = heat.etc(s, H=args.height, A=args.area, dT=args.dT, tol=args.tol, ytop=ytop, ybot=ybot,
                   alpha=args.alpha, window=args.window)
    res = dict(command="etc", shape=args.shape, **res)
    pre = _prefix(args, _stem(args.input))
    jf, cf, pf = pre + "_etc.json", pre + "_etc.csv", pre + "_etc.png"
    _write_json(jf, res)
    lam = 0.5 * (s.q_top - s.q_bot) * args.height / (args.area * args.dT)
    _write_csv(cf, ["time", "Q_top", "Q_bot", "Q_top_plus_Q_bot", "lambda_eff_t"],
               [s.t, s.q_top, s.q_bot, s.q_top + s.q_bot, lam])
    plots.heat_flows(pf, s, res, "%s: ETC" % (args.shape or _stem(args.input)))
    if not res["steady"]:
        sys.stderr.write("%s etc: warning: %s never meets |Q_top + Q_bot| <= %g Q_top to the end; "
                         "lambda_eff from the last %d samples (steady = false)\n"
                         % (PROG, args.input, args.tol, res["n_window"]))
    msg = "lambda_eff = %.6g W/m/K (Q_top %.6g, Q_bot %.6g, window %g..%g s, %s)" % (
        res["lambda_eff"], res["Q_top"], res["Q_bot"], res["window"][0], res["window"][1],
        "steady" if res["steady"] else "NOT steady")
    if "lambda_eff_dyprime" in res:
        msg += "; with dy' = %.6g: %.6g" % (res["dy_prime"], res["lambda_eff_dyprime"])
    _done(args, [jf, cf, pf], msg)
    return 0


def cmd_relaxation(args):
    from . import heat, plots
    s = heat.load_series(args.input, args.qtop, args.qbot, args.time_col, args.dt, args.t0, args.format,
                         quiet=args.quiet)
    res = heat.relaxation(s, tol=args.tol, fit=not args.no_fit, fit_hi=args.fit_hi, fit_lo=args.fit_lo)
    res = dict(command="relaxation", shape=args.shape, **res)
    pre = _prefix(args, _stem(args.input))
    jf, cf, pf = pre + "_relaxation.json", pre + "_relaxation.csv", pre + "_relaxation.png"
    _write_json(jf, res)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.abs(s.q_top + s.q_bot) / s.q_top
    _write_csv(cf, ["time", "Q_top", "Q_bot", "imbalance_ratio"], [s.t, s.q_top, s.q_bot, ratio])
    plots.relaxation(pf, s, res, "%s: relaxation" % (args.shape or _stem(args.input)))
    if res["relaxed"]:
        msg = "t_relax = %.6g s, run to %.6g s (%.3g t_relax: %s)" % (
            res["t_relax"], res["t_end"], res["t_end_over_t_relax"] or float("inf"),
            ">= 1.5 t_relax" if res["continued_1p5"] else "SHORTER than 1.5 t_relax")
    else:
        msg = "not relaxed: the criterion fails at the last sample (t = %.6g s)" % res["t_end"]
    if res["tau1"] is not None:
        msg += "; tau1 = %.6g s (fit of %d samples, r2 %.4f)" % (res["tau1"], res["tau1_fit"]["n"],
                                                                res["tau1_fit"]["r2"])
    _done(args, [jf, cf, pf], msg)
    return 0


def cmd_profiles(args):
    from . import plots, profiles
    res = profiles.analyse(args.input, step=args.step, average_from=args.average_from,
                           bounds=args.bounds, zrange=args.zrange, compute_id=args.compute,
                           overrides=_colmap(args.col), quiet=args.quiet, delta=args.delta)
    res = dict(command="profiles", shape=args.shape, **res)
    pre = _prefix(args, _stem(args.input))
    jf, cf, pf = pre + "_profiles.json", pre + "_profiles.csv", pre + "_profiles.png"
    _write_json(jf, res)
    hdr, cols = ["z", "z_lo", "z_hi", "svf", "T"], [res["z"], res["z_lo"], res["z_hi"], res["svf"], res["T"]]
    for q in ("area", "ncontacts", "nparticles"):
        if q in res:
            hdr.append(q)
            cols.append(res[q])
    _write_csv(cf, hdr, cols)
    plots.profiles(pf, res, "%s: profiles (step %s)" % (args.shape or _stem(args.input),
                                                       ",".join(str(x) for x in res["steps"][-1:])))
    _done(args, [jf, cf, pf], "%d slices, solid fraction %.6g over z %g..%g, mean T %s (step%s %s)" % (
        res["n_slices"], res["solid_fraction"], res["zrange"][0], res["zrange"][1],
        "%.6g" % res["T_mean"] if res["T_mean"] is not None else "-",
        "s" if len(res["steps"]) > 1 else "",
        res["steps"][0] if len(res["steps"]) == 1 else "%d..%d" % (res["steps"][0], res["steps"][-1])))
    return 0


def cmd_contacts(args):
    from . import contacts, plots
    natoms = args.natoms
    if args.natoms_from:
        if natoms is not None:
            raise PostError("give --natoms or --natoms-from, not both")
        natoms = count_atoms(args.natoms_from)
    res = contacts.analyse(args.input, natoms=natoms, step=args.step, rattler=args.rattler,
                           theta_bin=args.theta_bin, dz=args.dz, zrange=args.zrange,
                           compute_id=args.compute, overrides=_colmap(args.col), quiet=args.quiet)
    res = dict(command="contacts", shape=args.shape, **res)
    pre = _prefix(args, _stem(args.input))
    jf, pf = pre + "_contacts.json", pre + "_contacts.png"
    files = [jf]
    _write_json(jf, res)
    if "theta_hist" in res:
        h = res["theta_hist"]
        tf = pre + "_contacts_theta.csv"
        _write_csv(tf, ["theta_lo", "theta_hi", "count", "density_per_deg"],
                   [h["edges"][:-1], h["edges"][1:], h["counts"], h["density_per_deg"]])
        files.append(tf)
    if "area_vs_height" in res:
        h = res["area_vs_height"]
        af = pre + "_contacts_height.csv"
        _write_csv(af, ["z_lo", "z_hi", "count", "mean_area"], [h["z_lo"], h["z_hi"], h["count"], h["mean_area"]])
        files.append(af)
    plots.contacts(pf, res, "%s: contacts (step %d)" % (args.shape or _stem(args.input), res["step"]))
    files.append(pf)
    for sk in res["skipped"]:
        sys.stderr.write("%s contacts: note: skipped %s\n" % (PROG, sk))
    z = "Z = %.6g" % res["Z"] if res["Z"] is not None else "Z = ? (no --natoms)"
    _done(args, files, "%d contacts, mean area %s, isotropy %s, %s, Z w/o rattlers = %.6g (step %d)" % (
        res["n_contacts"], "%.6g" % res["mean_contact_area"] if res["mean_contact_area"] is not None else "-",
        "%.6g" % res["isotropy"] if res["isotropy"] is not None else "-", z, res["Z_no_rattlers"], res["step"]))
    return 0


def cmd_table(args):
    from . import plots, table
    rows = table.build(args.inputs)
    pre = args.out or os.path.join(args.outdir, "table")
    d = os.path.dirname(pre)
    if d:
        os.makedirs(d, exist_ok=True)
    cf, mf, jf, pf = pre + ".csv", pre + ".md", pre + ".json", pre + "_etc.png"
    table.write_csv(rows, cf)
    md = table.markdown(rows)
    with open(mf, "w") as fh:
        fh.write(md)
    _write_json(jf, {"command": "table", "rows": rows})
    plots.table(pf, rows)
    if not args.quiet:
        sys.stdout.write(md)
    _done(args, [cf, mf, jf, pf], "%d shape%s" % (len(rows), "" if len(rows) == 1 else "s"))
    return 0


# ---------------------------------------------------------------------------------------------------

def parser():
    p = argparse.ArgumentParser(prog=PROG, description="Post-processing of POLYHEDRON runs (SPEC §1.5, §5).")
    p.add_argument("--version", action="version", version="%(prog)s " + __version__)
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    def common(sp):
        sp.add_argument("--shape", help="shape name recorded in the JSON (for table) and default file prefix")
        sp.add_argument("--out", help="output prefix (default OUTDIR/SHAPE or OUTDIR/<input stem>)")
        sp.add_argument("--outdir", default=".", help="output folder (default .)")
        sp.add_argument("-q", "--quiet", action="store_true", help="no progress or summary lines")

    e = sub.add_parser("etc", help="effective thermal conductivity (eq. 9) from heat flows")
    _series_args(e)
    e.add_argument("--height", type=float, default=0.30, help="bed height H (m, default 0.30)")
    e.add_argument("--area", type=float, default=0.0625, help="bed cross section A (m^2, default 0.0625)")
    e.add_argument("--dT", type=float, default=100.0, metavar="DELTA_T", help="temperature difference (K, default 100)")
    e.add_argument("--ytop", help="top group's mean centroid height: a number or a column name")
    e.add_argument("--ybot", help="bottom group's mean centroid height: a number or a column name")
    e.add_argument("--alpha", type=float, help="alpha of the run: also report lambda_eff/alpha")
    e.add_argument("--window", type=float, default=0.1,
                   help="when never steady: average the last WINDOW fraction of samples (default 0.1)")
    common(e)
    e.set_defaults(func=cmd_etc)

    r = sub.add_parser("relaxation", help="relaxation time (SPEC §5 criterion) and tau1 fit")
    _series_args(r)
    r.add_argument("--no-fit", action="store_true", help="skip the tau1 fit")
    r.add_argument("--fit-hi", type=float, default=0.2,
                   help="fit the tail after the imbalance last exceeds FIT_HI * Q_top (default 0.2)")
    r.add_argument("--fit-lo", type=float, default=1e-6,
                   help="ignore samples with imbalance < FIT_LO * Q_top (default 1e-6)")
    common(r)
    r.set_defaults(func=cmd_relaxation)

    pr = sub.add_parser("profiles", help="temperature and solid fraction per slice")
    pr.add_argument("input", help="fix ave/time mode vector file of compute polyhedron/profile, or a fix "
                    "hdf5/polyhedron file")
    pr.add_argument("--delta", type=float, default=0.01,
                    help="HDF5 input only: slice thickness (default 0.01); slices over --bounds or the box")
    pr.add_argument("--step", type=int, help="block (HDF5: frame) at this step (default the last)")
    pr.add_argument("--average-from", type=int, help="average the blocks at steps >= this")
    pr.add_argument("--bounds", type=float, nargs=2, metavar=("LO", "HI"),
                    help="the compute's bounds: exact slice edges (default uniform slices)")
    pr.add_argument("--zrange", type=float, nargs=2, metavar=("ZLO", "ZHI"),
                    help="slices with centres in this range make the bed solid fraction (default all)")
    pr.add_argument("--compute", help="compute ID when the file has several computes' columns")
    pr.add_argument("--col", action="append", metavar="QUANTITY=NAME",
                    help="column for a quantity (z svf T area ncontacts nparticles), e.g. T=c_p[3]")
    common(pr)
    pr.set_defaults(func=cmd_profiles)

    c = sub.add_parser("contacts", help="theta distribution, isotropy, area vs height, coordination")
    c.add_argument("input", help="dump local file of compute polyhedron/contact columns, or a fix "
                   "hdf5/polyhedron file (N from the frame)")
    c.add_argument("--natoms", type=int, help="number of particles N (for Z = 2 N_c / N)")
    c.add_argument("--natoms-from", help="take N from a per-atom dump, a data file or a log")
    c.add_argument("--step", type=int, help="snapshot at this step (default the last)")
    c.add_argument("--rattler", type=int, default=2, help="rattler threshold K (default 2, as the compute)")
    c.add_argument("--theta-bin", type=float, default=5.0, help="theta bin width in degrees (default 5)")
    c.add_argument("--dz", type=float, default=0.01, help="height bin for contact area vs height (default 0.01)")
    c.add_argument("--zrange", type=float, nargs=2, metavar=("ZLO", "ZHI"), help="height range of the bins")
    c.add_argument("--compute", help="compute ID when the file has several computes' columns")
    c.add_argument("--col", action="append", metavar="QUANTITY=NAME",
                   help="column for a quantity (i j volume area nx ny nz cx cy cz theta_i theta_j "
                        "heatflow surface_area), e.g. area=c_c[4]")
    common(c)
    c.set_defaults(func=cmd_contacts)

    t = sub.add_parser("table", help="seven-shape summary from the JSONs of the other commands")
    t.add_argument("inputs", nargs="+", help="result JSON files or folders holding them")
    t.add_argument("--out", help="output prefix (default OUTDIR/table)")
    t.add_argument("--outdir", default=".", help="output folder (default .)")
    t.add_argument("-q", "--quiet", action="store_true")
    t.set_defaults(func=cmd_table)
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        return args.func(args)
    except PostError as e:
        sys.stderr.write("%s %s: error: %s\n" % (PROG, args.command, e))
        return 1
    except OSError as e:
        sys.stderr.write("%s %s: error: %s\n" % (PROG, args.command, e))
        return 1
