// GoogleTest entry point: Kokkos is initialised once for the whole suite (all enabled backends).
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

#include <cstdlib>

int main(int argc, char* argv[]) {
  // Kokkos's OpenMP backend prints a warning on stdout when OMP_PROC_BIND is unset (and recommends
  // false for unit tests); on stdout it would be read as test names by ctest's test discovery.
  setenv("OMP_PROC_BIND", "false", /*overwrite=*/0);
  ::testing::InitGoogleTest(&argc, argv);
  Kokkos::ScopeGuard kokkos(argc, argv);
  return RUN_ALL_TESTS();
}
