# fix wall/polyhedron (issue #4): flat axis-aligned walls with the contact law of SPEC §1.3/§5.
deck_test(lammps.wall_rest ARGS --expect "^REST_OK$" --reject "_BAD"
  -- -in ${DECKS}/wall_rest.in ${VARS})
deck_test(lammps.wall_drop_restitution ARGS --expect "^RESTITUTION_OK$" --reject "_BAD"
  -- -in ${DECKS}/wall_drop.in ${VARS})
deck_test(lammps.wall_slide_friction ARGS
  --expect "^STICK_OK$" --expect "^SLIDE_OK$" --expect "^DECEL_OK$" --reject "_BAD"
  -- -in ${DECKS}/wall_slide.in ${VARS})
deck_test(lammps.wall_energy_conservation ARGS
  --expect "^ENERGY_FACE_OK$" --expect "^ENERGY_TILTED_OK$" --same ENERGYPE --reject "_BAD"
  -- -in ${DECKS}/wall_energy.in ${VARS})
deck_test(lammps.wall_edge_impact ARGS --expect "^EDGE45_OK$" --expect "^EDGE30_OK$" --reject "_BAD"
  -- -in ${DECKS}/wall_edge.in ${VARS})
deck_test(lammps.wall_box ARGS --expect "^BOX_OK$" --reject "_BAD"
  -- -in ${DECKS}/wall_box.in ${VARS})
deck_test(lammps.wall_restart ARGS --identical STATE --expect "^CONTACTS floor 4 side 1$"
  --expect "^NOHIST_DIFFERS$"
  -- -in ${DECKS}/wall_restart.in ${VARS})

# 1 vs 2 ranks: the one-rank run writes its state (fixture), the two-rank run compares
deck_test(lammps.wall_mpi_one_rank ARGS --expect "^CROSSED [4-6] of 6"
  -- -in ${DECKS}/wall_mpi.in ${VARS} -var mode write)
set_tests_properties(lammps.wall_mpi_one_rank PROPERTIES FIXTURES_SETUP wall_mpi_np1)
if(LAMMPS_WITH_MPI)
  deck_test(lammps.wall_mpi_two_ranks LABELS mpi ARGS --np 2
    --expect "2 by 1 by 1 MPI processor grid" --expect "^CROSSED [4-6] of 6"
    --identical MPISTATE --expect "^MPI_FORCE_OK$"
    -- -in ${DECKS}/wall_mpi.in ${VARS} -var mode compare)
  set_tests_properties(lammps.wall_mpi_two_ranks PROPERTIES FIXTURES_REQUIRED wall_mpi_np1)
endif()

# bad input (SPEC 4): "case|expected message regex"
set(WALL_BAD_CASES
  "not_polyhedron|fix wall/polyhedron: atom style is 'atomic', not polyhedron"
  "periodic|fix wall/polyhedron: wall 'xlo' is in a periodic dimension"
  "no_wall|fix wall/polyhedron: no wall given. name at least one of xlo xhi ylo yhi zlo zhi"
  "kv_zero|fix wall/polyhedron: kv must be > 0, got 0"
  "e_zero|fix wall/polyhedron: e \\(restitution\\) must be in .0,1., got 0"
  "e_above_one|fix wall/polyhedron: e \\(restitution\\) must be in .0,1., got 1\\.5"
  "mu_negative|fix wall/polyhedron: mu must be >= 0, got -0\\.1"
  "missing_kv|fix wall/polyhedron: missing 'kv KV'"
  "missing_value|fix wall/polyhedron: keyword 'mu' needs 1 value"
  "unknown_keyword|fix wall/polyhedron: unknown keyword 'gamma'"
  "wall_twice|fix wall/polyhedron: wall 'zlo' given twice"
  "kt_and_nu|fix wall/polyhedron: give one of 'kt RATIO' or 'nu NU', not both"
  "unbound_type|fix wall/polyhedron: atom type 2 \\(group all\\) has no shape"
  "dt_error|fix wall/polyhedron: timestep 0\\.001 is above the stability limit 2/omega = 0\\.000345433 of fix w")
bad_input_tests(lammps.wall_bad_input ${DECKS}/wall_bad.in ${WALL_BAD_CASES})
deck_test(lammps.wall_bad_input.dt_warn ARGS
  --expect "WARNING: fix wall/polyhedron: timestep 5e-05 is above 0\\.2/omega = 3\\.45433e-05 of fix w"
  --expect "^DT_WARN_RAN$"
  -- -in ${DECKS}/wall_bad.in ${VARS} -var case dt_warn)
