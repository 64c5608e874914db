"""python/post: etc and relaxation on synthetic heat-flow series with known answers.

Series: Q_top = Q (1 + e^(-t/tau)), Q_bot = -Q (1 - e^(-t/tau)), Q = 5, tau = 2, outputs every 0.1 s.
 - 1/2 (Q_top - Q_bot) = Q at every t: lambda_eff = Q H / (A dT) = 5 * 0.3 / (0.0625 * 100) = 0.24;
   with dy' = 0.29 - 0.01 = 0.28: 0.224.
 - |Q_top + Q_bot| = 2 Q e^(-t/tau) <= 0.01 Q_top  <=>  t >= tau ln(199) = 10.5865 s: t_relax = 10.6 s
   (the first output time after it).
 - ln(|Q_top + Q_bot| / Q_top_final) is linear in t with slope -1/tau: tau1 = 2.
"""
import json
import math
import re
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "python"))

from post import heat  # noqa: E402
from post.cli import main  # noqa: E402
from post.io import PostError, read_log_thermo  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")
Q, TAU, DT_OUT = 5.0, 2.0, 0.1
T_STAR = TAU * math.log(199.0)


def series(t_end):
    k = np.arange(0, int(round(t_end / DT_OUT)) + 1)
    t = k * DT_OUT
    e = np.exp(-t / TAU)
    return k * 100, t, Q * (1 + e), -Q * (1 - e)


def write_avetime(path, t_end, extra=True):
    steps, t, qt, qb = series(t_end)
    with open(path, "w") as fh:
        fh.write("# Time-averaged data for fix qa\n# TimeStep f_heat[1] f_heat[2]%s\n"
                 % (" v_ztop v_zbot" if extra else ""))
        for s, a, b in zip(steps, qb, qt):
            fh.write("%d %.17g %.17g%s\n" % (s, a, b, " 0.29 0.01" if extra else ""))
    return path


def write_log(path, t_end):
    """A log with two runs (the second repeats the first's last step) and a warning inside a table."""
    steps, t, qt, qb = series(t_end)
    half = len(steps) // 2
    with open(path, "w") as fh:
        fh.write("LAMMPS (29 Sep 2021 - Update 2)\nunits si\n")
        for lo, hi in ((0, half + 1), (half, len(steps))):
            fh.write("Per MPI rank memory allocation (min/avg/max) = 5 | 5 | 5 Mbytes\n")
            fh.write("Step Time f_heat[1] f_heat[2] \n")
            for k in range(lo, hi):
                fh.write("%8d %.17g %.17g %.17g \n" % (steps[k], t[k], qb[k], qt[k]))
                if k == lo + 3:
                    fh.write("WARNING: something harmless (src/fix_heat_polyhedron.cpp:1)\n")
            fh.write("Loop time of 0.1 on 1 procs for %d steps with 42 atoms\n\n" % (steps[hi - 1] - steps[lo]))
    return path


def test_relaxation_known_answer(tmp_path):
    s = heat.load_series(write_avetime(tmp_path / "q.txt", 40.0), "f_heat[2]", "f_heat[1]", dt=1e-3)
    r = heat.relaxation(s)
    assert r["relaxed"]
    assert r["t_relax"] == pytest.approx(10.6, abs=1e-9)
    assert r["t_relax"] >= T_STAR > r["t_relax"] - DT_OUT
    assert r["continued_1p5"] and r["t_end_over_t_relax"] == pytest.approx(40 / 10.6)
    assert r["tau1"] == pytest.approx(TAU, rel=1e-9)
    assert r["tau1_fit"]["r2"] == pytest.approx(1.0, abs=1e-12)


def test_relaxation_short_run_and_never_relaxed(tmp_path):
    s = heat.load_series(write_avetime(tmp_path / "q.txt", 12.0), "f_heat[2]", "f_heat[1]", dt=1e-3)
    r = heat.relaxation(s)
    assert r["t_relax"] == pytest.approx(10.6) and not r["continued_1p5"]   # 12 < 1.5 * 10.6
    s = heat.load_series(write_avetime(tmp_path / "q2.txt", 8.0), "f_heat[2]", "f_heat[1]", dt=1e-3)
    r = heat.relaxation(s)
    assert not r["relaxed"] and r["t_relax"] is None


def test_relaxation_index_rules():
    qt = np.array([1.0, 1.0, 1.0, 1.0, 1.0])
    assert heat.relaxation_index(qt, -qt) == 0                       # holds from the first sample
    assert heat.relaxation_index(qt, np.array([0, -1, 0, -1, -1.0])) == 3   # fails at 2: from 3 on
    assert heat.relaxation_index(qt, np.array([-1, -1, -1, -1, 0.0])) is None
    assert heat.relaxation_index(qt, np.array([0, -0.995, -1, -1, -1.0])) == 1   # 0.005 <= 0.01


def test_etc_known_answer(tmp_path):
    s = heat.load_series(write_avetime(tmp_path / "q.txt", 40.0), "f_heat[2]", "f_heat[1]", dt=1e-3)
    r = heat.etc(s, H=0.30, A=0.0625, dT=100.0, ytop=0.29, ybot=0.01, alpha=0.86)
    assert r["steady"]
    assert r["lambda_eff"] == pytest.approx(0.24, rel=1e-12)
    assert r["lambda_eff_dyprime"] == pytest.approx(0.224, rel=1e-12)
    assert r["lambda_eff_over_alpha"] == pytest.approx(0.24 / 0.86, rel=1e-12)
    assert r["window"] == pytest.approx([10.6, 40.0])
    # the steady flows are the means over the window: Q (1 +- mean e^(-t/tau)) over t = 10.6 ... 40
    t = np.arange(106, 401) * 0.1
    assert r["Q_top"] == pytest.approx(Q * (1 + np.mean(np.exp(-t / TAU))), rel=1e-12)


def test_log_and_avetime_agree(tmp_path):
    a = heat.load_series(write_avetime(tmp_path / "q.txt", 40.0), "f_heat[2]", "f_heat[1]", dt=1e-3)
    b = heat.load_series(write_log(tmp_path / "log.lammps", 40.0), "f_heat[2]", "f_heat[1]", time_col="Time")
    assert len(a.t) == len(b.t) == 401        # the repeated step of the second run is dropped
    assert np.allclose(a.t, b.t, rtol=0, atol=1e-12)
    assert np.array_equal(a.q_top, b.q_top)
    ra, rb = heat.etc(a), heat.etc(b)
    assert ra["lambda_eff"] == rb["lambda_eff"] and ra["t_relax"] == pytest.approx(rb["t_relax"], abs=1e-12)
    tab = read_log_thermo(str(tmp_path / "log.lammps"))
    assert tab.names == ["Step", "Time", "f_heat[1]", "f_heat[2]"]


def test_time_needs_dt_or_column(tmp_path):
    f = write_avetime(tmp_path / "q.txt", 5.0)
    with pytest.raises(PostError, match=r"q.txt: no time column.*--dt"):
        heat.load_series(f, "f_heat[2]", "f_heat[1]")


def test_cli_etc_outputs(tmp_path, capsys):
    f = write_avetime(tmp_path / "q.txt", 40.0)
    rc = main(["etc", str(f), "--qtop", "f_heat[2]", "--qbot", "f_heat[1]", "--dt", "1e-3",
               "--ytop", "v_ztop", "--ybot", "v_zbot", "--alpha", "0.86", "--shape", "cube",
               "--outdir", str(tmp_path / "res")])
    assert rc == 0
    out = capsys.readouterr().out
    assert "lambda_eff = 0.24 W/m/K" in out
    d = json.load(open(tmp_path / "res" / "cube_etc.json"))
    assert d["command"] == "etc" and d["shape"] == "cube"
    assert d["lambda_eff"] == pytest.approx(0.24) and d["lambda_eff_dyprime"] == pytest.approx(0.224)
    assert d["columns"]["q_top"] == "f_heat[2]"
    csv = (tmp_path / "res" / "cube_etc.csv").read_text().splitlines()
    assert csv[0] == "time,Q_top,Q_bot,Q_top_plus_Q_bot,lambda_eff_t" and len(csv) == 402
    assert (tmp_path / "res" / "cube_etc.png").stat().st_size > 1000


def test_cli_relaxation_outputs(tmp_path, capsys):
    f = write_log(tmp_path / "log.lammps", 40.0)
    rc = main(["relaxation", str(f), "--qtop", "f_heat[2]", "--qbot", "f_heat[1]", "--time", "Time",
               "--out", str(tmp_path / "r" / "sphere")])
    assert rc == 0
    assert "t_relax = 10.6 s" in capsys.readouterr().out
    d = json.load(open(tmp_path / "r" / "sphere_relaxation.json"))
    assert d["t_relax"] == pytest.approx(10.6) and d["tau1"] == pytest.approx(2.0)
    assert (tmp_path / "r" / "sphere_relaxation.png").exists()


def test_cli_etc_not_steady_warns(tmp_path, capsys):
    f = write_avetime(tmp_path / "q.txt", 8.0)
    assert main(["etc", str(f), "--qtop", "f_heat[2]", "--qbot", "f_heat[1]", "--dt", "1e-3",
                 "--outdir", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "never meets" in err and "steady = false" in err
    assert json.load(open(tmp_path / "q_etc.json"))["steady"] is False


def test_cli_missing_column_and_file(tmp_path, capsys):
    f = write_avetime(tmp_path / "q.txt", 5.0)
    assert main(["etc", str(f), "--qtop", "f_heat[3]", "--qbot", "f_heat[1]", "--dt", "1"]) == 1
    err = capsys.readouterr().err
    assert "poly-post etc: error:" in err and "q.txt" in err and "'f_heat[3]'" in err
    assert "columns are: TimeStep f_heat[1] f_heat[2]" in err
    assert main(["etc", str(f), "--dt", "1"]) == 1          # no --qtop and no default name
    assert "which column is Q_top? give --qtop" in capsys.readouterr().err
    assert main(["relaxation", str(tmp_path / "nope.txt"), "--qtop", "a", "--qbot", "b"]) == 1
    assert "nope.txt: no such file" in capsys.readouterr().err
    lg = write_log(tmp_path / "log.lammps", 5.0)
    assert main(["etc", str(lg), "--qtop", "f_h[2]", "--qbot", "f_heat[1]", "--time", "Time"]) == 1
    err = capsys.readouterr().err
    assert "log.lammps: no thermo table has column 'f_h[2]'" in err


def test_truncated_or_foreign_files(tmp_path):
    p = tmp_path / "bad.txt"
    p.write_text("# Time-averaged data for fix qa\n# TimeStep f_heat[1] f_heat[2]\n0 1 2\n10 1\n")
    with pytest.raises(PostError, match=r"bad.txt:4: 2 values for 3 columns"):
        heat.load_series(str(p), "f_heat[2]", "f_heat[1]", dt=1)
    p.write_text("hello\n")
    with pytest.raises(PostError, match=r"bad.txt: neither a fix ave/time file"):
        heat.load_series(str(p), "a", "b", dt=1)


def test_progress_line_on_long_reads(tmp_path, capsys, monkeypatch):
    from post import io
    f = write_avetime(tmp_path / "q.txt", 2000.0)          # 20001 rows (a tick every 16384 lines)
    monkeypatch.setattr(io, "PROGRESS_MIN_BYTES", 0)
    monkeypatch.setattr(io, "PROGRESS_PERIOD", 0.0)
    heat.load_series(f, "f_heat[2]", "f_heat[1]", dt=1e-3)
    err = capsys.readouterr().err
    assert re.search(r"poly-post: reading .*q.txt: +\d+% \(\d+\.\d/\d+\.\d MB\)", err)
    assert "q.txt: done" in err
    heat.load_series(f, "f_heat[2]", "f_heat[1]", dt=1e-3, quiet=True)
    assert capsys.readouterr().err == ""
