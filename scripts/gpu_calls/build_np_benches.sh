#!/usr/bin/env bash
# Build bench_narrow_phase_kk of several commits for CUDA (sm_90) on this CPU machine, for call_np.sh:
#   bash scripts/gpu_calls/build_np_benches.sh [COMMIT...]   (default: call_np.sh's NP_COMMITS)
# -> .carry/np/bench-COMMIT.xz, and the Kokkos libraries they link in .carry/np/lib. COMMIT-clip (a
# commit from 1ee4398 on): that commit with overlap_convex sent through the clipper alone
# (overlap_core<true, kPathClipOnly>), so its `convex` kernel measures the clip path of that core. They link the CUDA
# Kokkos that scripts/pack_cuda_deps.sh built under /tmp/polyhedron-cache (the one whose inputs match
# deps.lock + patches; unpacked from .carry/polyhedron-deps-cuda-built.tar.xz if missing). ~30 s each.
set -euo pipefail
REPO="$(cd "$(dirname "$0")/../.." && pwd)"
D=""
source "$REPO/scripts/gpu_calls/cuda_deps_here.sh"
cuda_deps_here
commits=("$@")
[[ ${#commits[@]} -gt 0 ]] || read -r -a commits <<< "$(sed -n 's/.*NP_COMMITS:-\([^}]*\)}.*/\1/p' "$REPO/scripts/gpu_calls/call_np.sh")"
mkdir -p "$REPO/.carry/np/lib" && cp -a "$D"/install/lib/libkokkos*.so* "$REPO/.carry/np/lib/"
W=$(mktemp -d)
for c in "${commits[@]}"; do
  [[ -f "$REPO/.carry/np/bench-$c.xz" ]] && { echo "$c: already built"; continue; }
  mkdir -p "$W/src-$c" && git -C "$REPO" archive "${c%-clip}" | tar -x -C "$W/src-$c"
  if [[ $c == *-clip ]]; then
    h="$W/src-$c/src/polyhedron_core/overlap.h"
    [[ $(grep -c 'detail::overlap_core<true>(A, B, r, x, c);' "$h") == 1 ]] || { echo "$c: no single overlap_convex call to patch"; exit 1; }
    sed -i 's/detail::overlap_core<true>(A, B, r, x, c);/detail::overlap_core<true, detail::kPathClipOnly>(A, B, r, x, c);/' "$h"
  fi
  cmake -S "$W/src-$c/bench/narrow_phase_kk" -B "$W/b-$c" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$D/src/lammps/lib/kokkos/bin/nvcc_wrapper" -DKokkos_DIR="$D/install/lib/cmake/Kokkos" \
    -DBENCH_RESOURCE_USAGE=ON > "$W/conf-$c.txt" 2>&1 && cmake --build "$W/b-$c" > "$W/build-$c.txt" 2>&1 ||
    { echo "$c: build failed"; tail -20 "$W/conf-$c.txt" "$W/build-$c.txt"; exit 1; }
  xz -T0 -c "$W/b-$c/bench_narrow_phase_kk" > "$REPO/.carry/np/bench-$c.xz" && echo "$c: built"
done
rm -rf "$W"
