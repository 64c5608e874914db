#!/usr/bin/env bash
# Session 16, third call (warm machine, after call_s15.sh built this tree): the three long CUDA tests that
# the deadline cut in sessions 11 and 15 (kokkos_pair_warm_same, since session 18 kokkos_pair_warm_restart_same on CUDA, kokkos_wall_box, kokkos_pair_column;
# S16C_TESTS: another ctest regex), then the narrow-phase throughput (bench/narrow_phase_kk) with the
# time left.
cd "$(dirname "$0")/../.." || exit 1
CALL=s16c
DEADLINE=${DEADLINE:-560}
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
need_plugin
(cd build/polyhedron && timeout "$(left 170)" ctest -j 12 -R "${S16C_TESTS:-kokkos_pair_warm_restart_same|kokkos_wall_box|kokkos_pair_column}" \
  -LE "regression|python" --timeout 380 --output-on-failure) > "$L/ctest-long.txt" 2>&1
grep -E "Test +#|tests passed|tests failed" "$L/ctest-long.txt"
narrow 60
echo "s16c done at ${SECONDS}s"
