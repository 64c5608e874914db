"""PNG plots of the commands (matplotlib, Agg backend: no display needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def heat_flows(path, s, res, title):
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax[0].plot(s.t, s.q_top, label="Q_top (%s)" % s.columns["q_top"])
    ax[0].plot(s.t, -s.q_bot, label="−Q_bot (%s)" % s.columns["q_bot"])
    lam = 0.5 * (s.q_top - s.q_bot) * res["H"] / (res["A"] * res["dT"])
    ax[1].plot(s.t, lam, color="k", label="½(Q_top − Q_bot)·H/(A·ΔT)")
    ax[1].axhline(res["lambda_eff"], color="C3", ls="--", label="λ_eff = %.4g" % res["lambda_eff"])
    for a in ax:
        a.axvspan(res["window"][0], res["window"][1], color="C2", alpha=0.15,
                  label="steady window" if a is ax[0] else None)
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    ax[0].set_ylabel("heat flow into the bed")
    ax[1].set_ylabel("λ_eff (W/m/K)")
    ax[1].set_xlabel("time (s)")
    ax[0].set_title(title)
    _save(fig, path)


def relaxation(path, s, res, title):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    qf = s.q_top[-1] if s.q_top[-1] > 0 else np.max(np.abs(s.q_top))
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.abs(s.q_top + s.q_bot) / np.abs(s.q_top)
    ax.semilogy(s.t, np.where(r > 0, r, np.nan), label="|Q_top + Q_bot| / Q_top")
    ax.axhline(res["tol"], color="k", ls=":", label="criterion %g" % res["tol"])
    if res["t_relax"] is not None:
        ax.axvline(res["t_relax"], color="C3", ls="--", label="t_relax = %.4g s" % res["t_relax"])
        ax.axvline(1.5 * res["t_relax"], color="C3", ls=":", label="1.5 t_relax")
    fit = res.get("tau1_fit")
    if fit:
        tt = np.linspace(fit["window"][0], fit["window"][1], 50)
        ax.semilogy(tt, fit["amplitude"] * np.exp(-tt / fit["tau1"]) * qf / np.interp(tt, s.t, s.q_top),
                    "C1--", label="fit τ₁ = %.4g s" % fit["tau1"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("relative imbalance")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(title)
    _save(fig, path)


def profiles(path, res, title):
    z = np.asarray(res["z"])
    fig, ax = plt.subplots(1, 2, figsize=(8, 5), sharey=True)
    ax[0].plot(res["T"], z, "o-", ms=3)
    ax[0].set_xlabel("mean temperature")
    ax[0].set_ylabel("height (slice centre)")
    ax[1].plot(res["svf"], z, "s-", ms=3, color="C1")
    ax[1].axvline(res["solid_fraction"], color="k", ls=":", label="bed %.4f" % res["solid_fraction"])
    ax[1].set_xlabel("solid volume fraction")
    ax[1].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle(title)
    _save(fig, path)


def contacts(path, res, title):
    panels = [p for p in ("theta_hist", "area_vs_height") if p in res]
    fig, axs = plt.subplots(1, max(1, len(panels)), figsize=(5 * max(1, len(panels)), 4.2))
    axs = np.atleast_1d(axs)
    for a, p in zip(axs, panels):
        if p == "theta_hist":
            h = res[p]
            e = np.asarray(h["edges"])
            a.bar(e[:-1], h["density_per_deg"], width=np.diff(e), align="edge", alpha=0.7, label="contacts")
            tt = np.linspace(0, 90, 200)
            a.plot(tt, np.sin(np.radians(tt)) * np.pi / 180, "k--", label="isotropic (sin θ)")
            a.set_xlabel("θ (degrees)")
            a.set_ylabel("probability density (1/degree)")
            a.set_title("θ: isotropy %s, Z %s" % (_g(res["isotropy"]), _g(res["Z"])), fontsize=9)
            a.legend(fontsize=8)
        else:
            h = res[p]
            zc = 0.5 * (np.asarray(h["z_lo"]) + np.asarray(h["z_hi"]))
            m = np.array([np.nan if x is None else x for x in h["mean_area"]])
            a.plot(m, zc, "o-", ms=3)
            a.set_xlabel("mean contact area")
            a.set_ylabel("height (c_z)")
        a.grid(alpha=0.3)
    fig.suptitle(title)
    _save(fig, path)


def table(path, rows):
    shapes = [r["shape"] for r in rows]
    x = np.arange(len(shapes))
    fig, ax = plt.subplots(figsize=(max(5, 1.1 * len(shapes) + 2), 4))
    v = [np.nan if r["lambda_eff"] is None else r["lambda_eff"] for r in rows]
    have2 = any(r["lambda_eff_dyprime"] is not None for r in rows)
    w = 0.4 if have2 else 0.6
    ax.bar(x - (w / 2 if have2 else 0), v, width=w, label="λ_eff (H)")
    if have2:
        v2 = [np.nan if r["lambda_eff_dyprime"] is None else r["lambda_eff_dyprime"] for r in rows]
        ax.bar(x + w / 2, v2, width=w, label="λ_eff (Δy′)")
        ax.legend(fontsize=8, ncol=2, loc="upper center")
    allv = np.array(v + (v2 if have2 else []), float)
    top = np.max(allv[np.isfinite(allv)]) if np.any(np.isfinite(allv)) else 0.0
    if top > 0:
        ax.set_ylim(0, 1.2 * top)      # room for the legend above the bars
    ax.set_xticks(x)
    ax.set_xticklabels(shapes)
    ax.set_ylabel("ETC (W/m/K)")
    ax.set_title("effective thermal conductivity per shape")
    ax.grid(alpha=0.3, axis="y")
    _save(fig, path)


def _g(v):
    return "–" if v is None else "%.3g" % v
