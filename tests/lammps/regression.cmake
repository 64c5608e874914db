# Regression decks (issue #5, label `regression`): the examples/inputs decks at ci size with stored
# reference values. They fail when the physics drifts. Default suite: all of them, ~2 min of CPU in
# total (measured: cube fill + heat 50 s, sphere 8 s, solid block ~15 s, plate pair ~15 s, plate single
# ~4 s, stored-packing heat ~1 s each; wall time is longer on a loaded machine).
#
# Tolerances, and why:
#  * solid block: exact network (ETC = alpha lambda 60/59 to 1e-10, contacts exactly 4*4*59 = 944,
#    alpha_cal = 59/60) and the Fourier transient within 1 % of 100 K (acceptance of issue #5; measured
#    4.7e-4 at t = 25 s, smaller later);
#  * plates: DEM = closed-form linear ODE to 1e-6 of |T_p - T_0| (measured 2e-7 and 7e-8);
#  * bed heat on a stored packing (regression_bed_<shape>.data): deterministic up to round-off. ETC to
#    1e-6 relative (CG to a 1e-12 residual; the summation order may differ between compilers), solid
#    fraction to 1e-9 absolute (exact clipping), contact count and Z exactly (tol 0: no contact of the
#    stored packings lies within round-off of V = 0);
#  * bed fill + heat: a DEM fill is chaotic, so the packing is bit-identical only on the same build and
#    rank count (there the numbers below are reproduced exactly); across compilers or rank counts it is a
#    different random packing of the same statistics. The tolerances are statistical, set from the
#    spread of three seeds of the ~85-particle sphere bed (seeds 4928/1234/777: solid fraction 0.560/
#    0.507/0.524, contacts 174/145/161, Z 4.14/3.87/4.08, ETC 32.7/29.3/30.8): solid fraction +-0.07
#    absolute, ETC +-25 %, contacts +-25 %, Z +-12 %. Frictionless spheres (mu = 0) give Z +18 % and
#    fail; smaller drifts pass. With three samples this is a coarse net, not a sharp test: the
#    stored-packing cases are the sharp ones.
set(EXAMPLES ${DECKS}/../../../examples/inputs)
set(REGDIR ${TMP}/regression)
file(MAKE_DIRECTORY ${REGDIR})

deck_test(regression.solid_block LABELS regression ARGS
  --expect "^SOLID_BLOCK_STEADY_OK" --expect "^SOLID_BLOCK_TRANSIENT_OK"
  --count "6:contacts=944 \\(ref 944\\)$"
  --expect "alpha_cal=0\\.9833333333 " --expect "alpha_calp=1\\.00010001 "
  --reject "SOLID_BLOCK_CONTACTS_WRONG|SOLID_BLOCK_TRANSIENT_FAIL"
  -- -in ${EXAMPLES}/in.solid_block -var size ci -var out ${REGDIR})

deck_test(regression.plate_single LABELS regression ARGS
  --expect "^PLATE_SINGLE_DEM_EQ_ODE$" --expect "T_ODE=58\\.798591"
  -- -in ${EXAMPLES}/in.plate_single -var size ci -var out ${REGDIR} -var inputs ${EXAMPLES})
deck_test(regression.plate_pair LABELS regression ARGS
  --expect "^PLATE_PAIR_DEM_EQ_ODE$" --expect "top T_DEM=51\\.27"
  -- -in ${EXAMPLES}/in.plate_pair -var size ci -var out ${REGDIR} -var inputs ${EXAMPLES})

# bed_regression(NAME MODE SHAPE REF_ETC TOL_ETC REF_SVF TOL_SVF REF_NC TOL_NC REF_Z TOL_Z)
function(bed_regression name mode shape etc tetc svf tsvf nc tnc z tz)
  deck_test(regression.${name} LABELS regression ARGS
    --expect "^REGRESSION_ETC_OK$" --expect "^REGRESSION_SVF_OK$" --expect "^REGRESSION_CONTACTS_OK$"
    --expect "^REGRESSION_Z_OK$" --reject "BED_FILL_ERROR|BED_HEAT_ERROR"
    -- -in ${DECKS}/regression_bed.in ${VARS} -var mode ${mode} -var shape ${shape}
       -var ref_etc ${etc} -var tol_etc ${tetc} -var ref_svf ${svf} -var tol_svf ${tsvf}
       -var ref_nc ${nc} -var tol_nc ${tnc} -var ref_z ${z} -var tol_z ${tz})
endfunction()

# stored ci packings (written by in.bed_fill on this project's reference build, serial): heat only
bed_regression(bed_heat_stored_cube stored cube 65.7795938059 1e-6 0.6284770717 1e-9 220 0 4.680851064 1e-9)
bed_regression(bed_heat_stored_sphere stored sphere 32.7128856842 1e-6 0.5595839118 1e-9 174 0 4.142857143 1e-9)
# the whole pipeline at ci size (fill + heat); statistical tolerances (see the header)
bed_regression(bed_fill_heat_cube fill cube 65.7795938059 0.25 0.6284770717 0.07 220 0.25 4.680851064 0.12)
bed_regression(bed_fill_heat_sphere fill sphere 32.7128856842 0.25 0.5595839118 0.07 174 0.25 4.142857143 0.12)

# in.bed_fill's checkpoints (-var checkpoint/halt/resume): writing them changes nothing, and a fill
# stopped at the first checkpoint of every loop phase and resumed ends in the same bits as one that
# never stopped (bed.data byte-identical, also on 2 ranks); bad resumes are refused. ~30 s (3 fills'
# worth of steps; the 2-rank and /kk variants skip the fill without checkpoints: 2 fills' worth).
# The /kk variant runs on the host backends only: on CUDA the atomic force sums have no fixed order.
function(fill_resume_test name)
  cmake_parse_arguments(T "" "" "LABELS;ARGS" ${ARGN})
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fill_resume.py ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "lammps;regression;${T_LABELS}" ENVIRONMENT "${LMP_ENV}")
endfunction()
fill_resume_test(regression.bed_fill_resume ARGS --work ${TMP}/fill_resume)
if(LAMMPS_WITH_MPI)
  fill_resume_test(mpi.bed_fill_resume_two_ranks LABELS mpi ARGS --work ${TMP}/fill_resume_np2 --np 2 --skip-plain)
endif()
if(POLYHEDRON_KOKKOS AND NOT LAMMPS_KOKKOS_CUDA)
  fill_resume_test(regression.bed_fill_resume_kk LABELS kokkos ARGS --work ${TMP}/fill_resume_kk --skip-plain
    -- -k on t 1 -sf kk -pk kokkos neigh half newton off)
endif()
