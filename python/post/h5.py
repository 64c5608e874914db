"""Reader for the HDF5 file of fix hdf5/polyhedron (layout: docs/styles/fix_hdf5_polyhedron.rst).

Layout used here:
  /frames/<step, 9 digits>/         attrs step, time, natoms, ncontacts, box (lo xyz, hi xyz), complete
      id (N), type (N), x (N,3) wrapped, image (N,3), quat (N,4) w x y z body->world, temperature (N)
      contacts/ i j volume area normal(3) centroid(3) theta_i theta_j heatflow surface_area
  /shapes/  type_shape (ntypes; 1-based shape index per type), <k>/ attrs kind (convex, compound,
      sphere), volume, sphere_radius; datasets piece<p>_vertices (nv,3) in the body frame
Only frames with the attribute complete = 1 are used.
"""
import sys
import time

import numpy as np

from .io import PostError

try:
    import h5py
except ImportError:  # pragma: no cover
    h5py = None


def _open(path):
    if h5py is None:
        raise PostError("h5py is not installed (python/requirements.txt)")
    try:
        return h5py.File(path, "r")
    except FileNotFoundError:
        raise PostError("%s: no such file" % path)
    except OSError as e:
        raise PostError("%s: not a readable HDF5 file (%s)" % (path, e))


def frames(f, path):
    if "frames" not in f:
        raise PostError("%s: no /frames group: not a fix hdf5/polyhedron file" % path)
    out = []
    for name, g in f["frames"].items():
        if int(g.attrs.get("complete", 0)) != 1:
            continue
        out.append((int(g.attrs["step"]), name))
    if not out:
        raise PostError("%s: no complete frame" % path)
    return sorted(out)


def frame(f, path, step=None):
    fr = frames(f, path)
    if step is None:
        return f["frames"][fr[-1][1]]
    for s, name in fr:
        if s == step:
            return f["frames"][name]
    raise PostError("%s: no complete frame at step %d; steps are %s"
                    % (path, step, " ".join(str(s) for s, _ in fr[:20]) + (" ..." if len(fr) > 20 else "")))


def contact_table(path, step=None):
    """(step, names, array, steps, natoms) with the 14 columns of compute polyhedron/contact named
    c_h5[1] ... c_h5[14], as read_dump_local gives them."""
    with _open(path) as f:
        g = frame(f, path, step)
        steps = [s for s, _ in frames(f, path)]
        if "contacts" not in g:
            raise PostError("%s: frame at step %d has no contacts group (fix hdf5/polyhedron ... contacts "
                            "yes)" % (path, int(g.attrs["step"])))
        c = g["contacts"]
        need = ("i", "j", "volume", "area", "normal", "centroid", "theta_i", "theta_j", "heatflow",
                "surface_area")
        for k in need:
            if k not in c:
                raise PostError("%s: frame %d: no dataset contacts/%s" % (path, int(g.attrs["step"]), k))
        n = c["i"].shape[0]
        arr = np.column_stack([c["i"][()], c["j"][()], c["volume"][()], c["area"][()],
                               np.asarray(c["normal"][()]).reshape(n, 3),
                               np.asarray(c["centroid"][()]).reshape(n, 3),
                               c["theta_i"][()], c["theta_j"][()], c["heatflow"][()],
                               c["surface_area"][()]]).astype(float) if n else np.empty((0, 14))
        names = ["c_h5[%d]" % k for k in range(1, 15)]
        return int(g.attrs["step"]), names, arr, steps, int(g.attrs["natoms"])


# ---------------------------------------------------------------------------------------------------
# exact slab volumes

def _rot(q):
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)


def volume_below(verts, h, axis=2):
    """vol(P ∩ {x_axis <= h}) for the convex hull P of verts (k,3): the hull of the vertices below
    the plane and the crossing points of every vertex pair across it (segments between vertices lie
    in P, and the section polygon's corners are among the crossings of P's edges), exact up to
    round-off."""
    from scipy.spatial import ConvexHull, QhullError
    z = verts[:, axis]
    if z.max() <= h:
        return ConvexHull(verts).volume
    if z.min() >= h:
        return 0.0
    lo, hi = verts[z < h], verts[z >= h]
    zl, zh = lo[:, axis][:, None], hi[:, axis][None, :]
    t = (h - zl) / (zh - zl)
    cross = lo[:, None, :] + t[..., None] * (hi[None, :, :] - lo[:, None, :])
    pts = np.vstack([lo, cross.reshape(-1, 3)])
    try:
        return ConvexHull(pts).volume
    except QhullError:
        return 0.0  # a flat sliver


def sphere_below(zc, r, h):
    hh = np.clip(h - zc + r, 0.0, 2 * r)
    return np.pi * hh * hh * (3 * r - hh) / 3.0


def profile(path, delta=0.01, bounds=None, step=None, quiet=False):
    """compute polyhedron/profile's columns from one frame: per slice of delta along z: centre,
    svf = sum vol(P_i ∩ slab)/(A t), T weighted by vol(P_i ∩ slab), mean contact area and count of the
    contacts with c_z in the slab, particle centroids in the slab. z is taken as non-periodic."""
    with _open(path) as f:
        g = frame(f, path, step)
        st = int(g.attrs["step"])
        for k in ("x", "quat", "type", "temperature"):
            if k not in g:
                raise PostError("%s: frame %d: no dataset %s" % (path, st, k))
        x = np.asarray(g["x"][()], float).reshape(-1, 3)
        q = np.asarray(g["quat"][()], float).reshape(-1, 4)
        typ = np.asarray(g["type"][()], int)
        T = np.asarray(g["temperature"][()], float)
        box = np.asarray(g.attrs["box"], float)
        if "shapes" not in f or "type_shape" not in f["shapes"]:
            raise PostError("%s: no /shapes/type_shape: cannot clip the particles" % path)
        tshape = np.asarray(f["shapes"]["type_shape"][()], int)
        shapes = {}
        for k in set(tshape[typ - 1].tolist()):
            sg = f["shapes"][str(k)]
            kind = sg.attrs["kind"]
            kind = kind.decode() if isinstance(kind, bytes) else str(kind)
            if kind == "sphere":
                r = sg.attrs["sphere_radius"] if "sphere_radius" in sg.attrs else sg.attrs["radius"]
                shapes[k] = ("sphere", float(r))
            else:
                npc = int(sg.attrs["npieces"])
                shapes[k] = ("poly", [np.asarray(sg["piece%d_vertices" % p][()], float).reshape(-1, 3)
                                      for p in range(npc)])
        cz = None
        carea = None
        if "contacts" in g and g["contacts"]["centroid"].shape[0]:
            cz = np.asarray(g["contacts"]["centroid"][()], float).reshape(-1, 3)[:, 2]
            carea = np.asarray(g["contacts"]["area"][()], float)
    lo, hi = (box[2], box[5]) if bounds is None else bounds
    if not hi > lo or not delta > 0:
        raise PostError("bad slices: bounds %g %g, delta %g" % (lo, hi, delta))
    nsl = int(np.ceil((hi - lo) / delta - 1e-9))
    edges = np.minimum(lo + delta * np.arange(nsl + 1), hi)
    area_xy = (box[3] - box[0]) * (box[4] - box[1])
    vol = np.zeros(nsl)
    vT = np.zeros(nsl)
    R = _rot(q)
    last = time.monotonic()
    for i in range(x.shape[0]):
        if not quiet and (i & 4095) == 0 and time.monotonic() - last > 2.0:
            last = time.monotonic()
            sys.stderr.write("poly-post: clipping %s: %d/%d particles\n" % (path, i, x.shape[0]))
        kind, data = shapes[int(tshape[typ[i] - 1])]
        if kind == "sphere":
            r = data
            zmin, zmax = x[i, 2] - r, x[i, 2] + r
            below = lambda h: sphere_below(x[i, 2], r, h)  # noqa: E731
        else:
            world = [x[i] + v @ R[i].T for v in data]
            zmin = min(w[:, 2].min() for w in world)
            zmax = max(w[:, 2].max() for w in world)
            below = lambda h: sum(volume_below(w, h) for w in world)  # noqa: E731
        k0 = max(0, int(np.searchsorted(edges, zmin, "right")) - 1)
        k1 = min(nsl, int(np.searchsorted(edges, zmax, "left")))
        prev = below(edges[k0])
        for k in range(k0, k1):
            cur = below(edges[k + 1])
            dv = cur - prev
            prev = cur
            vol[k] += dv
            vT[k] += dv * T[i]
    thick = np.diff(edges)
    svf = vol / (area_xy * thick)
    Tm = np.where(vol > 0, vT / np.where(vol > 0, vol, 1), 0.0)
    zc = 0.5 * (edges[:-1] + edges[1:])
    npart = np.histogram(x[:, 2], bins=edges)[0].astype(float)
    if cz is not None:
        ncont = np.histogram(cz, bins=edges)[0].astype(float)
        sa = np.histogram(cz, bins=edges, weights=carea)[0]
        marea = np.where(ncont > 0, sa / np.maximum(ncont, 1), 0.0)
    else:
        ncont = np.zeros(nsl)
        marea = np.zeros(nsl)
    arr = np.column_stack([zc, svf, Tm, marea, ncont, npart])
    return st, arr, (lo, hi)
