#!/usr/bin/env bash
# The GPU regression of session 15, measured in one call (fresh machine, ~540 s; written in session 15,
# set for session 16's fix). On an H200 a settled 1e5 cube bed ran at 1.5e7 particle-steps/s with the
# code of sessions 12-15, 4.9e7 with 18ab2a5 (sessions 6/7), Pair 6.2 s against 1.65 s per 1 000 steps.
# Session 16 found in the PTX that nvcc had outlined pcore::overlap_pieces_cached (a real call per pair;
# docs/dev/kokkos.md) and forced it inline; this call measures that on one card:
#   1. this tree's bed (settled 20 000 steps; its loop time compares with session 15's 39.3 s for
#      18ab2a5 and 110.0 s regressed), then its variants S15_VARIANTS (comma-separated; "default" or
#      environment settings; default: default, clip, warm + split2), 2 rounds;
#   2. the plugins of OLDS (default 18ab2a5; the session-15 bisect was "18ab2a5 2ae0433 1ee4398", all
#      history layout 2) on one bed settled by 18ab2a5 (18ab2a5 must be among them), 2 rounds;
#   3. with S15_SPHERES=1 (default) the spheres of the same count (gran/hooke/history/kk).
# The old plugins build while this tree's builds and S15_CTEST (a ctest regex) runs. A warm machine keeps
# /tmp/new.restart and /tmp/old.restart: a second call does not settle again (SKIP_OLD=1: no part 2).
# Needs in .carry/: the deps packs (scripts/pack_deps.sh, scripts/pack_cuda_deps.sh) and, per old tree,
#   c=18ab2a5; mkdir -p .carry/ab-$c && git archive $c | tar -x -C .carry/ab-$c
# (bash scripts/gpu_calls/preflight.sh ab-18ab2a5 checks them.)
cd "$(dirname "$0")/../.." || exit 1
CALL=s15
DEADLINE=${DEADLINE:-540}
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
r=0.0043301270189221933
# (a CPU smoke test of this script: S15_KK="-k on t 1 -sf kk -pk kokkos neigh half newton off" KK_ARGS=
#  (the same) NX=8 NZ=4 SETTLE=200 MEASURE=50, with the build/ab-* plugins built beforehand)
KK=${S15_KK:-$KK} NX=${NX:-50} NZ=${NZ:-40} SETTLE=${SETTLE:-20000} MEASURE=${MEASURE:-1000}
# the old trees' plugins, side by side, each as soon as the dependencies are unpacked (they build
# while this tree's plugin builds and its tests run)
pids=()
OLDS=${OLDS-18ab2a5}
for c in $OLDS; do
  [[ -f build/ab-$c/plugin/polyhedronplugin.so ]] && continue
  ( until [[ -f build/polyhedron/plugin/polyhedronplugin.so || -f $L/build-done ]] ||
          grep -qs "prebuilt CUDA dependencies" "$L/build/bootstrap.txt"; do sleep 2; done
    AB_SRC=.carry/ab-$c AB_BUILD=build/ab-$c OUT="$L/ab-$c" timeout "$(left 280)" bash scripts/gpu_ab.sh build ) &
  pids+=($!)
done
# this tree: prebuilt deps, plugin, the S15_CTEST tests on CUDA (+ their CPU reference fixtures), within
# S15_BUILD_S seconds (default: what leaves 380 s of DEADLINE; the plugin alone takes ~120 s on 16 cores)
if [[ ! -f build/polyhedron/plugin/polyhedronplugin.so ]]; then
  CTEST_REGEX="${S15_CTEST:-kokkos_pair_bed_kk$}" OUT="$L/build" timeout "${S15_BUILD_S:-$(left 380)}" bash scripts/gpu_build_and_test.sh \
    > "$L/build-and-test.txt" 2>&1
  echo "build-and-test rc=$? at ${SECONDS}s"; cat "$L/build/times.txt" 2>/dev/null
  grep -E "Test +#|tests passed" "$L/build/ctest-kokkos.txt" 2>/dev/null
fi
touch "$L/build-done"
# (this tree first: its figures matter most if the deadline cuts the call)
# 1. this tree's bed and variants
[[ -f /tmp/new.restart || $(left ${S15_SETTLE_MIN:-150}) -le 0 ]] || {
  lmp_with build/polyhedron "$L/settle-new.txt" -in bench/bed_cpu/in.settle_polyhedra -var shape cube -var radius $r \
    -var nx $NX -var nz $NZ -var settle $SETTLE -var out /tmp/new.restart.part && mv /tmp/new.restart.part /tmp/new.restart
  rate "settle new" "$L/settle-new.txt"; }
IFS=, read -r -a VARIANTS <<< "${S15_VARIANTS:-default,POLYHEDRON_KK_PATH=clip,POLYHEDRON_KK_WARM=1 POLYHEDRON_KK_SPLIT=2}"
for rep in 1 2; do
  for v in "${VARIANTS[@]}"; do
    [[ -f /tmp/new.restart && $(left 20) -gt 0 ]] || break 2
    n=$(echo "$v" | tr ' =' '__') e=()
    [[ $v == default ]] || read -r -a e <<< "$v"
    env "${e[@]}" POLYHEDRON_BUILD_DIR=build/polyhedron timeout "$(left 10)" bin/lmp -log none $KK \
      -in bench/bed_cpu/in.measure_polyhedra -var in /tmp/new.restart -var radius $r -var measure $MEASURE > "$L/new-$n-$rep.txt" 2>&1
    rate "measure cube new $v" "$L/new-$n-$rep.txt"
    [[ $rep == 1 ]] && grep -E "^(Pair|Modify) |^BED_STATE|^WARM_SHARE" "$L/new-$n-$rep.txt" | sed "s/^/  $v: /"
  done
done
[[ ${#pids[@]} -gt 0 ]] && wait "${pids[@]}"   # (a bare wait would also wait for common.sh's tee)
echo "old plugins built at ${SECONDS}s"
# 2. the old trees on a layout-2 bed settled by 18ab2a5 (its own decks: the old pair_style syntax)
[[ " $OLDS " != *" 18ab2a5 "* || $(left 100) -le 0 ]] || settle_old
for rep in $([[ ${SKIP_OLD:-0} == 1 ]] || echo 1 2); do
  for c in $OLDS; do
    [[ -f /tmp/old.restart && $(left 40) -gt 0 ]] || break 2
    measure_old "$c" "$rep"
  done
done
# 3. the spheres baseline on the same card, with the time left
[[ ${S15_SPHERES:-1} == 1 && $(left 60) -gt 0 ]] && OUT="$L/bed-spheres" timeout "$(left 10)" bash bench/bed_gpu/run_gpu_bench.sh spheres $NX $NZ $SETTLE $MEASURE
echo "s15 done at ${SECONDS}s"
