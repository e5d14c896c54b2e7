# The fuzz test: a few thousand mutants of the bundled cases to `spsph validate`, a few hundred
# valid ones (and bad command-line options) to a 2-step `spsph run` (FuzzCases.cpp). About two
# minutes on 2 cores; ctest label `fuzz`. Not in CUDA builds (every spsph process would need the GPU).
add_executable(spsph-fuzz-cases FuzzCases.cpp CaseMutator.cpp ChildProcess.cpp)
target_link_libraries(spsph-fuzz-cases PRIVATE spsph_compile_options)
if(NOT SPSPH_BACKEND STREQUAL "Cuda")
  add_test(NAME fuzz.bundled_case_mutants
           COMMAND spsph-fuzz-cases --spsph $<TARGET_FILE:spsph> --cases ${PROJECT_SOURCE_DIR}/cases
                   --work ${CMAKE_CURRENT_BINARY_DIR}/mutants --mutants 3000 --runs 300 --seed 12 --jobs 2)
  set_tests_properties(fuzz.bundled_case_mutants PROPERTIES LABELS fuzz TIMEOUT 900)
endif()
