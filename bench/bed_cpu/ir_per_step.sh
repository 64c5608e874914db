#!/usr/bin/env bash
# Machine-independent cost of a settled-bed time step (issue #4): valgrind callgrind instruction counts
# (Ir) of Verlet::run only (setup excluded) per particle-step, for the spheres baseline
# (in.measure_spheres, pair granular) and each polyhedral bed (in.measure_polyhedra), on the restarts of
# run_bench.py (--work DIR), one rank, one thread. Prints a markdown table: Ir per particle-step in all,
# in the pair style's compute(), in the narrow-phase kernel (overlap_core_warm + overlap_core: the warm
# and the full evaluation of touching candidates), and their ratios to the spheres' whole step.
# Unlike run_bench.py's rates (noisy on a shared VM), instruction counts do not depend on the host's
# load; they bound what a kernel or bookkeeping change can buy (time also depends on IPC).
#   bash bench/bed_cpu/ir_per_step.sh WORKDIR [shape ...]    (env: STEPS=50, SPHERE_STEPS=200;
#   POLYHEDRON_BUILD_DIR: another plugin build, e.g. an older commit's, for an A/B)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
STEPS="${STEPS:-50}" SPHERE_STEPS="${SPHERE_STEPS:-200}"
command -v valgrind > /dev/null || { echo "ir_per_step: valgrind is not installed" >&2; exit 1; }
DEPS="${POLYHEDRON_DEPS_DIR:-$REPO/build/deps}" BUILD="${POLYHEDRON_BUILD_DIR:-$REPO/build/polyhedron}"
[[ -x "$DEPS/install/bin/lmp" && -f "$BUILD/plugin/polyhedronplugin.so" ]] || { echo "ir_per_step: build first (scripts/build.sh)" >&2; exit 1; }
# with debug info callgrind_annotate lists a function once per source file it inlines, and the sums
# below would count it several times: a plugin built without -g (the default Release build) only
if readelf -S "$BUILD/plugin/polyhedronplugin.so" | grep -q '\.debug_info'; then
  echo "ir_per_step: $BUILD/plugin/polyhedronplugin.so has debug info (-g); use a build without it" >&2
  exit 1
fi
# bin/lmp's environment, with valgrind on lmp itself (not on the wrapper script)
export LD_LIBRARY_PATH="$BUILD/plugin:$DEPS/install/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" LAMMPS_PLUGIN_PATH="$BUILD/plugin"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
# Inclusive Ir of the functions whose symbol matches $2 (extended regex), summed, from callgrind file $1
incl() {
  callgrind_annotate --inclusive=yes --threshold=100 "$1" 2> /dev/null |
    awk -v re="$2" '$0 ~ re && $1 ~ /^[0-9,]+$/ {gsub(",", "", $1); s += $1} END {printf "%.0f\n", s}'
}
# run CASE DECK RESTART STEPS [vars...]: prints "atoms total pair narrow"
run() {
  local name=$1 deck=$2 rst=$3 steps=$4
  shift 4
  local out="$TMP/$name.cg"
  (cd "$WORK" && OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out" \
    --toggle-collect='*Verlet::run*' "$DEPS/install/bin/lmp" -log none -in "$deck" -var in "$rst" -var measure "$steps" \
    "$@" > "$TMP/$name.log" 2>&1) || { tail -5 "$TMP/$name.log" >&2; exit 1; }
  local atoms total pair narrow
  atoms=$(awk '/^Loop time/ {print $12}' "$TMP/$name.log" | tail -1)
  total=$(awk '/Collected :/ {print $4}' "$TMP/$name.log" | tail -1)
  pair=$(incl "$out" '::compute\(int, int\)')
  narrow=$(incl "$out" 'pcore::detail::overlap_core(_warm)?<')
  [[ -n $atoms && ${total:-0} != 0 && ${pair:-0} != 0 ]] || { echo "ir_per_step: $name gave no counts ($TMP/$name.log)" >&2; tail -5 "$TMP/$name.log" >&2; exit 1; }
  echo "$atoms $total $pair $narrow"
}
echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); callgrind, Verlet::run only;" \
  "polyhedra $STEPS steps, spheres $SPHERE_STEPS steps; 1 rank, OMP_NUM_THREADS=1; plugin $BUILD"
echo
echo "| case | atoms | Ir per particle-step | in the pair style | in the narrow phase | whole step / spheres' step | narrow phase / spheres' step |"
echo "|---|---|---|---|---|---|---|"
read -r sa st sp _ <<< "$(run spheres "$REPO/bench/bed_cpu/in.measure_spheres" "$WORK/spheres_granular.restart" "$SPHERE_STEPS")"
sref=$(python3 -c "print($st / ($sa * $SPHERE_STEPS))")
python3 -c "a,t,p=$sa,$st,$sp; n=a*$SPHERE_STEPS; print(f'| spheres (pair granular) | {a} | {t/n:.0f} | {p/n:.0f} | - | 1 | - |')"
for s in "${SHAPES[@]}"; do
  read -r a t p nr <<< "$(run "$s" "$REPO/bench/bed_cpu/in.measure_polyhedra" "$WORK/$s.restart" "$STEPS" -var radius "${RADIUS[$s]}")"
  python3 -c "a,t,p,q,r=$a,$t,$p,$nr,$sref; n=a*$STEPS; print(f'| $s | {a} | {t/n:.0f} | {p/n:.0f} | {q/n:.0f} | {t/n/r:.1f} | {q/n/r:.1f} |')"
done
