#!/usr/bin/env bash
# One device call on the GPU machine (issue #6): build + test (scripts/gpu_build_and_test.sh), the
# kernels' resource usage (registers, shared memory, spills), the narrow-phase throughput, then the bed benchmarks given as
# arguments (bench/bed_gpu/run_gpu_bench.sh syntax), all bounded so logs come back before DEADLINE s
# ($OUT/gpu-logs.tgz and $OUT/session.txt).
#   DEADLINE=570 scripts/gpu_session.sh [SHAPE NX NZ SETTLE MEASURE]... [np [SHAPE NX NZ SETTLE MEASURE]...]
# Environment: SKIP_BUILD=1 reuses the build of an earlier call on the same (still warm) machine and
# skips the tests; NARROW=0 skips the narrow-phase benchmark ("np" then only separates the bed lists);
# NCU=1 / LB=1 go to bench/bed_gpu/run_gpu_bench.sh.
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DEADLINE="${DEADLINE:-570}"
# The device tool returns only a few files of $OUT: everything is written to LOGS, and $OUT gets
# one tarball of it plus the summary printed here (session.txt), also on a timeout (trap).
FINAL="${OUT:-$REPO/build/gpu-logs}"; mkdir -p "$FINAL"
LOGS="$(mktemp -d /tmp/gpu-session.XXXXXX)"
export OUT="$LOGS"
exec > >(tee "$LOGS/session.txt") 2>&1
pack() { cp "$LOGS/session.txt" "$FINAL/" 2>/dev/null; tar czf "$FINAL/gpu-logs.tgz" -C "$LOGS" . 2>/dev/null; }
trap pack EXIT
left() { echo $((DEADLINE - SECONDS - ${1:-0})); }
so="$REPO/build/polyhedron/plugin/polyhedronplugin.so"
if [[ ${SKIP_BUILD:-0} == 1 && -f "$so" ]]; then
  echo "build reused (SKIP_BUILD=1)"; nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
else
  CTEST_LABELS="${CTEST_LABELS:-kokkos}" timeout "$(left 60)" bash "$REPO/scripts/gpu_build_and_test.sh" > "$OUT/build-and-test.txt" 2>&1
  echo "build-and-test rc=$? at ${SECONDS}s"; tail -5 "$OUT/times.txt" "$OUT/ctest-kokkos.txt" 2>/dev/null
  grep -E "tests passed|Failed|\*\*\*" "$OUT/ctest-kokkos.txt" 2>/dev/null | head -20
fi
if [[ -f "$so" ]]; then
  cuobjdump --dump-resource-usage "$so" 2>&1 | c++filt > "$OUT/resource-usage.txt"
  grep -B1 "REG" "$OUT/resource-usage.txt" | grep -A1 -E "Pair|Wall|NVE|Heat|Polyhedron" | grep -oE "REG:[0-9]+ STACK:[0-9]+ SHARED:[0-9]+ LOCAL:[0-9]+" | sort | uniq -c | sort -rn | head -12
fi
# bed benchmarks: the arguments up to "np" first, then the narrow-phase throughput
# (bench/narrow_phase_kk, ~2 min), then the arguments after "np"
first=() rest=() seen=0
for a in "$@"; do [[ $a == np ]] && { seen=1; continue; }; ((seen)) && rest+=("$a") || first+=("$a"); done
bed() {
  local tag=$1; shift
  [[ $# -gt 0 && $(left 30) -gt 30 ]] || return 0
  OUT="$OUT/bed-$tag" timeout "$(left 20)" bash "$REPO/bench/bed_gpu/run_gpu_bench.sh" "$@"
  echo "bench rc=$? at ${SECONDS}s"
}
bed first "${first[@]}"
# narrow-phase throughput (bench/narrow_phase_kk), ~2 min
if [[ ${NARROW:-1} == 1 && -f "$so" && $(left 150) -gt 0 ]]; then
  timeout "$(left 60)" bash "$REPO/bench/narrow_phase_kk/run_gpu_narrow_phase.sh" > "$OUT/narrow-phase-kk.txt" 2>&1
  echo "narrow phase rc=$? at ${SECONDS}s"; grep -E "^\|" "$OUT/narrow_phase_kk/narrow_phase_kk.md" 2>/dev/null | head -30
fi
bed rest "${rest[@]}"
