# spsph::kernels — Kokkos parallel loops: neighbour binning, neighbour lists, interpolation, pair sums.
add_library(spsph_kernels INTERFACE)
add_library(spsph::kernels ALIAS spsph_kernels)
set_target_properties(spsph_kernels PROPERTIES EXPORT_NAME kernels)
target_include_directories(spsph_kernels INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(spsph_kernels INTERFACE spsph::core)
install(TARGETS spsph_kernels EXPORT spsphTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
