# Runs `spsph run CASE --out OUT` on a bad case file and requires: exit code 2, an error message on
# stderr naming KEY, and no output directory left behind; and `spsph validate CASE` must refuse it
# the same way (validate runs every check run runs before it writes anything).
#   cmake -DSPSPH=<exe> -DCASE=<file> -DKEY=<key> -DOUT=<dir> -P check_bad_case.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_PROC_BIND=false ${SPSPH} run ${CASE} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${err}" "${KEY}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the message does not name '${KEY}':\n${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "output directory ${OUT} was created for a bad case")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_PROC_BIND=false ${SPSPH} validate ${CASE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE validate_err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "validate: expected exit code 2, got ${rc}\nstdout: ${out}\nstderr: ${validate_err}")
endif()
if(NOT validate_err STREQUAL err)
  message(FATAL_ERROR "validate and run report differently:\nvalidate: ${validate_err}\nrun: ${err}")
endif()
message(STATUS "${err}")
