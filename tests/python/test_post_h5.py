"""python/post on a synthetic file in the layout of fix hdf5/polyhedron (docs/styles/fix_hdf5_polyhedron.rst),
with known answers:

Box 4 x 4 x 4 (A = 16), slices of 0.4:
 - atom 1: unit cube, axis-aligned, centre z = 1.25, T = 10: slab volume = overlap length;
 - atom 2: unit cube rotated 45 degrees about x, centre z = 2.85, T = 30: vol below offset s is
   (h + s)^2 for -h < s < 0 and 1 - (h - s)^2 for 0 <= s < h, h = sqrt(2)/2;
 - atom 3: sphere of volume 1 at z = 0.9, T = 50: pi [r^2 u - u^3/3] between slab ends u;
 - atom 4: compound of two unit cubes at body z = -0.75, +0.75 (disjoint), centre z = 2.6, rotated
   180 degrees about x (the pieces swap), T = 70.
 - contacts: two, at c_z = 0.5 (area 2) and 1.3 (area 4), normals x and z; natoms = 4 from the frame.
 - a later frame without complete = 1 is ignored.
"""
import math
import os
import sys

import numpy as np
import pytest

h5py = pytest.importorskip("h5py")
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "python"))

from post import contacts, h5, profiles  # noqa: E402
from post.cli import main  # noqa: E402
from post.io import PostError  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")
CUBE = np.array([[x, y, z] for x in (-.5, .5) for y in (-.5, .5) for z in (-.5, .5)])
R_S = (3 / (4 * math.pi)) ** (1 / 3)


def write_h5(path):
    with h5py.File(path, "w") as f:
        s = f.create_group("shapes")
        s.create_dataset("type_shape", data=np.array([1, 2, 3], dtype=np.int64))
        g = s.create_group("1")
        g.attrs.update(kind="convex", npieces=1, volume=1.0)
        g.create_dataset("piece0_vertices", data=CUBE)
        g = s.create_group("2")
        g.attrs.update(kind="sphere", npieces=1, volume=1.0, radius=R_S)   # the documented attribute
        g = s.create_group("3")
        g.attrs.update(kind="compound", npieces=2, volume=2.0)
        g.create_dataset("piece0_vertices", data=CUBE + [0, 0, -0.75])
        g.create_dataset("piece1_vertices", data=CUBE + [0, 0, 0.75])
        fr = f.create_group("frames")
        c45, s45 = math.cos(math.pi / 8), math.sin(math.pi / 8)
        for step, complete in ((100, 1), (200, 0)):
            g = fr.create_group("%09d" % step)
            g["id"] = np.array([1, 2, 3, 4])
            g["type"] = np.array([1, 1, 2, 3], dtype=np.int32)
            g["x"] = np.array([[-1, -1, 1.25], [1, 1, 2.85], [1, -1, 0.9], [-1, 1, 2.6]])
            g["quat"] = np.array([[1, 0, 0, 0], [c45, s45, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0.0]])
            g["temperature"] = np.array([10, 30, 50, 70.0])
            c = g.create_group("contacts")
            c["i"], c["j"] = np.array([1, 3]), np.array([3, 4])
            c["volume"] = np.array([0.1, 0.2])
            c["area"] = np.array([2.0, 4.0])
            c["normal"] = np.array([[1, 0, 0], [0, 0, 1.0]])
            c["centroid"] = np.array([[0, 0, 0.5], [0, 0, 1.3]])
            c["theta_i"], c["theta_j"] = np.array([90, 0.0]), np.array([90, 0.0])
            c["heatflow"], c["surface_area"] = np.zeros(2), np.array([2.0, 4.0])
            g.attrs.update(step=step, time=step * 1e-3, natoms=4, ncontacts=2, box=[0, 0, 0, 4, 4, 4.0])
            if complete:
                g.attrs["complete"] = 1
    return str(path)


def exact_slabs(edges):
    h = math.sqrt(2) / 2

    def cube(z0, lo, hi):
        return max(0.0, min(hi, z0 + .5) - max(lo, z0 - .5))

    def rot(s):
        if s <= -h:
            return 0.0
        if s < 0:
            return (h + s) ** 2
        if s < h:
            return 1 - (h - s) ** 2
        return 1.0

    def sph(u):
        u = min(max(u, -R_S), R_S)
        return math.pi * (R_S ** 2 * u - u ** 3 / 3)

    vols = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        v = [cube(1.25, lo, hi), rot(hi - 2.85) - rot(lo - 2.85), sph(hi - 0.9) - sph(lo - 0.9),
             cube(1.85, lo, hi) + cube(3.35, lo, hi)]
        vols.append(v)
    return np.array(vols)


def test_volume_below_clips_exactly():
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(30, 3))
    from scipy.spatial import ConvexHull
    full = ConvexHull(pts).volume
    for hgt in (-0.5, 0.0, 0.3):
        a, b = h5.volume_below(pts, hgt), h5.volume_below(-pts, -hgt)   # the two halves
        assert a + b == pytest.approx(full, rel=1e-12)
    assert h5.volume_below(CUBE, 0.25) == pytest.approx(0.75, rel=1e-14)


def test_h5_profile_known_slabs(tmp_path):
    f = write_h5(tmp_path / "bed.h5")
    r = profiles.analyse(f, delta=0.4)
    assert r["steps"] == [100] and r["n_slices"] == 10
    edges = np.append(r["z_lo"], r["z_hi"][-1])
    assert edges == pytest.approx(np.linspace(0, 4, 11))
    V = exact_slabs(edges)
    T = np.array([10, 30, 50, 70.0])
    assert np.allclose(r["svf"], V.sum(1) / (16 * 0.4), rtol=1e-12, atol=1e-15)
    m = V.sum(1) > 0
    assert np.allclose(np.array(r["T"])[m], (V @ T)[m] / V.sum(1)[m], rtol=1e-12)
    assert r["solid_fraction"] == pytest.approx(5.0 / 64, rel=1e-12)        # 5 unit volumes in 64
    assert r["ncontacts"][1] == 1 and r["ncontacts"][3] == 1 and r["area"][3] == 4.0
    assert r["nparticles"] == [0, 0, 1, 1, 0, 0, 1, 1, 0, 0]     # centroids 0.9, 1.25, 2.6, 2.85


def test_h5_contacts_and_errors(tmp_path, capsys):
    f = write_h5(tmp_path / "bed.h5")
    r = contacts.analyse(f)
    assert r["step"] == 100 and r["natoms"] == 4 and r["Z"] == pytest.approx(1.0)
    assert r["natoms_source"] == "frame attribute natoms"
    F = np.array(r["fabric"])
    assert np.allclose(F, np.diag([2 / 6, 0, 4 / 6])) and r["isotropy"] == 0.0
    with pytest.raises(PostError, match=r"bed.h5: no complete frame at step 200; steps are 100"):
        contacts.analyse(f, step=200)
    assert main(["profiles", f, "--average-from", "0"]) == 1
    assert "--average-from is for fix ave/time files" in capsys.readouterr().err
    assert main(["profiles", f, "--delta", "0.4", "--shape", "cube", "--outdir", str(tmp_path), "-q"]) == 0
    assert (tmp_path / "cube_profiles.png").exists()
