# compute polyhedron/contact and compute polyhedron/profile (issue #4): decks compute_*.in
# compute_test(NAME ARGS ...): lammps.compute.NAME, and with the /kk styles built kokkos.compute.NAME: the
# same deck and expectations with -sf kk (the computes are CPU styles reading the /kk styles' data: the
# pair's device contact records copied on demand, fix heat/polyhedron/kk's conductances)
function(compute_test name)
  cmake_parse_arguments(T "" "" "ARGS" ${ARGN})
  deck_test(lammps.compute.${name} ARGS ${T_ARGS})
  if(POLYHEDRON_KOKKOS)
    list(FIND T_ARGS "--" pos)
    math(EXPR pos "${pos} + 1")
    list(INSERT T_ARGS ${pos} ${KK_DECK_ARGS})
    deck_test(kokkos.compute.${name} LABELS kokkos ARGS ${T_ARGS})
  endif()
endfunction()
deck_test(lammps.compute.contact_rows_self ARGS --expect "^ROWS_EXACT" --reject "ROWS_WRONG"
  --expect "^SOURCE 2 2$" -- -in ${DECKS}/compute_contact_rows.in ${VARS} -var src self)
compute_test(contact_rows_pair ARGS --expect "^ROWS_EXACT" --reject "ROWS_WRONG"
  --expect "^SOURCE 1 1$" -- -in ${DECKS}/compute_contact_rows.in ${VARS} -var src pair -var pair yes)
deck_test(lammps.compute.contact_rows_auto_pair ARGS --expect "^ROWS_EXACT" --reject "ROWS_WRONG"
  --expect "^SOURCE 1 1$" -- -in ${DECKS}/compute_contact_rows.in ${VARS} -var src auto -var pair yes)
# the pair style never computes (pair_modify compute no): its list is stale, auto falls back
deck_test(lammps.compute.contact_rows_auto_stale ARGS --expect "^ROWS_EXACT" --reject "ROWS_WRONG"
  --expect "^SOURCE 2 2$" -- -in ${DECKS}/compute_contact_rows.in ${VARS} -var src auto -var pair yes
  -var stale 1)
set(COMPUTE_STATS_EXPECT --expect "^COUNTS 27 7 4 6 158 6 3 7$" --expect "^LATTICE_OK" --expect "^PLUS_OK"
  --expect "^STACK_OK" --expect "^SQUARE_OK" --expect "^PERATOM_OK")
compute_test(contact_stats ARGS ${COMPUTE_STATS_EXPECT}
  -- -in ${DECKS}/compute_contact_stats.in ${VARS})
compute_test(contact_heatflow ARGS --expect "^HEATFLOW_OK" --expect "^HEATFLOW_GROUP_OK"
  -- -in ${DECKS}/compute_contact_heat.in ${VARS})
compute_test(contact_pair_vs_self ARGS --expect "^NC_PAIR [1-9]" --expect "^NC_CROSSP 1$" --expect "^SOURCES auto=1 pair=1 self=2$"
  --same SAME_NC --same SAME_COL1 --same SAME_COL2 --same SAME_COL3 --same SAME_COL4 --same SAME_COL5
  --same SAME_COL6 --same SAME_COL7 --same SAME_COL8 --same SAME_COL9 --same SAME_COL10
  --same SAME_COL11 --same SAME_COL12 --same SAME_COL13 --same SAME_COL14 --same SAME_STATS --same SAME_Z
  --same SAME_RUN_NC --same SAME_RUN_V --same SAME_RUN_A --same SAME_RUN_NX --same SAME_RUN_SURF
  --same SAME_RUN_ISO -- -in ${DECKS}/compute_contact_paths.in ${VARS})
compute_test(profile ARGS --expect "^PROFILE_EXACT" --reject "PROFILE_WRONG"
  -- -in ${DECKS}/compute_profile.in ${VARS})

if(LAMMPS_WITH_MPI)
  set(GRID2 "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid")
  deck_test(mpi.compute.contact_rows_two_ranks LABELS mpi ARGS --np 2 --expect "${GRID2}"
    --expect "^ROWS_EXACT" -- -in ${DECKS}/compute_contact_rows.in ${VARS} -var src self)
  deck_test(mpi.compute.contact_rows_pair_two_ranks LABELS mpi ARGS --np 2 --expect "${GRID2}"
    --expect "^ROWS_EXACT" --expect "^SOURCE 1 1$" -- -in ${DECKS}/compute_contact_rows.in ${VARS}
    -var src pair -var pair yes)
  # every contact once over both ranks: the same exact counts and statistics as on one rank
  deck_test(mpi.compute.contact_stats_two_ranks LABELS mpi ARGS --np 2 --expect "${GRID2}"
    ${COMPUTE_STATS_EXPECT} -- -in ${DECKS}/compute_contact_stats.in ${VARS})
  deck_test(mpi.compute.contact_heatflow_two_ranks LABELS mpi ARGS --np 2 --expect "${GRID2}"
    --expect "^HEATFLOW_OK" -- -in ${DECKS}/compute_contact_heat.in ${VARS})
  deck_test(mpi.compute.contact_pair_vs_self_two_ranks LABELS mpi ARGS --np 2 --expect "${GRID2}"
    --same SAME_NC --same SAME_COL3 --same SAME_COL4 --same SAME_COL5 --same SAME_COL11 --same SAME_COL14
    --same SAME_STATS --same SAME_RUN_NC --same SAME_RUN_V --same SAME_RUN_A --same SAME_RUN_SURF
    --expect "^NC_PAIR 118$" --expect "^SOURCES auto=1 pair=1 self=2$" -- -in ${DECKS}/compute_contact_paths.in ${VARS})
  deck_test(mpi.compute.profile_two_ranks LABELS mpi ARGS --np 2 --expect "${GRID2}"
    --expect "^PROFILE_EXACT" -- -in ${DECKS}/compute_profile.in ${VARS})
endif()

# bad input (SPEC 4): "case|expected message regex"
set(COMPUTE_BAD_CASES
  "not_polyhedron_contact|compute polyhedron/contact: atom style is 'atomic', not polyhedron"
  "not_polyhedron_profile|compute polyhedron/profile: atom style is 'atomic', not polyhedron"
  "bad_dim|compute polyhedron/profile: unknown dimension 'w'. use x, y or z"
  "zero_delta|compute polyhedron/profile: slice thickness DELTA must be > 0, got 0"
  "negative_delta|compute polyhedron/profile: slice thickness DELTA must be > 0, got -0\\.5"
  "bad_bounds|compute polyhedron/profile: bounds LO HI need LO < HI, got 1 0"
  "bad_source|compute polyhedron/contact: unknown source 'neighbours'. use auto, pair or self"
  "bad_keyword|compute polyhedron/contact: unknown keyword 'cutoff'"
  "no_pair_list|compute polyhedron/contact: source pair needs pair_style polyhedron/volume"
  "ghost_cutoff|compute polyhedron/contact: contact search distance 2\\.03205.* exceeds the ghost atom cutoff 0.*comm_modify cutoff"
  "unbound_type|compute polyhedron/contact: atom type 2 \\(group all\\) has no shape"
  "stale_pair|compute polyhedron/contact: source pair: the pair style's contact list is from step -1, not the current step 0")
bad_input_tests(lammps.compute.bad_input ${DECKS}/compute_bad_input.in ${COMPUTE_BAD_CASES})
