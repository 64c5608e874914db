#!/usr/bin/env bash
# Narrow-phase throughput on the GPU (issue #6): builds bench/narrow_phase_kk against the CUDA Kokkos
# that scripts/gpu_build_and_test.sh installed (build/deps/install), with Kokkos's nvcc_wrapper, and
# runs it. Results (narrow_phase_kk.{md,csv}, run log, build log with registers/stack per kernel) go to
# $OUT/narrow_phase_kk (or build/gpu-logs/narrow_phase_kk). Extra arguments go to the benchmark, e.g.
#   bench/narrow_phase_kk/run_gpu_narrow_phase.sh --pairs 4194304 --cases cube:cube
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
DEPS="${POLYHEDRON_DEPS_DIR:-$REPO/build/deps}"
RES="${OUT:-$REPO/build/gpu-logs}/narrow_phase_kk"; mkdir -p "$RES"
BUILD="${NP_KK_BUILD:-/tmp/build-np-kk}"
WRAP="$DEPS/src/lammps/lib/kokkos/bin/nvcc_wrapper"
KDIR="$DEPS/install/lib/cmake/Kokkos"
[[ -f "$KDIR/KokkosConfig.cmake" && -x "$WRAP" ]] || {
  echo "run_gpu_narrow_phase: no Kokkos install at $KDIR or no $WRAP (run scripts/gpu_build_and_test.sh first)" >&2; exit 1; }
{ nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv,noheader 2>&1 || true
  nvcc --version | tail -2; nproc; } | tee "$RES/machine.txt"
gen=(); command -v ninja > /dev/null && gen=(-G Ninja)
t0=$(date +%s)
cmake -S "$REPO/bench/narrow_phase_kk" -B "$BUILD" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$WRAP" -DKokkos_DIR="$KDIR" -DBENCH_RESOURCE_USAGE=ON > "$RES/configure.txt" 2>&1 ||
  { tail -30 "$RES/configure.txt"; exit 1; }
cmake --build "$BUILD" -j "$(nproc)" -v > "$RES/build.txt" 2>&1 || { tail -40 "$RES/build.txt"; exit 1; }
echo "run_gpu_narrow_phase: build $(( $(date +%s) - t0 )) s"
# registers / stack of the benchmark's kernels (ptxas --resource-usage; the functor name is in the entry)
awk '/Compiling entry function/ { p = /NarrowPhase/ } p && /Compiling entry|stack frame|registers/' \
  "$RES/build.txt" > "$RES/resource-usage.txt" || true
cat "$RES/resource-usage.txt"
LD_LIBRARY_PATH="$DEPS/install/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$BUILD/bench_narrow_phase_kk" --out "$RES" "$@" 2>&1 | tee "$RES/run.txt"
exit "${PIPESTATUS[0]}"
