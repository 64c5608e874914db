# atom_style polyhedron/kk and fix nve/polyhedron/kk (issue #6, step 2; src/atom_vec_polyhedron_kokkos,
# src/fix_nve_polyhedron_kokkos). Kokkos backend of this LAMMPS: OpenMP (CPU deps) or CUDA (GPU
# machine). The Serial backend is compiled into every build but LAMMPS 29Sep2021 runs Kokkos in its
# default execution space (OpenMP/CUDA), so "serial" here means OpenMP with one thread (-k on t 1).
if(NOT POLYHEDRON_KOKKOS)
  return()
endif()
if(LAMMPS_KOKKOS_CUDA)
  set(KK_ARGS -k on g 1 -sf kk)
  set(KK1_ARGS -k on g 1 -sf kk)
else()
  set(KK_ARGS -k on t 2 -sf kk)
  set(KK1_ARGS -k on t 1 -sf kk)
endif()
# CPU styles vs /kk: bitwise on OpenMP (1e-12 asserted); on CUDA nvcc contracts a*b+c into FMA in device
# code, so the same formulas round differently: 1.7e-12 (bed) and 2.6e-12 (free flight) measured on an
# H100 (session 4), the issue's 1e-10 asserted there.
if(LAMMPS_KOKKOS_CUDA)
  set(KK_RTOL 1e-10)
  set(TUMBLE_EXPECT --expect "EROT_CONSERVED [0-9.]+e-(09|[1-9][0-9])" --expect "ANGMOM_CONSERVED [0-9.]+e-(09|[1-9][0-9])")
else()
  set(KK_RTOL 1e-12)
  set(TUMBLE_EXPECT --expect "EROT_CONSERVED 4\\.258e-10" --expect "ANGMOM_CONSERVED 3\\.661e-11")
endif()
string(REPLACE ";" " " KK_STR "${KK_ARGS}")
string(REPLACE ";" " " KK1_STR "${KK1_ARGS}")
set(KKCMP ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/kokkos_compare.py)
function(kokkos_compare_test name)
  cmake_parse_arguments(T "" "" "LABELS;ARGS" ${ARGN})
  add_test(NAME ${name} COMMAND ${KKCMP} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "kokkos;${T_LABELS}" ENVIRONMENT "${LMP_ENV}")
endfunction()

# Free flight of 27 particles of 3 shapes (x v quat angmom temperature of every atom, the fix's
# rotational energy), with exchange across ranks: CPU styles vs /kk styles to 1e-12 (measured: bitwise).
kokkos_compare_test(kokkos.avec_nve_free_flight ARGS --out ${TMP}/kk_nve --kk "${KK_STR}"
  --tag KKEROT --file .dump --rtol ${KK_RTOL}
  --expect-kk "Atom style += polyhedron/kk" --expect-kk "style = nve/polyhedron/kk"
  -- -in ${DECKS}/kokkos_avec_nve.in ${VARS})
if(EXISTS ${PROJECT_SOURCE_DIR}/src/pair_polyhedron_volume/pair_polyhedron_volume.cpp)
  # 64 colliding cubes with the CPU pair on the /kk atom style (forward comm of x+quat, v, angmom on
  # the device, reverse f/torque on the host): every atom after 300 steps to 1e-12 (measured: bitwise).
  kokkos_compare_test(kokkos.avec_bed_cpu_pair ARGS --out ${TMP}/kk_bed --kk "${KK_STR}"
    --tag KKBED --file .dump --rtol ${KK_RTOL} --expect-kk "Atom style += polyhedron/kk"
    -- -in ${DECKS}/kokkos_avec_bed.in ${VARS})
endif()

# The CPU decks of the atom style, polyhedron/shape, polyhedron/set, fix nve/polyhedron and dump
# polyhedron under -sf kk, with the CPU tests' expectations (numbers printed to 10-17 digits).
deck_test(kokkos.avec_roundtrip LABELS kokkos ARGS
  --count "2:^ROUND 1 1 0\\.5 30 0\\.5 *$" --expect "ROUNDTRIP DONE"
  -- ${KK_ARGS} -in ${DECKS}/atom_style_roundtrip.in ${VARS})
deck_test(kokkos.avec_shape_props_free_flight LABELS kokkos ARGS
  --expect "types 1\\*2 -> cube \\(volume 1\\.25e-07, density 2700, mass 0\\.0003375, bounding radius 0\\.004330127019, inertia 1\\.40625e-09 1\\.40625e-09 1\\.40625e-09\\)"
  --count "4:^PROPS 0\\.0003375 0\\.004330127019 1 0\\.0003375 0\\.004330127019 2 0\\.008336861699 *$"
  --same FLIGHTX --same FLIGHTY --same FLIGHTZ --expect "EROT_CONSERVED"
  --expect "^RETYPED 0\\.0003375 0\\.008336861699 2$"
  -- ${KK_ARGS} -in ${DECKS}/shape_props.in ${VARS})
deck_test(kokkos.avec_tumble_hexp LABELS kokkos ARGS
  ${TUMBLE_EXPECT}
  --expect "CONVERGENCE de\\(dt\\)=1\\.0748e-06 de\\(dt/2\\)=2\\.6870e-07 ratio=4\\.0000" --expect "SECOND_ORDER_OK"
  -- ${KK1_ARGS} -in ${DECKS}/tumble_hexp.in ${VARS})    # 1e5 steps of one atom: one thread
deck_test(kokkos.avec_restart_continue LABELS kokkos ARGS
  --identical STATE --expect "restoring atom style polyhedron/kk from restart"
  --expect "^PERSIST 0\\.0003375 0\\.0003375 0\\.008405915289 3 *$"
  -- ${KK_ARGS} -in ${DECKS}/restart_continue.in ${VARS} -var rname continue_kk)
deck_test(kokkos.avec_quat_random LABELS kokkos ARGS ${QRANDOM_EXPECT}
  -- ${KK_ARGS} -in ${DECKS}/quat_random.in ${VARS})
if(EXISTS ${PROJECT_SOURCE_DIR}/src/dump_polyhedron/dump_polyhedron.cpp)
  deck_test(kokkos.avec_dump_polyhedron LABELS kokkos ARGS
    --expect "^ITEM: ATOMS id type x y z quatw quati quatj quatk shape temperature$"
    --expect "^1 1 0\\.02 0\\.02 0\\.02 0\\.4257901582 -0\\.7282365691 0\\.3344752618 0\\.4201196732 1 300$"
    --expect "^2 2 0\\.06 0\\.06 0\\.06 0\\.05280118606 0\\.6486958871 0\\.1905549685 -0\\.7349112087 2 300$"
    -- ${KK_ARGS} -in ${DECKS}/dump_polyhedron.in ${VARS})
endif()
bad_input_tests(kokkos.avec_bad_input ${DECKS}/kokkos_avec_bad.in
  "kk_style_without_kokkos|atom_style polyhedron/kk: Kokkos is not active. run with -k on"
  "nve_kk_cpu_style|fix nve/polyhedron/kk: atom style is 'polyhedron', not polyhedron/kk")
set_tests_properties(kokkos.avec_bad_input.kk_style_without_kokkos kokkos.avec_bad_input.nve_kk_cpu_style
  PROPERTIES LABELS "lammps;kokkos")

if(LAMMPS_WITH_MPI)
  # two ranks, Kokkos (one thread each, or both ranks on the one GPU of a CUDA+MPI build): device
  # exchange/borders/forward kernels across ranks
  kokkos_compare_test(mpi.kokkos_avec_nve_two_ranks LABELS mpi ARGS --np 2 --out ${TMP}/kk_nve_np2
    --kk "${KK1_STR}" --tag KKEROT --file .dump --rtol ${KK_RTOL}
    --expect-kk "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid"
    -- -in ${DECKS}/kokkos_avec_nve.in ${VARS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/pair_polyhedron_volume/pair_polyhedron_volume.cpp)
    kokkos_compare_test(mpi.kokkos_avec_bed_two_ranks LABELS mpi ARGS --np 2 --out ${TMP}/kk_bed_np2
      --kk "${KK1_STR}" --tag KKBED --file .dump --rtol ${KK_RTOL}
      -- -in ${DECKS}/kokkos_avec_bed.in ${VARS})
  endif()
  deck_test(mpi.kokkos_avec_two_ranks LABELS "mpi;kokkos" ARGS --np 2
    --expect "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid"
    --count "1:^ROUND 1 1 0\\.5 30 0\\.5 *$"
    -- ${KK1_ARGS} -in ${DECKS}/mpi_two_ranks.in ${VARS})
  deck_test(mpi.kokkos_avec_restart_two_ranks LABELS "mpi;kokkos" ARGS --np 2
    --identical STATE --expect "^PERSIST 0\\.0003375 0\\.0003375 0\\.008405915289 3 *$"
    -- ${KK1_ARGS} -in ${DECKS}/restart_continue.in ${VARS} -var rname continue_kk_np2)
endif()

# CUDA build of every *_kokkos.cpp, compile only (nvcc, no GPU): scripts/check_cuda_compile.sh.
# Measured on this 2-core machine (shared with other jobs): 375-431 s wall with 2 jobs for 5-6 sources
# (~135 s user CPU for 5), plus ~30 s for the one-time Kokkos configure (cached in the build folder).
# It is in the default suite (CI must catch a GPU-breaking change; the 90-minute CI budget holds it);
# `ctest -L cuda_compile` runs it alone. Skipped (exit 77) where nvcc is missing.
if(NOT LAMMPS_KOKKOS_CUDA)
  add_test(NAME kokkos.cuda_compile COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_cuda_compile.sh --jobs 2)
  set_tests_properties(kokkos.cuda_compile PROPERTIES LABELS "cuda_compile;kokkos" SKIP_RETURN_CODE 77
    PROCESSORS 2 TIMEOUT 1800
    ENVIRONMENT "POLYHEDRON_DEPS_DIR=${POLYHEDRON_DEPS_DIR};POLYHEDRON_CUDA_CHECK_CACHE=${PROJECT_BINARY_DIR}/cuda-check")
endif()
