#!/usr/bin/env bash
# One short call on a fresh GPU machine (written in session 12, for a nearly spent device budget): build,
# the warm-cache CUDA test (lammps.kokkos_pair_warm_same), a 1e4 cube bed (20 x 20 x 25) released and
# run 8 000 steps and kept, then the warm-cache A/B on it (POLYHEDRON_KK_WARM=1 against the default
# kernel, alternating): the session 11 comparison again, after session 12's warm edge walk.
cd "$(dirname "$0")/../.." || exit 1
export CTEST_REGEX="${CTEST_REGEX:-kokkos_pair_warm_same}" SPHERES_CHECK=0 KEEP=1 NARROW=0
FINAL="${OUT:-build/gpu-logs}"
DEADLINE=${DEADLINE:-330} bash scripts/gpu_session.sh cube 20 25 8000 1000
L=/tmp/s12ab; mkdir -p "$L"
rst=build/gpu-restarts/cube-20-25.restart; r=0.0043301270189221933
rate() { grep -E "^Loop time" "$2" | awk -v l="$1" '{printf "%s: %s atoms %s steps loop %s s -> %.4g particle-steps/s\n", l, $12, $9, $4, $12*$9/$4}'; }
{
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
for rep in 1 2 3; do
  for v in warm fused; do
    [[ -f $rst && $SECONDS -lt ${AB_UNTIL:-400} ]] || break 2
    e=(); [[ $v == warm ]] && e=(POLYHEDRON_KK_WARM=1)
    env "${e[@]}" timeout 60 bin/lmp -log none -k on g 1 -sf kk -pk kokkos neigh half newton off \
      -in bench/bed_cpu/in.measure_polyhedra -var in $rst -var radius $r -var measure 1000 > "$L/ab-$v-$rep.txt" 2>&1
    rate "ab cube $v" "$L/ab-$v-$rep.txt"
    grep -E "^BED_STATE|^WARM_SHARE|^Pair " "$L/ab-$v-$rep.txt" | sed "s/^/  $v: /"
  done
done
echo "call done at ${SECONDS}s"
} 2>&1 | tee "$L/ab-summary.txt"
tar czf "$FINAL/ab-warm.tgz" -C "$L" .
