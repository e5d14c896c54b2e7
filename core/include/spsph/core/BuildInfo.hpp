#pragma once
// What this build of spsph is: versions of spsph and its dependencies, enabled Kokkos backends,
// build type. Printed by `spsph info` and recorded with every benchmark.

#include <string>
#include <vector>

namespace spsph {

struct BuildInfo {
  std::string spsph_version;
  std::string build_type;
  std::string compiler;
  std::string cpu_target;  // SPSPH_CPU_ARCH: "-march=..." or portable (cmake/CpuArch.cmake)
  int simd_lanes = 1;      // targets the host stage loop advances at once (core/LaneSimd.hpp): 8 or 1
  std::string kokkos_version;
  std::vector<std::string> kokkos_backends;  // enabled in the Kokkos install
  std::string default_backend;               // the one spsph runs on (SPSPH_BACKEND)
  std::string eigen_version;
  std::string hdf5_version;
};

BuildInfo build_info();

/// Number of threads / concurrency of spsph's default execution space (Kokkos must be initialised).
int default_concurrency();

}  // namespace spsph
