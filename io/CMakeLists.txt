# spsph::io — case files (TOML), output (HDF5 + XDMF, probes CSV, summary JSON), pictures (PNG).
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(spsph_cairo REQUIRED IMPORTED_TARGET cairo)
file(GLOB spsph_io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(spsph_io STATIC ${spsph_io_sources})
add_library(spsph::io ALIAS spsph_io)
set_target_properties(spsph_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_include_directories(spsph_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Plain host C++ (no Kokkos): in a CUDA build nvcc_wrapper hands these files straight to the host
# compiler, which also keeps toml++'s templates away from nvcc (which cannot parse them).
# core's StressLayout.hpp (plain C++) names the stored stress components; only its include path,
# not the Kokkos-linked core target.
target_include_directories(spsph_io PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>)
# cairo and nlohmann-json stay out of the public headers. A static library's private link
# dependencies still reach its consumers' link lines, so spsphConfig.cmake finds cairo again;
# nlohmann-json is header-only and needed at build time only.
target_link_libraries(spsph_io PUBLIC HDF5::HDF5 PRIVATE tomlplusplus::tomlplusplus PkgConfig::spsph_cairo
                                                         $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                                                         $<BUILD_INTERFACE:spsph_compile_options>)
if(Kokkos_ENABLE_CUDA)
  target_compile_options(spsph_io PRIVATE --host-only)
endif()
install(TARGETS spsph_io EXPORT spsphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
