find_package(benchmark REQUIRED)
add_executable(spsph-bench NeighbourBench.cpp StepBench.cpp StressParticleBench.cpp TwoPhaseBench.cpp BenchMain.cpp)
target_link_libraries(spsph-bench PRIVATE spsph::solver benchmark::benchmark spsph_compile_options)
# The reference pair loops of tests/reference/ (BM_DensityAndGradient times the unfused velocity gradient).
target_include_directories(spsph-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
