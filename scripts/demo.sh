#!/usr/bin/env bash
# The main job on its small embedded default: build everything (cached), then run the packed-bed workflow
# of examples/inputs at ci size for three shapes (fill + heat, Govender et al. 2020 sec.4) and write the
# summary table and plots with python/post. Outputs land in build/demo/.
#   DEMO_SHAPES="cube sphere ttet" DEMO_NP=1 bash scripts/demo.sh
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$REPO/scripts/build.sh"
OUTDIR="$REPO/build/demo"; mkdir -p "$OUTDIR"
cd "$OUTDIR"
SHAPES="${DEMO_SHAPES:-cube sphere ttet}"
echo "== demo: plugin and versions"
"$REPO/bin/lmp" -in "$REPO/examples/inputs/hello_plugin.in" -log "$OUTDIR/hello_plugin.log"
echo "== demo: packed beds at ci size (3 x 3 x 2 cm, ~100 particles each): $SHAPES"
echo "   per shape: fill (waves, settle, cut at H) ~1-3 min, heat (frozen march + steady solve) seconds"
t0=$SECONDS
bash "$REPO/examples/run_all_shapes.sh" --size ci --shapes "$SHAPES" --out "$OUTDIR" --np "${DEMO_NP:-1}"
echo "== demo: done in $((SECONDS - t0)) s"
echo "   summary table:        $OUTDIR/table.md (also table.csv, table.json)"
echo "   ETC vs shape:         $OUTDIR/table_etc.png"
echo "   temperature profiles: $OUTDIR/post/<shape>_profiles.png; heat flows $OUTDIR/post/<shape>_etc.png"
echo "   contacts:             $OUTDIR/post/<shape>_contacts.png; relaxation $OUTDIR/post/<shape>_relaxation.png"
echo "   runs (logs, restart, data, dumps): $OUTDIR/<shape>/"
