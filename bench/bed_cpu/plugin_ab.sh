#!/usr/bin/env bash
# A/B of two plugin builds on the settled CPU beds: times in.measure_polyhedra on the restarts of
# run_bench.py (--work DIR) with plugin A and plugin B alternately (A first), REPS times each, one MPI
# rank, one thread, and prints a markdown table (mean +- sample sd of particle-steps/s, the speed-up
# B/A, and whether the BED_STATE lines agree: a change that keeps the bits must give the same). On a
# shared VM whose speed drifts by tens of percent between runs, the alternation puts A and B in the
# same conditions; compare the speed-up, not the rates, across sessions.
#   bash bench/bed_cpu/plugin_ab.sh WORKDIR BUILD_A BUILD_B [shape ...]   (env: REPS=3 MEASURE=1000)
#   BUILD_*: a project build folder holding plugin/polyhedronplugin.so (e.g. an older commit's)
WORKARG=$1 A="$(cd "$2" && pwd)" B="$(cd "$3" && pwd)"
shift 3
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$WORKARG" "$@"
REPS="${REPS:-3}" MEASURE="${MEASURE:-1000}"
for b in "$A" "$B"; do
  [[ -f $b/plugin/polyhedronplugin.so ]] || { echo "plugin_ab: no $b/plugin/polyhedronplugin.so" >&2; exit 1; }
done
ab_header
echo "A: $A; B: $B"
echo
echo "| shape | atoms | A (p-s/s) | B (p-s/s) | speed-up B/A | BED_STATE identical |"
echo "|---|---|---|---|---|---|"
for s in "${SHAPES[@]}"; do
  ab_shape plugin_ab "$s" "$A" "" "$B" ""
  ab_row "$s" B/A
done
