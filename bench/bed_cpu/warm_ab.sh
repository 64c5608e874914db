#!/usr/bin/env bash
# A/B of pair_style polyhedron/volume's warm caches on settled CPU beds: times in.measure_polyhedra on
# the restarts of run_bench.py (--work DIR) with warm yes and warm no alternately, REPS times each, one
# MPI rank, one thread, and prints a markdown table (mean +- sample sd of particle-steps/s, the speed-up,
# and the BED_STATE lines, which must be the same: the caches change the cost, not the result).
#   bash bench/bed_cpu/warm_ab.sh WORKDIR [shape ...]     (env: REPS=3 MEASURE=2000)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
REPS="${REPS:-3}" MEASURE="${MEASURE:-2000}"
BUILD="$(cd "${POLYHEDRON_BUILD_DIR:-$REPO/build/polyhedron}" && pwd)"
ab_header
echo
echo "| shape | atoms | warm yes (p-s/s) | warm no (p-s/s) | speed-up | warm share | BED_STATE identical |"
echo "|---|---|---|---|---|---|---|"
for s in "${SHAPES[@]}"; do
  ab_shape warm_ab "$s" "$BUILD" "-var warm yes" "$BUILD" "-var warm no"
  share=$(awk '/^WARM_SHARE/ {print $2}' "$WORK/warm_ab-$s-A-0.log")
  ab_row "$s" A/B "${share:-?}"
done
