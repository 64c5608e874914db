# Shared by the bed_cpu shell scripts (sourced): strict mode, the repository, the work folder of
# run_bench.py's restarts ($1, shifted off), the shapes asked for (default cube), each bed's
# bounding radius at 0.125 cm^3 (run_bench.py's RADIUS; in.measure_polyhedra's neighbour skin), and
# the rate of a log and mean/sample sd of numbers.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WORK="$(cd "$1" && pwd)"
shift
SHAPES=("${@:-cube}")
declare -A RADIUS=([cube]=0.0043301270189221933 [ttet]=0.0042050144333848566 [biluna]=0.0048083350033930224
  [sphenome]=0.0052705269063011307 [hexp]=0.008336861699178303 [crossp]=0.0084059152886253839
  [sphere]=0.0031017524544970001)
rate() { awk '/^Loop time/ {print $12 * $9 / $4}' "$1" | tail -1; }
stats() { python3 -c 'import sys,statistics as s; v=[float(x) for x in sys.argv[1:]]; print(f"{s.mean(v):.4g} {s.stdev(v) if len(v)>1 else 0:.2g}")' "$@"; }
# The A/B scripts' run: ab_shape PREFIX SHAPE A_BUILD A_VARS B_BUILD B_VARS runs in.measure_polyhedra on
# SHAPE's restart REPS times per variant, alternating (A first), MEASURE steps, one rank, one thread,
# with the plugin of A_BUILD / B_BUILD and the extra deck variables A_VARS / B_VARS ("-var warm no");
# logs WORK/PREFIX-SHAPE-{A,B}-k.log. Sets AB_A, AB_B ("mean sd" of particle-steps/s), AB_ATOMS and
# AB_SAME (yes: every run's BED_STATE line is the same).
ab_shape() {
  local prefix=$1 s=$2 abuild=$3 avars=$4 bbuild=$5 bvars=$6 k v log dir vars ref f
  local -a ra=() rb=()
  rm -f "$WORK/$prefix-$s"-*.log    # an earlier A/B's logs would enter the BED_STATE comparison
  for ((k = 0; k < REPS; k++)); do
    for v in A B; do
      log="$WORK/$prefix-$s-$v-$k.log"
      if [[ $v == A ]]; then dir=$abuild vars=$avars; else dir=$bbuild vars=$bvars; fi
      # shellcheck disable=SC2086 # vars: several words
      (cd "$WORK" && OMP_NUM_THREADS=1 POLYHEDRON_BUILD_DIR="$dir" "$REPO/bin/lmp" -log none \
        -in "$REPO/bench/bed_cpu/in.measure_polyhedra" -var in "$WORK/$s.restart" -var radius "${RADIUS[$s]}" \
        -var measure "$MEASURE" $vars > "$log" 2>&1) || { echo "run failed ($log)" >&2; tail -3 "$log" >&2; exit 1; }
      if [[ $v == A ]]; then ra+=("$(rate "$log")"); else rb+=("$(rate "$log")"); fi
    done
  done
  AB_A=$(stats "${ra[@]}")
  AB_B=$(stats "${rb[@]}")
  AB_ATOMS=$(awk '/^Loop time/ {print $12}' "$WORK/$prefix-$s-A-0.log" | tail -1)
  AB_SAME=yes
  ref=$(grep '^BED_STATE' "$WORK/$prefix-$s-A-0.log")
  for f in "$WORK/$prefix-$s"-*.log; do [[ "$(grep '^BED_STATE' "$f")" == "$ref" ]] || AB_SAME=no; done
}
ab_header() {
  echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load before: $(cut -d' ' -f1 /proc/loadavg);" \
    "$REPS x $MEASURE steps per variant, alternating, 1 rank, OMP_NUM_THREADS=1"
}
# ab_row SHAPE RATIO [EXTRA]: the table row of the last ab_shape: rates of A and B, RATIO ("B/A" or
# "A/B"), an optional extra cell, and whether the BED_STATE lines agree.
ab_row() {
  local ma sa mb sb r
  read -r ma sa <<< "$AB_A"
  read -r mb sb <<< "$AB_B"
  if [[ $2 == B/A ]]; then r=$(python3 -c "print(f'{$mb/$ma:.3f}')"); else r=$(python3 -c "print(f'{$ma/$mb:.3f}')"); fi
  echo "| $1 | $AB_ATOMS | $ma +- $sa | $mb +- $sb | $r |${3:+ $3 |} $AB_SAME |"
}
