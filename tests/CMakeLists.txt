find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per Test*.cpp (Cabana style): each builds on its own, e.g.
#   cmake --build build/openmp --target TestNeighbourList && ./build/openmp/tests/TestNeighbourList
add_library(spsph_test_main STATIC TestMain.cpp)
target_link_libraries(spsph_test_main PUBLIC Kokkos::kokkos GTest::gtest)
set(spsph_whole_case_tests TestBundledCases TestCollapseCases TestStressParticleSlopes)
file(GLOB spsph_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Test*.cpp)
list(REMOVE_ITEM spsph_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/TestMain.cpp)
foreach(source ${spsph_test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE spsph::solver spsph::io spsph::kernels spsph_test_main spsph_compile_options)
  target_compile_definitions(${name} PRIVATE SPSPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             SPSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # PRE_TEST: listing the tests runs the binary, which a CUDA build cannot do without a GPU.
  # Whole-case runs (bundled cases, slopes, collapses; seconds to minutes each) are `case`,
  # everything else `unit`: `ctest -L unit` is the fast loop. ci/test.sh leaves `case` out unless
  # asked (--with-cases): the whole-case runs take longer than CI's time limit allows.
  # Whole-case tests get 30 min each (a collapse test runs three 2.5 s collapses: 3-5 min on a
  # quiet 2-core machine, over 10 min on a loaded one), not ci/test.sh's default of 10.
  if(name IN_LIST spsph_whole_case_tests)
    set(label case)
    set(timeout 1800)
  else()
    set(label unit)
    set(timeout 600)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endforeach()
# TestParticleRender reads the PNG files back with cairo's own reader.
find_package(PkgConfig REQUIRED)
pkg_check_modules(spsph_test_cairo REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(TestParticleRender PRIVATE PkgConfig::spsph_test_cairo)

add_executable(spsph-determinism-probe determinism_probe.cpp)
target_link_libraries(spsph-determinism-probe PRIVATE spsph::kernels spsph_compile_options)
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
# The CPU the build's own code was compiled for (SPSPH_CPU_ARCH, cmake/CpuArch.cmake).
if(SPSPH_CPU_ARCH STREQUAL "")
  set(spsph_cpu_target_regex "compiled for +portable\n")
else()
  string(REGEX REPLACE "([][+.*?()^$|\\])" "\\\\\\1" spsph_cpu_arch_regex "${SPSPH_CPU_ARCH}")
  set(spsph_cpu_target_regex "compiled for +-march=${spsph_cpu_arch_regex}\n")
endif()
add_test(NAME app.info_cpu_target COMMAND spsph info)
set_tests_properties(app.info_cpu_target PROPERTIES PASS_REGULAR_EXPRESSION "${spsph_cpu_target_regex}" LABELS app)
add_test(NAME app.unknown_subcommand_fails COMMAND spsph frobnicate)
set_tests_properties(app.unknown_subcommand_fails PROPERTIES WILL_FAIL TRUE LABELS app)
# --help is spsph's (Kokkos' under --kokkos-help), unknown subcommands are named, --threads N, the
# OpenMP wait policy (check_command_line.cmake).
set(spsph_openmp OFF)
if(SPSPH_BACKEND STREQUAL "OpenMP")
  set(spsph_openmp ON)
endif()
foreach(mode help unknown threads)
  add_test(NAME app.command_line.${mode}
           COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DMODE=${mode} -DOPENMP=${spsph_openmp}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/command_line_out -P ${CMAKE_CURRENT_SOURCE_DIR}/check_command_line.cmake)
  set_tests_properties(app.command_line.${mode} PROPERTIES LABELS app)
endforeach()
if(spsph_openmp)
  add_test(NAME app.command_line.wait_policy
           COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DMODE=wait_policy
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_command_line.cmake)
  set_tests_properties(app.command_line.wait_policy PROPERTIES LABELS app)
endif()
add_test(NAME app.no_subcommand_fails COMMAND spsph)
set_tests_properties(app.no_subcommand_fails PROPERTIES WILL_FAIL TRUE LABELS app)

# Bad case files: exit code 2, a message naming the key, nothing written.
foreach(bad unknown_key:material.youngs_modulus missing_dx:dx zero_dx:dx negative_young_modulus:material.young_modulus
            poisson_ratio_half:material.poisson_ratio huge_h_over_dx:method.h_over_dx zero_end_time:time.end_time
            unstable_dt:time.dt syntax_error:syntax_error.toml:2 plastic_model_1d:material.model
            end_time_huge:time.end_time gravity_huge:gravity.acceleration probe_far:probe[0].point
            block_huge:block[0].count deep_nesting:deep_nesting.toml:45 wall_far:wall[0].points[2]
            coupling_missing_phase:coupling.water solid_fraction_one:coupling.solid_fraction
            solid_fraction_zero:coupling.solid_fraction
            water_phase_soil_material:material.model drag_without_reynolds:coupling.particle_reynolds
            probe_unknown_phase:probe[0].phase drag_start_negative:coupling.drag_start_time
            flow_window_reversed:output.flow_window top_surface_backwards:block[0].top_surface
            annulus_inverted:block[0].annulus.outer_radius softening_unstable:material.residual_yield_stress
            residual_above_yield:material.residual_yield_stress
            velocity_until_without_velocity:boundary[0].fixed_velocity_until
            initial_stress_with_ramp:initial_stress initial_stress_no_k0:initial_stress.k0)
  string(REPLACE ":" ";" parts "${bad}")
  list(GET parts 0 name)
  list(SUBLIST parts 1 -1 key_parts)
  string(REPLACE ";" ":" key "${key_parts}")
  add_test(NAME app.bad_case.${name}
           COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_cases/${name}.toml
                   -DKEY=${key} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bad_case_out/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_case.cmake)
  set_tests_properties(app.bad_case.${name} PROPERTIES LABELS app)
endforeach()
add_test(NAME app.unknown_case_name_fails COMMAND spsph run no_such_case --out ${CMAKE_CURRENT_BINARY_DIR}/no_such)
set_tests_properties(app.unknown_case_name_fails PROPERTIES WILL_FAIL TRUE LABELS app)
add_test(NAME app.cases_lists_bundled COMMAND spsph cases)
set_tests_properties(app.cases_lists_bundled PROPERTIES PASS_REGULAR_EXPRESSION "slope_viscoplastic_std" LABELS app)
add_test(NAME app.validate_bundled COMMAND spsph validate slope_elastic_std)
set_tests_properties(app.validate_bundled PROPERTIES PASS_REGULAR_EXPRESSION "ok \\(2D, 441 nodes" LABELS app)
# The benchmark cases (bench/cases/) stay valid: bench/pysph_rings.sh runs rings_pysph.toml.
add_test(NAME app.validate_bench_rings COMMAND spsph validate ${PROJECT_SOURCE_DIR}/bench/cases/rings_pysph.toml)
set_tests_properties(app.validate_bench_rings PROPERTIES PASS_REGULAR_EXPRESSION "ok \\(2D, at most 51200 nodes \\(clipped"
                                                          LABELS app)
# A run's HDF5 file lists every field with h5ls (ParaView opens the .xmf beside it).
add_test(NAME app.run_default_case_output
         COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/default_case_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_default_run.cmake)
set_tests_properties(app.run_default_case_output PROPERTIES LABELS app)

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

# `spsph render` on a 2-step run: PNG written (signature, no .partial); bad input exits 2, names the
# problem, writes no PNG.
add_test(NAME app.render_png
         COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/render_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render.cmake)
set_tests_properties(app.render_png PROPERTIES LABELS app)
# `spsph compare`: the same run is the same (also bitwise), a 1e-6 change of E is found, frames
# only one file has differ, bad input exits 2.
add_test(NAME app.compare_outputs
         COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compare_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.cmake)
set_tests_properties(app.compare_outputs PROPERTIES LABELS app)
# `spsph run --timers`: the per-kernel table of the stepping loop, shares adding up to 100 %.
add_test(NAME app.run_timers
         COMMAND ${CMAKE_COMMAND} -DSPSPH=$<TARGET_FILE:spsph> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/timers_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_timers.cmake)
set_tests_properties(app.run_timers PROPERTIES LABELS app)
# ci/device-check.sh (the one-shot GPU check): without a GPU it says so and runs nothing; its
# --stand-in mode runs the whole logic on the OpenMP build. Skipped where a GPU is.
add_test(NAME app.device_check_without_gpu
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_device_check.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/device_check_out)
set_tests_properties(app.device_check_without_gpu PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)
# ParaView reads output.xmf: each set one block whose name holds at every time step, ExtractBlock by
# name non-empty at the last one, named stress/vector components, geometry and values as in
# output.h5. Skipped (exit 77) without pvpython/xvfb-run (ci/bootstrap.sh --with-paraview).
add_test(NAME app.paraview_reads_xdmf
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_paraview.sh $<TARGET_FILE:spsph>
                 ${CMAKE_CURRENT_BINARY_DIR}/paraview_out)
set_tests_properties(app.paraview_reads_xdmf PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)
# tools/plot_run.py draws a short run's plots (valid, non-trivial PNGs) and refuses what is no run
# output. Skipped (exit 77) where Python lacks matplotlib/h5py/numpy. Debian's python3 first:
# another python3 on PATH (pyenv, venv) may lack the Debian modules.
find_program(SPSPH_PYTHON3 NAMES python3 HINTS /usr/bin)
set(spsph_python3 python3)  # none found: the test finds none either, and is skipped
if(SPSPH_PYTHON3)
  set(spsph_python3 ${SPSPH_PYTHON3})
endif()
add_test(NAME app.plot_run_draws_pngs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plots/check_plot_run.sh ${spsph_python3} $<TARGET_FILE:spsph>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_run_out)
set_tests_properties(app.plot_run_draws_pngs PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)
# tools/shear_bands.py (the validation report's band fit) recovers known bands of synthetic fields.
add_test(NAME tools.shear_band_fit COMMAND ${spsph_python3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_shear_bands.py)
set_tests_properties(tools.shear_band_fit PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60)
# tools/mutant_set.py (the mutants of tools/mutants.py) still applies to the code: each mutant's
# text occurs once in its file. Checks the texts only; the mutants themselves take hours to run.
add_test(NAME tools.mutant_set_applies COMMAND ${spsph_python3} ${PROJECT_SOURCE_DIR}/tools/mutants.py --verify)
set_tests_properties(tools.mutant_set_applies PROPERTIES LABELS unit TIMEOUT 60)
add_test(NAME app.render_missing_file_fails COMMAND spsph render ${CMAKE_CURRENT_BINARY_DIR}/no_such.h5)
set_tests_properties(app.render_missing_file_fails PROPERTIES PASS_REGULAR_EXPRESSION "no such file" LABELS app)

# Long-run safety (tests/faults/check_run_faults.sh): restarts bitwise equal to unbroken runs for
# Standard SPH, inside SP2 and outside IIB (moving, with walls), a two-phase soil + water case,
# SIGINT/SIGTERM, blow-up, busy and
# used output directories, a full disk, bad checkpoints.
foreach(scenario restart_standard_sph restart_inside_sp2 restart_outside_iib restart_two_phase sigint sigterm diverged busy_directory
                 used_directory disk_full bad_checkpoint thread_counts)
  add_test(NAME app.faults.${scenario}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults/check_run_faults.sh $<TARGET_FILE:spsph>
                   ${CMAKE_CURRENT_BINARY_DIR}/faults/${scenario} ${scenario})
  set_tests_properties(app.faults.${scenario} PROPERTIES LABELS app TIMEOUT 300)
endforeach()

add_subdirectory(fuzz)

# Golden regression runs (tests/golden/golden_runs.txt): every bundled case and some variants for a
# fixed number of steps must reproduce the recorded digests bitwise (probes, flow metrics, summary,
# every dataset of the last frame). Needs h5dump/h5ls (hdf5-tools, installed by ci/bootstrap.sh).
find_program(SPSPH_H5DUMP h5dump)
if(SPSPH_H5DUMP AND NOT SPSPH_BACKEND STREQUAL "Cuda")
  add_test(NAME regression.golden_runs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/check_golden.sh $<TARGET_FILE:spsph>
                   ${CMAKE_CURRENT_BINARY_DIR}/golden_runs)
  set_tests_properties(regression.golden_runs PROPERTIES LABELS "regression;golden" TIMEOUT 1500)
endif()

# The water phase (thesis Chapter 8) on whole cases: still water stays hydrostatic, and the water
# column's surge front and height against Martin & Moyce's (1952) experiment (tests/water/).
# The validation report's assertions (tools/validate_all.py, coarse mode: docs/validation.md's
# studies against their outside references; about 50 min on 2 cores). Label `validation`, left out of
# ci/test.sh by default like `case` (--with-cases runs both). Writes the report into the build tree.
add_test(NAME validation.coarse
         COMMAND ${spsph_python3} ${PROJECT_SOURCE_DIR}/tools/validate_all.py --check --build ${PROJECT_BINARY_DIR}
                 --doc ${CMAKE_CURRENT_BINARY_DIR}/validation/validation.md
                 --work ${CMAKE_CURRENT_BINARY_DIR}/validation-work)
set_tests_properties(validation.coarse PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 5400)
add_test(NAME water.hydrostatic_tank
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/run_case_check.sh $<TARGET_FILE:spsph>
                 ${PROJECT_SOURCE_DIR}/cases/water_tank_hydrostatic.toml ${CMAKE_CURRENT_BINARY_DIR}/water_tank_out
                 ${CMAKE_CURRENT_SOURCE_DIR}/water/check_hydrostatic.py)
set_tests_properties(water.hydrostatic_tank PROPERTIES LABELS "case;water" SKIP_RETURN_CODE 77 TIMEOUT 900)
add_test(NAME water.column_vs_martin_moyce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/run_case_check.sh $<TARGET_FILE:spsph>
                 ${PROJECT_SOURCE_DIR}/cases/water_column_coarse.toml ${CMAKE_CURRENT_BINARY_DIR}/water_column_out
                 ${CMAKE_CURRENT_SOURCE_DIR}/water/check_water_column.py --dx 0.04)
set_tests_properties(water.column_vs_martin_moyce PROPERTIES LABELS "case;water" SKIP_RETURN_CODE 77 TIMEOUT 900)
# Two-phase (soil + water, Chapter 8): the submerged elastic soil against Eqs. (8.57)-(8.58). The soil
# by Stress-Particle SPH (outside IIB) at the thesis's dx = 0.2 m (p_w, and both profiles' slopes
# within 3 %); by Standard SPH on the coarse CI version (p_w asserted, sigma'_yy reported: the
# thesis finds it non-smooth, and it misses the slope by 4-7 %).
add_test(NAME water.submerged_soil
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/run_case_check.sh $<TARGET_FILE:spsph>
                 ${PROJECT_SOURCE_DIR}/cases/submerged_soil.toml ${CMAKE_CURRENT_BINARY_DIR}/submerged_soil_out
                 ${CMAKE_CURRENT_SOURCE_DIR}/water/check_submerged_soil.py --dx 0.2)
add_test(NAME water.submerged_soil_coarse_std
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/run_case_check.sh $<TARGET_FILE:spsph>
                 ${PROJECT_SOURCE_DIR}/cases/submerged_soil_coarse_std.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/submerged_soil_coarse_std_out
                 ${CMAKE_CURRENT_SOURCE_DIR}/water/check_submerged_soil.py --dx 0.5 --report-sigma-only)
set_tests_properties(water.submerged_soil water.submerged_soil_coarse_std PROPERTIES LABELS "case;water"
                     SKIP_RETURN_CODE 77 TIMEOUT 1200)
# A removable wall (the debris flow's lock gate): water held behind it, released when it goes.
add_test(NAME water.gate_holds_then_releases
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/check_gate.sh $<TARGET_FILE:spsph>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/water/water_column_gate.toml ${CMAKE_CURRENT_BINARY_DIR}/water_gate_out)
set_tests_properties(water.gate_holds_then_releases PROPERTIES LABELS "case;water" TIMEOUT 600)
# The debris flow on the 31 degree flume (thesis Section 8.5.3), coarse: settled behind the gate
# (hydrostatic p_w under the tilted gravity, at rest), then released (walls hold, no soil node
# faster than free fall); variant (b) restarted from its settled checkpoint with both drag laws;
# each soil method on its own.
add_test(NAME water.debris_flow_coarse
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/check_debris_flow.sh $<TARGET_FILE:spsph> ${PROJECT_SOURCE_DIR}/cases
                 ${CMAKE_CURRENT_BINARY_DIR}/debris_flow_out std)
add_test(NAME water.debris_flow_coarse_sp
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/water/check_debris_flow.sh $<TARGET_FILE:spsph> ${PROJECT_SOURCE_DIR}/cases
                 ${CMAKE_CURRENT_BINARY_DIR}/debris_flow_sp_out sp)
set_tests_properties(water.debris_flow_coarse water.debris_flow_coarse_sp PROPERTIES LABELS "case;water"
                     SKIP_RETURN_CODE 77 TIMEOUT 2400)
