# pair_style polyhedron/volume (issue #4): decks/pair_*.in
deck_test(lammps.pair_restitution_face ARGS
  --expect "RESTITUTION_OK" --expect "DURATION_OK" --reject "_BAD"
  -- -in ${DECKS}/pair_restitution_face.in ${VARS})
deck_test(lammps.pair_restitution_edge ARGS
  --count "2:^EDGE_RESTITUTION_OK" --expect "SPEED_INDEPENDENT_OK"
  --count "2:^PAIRLOCAL_OK" --count "2:^MOMENTUM_OK" --reject "_BAD"
  -- -in ${DECKS}/pair_restitution_edge.in ${VARS})
deck_test(lammps.pair_energy_conservation ARGS
  --expect "ENERGY_CONSERVED_OK" --expect "SECOND_ORDER_OK" --reject "_BAD"
  -- -in ${DECKS}/pair_energy_conservation.in ${VARS})
# the same bed on 1, 2 and 4 ranks: these 10-digit numbers (1-rank run) and newton on = off (1e-12)
set(PAIR_BED_EXPECT
  --count "2:^BED newton=[12] contacts=38 overlap=5\\.167497625e-09 ke=3\\.967464365e-03 erot=2\\.603143071e-04$"
  --same NEWTON_SAME)
deck_test(lammps.pair_bed_newton ARGS ${PAIR_BED_EXPECT} -- -in ${DECKS}/pair_bed.in ${VARS})
set(PAIR_COMPOUND_EXPECT
  --count "2:^BED newton=[12] contacts=15 overlap=2\\.456629592e-09 ke=7\\.392382695e-03 erot=8\\.090145302e-04$"
  --same NEWTON_SAME)
deck_test(lammps.pair_compound_newton ARGS ${PAIR_COMPOUND_EXPECT} -- -in ${DECKS}/pair_compound.in ${VARS})
deck_test(lammps.pair_restart ARGS
  --identical STATE --expect "restoring pair style polyhedron/volume from restart"
  --expect "All restart file peratom fix info was re-assigned"
  -- -in ${DECKS}/pair_restart.in ${VARS})
# a periodic bed tiled 2 x 2 through its data file (the documented replicate workaround) has exactly 4 x
# its touching pairs, the contacts across the periodic seams included, and the same mean contact area
deck_test(lammps.tile_periodic_bed ARGS --expect "^TILE_OK " --reject "TILE_BAD"
  -- -in ${DECKS}/tile_periodic_bed.in ${VARS})
# warm caches change the cost, never the result: warm yes and no give identical states (falling,
# colliding and settled cubes), and the settled bed is served mostly by the caches
deck_test(lammps.pair_warm_same ARGS --identical STATE --expect "^WARM_SHARE_OK$"
  -- -in ${DECKS}/pair_warm.in ${VARS})
# the same from one restart of the settled bed (the form the CUDA build checks: kokkos_pair.cmake)
deck_test(lammps.pair_warm_restart_same ARGS --identical STATE --expect "^WARM_SHARE_OK$"
  --expect "restoring pair style polyhedron/volume from restart" --expect "All restart file peratom fix info was re-assigned"
  -- -in ${DECKS}/pair_warm_restart.in ${VARS})
if(LAMMPS_WITH_MPI)
  deck_test(lammps.tile_periodic_bed_np2 LABELS mpi ARGS --np 2 --expect "^TILE_OK " --reject "TILE_BAD"
    -- -in ${DECKS}/tile_periodic_bed.in ${VARS} -var tname tile_periodic_bed_np2)
  deck_test(lammps.pair_warm_same_np2 LABELS mpi ARGS --np 2 --identical STATE --expect "^WARM_SHARE_OK$"
    -- -in ${DECKS}/pair_warm.in ${VARS})
  deck_test(lammps.pair_bed_np2 LABELS mpi ARGS --np 2 ${PAIR_BED_EXPECT} -- -in ${DECKS}/pair_bed.in ${VARS})
  deck_test(lammps.pair_bed_np4 LABELS mpi ARGS --np 4 ${PAIR_BED_EXPECT} -- -in ${DECKS}/pair_bed.in ${VARS})
  deck_test(lammps.pair_compound_np2 LABELS mpi ARGS --np 2 ${PAIR_COMPOUND_EXPECT} -- -in ${DECKS}/pair_compound.in ${VARS})
  deck_test(lammps.pair_compound_np4 LABELS mpi ARGS --np 4 ${PAIR_COMPOUND_EXPECT} -- -in ${DECKS}/pair_compound.in ${VARS})
  deck_test(lammps.pair_restart_np2 LABELS mpi ARGS --np 2
    --identical STATE -- -in ${DECKS}/pair_restart.in ${VARS} -var rname pair_restart_np2)
endif()

deck_test(lammps.pair_timestep_warning ARGS
  --expect "WARNING: pair_style polyhedron/volume: timestep 0\\.0001 exceeds 0\\.2/omega = 3\\.45433e-05 \\(omega = sqrt\\(2 k_max/m_min\\) = 5789\\.83"
  --expect "TIMESTEP_WARNING_DONE"
  -- -in ${DECKS}/pair_bad_input.in ${VARS} -var case timestep_warning)

# bad input (SPEC 4): "case|expected message regex" (no semicolons)
set(PAIR_BAD_CASES
  "not_polyhedron|pair_style polyhedron/volume: atom style is 'atomic', not polyhedron. use 'atom_style polyhedron'"
  "style_keyword|pair_style polyhedron/volume: unknown keyword 'junk'. valid keywords: energy, limit_damping, warm yes.no"
  "warm_value|pair_style polyhedron/volume: keyword warm takes yes or no, not 'maybe'"
  "kv_zero|pair_coeff polyhedron/volume: kv must be positive, got 0"
  "e_range|pair_coeff polyhedron/volume: e \\(restitution\\) must be in \\(0,1., got 1\\.5"
  "e_zero|pair_coeff polyhedron/volume: e \\(restitution\\) must be in \\(0,1., got 0"
  "mu_negative|pair_coeff polyhedron/volume: mu must be >= 0, got -0\\.1"
  "coeff_keyword|pair_coeff polyhedron/volume: unknown keyword 'kn'. valid keywords: kv, e, mu, kt, nu"
  "missing_mu|pair_coeff polyhedron/volume: missing 'mu MU'"
  "no_shape|pair_style polyhedron/volume: atom type 2 has no shape. bind it with polyhedron/shape 2"
  "sphere_cube|pair_style polyhedron/volume: atom types 1 \\(cube\\) and 2 \\(sphere\\) pair a sphere with a polyhedron, which is not supported yet"
  "no_ghost_velocity|pair_style polyhedron/volume: ghost atoms need velocities and angular momenta. add 'comm_modify vel yes'"
  "timestep_too_large|pair_style polyhedron/volume: timestep 0\\.001 exceeds the stability limit 2/omega = 0\\.000345433")
bad_input_tests(lammps.pair_bad_input ${DECKS}/pair_bad_input.in ${PAIR_BAD_CASES})

# pair + wall statics: a column of cubes on the floor, V_k = k m g / k_v (SPEC 5)
deck_test(lammps.pair_column_statics ARGS --expect "^COLUMN_OK$" -- -in ${DECKS}/pair_column.in ${VARS})

# energy balance of a collision: dE = integrated dissipation rate (compute pair polyhedron/volume), first
# order in dt (the tolerance halves with dt); face-on (paper form) and oblique with friction (energy form)
foreach(c face oblique)
  foreach(v "1e-6;4000;2.5e-3" "5e-7;8000;1.25e-3")
    list(GET v 0 dt)
    list(GET v 1 n)
    list(GET v 2 tol)
    deck_test(lammps.pair_dissipation_${c}_dt${dt} ARGS --expect "^DISSIPATION_OK" --reject "DISSIPATION_BAD"
      -- -in ${DECKS}/pair_dissipation.in ${VARS} -var case ${c} -var dt ${dt} -var nrun ${n} -var tol ${tol})
    if(POLYHEDRON_KOKKOS)
      deck_test(kokkos.pair_dissipation_${c}_dt${dt} LABELS kokkos ARGS --expect "^DISSIPATION_OK"
        --reject "DISSIPATION_BAD" --expect "pair polyhedron/volume/kk"
        -- ${KK_DECK_ARGS} -in ${DECKS}/pair_dissipation.in ${VARS} -var case ${c} -var dt ${dt} -var nrun ${n}
        -var tol ${tol})
    endif()
  endforeach()
endforeach()
