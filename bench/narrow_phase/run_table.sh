#!/usr/bin/env bash
# The committed narrow-phase table and plot (bench/narrow_phase/results): builds bench_narrow_phase with
# the table's flags (-O3 -march=x86-64-v2, no LAMMPS, no CGAL) in BUILD, runs it RUNS times (default 5,
# --repeats 15 each), merges the runs (merge_runs.py: per cell the median of the run medians) and draws
# speed against error (plot.py, with the CGAL columns of results/cgal.csv).
#   bash bench/narrow_phase/run_table.sh [RUNS]     (from the repository root; ~1 min per run here)
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
RUNS="${1:-5}"
BUILD="${BUILD:-/tmp/build-core}"
PY="${PYTHON:-$REPO/build/venv/bin/python}"; [[ -x "$PY" ]] || PY=python3
RES="$REPO/bench/narrow_phase/results"
cmake -S "$REPO" -B "$BUILD" -G Ninja -DPOLYHEDRON_WITH_LAMMPS=OFF -DPOLYHEDRON_WITH_CGAL=OFF \
  -DCMAKE_CXX_FLAGS=-march=x86-64-v2 > "$BUILD.configure.log" 2>&1 || { tail -20 "$BUILD.configure.log"; exit 1; }
ninja -C "$BUILD" bench_narrow_phase > /dev/null
TMP="$(mktemp -d)"
dirs=()
for r in $(seq 1 "$RUNS"); do
  mkdir -p "$TMP/run$r"
  echo "run_table: run $r of $RUNS ($(uptime | sed 's/.*load/load/'))"
  "$BUILD/bench/narrow_phase/bench_narrow_phase" --repeats 15 --out "$TMP/run$r" > "$TMP/run$r/log.txt"
  grep -E "^cube +x cube " "$TMP/run$r/log.txt"
  dirs+=("$TMP/run$r")
done
"$PY" "$REPO/bench/narrow_phase/merge_runs.py" "$RES" "${dirs[@]}"
"$PY" "$REPO/bench/narrow_phase/plot.py" "$RES" "$RES/speed_vs_error.png"
rm -rf "$TMP"
