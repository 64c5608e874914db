#!/usr/bin/env bash
# One call for a budget of ~1 000 s (session 13): call 1 with a few CUDA tests (the three that never
# finished on a GPU and the decks session 12 changed), the 1e5 cube bed settled and kept, the warm-cache
# A/B (2 rounds), then the A/B of this tree (session 13's in-place GPU classify) against the plugin of
# the commit before that change (scripts/gpu_ab.sh's "base"), alternating on the same restart:
#   mkdir -p .carry/ab-base && git archive 4b26b7a | tar -x -C .carry/ab-base   # classify as in session 12
cd "$(dirname "$0")/../.." || exit 1
export CTEST_REGEX="${CTEST_REGEX:-kokkos_pair_bed_kk$|kokkos_pair_bed_cpu|kokkos_pair_warm_restart_same|kokkos_wall_box|kokkos_pair_column|kokkos_tile_periodic_bed}"
# LIMIT: the call's time limit in s (less when the budget is nearly spent); the phases scale with it
LIMIT=${LIMIT:-575}
export DEADLINE=${DEADLINE:-$((LIMIT - 215))} AB_UNTIL=${AB_UNTIL:-$((LIMIT - 175))} AB_END=${AB_END:-$((LIMIT - 145))} NAME=${NAME:-s13}
# BED (call1.sh's syntax): the bed; "cube 20 25 8000 1000" (1e4, not settled) when the call must be short
export BED="${BED:-cube 50 40 20000 1000}"
read -r shape nx nz _ _ <<< "$BED"
rst=build/gpu-restarts/$shape-$nx-$nz.restart
bash scripts/gpu_calls/call1.sh
L=/tmp/classify; mkdir -p "$L"; FINAL="${OUT:-build/gpu-logs}"
{
if [[ -f $rst && -d .carry/ab-base && $SECONDS -lt $((LIMIT - 125)) ]]; then
  AB_SRC=.carry/ab-base OUT="$L" timeout $((LIMIT - 35 - SECONDS)) bash scripts/gpu_ab.sh build
  AB_SRC=.carry/ab-base OUT="$L" RESUME=1 AB_REPS=3 timeout $((LIMIT - SECONDS)) bash scripts/gpu_ab.sh bed $shape $nx $nz 0 1000
fi
echo "call_s13 done at ${SECONDS}s"
} 2>&1 | tee "$L/summary.txt"
tar czf "$FINAL/classify-ab.tgz" -C "$L" .
