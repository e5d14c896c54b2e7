find_package(CLI11 REQUIRED)
add_executable(spsph spsph/main.cpp spsph/InfoCommand.cpp)
target_link_libraries(spsph PRIVATE spsph::kernels CLI11::CLI11 spsph_warnings)
install(TARGETS spsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
