# A compiler that miscompiles Kokkos's View fails at configure time with a message, instead of every
# `spsph run` crashing at set-up. Known case: GCC 12.2 with the mdspan-based View of Kokkos develop
# (4.6.99, tested): a default-constructed View's tracker is zeroed (cmake/probes/). Kokkos 3.4 - 4.6
# is not probed (4.6.01 was checked by hand), nor are CUDA builds (nvcc takes the View branch without
# the attribute, and a build machine may have no GPU) or cross builds; SPSPH_SKIP_KOKKOS_VIEW_PROBE=ON
# skips it anywhere.
option(SPSPH_SKIP_KOKKOS_VIEW_PROBE "Skip the configure-time run of cmake/probes/kokkos_view_default.cpp" OFF)
if(Kokkos_VERSION VERSION_GREATER_EQUAL 4.6.99 AND NOT SPSPH_SKIP_KOKKOS_VIEW_PROBE AND NOT Kokkos_ENABLE_CUDA
   AND NOT CMAKE_CROSSCOMPILING)
  try_run(_spsph_view_probe_run _spsph_view_probe_compiled ${CMAKE_BINARY_DIR}/kokkos_view_probe
          ${CMAKE_CURRENT_LIST_DIR}/probes/kokkos_view_default.cpp
          LINK_LIBRARIES Kokkos::kokkos CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
          COMPILE_OUTPUT_VARIABLE _spsph_view_probe_log)
  if(NOT _spsph_view_probe_compiled)
    message(FATAL_ERROR "spsph: the Kokkos View probe (cmake/probes/kokkos_view_default.cpp) does not compile "
                        "against Kokkos ${Kokkos_VERSION}:\n${_spsph_view_probe_log}")
  elseif(NOT _spsph_view_probe_run EQUAL 0)
    message(FATAL_ERROR "spsph: ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} miscompiles Kokkos "
                        "${Kokkos_VERSION}'s View: assigning to a default-constructed View fails or crashes "
                        "(probe result: ${_spsph_view_probe_run}; cmake/probes/kokkos_view_default.cpp), and "
                        "so would every spsph run. "
                        "Known for GCC 12.2 with Kokkos develop's mdspan-based View. Build Kokkos and spsph "
                        "with clang (tested: clang 14), or use Kokkos 4.6 or older.")
  endif()
  message(STATUS "spsph: Kokkos View probe passed (${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION})")
endif()
