#!/usr/bin/env bash
# Session 16, second call (warm machine, after call_s15.sh built this tree): the bed table of issue #6 on
# the kernel without the outlined overlap_pieces_cached (config.h, PCORE_ENTRY_FN): the 1e5 spheres
# baseline (gran/hooke/history/kk) unless call_s15.sh ran it, the 1e5 cube bed of call_s15.sh tiled
# 3 x 3 (9e5), 1e5 sphenome and hexp beds settled 20 000 steps (kept in build/gpu-restarts) and tiled
# 3 x 3, then the narrow phase with the time left.
cd "$(dirname "$0")/../.." || exit 1
CALL=s16b
DEADLINE=${DEADLINE:-560}
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
need_plugin
grep -qs "^SPHERES_SETTLED" /tmp/s15/bed-spheres/bed-spheres-50-40.txt ||
  OUT="$L/bed-spheres" timeout "$(left 400)" bash bench/bed_gpu/run_gpu_bench.sh spheres 50 40 20000 1000
tile cube 0.0043301270189221933 /tmp/new.restart
for s in sphenome hexp; do
  [[ $(left 120) -gt 0 ]] || break
  KEEP=1 OUT="$L/bed-$s" timeout "$(left 10)" bash bench/bed_gpu/run_gpu_bench.sh $s 50 40 20000 1000
done
tile sphenome 0.0052705269063011307 build/gpu-restarts/sphenome-50-40.restart
tile hexp 0.008336861699178303 build/gpu-restarts/hexp-50-40.restart
narrow 150   # with what time is left
echo "s16b done at ${SECONDS}s"
