# Core unit tests (GoogleTest, label unit). Portable optimisation flags: see bench/narrow_phase.
add_executable(test_core test_shapes.cpp test_overlap.cpp test_overlap_edges.cpp test_overlap_warm.cpp test_halfspace_sphere.cpp test_rigid_random.cpp)
target_link_libraries(test_core PRIVATE polyhedron_core GTest::gtest GTest::gtest_main)
target_compile_options(test_core PRIVATE -Wall -Wextra)
gtest_discover_tests(test_core PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
target_sources(test_core PRIVATE test_contact_law.cpp)
