# Narrow-phase benchmark of the polyhedron_core kernels (an executable, not a test).
# Flags: the build type's -O3/-O2 plus whatever CMAKE_CXX_FLAGS gives; results/README notes used
# -O3 -march=x86-64-v2 (portable: SSE4.2/POPCNT, no FMA, so no contraction differences between machines).
add_executable(bench_narrow_phase bench_narrow_phase.cpp)
target_link_libraries(bench_narrow_phase PRIVATE polyhedron_core)
target_include_directories(bench_narrow_phase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bench_narrow_phase PRIVATE -O3)

# CGAL columns (tools/): EPECK / EPICK µs per pair and the kernel's error against EPECK.
if(TARGET pcore_exact)
  add_executable(bench_narrow_phase_cgal bench_cgal.cpp)
  target_link_libraries(bench_narrow_phase_cgal PRIVATE pcore_exact polyhedron_core)
  target_include_directories(bench_narrow_phase_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# Instruction counts under valgrind (only the kernel calls instrumented); see results/README.md.
add_executable(count_narrow_phase count_narrow_phase.cpp)
target_link_libraries(count_narrow_phase PRIVATE polyhedron_core)
target_include_directories(count_narrow_phase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(count_narrow_phase PRIVATE -O3)

# A/B check of a kernel change (bit hash and differential dump over the bed poses); see results/README.md.
add_executable(hash_narrow_phase hash_narrow_phase.cpp)
target_link_libraries(hash_narrow_phase PRIVATE polyhedron_core)
target_include_directories(hash_narrow_phase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(hash_narrow_phase PRIVATE -O3)
