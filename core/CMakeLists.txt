# spsph::core — particle data, smoothing kernels, lattices, material models (header-only templates)
# plus the small compiled build-information unit.
add_library(spsph_core STATIC src/BuildInfo.cpp src/ParallelSettings.cpp)
add_library(spsph::core ALIAS spsph_core)
set_target_properties(spsph_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(spsph_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(spsph_core PUBLIC Kokkos::kokkos Eigen3::Eigen HDF5::HDF5 PRIVATE $<BUILD_INTERFACE:spsph_compile_options>)
string(TOUPPER "${SPSPH_BACKEND}" _backend)
target_compile_definitions(spsph_core PUBLIC SPSPH_BACKEND_${_backend}
                                      PRIVATE SPSPH_VERSION="${PROJECT_VERSION}" SPSPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                                              SPSPH_CPU_TARGET="${SPSPH_CPU_TARGET}")
install(TARGETS spsph_core EXPORT spsphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
