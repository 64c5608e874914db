#!/usr/bin/env bash
# Build the CUDA plugin of a commit on this CPU machine, for call_s18.sh (its build on the device then
# costs nothing):  bash scripts/gpu_calls/build_cuda_plugin.sh COMMIT
#   -> .carry/plugins/COMMIT/polyhedronplugin.so.xz (~1.2 MB; 6.7 MB unpacked)
# Against the prebuilt CUDA dependencies under /tmp/polyhedron-cache (the ones whose inputs match
# deps.lock + patches; the device unpacks the same pack to the same path, so the plugin's paths hold
# there). Every source goes through nvcc_wrapper: ~2-4 min on 2 cores.
set -euo pipefail
REPO="$(cd "$(dirname "$0")/../.." && pwd)"
c=${1:?commit}
D=""
source "$REPO/scripts/gpu_calls/cuda_deps_here.sh"
cuda_deps_here
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
git -C "$REPO" archive "$c" | tar -x -C "$W"
cmake -S "$W" -B "$W/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$D/src/lammps/lib/kokkos/bin/nvcc_wrapper" \
  -DPOLYHEDRON_DEPS_DIR="$D" -DPOLYHEDRON_WITH_CGAL=OFF -DPOLYHEDRON_WITH_BENCH=OFF -DPOLYHEDRON_REQUIRE_GTEST=OFF > "$W/configure.txt" 2>&1 ||
  { tail -20 "$W/configure.txt"; exit 1; }
cmake --build "$W/build" -j "$(nproc)" --target polyhedronplugin > "$W/build.txt" 2>&1 || { tail -30 "$W/build.txt"; exit 1; }
mkdir -p "$REPO/.carry/plugins/$c" && xz -T0 -c "$W/build/plugin/polyhedronplugin.so" > "$REPO/.carry/plugins/$c/polyhedronplugin.so.xz"
echo "build_cuda_plugin: $c -> .carry/plugins/$c/polyhedronplugin.so.xz ($(du -h "$REPO/.carry/plugins/$c/polyhedronplugin.so.xz" | cut -f1))"
