#!/usr/bin/env bash
# One short call on a fresh GPU machine (written in session 12, for a nearly spent device budget): call 1
# on a 1e4 cube bed (20 x 20 x 25, released and run 8 000 steps, kept) with only the warm-cache CUDA test
# (lammps.kokkos_pair_warm_restart_same, the CUDA form since session 18; CTEST_REGEX overrides it), then the warm-cache A/B on that bed: the
# session 11 comparison again, after session 12's warm edge walk. ~5 min.
cd "$(dirname "$0")/../.." || exit 1
export CTEST_REGEX="${CTEST_REGEX:-kokkos_pair_warm_restart_same}" BED="cube 20 25 8000 1000" NAME=warm
export DEADLINE=${DEADLINE:-330} AB_UNTIL=${AB_UNTIL:-400} AB_END=${AB_END:-460}
exec bash scripts/gpu_calls/call1.sh
