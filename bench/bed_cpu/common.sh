# Shared by the bed_cpu shell scripts (sourced): strict mode, the repository, the work folder of
# run_bench.py's restarts ($1, shifted off), the shapes asked for (default cube) and each bed's
# bounding radius at 0.125 cm^3 (run_bench.py's RADIUS; in.measure_polyhedra's neighbour skin).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
WORK="$(cd "$1" && pwd)"
shift
SHAPES=("${@:-cube}")
declare -A RADIUS=([cube]=0.0043301270189221933 [ttet]=0.0042050144333848566 [biluna]=0.0048083350033930224
  [sphenome]=0.0052705269063011307 [hexp]=0.008336861699178303 [crossp]=0.0084059152886253839
  [sphere]=0.0031017524544970001)
