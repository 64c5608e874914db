#!/usr/bin/env bash
# call 2 (warm machine, right after call 1; written in session 11): A/B on the kept 1e5 cube bed: fused vs split kernels, each with and
# without the warm caches (POLYHEDRON_KK_WARM=1), and the comm patch
# (device exchange on one rank) against LAMMPS's classic exchange (-pk kokkos comm/exchange no,
# what stock LAMMPS falls back to); then the 1e5 spheres baseline and a 1e5 sphenome bed.
# Session 13: 2 rounds of fused / warm / split1 / exch_host (split1warm dropped), then the A/B of the
# GPU classify path: this tree against the plugin of the commit before it (.carry/ab-base, made as in
# call_s13.sh; "base" in scripts/gpu_ab.sh's lines), then the sphenome bed (call 3 reads it) and
# its 3 x 3 tiling (9e5 particles), the spheres and the per-step profile.
cd "$(dirname "$0")/../.." || exit 1
CALL=call2
source scripts/gpu_calls/common.sh
nvidia-smi --query-gpu=name,memory.total --format=csv,noheader
rst=build/gpu-restarts/cube-50-40.restart; r=0.0043301270189221933
if [[ -f $rst ]]; then
  for rep in 1 2; do
    for v in fused warm split1 exch_host; do
      [[ $(left 40) -gt 0 ]] || break 2
      env=(); kk=($KK)
      case $v in warm) env=(POLYHEDRON_KK_WARM=1);; split1warm) env=(POLYHEDRON_KK_SPLIT=1 POLYHEDRON_KK_WARM=1);; split*) env=(POLYHEDRON_KK_SPLIT=${v#split});; exch_host) kk+=(comm/exchange no);; esac
      env "${env[@]}" timeout "$(left 20)" bin/lmp -log none "${kk[@]}" -in bench/bed_cpu/in.measure_polyhedra \
        -var in $rst -var radius $r -var measure 1000 > "$L/ab-$v-$rep.txt" 2>&1
      rate "ab cube $v" "$L/ab-$v-$rep.txt"
      [[ $rep == 1 ]] && grep -E "^(Pair|Neigh|Comm|Modify|Other) |^BED_STATE|WARNING" "$L/ab-$v-$rep.txt" | head -12 | sed "s/^/  $v: /"
    done
  done
else
  echo "no kept bed $rst"
fi
if [[ -f $rst && -d .carry/ab-base && $(left 200) -gt 0 ]]; then
  AB_SRC=.carry/ab-base OUT="$L/classify" timeout "$(left 150)" bash scripts/gpu_ab.sh build
  AB_SRC=.carry/ab-base OUT="$L/classify" RESUME=1 AB_REPS=3 timeout "$(left 120)" bash scripts/gpu_ab.sh bed cube 50 40 0 1000
fi
[[ $(left 200) -gt 0 ]] && KEEP=1 OUT="$L/bed-sphenome" timeout "$(left 10)" bash bench/bed_gpu/run_gpu_bench.sh sphenome 50 40 20000 1000
tile sphenome 0.0052705269063011307 build/gpu-restarts/sphenome-50-40.restart
[[ $(left 120) -gt 0 ]] && OUT="$L/bed-spheres" timeout "$(left 10)" bash bench/bed_gpu/run_gpu_bench.sh spheres 50 40 20000 1000
# per-step profile (Kokkos Tools library, no nsys there): where the non-pair time goes
[[ -f $rst && $(left 150) -gt 0 ]] && OUT="$L/profile" timeout "$(left 100)" bash bench/bed_gpu/kokkos_step_profile/run_step_profile.sh $rst $r 200 700 2>&1 | grep -E "^profile|^==|^ *[0-9]|step|wall" | head -60
echo "done at ${SECONDS}s"
