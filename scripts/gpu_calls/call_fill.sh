#!/usr/bin/env bash
# The paper-size bed_fill on one GPU (issue #6's last benchmark; session 15), in segments: each call runs
# examples/inputs/in.bed_fill -var size paper through the /kk styles until DEADLINE, with a checkpoint
# every CKPT chunks in build/fill-SIZE-SHAPE/ (ignored, so it stays on a warm machine between calls),
# and the next call resumes from it (-var resume yes). A checkpoint restart of a 1e5-particle bed is ~180 MB (two slots on disk),
# too big to come back through $OUT: the segments must run back to back on one warm machine (it is
# kept ~30 s after a call, at most 30 min). The fill's wall time is the sum of the segments' (each
# resume repeats one setup and the time since the last checkpoint: CKPT x chunk steps at most).
# Builds first when the plugin is missing (a fresh machine: scripts/gpu_build_and_test.sh, one test).
#   SHAPE=cube CKPT=2 DEADLINE=570 bash scripts/gpu_calls/call_fill.sh
# (SIZE=ci FILL_KK="-k on t 1 -sf kk" DEADLINE=20: the same segments on a CPU, to try the script)
cd "$(dirname "$0")/../.." || exit 1
CALL=fill
source scripts/gpu_calls/common.sh
SHAPE=${SHAPE:-cube} SIZE=${SIZE:-paper}; W=build/fill-$SIZE-$SHAPE; mkdir -p "$W"
KK=${FILL_KK:-$KK}
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
if [[ ! -f build/polyhedron/plugin/polyhedronplugin.so ]]; then
  CTEST_REGEX="${CTEST_REGEX:-kokkos_pair_bed_kk$}" OUT="$L/build" timeout "$(left 200)" bash scripts/gpu_build_and_test.sh \
    > "$L/build-and-test.txt" 2>&1
  echo "build-and-test rc=$? at ${SECONDS}s"; tail -3 "$L/build/times.txt" 2>/dev/null
fi
summary() { [[ -f $W/segments.txt ]] && awk '{w += $4} END {printf "fill: %d segments, %.0f s wall in all\n", NR, w}' "$W/segments.txt"; \
  grep -h "^BED_PACKING" "$W"/segment-*.log 2>/dev/null; cp "$W/segments.txt" "$L/" 2>/dev/null; }
if [[ -f $W/bed.data ]]; then echo "fill complete (earlier call)"; summary; exit 0; fi
res=(); [[ -f $W/fill.state ]] && res=(-var resume yes)
seg=$(( $(ls "$W"/segment-*.log 2>/dev/null | wc -l) + 1 ))
t0=$SECONDS
timeout "$(left 15)" bin/lmp -log "$W/segment-$seg.log" $KK -in examples/inputs/in.bed_fill -var shape "$SHAPE" \
  -var size "$SIZE" -var out "$W" -var checkpoint "${CKPT:-2}" "${res[@]}" > "$L/segment-$seg.txt" 2>&1
rc=$?
echo "segment $seg (${res[*]:-fresh}): rc=$rc, $((SECONDS - t0)) s wall"
echo "segment $seg wall $((SECONDS - t0)) rc $rc" >> "$W/segments.txt"
grep -E "^BED_|ERROR" "$L/segment-$seg.txt" | cut -c1-200 | tail -40
awk '/^Loop time/ {t += $4; n += $9 * $12; s += $9} END {printf "loop time %.1f s, %d steps, %.4g particle-steps/s\n", t, s, n / t}' \
  "$L/segment-$seg.txt"
cp "$W"/fill.state "$L/" 2>/dev/null
for f in "$W"/segment-*.log; do echo "$f: $(grep -c '^BED_CHECKPOINT' "$f") checkpoints"; done
summary
echo "fill call done at ${SECONDS}s"
