find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(spsph-tests
  TestMain.cpp
  TestSmoothingKernel.cpp
  TestLattice.cpp
  TestCellGrid.cpp
  TestNeighbourList.cpp
  TestShepardInterpolation.cpp
  TestPairLoops.cpp)
target_link_libraries(spsph-tests PRIVATE spsph::kernels GTest::gtest spsph_warnings)
# PRE_TEST: listing the tests needs to run the binary, which a CUDA build cannot do without a GPU.
gtest_discover_tests(spsph-tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)

add_executable(spsph-determinism-probe determinism_probe.cpp)
target_link_libraries(spsph-determinism-probe PRIVATE spsph::kernels spsph_warnings)
if(SPSPH_BACKEND STREQUAL "OpenMP")
  add_test(NAME determinism.one_vs_two_openmp_threads
           COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:spsph-determinism-probe>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_thread_counts.cmake)
  set_tests_properties(determinism.one_vs_two_openmp_threads PROPERTIES LABELS determinism)
endif()

# The app: `spsph info` names the backends; bad command lines fail with a non-zero exit.
add_test(NAME app.info COMMAND spsph info)
set_tests_properties(app.info PROPERTIES PASS_REGULAR_EXPRESSION "Kokkos backends[^\n]*${SPSPH_BACKEND}" LABELS app)
add_test(NAME app.info_json COMMAND spsph info --json)
set_tests_properties(app.info_json PROPERTIES PASS_REGULAR_EXPRESSION "\"kokkos_backends\": \\[" LABELS app)
add_test(NAME app.unknown_subcommand_fails COMMAND spsph frobnicate)
set_tests_properties(app.unknown_subcommand_fails PROPERTIES WILL_FAIL TRUE LABELS app)
add_test(NAME app.no_subcommand_fails COMMAND spsph)
set_tests_properties(app.no_subcommand_fails PROPERTIES WILL_FAIL TRUE LABELS app)

# The exported package: install into a scratch prefix, then build and run a consumer against it.
# (Not in sanitizer builds: the installed static library would need the sanitizer runtimes in the
# consumer too.)
if(NOT SPSPH_SANITIZE)
  add_test(NAME package.find_package_consumer
           COMMAND ${CMAKE_COMMAND} -DSPSPH_BUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DKokkos_DIR=${Kokkos_DIR}
                   -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(package.find_package_consumer PROPERTIES LABELS package)
endif()
