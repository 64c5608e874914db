#!/usr/bin/env bash
# A/B of pair_style polyhedron/volume's warm caches on settled CPU beds: times in.measure_polyhedra on
# the restarts of run_bench.py (--work DIR) with warm yes and warm no alternately, REPS times each, one
# MPI rank, one thread, and prints a markdown table (mean +- sample sd of particle-steps/s, the speed-up,
# and the BED_STATE lines, which must be the same: the caches change the cost, not the result).
#   bash bench/bed_cpu/warm_ab.sh WORKDIR [shape ...]     (env: REPS=3 MEASURE=2000)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
REPS="${REPS:-3}" MEASURE="${MEASURE:-2000}"
rate() { awk '/^Loop time/ {print $12 * $9 / $4}' "$1" | tail -1; }
stats() { python3 -c 'import sys,statistics as s; v=[float(x) for x in sys.argv[1:]]; print(f"{s.mean(v):.4g} {s.stdev(v) if len(v)>1 else 0:.2g}")' "$@"; }
echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load before: $(cut -d' ' -f1 /proc/loadavg); $REPS x $MEASURE steps per variant, alternating, 1 rank, OMP_NUM_THREADS=1"
echo
echo "| shape | atoms | warm yes (p-s/s) | warm no (p-s/s) | speed-up | warm share | BED_STATE identical |"
echo "|---|---|---|---|---|---|---|"
for s in "${SHAPES[@]}"; do
  declare -a ry=() rn=()
  for ((k = 0; k < REPS; k++)); do
    for w in yes no; do
      log="$WORK/warm_ab-$s-$w-$k.log"
      (cd "$WORK" && OMP_NUM_THREADS=1 "$REPO/bin/lmp" -log none -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
        -var in "$WORK/$s.restart" -var radius "${RADIUS[$s]}" -var measure "$MEASURE" -var warm "$w" > "$log" 2>&1)
      if [[ $w == yes ]]; then ry+=("$(rate "$log")"); else rn+=("$(rate "$log")"); fi
    done
  done
  read -r my sy <<< "$(stats "${ry[@]}")"
  read -r mn sn <<< "$(stats "${rn[@]}")"
  atoms=$(awk '/^Loop time/ {print $12}' "$WORK/warm_ab-$s-yes-0.log" | tail -1)
  same=yes
  ref=$(grep '^BED_STATE' "$WORK/warm_ab-$s-yes-0.log")
  for f in "$WORK"/warm_ab-"$s"-*.log; do [[ "$(grep '^BED_STATE' "$f")" == "$ref" ]] || same=no; done
  share=$(awk '/^WARM_SHARE/ {print $2}' "$WORK/warm_ab-$s-yes-0.log")
  echo "| $s | $atoms | $my +- $sy | $mn +- $sn | $(python3 -c "print(f'{$my/$mn:.3f}')") | ${share:-?} | $same |"
done
