#!/usr/bin/env python3
"""Checks of the files of fix hdf5/polyhedron (tests/lammps/hdf5.cmake), plain asserts (pytest style).

  hdf5_check.py check FILE.h5 REF --frames 0,20,40,60 [--np N]
      layout, attributes, shapes of every dataset, values against the numbers the deck printed
      (REF: ATOM and CONTACTS lines), contact counts, and the XDMF sidecar against the data
  hdf5_check.py same A.h5 B.h5          the same frames and data (rows sorted by atom ID / contact pair)
  hdf5_check.py crash FILE.h5 --frames 0,20    opens, holds exactly these complete frames, XDMF consistent
  hdf5_check.py restart APPENDED.h5 STRAIGHT.h5 NEW.h5 --at 40
      the appended file holds the straight run's frames; the append-no file only those from --at on
  hdf5_check.py killparent              SIGKILL the lmp process that runs this (a crash mid-run)
"""
import argparse
import os
import signal
import sys
import xml.etree.ElementTree as ET

import numpy as np

ATOM_SETS = {"id": (1, "i"), "type": (1, "i"), "x": (3, "f"), "image": (3, "i"), "quat": (4, "f"),
             "v": (3, "f"), "angmom": (3, "f"), "temperature": (1, "f"), "heatflow": (1, "f")}
CONTACT_SETS = {"i": (1, "i"), "j": (1, "i"), "volume": (1, "f"), "area": (1, "f"), "normal": (3, "f"),
                "centroid": (3, "f"), "theta_i": (1, "f"), "theta_j": (1, "f"), "heatflow": (1, "f"),
                "surface_area": (1, "f")}


def h5open(path):
    import h5py
    return h5py.File(path, "r")


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def close(a, b, rtol=1e-12, atol=0.0, what=""):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape, f"{what}: shape {a.shape} != {b.shape}"
    scale = np.maximum(np.abs(a), np.abs(b))
    bad = np.abs(a - b) > rtol * scale + atol
    assert not bad.any(), f"{what}: {a[bad][:5]} != {b[bad][:5]} (rtol {rtol})"


def complete_frames(f):
    return sorted((int(g.attrs["step"]), name) for name, g in f["frames"].items() if "complete" in g.attrs)


def check_frame_layout(g, ncontacts_expected=None):
    n = int(g.attrs["natoms"])
    for name, (ncols, kind) in ATOM_SETS.items():
        d = g[name]
        want = (n,) if ncols == 1 else (n, ncols)
        assert d.shape == want, f"{g.name}/{name}: shape {d.shape}, want {want}"
        assert d.dtype.kind == kind, f"{g.name}/{name}: dtype {d.dtype}"
    ids = g["id"][()]
    assert len(np.unique(ids)) == n, f"{g.name}: duplicate atom IDs"
    q = g["quat"][()]
    close(np.sum(q * q, axis=1), np.ones(n), 1e-12, 0, f"{g.name}: |q|")
    if "contacts" in g:
        c = g["contacts"]
        nc = int(g.attrs["ncontacts"])
        for name, (ncols, kind) in CONTACT_SETS.items():
            d = c[name]
            want = (nc,) if ncols == 1 else (nc, ncols)
            assert d.shape == want, f"{c.name}/{name}: shape {d.shape}, want {want}"
            assert d.dtype.kind == kind, f"{c.name}/{name}: dtype {d.dtype}"
        i, j = c["i"][()], c["j"][()]
        assert (i < j).all(), f"{c.name}: i < j violated"
        assert len({(a, b) for a, b in zip(i, j)}) == nc, f"{c.name}: a contact listed twice"
        assert set(i) | set(j) <= set(ids), f"{c.name}: contact of an atom not in the frame"
        nrm = c["normal"][()]
        if nc:
            close(np.linalg.norm(nrm, axis=1), np.ones(nc), 1e-12, 0, f"{c.name}: |n|")
            assert (c["volume"][()] > 0).all() and (c["area"][()] > 0).all()
        if ncontacts_expected is not None:
            assert nc == ncontacts_expected
    return n


def check_xdmf(h5path, frames_expected):
    """Every DataItem names an existing dataset with the dimensions and number type the XML states."""
    xmf = os.path.splitext(h5path)[0] + ".xmf"
    root = ET.parse(xmf).getroot()
    assert root.tag == "Xdmf"
    domain = root.find("Domain")
    assert domain is not None
    base = os.path.dirname(os.path.abspath(xmf))
    nitems = 0
    with h5open(h5path) as f:
        times = {name: float(f["frames"][name].attrs["time"]) for _, name in complete_frames(f)}
        collections = domain.findall("Grid")
        names = [c.get("Name") for c in collections]
        assert "particles" in names, f"{xmf}: no particles collection ({names})"
        for coll in collections:
            assert coll.get("GridType") == "Collection" and coll.get("CollectionType") == "Temporal"
            grids = coll.findall("Grid")
            if coll.get("Name") == "particles":
                steps = sorted(int(g.get("Name").split("_")[-1]) for g in grids)
                assert steps == sorted(frames_expected), f"{xmf}: particle grids {steps} != {frames_expected}"
            for grid in grids:
                frame = grid.get("Name").split("_")[-1]
                assert frame in times, f"{xmf}: grid {grid.get('Name')} for a frame that is not complete"
                assert abs(float(grid.find("Time").get("Value")) - times[frame]) <= 1e-12 * max(1.0, times[frame])
                topo = grid.find("Topology")
                assert topo.get("TopologyType") == "Polyvertex"
                nel = int(topo.get("NumberOfElements"))
                geo = grid.find("Geometry")
                assert geo.get("GeometryType") == "XYZ"
                items = [(geo, geo.find("DataItem"))] + [(a, a.find("DataItem")) for a in grid.findall("Attribute")]
                for owner, item in items:
                    assert item.get("Format") == "HDF"
                    fname, path = item.text.strip().split(":", 1)
                    assert os.path.abspath(os.path.join(base, fname)) == os.path.abspath(h5path), item.text
                    assert path in f, f"{xmf}: {path} is not in {h5path}"
                    d = f[path]
                    dims = tuple(int(v) for v in item.get("Dimensions").split())
                    assert d.shape == dims, f"{path}: shape {d.shape} != XML {dims}"
                    assert dims[0] == nel, f"{path}: {dims[0]} rows, topology {nel} elements"
                    kind = {"Float": "f", "Int": "i"}[item.get("NumberType")]
                    assert d.dtype.kind == kind and d.dtype.itemsize == int(item.get("Precision")), \
                        f"{path}: {d.dtype} vs XML {item.get('NumberType')} {item.get('Precision')}"
                    if owner.tag == "Attribute":
                        ncomp = {"Scalar": 1, "Vector": 3, "Matrix": dims[-1]}[owner.get("AttributeType")]
                        assert (dims[1] if len(dims) > 1 else 1) == ncomp, f"{path}: {owner.get('AttributeType')}"
                    else:
                        assert dims[1:] == (3,)
                    nitems += 1
    return nitems


def cmd_check(a):
    frames = [int(s) for s in a.frames.split(",")]
    with h5open(a.file) as f:
        # file attributes
        at = {k: text(v) if isinstance(v, (bytes, str)) else v for k, v in f.attrs.items()}
        for k in ("format", "format_version", "units", "lammps_version", "plugin_version", "plugin_git",
                  "hdf5_version", "timestep", "nevery", "position", "created"):
            assert k in at, f"file attribute {k} missing"
        assert at["format"] == "polyhedron-hdf5" and at["units"] == "si" and at["nevery"] == 20
        assert at["lammps_version"] == "29 Sep 2021", at["lammps_version"]
        assert int(at["nprocs"]) == a.np
        # shapes: cube and hexp with their volume and serialised form
        s = f["shapes"]
        assert int(s.attrs["nshapes"]) == 2
        names = sorted(text(s[k].attrs["name"]) for k in ("1", "2"))
        assert names == ["cube", "hexp"], names
        for k in ("1", "2"):
            close(s[k].attrs["volume"], 1.25e-7, 1e-12, 0, "shape volume")
            ser = text(s[k]["serialised"][0])
            assert ser.startswith("pshape1,"), ser[:20]
            v = s[k]["piece0_vertices"][()]
            assert v.ndim == 2 and v.shape[1] == 3 and v.shape[0] >= 4
        assert list(s["type_shape"][()]) in ([1, 2], [2, 1])
        close(s["type_density"][()], [2700, 2700], 1e-15, 0, "density")
        # deck parameters: the attributes keyword and the LAMMPS variables
        p = f["parameters"]
        assert text(p.attrs["deck"]) == "hdf5_bed.in" and text(p.attrs["kv"]) == "1.6e8"
        var = p["variables"].attrs
        close(var["alpha"], 0.86, 0, 0, "variable alpha")
        assert text(var["tag"]) == "hdf5-test" and text(var["case"]) == "run"
        assert text(var["stopnow"]) == "step>=30", "an equal-style formula is stored as written"
        sty = p["variable_styles"].attrs
        assert text(sty["alpha"]) == "equal" and text(sty["tag"]) == "string" and text(sty["case"]) == "index"
        # frames
        got = complete_frames(f)
        assert [st for st, _ in got] == frames, f"frames {got}, want {frames}"
        for st, name in got:
            g = f["frames"][name]
            assert name == f"{st:09d}"
            close(g.attrs["time"], st * 1e-5, 1e-12, 0, "frame time")
            assert check_frame_layout(g) == 48
        # values against the deck's printout
        ref = [ln.split() for ln in open(a.ref) if ln.strip() and not ln.startswith("#")]
        natom = ncontact = 0
        for r in ref:
            if r[0] == "ATOM":
                g = f["frames"][f"{int(r[1]):09d}"]
                ids = g["id"][()]
                row = int(np.nonzero(ids == int(r[2]))[0][0])
                vals = [float(t) for t in r[3:]]
                close(g["x"][row], vals[0:3], 1e-15, 0, f"x of atom {r[2]}")
                close(g["v"][row, 0], vals[3], 1e-15, 0, f"vx of atom {r[2]}")
                close(g["quat"][row], vals[4:8], 1e-15, 0, f"quat of atom {r[2]}")
                close(g["temperature"][row], vals[8], 1e-15, 0, f"T of atom {r[2]}")
                close(g["heatflow"][row], vals[9], 1e-15, 0, f"heatflow of atom {r[2]}")
                natom += 1
            elif r[0] == "CONTACTS":
                c = f["frames"][f"{int(r[1]):09d}"]["contacts"]
                assert c["i"].shape[0] == int(r[2]), f"step {r[1]}: {c['i'].shape[0]} contacts, compute {r[2]}"
                close(np.sum(c["area"][()]), float(r[3]), 1e-12, 0, f"sum of areas at {r[1]}")
                close(np.sum(c["heatflow"][()]), float(r[4]), 1e-12, 0, f"sum of heat flows at {r[1]}")
                ncontact += 1
        assert natom == 4 and ncontact == 2, (natom, ncontact)
    nitems = check_xdmf(a.file, frames)
    print(f"HDF5_CHECK_OK {a.file}: frames {frames}, {natom} atoms and {ncontact} contact counts match "
          f"the deck, {nitems} XDMF data items match the file")


def sorted_frame(g):
    o = np.argsort(g["id"][()])
    out = {k: g[k][()][o] for k in ATOM_SETS}
    if "contacts" in g:
        c = g["contacts"]
        i, j = c["i"][()], c["j"][()]
        oc = np.lexsort((j, i))
        out.update({"c_" + k: c[k][()][oc] for k in CONTACT_SETS})
    return out


def cmd_same(a):
    with h5open(a.a) as fa, h5open(a.b) as fb:
        sa, sb = complete_frames(fa), complete_frames(fb)
        assert sa == sb, f"frames {sa} != {sb}"
        worst = 0.0
        for _, name in sa:
            da, db = sorted_frame(fa["frames"][name]), sorted_frame(fb["frames"][name])
            assert da.keys() == db.keys()
            for k in da:
                if da[k].dtype.kind == "i":
                    assert np.array_equal(da[k], db[k]), f"{name}/{k} differs"
                else:
                    # 1 and 2 ranks sum forces in another order: agreement to round-off
                    close(da[k], db[k], 1e-9, 1e-12 * max(1.0, np.abs(da[k]).max(initial=0)), f"{name}/{k}")
                    d = np.abs(da[k] - db[k]).max(initial=0) / max(np.abs(da[k]).max(initial=0), 1e-300)
                    worst = max(worst, d)
    print(f"HDF5_SAME_OK {len(sa)} frames, max relative difference {worst:.3g}")


def cmd_crash(a):
    frames = [int(s) for s in a.frames.split(",")]
    with h5open(a.file) as f:
        got = complete_frames(f)
        assert [st for st, _ in got] == frames, f"complete frames {got}, want {frames}"
        assert sorted(f["frames"].keys()) == [n for _, n in got], "an incomplete frame is left"
        for _, name in got:
            assert check_frame_layout(f["frames"][name]) == 48
    nitems = check_xdmf(a.file, frames)
    print(f"HDF5_CRASH_OK {a.file}: frames {frames} complete and readable, {nitems} XDMF items valid")


def cmd_restart(a):
    with h5open(a.appended) as fa, h5open(a.straight) as fs, h5open(a.new) as fn:
        sa, ss, sn = complete_frames(fa), complete_frames(fs), complete_frames(fn)
        assert sa == ss, f"appended {sa} != straight {ss}"
        assert [st for st, _ in sn] == [st for st, _ in ss if st >= a.at], f"append no: {sn}"
        assert int(fa["parameters"].attrs["appended_at_step_1"]) == a.at
        worst = 0.0
        for _, name in ss:
            da, db = sorted_frame(fa["frames"][name]), sorted_frame(fs["frames"][name])
            for k in da:
                if k == "heatflow" and int(name) == a.at:
                    # the per-atom flow of the restart step is fix heat/polyhedron's setup value
                    # (recomputed from the updated temperatures), not the one of the step's end
                    continue
                close(da[k], db[k], 1e-12, 0.0, f"{name}/{k}")
                worst = max(worst, np.abs(da[k] - db[k]).max(initial=0) / max(np.abs(db[k]).max(initial=0), 1e-300))
        # the append-no run also has contacts no: particles only
        assert text(fn.attrs["contacts"]) == "no"
        assert all("contacts" not in fn["frames"][name] for _, name in sn)
    check_xdmf(a.appended, [st for st, _ in ss])
    check_xdmf(a.new, [st for st, _ in sn])
    grids = [g.get("Name") for g in ET.parse(os.path.splitext(a.new)[0] + ".xmf").getroot().find("Domain")]
    assert grids == ["particles"], grids
    print(f"HDF5_RESTART_OK appended frames {[st for st, _ in sa]} = straight run (max rel diff {worst:.3g}), "
          f"append no: {[st for st, _ in sn]}")


def cmd_killparent(_):
    pid = os.getppid()
    while pid > 1:
        with open(f"/proc/{pid}/comm") as fh:
            comm = fh.read().strip()
        if comm == "lmp":
            sys.stdout.flush()
            os.kill(pid, signal.SIGKILL)
            return
        with open(f"/proc/{pid}/stat") as fh:
            pid = int(fh.read().rsplit(")", 1)[1].split()[1])
    sys.exit("killparent: no lmp process among the ancestors")


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("check")
    p.add_argument("file")
    p.add_argument("ref")
    p.add_argument("--frames", required=True)
    p.add_argument("--np", type=int, default=1)
    p = sub.add_parser("same")
    p.add_argument("a")
    p.add_argument("b")
    p = sub.add_parser("crash")
    p.add_argument("file")
    p.add_argument("--frames", required=True)
    p = sub.add_parser("restart")
    p.add_argument("appended")
    p.add_argument("straight")
    p.add_argument("new")
    p.add_argument("--at", type=int, required=True)
    sub.add_parser("killparent")
    a = ap.parse_args()
    {"check": cmd_check, "same": cmd_same, "crash": cmd_crash, "restart": cmd_restart,
     "killparent": cmd_killparent}[a.cmd](a)


if __name__ == "__main__":
    main()
