"""Contact statistics (SPEC §5 'Statistics') from a dump local of compute polyhedron/contact.

Columns of the compute (docs/styles/compute_polyhedron_contact.rst): 1 i, 2 j, 3 volume, 4 area A_c,
5-7 normal n, 8-10 centroid c, 11 theta_i, 12 theta_j (degrees), 13 heat flow, 14 surface area.
"""
import numpy as np

from .io import PostError, is_hdf5, map_columns, read_dump_local

COLUMNS = {"i": 1, "j": 2, "volume": 3, "area": 4, "nx": 5, "ny": 6, "nz": 7, "cx": 8, "cy": 9,
           "cz": 10, "theta_i": 11, "theta_j": 12, "heatflow": 13, "surface_area": 14}
REQUIRED = ("i", "j", "area", "nx", "ny", "nz")


def fabric(area, n):
    """F = sum A_c n (x) n / sum A_c and isotropy lambda_min / lambda_max of F (1 isotropic, 0 when every
    normal is parallel)."""
    w = np.asarray(area, float)
    n = np.asarray(n, float).reshape(-1, 3)
    if n.shape[0] == 0 or w.sum() <= 0:
        return np.zeros((3, 3)), None, [0.0, 0.0, 0.0]
    F = np.einsum("k,ki,kj->ij", w, n, n) / w.sum()
    ev = np.linalg.eigvalsh(F)
    iso = float(ev[0] / ev[-1]) if ev[-1] > 0 else None
    return F, iso, [float(x) for x in ev]


def kcore(i, j, K):
    """Iteratively removes particles with fewer than K contacts with remaining particles (the K-core of
    the contact graph, as compute polyhedron/contact's 'rattler K'). Returns (kept particle ids, mask
    of kept contacts)."""
    i = np.asarray(i, np.int64)
    j = np.asarray(j, np.int64)
    alive = np.ones(i.size, bool)
    if K <= 0:
        return np.unique(np.concatenate([i, j])), alive
    while True:
        ids, cnt = np.unique(np.concatenate([i[alive], j[alive]]), return_counts=True)
        weak = ids[cnt < K]
        if weak.size == 0:
            return ids, alive
        drop = alive & (np.isin(i, weak) | np.isin(j, weak))
        alive &= ~drop


def analyse(path, natoms=None, step=None, rattler=2, theta_bin=5.0, dz=0.01, zrange=None,
            compute_id=None, overrides=None, quiet=False):
    natoms_src = "given" if natoms is not None else None
    if is_hdf5(path):
        from . import h5
        ts, names, arr, steps, nh5 = h5.contact_table(path, step=step)
        if natoms is None:
            natoms, natoms_src = nh5, "frame attribute natoms"
    else:
        ts, names, arr, steps = read_dump_local(path, step=step, quiet=quiet)
    cid, pos = map_columns(names, path, COLUMNS, overrides or {}, compute_id)
    missing = [q for q in REQUIRED if pos[q] is None]
    if missing:
        raise PostError("%s: missing column%s for %s (compute polyhedron/contact column %s); columns "
                        "are: %s; map them with --col QUANTITY=NAME"
                        % (path, "s" if len(missing) > 1 else "", " ".join(missing),
                           " ".join("c_%s[%d]" % (cid or "ID", COLUMNS[q]) for q in missing), " ".join(names)))
    col = {q: (arr[:, p] if p is not None else None) for q, p in pos.items()}
    nc = arr.shape[0]
    area = col["area"]
    n = np.column_stack([col["nx"], col["ny"], col["nz"]])
    F, iso, ev = fabric(area, n)
    res = {"input": path, "step": ts, "steps_in_file": len(steps), "compute": cid, "n_contacts": int(nc),
           "mean_contact_area": float(area.mean()) if nc else None,
           "total_contact_area": float(area.sum()),
           "fabric": F.tolist(), "fabric_eigenvalues": ev, "isotropy": iso, "skipped": []}
    if col["volume"] is not None and nc:
        res["mean_overlap_volume"] = float(col["volume"].mean())
    if col["surface_area"] is not None and nc:
        res["mean_surface_area"] = float(col["surface_area"].mean())
    # coordination
    ids_all = np.unique(np.concatenate([col["i"], col["j"]]).astype(np.int64)) if nc else np.array([], int)
    kept, alive = kcore(col["i"], col["j"], rattler)
    res["rattler_K"] = rattler
    res["n_particles_in_contacts"] = int(ids_all.size)
    if natoms is not None:
        if natoms < ids_all.size:
            raise PostError("%s: --natoms %d is less than the %d particles that appear in contacts"
                            % (path, natoms, ids_all.size))
        res["natoms"] = int(natoms)
        res["natoms_source"] = natoms_src
        res["Z"] = 2.0 * nc / natoms if natoms > 0 else None
    else:
        res["natoms"] = None
        res["Z"] = None
        res["skipped"].append("Z (give --natoms N or --natoms-from FILE)")
    if rattler <= 0:
        nprime, ncprime = (natoms if natoms is not None else ids_all.size), nc
    else:
        nprime, ncprime = int(kept.size), int(alive.sum())
    res["n_no_rattlers"] = int(nprime)
    res["n_contacts_no_rattlers"] = int(ncprime)
    res["Z_no_rattlers"] = 2.0 * ncprime / nprime if nprime > 0 else 0.0
    res["n_rattlers"] = (int(natoms - nprime) if natoms is not None else None)
    # theta distribution: both ends of each contact
    hist = None
    if col["theta_i"] is not None and col["theta_j"] is not None:
        th = np.concatenate([col["theta_i"], col["theta_j"]])
        if np.any((th < -1e-9) | (th > 90 + 1e-9)):
            raise PostError("%s: theta outside [0, 90] degrees: are columns %s/%s the compute's 11/12?"
                            % (path, names[pos["theta_i"]], names[pos["theta_j"]]))
        edges = np.arange(0.0, 90.0 + 0.5 * theta_bin, theta_bin)
        if edges[-1] < 90.0:
            edges = np.append(edges, 90.0)
        edges[-1] = 90.0
        cnt, _ = np.histogram(np.clip(th, 0, 90), bins=edges)
        dens = cnt / (cnt.sum() * np.diff(edges)) if cnt.sum() else np.zeros_like(cnt, float)
        hist = {"edges": edges.tolist(), "counts": cnt.astype(int).tolist(), "density_per_deg": dens.tolist()}
        res["theta_hist"] = hist
        res["theta_mean"] = float(th.mean()) if th.size else None
        res["theta_samples"] = int(th.size)
    else:
        res["skipped"].append("theta distribution (columns 11, 12)")
    # contact area vs height (bins of c_z)
    if col["cz"] is not None:
        cz = col["cz"]
        if zrange is not None:
            lo, hi = zrange
        elif nc:
            lo, hi = np.floor(cz.min() / dz) * dz, np.ceil(cz.max() / dz) * dz
            if hi <= lo:
                hi = lo + dz
        else:
            lo, hi = 0.0, dz
        nb = max(1, int(round((hi - lo) / dz)))
        edges = lo + dz * np.arange(nb + 1)
        k = np.floor((cz - lo) / dz).astype(int)
        ok = (k >= 0) & (k < nb)
        cnt = np.bincount(k[ok], minlength=nb)
        s = np.bincount(k[ok], weights=area[ok], minlength=nb)
        mean = np.where(cnt > 0, s / np.maximum(cnt, 1), np.nan)
        res["area_vs_height"] = {"z_lo": edges[:-1].tolist(), "z_hi": edges[1:].tolist(),
                                 "count": cnt.astype(int).tolist(),
                                 "mean_area": [None if np.isnan(x) else float(x) for x in mean]}
    else:
        res["skipped"].append("contact area vs height (column 10, c_z)")
    return res
