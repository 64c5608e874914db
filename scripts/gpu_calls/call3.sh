#!/usr/bin/env bash
# call 3 (warm machine, after call 2; written in session 11): warm-cache A/B on the 1e5 sphenome bed kept by call 2, a 1e5 hexp bed
# (settled, kept), both tiled 3 x 3 into 9e5-particle beds (session 13), then the narrow-phase throughput
cd "$(dirname "$0")/../.." || exit 1
CALL=call3
source scripts/gpu_calls/common.sh
ab() {  # ab SHAPE RADIUS RESTART
  for rep in 1 2 3; do
    for v in fused warm; do
      [[ $(left 40) -gt 0 ]] || return
      env=(); [[ $v == warm ]] && env=(POLYHEDRON_KK_WARM=1)
      env "${env[@]}" timeout "$(left 20)" bin/lmp -log none $KK -in bench/bed_cpu/in.measure_polyhedra \
        -var in $3 -var radius $2 -var measure 1000 > "$L/ab-$1-$v-$rep.txt" 2>&1
      rate "ab $1 $v" "$L/ab-$1-$v-$rep.txt"
      [[ $rep == 1 ]] && grep -E "^(Pair|Comm|Modify) |^BED_STATE|^WARM_SHARE" "$L/ab-$1-$v-$rep.txt" | sed "s/^/  $1 $v: /"
    done
  done
}
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
s=build/gpu-restarts/sphenome-50-40.restart
[[ -f $s ]] && ab sphenome 0.0052705269063011307 $s || echo "no kept sphenome bed"
[[ $(left 250) -gt 0 ]] && KEEP=1 OUT="$L/bed-hexp" timeout "$(left 120)" bash bench/bed_gpu/run_gpu_bench.sh hexp 50 40 20000 1000
h=build/gpu-restarts/hexp-50-40.restart
[[ -f $s.tile.data ]] || tile sphenome 0.0052705269063011307 $s   # (call 2 may have done it)
tile hexp 0.008336861699178303 $h
[[ -f $h && $(left 100) -gt 0 ]] && ab hexp 0.008336861699178303 $h
narrow 130
echo "done at ${SECONDS}s"
