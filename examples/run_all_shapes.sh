#!/usr/bin/env bash
# Fill + heat a packed bed of every shape (Govender et al. 2020 sec.4, SPEC sec.2.3) with the decks of
# examples/inputs, then collect one summary table with python/post (bin/poly-post): ETC, solid fraction,
# mean contact area, isotropy, coordination, relaxation time per shape.
#   examples/run_all_shapes.sh [--size ci|paper] [--shapes "cube ttet ..."] [--out DIR] [--np N]
#                              [--checkpoint K] [--resume]
# Defaults: --size ci, all seven shapes, --out build/beds-<size>, --np 1 (MPI ranks per LAMMPS run),
# --checkpoint 0 at ci size and 5 at paper size (in.bed_fill -var checkpoint: a restart every K chunks).
# --resume (the same command again after a batch job was killed): a shape whose fill wrote its bed is
# not filled again, a fill with a checkpoint continues from it (-var resume yes), the others start.
# Each shape's files land in OUT/<shape>/ (bed.restart, bed.data, bed.dump, heatflow.txt, profile.txt,
# contacts.dump, contact_stats.txt, bed_heat_summary.json, fill.log, heat.log), the post-processing in
# OUT/post/ and the table in OUT/table.{csv,md,json} and OUT/table_etc.png.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SIZE=ci
SHAPES="cube ttet biluna sphenome hexp crossp sphere"
OUT=""
NP=1
CKPT=""
RESUME=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --size) SIZE="$2"; shift 2 ;;
    --shapes) SHAPES="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --np) NP="$2"; shift 2 ;;
    --checkpoint) CKPT="$2"; shift 2 ;;
    --resume) RESUME=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "run_all_shapes: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$SIZE" == ci || "$SIZE" == paper ]] || { echo "run_all_shapes: --size must be ci or paper, got '$SIZE'" >&2; exit 2; }
OUT="${OUT:-$REPO/build/beds-$SIZE}"
if [[ -z "$CKPT" ]]; then [[ "$SIZE" == paper ]] && CKPT=5 || CKPT=0; fi
mkdir -p "$OUT/post"
INPUTS="$REPO/examples/inputs"
LMP=("$REPO/bin/lmp")
if [[ "$NP" -gt 1 ]]; then LMP=(mpirun --oversubscribe -np "$NP" "$REPO/bin/lmp"); fi
POST="$REPO/bin/poly-post"
export OMP_NUM_THREADS=1

lmp_run() {  # lmp_run LOG ARGS...: run quietly, show the tagged lines, stop with the log's tail on failure
  local log="$1"; shift
  if ! "${LMP[@]}" -log "$log" -screen none "$@" -var inputs "$INPUTS"; then
    echo "run_all_shapes: LAMMPS failed, last lines of $log:" >&2; tail -n 20 "$log" >&2; exit 1
  fi
  grep -E '^(BED_[A-Z_]+|SOLID_[A-Z_]+)' "$log" | grep -vE '^BED_WAVE' | sed 's/^/    /' || true
}

for s in $SHAPES; do
  d="$OUT/$s"; mkdir -p "$d"
  t0=$SECONDS
  fill=(-var checkpoint "$CKPT")
  if [[ $RESUME == 1 && -f "$d/fill.log" ]] && grep -q '^BED_WRITTEN' "$d/fill.log"; then
    echo "== $s: fill done earlier ($d/fill.log)"; fill=()
  elif [[ $RESUME == 1 && -f "$d/fill.state" ]]; then
    echo "== $s: fill ($SIZE), resumed from its checkpoint"; fill+=(-var resume yes)
    n=1; while [[ -f "$d/fill.log.$n" ]]; do n=$((n + 1)); done; mv "$d/fill.log" "$d/fill.log.$n" 2>/dev/null || true
  else
    echo "== $s: fill ($SIZE)"
  fi
  [[ ${#fill[@]} -gt 0 ]] && lmp_run "$d/fill.log" -in "$INPUTS/in.bed_fill" -var shape "$s" -var size "$SIZE" -var out "$d" "${fill[@]}"
  echo "== $s: heat ($SIZE)"
  lmp_run "$d/heat.log" -in "$INPUTS/in.bed_heat" -var size "$SIZE" -var out "$d"
  # bed height and cross-section of this run, from the deck's own summary
  read -r H A <<<"$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['H'], d['A'])" "$d/bed_heat_summary.json")"
  echo "== $s: post-processing (bin/poly-post)"
  "$POST" etc "$d/heatflow.txt" --qtop v_qtop --qbot v_qbot --time v_time --height "$H" --area "$A" --dT 100 \
    --ytop v_ytop --ybot v_ybot --alpha 0.86 --shape "$s" --outdir "$OUT/post" -q
  "$POST" relaxation "$d/heatflow.txt" --qtop v_qtop --qbot v_qbot --time v_time --shape "$s" --outdir "$OUT/post" -q
  "$POST" profiles "$d/profile.txt" --bounds 0 "$H" --shape "$s" --outdir "$OUT/post" -q
  "$POST" contacts "$d/contacts.dump" --natoms-from "$d/bed.data" --shape "$s" --outdir "$OUT/post" -q
  echo "== $s: done in $((SECONDS - t0)) s"
done
echo "== table"
"$POST" table "$OUT/post" --outdir "$OUT"
echo "== outputs: $OUT (table.md, table.csv, table_etc.png; per shape: $OUT/<shape>/, plots in $OUT/post/)"
