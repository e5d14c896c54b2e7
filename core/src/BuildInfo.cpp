#include <spsph/core/BuildInfo.hpp>
#include <spsph/core/LaneSimd.hpp>
#include <spsph/core/Types.hpp>

#include <hdf5.h>
#include <Eigen/Core>

#include <string>

#ifndef SPSPH_VERSION
#define SPSPH_VERSION "unknown"
#endif
#ifndef SPSPH_BUILD_TYPE
#define SPSPH_BUILD_TYPE "unknown"
#endif
#ifndef SPSPH_CPU_TARGET
#define SPSPH_CPU_TARGET "unknown"
#endif

namespace spsph {

namespace {
std::string compiler_string() {
#if defined(__NVCC__)
  return "nvcc " + std::to_string(__CUDACC_VER_MAJOR__) + "." + std::to_string(__CUDACC_VER_MINOR__) + " (host " +
         __VERSION__ + ")";
#elif defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("g++ ") + __VERSION__;
#else
  return "unknown";
#endif
}
}  // namespace

BuildInfo build_info() {
  BuildInfo info;
  info.spsph_version = SPSPH_VERSION;
  info.build_type = SPSPH_BUILD_TYPE;
  info.compiler = compiler_string();
  info.cpu_target = SPSPH_CPU_TARGET;
#if SPSPH_LANE_SIMD
  info.simd_lanes = simd::lanes;
#endif
  const int kv = KOKKOS_VERSION;
  info.kokkos_version =
      std::to_string(kv / 10000) + "." + std::to_string(kv / 100 % 100) + "." + std::to_string(kv % 100);
#if defined(KOKKOS_ENABLE_SERIAL)
  info.kokkos_backends.push_back("Serial");
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
  info.kokkos_backends.push_back("OpenMP");
#endif
#if defined(KOKKOS_ENABLE_THREADS)
  info.kokkos_backends.push_back("Threads");
#endif
#if defined(KOKKOS_ENABLE_CUDA)
  info.kokkos_backends.push_back("Cuda");
#endif
#if defined(KOKKOS_ENABLE_HIP)
  info.kokkos_backends.push_back("HIP");
#endif
  info.default_backend = DefaultExecSpace::name();
  info.eigen_version = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                       std::to_string(EIGEN_MINOR_VERSION);
  unsigned major = 0, minor = 0, release = 0;
  H5get_libversion(&major, &minor, &release);
  info.hdf5_version = std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
  return info;
}

int default_concurrency() { return static_cast<int>(DefaultExecSpace().concurrency()); }

}  // namespace spsph
