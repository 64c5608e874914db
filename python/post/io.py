"""Readers for the LAMMPS outputs the post-processing commands use.

Every reader names the file (and the column) in its errors (PostError), maps columns by their header
names, and prints a progress line on stderr while it reads a large file.

Formats:
* fix ave/time, mode scalar: '# TimeStep name1 name2 ...' then one row per output
  (read_avetime_scalar);
* fix ave/time, mode vector (a compute's global array): '# TimeStep Number-of-rows',
  '# Row name1 name2 ...', then blocks 'step nrows' followed by nrows rows 'row v1 v2 ...'
  (read_avetime_vector);
* a LAMMPS log's thermo tables: a 'Step ...' header line up to 'Loop time ...' (read_log_thermo);
* dump local: 'ITEM: TIMESTEP', 'ITEM: NUMBER OF ENTRIES', 'ITEM: BOX BOUNDS', 'ITEM: ENTRIES names'
  then the rows (read_dump_local).
"""
import os
import re
import sys
import time

import numpy as np


class PostError(Exception):
    """A user-facing error: bad input file, missing column, bad option."""


# ---------------------------------------------------------------------------------------------------
# progress

PROGRESS_MIN_BYTES = 8 << 20   # files at least this large report progress ...
PROGRESS_PERIOD = 2.0           # ... about every this many seconds


class _Progress:
    """Reports 'reading FILE: 42% (12.0/28.6 MB)' on stderr about every PROGRESS_PERIOD s for files of
    at least PROGRESS_MIN_BYTES."""

    def __init__(self, path, fh, quiet=False):
        self.path = path
        self.fh = fh
        self.size = os.path.getsize(path)
        self.active = (not quiet) and self.size >= PROGRESS_MIN_BYTES
        self.period = PROGRESS_PERIOD
        self.last = time.monotonic()
        self.shown = False

    def tick(self):
        if not self.active:
            return
        now = time.monotonic()
        if now - self.last < self.period:
            return
        self.last = now
        try:
            pos = self.fh.tell()
        except (OSError, ValueError):
            return
        sys.stderr.write("poly-post: reading %s: %3.0f%% (%.1f/%.1f MB)\n"
                         % (self.path, 100.0 * pos / self.size, pos / 1e6, self.size / 1e6))
        sys.stderr.flush()
        self.shown = True

    def done(self):
        if self.active and self.shown:
            sys.stderr.write("poly-post: reading %s: done (%.1f MB)\n" % (self.path, self.size / 1e6))


def _open(path):
    if not os.path.exists(path):
        raise PostError("%s: no such file" % path)
    if os.path.isdir(path):
        raise PostError("%s: is a directory, expected a file" % path)
    return open(path, "r", errors="replace")


def _lines(path, quiet=False):
    """Yields (line number, stripped line) with a progress line on long reads."""
    fh = _open(path)
    prog = _Progress(path, fh, quiet)
    with fh:
        n = 0
        # tell() is not allowed while iterating a text file: read by readline
        while True:
            line = fh.readline()
            if not line:
                break
            n += 1
            if (n & 0x3FFF) == 0:
                prog.tick()
            yield n, line.strip()
    prog.done()


def _floats(path, lineno, fields):
    try:
        return [float(x) for x in fields]
    except ValueError:
        raise PostError("%s:%d: expected numbers, got '%s'" % (path, lineno, " ".join(fields)[:80]))


# ---------------------------------------------------------------------------------------------------
# tables with named columns

class Table:
    """Columns by name: names (list), data (2-D array, one column per name), source (file name)."""

    def __init__(self, names, data, source):
        self.names = list(names)
        self.data = np.asarray(data, dtype=float).reshape(-1, len(self.names))
        self.source = source

    def has(self, name):
        return name in self.names

    def col(self, name, what=None):
        """The column called name; PostError naming the file, the column and the columns it has."""
        if name not in self.names:
            label = (" (%s)" % what) if what else ""
            raise PostError("%s: no column '%s'%s; columns are: %s"
                            % (self.source, name, label, " ".join(self.names)))
        return self.data[:, self.names.index(name)]

    def __len__(self):
        return self.data.shape[0]


def read_avetime_scalar(path, quiet=False):
    """fix ave/time (mode scalar) file -> Table with 'TimeStep' and the header's names."""
    names = None
    rows = []
    for n, line in _lines(path, quiet):
        if not line:
            continue
        if line.startswith("#"):
            f = line[1:].split()
            if f and f[0] == "TimeStep":
                if len(f) >= 2 and f[1] == "Number-of-rows":
                    raise PostError("%s: a fix ave/time file in mode vector (array blocks); this "
                                    "command needs a mode scalar file (one row per output)" % path)
                names = f
            continue
        if names is None:
            raise PostError("%s:%d: data before the '# TimeStep ...' header line: not a fix ave/time "
                            "file" % (path, n))
        f = line.split()
        if len(f) != len(names):
            raise PostError("%s:%d: %d values for %d columns (%s)"
                            % (path, n, len(f), len(names), " ".join(names)))
        rows.append(_floats(path, n, f))
    if names is None:
        raise PostError("%s: no '# TimeStep ...' header line: not a fix ave/time file" % path)
    if not rows:
        raise PostError("%s: no data rows" % path)
    return Table(names, rows, path)


def read_avetime_vector(path, quiet=False):
    """fix ave/time (mode vector) file -> (names, [(step, array nrows x ncols)]).

    names are the '# Row ...' header's names without 'Row'; arrays hold those columns (the row index is
    dropped)."""
    names = None
    blocks = []
    it = _lines(path, quiet)
    for n, line in it:
        if not line:
            continue
        if line.startswith("#"):
            f = line[1:].split()
            if f and f[0] == "Row":
                names = f[1:]
            elif len(f) >= 2 and f[0] == "TimeStep" and f[1] != "Number-of-rows":
                raise PostError("%s: a fix ave/time file in mode scalar ('# TimeStep %s ...'); this "
                                "command needs mode vector (array blocks)" % (path, f[1]))
            continue
        if names is None:
            raise PostError("%s:%d: data before the '# Row ...' header line: not a fix ave/time file in "
                            "mode vector" % (path, n))
        f = line.split()
        if len(f) != 2:
            raise PostError("%s:%d: expected a block header 'step nrows', got '%s'" % (path, n, line[:80]))
        try:
            step, nrows = int(f[0]), int(f[1])
        except ValueError:
            raise PostError("%s:%d: expected a block header 'step nrows', got '%s'" % (path, n, line[:80]))
        arr = np.empty((nrows, len(names)))
        for k in range(nrows):
            try:
                n2, row = next(it)
            except StopIteration:
                raise PostError("%s: block at step %d ends after %d of %d rows (truncated file?)"
                                % (path, step, k, nrows))
            r = row.split()
            if len(r) != len(names) + 1:
                raise PostError("%s:%d: %d values for 'Row %s'" % (path, n2, len(r), " ".join(names)))
            arr[k] = _floats(path, n2, r[1:])
        blocks.append((step, arr))
    if names is None:
        raise PostError("%s: no '# Row ...' header line: not a fix ave/time file in mode vector" % path)
    if not blocks:
        raise PostError("%s: no data blocks" % path)
    return names, blocks


_LOOP = re.compile(r"^Loop time of ")


def read_log_thermo(path, need=(), quiet=False):
    """LAMMPS log -> Table of the thermo tables (one-line thermo styles).

    A table starts at a line whose first word is 'Step' and ends at 'Loop time ...' (or the end of a
    truncated log). Non-numeric lines inside a table (warnings) are skipped. Tables whose header holds
    every name in need are concatenated in order; a row whose step is not larger than the previous
    kept one (the repeated first row of a following run) is dropped."""
    tables = []
    cur = None
    for n, line in _lines(path, quiet):
        if cur is None:
            f = line.split()
            if f and f[0] == "Step" and len(f) > 1:
                cur = (f, [])
            continue
        if _LOOP.match(line):
            tables.append(cur)
            cur = None
            continue
        f = line.split()
        if len(f) != len(cur[0]):
            continue
        try:
            cur[1].append([float(x) for x in f])
        except ValueError:
            continue
    if cur is not None:
        tables.append(cur)  # a log cut off mid-run: keep what it has
    if not tables:
        raise PostError("%s: no thermo table (a line starting with 'Step') in this log" % path)
    use = [t for t in tables if all(x in t[0] for x in need)]
    if not use:
        have = sorted(set(x for t in tables for x in t[0]))
        missing = [x for x in need if x not in have]
        raise PostError("%s: no thermo table has column%s %s; columns are: %s"
                        % (path, "s" if len(missing) > 1 else "", " ".join("'%s'" % m for m in missing),
                           " ".join(have)))
    names = list(use[-1][0]) if len(use) == 1 else [x for x in use[0][0] if all(x in t[0] for t in use)]
    rows = []
    last = -np.inf
    for hdr, data in use:
        idx = [hdr.index(x) for x in names]
        for r in data:
            if r[idx[0]] <= last:
                continue
            last = r[idx[0]]
            rows.append([r[i] for i in idx])
    if not rows:
        raise PostError("%s: the thermo tables have no rows" % path)
    return Table(names, rows, path)


def is_hdf5(path):
    if not os.path.isfile(path):
        return False
    with open(path, "rb") as fh:
        return fh.read(8) == b"\x89HDF\r\n\x1a\n"


def sniff(path):
    """'avetime-vector', 'avetime' (scalar), 'dump-local', 'log', 'hdf5' or 'unknown' from the first
    lines."""
    if is_hdf5(path):
        return "hdf5"
    fh = _open(path)
    with fh:
        head = [fh.readline() for _ in range(400)]
    for line in head:
        s = line.strip()
        if s.startswith("# TimeStep Number-of-rows") or s.startswith("# Row "):
            return "avetime-vector"
        if s.startswith("# TimeStep"):
            return "avetime"
        if s.startswith("ITEM: TIMESTEP"):
            return "dump-local"
        if s.startswith("LAMMPS (") or s.startswith("Step ") or s.startswith("Loop time"):
            return "log"
    return "unknown"


def read_series(path, fmt="auto", need=(), quiet=False):
    """A time series Table from a fix ave/time scalar file or a log's thermo table."""
    if fmt == "auto":
        fmt = sniff(path)
        if fmt == "unknown":
            raise PostError("%s: neither a fix ave/time file ('# TimeStep ...' header) nor a LAMMPS log "
                            "('Step ...' thermo header); give --format" % path)
    if fmt in ("avetime", "ave/time"):
        return read_avetime_scalar(path, quiet)
    if fmt == "log":
        return read_log_thermo(path, need=need, quiet=quiet)
    if fmt == "avetime-vector":
        raise PostError("%s: a fix ave/time file in mode vector (array blocks); this command needs a "
                        "mode scalar file or a log" % path)
    raise PostError("%s: cannot read format '%s' here (expected a fix ave/time file or a log)" % (path, fmt))


# ---------------------------------------------------------------------------------------------------
# dump local

def read_dump_local(path, step=None, quiet=False):
    """dump local file -> (timestep, names, array) of one snapshot: the given step, else the last.

    Also returns the list of all steps seen (4th value)."""
    it = _lines(path, quiet)
    steps = []
    found = None
    for n, line in it:
        if line != "ITEM: TIMESTEP":
            if line:
                raise PostError("%s:%d: expected 'ITEM: TIMESTEP', got '%s': not a dump local file"
                                % (path, n, line[:80]))
            continue
        try:
            _, ts = next(it)
            ts = int(ts)
            _, item = next(it)
            if not item.startswith("ITEM: NUMBER OF ENTRIES"):
                if item.startswith("ITEM: NUMBER OF ATOMS"):
                    raise PostError("%s: a per-atom dump (NUMBER OF ATOMS), expected dump local "
                                    "(NUMBER OF ENTRIES)" % path)
                raise PostError("%s:%d: expected 'ITEM: NUMBER OF ENTRIES'" % (path, n + 2))
            _, cnt = next(it)
            cnt = int(cnt)
            n4, item = next(it)
            while not item.startswith("ITEM: ENTRIES"):
                if not item.startswith("ITEM: BOX BOUNDS"):
                    n4, item = next(it)
                    continue
                for _ in range(3):
                    next(it)
                n4, item = next(it)
        except StopIteration:
            raise PostError("%s: snapshot header cut off (truncated file?)" % path)
        except ValueError:
            raise PostError("%s:%d: malformed snapshot header" % (path, n))
        names = item.split()[2:]
        steps.append(ts)
        want = (step is None) or (ts == step)
        rows = []
        for k in range(cnt):
            try:
                n5, row = next(it)
            except StopIteration:
                raise PostError("%s: snapshot at step %d ends after %d of %d entries (truncated file?)"
                                % (path, ts, k, cnt))
            if want:
                rows.append(row)
        if want:
            found = (ts, names, rows)
    if not steps:
        raise PostError("%s: no 'ITEM: TIMESTEP' snapshot: not a dump local file" % path)
    if found is None:
        raise PostError("%s: no snapshot at step %d; steps are %s"
                        % (path, step, " ".join(str(s) for s in steps[:20]) + (" ..." if len(steps) > 20 else "")))
    ts, names, rows = found
    if rows:
        # np.fromstring stops at the first non-number: the count check below catches that
        flat = np.fromstring(" ".join(rows), dtype=float, sep=" ")
        if flat.size != len(rows) * len(names) or any(len(r.split()) != len(names) for r in (rows[0], rows[-1])):
            raise PostError("%s: step %d: non-numeric entries, or rows without the %d columns of the "
                            "header (%s)" % (path, ts, len(names), " ".join(names)))
        arr = flat.reshape(len(rows), len(names))
    else:
        arr = np.empty((0, len(names)))
    return ts, names, arr, steps


def count_atoms(path):
    """Number of atoms from a per-atom dump ('ITEM: NUMBER OF ATOMS'), a data file ('N atoms') or a
    log ('Loop time ... with N atoms', the last one)."""
    fh = _open(path)
    n = None
    with fh:
        prev = ""
        for line in fh:
            s = line.strip()
            if prev == "ITEM: NUMBER OF ATOMS":
                n = int(s)
            m = re.match(r"^(\d+)\s+atoms\s*$", s)
            if m:
                n = int(m.group(1))
            m = re.match(r"^Loop time of .* with (\d+) atoms", s)
            if m:
                n = int(m.group(1))
            prev = s
    if n is None:
        raise PostError("%s: no atom count found (expected a dump with 'ITEM: NUMBER OF ATOMS', a data "
                        "file with 'N atoms' or a log with 'Loop time ... with N atoms')" % path)
    return n


# ---------------------------------------------------------------------------------------------------
# compute columns by bracket index

_CREF = re.compile(r"^c_([A-Za-z0-9_\-]+)\[(\d+)\]$")


def compute_columns(names, path, compute_id=None):
    """Maps compute column index k -> position in names for headers 'c_ID[k]'.

    With several compute IDs among the names, compute_id selects one (PostError otherwise)."""
    ids = {}
    for pos, nm in enumerate(names):
        m = _CREF.match(nm)
        if m:
            ids.setdefault(m.group(1), {})[int(m.group(2))] = pos
    if compute_id is not None:
        if compute_id not in ids:
            raise PostError("%s: no columns c_%s[k]; columns are: %s" % (path, compute_id, " ".join(names)))
        return compute_id, ids[compute_id]
    if len(ids) == 1:
        cid = next(iter(ids))
        return cid, ids[cid]
    if not ids:
        return None, {}
    raise PostError("%s: columns of several computes (%s); choose one with --compute ID"
                    % (path, " ".join(sorted(ids))))


def map_columns(names, path, spec, overrides, compute_id=None):
    """Column positions for the quantities of spec = {quantity: compute column index}.

    overrides = {quantity: header name} (from --col quantity=NAME) win; other quantities are found as
    c_ID[k] by their index. Returns {quantity: position or None}."""
    cid, bypos = compute_columns(names, path, compute_id)
    out = {}
    for q, k in spec.items():
        if q in overrides:
            nm = overrides[q]
            if nm not in names:
                raise PostError("%s: no column '%s' (given for %s); columns are: %s"
                                % (path, nm, q, " ".join(names)))
            out[q] = names.index(nm)
        else:
            out[q] = bypos.get(k)
    unknown = set(overrides) - set(spec)
    if unknown:
        raise PostError("unknown quantity in --col: %s (known: %s)"
                        % (" ".join(sorted(unknown)), " ".join(spec)))
    return cid, out
