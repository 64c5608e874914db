# Sourced by build_np_benches.sh and build_cuda_plugin.sh: D = the CUDA dependency build under
# /tmp/polyhedron-cache whose inputs match deps.lock + patches (scripts/pack_cuda_deps.sh builds it;
# unpacked from .carry/polyhedron-deps-cuda-built.tar.xz when missing). The device unpacks the same
# pack to the same path, so what is built against it here runs there.
cuda_deps_here() {
  local want d
  want="$(cat "$REPO/scripts/deps.lock" "$REPO"/patches/*.patch | sha256sum | cut -d' ' -f1)"
  for d in /tmp/polyhedron-cache/deps-cuda-*; do [[ "$(cat "$d/PREBUILT_INPUTS" 2>/dev/null)" == "$want" ]] && D=$d; done
  [[ -n "${D:-}" ]] && return 0
  mkdir -p /tmp/polyhedron-cache && tar -xJf "$REPO/.carry/polyhedron-deps-cuda-built.tar.xz" -C /tmp/polyhedron-cache
  for d in /tmp/polyhedron-cache/deps-cuda-*; do [[ "$(cat "$d/PREBUILT_INPUTS" 2>/dev/null)" == "$want" ]] && D=$d; done
  [[ -n "${D:-}" ]] || { echo "no CUDA deps build matching deps.lock + patches under /tmp/polyhedron-cache" >&2; return 1; }
}
