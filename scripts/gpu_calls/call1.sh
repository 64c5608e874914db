#!/usr/bin/env bash
# call 1 on a fresh GPU machine (written in session 11): prebuilt deps (or the source pack), plugin, ctest -L kokkos,
# a 1e5 cube bed settled 20000 steps + 3 measure runs (kept for the next call), then while time is left
# a warm-cache A/B on it (POLYHEDRON_KK_WARM=1 against the default kernel, alternating)
cd "$(dirname "$0")/../.." || exit 1
export CTEST_LABELS=kokkos SPHERES_CHECK=0 KEEP=1 NARROW=0
FINAL="${OUT:-build/gpu-logs}"
DEADLINE=470 bash scripts/gpu_session.sh cube 50 40 20000 1000
ls -la build/gpu-restarts 2>/dev/null
L=/tmp/s11c1ab; mkdir -p "$L"
rst=build/gpu-restarts/cube-50-40.restart; r=0.0043301270189221933
rate() { grep -E "^Loop time" "$2" | awk -v l="$1" '{printf "%s: %s atoms %s steps loop %s s -> %.4g particle-steps/s\n", l, $12, $9, $4, $12*$9/$4}'; }
{
for rep in 1 2 3; do
  for v in warm fused; do
    [[ -f $rst && $SECONDS -lt 545 ]] || break 2
    e=(); [[ $v == warm ]] && e=(POLYHEDRON_KK_WARM=1)
    env "${e[@]}" timeout $((570 - SECONDS)) bin/lmp -log none -k on g 1 -sf kk -pk kokkos neigh half newton off \
      -in bench/bed_cpu/in.measure_polyhedra -var in $rst -var radius $r -var measure 1000 > "$L/ab-$v-$rep.txt" 2>&1
    rate "ab cube $v" "$L/ab-$v-$rep.txt"
    grep -E "^BED_STATE|^WARM_SHARE|^Pair " "$L/ab-$v-$rep.txt" | sed "s/^/  $v: /"
  done
done
echo "call1 done at ${SECONDS}s"
} 2>&1 | tee "$L/ab-summary.txt"
tar czf "$FINAL/ab-call1.tgz" -C "$L" .
