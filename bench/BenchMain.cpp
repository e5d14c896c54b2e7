// Google Benchmark entry point with Kokkos initialised around the run; the build's configuration
// is recorded in the benchmark context (shown in the header and in --benchmark_format=json).
#include <spsph/core/BuildInfo.hpp>

#include <benchmark/benchmark.h>

#include <Kokkos_Core.hpp>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[]) {
  setenv("OMP_PROC_BIND", "false", /*overwrite=*/0);  // else Kokkos warns on stdout
  Kokkos::ScopeGuard kokkos(argc, argv);
  const auto info = spsph::build_info();
  benchmark::AddCustomContext("spsph_version", info.spsph_version);
  benchmark::AddCustomContext("spsph_build_type", info.build_type);
  benchmark::AddCustomContext("spsph_cpu_target", info.cpu_target);
  benchmark::AddCustomContext("spsph_simd_lanes", std::to_string(info.simd_lanes));
  benchmark::AddCustomContext("kokkos_version", info.kokkos_version);
  benchmark::AddCustomContext("backend", info.default_backend);
  benchmark::AddCustomContext("concurrency", std::to_string(spsph::default_concurrency()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
