#!/usr/bin/env bash
# Session 18: the GPU regression bisected with the narrow-phase benchmark alone (no LAMMPS, no build on
# the device; ~2 min). The narrow phase itself regressed: cube x cube touching pairs through
# overlap_convex ran at 4.39e8 pairs/s on an H100 in session 5 and 7.15e7 in session 18. The
# bench_narrow_phase_kk executables of NP_COMMITS were built on the CPU machine (CUDA sm_90, against the
# prebuilt CUDA Kokkos of .carry/polyhedron-deps-cuda-built.tar.xz; /tmp/np/build.sh of session 18) and
# carried in .carry/np/ with the Kokkos libraries (.carry/np/lib). Each runs the touching and rejected
# cube x cube and sphenome x sphenome sets; two rounds, the commits alternating.
cd "$(dirname "$0")/../.." || exit 1
CALL=np
DEADLINE=${DEADLINE:-200}
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv,noheader
export LD_LIBRARY_PATH="$PWD/.carry/np/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
NP_COMMITS=${NP_COMMITS:-18ab2a5 2ae0433 1ee4398 fbab1fa 13d0e06 b8e351e 65e8327 464b66c fee4374 da7b203}
for rep in 1 2; do
  for c in $NP_COMMITS; do
    [[ $(left 15) -gt 0 ]] || break 2
    mkdir -p "$L/np-$c-$rep"
    timeout "$(left 5)" .carry/np/bench-$c --out "$L/np-$c-$rep" --cases cube:cube,sphenome:sphenome \
      --sets touching,rejected --repeats 5 --host-repeats 1 > "$L/np-$c-$rep/run.txt" 2>&1
    echo "== $c round $rep rc=$? at ${SECONDS}s"
    grep -E "device .* pairs/s" "$L/np-$c-$rep/run.txt" | awk '{print "  " $1 $2 $3, $4, $5, $8, $9}'
  done
done
echo "np done at ${SECONDS}s"
