# fix hdf5/polyhedron (issue #5): decks hdf5_*.in write files into ${TMP}; hdf5_check.py (the project
# venv's python, for h5py) checks them in tests that need the deck's test (fixtures).
if(NOT POLYHEDRON_HDF5_OK)
  message(STATUS "tests/lammps/hdf5.cmake: fix hdf5/polyhedron is not built (no HDF5): tests skipped")
  return()
endif()
set(POLYHEDRON_VENV_PYTHON "${PROJECT_SOURCE_DIR}/build/venv/bin/python" CACHE FILEPATH
    "python with numpy and h5py (python/requirements.txt) for the HDF5 checks")
set(H5CHECK ${POLYHEDRON_VENV_PYTHON} ${DECKS}/hdf5_check.py)
set(H5FRAMES --frames 0,20,40,60)

# h5check(NAME FIXTURES LABELS ARGS...): a checker test that runs after the deck tests of FIXTURES
function(h5check name fixtures labels)
  if(NOT EXISTS "${POLYHEDRON_VENV_PYTHON}")
    message(STATUS "tests/lammps/hdf5.cmake: ${POLYHEDRON_VENV_PYTHON} missing: ${name} skipped")
    return()
  endif()
  add_test(NAME ${name} COMMAND ${H5CHECK} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "lammps;hdf5;${labels}" FIXTURES_REQUIRED "${fixtures}"
                       PASS_REGULAR_EXPRESSION "HDF5_[A-Z]+_OK")
endfunction()
function(h5deck name fixture)
  deck_test(${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${fixture})
endfunction()

# one rank: the whole run; the file against the deck's printout and its XDMF against the file
h5deck(lammps.hdf5.bed_np1 h5_bed_np1 LABELS hdf5 ARGS --expect "^FRAMES 4 natoms 48 contacts 151$"
  --expect "writing .*hdf5_bed_np1_run\\.h5 \\(new file\\)" -- -in ${DECKS}/hdf5_bed.in ${VARS} -var np 1)
h5check(lammps.hdf5.check_np1 h5_bed_np1 "" check ${TMP}/hdf5_bed_np1_run.h5 ${TMP}/hdf5_bed_np1_run.ref ${H5FRAMES})
# crash: SIGKILL at step 30 with the file open (frames 0 and 20 written)
# (the killed process's buffered screen output is lost: the file tells what happened)
h5deck(lammps.hdf5.kill_np1 h5_kill_np1 LABELS hdf5 ARGS --fail --reject "FRAMES|Total wall time"
  -- -in ${DECKS}/hdf5_bed.in ${VARS} -var np 1 -var case kill)
h5check(lammps.hdf5.kill_np1_readable h5_kill_np1 "" crash ${TMP}/hdf5_bed_np1_kill.h5 --frames 0,20)
# restart: append auto continues the file, append no starts a new one
h5deck(lammps.hdf5.restart_np1 h5_restart_np1 LABELS hdf5 ARGS --expect "^FRAMES_BEFORE 4$"
  --expect "^FRAMES_APPENDED 4$" --expect "^FRAMES_NEW 2$"
  --expect "appending to .*hdf5_restart_np1\\.h5 \\(2 frames kept, 2 at or after step 40 or incomplete dropped\\)"
  -- -in ${DECKS}/hdf5_restart.in ${VARS} -var np 1)
h5check(lammps.hdf5.restart_np1_files h5_restart_np1 "" restart ${TMP}/hdf5_restart_np1.h5
  ${TMP}/hdf5_restart_np1_straight.h5 ${TMP}/hdf5_restart_np1_new.h5 --at 40)

if(LAMMPS_WITH_MPI)
  set(GRID2 "1 by 1 by 2 MPI processor grid|1 by 2 by 1 MPI processor grid|2 by 1 by 1 MPI processor grid")
  h5deck(mpi.hdf5.bed_np2 h5_bed_np2 LABELS "mpi;hdf5" ARGS --np 2 --expect "${GRID2}"
    --expect "^FRAMES 4 natoms 48 contacts 151$" -- -in ${DECKS}/hdf5_bed.in ${VARS} -var np 2)
  h5check(mpi.hdf5.check_np2 h5_bed_np2 mpi check ${TMP}/hdf5_bed_np2_run.h5 ${TMP}/hdf5_bed_np2_run.ref
    ${H5FRAMES} --np 2)
  # each rank wrote its own rows: the same data as on one rank, once sorted by atom ID
  h5check(mpi.hdf5.same_np1_np2 "h5_bed_np1;h5_bed_np2" mpi same ${TMP}/hdf5_bed_np1_run.h5
    ${TMP}/hdf5_bed_np2_run.h5)
  # crash: an error at step 30 (fix halt ... error hard) on two ranks
  h5deck(mpi.hdf5.error_np2 h5_error_np2 LABELS "mpi;hdf5" ARGS --np 2 --fail
    --expect "ERROR: Fix halt condition for fix-id stop met on step 30"
    -- -in ${DECKS}/hdf5_bed.in ${VARS} -var np 2 -var case error)
  h5check(mpi.hdf5.error_np2_readable h5_error_np2 mpi crash ${TMP}/hdf5_bed_np2_error.h5 --frames 0,20)
  h5deck(mpi.hdf5.restart_np2 h5_restart_np2 LABELS "mpi;hdf5" ARGS --np 2 --expect "${GRID2}"
    --expect "^FRAMES_APPENDED 4$" --expect "^FRAMES_NEW 2$" -- -in ${DECKS}/hdf5_restart.in ${VARS} -var np 2)
  h5check(mpi.hdf5.restart_np2_files h5_restart_np2 mpi restart ${TMP}/hdf5_restart_np2.h5
    ${TMP}/hdf5_restart_np2_straight.h5 ${TMP}/hdf5_restart_np2_new.h5 --at 40)
endif()

set(HDF5_BAD_CASES
  "not_polyhedron|fix hdf5/polyhedron: atom style is 'atomic', not polyhedron"
  "zero_every|fix hdf5/polyhedron: N must be > 0, got 0"
  "no_file|fix hdf5/polyhedron: needs N and a file name"
  "bad_keyword|fix hdf5/polyhedron: unknown keyword 'every'"
  "bad_contacts|fix hdf5/polyhedron: contacts must be yes or no, got 'maybe'"
  "bad_append|fix hdf5/polyhedron: append must be auto, yes or no, got 'always'"
  "bad_source|fix hdf5/polyhedron: unknown source 'neighbours'"
  "attr_no_value|fix hdf5/polyhedron: attributes: key 'shape' has no value"
  "attr_twice|fix hdf5/polyhedron: attributes: key 'alpha' given twice"
  "attr_empty|fix hdf5/polyhedron: 'attributes' needs KEY VALUE pairs"
  "bad_dir|fix hdf5/polyhedron: cannot create HDF5 file '.*no_such_dir/out\\.h5'"
  "append_foreign|fix hdf5/polyhedron: cannot open '.*hdf5_foreign\\.h5' to append")
bad_input_tests(lammps.hdf5.bad_input ${DECKS}/hdf5_bad_input.in ${HDF5_BAD_CASES})
