#!/usr/bin/env bash
# GPU benchmark of settled polyhedral beds (issue #6): the CPU benchmark's decks (bench/bed_cpu) through
# the /kk styles on one GPU (-k on g 1 -sf kk -pk kokkos neigh half newton off), after
# scripts/gpu_build_and_test.sh built everything. Logs and a summary line per case go to $OUT.
#   bench/bed_gpu/run_gpu_bench.sh [SHAPE NX NZ SETTLE MEASURE]...   (default: cube 30 40 20000 2000)
# Environment: KEEP=1 / RESUME=1 (below), LB=1 (register-capped kernel), NCU=1 (Nsight Compute),
# SCREEN_AB=1 (with and without the pair style's screening pass), RANKS="2 4" (measure runs under
# mpirun, the ranks sharing the GPU; a CUDA+MPI build).
# SHAPE spheres: the gran/hooke/history/kk baseline of in.spheres_kk in the cube bed's box (NX*NX*NZ
# mobile spheres on a frozen floor of touching spheres).
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
LOGS="${OUT:-$REPO/build/gpu-logs}"; mkdir -p "$LOGS"
# KK_ARGS: the accelerator arguments (default: one GPU; e.g. "-k on t 2 -sf kk -pk kokkos neigh half newton off" on a CPU)
read -r -a KK <<< "${KK_ARGS:--k on g 1 -sf kk -pk kokkos neigh half newton off}"
declare -A RADIUS=([cube]=0.0043301270189221933 [sphenome]=0.0052705269063011307 [hexp]=0.008336861699178303)
args=("$@"); [[ ${#args[@]} -eq 0 ]] && args=(cube 30 40 20000 2000)
# rate LABEL LOG [SKIP]: one "LABEL: N atoms S steps loop T s -> R particle-steps/s" line per timed run
# of LOG (the first SKIP runs left out), the lines summarize.py reads
rate() {
  grep -E "^Loop time" "$2" | tail -n +$((${3:-0} + 1)) | awk -v l="$1" \
    '{printf "%s: %s atoms %s steps loop %s s -> %.4g particle-steps/s\n", l, $12, $9, $4, $12*$9/$4}'
}
(nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader 2>/dev/null || lscpu | grep "Model name") | tee "$LOGS/bench-machine.txt"
for ((k = 0; k + 4 < ${#args[@]} + 1; k += 5)); do
  shape=${args[k]} nx=${args[k+1]} nz=${args[k+2]} settle=${args[k+3]} measure=${args[k+4]}
  if [[ $shape == spheres ]]; then    # the baseline: one deck settles and times 3 x MEASURE steps
    "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_gpu/in.spheres_kk" -var nx "$nx" -var nz "$nz" \
      -var settle "$settle" -var measure "$measure" > "$LOGS/bed-spheres-$nx-$nz.txt" 2>&1
    grep -E "^SPHERES_SETTLED" "$LOGS/bed-spheres-$nx-$nz.txt" ||
      { echo "spheres $nx $nz: no SPHERES_SETTLED line; the log ends with:"; tail -n 8 "$LOGS/bed-spheres-$nx-$nz.txt"; }
    [[ $(grep -c "^Loop time" "$LOGS/bed-spheres-$nx-$nz.txt") -ge 4 ]] ||
      { echo "spheres $nx $nz: measure runs incomplete; the log ends with:"; tail -n 8 "$LOGS/bed-spheres-$nx-$nz.txt"; }
    rate "measure spheres" "$LOGS/bed-spheres-$nx-$nz.txt" 1
    grep -E "^(Pair|Neigh|Comm|Modify|Other) " "$LOGS/bed-spheres-$nx-$nz.txt" | tail -5 | sed "s/^/measure spheres: /"
    continue
  fi
  r=${RADIUS[$shape]}
  rst="$LOGS/$shape-$nx-$nz.restart"
  # KEEP=1 keeps the bed after the case in build/gpu-restarts; RESUME=1 continues settling a kept bed
  # by SETTLE more steps instead of releasing a new lattice (a settle longer than one device call)
  kept="$REPO/build/gpu-restarts/$shape-$nx-$nz.restart"
  if [[ ${RESUME:-0} == 1 && -f "$kept" ]]; then
    "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" -var in "$kept" \
      -var radius "$r" -var measure "$settle" -var keep 1 -var out "$rst" > "$LOGS/bed-$shape-$nx-$nz-settle.txt" 2>&1
    echo "settle $shape: resumed from $kept"
  else
    "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.settle_polyhedra" -var shape "$shape" \
      -var radius "$r" -var nx "$nx" -var nz "$nz" -var settle "$settle" -var out "$rst" \
      > "$LOGS/bed-$shape-$nx-$nz-settle.txt" 2>&1
  fi
  grep -h -E "^BED_STATE" "$LOGS/bed-$shape-$nx-$nz-settle.txt" | sed "s/^/settle $shape: /"
  grep -E "^Loop time|^(Pair|Neigh|Comm|Modify|Other) " "$LOGS/bed-$shape-$nx-$nz-settle.txt" | sed "s/^/settle $shape: /"
  for rep in 1 2 3; do
    "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" -var in "$rst" \
      -var radius "$r" -var measure "$measure" > "$LOGS/bed-$shape-$nx-$nz-measure$rep.txt" 2>&1
    rate "measure $shape" "$LOGS/bed-$shape-$nx-$nz-measure$rep.txt"
  done
  grep -E "^(Pair|Neigh|Comm|Modify|Other) " "$LOGS/bed-$shape-$nx-$nz-measure3.txt" | sed "s/^/measure $shape: /"
  grep -h -E "^BED_STATE" "$LOGS/bed-$shape-$nx-$nz-measure3.txt" | sed "s/^/measure $shape: /"
  # RANKS="2 4": the same measure run under mpirun with that many ranks sharing the one GPU (a
  # CUDA+MPI build, issue #7): the MPI path's cost and BED_STATE against the one-rank run
  for n in ${RANKS:-}; do
    mpirun --oversubscribe -np "$n" "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
      -var in "$rst" -var radius "$r" -var measure "$measure" > "$LOGS/bed-$shape-$nx-$nz-ranks$n.txt" 2>&1
    rate "measure $shape ranks $n" "$LOGS/bed-$shape-$nx-$nz-ranks$n.txt"
    grep -E "MPI processor grid|^(Pair|Neigh|Comm|Modify|Other) " "$LOGS/bed-$shape-$nx-$nz-ranks$n.txt" | sed "s/^/measure $shape ranks $n: /"
    grep -h -E "^BED_STATE" "$LOGS/bed-$shape-$nx-$nz-ranks$n.txt" | sed "s/^/measure $shape ranks $n: /"
  done
  # SCREEN_AB=1: the same bed without the pair style's screening pass (POLYHEDRON_KK_SCREEN=0), 3 runs
  # alternating with 3 more runs with it, for a paired comparison on the same warm card
  if [[ ${SCREEN_AB:-0} == 1 ]]; then
    for rep in 1 2 3; do
      for sw in 0 1; do
        POLYHEDRON_KK_SCREEN=$sw "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
          -var in "$rst" -var radius "$r" -var measure "$measure" > "$LOGS/bed-$shape-$nx-$nz-screen$sw-$rep.txt" 2>&1
        rate "measure $shape screen $([[ $sw == 1 ]] && echo on || echo off)" "$LOGS/bed-$shape-$nx-$nz-screen$sw-$rep.txt"
      done
    done
    grep -E "^Pair " "$LOGS/bed-$shape-$nx-$nz-screen0-3.txt" | sed "s/^/measure $shape screen off: /"
    grep -E "^Pair " "$LOGS/bed-$shape-$nx-$nz-screen1-3.txt" | sed "s/^/measure $shape screen on: /"
  fi
  # LB=1: the register-capped convex kernel (POLYHEDRON_KK_LAUNCH_BOUNDS=1, docs/dev/kokkos.md), same bed
  if [[ ${LB:-0} == 1 ]]; then
    POLYHEDRON_KK_LAUNCH_BOUNDS=1 "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
      -var in "$rst" -var radius "$r" -var measure "$measure" > "$LOGS/bed-$shape-$nx-$nz-measure-lb.txt" 2>&1
    rate "measure $shape launch-bounds(128,4)" "$LOGS/bed-$shape-$nx-$nz-measure-lb.txt"
  fi
  # NCU=1: Nsight Compute on one launch of the pair kernel of this bed (occupancy, limiters, memory)
  if [[ ${NCU:-0} == 1 ]] && command -v ncu > /dev/null; then
    timeout 240 ncu --kernel-name-base demangled --kernel-name "regex:PairPolyhedronVolumeKernel.*Tag(Convex|Pieces)" \
      --launch-skip 20 --launch-count 1 --section SpeedOfLight --section Occupancy --section LaunchStats \
      --section MemoryWorkloadAnalysis --section WarpStateStats --section SchedulerStats \
      "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
      -var in "$rst" -var radius "$r" -var measure 40 > "$LOGS/ncu-$shape-$nx-$nz.txt" 2>&1
    echo "ncu $shape rc=$?"
    grep -E "Achieved Occupancy|Theoretical Occupancy|Block Limit|Registers Per|Compute \(SM\) Throughput|Memory Throughput|Duration|Eligible Warps|No Eligible|Local Memory|L1/TEX Hit|Warp Cycles Per Issued" \
      "$LOGS/ncu-$shape-$nx-$nz.txt" | head -24 | sed "s/^/ncu $shape: /"
  fi
  if [[ ${KEEP:-0} == 1 && -f "$rst" ]]; then mkdir -p "$(dirname "$kept")" && cp "$rst" "$kept"; fi
  rm -f "$rst"
done 2>&1 | tee "$LOGS/bench-summary.txt"
