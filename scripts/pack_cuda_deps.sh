#!/usr/bin/env bash
# Build the CUDA dependencies (Kokkos 3.4.01 CUDA + LAMMPS with KOKKOS, sm_90) here, where nvcc is but no
# GPU, and pack what the plugin build and the runs need into .carry/polyhedron-deps-cuda-built.tar.xz:
# scripts/gpu_build_and_test.sh on the GPU machine then unpacks it instead of building for ~5 minutes
# of device time. The build lives under /tmp/polyhedron-cache, the path the GPU scripts use, because
# CMake packages and rpaths hold absolute paths. ~20 minutes on 2 cores.
#   scripts/pack_cuda_deps.sh [--jobs N]
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="$(nproc)"; [[ "${1:-}" == "--jobs" ]] && JOBS="$2"
export POLYHEDRON_CACHE=/tmp/polyhedron-cache
export POLYHEDRON_PACK="$REPO/.carry/polyhedron-deps.tar.xz"
[[ -f "$POLYHEDRON_PACK" ]] || bash "$REPO/scripts/pack_deps.sh"
# a throw-away clone: bootstrap links build/deps of its repository to the build it makes
WORK="$(mktemp -d)"; trap 'rm -rf "$WORK"' EXIT
git clone -q "$REPO" "$WORK/repo"
bash "$WORK/repo/scripts/bootstrap.sh" --cuda --no-apt --jobs "$JOBS"
DEPS="$(readlink -f "$WORK/repo/build/deps")"
top="$(basename "$DEPS")"
# what the build depends on (pinned sources, patches): the GPU side uses the pack only when it matches
cat "$REPO/scripts/deps.lock" "$REPO"/patches/*.patch | sha256sum | cut -d' ' -f1 > "$DEPS/PREBUILT_INPUTS"
# sources (headers for the plugin, nvcc_wrapper), install (libraries, lmp, Kokkos CMake package) and the
# build tree's generated headers and caches, without its object files and second copies of the libraries
# (the plugin links install/lib; ~20 MB packed)
tar -C "$POLYHEDRON_CACHE" -cJf "$REPO/.carry/polyhedron-deps-cuda-built.tar.xz" \
  --exclude='*.o' --exclude='*.a' --exclude="$top/build/CMakeFiles" --exclude="$top/build/lib/kokkos/*/CMakeFiles" \
  --exclude="$top/build/liblammps.so*" --exclude="$top/build/lib/kokkos/*/src/*.so*" --exclude="$top/build/*.ninja" \
  --exclude="$top/build/.ninja_*" --exclude="$top/src/lammps/lib/kokkos/doc" --exclude="$top/src/lammps/lib/kokkos/tpls/gtest" \
  "$top/src" "$top/install" "$top/build" "$top/COMPLETE" "$top/PREBUILT_INPUTS"
ls -la "$REPO/.carry/polyhedron-deps-cuda-built.tar.xz"
