# The command line as a new user meets it (issue 12). One check per MODE:
#   help            `spsph --help` is spsph's help alone (Kokkos::initialize used to print its
#                   option list first); `spsph --kokkos-help` is Kokkos' list
#   unknown         `spsph frobnicate` names the word and the subcommands; no subcommand says so
#   threads         `--threads N` (before the subcommand or after `run`) sets the thread count that
#                   info and the run report; bad counts and unknown Kokkos options exit 2
#   wait_policy     OpenMP threads wait passively unless OMP_WAIT_POLICY says otherwise
#   cmake -DSPSPH=<exe> -DMODE=<mode> -DOUT=<scratch dir> [-DOPENMP=ON] -P check_command_line.cmake

function(spsph_expect rc_expected)
  cmake_parse_arguments(E "" "" "ARGS;ENV;OUT_HAS;OUT_LACKS;ERR_HAS" ${ARGN})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_PROC_BIND=false ${E_ENV} ${SPSPH} ${E_ARGS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(what "spsph ${E_ARGS} (env ${E_ENV})")
  if(NOT rc EQUAL rc_expected)
    message(FATAL_ERROR "${what}: expected exit ${rc_expected}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  foreach(s IN LISTS E_OUT_HAS)
    string(FIND "${out}" "${s}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: stdout lacks '${s}':\n${out}")
    endif()
  endforeach()
  foreach(s IN LISTS E_OUT_LACKS)
    string(FIND "${out}${err}" "${s}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${what}: the output shows '${s}':\n${out}${err}")
    endif()
  endforeach()
  foreach(s IN LISTS E_ERR_HAS)
    string(FIND "${err}" "${s}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: stderr lacks '${s}':\n${err}")
    endif()
  endforeach()
  if(NOT rc EQUAL 0)  # a refusal is one line: error: ...
    string(REGEX MATCH "^error: [^\n]*\n$" line "${err}")
    if(line STREQUAL "")
      message(FATAL_ERROR "${what}: not a one-line 'error: ' message:\n${err}")
    endif()
  endif()
endfunction()

if(MODE STREQUAL "help")
  spsph_expect(0 ARGS --help OUT_HAS "Usage:" "--threads" "SUBCOMMAND" "--kokkos-help"
               OUT_LACKS "Kokkos command line arguments" "--kokkos-threads=INT")
  spsph_expect(0 ARGS run --help OUT_HAS "--end-time" "--threads" OUT_LACKS "Kokkos command line arguments")
  spsph_expect(0 ARGS --kokkos-help OUT_HAS "Kokkos command line arguments" "--kokkos-threads" OUT_LACKS "Usage:")
elseif(MODE STREQUAL "unknown")
  spsph_expect(2 ARGS frobnicate ERR_HAS "'frobnicate'" "info, run, validate, cases, render")
  spsph_expect(2 ARGS --threads 2 frobnicate run ERR_HAS "'frobnicate'")
  spsph_expect(2 ERR_HAS "a subcommand is required")
  spsph_expect(2 ARGS run --frobnicate ERR_HAS "--frobnicate")
elseif(MODE STREQUAL "threads")
  if(OPENMP)
    spsph_expect(0 ARGS --threads 1 info OUT_HAS "OpenMP, 1 thread,")
    spsph_expect(0 ARGS --threads 3 info --json OUT_HAS "\"threads\": 3,")
    spsph_expect(0 ARGS run bar1d_dyka1995_std --threads 3 --max-steps 1 --out ${OUT}/threads --overwrite
                 OUT_HAS "on OpenMP, 3 threads, ")
  endif()
  spsph_expect(2 ARGS --threads 0 info ERR_HAS "--threads")
  spsph_expect(2 ARGS --threads abc info ERR_HAS "--threads")
  spsph_expect(2 ARGS info --kokkos-frobnicate=1 ERR_HAS "--kokkos-frobnicate")
  spsph_expect(2 ARGS info --kokkos-threads=abc ERR_HAS "--kokkos-threads")
  spsph_expect(2 ARGS --threads 2 info ENV KOKKOS_NUM_THREADS=1 ERR_HAS "KOKKOS_NUM_THREADS=1")
elseif(MODE STREQUAL "wait_policy")
  spsph_expect(0 ARGS info ENV --unset=OMP_WAIT_POLICY --unset=GOMP_SPINCOUNT
               OUT_HAS "passive waiting after 300 spins (spsph default)")
  spsph_expect(0 ARGS info --json ENV --unset=OMP_WAIT_POLICY GOMP_SPINCOUNT=0
               OUT_HAS "\"wait_policy\": \"passive\"" "\"spin_count\": \"0\"")
  spsph_expect(0 ARGS info --json ENV OMP_WAIT_POLICY=active
               OUT_HAS "\"wait_policy\": \"active\"" "\"wait_policy_source\": \"OMP_WAIT_POLICY\"")
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
