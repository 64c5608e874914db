# fix heat/polyhedron (issue #4): contact conduction, plates, fixed groups, frozen / subcycled marching,
# steady solve, stability check, MPI. Decks in decks/heat_*.in; each prints tagged lines with the
# measured error against an analytic or exact discrete reference and an *_OK tag when within tolerance.
# heat_test(NAME [LABELS ..] [KKVARS ..] ARGS ...): lammps.heat.NAME, and with the /kk styles built
# kokkos.heat.NAME: the same deck and expectations through fix heat/polyhedron/kk (-sf kk; one OpenMP
# thread, or the GPU), KKVARS appended to its deck arguments.
function(heat_test name)
  cmake_parse_arguments(T "" "" "LABELS;KKVARS;ARGS" ${ARGN})
  deck_test(lammps.heat.${name} LABELS "${T_LABELS}" ARGS ${T_ARGS})
  if(POLYHEDRON_KOKKOS)
    list(FIND T_ARGS "--" pos)
    math(EXPR pos "${pos} + 1")
    list(INSERT T_ARGS ${pos} ${KK_DECK_ARGS})
    deck_test(kokkos.heat.${name} LABELS "kokkos;${T_LABELS}" ARGS --expect "fix heat/polyhedron/kk: links from"
      ${T_ARGS} ${T_KKVARS})
  endif()
endfunction()

heat_test(two_cubes ARGS
  --expect "^TWO_DISCRETE_OK" --expect "^TWO_CONTINUOUS_OK" --expect "^TWO_ENERGY_OK" --expect "^TWO_STABILITY_OK"
  -- -in ${DECKS}/heat_two_cubes.in ${VARS})
heat_test(stack ARGS
  --expect "^STACK_MARCH_OK" --expect "^STACK_ENERGY_OK" --expect "^STACK_STEADY_OK" --expect "^STACK_FLOWS_OK"
  --expect "steady state of 4 connected free particles \\(1 rattlers"
  -- -in ${DECKS}/heat_stack.in ${VARS})
heat_test(plate ARGS
  --expect "^PLATE_FLOW0_OK" --expect "^PLATE_DISCRETE_OK" --expect "^PLATE_CONTINUOUS_OK" --expect "^PLATE_INTEGRAL_OK"
  -- -in ${DECKS}/heat_plate.in ${VARS})
heat_test(every ARGS
  --same EVERY_T2 --same EVERY_T3 --same EVERY_T4 --same EVERY_QTOP --same EVERY_QBOT
  --same EVERY_INTEGRAL_TOP --same EVERY_BETWEEN
  -- -in ${DECKS}/heat_every.in ${VARS})
# solid block (SPEC §2.1/§5) at 4 x 4 x 12 cubes: steady ETC = alpha lambda 12/11, transient = exact
# discrete chain solution (1e-8); the continuum Fourier deviation is printed (few layers: ~1 % early)
heat_test(block ARGS
  --expect "^BLOCK_STEADY_OK" --expect "^BLOCK_BALANCE_OK"
  --expect "^BLOCK_DISCRETE_OK 10$" --expect "^BLOCK_DISCRETE_OK 50$" --expect "^BLOCK_DISCRETE_OK 150$"
  -- -in ${DECKS}/heat_block.in ${VARS})
# 10 x 10 x 60 cubes, 1 cm slices (2 layers), t = 50, 150, 500 s: Fourier series within 1 % of 100 K
deck_test(lammps.heat.block_long LABELS long ARGS
  --expect "^BLOCK_STEADY_OK" --expect "^BLOCK_BALANCE_OK"
  --expect "^BLOCK_DISCRETE_OK 664$" --expect "^BLOCK_DISCRETE_OK 1992$" --expect "^BLOCK_DISCRETE_OK 6640$"
  --expect "^BLOCK_FOURIER_WITHIN_TOL 664$" --expect "^BLOCK_FOURIER_WITHIN_TOL 1992$"
  --expect "^BLOCK_FOURIER_WITHIN_TOL 6640$"
  -- -in ${DECKS}/heat_block.in ${VARS} -var nx 10 -var nz 60 -var sl 2 -var n1 664 -var n2 1992
     -var n3 6640 -var fourier_tol 0.01)

# the paper's size (SPEC §2.1/§5): 50 x 60 x 50 cubes, contacts exactly 50*50*59, ETC = alpha lambda 60/59
deck_test(lammps.heat.block_paper LABELS long ARGS
  --expect "^BLOCK_STEADY contacts=147500 \\(ref 147500\\)" --expect "^BLOCK_STEADY_OK" --expect "^BLOCK_BALANCE_OK"
  --expect "^BLOCK_DISCRETE_OK 664$" --expect "^BLOCK_DISCRETE_OK 1992$" --expect "^BLOCK_DISCRETE_OK 6640$"
  --expect "^BLOCK_FOURIER_WITHIN_TOL 664$" --expect "^BLOCK_FOURIER_WITHIN_TOL 1992$"
  --expect "^BLOCK_FOURIER_WITHIN_TOL 6640$"
  -- -in ${DECKS}/heat_block.in ${VARS} -var nx 50 -var nz 60 -var sl 2 -var n1 664 -var n2 1992
     -var n3 6640 -var fourier_tol 0.01)

# thermal time step check: warnings that let the run go on
heat_test(dt_oscillating_warns ARGS
  --expect "WARNING: fix heat/polyhedron: thermal time step 0\\.6 is above 1/max D = 0\\.5180625 \\(max D = 1\\.93026903124622[0-9]* 1/s at atom 1\\): stable up to 2/max D = 1\\.036125"
  --expect "^DT_DONE"
  -- -in ${DECKS}/heat_bad_input.in ${VARS} -var case dt_oscillating)
deck_test(lammps.heat.dt_check_warn ARGS
  --expect "WARNING: fix heat/polyhedron: thermal time step 1\\.1 exceeds the explicit stability limit 2/max D = 1\\.036125"
  --expect "^DT_DONE"
  -- -in ${DECKS}/heat_bad_input.in ${VARS} -var case dt_unstable_warn)

# bad input (SPEC 4): "case|expected message regex" (no semicolons: they split CMake lists)
set(HEAT_BAD_CASES
  "not_polyhedron|fix heat/polyhedron: atom style is 'atomic', not polyhedron"
  "alpha_neg|fix heat/polyhedron: alpha must be >= 0, got -1"
  "lambda_neg|fix heat/polyhedron: lambda must be >= 0, got -240"
  "cp_zero|fix heat/polyhedron: cp must be > 0, got 0"
  "cp_type_neg|fix heat/polyhedron: cp/type value for type 1 must be > 0, got -921"
  "missing_cp|fix heat/polyhedron: missing 'cp CP'"
  "unknown_keyword|fix heat/polyhedron: unknown keyword 'conductivity'"
  "unknown_group|fix heat/polyhedron: fixed group 'hot' does not exist"
  "bad_plate|fix heat/polyhedron: plate side must be one of xlo xhi ylo yhi zlo zhi, got 'zmid'"
  "steady_not_frozen|fix heat/polyhedron: steady needs a frozen packing"
  "bad_every|fix heat/polyhedron: every must be a positive integer, got 0"
  "no_ghost_cutoff|fix heat/polyhedron: finds contacts itself .* needs ghost atoms out to 2 R_max \\+ skin = 0\\.00966"
  "two_fixed_groups|fix heat/polyhedron: an atom belongs to two fixed groups"
  "dt_unstable|fix heat/polyhedron: thermal time step 1\\.1 exceeds the explicit stability limit 2/max D = 1\\.036125 \\(max D = sum_j H_ij / \\(m c_p\\) = 1\\.93026903124622[0-9]* 1/s at atom 1. 1/max D = 0\\.5180625 is stable and monotone\\). reduce frozen DT_TH"
  "dt_subcycle_unstable|fix heat/polyhedron: thermal time step 1\\.1 exceeds the explicit stability limit .* reduce every N")
bad_input_tests(lammps.heat.bad_input ${DECKS}/heat_bad_input.in ${HEAT_BAD_CASES})

# 1 rank writes every temperature and boundary flow (march and steady); 2 ranks (split along z, and
# along x through the plate column), newton on and off, must agree to 1e-12 (--same)
deck_test(lammps.heat.mpi_reference ARGS --expect "^MPI_DONE write"
  -- -in ${DECKS}/heat_mpi.in ${VARS} -var mode write)
set_tests_properties(lammps.heat.mpi_reference PROPERTIES FIXTURES_SETUP heat_mpi_ref)
if(LAMMPS_WITH_MPI)
  foreach(v "on;1;2" "off;1;2" "on;2;1")
    list(GET v 0 newt)
    list(GET v 1 px)
    list(GET v 2 pz)
    deck_test(lammps.heat.mpi_two_ranks_newton_${newt}_${px}x1x${pz} LABELS mpi ARGS --np 2
      --expect "${px} by 1 by ${pz} MPI processor grid" --expect "^MPI_DONE compare"
      --count "264:^MPI_[TQ] " --same MPI_T --same MPI_Q
      -- -in ${DECKS}/heat_mpi.in ${VARS} -var mode compare -var newt ${newt} -var px ${px} -var pzp ${pz})
    set_tests_properties(lammps.heat.mpi_two_ranks_newton_${newt}_${px}x1x${pz} PROPERTIES
      FIXTURES_REQUIRED heat_mpi_ref)
  endforeach()
endif()

# pair polyhedron/volume's contact list (contacts pair) vs the fix's own neighbour list and kernel calls
# (contacts own): same contacts, temperatures, flows and stability number (--same, 1e-12)
set(PAIRCMP_SAME --same PAIRCMP_CONTACTS --same PAIRCMP_T20 --same PAIRCMP_T23 --same PAIRCMP_T44
  --same PAIRCMP_QPLATE --same PAIRCMP_QBOT --same PAIRCMP_QTOP --same PAIRCMP_STAB)
heat_test(pair_vs_own KKVARS -var newt off ARGS ${PAIRCMP_SAME} --count "1:^PAIRCMP_CONTACTS 36 36"
  -- -in ${DECKS}/heat_pair_compare.in ${VARS})
if(LAMMPS_WITH_MPI)
  foreach(newt on off)
    deck_test(lammps.heat.pair_vs_own_two_ranks_newton_${newt} LABELS mpi ARGS --np 2 ${PAIRCMP_SAME}
      --count "1:^PAIRCMP_CONTACTS 36 36"
      -- -in ${DECKS}/heat_pair_compare.in ${VARS} -var newt ${newt})
  endforeach()
endif()

# restart: temperatures (atom style) and the boundary heat integrals (fix global state) continue exactly
deck_test(lammps.heat.restart_continue ARGS --identical HEAT_STATE
  --expect "restoring atom style polyhedron from restart"
  -- -in ${DECKS}/heat_restart.in ${VARS})

# compound shapes: A_c = sum over piece pairs |S_kl| (two stacked crossp: 5 w^2), own list and pair list
foreach(src own pair)
  heat_test(compound_crossp_${src} ARGS --expect "^COMPOUND_H_OK" --expect "^COMPOUND_DECAY_OK"
    -- -in ${DECKS}/heat_compound.in ${VARS} -var src ${src})
endforeach()

# alpha/pair overrides alpha for one pair of types; other pairs keep the global alpha
heat_test(alpha_pair ARGS --expect "^ALPHA_PAIR_OK$" -- -in ${DECKS}/heat_alpha_pair.in ${VARS})
