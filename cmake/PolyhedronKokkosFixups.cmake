# Work-arounds for the CMake package that Kokkos 3.4.01 installs for CUDA (found on an H100, session 4),
# shared by the plugin (src/CMakeLists.txt) and bench/narrow_phase_kk:
#   polyhedron_kokkos_before_find(): its CUDA::cudart links CUDA::cudart_static_deps, a target only
#     CMake's FindCUDAToolkit defines (configuration stops without it); nvcc_wrapper links the CUDA
#     runtime itself, so an empty stand-in is enough;
#   polyhedron_kokkos_after_find(): its CUDA include directories come as one string with newlines inside
#     (".../include\n\n.../include/cccl" with CUDA 13: generation stops on a non-existent path), and
#     CUDA::cuda_driver has no location (ninja: 'CUDA::cuda_driver-NOTFOUND'): libcuda or its stub.
macro(polyhedron_kokkos_before_find)
  if(NOT TARGET CUDA::cudart_static_deps)
    add_library(CUDA::cudart_static_deps INTERFACE IMPORTED)
  endif()
endmacro()

function(polyhedron_kokkos_after_find)
  foreach(_t Kokkos::kokkos Kokkos::kokkoscore Kokkos::kokkoscontainers Kokkos::kokkosalgorithms CUDA::cudart
          CUDA::cuda_driver)
    if(TARGET ${_t})
      get_target_property(_inc ${_t} INTERFACE_INCLUDE_DIRECTORIES)
      if(_inc)
        string(REGEX REPLACE "[\r\n]+" ";" _inc "${_inc}")
        list(TRANSFORM _inc STRIP)
        list(FILTER _inc EXCLUDE REGEX "^$")
        set_target_properties(${_t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_inc}")
      endif()
    endif()
  endforeach()
  if(TARGET CUDA::cuda_driver)
    get_target_property(_loc CUDA::cuda_driver IMPORTED_LOCATION)
    if(NOT _loc)
      find_library(POLYHEDRON_LIBCUDA cuda HINTS /usr/local/cuda/lib64/stubs
                   /usr/local/cuda/targets/x86_64-linux/lib/stubs /usr/lib/x86_64-linux-gnu /usr/local/cuda/lib64)
      set_target_properties(CUDA::cuda_driver PROPERTIES IMPORTED_LOCATION "${POLYHEDRON_LIBCUDA}"
                            IMPORTED_LOCATION_RELEASE "${POLYHEDRON_LIBCUDA}")
    endif()
  endif()
endfunction()
