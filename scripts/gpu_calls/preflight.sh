#!/usr/bin/env bash
# Before a device call (no device time): are the packs in .carry/ usable on the GPU machine? A stale
# prebuilt CUDA pack (built from other deps.lock/patches than the tree's) makes the GPU side rebuild
# Kokkos + LAMMPS (~200 s of the call; session 15). Also lists the baseline trees a call may need.
#   bash scripts/gpu_calls/preflight.sh [tree ...]    e.g. ab-18ab2a5 ab-2ae0433 ab-1ee4398 (call_s15.sh)
#   bash scripts/gpu_calls/preflight.sh --bisect       call_bisect.sh: its benchmarks, plugins and tree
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
if [[ ${1:-} == --bisect ]]; then
  shift; set -- ab-18ab2a5 "$@"
  read -r -a np <<< "$(sed -n 's/.*NP_COMMITS:-\([^}]*\)}.*/\1/p' scripts/gpu_calls/call_np.sh)"
  read -r -a olds <<< "$(sed -n 's/^OLDS=${OLDS-\([^}]*\)}.*/\1/p' scripts/gpu_calls/call_s18.sh)"
  for c in "${np[@]}"; do [[ -f .carry/np/bench-$c.xz ]] || { echo "missing .carry/np/bench-$c.xz: bash scripts/gpu_calls/build_np_benches.sh"; rc=1; }; done
  [[ -f .carry/np/lib/libkokkoscore.so.3.4 ]] || { echo "missing .carry/np/lib: bash scripts/gpu_calls/build_np_benches.sh"; rc=1; }
  for c in "${olds[@]}"; do
    [[ -f .carry/plugins/$c/polyhedronplugin.so.xz ]] || echo "note: no .carry/plugins/$c: bash scripts/gpu_calls/build_cuda_plugin.sh $c (else the device builds it, ~60-100 s, from .carry/ab-$c, which must then be carried too)"
  done
  echo "benchmarks: ${#np[@]}, plugins: $(ls .carry/plugins 2>/dev/null | wc -w) of ${#olds[@]}"
  du -sch .carry/np .carry/plugins .carry/ab-18ab2a5 .carry/polyhedron-deps*.tar.xz 2>/dev/null | tail -1 | awk '{print "call_bisect carry: " $1}'
fi
for t in "$@"; do
  [[ -f .carry/$t/CMakeLists.txt ]] && echo "ok: .carry/$t" || { echo "missing .carry/$t (git archive ${t#ab-} | tar -x -C .carry/$t)"; rc=1; }
done
du -sh .carry 2>/dev/null | awk '{print "carry size: " $1 " (limit 64 MiB with the tracked tree)"}'
exit $rc
