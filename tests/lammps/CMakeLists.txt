# LAMMPS decks as tests: each runs through bin/lmp and asserts what it printed (run_deck.py).
if(NOT POLYHEDRON_WITH_LAMMPS)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(DECKS ${CMAKE_CURRENT_SOURCE_DIR}/decks)
set(RUN ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_deck.py)
set(TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${TMP})
set(VARS -var dir ${DECKS} -var tmp ${TMP})
# bin/lmp finds this build's plugin through POLYHEDRON_BUILD_DIR
set(LMP_ENV POLYHEDRON_BUILD_DIR=${PROJECT_BINARY_DIR} POLYHEDRON_DEPS_DIR=${POLYHEDRON_DEPS_DIR})

function(deck_test name)
  cmake_parse_arguments(T "" "" "LABELS;ARGS" ${ARGN})
  add_test(NAME ${name} COMMAND ${RUN} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "lammps;${T_LABELS}" ENVIRONMENT "${LMP_ENV}")
endfunction()

# bad_input_tests(PREFIX DECK "case|expected message regex" ...): one test per case that runs DECK with
# -var case CASE and must stop with "ERROR: <regex>" (no semicolons in a regex: they split CMake lists).
function(bad_input_tests prefix deck)
  foreach(c ${ARGN})
    string(FIND "${c}" "|" bar)
    string(SUBSTRING "${c}" 0 ${bar} name)
    math(EXPR bar "${bar} + 1")
    string(SUBSTRING "${c}" ${bar} -1 msg)
    deck_test(${prefix}.${name} ARGS --fail --expect "ERROR: ${msg}" --reject "Segmentation|signal"
      -- -in ${deck} ${VARS} -var case ${name})
  endforeach()
endfunction()

if(LAMMPS_KOKKOS_CUDA)
  set(BACKENDS "serial cuda")
else()
  set(BACKENDS "serial openmp")
endif()

deck_test(lammps.plugin_version ARGS
  --expect "POLYHEDRON plugin ${PROJECT_VERSION} \\(git "
  --expect "LAMMPS version: 29 Sep 2021 Update 2 \\(20210929\\)"
  --expect "Kokkos version: 3\\.4\\.01, backends: ${BACKENDS}"
  --expect "Kokkos active in this run: no"
  -- -in ${DECKS}/plugin_version.in)

deck_test(lammps.plugin_load_twice ARGS
  --expect "Ignoring load of command style polyhedron/version"
  --expect "POLYHEDRON plugin"
  -- -in ${DECKS}/plugin_load_twice.in)

deck_test(lammps.atom_style_roundtrip_clear_reload ARGS
  --count "2:^ROUND 1 1 0\\.5 30 0\\.5 *$" --expect "ROUNDTRIP DONE"
  -- -in ${DECKS}/atom_style_roundtrip.in ${VARS})

deck_test(lammps.clear_without_reload ARGS --fail
  --expect "ERROR: Unrecognized atom style 'polyhedron'"
  --reject "Segmentation|signal"
  -- -in ${DECKS}/clear_without_reload.in)

# polyhedron/shape, polyhedron/set, fix nve/polyhedron (issue #4 part A)
deck_test(lammps.shape_props_free_flight ARGS
  --expect "types 1\\*2 -> cube \\(volume 1\\.25e-07, density 2700, mass 0\\.0003375, bounding radius 0\\.004330127019, inertia 1\\.40625e-09 1\\.40625e-09 1\\.40625e-09\\)"
  --count "4:^PROPS 0\\.0003375 0\\.004330127019 1 0\\.0003375 0\\.004330127019 2 0\\.008336861699 *$"
  --same FLIGHTX --same FLIGHTY --same FLIGHTZ --expect "EROT_CONSERVED"
  --expect "^RETYPED 0\\.0003375 0\\.008336861699 2$"
  -- -in ${DECKS}/shape_props.in ${VARS})
deck_test(lammps.tumble_hexp ARGS
  --expect "EROT_CONSERVED" --expect "ANGMOM_CONSERVED" --expect "SECOND_ORDER_OK"
  -- -in ${DECKS}/tumble_hexp.in ${VARS})
deck_test(lammps.restart_continue_shapes ARGS
  --identical STATE --expect "restoring atom style polyhedron from restart"
  --expect "^PERSIST 0\\.0003375 0\\.0003375 0\\.008405915289 3 *$"
  -- -in ${DECKS}/restart_continue.in ${VARS})
set(QRANDOM_EXPECT
  --expect "^QSUM 132\\.12812936127301$"
  --expect "^Q13 0\\.58254645705807662 0\\.52710716528483037 -0\\.15643379329661602 0\\.59860348310822986$"
  --expect "^SETQ 1 0 350\\.5 0$")
deck_test(lammps.quat_random ARGS ${QRANDOM_EXPECT} -- -in ${DECKS}/quat_random.in ${VARS})

# bad input (SPEC 4): "case|expected message regex" (no semicolons: they split CMake lists)
set(BAD_CASES
  "not_polyhedron_shape|polyhedron/shape: atom style is 'atomic', not polyhedron. use 'atom_style polyhedron'"
  "not_polyhedron_set|polyhedron/set: atom style is 'atomic', not polyhedron"
  "not_polyhedron_fix|fix nve/polyhedron: atom style is 'atomic', not polyhedron"
  "no_box|polyhedron/shape: no simulation box yet"
  "bad_style_args|atom_style polyhedron: unknown argument 'junk'"
  "unknown_shape|polyhedron/shape: unknown shape 'dodecahedron'. valid built-in shapes: cube, ttet, biluna, sphenome, hexp, crossp, sphere"
  "missing_file|polyhedron/shape: cannot use shape file '.*no_such\\.shape': .*cannot open shape file"
  "malformed_file|polyhedron/shape: cannot use shape file '.*malformed\\.shape': .*malformed\\.shape:9: unexpected end of file"
  "zero_volume|polyhedron/shape: volume must be positive, got 0"
  "negative_density|polyhedron/shape: density must be positive, got -2700"
  "missing_density|polyhedron/shape: missing 'density RHO'"
  "missing_volume|polyhedron/shape: built-in shape 'cube' needs 'volume V'"
  "types_out_of_range|polyhedron/shape: atom types '2\\*3' are not a valid range within 1-2"
  "unbound_type|fix nve/polyhedron: atom type 2 \\(group all\\) has no shape. bind it with polyhedron/shape 2"
  "set_density|set: keyword 'density' cannot be used with atom_style polyhedron: mass, radius and inertia come from the shape. give the density with polyhedron/shape"
  "set_diameter|set: keyword 'diameter' cannot be used with atom_style polyhedron"
  "mass_mismatch|fix nve/polyhedron: atoms of type 1 have a mass or radius that differs from their shape's \\(set mass/density/diameter, fix adapt or fix pour"
  "fix_pour|fix nve/polyhedron: fix p \\(style pour\\) inserts spheres"
  "zero_quat|polyhedron/set: quat 0 0 0 0 is not a rotation"
  "bad_seed|polyhedron/set: quat/random SEED must be a positive integer, got '-5'"
  "set_keyword|polyhedron/set: unknown keyword 'omega'")
bad_input_tests(lammps.bad_input ${DECKS}/bad_input_shapes.in ${BAD_CASES})

if(LAMMPS_KOKKOS_CUDA)
  # one GPU; the PE of lj/cut/kk on the device equals the CPU lj/cut's to 1e-12
  deck_test(kokkos.cuda_backend LABELS "kokkos;gpu" ARGS
    --expect "Kokkos active in this run: yes"
    --expect "will use up to 1 GPU\\(s\\) per node"
    --same PE_CPU_KK
    -- -k on g 1 -sf kk -in ${DECKS}/kokkos_backend.in)
else()
  deck_test(kokkos.openmp_backend LABELS kokkos ARGS
    --expect "Kokkos active in this run: yes"
    --expect "using 2 OpenMP thread\\(s\\) per MPI task"
    --same PE_CPU_KK
    -- -k on t 2 -sf kk -in ${DECKS}/kokkos_backend.in)
endif()

if(LAMMPS_WITH_MPI)
  deck_test(mpi.two_ranks LABELS mpi ARGS --np 2
    --expect "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid"
    --count "1:^ROUND 1 1 0\\.5 30 0\\.5 *$"
    -- -in ${DECKS}/mpi_two_ranks.in ${VARS})
  # (a CUDA+MPI build: both ranks on the one GPU)
  if(LAMMPS_KOKKOS_CUDA)
    set(_kk2 -k on g 1 -sf kk)
  else()
    set(_kk2 -k on t 1 -sf kk)
  endif()
  deck_test(mpi.kokkos_two_ranks LABELS "mpi;kokkos" ARGS --np 2
    --expect "Kokkos active in this run: yes"
    --expect "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid"
    --same PE_CPU_KK
    -- ${_kk2} -in ${DECKS}/kokkos_backend.in)
  deck_test(mpi.quat_random_two_ranks LABELS mpi ARGS --np 2 ${QRANDOM_EXPECT}
    --expect "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid"
    -- -in ${DECKS}/quat_random.in ${VARS})
  deck_test(mpi.restart_continue_two_ranks LABELS mpi ARGS --np 2
    --identical STATE --expect "^PERSIST 0\\.0003375 0\\.0003375 0\\.008405915289 3 *$"
    -- -in ${DECKS}/restart_continue.in ${VARS} -var rname continue_np2)
endif()

# The /kk reruns of CPU decks (kokkos.heat.*, kokkos.compute.*, kokkos.pair_*): one OpenMP thread (small
# decks on a loaded 2-core CI machine), or the GPU.
if(LAMMPS_KOKKOS_CUDA)
  set(KK_DECK_ARGS -k on g 1 -sf kk -pk kokkos neigh half newton off)
else()
  set(KK_DECK_ARGS -k on t 1 -sf kk -pk kokkos neigh half newton off)
endif()
# The convex pair kernel variant of pair polyhedron/volume/kk that the default does not run
# (POLYHEDRON_KK_SPLIT; docs/dev/kokkos.md): the *_other_kernel tests run it on the same decks.
set(POLYHEDRON_KK_SPLIT_OTHER 1)

# One file per style or topic (pair.cmake, wall.cmake, heat.cmake, ...): deck_test() calls for its decks.
file(GLOB _topic_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT _topic_tests)
foreach(f ${_topic_tests})
  include(${f})
endforeach()
