find_package(benchmark REQUIRED)
add_executable(spsph-bench NeighbourBench.cpp BenchMain.cpp)
target_link_libraries(spsph-bench PRIVATE spsph::kernels benchmark::benchmark spsph_warnings)
