# SPSPH_CPU_ARCH: the CPU spsph's translation units (with the header code of Kokkos, Eigen etc. they
# instantiate; not the prebuilt Kokkos, HDF5 or standard libraries) are compiled for (-march=<value>),
# for host builds (Serial, OpenMP) with GCC or Clang. Empty (the default) keeps the compiler's default target, so the
# binaries run on any x86-64 (or other) CPU of the platform: the build CI tests and the one to carry
# to another machine (ci/device-check.sh). 'native' suits a build run where it is built.
#
# -ffp-contract=off comes with it: without it GCC fuses a * b + c into FMA instructions wherever the
# CPU has them, which rounds differently, so results would depend on the CPU a binary was built for.
# With it, the build for this CPU gives bitwise the portable build's results: checked on the 32
# golden runs (tests/golden) by ci/native-check.sh, so far with GCC 12 on AMD Zen 5 (bench/README
# "Compiled for the CPU it runs on" has what it buys).
if(SPSPH_CPU_ARCH STREQUAL "")
  set(SPSPH_CPU_TARGET "portable")  # no spaces: nvcc_wrapper drops them from -D values
  return()
endif()
if(Kokkos_ENABLE_CUDA)
  message(FATAL_ERROR "SPSPH_CPU_ARCH='${SPSPH_CPU_ARCH}': only for host builds (Serial, OpenMP). A CUDA build "
                      "compiles through nvcc_wrapper, whose host code takes its CPU from Kokkos's own Kokkos_ARCH_<X> "
                      "options; leave SPSPH_CPU_ARCH empty")
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "SPSPH_CPU_ARCH='${SPSPH_CPU_ARCH}': known for GCC and Clang only (this is "
                      "${CMAKE_CXX_COMPILER_ID}); leave it empty and set the compiler's own flags in CMAKE_CXX_FLAGS")
endif()
include(CheckCXXCompilerFlag)
set(_spsph_arch_flags -march=${SPSPH_CPU_ARCH} -ffp-contract=off)
string(MAKE_C_IDENTIFIER "SPSPH_CPU_ARCH_ACCEPTED_${SPSPH_CPU_ARCH}" _spsph_arch_accepted)
check_cxx_compiler_flag(-march=${SPSPH_CPU_ARCH} ${_spsph_arch_accepted})
if(NOT ${_spsph_arch_accepted})
  message(FATAL_ERROR "SPSPH_CPU_ARCH='${SPSPH_CPU_ARCH}': ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} "
                      "does not accept -march=${SPSPH_CPU_ARCH} (e.g. native, znver4, skylake-avx512, x86-64-v3; "
                      "see the compiler's -march list)")
endif()
# A build for another CPU is allowed (a cluster's compute nodes), but say so if its code cannot run here.
if(NOT CMAKE_CROSSCOMPILING)
  try_run(_spsph_arch_run _spsph_arch_compiled ${CMAKE_BINARY_DIR}/cpu_arch_probe
          ${CMAKE_CURRENT_LIST_DIR}/probes/cpu_arch.cpp COMPILE_DEFINITIONS ${_spsph_arch_flags}
          RUN_OUTPUT_VARIABLE _spsph_arch_output)
  if(_spsph_arch_compiled AND NOT _spsph_arch_run EQUAL 0)
    message(WARNING "SPSPH_CPU_ARCH='${SPSPH_CPU_ARCH}': code compiled for it does not run on this machine "
                    "(probe: ${_spsph_arch_run}, ${_spsph_arch_output}); the binaries are for another CPU, and this build's tests "
                    "will fail here")
  endif()
endif()
target_compile_options(spsph_compile_options INTERFACE ${_spsph_arch_flags})
set(SPSPH_CPU_TARGET "-march=${SPSPH_CPU_ARCH}")
message(STATUS "spsph: own code compiled with -march=${SPSPH_CPU_ARCH} -ffp-contract=off")
