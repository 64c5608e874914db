"""The seven-shape summary (issue #5): one row per shape from the result JSONs of the other commands.

Each JSON holds "command" (etc, relaxation, profiles, contacts) and "shape"; one file per (shape,
command). Shapes are ordered as in SPEC §1.1, others after them alphabetically.
"""
import json
import os

from .io import PostError

SHAPE_ORDER = ("cube", "ttet", "biluna", "sphenome", "hexp", "crossp", "sphere")

# (column key, header, unit, command, JSON field)
FIELDS = [
    ("lambda_eff", "ETC λ_eff", "W/m/K", "etc", "lambda_eff"),
    ("lambda_eff_dyprime", "λ_eff (Δy′)", "W/m/K", "etc", "lambda_eff_dyprime"),
    ("lambda_eff_over_alpha", "λ_eff/α", "W/m/K", "etc", "lambda_eff_over_alpha"),
    ("solid_fraction", "solid fraction", "", "profiles", "solid_fraction"),
    ("mean_contact_area", "mean A_c", "m²", "contacts", "mean_contact_area"),
    ("isotropy", "isotropy", "", "contacts", "isotropy"),
    ("Z", "Z", "", "contacts", "Z"),
    ("Z_no_rattlers", "Z w/o rattlers", "", "contacts", "Z_no_rattlers"),
    ("t_relax", "t_relax", "s", "relaxation", "t_relax"),
    ("tau1", "τ₁", "s", "relaxation", "tau1"),
]
COMMANDS = ("etc", "relaxation", "profiles", "contacts")


def collect(paths):
    """{shape: {command: (json dict, file)}} from JSON files and folders (their *.json)."""
    files = []
    for p in paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".json"))
        elif os.path.exists(p):
            files.append(p)
        else:
            raise PostError("%s: no such file or folder" % p)
    out = {}
    for f in files:
        try:
            with open(f) as fh:
                d = json.load(fh)
        except ValueError as e:
            raise PostError("%s: not a JSON file (%s)" % (f, e))
        if not isinstance(d, dict):
            raise PostError("%s: not a poly-post result (a JSON object expected)" % f)
        cmd = d.get("command")
        if cmd == "table":
            continue
        if cmd not in COMMANDS:
            raise PostError("%s: not a poly-post result of %s (its 'command' is %r)"
                            % (f, "/".join(COMMANDS), cmd))
        shape = d.get("shape")
        if not shape:
            raise PostError("%s: no 'shape' (run the command with --shape NAME)" % f)
        prev = out.setdefault(shape, {}).get(cmd)
        if prev is not None:
            raise PostError("two %s results for shape %s: %s and %s" % (cmd, shape, prev[1], f))
        out[shape][cmd] = (d, f)
    if not out:
        raise PostError("no poly-post result JSONs in %s" % " ".join(paths))
    return out


def order(shapes):
    known = [s for s in SHAPE_ORDER if s in shapes]
    return known + sorted(s for s in shapes if s not in SHAPE_ORDER)


def build(paths):
    """Rows (list of dicts: shape + FIELDS keys, None where missing) and the sources per shape."""
    data = collect(paths)
    rows = []
    for shape in order(data):
        r = {"shape": shape}
        for key, _, _, cmd, field in FIELDS:
            d = data[shape].get(cmd)
            v = d[0].get(field) if d else None
            if v is None and key == "t_relax" and "etc" in data[shape]:
                v = data[shape]["etc"][0].get("t_relax")
            r[key] = v
        r["sources"] = {c: data[shape][c][1] for c in data[shape]}
        rows.append(r)
    return rows


def fmt(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, int):
        return str(v)
    return "%.6g" % v


def write_csv(rows, path):
    with open(path, "w") as fh:
        fh.write(",".join(["shape"] + [k for k, *_ in FIELDS]) + "\n")
        for r in rows:
            fh.write(",".join([r["shape"]] + [fmt(r[k]) for k, *_ in FIELDS]) + "\n")


def markdown(rows):
    hdr = ["shape"] + ["%s (%s)" % (h, u) if u else h for _, h, u, _, _ in FIELDS]
    lines = ["| " + " | ".join(hdr) + " |", "|" + "|".join(["---"] + ["---:"] * len(FIELDS)) + "|"]
    for r in rows:
        lines.append("| " + " | ".join([r["shape"]] + [fmt(r[k]) or "–" for k, *_ in FIELDS]) + " |")
    return "\n".join(lines) + "\n"
