# pair_style polyhedron/volume/kk (issue #6) against the CPU pair style: each case runs the same deck
# twice, CPU styles first (writes a reference file: ctest fixture), then through Kokkos OpenMP
# (-k on t 2 -sf kk -pk kokkos neigh half newton off), which compares every number to 1e-10 relative.
if(LAMMPS_KOKKOS_CUDA)
  set(KK_ARGS -k on g 1 -sf kk -pk kokkos neigh half)
  set(KK_ARGS1 ${KK_ARGS})
else()
  set(KK_ARGS -k on t 2 -sf kk -pk kokkos neigh half)
  # decks of a few particles: one thread (two threads on a loaded 2-core CI machine spin at barriers)
  set(KK_ARGS1 -k on t 1 -sf kk -pk kokkos neigh half)
endif()
set(KK_DECK ${DECKS}/kokkos_pair_bed.in)
set(KK_USED --expect "pair polyhedron/volume/kk, perpetual" --expect "^SOURCE 1$" --expect "^TOUCHING_ONCE_OK")

# bed: cubes, energy form; compound: crossp + cubes (piece-pair history slots); box: the bed between
# fix wall/polyhedron zlo/zhi walls, i.e. fix wall/polyhedron/kk too (dense: > 8 contacts per atom);
# heat: the box with fix heat/polyhedron(/kk) on the pair's contacts, a plate and a fixed group
foreach(c bed compound box heat)
  set(_extra)
  set(_n 14)
  if(c STREQUAL "box")
    set(_extra --expect "style = wall/polyhedron/kk")
  elseif(c STREQUAL "heat")
    set(_extra --expect "style = wall/polyhedron/kk" --expect "style = heat/polyhedron/kk"
      --expect "links from the device contact records of pair polyhedron/volume/kk")
    set(_n 18)
  endif()
  deck_test(lammps.kokkos_pair_${c}_cpu LABELS kokkos ARGS --expect "^KKPAIR_REF_WRITTEN ${c}$" --expect "^TOUCHING_ONCE_OK"
    -- -in ${KK_DECK} ${VARS} -var case ${c} -var mode write)
  set_tests_properties(lammps.kokkos_pair_${c}_cpu PROPERTIES FIXTURES_SETUP kokkos_pair_${c})
  deck_test(lammps.kokkos_pair_${c}_kk LABELS kokkos ARGS
    --count "${_n}:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED} ${_extra}
    -- ${KK_ARGS} newton off -in ${KK_DECK} ${VARS} -var case ${c} -var mode compare)
  set_tests_properties(lammps.kokkos_pair_${c}_kk PROPERTIES FIXTURES_REQUIRED kokkos_pair_${c})
endforeach()

# the convex pair kernel's other variant (POLYHEDRON_KK_SPLIT: 0 = the fused kernel, else the split
# geometry/law kernels with the fused one on the deferred pairs; see docs/dev/kokkos.md) on the same
# references: both paths agree with the CPU style. The default is tested above.
# On a CPU backend also the device communication paths (`comm device`; the CPU default is the classic
# host comm, so only this exercises the atom style's device border/exchange packing outside a GPU):
# with the patched CommKokkos (patches/lammps-29Sep2021-comm-kokkos-one-rank-device-exchange.patch)
# exchange and borders stay on the device on one rank although the history fixes carry per-atom data.
foreach(c bed box heat)
  set(_n 14)
  if(c STREQUAL "heat")
    set(_n 18)
  endif()
  deck_test(lammps.kokkos_pair_${c}_kk_other_kernel LABELS kokkos ARGS
    --count "${_n}:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED}
    -- ${KK_ARGS} newton off -in ${KK_DECK} ${VARS} -var case ${c} -var mode compare)
  set_tests_properties(lammps.kokkos_pair_${c}_kk_other_kernel PROPERTIES FIXTURES_REQUIRED kokkos_pair_${c}
    ENVIRONMENT "${LMP_ENV};POLYHEDRON_KK_SPLIT=${POLYHEDRON_KK_SPLIT_OTHER}")
  if(NOT LAMMPS_KOKKOS_CUDA)
    deck_test(lammps.kokkos_pair_${c}_kk_comm_device LABELS kokkos ARGS
      --count "${_n}:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED}
      --reject "Fixes cannot yet send exchange data in Kokkos communication"
      -- ${KK_ARGS} newton off comm device -in ${KK_DECK} ${VARS} -var case ${c} -var mode compare)
    set_tests_properties(lammps.kokkos_pair_${c}_kk_comm_device PROPERTIES FIXTURES_REQUIRED kokkos_pair_${c})
  endif()
endforeach()

# the warm-cache kernels (pair_style ... warm yes, the default): on by default on host backends, on a
# GPU only with POLYHEDRON_KK_WARM=1 (docs/dev/kokkos.md). The tests above run the default; these run
# the other choice on the same references (CPU: the cold kernel; CUDA: the warm one), and the warm
# deck of pair.cmake checks that warm caches serve the touching pairs through the /kk styles too
# (compute pair's [3] / [4]) with the same STATE as warm no.
if(LAMMPS_KOKKOS_CUDA)
  set(KK_WARM_OTHER 1)
else()
  set(KK_WARM_OTHER 0)
endif()
foreach(c bed box)
  deck_test(lammps.kokkos_pair_${c}_kk_warm${KK_WARM_OTHER} LABELS kokkos ARGS
    --count "14:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED}
    -- ${KK_ARGS} newton off -in ${KK_DECK} ${VARS} -var case ${c} -var mode compare)
  set_tests_properties(lammps.kokkos_pair_${c}_kk_warm${KK_WARM_OTHER} PROPERTIES FIXTURES_REQUIRED kokkos_pair_${c}
    ENVIRONMENT "${LMP_ENV};POLYHEDRON_KK_WARM=${KK_WARM_OTHER}")
endforeach()
# the clipper-only path of the fused convex kernel (POLYHEDRON_KK_PATH=clip, the GPU A/B switch of
# session 15; docs/dev/kokkos.md) on the same references
foreach(c bed box)
  deck_test(lammps.kokkos_pair_${c}_kk_clip LABELS kokkos ARGS
    --count "14:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED}
    -- ${KK_ARGS} newton off -in ${KK_DECK} ${VARS} -var case ${c} -var mode compare)
  set_tests_properties(lammps.kokkos_pair_${c}_kk_clip PROPERTIES FIXTURES_REQUIRED kokkos_pair_${c}
    ENVIRONMENT "${LMP_ENV};POLYHEDRON_KK_PATH=clip")
endforeach()
# the tiled periodic bed (lammps.tile_periodic_bed) through the /kk styles: the data-file round trip
# of atom_style polyhedron/kk and the seams
deck_test(lammps.kokkos_tile_periodic_bed LABELS kokkos ARGS --expect "^TILE_OK " --reject "TILE_BAD"
  --expect "pair polyhedron/volume/kk, perpetual"
  -- ${KK_ARGS1} newton off -in ${DECKS}/tile_periodic_bed.in ${VARS} -var tname tile_periodic_bed_kk)

# newton_pair on: agrees without friction (no history); with friction the /kk style refuses it
deck_test(lammps.kokkos_pair_newton_on_cpu LABELS kokkos ARGS --expect "^KKPAIR_REF_WRITTEN bed$"
  -- -in ${KK_DECK} ${VARS} -var case bed -var mode write -var newton on -var mu 0)
set_tests_properties(lammps.kokkos_pair_newton_on_cpu PROPERTIES FIXTURES_SETUP kokkos_pair_newton_on)
set(NEWTON_ON_EXPECT --count "14:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED})
deck_test(lammps.kokkos_pair_newton_on_kk LABELS kokkos ARGS
  ${NEWTON_ON_EXPECT}
  -- ${KK_ARGS} newton on -in ${KK_DECK} ${VARS} -var case bed -var mode compare -var newton on -var mu 0)
set_tests_properties(lammps.kokkos_pair_newton_on_kk PROPERTIES FIXTURES_REQUIRED kokkos_pair_newton_on)
deck_test(lammps.kokkos_pair_newton_on_friction LABELS kokkos ARGS --fail --reject "Segmentation|signal"
  --expect "ERROR: pair_style polyhedron/volume/kk: newton_pair on loses the tangential history"
  -- ${KK_ARGS} newton on -in ${KK_DECK} ${VARS} -var case bed -var mode compare -var newton on)

# the face-on restitution deck of pair.cmake and the wall decks of wall.cmake, unchanged, through the
# /kk styles (each with the expectations of its CPU test)
deck_test(lammps.kokkos_pair_restitution_face LABELS kokkos ARGS
  --expect "RESTITUTION_OK" --expect "DURATION_OK" --reject "_BAD"
  --expect "pair polyhedron/volume/kk, perpetual"
  -- ${KK_ARGS1} newton off -in ${DECKS}/pair_restitution_face.in ${VARS})
# the same with the other convex kernel variant: with the split kernels every pair of this aligned
# face-on impact is deferred (coplanar faces) to the fused kernel (665 of 665 candidate pairs)
deck_test(lammps.kokkos_pair_restitution_face_other_kernel LABELS kokkos ARGS
  --expect "RESTITUTION_OK" --expect "DURATION_OK" --reject "_BAD"
  --expect "pair polyhedron/volume/kk, perpetual"
  -- ${KK_ARGS1} newton off -in ${DECKS}/pair_restitution_face.in ${VARS})
set_tests_properties(lammps.kokkos_pair_restitution_face_other_kernel PROPERTIES
  ENVIRONMENT "${LMP_ENV};POLYHEDRON_KK_SPLIT=${POLYHEDRON_KK_SPLIT_OTHER}")

# restart through the /kk styles: the pair_restart deck (crossp + cubes, history in the restart file);
# the continued and the restarted run must agree (bitwise on the host backends; 1e-10 on CUDA, where
# the atomic force sums have no fixed order). Before the history fix's own unpack_restart() the
# restarted run started without springs.
if(LAMMPS_KOKKOS_CUDA)
  set(_restart_same --close STATE:1e-10)
else()
  set(_restart_same --identical STATE)
endif()
deck_test(lammps.kokkos_pair_restart LABELS kokkos ARGS ${_restart_same}
  --expect "restoring pair style polyhedron/volume/kk from restart"
  --expect "All restart file peratom fix info was re-assigned" --expect "pair polyhedron/volume/kk, perpetual"
  -- ${KK_ARGS1} newton off -in ${DECKS}/pair_restart.in ${VARS} -var rname pair_restart_kk)
# warm yes = warm no: from scratch over 41 000 steps (pair_warm.in, bitwise) on the host backends; on
# CUDA the atomic force sums have no fixed order, which that long run amplifies to ~1e-8 whether or not
# the caches are used (H100, session 18), so there only the 1000 steps from one restart of the settled
# bed (pair_warm_restart.in, also run bitwise on the host backends); with two OpenMP threads, whose
# atomics have no fixed order either, warm yes and no differed there by at most 2e-13
if(NOT LAMMPS_KOKKOS_CUDA)
  deck_test(lammps.kokkos_pair_warm_same LABELS kokkos ARGS --identical STATE --expect "^WARM_SHARE_OK$"
    --expect "pair polyhedron/volume/kk, perpetual"
    -- ${KK_ARGS1} newton off -in ${DECKS}/pair_warm.in ${VARS})
  set_tests_properties(lammps.kokkos_pair_warm_same PROPERTIES ENVIRONMENT "${LMP_ENV};POLYHEDRON_KK_WARM=1")
endif()
deck_test(lammps.kokkos_pair_warm_restart_same LABELS kokkos ARGS ${_restart_same} --expect "^WARM_SHARE_OK$"
  --expect "restoring pair style polyhedron/volume/kk from restart"
  --expect "All restart file peratom fix info was re-assigned" --expect "pair polyhedron/volume/kk, perpetual"
  -- ${KK_ARGS1} newton off -in ${DECKS}/pair_warm_restart.in ${VARS} -var rname pair_warm_restart_kk)
set_tests_properties(lammps.kokkos_pair_warm_restart_same PROPERTIES ENVIRONMENT "${LMP_ENV};POLYHEDRON_KK_WARM=1")

# a restart file between the variants, both ways, with the contact history: the CPU styles write it
# and the /kk styles continue, and the reverse (pair_restart_cross.in; the STATE after 100 steps agrees
# bitwise on OpenMP; with the orientation conversion left out it differs by 7.6e-3)
string(REPLACE ";" " " _kkd "${KK_DECK_ARGS}")
kokkos_compare_test(lammps.kokkos_pair_restart_cpu_to_kk ARGS --out ${TMP}/xrestart_c2k
  --kk "${_kkd} -var part read" --tag STATE --rtol 1e-10
  --expect-kk "All restart file peratom fix info was re-assigned" --expect-kk "pair polyhedron/volume/kk, perpetual"
  -- -in ${DECKS}/pair_restart_cross.in ${VARS} -var rname xrestart_c2k)
kokkos_compare_test(lammps.kokkos_pair_restart_kk_to_cpu ARGS --out ${TMP}/xrestart_k2c
  --ref "${_kkd}" --kk "${_kkd} -var part read -var cpu_pair 1" --tag STATE --rtol 1e-10
  --expect-kk "All restart file peratom fix info was re-assigned" --expect-kk "pair polyhedron/volume, perpetual"
  -- -in ${DECKS}/pair_restart_cross.in ${VARS} -var rname xrestart_k2c)

# fix wall/polyhedron restarts between the variants, both ways, with the walls' tangential springs
# (wall_restart_cross.in: sticking, sliding and multi-piece wall contacts; without the adoption of the
# other variant's records the springs restart at zero and the STATE differs at ~1e-4). Compared per
# vector (x, v, quat, angmom of atoms 1-4: --groups): on CUDA (H100, session 7) FMA alone moved
# components that are ~1e-17 of their vector (vz of a cube at rest, an angmom component of 6e-25 in a
# vector of 1.6e-8) by up to 0.4 relative, while every vector agreed to 1e-12 of its magnitude.
kokkos_compare_test(lammps.kokkos_wall_restart_cpu_to_kk ARGS --out ${TMP}/xwall_c2k
  --kk "${_kkd} -var part read" --tag STATE --rtol 1e-10 --groups "4*(3,3,4,3)"
  --expect-kk "Resetting peratom fix info from restart file:.*\n.*fix style: wall/polyhedron/kk, fix ID: floor"
  -- -in ${DECKS}/wall_restart_cross.in ${VARS} -var rname xwall_c2k)
kokkos_compare_test(lammps.kokkos_wall_restart_kk_to_cpu ARGS --out ${TMP}/xwall_k2c
  --ref "${_kkd}" --kk "${_kkd} -var part read -var cpu_wall 1" --tag STATE --rtol 1e-10 --groups "4*(3,3,4,3)"
  --expect-kk "Resetting peratom fix info from restart file:.*\n.*fix style: wall/polyhedron, fix ID: floor"
  -- -in ${DECKS}/wall_restart_cross.in ${VARS} -var rname xwall_k2c)

# (fix heat/polyhedron/kk on the /kk pair's device contact records: heat.cmake's kokkos.heat.* tests)

foreach(w "wall_rest|^REST_OK$" "wall_drop|^RESTITUTION_OK$" "wall_slide|^SLIDE_OK$" "wall_edge|^EDGE45_OK$"
          "wall_energy|^ENERGY_TILTED_OK$" "wall_box|^BOX_OK$" "pair_column|^COLUMN_OK$")
  string(FIND "${w}" "|" bar)
  string(SUBSTRING "${w}" 0 ${bar} deck)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${w}" ${bar} -1 ok)
  deck_test(lammps.kokkos_${deck} LABELS kokkos ARGS --expect "${ok}" --reject "_BAD"
    -- ${KK_ARGS1} newton off -in ${DECKS}/${deck}.in ${VARS})
endforeach()

# two ranks through Kokkos (history carried through exchange on the host) against the one-rank CPU run
if(LAMMPS_WITH_MPI)
  deck_test(lammps.kokkos_pair_bed_kk_np2 LABELS "kokkos;mpi" ARGS --np 2
    --expect "1 by 1 by 2 MPI processor grid" --count "14:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED}
    -- ${KK_ARGS1} newton off -in ${KK_DECK} ${VARS} -var case bed -var mode compare)
  set_tests_properties(lammps.kokkos_pair_bed_kk_np2 PROPERTIES FIXTURES_REQUIRED kokkos_pair_bed)
  # and with fix heat/polyhedron/kk: temperature forward comm and boundary flows across ranks
  deck_test(lammps.kokkos_pair_heat_kk_np2 LABELS "kokkos;mpi" ARGS --np 2
    --expect "1 by 1 by 2 MPI processor grid" --count "18:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED}
    --expect "links from the device contact records of pair polyhedron/volume/kk"
    -- ${KK_ARGS1} newton off -in ${KK_DECK} ${VARS} -var case heat -var mode compare)
  set_tests_properties(lammps.kokkos_pair_heat_kk_np2 PROPERTIES FIXTURES_REQUIRED kokkos_pair_heat)
  # issue #7 on the CPU: MPI x Kokkos on 4 ranks (a 2 x 2 grid; the deck numbers atoms by position,
  # so IDs, orientations and groups do not depend on the rank count) against the one-rank CPU run:
  # the dense gas, the compound gas, and the walled bed with heat (boundary flows to 1e-10)
  foreach(c bed compound heat)
    set(_n 14)
    set(_extra)
    if(c STREQUAL "heat")
      set(_n 18)
      set(_extra --expect "links from the device contact records of pair polyhedron/volume/kk")
    endif()
    deck_test(lammps.kokkos_pair_${c}_kk_np4 LABELS "kokkos;mpi" ARGS --np 4
      --expect "(1 by 2 by 2|2 by 2 by 1) MPI processor grid" --count "${_n}:^KKPAIR_OK" --reject "KKPAIR_BAD" ${KK_USED} ${_extra}
      -- ${KK_ARGS1} newton off -in ${KK_DECK} ${VARS} -var case ${c} -var mode compare)
    set_tests_properties(lammps.kokkos_pair_${c}_kk_np4 PROPERTIES FIXTURES_REQUIRED kokkos_pair_${c})
  endforeach()
endif()
