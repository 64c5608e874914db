"""Heat-flow time series: relaxation time (SPEC §5 'Relaxation time') and ETC (SPEC eq. 9, §5
'Thermal boundaries').

Sign convention (fix heat/polyhedron): Q_b is the heat flow INTO the bed through boundary b, so at
steady state Q_top > 0 (hot top) and Q_bot = -Q_top.
"""
import numpy as np

from .io import PostError, read_series

DEFAULT_QTOP = ("v_qtop", "v_Qtop", "qtop", "Qtop", "q_top", "Q_top")
DEFAULT_QBOT = ("v_qbot", "v_Qbot", "qbot", "Qbot", "q_bot", "Q_bot")
TIME_NAMES = ("Time", "time", "v_time", "v_t")


class Series:
    """t (s), q_top, q_bot (power) and extra named columns, from one file."""

    def __init__(self, t, q_top, q_bot, source, columns, extra=None):
        self.t = np.asarray(t, float)
        self.q_top = np.asarray(q_top, float)
        self.q_bot = np.asarray(q_bot, float)
        self.source = source
        self.columns = columns
        self.extra = extra or {}


def _pick(table, given, defaults, what, flag):
    if given is not None:
        return given
    for d in defaults:
        if table.has(d):
            return d
    raise PostError("%s: which column is %s? give %s NAME; columns are: %s"
                    % (table.source, what, flag, " ".join(table.names)))


def load_series(path, qtop=None, qbot=None, time_col=None, dt=None, t0=0.0, fmt="auto", extra=(),
                quiet=False):
    """Reads the heat flows of a fix ave/time file or a log's thermo table.

    Time: the column time_col if given (e.g. 'Time' of thermo, a v_ variable), else step * dt when dt
    is given, else a column named Time/time/v_time/v_t; t0 (the start of heating) is subtracted."""
    need = [x for x in (qtop, qbot, time_col) if x] + [x for x in extra if x]
    tab = read_series(path, fmt=fmt, need=need, quiet=quiet)
    qtop = _pick(tab, qtop, DEFAULT_QTOP, "Q_top", "--qtop")
    qbot = _pick(tab, qbot, DEFAULT_QBOT, "Q_bot", "--qbot")
    step_name = "TimeStep" if tab.has("TimeStep") else ("Step" if tab.has("Step") else tab.names[0])
    if time_col is not None:
        t = tab.col(time_col, "time")
        tdesc = time_col
    elif dt is not None:
        if dt <= 0:
            raise PostError("--dt must be > 0, got %g" % dt)
        t = tab.col(step_name) * dt
        tdesc = "%s * %g" % (step_name, dt)
    else:
        t = None
        for nm in TIME_NAMES:
            if tab.has(nm):
                t = tab.col(nm)
                tdesc = nm
                break
        if t is None:
            raise PostError("%s: no time column (Time, time, v_time, v_t): give --dt (seconds per "
                            "step; in frozen mode DT_TH/every) or --time NAME; columns are: %s"
                            % (path, " ".join(tab.names)))
    ex = {nm: tab.col(nm) for nm in extra if nm}
    s = Series(t - t0, tab.col(qtop, "Q_top"), tab.col(qbot, "Q_bot"), path,
               {"q_top": qtop, "q_bot": qbot, "time": tdesc, "t0": t0}, ex)
    order = np.argsort(s.t, kind="stable")
    if np.any(np.diff(s.t) < 0):
        s.t, s.q_top, s.q_bot = s.t[order], s.q_top[order], s.q_bot[order]
        s.extra = {k: v[order] for k, v in s.extra.items()}
    return s


def relaxation_index(q_top, q_bot, tol=0.01):
    """First index k such that |Q_top + Q_bot| <= tol * Q_top holds for every sample from k to the end;
    None when it fails at the last sample."""
    ok = np.abs(q_top + q_bot) <= tol * q_top
    if not ok[-1]:
        return None
    bad = np.nonzero(~ok)[0]
    return 0 if bad.size == 0 else int(bad[-1]) + 1


def fit_tail(t, q_top, q_bot, hi=0.2, lo=1e-6):
    """tau_1 from the exponential tail of the imbalance r(t) = |Q_top + Q_bot| / Q_top_final.

    Q_top + Q_bot = -(d/dt) of the stored heat: a sum of decaying modes, whose last one is the slowest
    mode exp(-t/tau_1) (tau_1 = 1/mu_min of C^-1 K). Fit: linear least squares of ln r against t over the
    samples after the last time r exceeds hi, keeping those with r >= lo (below, round-off and
    averaging noise dominate). Needs >= 3 samples. Returns a dict (tau1, amplitude, window, n, r2) or
    None."""
    qf = q_top[-1]
    if not np.isfinite(qf) or qf <= 0:
        return None
    r = np.abs(q_top + q_bot) / qf
    above = np.nonzero(r > hi)[0]
    start = int(above[-1]) + 1 if above.size else 0
    sel = np.arange(start, len(t))
    sel = sel[r[sel] >= lo]
    if sel.size < 3:
        return None
    x, y = t[sel], np.log(r[sel])
    A = np.vstack([x, np.ones_like(x)]).T
    (slope, icpt), *_ = np.linalg.lstsq(A, y, rcond=None)
    if not slope < 0:
        return None
    yfit = slope * x + icpt
    ss = np.sum((y - y.mean()) ** 2)
    r2 = 1.0 - np.sum((y - yfit) ** 2) / ss if ss > 0 else 1.0
    return {"tau1": float(-1.0 / slope), "amplitude": float(np.exp(icpt)),
            "window": [float(x[0]), float(x[-1])], "n": int(sel.size), "r2": float(r2),
            "hi": hi, "lo": lo}


def relaxation(s, tol=0.01, fit=True, fit_hi=0.2, fit_lo=1e-6):
    """Relaxation result dict of a Series (SPEC §5)."""
    if len(s.t) < 2:
        raise PostError("%s: %d samples; need at least 2" % (s.source, len(s.t)))
    k = relaxation_index(s.q_top, s.q_bot, tol)
    t_end = float(s.t[-1])
    res = {"criterion": "|Q_top + Q_bot| <= %g * Q_top from t_relax to the end" % tol, "tol": tol,
           "t_end": t_end, "n_samples": int(len(s.t)), "columns": s.columns, "input": s.source}
    if k is None:
        res.update(relaxed=False, t_relax=None, index=None, continued_1p5=False, t_end_over_t_relax=None)
    else:
        tr = float(s.t[k])
        res.update(relaxed=True, t_relax=tr, index=k,
                   continued_1p5=bool(t_end >= 1.5 * tr),
                   t_end_over_t_relax=(t_end / tr) if tr > 0 else None)
    res["tau1_fit"] = fit_tail(s.t, s.q_top, s.q_bot, fit_hi, fit_lo) if fit else None
    res["tau1"] = res["tau1_fit"]["tau1"] if res["tau1_fit"] else None
    return res


def etc(s, H=0.30, A=0.0625, dT=100.0, tol=0.01, ytop=None, ybot=None, alpha=None, window=0.1):
    """ETC result dict: lambda_eff = (Q_top - Q_bot)/2 * H / (A dT) (SPEC §5), the flows averaged over
    the final window where the relaxation criterion holds (from t_relax to the end). When the run never
    relaxes, the last `window` fraction of samples is used and steady = False.

    ytop/ybot: the two groups' mean centroid heights (numbers, or arrays averaged over the same window):
    lambda_eff' uses dy' = ytop - ybot instead of H."""
    for nm, v in (("H (--height)", H), ("A (--area)", A), ("dT (--dT)", dT)):
        if not v > 0:
            raise PostError("%s must be > 0, got %g" % (nm, v))
    rel = relaxation(s, tol=tol, fit=False)
    n = len(s.t)
    if rel["relaxed"]:
        k0, steady = rel["index"], True
    else:
        k0, steady = max(0, n - max(1, int(round(window * n)))), False
    sl = slice(k0, n)
    qt, qb = float(np.mean(s.q_top[sl])), float(np.mean(s.q_bot[sl]))
    lam = 0.5 * (qt - qb) * H / (A * dT)
    res = {"lambda_eff": lam, "Q_top": qt, "Q_bot": qb, "imbalance": (qt + qb) / qt if qt else None,
           "H": H, "A": A, "dT": dT, "steady": steady, "window": [float(s.t[k0]), float(s.t[-1])],
           "n_window": int(n - k0), "t_relax": rel["t_relax"], "tol": tol,
           "lambda_eff_last": 0.5 * float(s.q_top[-1] - s.q_bot[-1]) * H / (A * dT),
           "columns": s.columns, "input": s.source}
    if ytop is not None and ybot is not None:
        yt = float(np.mean(np.asarray(ytop, float)[sl])) if np.ndim(ytop) else float(ytop)
        yb = float(np.mean(np.asarray(ybot, float)[sl])) if np.ndim(ybot) else float(ybot)
        dyp = yt - yb
        if not dyp > 0:
            raise PostError("dy' = ytop - ybot must be > 0, got %g - %g = %g" % (yt, yb, dyp))
        res.update(y_top=yt, y_bot=yb, dy_prime=dyp, lambda_eff_dyprime=0.5 * (qt - qb) * dyp / (A * dT))
    if alpha is not None:
        if not alpha > 0:
            raise PostError("--alpha must be > 0, got %g" % alpha)
        res["alpha"] = alpha
        res["lambda_eff_over_alpha"] = lam / alpha
        if "lambda_eff_dyprime" in res:
            res["lambda_eff_dyprime_over_alpha"] = res["lambda_eff_dyprime"] / alpha
    return res
