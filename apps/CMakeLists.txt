find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# cases/*.toml compiled in (regenerated whenever a case file changes).
file(GLOB spsph_case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
set(spsph_bundled_cases_cpp ${CMAKE_CURRENT_BINARY_DIR}/BundledCases.cpp)
add_custom_command(
  OUTPUT ${spsph_bundled_cases_cpp}
  COMMAND ${CMAKE_COMMAND} -DCASES_DIR=${PROJECT_SOURCE_DIR}/cases -DOUTPUT=${spsph_bundled_cases_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedCases.cmake
  DEPENDS ${spsph_case_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedCases.cmake
  COMMENT "Embedding bundled cases")

add_executable(spsph spsph/main.cpp spsph/CommandLine.cpp spsph/InfoCommand.cpp spsph/CaseCommands.cpp spsph/RenderCommand.cpp
                     spsph/CompareCommand.cpp
                     ${spsph_bundled_cases_cpp})
target_include_directories(spsph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/spsph)
target_link_libraries(spsph PRIVATE spsph::solver CLI11::CLI11 nlohmann_json::nlohmann_json spsph_compile_options)
install(TARGETS spsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
