#!/usr/bin/env bash
# Session 18: the bisect of the 3x GPU regression (fresh machine, ~470 s). Session 18's call_s15.sh
# showed that forcing the geometry inline (12d34a1) did not help: on an H100 the settled 1e5 cube bed
# ran at 1.53e7 particle-steps/s (clip path 1.66e7) against 4.71e7 for 18ab2a5. This call builds only
# the plugins of OLDS (no plugin of this tree), settles one bed with 18ab2a5 and measures every OLDS
# plugin on it, alternating, 2 rounds. All of OLDS must read history layout 2 (18ab2a5 .. 506b0ac;
# the warm caches, 65e8327, made it 3) and accept 18ab2a5's decks (unchanged up to 1d2d4c4).
# Default OLDS: 18ab2a5 (the fast reference), 1ee4398 (edge kernel alone), 2ae0433 (clipper
# restrictions alone), 82a9b71 (both merged), 1d2d4c4 (kernel pass 4 and the split kernel; the last
# layout-2 commit measured here).
# Needs .carry/ab-C for each C (c=...; mkdir -p .carry/ab-$c && git archive $c | tar -x -C .carry/ab-$c);
# .carry/plugins/C/polyhedronplugin.so.xz (built here for CUDA: scripts/gpu_calls/build_cuda_plugin.sh C)
# replaces the build of C on the device.
cd "$(dirname "$0")/../.." || exit 1
CALL=s18
DEADLINE=${DEADLINE:-470}
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
r=0.0043301270189221933
KK=${S18_KK:-$KK} NX=${NX:-50} NZ=${NZ:-40} SETTLE=${SETTLE:-20000} MEASURE=${MEASURE:-1000}
OLDS=${OLDS-18ab2a5 1ee4398 2ae0433 82a9b71 1d2d4c4}
GPU_DEPS_ONLY=1 OUT="$L/deps" timeout 120 bash scripts/gpu_build_and_test.sh > "$L/deps.txt" 2>&1
echo "deps rc=$? at ${SECONDS}s"
# 18ab2a5 first, alone (it settles the bed), then the others side by side while it settles
build_old() {
  [[ -f build/ab-$1/plugin/polyhedronplugin.so ]] && return
  # a plugin built for CUDA on the CPU machine (against the same prebuilt dependencies, same paths)
  if [[ -f .carry/plugins/$1/polyhedronplugin.so.xz ]]; then
    mkdir -p build/ab-$1/plugin && xz -dc .carry/plugins/$1/polyhedronplugin.so.xz > build/ab-$1/plugin/polyhedronplugin.so &&
      echo "ab $1: prebuilt plugin" && return
  fi
  AB_SRC=.carry/ab-$1 AB_BUILD=build/ab-$1 OUT="$L/ab-$1" timeout "$(left 150)" bash scripts/gpu_ab.sh build
}
build_old 18ab2a5
echo "18ab2a5 built at ${SECONDS}s"
pids=()
for c in $OLDS; do [[ $c == 18ab2a5 ]] || { build_old "$c" & pids+=($!); }; done
settle_old
[[ ${#pids[@]} -gt 0 ]] && wait "${pids[@]}"
echo "old plugins built at ${SECONDS}s"
for rep in 1 2; do
  for c in $OLDS; do
    [[ -f /tmp/old.restart && -f build/ab-$c/plugin/polyhedronplugin.so && $(left 25) -gt 0 ]] || continue
    measure_old "$c" "$rep"
  done
done
echo "s18 done at ${SECONDS}s"
