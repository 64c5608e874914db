"""python/post contacts: isotropy, theta histogram, area vs height and coordination on synthetic dump
local files of compute polyhedron/contact's 14 columns, with known answers:
 - isotropic: the three axes of a random rotation, equal areas (and a second copy with other areas):
   F = I/3, isotropy 1;
 - chain: normals all along z: F = diag(0, 0, 1), isotropy 0; a path has no 2-core: Z' = 0;
 - square: a 4-cycle with both diagonals + a pendant + (via --natoms) an isolated particle: N = 6,
   N_c = 7, Z = 14/6; without rattlers (K = 2) N' = 4, N_c' = 6, Z' = 3 (compute_contact_stats.in).
"""
import json
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "python"))

from post import contacts  # noqa: E402
from post.cli import main  # noqa: E402
from post.io import PostError  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")
NAMES = ["c_cont[%d]" % k for k in range(1, 15)]


def rows(pairs, normals, areas, cz=None, th=None):
    out = []
    for k, ((i, j), n, a) in enumerate(zip(pairs, normals, areas)):
        c = [0.0, 0.0, cz[k] if cz is not None else 0.0]
        ti, tj = th[k] if th is not None else (0.0, 0.0)
        out.append([i, j, 1e-3 * a, a, n[0], n[1], n[2], c[0], c[1], c[2], ti, tj, 0.0, 1.2 * a])
    return out


def write_dump(path, snapshots, names=NAMES):
    with open(path, "w") as fh:
        for step, rr in snapshots:
            fh.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ENTRIES\n%d\n" % (step, len(rr)))
            fh.write("ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ENTRIES %s \n" % " ".join(names))
            for r in rr:
                fh.write(" ".join("%.17g" % v if isinstance(v, float) else str(v) for v in r) + "\n")
    return str(path)


def rotation(seed=3):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q


def test_isotropic_set_scores_one(tmp_path):
    R = rotation()
    normals = [R[:, 0], R[:, 1], R[:, 2], -R[:, 0], R[:, 1], R[:, 2]]
    areas = [2.0, 2.0, 2.0, 0.5, 0.5, 0.5]
    f = write_dump(tmp_path / "iso.dump", [(0, rows([(1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)], normals, areas))])
    r = contacts.analyse(f, natoms=4)
    assert r["isotropy"] == pytest.approx(1.0, abs=1e-12)
    assert np.allclose(r["fabric"], np.eye(3) / 3, atol=1e-14)
    assert r["mean_contact_area"] == pytest.approx(1.25)
    assert r["n_contacts"] == 6 and r["Z"] == pytest.approx(3.0)
    assert r["mean_surface_area"] == pytest.approx(1.5)


def test_vertical_chain_scores_zero(tmp_path):
    n = 5
    pairs = [(k, k + 1) for k in range(1, n)]
    cz = [0.01 * k for k in range(1, n)]          # contacts at 0.01, 0.02, 0.03, 0.04
    f = write_dump(tmp_path / "chain.dump",
                   [(0, rows(pairs, [(0, 0, 1)] * 4, [1.0] * 4)),
                    (500, rows(pairs, [(0, 0, 1)] * 4, [1.0, 2.0, 3.0, 4.0], cz=cz, th=[(0, 0)] * 4))])
    r = contacts.analyse(f, natoms=7, dz=0.01, zrange=(0.0, 0.05))
    assert r["step"] == 500 and r["steps_in_file"] == 2
    assert r["isotropy"] == 0.0
    assert np.allclose(r["fabric"], np.diag([0, 0, 1.0]), atol=0)
    assert r["Z"] == pytest.approx(8 / 7) and r["Z_no_rattlers"] == 0.0 and r["n_no_rattlers"] == 0
    assert r["n_rattlers"] == 7
    h = r["area_vs_height"]          # bins [0,.01) [.01,.02) ...: contact k (area k) in bin k
    assert h["count"] == [0, 1, 1, 1, 1]
    assert h["mean_area"][0] is None and h["mean_area"][1:] == pytest.approx([1, 2, 3, 4])
    assert r["theta_hist"]["counts"][0] == 8 and sum(r["theta_hist"]["counts"]) == 8
    r0 = contacts.analyse(f, natoms=7, step=0)
    assert r0["step"] == 0 and r0["mean_contact_area"] == 1.0


def test_coordination_without_rattlers(tmp_path):
    # a 2x2 square: 4 face + 2 diagonal (edge) contacts, plus particle 5 on particle 4 (the rattler);
    # particle 6 touches nothing
    pairs = [(1, 2), (3, 4), (1, 3), (2, 4), (1, 4), (2, 3), (4, 5)]
    f = write_dump(tmp_path / "sq.dump", [(0, rows(pairs, [(1, 0, 0)] * 7, [1.0] * 7))])
    r = contacts.analyse(f, natoms=6)
    assert r["n_contacts"] == 7 and r["Z"] == pytest.approx(14 / 6)
    assert r["n_no_rattlers"] == 4 and r["n_contacts_no_rattlers"] == 6
    assert r["Z_no_rattlers"] == pytest.approx(3.0) and r["n_rattlers"] == 2
    r4 = contacts.analyse(f, natoms=6, rattler=4)     # K = 4: every particle has <= 3: nothing left
    assert r4["Z_no_rattlers"] == 0.0
    ids, alive = contacts.kcore([1, 2, 3], [2, 3, 1], 2)  # a triangle is its own 2-core
    assert list(ids) == [1, 2, 3] and alive.all()


def test_theta_histogram_known_counts(tmp_path):
    th = [(0.0, 90.0), (44.9, 45.0), (12.0, 89.0)]
    f = write_dump(tmp_path / "th.dump", [(0, rows([(1, 2), (2, 3), (3, 4)], [(1, 0, 0)] * 3, [1.0] * 3, th=th))])
    r = contacts.analyse(f, theta_bin=15.0)
    h = r["theta_hist"]
    assert h["edges"] == [0, 15, 30, 45, 60, 75, 90]
    assert h["counts"] == [2, 0, 1, 1, 0, 2]          # 90 falls in the last, closed bin
    assert sum(c * 15 for c in h["density_per_deg"]) == pytest.approx(1.0)
    assert r["theta_mean"] == pytest.approx(sum(a + b for a, b in th) / 6)
    assert r["Z"] is None and any("Z" in s for s in r["skipped"])


def test_subset_columns_and_overrides(tmp_path):
    # the doc's example dump: c_c[1] ... c_c[7] c_c[11] c_c[13] (no centroid, no theta_j)
    names = ["c_c[%d]" % k for k in (1, 2, 3, 4, 5, 6, 7, 11, 13)]
    rr = [[1, 2, 1e-3, 1.0, 0, 0, 1, 10.0, 0.0]]
    f = write_dump(tmp_path / "sub.dump", [(0, rr)], names)
    r = contacts.analyse(f, natoms=2)
    assert r["isotropy"] == 0.0 and "area_vs_height" not in r and "theta_hist" not in r
    assert len(r["skipped"]) == 2
    # other names mapped by --col
    names = ["id1", "id2", "A", "n1", "n2", "n3"]
    f = write_dump(tmp_path / "own.dump", [(0, [[1, 2, 3.0, 1, 0, 0], [2, 3, 1.0, 0, 1, 0]])], names)
    r = contacts.analyse(f, natoms=3, overrides={"i": "id1", "j": "id2", "area": "A", "nx": "n1",
                                                  "ny": "n2", "nz": "n3"})
    assert r["isotropy"] == 0.0 and r["fabric"][0][0] == pytest.approx(0.75)


def test_errors_name_file_and_column(tmp_path, capsys):
    f = write_dump(tmp_path / "few.dump", [(0, [[1, 2, 0.1]])], ["c_c[1]", "c_c[2]", "c_c[3]"])
    with pytest.raises(PostError, match=r"few.dump: missing columns for area nx ny nz .*c_c\[4\]"):
        contacts.analyse(f)
    assert main(["contacts", f, "--natoms", "2"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("poly-post contacts: error:") and "few.dump" in err and "c_c[4]" in err
    g = write_dump(tmp_path / "ok.dump", [(0, rows([(1, 2)], [(0, 0, 1)], [1.0]))])
    assert main(["contacts", g, "--col", "area=c_cont[99]"]) == 1
    assert "ok.dump: no column 'c_cont[99]' (given for area)" in capsys.readouterr().err
    assert main(["contacts", g, "--step", "7"]) == 1
    assert "ok.dump: no snapshot at step 7; steps are 0" in capsys.readouterr().err
    assert main(["contacts", g, "--natoms", "1"]) == 1
    assert "--natoms 1 is less than the 2 particles" in capsys.readouterr().err
    h = tmp_path / "atoms.dump"
    h.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\n")
    assert main(["contacts", str(h)]) == 1
    assert "a per-atom dump" in capsys.readouterr().err


def test_cli_contacts_outputs(tmp_path, capsys):
    f = write_dump(tmp_path / "c.dump", [(0, rows([(1, 2), (2, 3)], [(0, 0, 1), (1, 0, 0)], [1.0, 1.0],
                                                  cz=[0.005, 0.015], th=[(0, 0), (90, 90)]))])
    log = tmp_path / "log.lammps"
    log.write_text("Loop time of 0.1 on 1 procs for 0 steps with 5 atoms\n")
    rc = main(["contacts", f, "--natoms-from", str(log), "--shape", "cube", "--outdir", str(tmp_path / "o")])
    assert rc == 0
    d = json.load(open(tmp_path / "o" / "cube_contacts.json"))
    assert d["natoms"] == 5 and d["Z"] == pytest.approx(0.8) and d["isotropy"] == 0.0
    assert d["command"] == "contacts" and d["shape"] == "cube"
    for suffix in ("_contacts_theta.csv", "_contacts_height.csv", "_contacts.png"):
        assert (tmp_path / "o" / ("cube" + suffix)).exists()
    assert "2 contacts" in capsys.readouterr().out
