#!/usr/bin/env bash
# Before a device call (no device time): are the packs in .carry/ usable on the GPU machine? A stale
# prebuilt CUDA pack (built from other deps.lock/patches than the tree's) makes the GPU side rebuild
# Kokkos + LAMMPS (~200 s of the call; session 15). Also lists the baseline trees a call may need.
#   bash scripts/gpu_calls/preflight.sh [tree ...]    e.g. ab-18ab2a5 ab-2ae0433 ab-1ee4398 (call_s15.sh)
# Exit 1 when something a call needs is missing or stale.
cd "$(dirname "$0")/../.." || exit 1
rc=0
[[ -f .carry/polyhedron-deps.tar.xz ]] || { echo "missing .carry/polyhedron-deps.tar.xz: bash scripts/pack_deps.sh"; rc=1; }
p=.carry/polyhedron-deps-cuda-built.tar.xz
want="$(cat scripts/deps.lock patches/*.patch | sha256sum | cut -d' ' -f1)"
if [[ ! -f $p ]]; then
  echo "missing $p (the GPU side would build Kokkos + LAMMPS, ~200 s): nice bash scripts/pack_cuda_deps.sh"; rc=1
else
  top="$(tar -tJf "$p" | head -1 | cut -d/ -f1)"
  have="$(tar -xJOf "$p" "$top/PREBUILT_INPUTS" 2>/dev/null)"
  if [[ "$have" == "$want" ]]; then echo "ok: $p matches deps.lock + patches"
  else echo "STALE: $p was built from other inputs ($have, want $want): nice bash scripts/pack_cuda_deps.sh"; rc=1; fi
fi
for t in "$@"; do
  [[ -f .carry/$t/CMakeLists.txt ]] && echo "ok: .carry/$t" || { echo "missing .carry/$t (git archive ${t#ab-} | tar -x -C .carry/$t)"; rc=1; }
done
du -sh .carry 2>/dev/null | awk '{print "carry size: " $1 " (limit 64 MiB with the tracked tree)"}'
exit $rc
