#!/usr/bin/env bash
# Both bisects of the GPU regression in one call on a fresh machine (~480 s; nothing is built there):
# call_np.sh (the carried narrow-phase benchmarks of ten commits + ncu, ~150 s), then call_s18.sh (the
# bed of 18ab2a5 and the carried CUDA plugins of the layout-2 commits, ~330 s). Carry:
#   [".carry/np", ".carry/plugins", ".carry/ab-18ab2a5", ".carry/polyhedron-deps-cuda-built.tar.xz",
#    ".carry/polyhedron-deps.tar.xz"]   (~25 MB; timeout_s 520)
# Prepared here by build_np_benches.sh and build_cuda_plugin.sh (one per commit of call_s18.sh's OLDS).
cd "$(dirname "$0")/../.." || exit 1
FINAL="${OUT:-build/gpu-logs}"
t0=$SECONDS
OUT="$FINAL/np" DEADLINE=${NP_DEADLINE:-150} bash scripts/gpu_calls/call_np.sh
OUT="$FINAL/s18" DEADLINE=$(( ${DEADLINE:-480} - (SECONDS - t0) )) bash scripts/gpu_calls/call_s18.sh
