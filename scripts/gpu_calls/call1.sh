#!/usr/bin/env bash
# call 1 on a fresh GPU machine (written in session 11): prebuilt deps (or the source pack), plugin, ctest -L kokkos,
# a 1e5 cube bed settled 20000 steps + 3 measure runs (kept for the next call), then while time is left
# a warm-cache A/B on it (POLYHEDRON_KK_WARM=1 against the default kernel, alternating).
# Environment (call_warm_ab.sh sets them for its short variant): BED ("cube NX NZ SETTLE MEASURE"),
# DEADLINE (s, for build + tests + bed), AB_UNTIL (no A/B run starts after it), AB_END (each run's
# timeout ends there), NAME (log folder and tarball), CTEST_REGEX/CTEST_LABELS (scripts/gpu_build_and_test.sh).
cd "$(dirname "$0")/../.." || exit 1
export CTEST_LABELS="${CTEST_LABELS:-kokkos}" SPHERES_CHECK=0 KEEP=1 NARROW=0
FINAL="${OUT:-build/gpu-logs}"
read -r shape nx nz settle measure <<< "${BED:-cube 50 40 20000 1000}"
DEADLINE=${DEADLINE:-470} bash scripts/gpu_session.sh "$shape" "$nx" "$nz" "$settle" "$measure"
ls -la build/gpu-restarts 2>/dev/null
NAME=${NAME:-call1}; L=/tmp/ab-$NAME; mkdir -p "$L"
rst=build/gpu-restarts/$shape-$nx-$nz.restart; r=0.0043301270189221933
rate() { grep -E "^Loop time" "$2" | awk -v l="$1" '{printf "%s: %s atoms %s steps loop %s s -> %.4g particle-steps/s\n", l, $12, $9, $4, $12*$9/$4}'; }
{
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
for rep in 1 2 3; do
  for v in warm fused; do
    [[ -f $rst && $SECONDS -lt ${AB_UNTIL:-545} ]] || break 2
    e=(); [[ $v == warm ]] && e=(POLYHEDRON_KK_WARM=1)
    env "${e[@]}" timeout $((${AB_END:-570} - SECONDS)) bin/lmp -log none -k on g 1 -sf kk -pk kokkos neigh half newton off \
      -in bench/bed_cpu/in.measure_polyhedra -var in $rst -var radius $r -var measure 1000 > "$L/ab-$v-$rep.txt" 2>&1
    rate "ab $shape $v" "$L/ab-$v-$rep.txt"
    grep -E "^BED_STATE|^WARM_SHARE|^Pair " "$L/ab-$v-$rep.txt" | sed "s/^/  $v: /"
  done
done
echo "$NAME done at ${SECONDS}s"
} 2>&1 | tee "$L/ab-summary.txt"
tar czf "$FINAL/ab-$NAME.tgz" -C "$L" .
