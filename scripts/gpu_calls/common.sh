# Sourced by the call scripts: CALL (a name), DEADLINE (s) -> logs in /tmp/CALL, copied to $OUT as
# session.txt + gpu-logs-CALL.tgz at exit (also on a timeout); left, rate and KK for the runs.
DEADLINE=${DEADLINE:-575}
FINAL="${OUT:-build/gpu-logs}"; L=/tmp/$CALL; mkdir -p "$L" "$FINAL"
exec > >(tee "$L/session.txt") 2>&1
pack() { cp "$L/session.txt" "$FINAL/"; tar czf "$FINAL/gpu-logs-$CALL.tgz" -C "$L" .; }
trap pack EXIT
left() { echo $((DEADLINE - SECONDS - ${1:-0})); }
KK="-k on g 1 -sf kk -pk kokkos neigh half newton off"
# rate LABEL LOG: one line per timed run (bench/bed_gpu/run_gpu_bench.sh's format)
rate() { grep -E "^Loop time" "$2" | awk -v l="$1" '{printf "%s: %s atoms %s steps loop %s s -> %.4g particle-steps/s\n", l, $12, $9, $4, $12*$9/$4}'; }

# tile SHAPE RADIUS RESTART (session 13): a kept 1e5 bed tiled 3 x 3 into a 9e5-particle bed
# (in.measure_polyhedra -var tile 3), 300 steps
tile() {  # tile SHAPE RADIUS RESTART
  [[ -f $3 && $(left 90) -gt 0 ]] || return
  timeout "$(left 20)" bin/lmp -log none $KK -in bench/bed_cpu/in.measure_polyhedra -var in $3 -var radius $2 \
    -var shape $1 -var tile 3 -var measure 300 > "$L/tile3-$1.txt" 2>&1
  rate "tile3 $1" "$L/tile3-$1.txt"
  grep -E "^(Pair|Neigh|Comm|Modify|Other) |^BED_STATE|^WARM_SHARE|ERROR" "$L/tile3-$1.txt" | sed "s/^/  tile3 $1: /"
}

# narrow [MIN_LEFT]: the narrow-phase throughput (bench/narrow_phase_kk; its build alone is ~1-2 min)
# when at least MIN_LEFT s (default 130) are left, and its table
narrow() {
  [[ $(left "${1:-130}") -gt 0 ]] || return
  OUT="$L" timeout "$(left 10)" bash bench/narrow_phase_kk/run_gpu_narrow_phase.sh > "$L/narrow-phase-kk.txt" 2>&1
  grep -E "^\|" "$L/narrow_phase_kk/narrow_phase_kk.md" 2>/dev/null | head -30
}
# need_plugin: stop unless an earlier call on this warm machine built this tree's plugin
need_plugin() {
  [[ -f build/polyhedron/plugin/polyhedronplugin.so ]] || { echo "no plugin: run call_s15.sh first"; exit 1; }
}

# The A/B runs of other commits' plugins on one cube bed (call_s15.sh, call_s18.sh). They read r (the
# cube radius), NX NZ SETTLE MEASURE, and the decks of 18ab2a5 (.carry/ab-18ab2a5: its beds are history
# layout 2, the old pair_style syntax).
# lmp_with BUILD LOG ARGS...: this repository's LAMMPS with that build's plugin
lmp_with() {
  local b=$1 log=$2; shift 2
  POLYHEDRON_BUILD_DIR=$b timeout "$(left 15)" bin/lmp -log none $KK "$@" > "$log" 2>&1
}
# settle_old: the bed settled by 18ab2a5's plugin -> /tmp/old.restart (a warm machine keeps it)
settle_old() {
  [[ -f /tmp/old.restart ]] && return
  lmp_with build/ab-18ab2a5 "$L/settle-old.txt" -in .carry/ab-18ab2a5/bench/bed_cpu/in.settle_polyhedra -var shape cube \
    -var radius "$r" -var nx "$NX" -var nz "$NZ" -var settle "$SETTLE" -var out /tmp/old.restart.part &&
    mv /tmp/old.restart.part /tmp/old.restart
  rate "settle 18ab2a5" "$L/settle-old.txt"
}
# measure_old C REP: one measure run of build/ab-C's plugin on /tmp/old.restart (timings of the first
# round also printed)
measure_old() {
  lmp_with "build/ab-$1" "$L/old-$1-$2.txt" -in .carry/ab-18ab2a5/bench/bed_cpu/in.measure_polyhedra -var in /tmp/old.restart \
    -var radius "$r" -var measure "$MEASURE"
  rate "measure cube $1" "$L/old-$1-$2.txt"
  [[ $2 == 1 ]] && grep -E "^(Pair|Modify) |^BED_STATE|^ERROR" "$L/old-$1-$2.txt" | sed "s/^/  $1: /"
}
