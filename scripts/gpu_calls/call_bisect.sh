#!/usr/bin/env bash
# Both bisects of the GPU regression in one call on a fresh machine (~540 s; nothing is built there):
# call_np.sh (the carried narrow-phase benchmarks of 17 builds + ncu, ~200 s), then call_s18.sh (the
# bed of 18ab2a5 and the carried CUDA plugins of the layout-2 commits, ~330 s). Carry:
#   [".carry/np", ".carry/plugins", ".carry/ab-18ab2a5", ".carry/polyhedron-deps-cuda-built.tar.xz",
#    ".carry/polyhedron-deps.tar.xz"]   (~32 MB; timeout_s 560)
# Prepared here by build_np_benches.sh and build_cuda_plugin.sh (one per commit of call_s18.sh's OLDS).
cd "$(dirname "$0")/../.." || exit 1
FINAL="${OUT:-build/gpu-logs}"
t0=$SECONDS
OUT="$FINAL/np" DEADLINE=${NP_DEADLINE:-200} bash scripts/gpu_calls/call_np.sh
OUT="$FINAL/s18" DEADLINE=$(( ${DEADLINE:-540} - (SECONDS - t0) )) bash scripts/gpu_calls/call_s18.sh
