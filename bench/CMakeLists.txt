find_package(benchmark REQUIRED)
add_executable(spsph-bench NeighbourBench.cpp StepBench.cpp StressParticleBench.cpp BenchMain.cpp)
target_link_libraries(spsph-bench PRIVATE spsph::solver benchmark::benchmark spsph_warnings)
