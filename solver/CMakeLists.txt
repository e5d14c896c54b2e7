# spsph::solver — the phases and the simulation that integrates them (header templates) and, in
# src/, the driver that builds a simulation from a case file and writes its output.
file(GLOB spsph_solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(spsph_solver_sources)
  add_library(spsph_solver STATIC ${spsph_solver_sources})
  target_link_libraries(spsph_solver PUBLIC spsph::io spsph::kernels PRIVATE $<BUILD_INTERFACE:spsph_compile_options>)
  set(_scope PUBLIC)
  install(TARGETS spsph_solver EXPORT spsphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  add_library(spsph_solver INTERFACE)
  target_link_libraries(spsph_solver INTERFACE spsph::io spsph::kernels)
  set(_scope INTERFACE)
  install(TARGETS spsph_solver EXPORT spsphTargets)
endif()
add_library(spsph::solver ALIAS spsph_solver)
set_target_properties(spsph_solver PROPERTIES EXPORT_NAME solver)
target_include_directories(spsph_solver ${_scope} $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
