"""python/post profiles (fix ave/time mode vector of compute polyhedron/profile) and table, with known
answers, and the CLI entry points (python -m post, bin/poly-post).

profiles: 3 slices, bounds 0 .. 0.25 with delta 0.1 (the last slice clipped to 0.05): centres 0.05,
0.15, 0.225, solid fractions 0.5, 0.6, 0.8 -> bed (0.05 + 0.06 + 0.04) / 0.25 = 0.6; mean T weighted
by solid volume (T = 10, 20, 40): (0.05*10 + 0.06*20 + 0.04*40) / 0.15 = 22. Two blocks: the second
doubles T; --average-from averages them (T x 1.5).
table: three shapes from known JSONs, in SPEC order (cube, hexp, sphere) whatever the file order.
"""
import json
import os
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "python"))

from post import profiles  # noqa: E402
from post.cli import main  # noqa: E402
from post.io import PostError  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def write_profile(path, names=None):
    names = names or ["c_prof[%d]" % k for k in range(1, 7)]
    z, svf, T = [0.05, 0.15, 0.225], [0.5, 0.6, 0.8], [10.0, 20.0, 40.0]
    with open(path, "w") as fh:
        fh.write("# Time-averaged data for fix pa\n# TimeStep Number-of-rows\n# Row %s\n" % " ".join(names))
        for step, f in ((1000, 1.0), (2000, 2.0)):
            fh.write("%d 3\n" % step)
            for k in range(3):
                vals = [z[k], svf[k], f * T[k], 1e-5 * (k + 1), 2.0 * (k + 1), 10.0][:len(names)]
                fh.write("%d %s\n" % (k + 1, " ".join("%.17g" % v for v in vals)))
    return str(path)


def test_profiles_known_fractions(tmp_path):
    f = write_profile(tmp_path / "p.txt")
    r = profiles.analyse(f, step=1000, bounds=(0.0, 0.25))
    assert r["z_lo"] == pytest.approx([0, 0.1, 0.2]) and r["z_hi"] == pytest.approx([0.1, 0.2, 0.25])
    assert r["solid_fraction"] == pytest.approx(0.6, rel=1e-12)
    assert r["T_mean"] == pytest.approx(22.0, rel=1e-12)
    assert r["T"] == [10, 20, 40] and r["svf"] == [0.5, 0.6, 0.8]
    # mean contact area over the bed, weighted by the contact counts 2, 4, 6
    assert r["mean_contact_area"] == pytest.approx((2 * 1e-5 + 4 * 2e-5 + 6 * 3e-5) / 12)
    assert profiles.analyse(f)["steps"] == [2000]                     # default: the last block
    assert profiles.analyse(f, bounds=(0.0, 0.25))["T_mean"] == pytest.approx(44.0)
    assert profiles.analyse(f, average_from=1000, bounds=(0.0, 0.25))["T_mean"] == pytest.approx(33.0)
    # a sub-range: slices with centres in [0, 0.2]: (0.05 + 0.06) / 0.2
    assert profiles.analyse(f, bounds=(0.0, 0.25), zrange=(0, 0.2))["solid_fraction"] == pytest.approx(0.55)
    # without bounds the slices are taken as uniform (median spacing 0.0875)
    assert profiles.analyse(f)["z_hi"][-1] == pytest.approx(0.225 + 0.0875 / 2)


def test_profiles_errors(tmp_path, capsys):
    f = write_profile(tmp_path / "p.txt")
    with pytest.raises(PostError, match=r"not consistent with --bounds"):
        profiles.analyse(f, bounds=(0.0, 0.3))
    with pytest.raises(PostError, match=r"p.txt: no block at step 5; steps are 1000 2000"):
        profiles.analyse(f, step=5)
    g = write_profile(tmp_path / "p2.txt", ["c_prof[1]", "c_prof[2]"])
    assert main(["profiles", g]) == 1
    err = capsys.readouterr().err
    assert "p2.txt: missing column for T (compute polyhedron/profile column c_prof[3])" in err
    h = tmp_path / "scalar.txt"
    h.write_text("# Time-averaged data for fix x\n# TimeStep f_h[1]\n0 1\n")
    assert main(["profiles", str(h)]) == 1
    assert "scalar.txt: a fix ave/time file in mode scalar" in capsys.readouterr().err
    t = tmp_path / "trunc.txt"
    t.write_text("# TimeStep Number-of-rows\n# Row c_p[1] c_p[2] c_p[3]\n0 3\n1 0.1 0.5 3\n")
    assert main(["profiles", str(t)]) == 1
    assert "block at step 0 ends after 1 of 3 rows" in capsys.readouterr().err


def test_cli_profiles_outputs(tmp_path):
    f = write_profile(tmp_path / "p.txt")
    assert main(["profiles", f, "--bounds", "0", "0.25", "--shape", "ttet", "--outdir", str(tmp_path), "-q"]) == 0
    d = json.load(open(tmp_path / "ttet_profiles.json"))
    assert d["solid_fraction"] == pytest.approx(0.6) and d["command"] == "profiles"
    assert (tmp_path / "ttet_profiles.csv").read_text().splitlines()[0] == \
        "z,z_lo,z_hi,svf,T,area,ncontacts,nparticles"
    assert (tmp_path / "ttet_profiles.png").exists()


def _json(path, **d):
    with open(path, "w") as fh:
        json.dump(d, fh)
    return str(path)


def test_table_from_three_known_jsons(tmp_path, capsys):
    d = tmp_path / "res"
    d.mkdir()
    _json(d / "s_etc.json", command="etc", shape="sphere", lambda_eff=1.5, lambda_eff_over_alpha=1.5 / 0.86,
          t_relax=120.0)
    _json(d / "c_etc.json", command="etc", shape="cube", lambda_eff=2.25, lambda_eff_dyprime=2.0)
    _json(d / "h_contacts.json", command="contacts", shape="hexp", isotropy=0.5, Z=4.0,
          Z_no_rattlers=4.5, mean_contact_area=1e-5)
    assert main(["table", str(d), "--outdir", str(tmp_path)]) == 0
    md = capsys.readouterr().out
    csv = (tmp_path / "table.csv").read_text().splitlines()
    assert csv[0] == ("shape,lambda_eff,lambda_eff_dyprime,lambda_eff_over_alpha,solid_fraction,"
                      "mean_contact_area,isotropy,Z,Z_no_rattlers,t_relax,tau1")
    assert csv[1] == "cube,2.25,2,,,,,,,,"
    assert csv[2] == "hexp,,,,,1e-05,0.5,4,4.5,,"
    assert csv[3] == "sphere,1.5,,1.74419,,,,,,120,"      # t_relax from etc when no relaxation JSON
    lines = (tmp_path / "table.md").read_text().splitlines()
    assert lines[0].startswith("| shape | ETC λ_eff (W/m/K) |") and len(lines) == 5
    assert lines[2].startswith("| cube | 2.25 | 2 |") and md.splitlines()[2] == lines[2]
    assert (tmp_path / "table_etc.png").stat().st_size > 1000
    j = json.load(open(tmp_path / "table.json"))
    assert [r["shape"] for r in j["rows"]] == ["cube", "hexp", "sphere"]
    # the table's own JSON in the folder is skipped on a rerun; a duplicate is an error naming both
    _json(d / "table.json", command="table", rows=[])
    _json(d / "c2_etc.json", command="etc", shape="cube", lambda_eff=9.0)
    assert main(["table", str(d), "--outdir", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "two etc results for shape cube" in err and "c_etc.json" in err and "c2_etc.json" in err
    bad = _json(tmp_path / "noshape.json", command="etc", lambda_eff=1.0)
    assert main(["table", bad]) == 1
    assert "noshape.json: no 'shape'" in capsys.readouterr().err


def _env():
    return dict(os.environ, PYTHONPATH=os.path.join(REPO, "python"), MPLBACKEND="Agg")


def test_python_m_post_exit_codes(tmp_path):
    p = subprocess.run([sys.executable, "-m", "post", "etc", str(tmp_path / "missing.txt"), "--qtop", "a",
                        "--qbot", "b"], env=_env(), capture_output=True, text=True, timeout=120)
    assert p.returncode == 1 and "missing.txt: no such file" in p.stderr
    p = subprocess.run([sys.executable, "-m", "post", "nosuchcommand"], env=_env(), capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 2 and "invalid choice" in p.stderr
    p = subprocess.run([sys.executable, "-m", "post", "--help"], env=_env(), capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0 and "relaxation" in p.stdout


def test_bin_poly_post_launcher(tmp_path):
    launcher = os.path.join(REPO, "bin", "poly-post")
    p = subprocess.run([launcher, "table", "--help"], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, POLYHEDRON_VENV=os.path.dirname(os.path.dirname(sys.executable))))
    assert p.returncode == 0, p.stderr
    assert "seven-shape" in p.stdout or "inputs" in p.stdout
    p = subprocess.run([launcher, "--help"], capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, POLYHEDRON_VENV=str(tmp_path)))
    assert p.returncode == 127 and "Python environment is missing" in p.stderr
