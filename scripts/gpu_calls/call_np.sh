#!/usr/bin/env bash
# Session 18: the GPU regression bisected with the narrow-phase benchmark alone (no LAMMPS, no build on
# the device; ~2 min). The narrow phase itself regressed: cube x cube touching pairs through
# overlap_convex ran at 4.39e8 pairs/s on an H100 in session 5 and 7.15e7 in session 18. The
# bench_narrow_phase_kk executables of NP_COMMITS were built on the CPU machine (CUDA sm_90, against the
# prebuilt CUDA Kokkos of .carry/polyhedron-deps-cuda-built.tar.xz: build_np_benches.sh) and
# carried in .carry/np/ with the Kokkos libraries (.carry/np/lib); C-clip: commit C with its convex
# kernel through the clipper alone (build_np_benches.sh), so that the clip path is followed from 18ab2a5
# (whose convex kernel is the clipper) to cecb54e (its own `clip` kernel). Each runs the touching and rejected
# cube x cube and sphenome x sphenome sets; two rounds, the commits alternating. Then Nsight Compute
# (ncu) on one launch of one kernel (cube x cube touching) per NP_NCU entry COMMIT:K (K: 2 = convex,
# overlap_convex; 4 = clip, the clipper alone, from cecb54e): stall reasons (no instruction = i-cache),
# divergence (threads per instruction), local memory.
# cecb54e is this code's GPU kernel (the same SASS as da7b203's convex kernel, plus the clip kernel).
cd "$(dirname "$0")/../.." || exit 1
CALL=np_bisect
DEADLINE=${DEADLINE:-260}
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv,noheader
export LD_LIBRARY_PATH="$PWD/.carry/np/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
B=/tmp/np_bench; mkdir -p $B
for x in .carry/np/bench-*.xz; do b=$(basename "$x" .xz); xz -dc "$x" > $B/$b && chmod +x $B/$b; done
NP_COMMITS=${NP_COMMITS:-18ab2a5 2ae0433 1ee4398 1ee4398-clip fbab1fa fbab1fa-clip 13d0e06 13d0e06-clip b8e351e b8e351e-clip 65e8327 65e8327-clip 464b66c 464b66c-clip fee4374 fee4374-clip cecb54e}
for rep in 1 2; do
  for c in $NP_COMMITS; do
    [[ $(left 15) -gt 0 ]] || break 2
    mkdir -p "$L/np-$c-$rep"
    timeout "$(left 5)" $B/bench-$c --out "$L/np-$c-$rep" --cases cube:cube,sphenome:sphenome \
      --sets touching,rejected --repeats 5 --host-repeats 1 > "$L/np-$c-$rep/run.txt" 2>&1
    echo "== $c round $rep rc=$? at ${SECONDS}s"
    # the reply shows the convex and clip rows (the full tables come back in the files)
    grep -E "device .* pairs/s" "$L/np-$c-$rep/run.txt" | awk '$5 == "convex" || $5 == "clip" {print "  " $1 "x" $3, $4, $5, $9}'
  done
done
for ck in $([[ $(command -v ncu) ]] && echo ${NP_NCU-18ab2a5:2 1ee4398:2 cecb54e:2 cecb54e:4}); do
  [[ $(left 40) -gt 0 ]] || break
  c=${ck%:*} k=${ck#*:}
  mkdir -p "$L/ncu-$c-$k"
  timeout "$(left 5)" ncu --kernel-name-base demangled --kernel-name "regex:NarrowPhase<[^>]*$k>" --launch-count 1 \
    --section LaunchStats --section Occupancy --section SpeedOfLight --section WarpStateStats \
    --section InstructionStats --section SourceCounters --section MemoryWorkloadAnalysis \
    $B/bench-$c --out "$L/ncu-$c-$k" --cases cube:cube --sets touching --repeats 1 --host-repeats 1 \
    > "$L/ncu-$c-$k.txt" 2>&1
  echo "== ncu $c kernel $k rc=$? at ${SECONDS}s"
  grep -E "Duration|Executed Ipc A|Warp Cycles Per Issued|No Instruction|Avg. Active Threads Per Warp|Branch Efficiency|Local|Registers Per|Achieved Occupancy|Executed Instructions  " \
    "$L/ncu-$c-$k.txt" | head -24 | sed "s/^/  ncu $c:$k: /"
done
echo "np done at ${SECONDS}s"
