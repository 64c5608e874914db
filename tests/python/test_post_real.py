"""python/post on REAL LAMMPS output: runs decks/post_real.in with bin/lmp (skipped when the plugin is
not built) and checks the parsers and the numbers against exact values and against the computes:

 - stack of 6 cubes (edge a = 5 mm, pitch a(1-1e-4)), ends held at 0 and 100, frozen march to steady
   state: Q_top = -Q_bot = H 100/5 with H = alpha lambda a: lambda_eff with H = 5 a (1-1e-4), A = a^2
   is alpha lambda (1-1e-4) = 206.37936; tau1 of the fitted tail = the slowest mode of the explicit
   chain scheme, -dt/ln(1 - dt mu_1), mu_1 = (H/C) 2 (1 - cos(pi/5)); the fix ave/time file and the
   log's thermo table give the same numbers;
 - profile: the exact slab volumes of the 6 cubes in 6 slices of a, T linear along the chain;
 - contacts: the chain (isotropy 0, Z = 10/7, Z' = 0) and the 3x3x3 lattice (158 contacts,
   isotropy 1) equal compute polyhedron/contact's own global vector (printed in the log).
"""
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "python"))

from post import contacts, heat, profiles  # noqa: E402

BUILD = os.environ.get("POLYHEDRON_BUILD_DIR", os.path.join(REPO, "build", "polyhedron"))
DEPS = os.environ.get("POLYHEDRON_DEPS_DIR", os.path.join(REPO, "build", "deps"))
HAVE = (os.path.exists(os.path.join(BUILD, "plugin", "polyhedronplugin.so"))
        and os.path.exists(os.path.join(DEPS, "install", "bin", "lmp")))
pytestmark = [pytest.mark.skipif(not HAVE, reason="LAMMPS or the plugin is not built"),
              pytest.mark.filterwarnings("ignore::DeprecationWarning")]

A, NN = 0.005, 6
C = 2700 * 1.25e-7 * 921
H = 0.86 * 240 * A
DT = 0.4 * C / (2 * H)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("real")
    p = subprocess.run([os.path.join(REPO, "bin", "lmp"), "-in", os.path.join(REPO, "tests", "python", "decks",
                        "post_real.in"), "-var", "out", str(out), "-log", str(out / "log.lammps")],
                       cwd=str(out), capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, POLYHEDRON_BUILD_DIR=BUILD, POLYHEDRON_DEPS_DIR=DEPS))
    if p.returncode != 0 and "Unrecognized" in p.stdout and "POLYHEDRON_BUILD_DIR" not in os.environ:
        pytest.skip("the default build (%s) lacks the #4 styles; set POLYHEDRON_BUILD_DIR" % BUILD)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    m = re.search(r"REAL_STATS stack Z=(\S+) Zr=(\S+) iso=(\S+) Amean=(\S+) lat Nc=(\S+) Z=(\S+) Zr=(\S+) "
                  r"iso=(\S+) Amean=(\S+)", p.stdout)
    assert m, p.stdout[-2000:]
    return out, [float(x) for x in m.groups()]


def test_real_heat_flow_etc_and_relaxation(run):
    out, _ = run
    s = heat.load_series(str(out / "heat.txt"), "f_h[2]", "f_h[1]", dt=DT)
    r = heat.etc(s, H=(NN - 1) * A * (1 - 1e-4), A=A * A, dT=100.0)
    assert r["steady"]
    assert r["lambda_eff"] == pytest.approx(0.86 * 240 * (1 - 1e-4), rel=1e-10)
    assert s.q_top[-1] == pytest.approx(H * 100 / (NN - 1), rel=1e-12)
    rel = heat.relaxation(s)
    mu1 = H / C * 2 * (1 - math.cos(math.pi / (NN - 1)))
    assert rel["tau1"] == pytest.approx(-DT / math.log(1 - DT * mu1), rel=1e-6)
    assert rel["relaxed"] and rel["continued_1p5"]
    # the log's thermo table (Time column) gives the same series and answers
    g = heat.load_series(str(out / "log.lammps"), "f_h[2]", "f_h[1]", time_col="Time")
    assert len(g.t) == len(s.t) and np.allclose(g.t, s.t, rtol=1e-12)
    assert np.allclose(g.q_top, s.q_top, rtol=1e-12, atol=1e-12)
    assert heat.relaxation(g)["t_relax"] == pytest.approx(rel["t_relax"], rel=1e-12)


def test_real_profile(run):
    out, _ = run
    r = profiles.analyse(str(out / "profile.txt"), bounds=(-0.0025, 0.0275))
    assert r["steps"] == [1000] and r["n_slices"] == 6
    # exact: cube k (centre z_k = k a (1-1e-4), T_k = 20 k) overlaps slice [lo, hi) by a^2 * length
    zc = np.arange(NN) * A * (1 - 1e-4)
    Tk = 100.0 * np.arange(NN) / (NN - 1)
    box_area = 0.02 * 0.02
    for s, (lo, hi) in enumerate(zip(r["z_lo"], r["z_hi"])):
        ov = np.clip(np.minimum(hi, zc + A / 2) - np.maximum(lo, zc - A / 2), 0, None) * A * A
        assert r["svf"][s] == pytest.approx(ov.sum() / (box_area * (hi - lo)), rel=1e-9)
        assert r["T"][s] == pytest.approx(np.sum(ov * Tk) / ov.sum(), rel=1e-9, abs=1e-9)
    assert r["solid_fraction"] == pytest.approx(NN * A ** 3 / (box_area * 0.03), rel=1e-12)


def test_real_contacts_match_the_compute(run):
    out, v = run
    st = contacts.analyse(str(out / "stack.dump"), natoms=NN + 1)
    assert st["n_contacts"] == NN - 1 and st["isotropy"] == 0.0
    assert st["Z"] == pytest.approx(v[0], rel=1e-12) and st["Z_no_rattlers"] == v[1] == 0.0
    assert st["mean_contact_area"] == pytest.approx(v[3], rel=1e-12)
    assert st["theta_hist"]["counts"][0] == 2 * (NN - 1)
    la = contacts.analyse(str(out / "lat.dump"), natoms=27)
    assert la["n_contacts"] == int(v[4]) == 158
    assert la["Z"] == pytest.approx(v[5], rel=1e-12) and la["Z_no_rattlers"] == pytest.approx(v[6], rel=1e-12)
    assert la["isotropy"] == pytest.approx(v[7], abs=1e-12) and la["isotropy"] == pytest.approx(1.0, abs=1e-12)
    assert la["mean_contact_area"] == pytest.approx(v[8], rel=1e-12)
    d = 0.1 * A
    assert la["mean_contact_area"] == pytest.approx((54 * A * A + 72 * math.sqrt(2) * d * A
                                                     + 32 * math.sqrt(3) * d * d) / 158, rel=1e-9)


def test_real_hdf5_matches_the_text_outputs(run, tmp_path):
    """The same deck with fix hdf5/polyhedron (skipped when the plugin lacks it): the profile computed
    here by exact clipping from the frame equals compute polyhedron/profile's, and the frame's contacts
    are the two dump local files' rows together."""
    out, _ = run
    p = subprocess.run([os.path.join(REPO, "bin", "lmp"), "-in", os.path.join(REPO, "tests", "python", "decks",
                        "post_real.in"), "-var", "out", str(tmp_path), "-var", "h5", "yes", "-log", "none"],
                       cwd=str(tmp_path), capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, POLYHEDRON_BUILD_DIR=BUILD, POLYHEDRON_DEPS_DIR=DEPS))
    if "Unrecognized fix style 'hdf5/polyhedron'" in p.stdout:
        pytest.skip("the plugin has no fix hdf5/polyhedron")
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    ref = profiles.analyse(str(out / "profile.txt"), bounds=(-0.0025, 0.0275))
    got = profiles.analyse(str(tmp_path / "real.h5"), delta=A, bounds=(-0.0025, 0.0275))
    assert got["steps"] == [1000]
    assert np.allclose(got["svf"], ref["svf"], rtol=1e-10, atol=0)
    assert np.allclose(got["T"], ref["T"], rtol=1e-10, atol=1e-10)
    assert got["ncontacts"] == ref["ncontacts"] and np.allclose(got["area"], ref["area"], rtol=1e-12)
    c = contacts.analyse(str(tmp_path / "real.h5"))
    assert c["natoms"] == 34 and c["n_contacts"] == 158 + NN - 1
    la = contacts.analyse(str(out / "lat.dump"))
    st = contacts.analyse(str(out / "stack.dump"))
    assert c["total_contact_area"] == pytest.approx(la["total_contact_area"] + st["total_contact_area"], rel=1e-12)
