# Standalone Kokkos narrow-phase benchmark (issue #6): not part of the top-level build.
#   cmake -S bench/narrow_phase_kk -B /tmp/build-np-kk -DKokkos_DIR=<install>/lib/cmake/Kokkos \
#         -DCMAKE_BUILD_TYPE=Release [-DCMAKE_CXX_COMPILER=<lammps>/lib/kokkos/bin/nvcc_wrapper]
# CUDA Kokkos: CMAKE_CXX_COMPILER must be Kokkos's nvcc_wrapper (the CUDA flags come with Kokkos::kokkos).
cmake_minimum_required(VERSION 3.16)
project(bench_narrow_phase_kk CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(_repo_src "${CMAKE_CURRENT_SOURCE_DIR}/../../src" ABSOLUTE)
get_filename_component(_np_dir "${CMAKE_CURRENT_SOURCE_DIR}/../narrow_phase" ABSOLUTE)
set(POLYHEDRON_SRC_DIR "${_repo_src}" CACHE PATH "the repository's src/ (holds polyhedron_core/)")
set(POLYHEDRON_NARROW_PHASE_DIR "${_np_dir}" CACHE PATH "bench/narrow_phase (holds poses.h)")
option(BENCH_RESOURCE_USAGE "CUDA: print registers/stack per kernel at compile time (--resource-usage)" OFF)
# Host code: the flags of bench/narrow_phase (portable x86-64-v2: SSE4.2/POPCNT, no FMA); without them gcc
# has no popcnt instruction and the kernel costs ~14 % more instructions (cube x cube, callgrind).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(_host_arch x86-64-v2)
else()
  set(_host_arch "")
endif()
set(BENCH_HOST_ARCH "${_host_arch}" CACHE STRING "host -march= (empty: the compiler's default)")
option(BENCH_FMAD "CUDA: allow FMA contraction in device code (nvcc's default; OFF: --fmad=false)" ON)

include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/PolyhedronKokkosFixups.cmake)
polyhedron_kokkos_before_find()
find_package(Kokkos REQUIRED CONFIG)  # -DKokkos_DIR=... (e.g. build/deps/install/lib/cmake/Kokkos)
polyhedron_kokkos_after_find()
message(STATUS "bench_narrow_phase_kk: Kokkos ${Kokkos_VERSION}, devices ${Kokkos_DEVICES}")
if(Kokkos_ENABLE_CUDA AND NOT CMAKE_CXX_COMPILER MATCHES "nvcc_wrapper$")
  message(FATAL_ERROR "Kokkos has CUDA: configure with -DCMAKE_CXX_COMPILER=<lammps>/lib/kokkos/bin/nvcc_wrapper")
endif()

add_executable(bench_narrow_phase_kk bench_narrow_phase_kk.cpp)
target_include_directories(bench_narrow_phase_kk PRIVATE "${POLYHEDRON_SRC_DIR}" "${POLYHEDRON_NARROW_PHASE_DIR}")
target_link_libraries(bench_narrow_phase_kk PRIVATE Kokkos::kokkos)
target_compile_options(bench_narrow_phase_kk PRIVATE -O3)
if(BENCH_HOST_ARCH)
  target_compile_options(bench_narrow_phase_kk PRIVATE -march=${BENCH_HOST_ARCH})  # nvcc_wrapper: to the host compiler
endif()
if(Kokkos_ENABLE_CUDA)
  if(BENCH_RESOURCE_USAGE)
    target_compile_options(bench_narrow_phase_kk PRIVATE --resource-usage)
  endif()
  if(NOT BENCH_FMAD)
    target_compile_options(bench_narrow_phase_kk PRIVATE --fmad=false)
  endif()
endif()
