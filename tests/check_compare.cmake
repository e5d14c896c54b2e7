# `spsph compare` on two runs of a bundled case: a run against itself and against a rerun is the
# same (exit 0, also at rtol 0: runs are deterministic); a 1e-6 change of Young's modulus is
# found at the default tolerance (exit 1, naming the datasets) and passes a loose one; a run with
# fewer frames differs structurally; bad input exits 2 and names the problem.
#   cmake -DSPSPH=<exe> -DOUT=<dir> -P check_compare.cmake
file(REMOVE_RECURSE ${OUT})
function(run_case dir)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_PROC_BIND=false ${SPSPH} run slope_elastic_std --out ${OUT}/${dir}
                          --max-steps 40 --quiet ${ARGN}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "spsph run ${dir} failed (${rc}): ${err}")
  endif()
endfunction()
run_case(a --set time.output_interval=0.01)
run_case(rerun --set time.output_interval=0.01)
run_case(stiffer --set time.output_interval=0.01 --set material.young_modulus=80000080)
run_case(fewer --set time.output_interval=0.02)

# "arguments|expected exit code|text the output must contain"
set(checks
    "a/output.h5 a/output.h5|0|same: "
    "a/output.h5 rerun/output.h5 --rtol 0|0|0 past the tolerance"
    "a/output.h5 stiffer/output.h5|1|DIFFERENT"
    "a/output.h5 stiffer/output.h5|1|nodes/stress"
    "a/output.h5 stiffer/output.h5 --rtol 1e-3|0|same: "
    "a/output.h5 fewer/output.h5|1|only in"
    "a/output.h5 no_such.h5|2|no such file"
    "a/output.h5 a|2|is a directory"
    "a/output.h5 a/summary.json|2|not an HDF5 file"
    "a/output.h5 a/output.h5 --rtol -1|2|--rtol")
foreach(check ${checks})
  string(REPLACE "|" ";" parts "${check}")
  list(GET parts 0 arguments)
  list(GET parts 1 expected_rc)
  list(GET parts 2 expected)
  separate_arguments(arguments)
  execute_process(COMMAND ${SPSPH} compare ${arguments} WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "spsph compare ${arguments}: exit ${rc}, expected ${expected_rc}:\n${out}${err}")
  endif()
  string(FIND "${out}${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "spsph compare ${arguments}: the output lacks '${expected}':\n${out}${err}")
  endif()
endforeach()
