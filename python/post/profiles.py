"""Slice profiles (SPEC §1.5, §5) from compute polyhedron/profile output written by
`fix ave/time ... c_ID[*] mode vector file F`.

Columns of the compute (docs/styles/compute_polyhedron_profile.rst), one row per slice: 1 slice centre,
2 solid volume fraction, 3 mean temperature (volume-weighted), 4 mean contact area of the contacts whose
centroid lies in the slice, 5 their number, 6 number of particle centroids in the slice.
"""
import numpy as np

from .io import PostError, is_hdf5, map_columns, read_avetime_vector

COLUMNS = {"z": 1, "svf": 2, "T": 3, "area": 4, "ncontacts": 5, "nparticles": 6}
REQUIRED = ("z", "svf", "T")


def slice_edges(z, bounds=None):
    """Slice edges from the slice centres. With bounds (LO, HI): e_0 = LO, e_{k+1} = 2 c_k - e_k (exact
    for the compute's clipped slices); without: uniform slices of the median centre spacing."""
    z = np.asarray(z, float)
    if z.size == 0:
        return z
    if bounds is not None:
        e = np.empty(z.size + 1)
        e[0] = bounds[0]
        for k in range(z.size):
            e[k + 1] = 2 * z[k] - e[k]
        if abs(e[-1] - bounds[1]) > 1e-6 * max(1.0, abs(bounds[1]) + abs(bounds[0])):
            raise PostError("slice centres are not consistent with --bounds %g %g (the last edge comes "
                            "out at %g)" % (bounds[0], bounds[1], e[-1]))
        return e
    d = float(np.median(np.diff(z))) if z.size > 1 else 1.0
    return np.concatenate([z - 0.5 * d, [z[-1] + 0.5 * d]])


def analyse(path, step=None, average_from=None, bounds=None, zrange=None, compute_id=None,
            overrides=None, quiet=False, delta=0.01):
    """Profile of one block (or the mean of several) of a mode-vector file, or of one frame of a fix
    hdf5/polyhedron file (slices of delta over bounds or the box, computed here by exact clipping)."""
    if is_hdf5(path):
        from . import h5
        if average_from is not None:
            raise PostError("%s: --average-from is for fix ave/time files; give --step for an HDF5 frame" % path)
        st, arr, bounds = h5.profile(path, delta=delta, bounds=bounds, step=step, quiet=quiet)
        names, blocks = ["c_h5[%d]" % k for k in range(1, 7)], [(st, arr)]
        step = None
    else:
        names, blocks = read_avetime_vector(path, quiet=quiet)
    cid, pos = map_columns(names, path, COLUMNS, overrides or {}, compute_id)
    missing = [q for q in REQUIRED if pos[q] is None]
    if missing:
        raise PostError("%s: missing column%s for %s (compute polyhedron/profile column %s); columns "
                        "are: %s; map them with --col QUANTITY=NAME"
                        % (path, "s" if len(missing) > 1 else "", " ".join(missing),
                           " ".join("c_%s[%d]" % (cid or "ID", COLUMNS[q]) for q in missing), " ".join(names)))
    steps = [b[0] for b in blocks]
    if average_from is not None:
        use = [b for b in blocks if b[0] >= average_from]
        if not use:
            raise PostError("%s: no block at or after step %d; steps are %d ... %d"
                            % (path, average_from, steps[0], steps[-1]))
    elif step is not None:
        use = [b for b in blocks if b[0] == step]
        if not use:
            raise PostError("%s: no block at step %d; steps are %s"
                            % (path, step, " ".join(str(s) for s in steps[:20]) + (" ..." if len(steps) > 20 else "")))
    else:
        use = [blocks[-1]]
    shapes = set(b[1].shape for b in use)
    if len(shapes) != 1:
        raise PostError("%s: blocks with different row counts %s cannot be averaged" % (path, sorted(shapes)))
    arr = np.mean([b[1] for b in use], axis=0)
    col = {q: (arr[:, p] if p is not None else None) for q, p in pos.items()}
    z = col["z"]
    edges = slice_edges(z, bounds)
    thick = np.diff(edges)
    sel = np.ones(z.size, bool)
    if zrange is not None:
        sel = (z >= zrange[0]) & (z <= zrange[1])
        if not sel.any():
            raise PostError("%s: no slice centre in --zrange %g %g" % (path, zrange[0], zrange[1]))
    w = thick[sel]
    svf = col["svf"]
    bed_svf = float(np.sum(svf[sel] * w) / np.sum(w))
    # the bed's mean temperature weighted like the compute: by solid volume (svf * thickness)
    sw = svf[sel] * w
    T = col["T"]
    res = {"input": path, "compute": cid, "steps": [int(b[0]) for b in use], "n_slices": int(z.size),
           "z": z.tolist(), "z_lo": edges[:-1].tolist(), "z_hi": edges[1:].tolist(),
           "svf": svf.tolist(), "T": T.tolist(), "solid_fraction": bed_svf,
           "T_mean": float(np.sum(T[sel] * sw) / np.sum(sw)) if np.sum(sw) > 0 else None,
           "zrange": [float(z[sel][0]), float(z[sel][-1])]}
    for q in ("area", "ncontacts", "nparticles"):
        if col[q] is not None:
            res[q] = col[q].tolist()
    if col["area"] is not None and col["ncontacts"] is not None:
        nc = col["ncontacts"][sel]
        res["mean_contact_area"] = float(np.sum(col["area"][sel] * nc) / np.sum(nc)) if np.sum(nc) > 0 else None
    return res
