#!/usr/bin/env bash
# A/B of this tree against the plugin of another commit on the same warm GPU (issue #6): a kernel
# change is measured against its baseline on one card in one call, not against figures of another
# machine. The baseline sources come as a plain tree (git archive COMMIT, carried in .carry/):
#   git archive 18ab2a5 | (mkdir -p .carry/ab-18ab2a5 && tar -x -C .carry/ab-18ab2a5)
# and the dependencies are the ones scripts/gpu_build_and_test.sh set up (build/deps).
#   AB_SRC=.carry/ab-18ab2a5 scripts/gpu_ab.sh build            # baseline plugin -> $AB_BUILD
#   AB_SRC=... scripts/gpu_ab.sh narrow [bench args]            # narrow-phase throughput, both trees
#   AB_SRC=... scripts/gpu_ab.sh bed SHAPE NX NZ SETTLE MEASURE # one bed, measure runs alternating
# bed: the bed is settled with this tree (or taken from build/gpu-restarts/ when RESUME=1 and kept
# there), then measure runs of each variant (AB_VARIANTS, below) alternate on the same restart, AB_REPS
# rounds; "measure SHAPE VARIANT" lines (bench/bed_gpu/run_gpu_bench.sh format) and the BED_STATE lines.
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
AB_SRC="$(cd "${AB_SRC:?AB_SRC: the baseline source tree}" && pwd)"
AB_BUILD="${AB_BUILD:-/tmp/ab-build}"
DEPS="$REPO/build/deps"
LOGS="${OUT:-$REPO/build/gpu-logs}/ab"; mkdir -p "$LOGS"
read -r -a KK <<< "${KK_ARGS:--k on g 1 -sf kk -pk kokkos neigh half newton off}"
declare -A RADIUS=([cube]=0.0043301270189221933 [sphenome]=0.0052705269063011307 [hexp]=0.008336861699178303)
# a variant's log name: '=' and '/' replaced (the device tool does not return names with '=';
# a value may be a path, e.g. POLYHEDRON_DEPS_DIR=/tmp/other-lammps)
logname() { local s=${1//=/-}; echo "${s//\//_}"; }
rate() {
  grep -E "^Loop time" "$2" | awk -v l="$1" \
    '{printf "%s: %s atoms %s steps loop %s s -> %.4g particle-steps/s\n", l, $12, $9, $4, $12*$9/$4}'
}
case "${1:-}" in
  build)
    t0=$SECONDS
    cmake -S "$AB_SRC" -B "$AB_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER="$DEPS/src/lammps/lib/kokkos/bin/nvcc_wrapper" \
      -DPOLYHEDRON_DEPS_DIR="$DEPS" -DPOLYHEDRON_WITH_CGAL=OFF -DPOLYHEDRON_WITH_BENCH=OFF \
      -DPOLYHEDRON_REQUIRE_GTEST=OFF > "$LOGS/configure.txt" 2>&1 &&
    cmake --build "$AB_BUILD" -j "$(nproc)" --target polyhedronplugin > "$LOGS/plugin-build.txt" 2>&1
    rc=$?; echo "ab build ($AB_SRC): rc=$rc in $((SECONDS - t0)) s"; [[ $rc == 0 ]] || tail -30 "$LOGS/plugin-build.txt"
    exit $rc ;;
  narrow)
    shift
    OUT="$LOGS/new" NP_KK_BUILD=/tmp/ab-np-new bash "$REPO/bench/narrow_phase_kk/run_gpu_narrow_phase.sh" "$@" > "$LOGS/narrow-new.txt" 2>&1
    echo "narrow new rc=$?"
    OUT="$LOGS/base" NP_KK_BUILD=/tmp/ab-np-base POLYHEDRON_DEPS_DIR="$DEPS" \
      bash "$AB_SRC/bench/narrow_phase_kk/run_gpu_narrow_phase.sh" "$@" > "$LOGS/narrow-base.txt" 2>&1
    echo "narrow base rc=$?"
    for t in new base; do echo "== $t"; grep -E "^\|" "$LOGS/$t/narrow_phase_kk/narrow_phase_kk.md" 2>/dev/null | grep -E "convex|---|A x B"; done ;;
  bed)
    shape=$2 nx=$3 nz=$4 settle=$5 measure=$6 r=${RADIUS[$2]}
    [[ " ${AB_VARIANTS:-new base} " != *" base "* || -f "$AB_BUILD/plugin/polyhedronplugin.so" ]] ||
      { echo "ab bed: no baseline plugin (run 'build' first)"; exit 1; }
    rst="$LOGS/$shape-$nx-$nz.restart" kept="$REPO/build/gpu-restarts/$shape-$nx-$nz.restart"
    if [[ ${RESUME:-0} == 1 && -f "$kept" ]]; then
      cp "$kept" "$rst"; echo "ab $shape: bed from $kept"
    else
      "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.settle_polyhedra" -var shape "$shape" \
        -var radius "$r" -var nx "$nx" -var nz "$nz" -var settle "$settle" -var out "$rst" > "$LOGS/$shape-settle.txt" 2>&1
      grep -h -E "^BED_STATE|^Loop time" "$LOGS/$shape-settle.txt" | sed "s/^/settle $shape: /"
    fi
    # AB_VARIANTS: "base" (the baseline plugin), "new", or NAME=VALUE (this tree's plugin with that
    # environment variable, e.g. POLYHEDRON_KK_SPLIT=0); AB_REPS rounds over all of them
    read -r -a variants <<< "${AB_VARIANTS:-new base}"
    for ((rep = 1; rep <= ${AB_REPS:-3}; rep++)); do
      for t in "${variants[@]}"; do
        b="$REPO/build/polyhedron" e=(); [[ $t == base ]] && b="$AB_BUILD"; [[ $t == *=* ]] && e=("$t")
        env "${e[@]}" POLYHEDRON_BUILD_DIR="$b" "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
          -var in "$rst" -var radius "$r" -var measure "$measure" > "$LOGS/$shape-$(logname "$t")-$rep.txt" 2>&1
        rate "measure $shape $t" "$LOGS/$shape-$(logname "$t")-$rep.txt"
      done
    done
    for t in "${variants[@]}"; do
      grep -E "^(Pair|Neigh|Comm|Modify|Other) " "$LOGS/$shape-$(logname "$t")-${AB_REPS:-3}.txt" | sed "s/^/measure $shape $t: /"
      grep -h -E "^BED_STATE" "$LOGS/$shape-$(logname "$t")-${AB_REPS:-3}.txt" | sed "s/^/measure $shape $t: /"
    done
    [[ ${KEEP:-0} == 1 ]] && mkdir -p "$(dirname "$kept")" && cp "$rst" "$kept"
    rm -f "$rst" ;;
  *) echo "usage: AB_SRC=DIR $0 build | narrow [args] | bed SHAPE NX NZ SETTLE MEASURE" >&2; exit 2 ;;
esac
