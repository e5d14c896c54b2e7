# `spsph run --timers`: after the run a table of the stepping loop's kernels (Standard SPH's fused
# rate loop among them) with their share of the wall time, which adds up to at most 100 %.
#   cmake -DSPSPH=<exe> -DOUT=<dir> -P check_timers.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_PROC_BIND=false ${SPSPH} run slope_elastic_std --out ${OUT}
                        --max-steps 20 --quiet --timers
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "spsph run --timers failed (${rc}): ${out}${err}")
endif()
foreach(expected "kernel timers: " " over 20 steps" "spsph::standard_sph_rates" "(outside any kernel")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "spsph run --timers: the report lacks '${expected}':\n${out}")
  endif()
endforeach()
# The shares of the table's rows (kernels, the rest, outside any kernel) add up to about 100 %.
string(REGEX MATCHALL "\n +[0-9]+\\.[0-9][0-9] " shares "${out}")
set(total 0)
foreach(share ${shares})
  string(STRIP "${share}" share)
  string(REPLACE "." "" hundredths "${share}")
  math(EXPR total "${total} + ${hundredths}")
endforeach()
if(total LESS 9800 OR total GREATER 10200)
  message(FATAL_ERROR "spsph run --timers: the shares add up to ${total}/100 %, not 100 %:\n${out}")
endif()
