#!/usr/bin/env bash
# Per-step profile of a bed run through the /kk styles (issue #6): kp_step_profile.so on two runs of
# bench/bed_cpu/in.measure_polyhedra of N1 and N2 steps from the same restart, diffed by
# kp_step_diff.py, once with CUDA_LAUNCH_BLOCKING=1 (each kernel charged its run time) and once
# without (launch costs; waits land in copies and host time). Tables go to $OUT/step-profile-*.
#   run_step_profile.sh RESTART RADIUS [N1 N2]      (default 200 700)
# Environment: KK_ARGS (default one GPU), any POLYHEDRON_KK_* switch, PROFILE_MODES (default "1 0").
set -uo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
rst=${1:?restart file} r=${2:?bounding radius} n1=${3:-200} n2=${4:-700}
LOGS="${OUT:-$REPO/build/gpu-logs}"; mkdir -p "$LOGS"
read -r -a KK <<< "${KK_ARGS:--k on g 1 -sf kk -pk kokkos neigh half newton off}"
tool="${TMPDIR:-/tmp}/kp_step_profile.so"
c++ -O2 -std=c++17 -shared -fPIC -o "$tool" "$HERE/kp_step_profile.cpp" || exit 1
tag="$(basename "$rst" .restart)"
for blocking in ${PROFILE_MODES:-1 0}; do
  for n in "$n1" "$n2"; do
    KP_STEP_PROFILE_OUT="$LOGS/step-profile-$tag-b$blocking-$n.tsv" KOKKOS_PROFILE_LIBRARY="$tool" \
      CUDA_LAUNCH_BLOCKING=$blocking "$REPO/bin/lmp" -log none "${KK[@]}" -in "$REPO/bench/bed_cpu/in.measure_polyhedra" \
      -var in "$rst" -var radius "$r" -var measure "$n" > "$LOGS/step-profile-$tag-b$blocking-$n.txt" 2>&1
    grep -E "^Loop time" "$LOGS/step-profile-$tag-b$blocking-$n.txt" | sed "s/^/profile $tag blocking=$blocking: /"
  done
  echo "== $tag, CUDA_LAUNCH_BLOCKING=$blocking, per step over steps $n1..$n2"
  python3 "$HERE/kp_step_diff.py" "$LOGS/step-profile-$tag-b$blocking-$n1.tsv" "$LOGS/step-profile-$tag-b$blocking-$n2.tsv" \
    "$n1" "$n2" --top 40 | tee "$LOGS/step-profile-$tag-b$blocking.txt"
done
