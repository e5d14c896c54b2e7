// Configure-time probe (cmake/KokkosViewProbe.cmake): a default-constructed View must be empty and
// take an assignment. GCC 12.2 miscompiles the default constructor of Kokkos develop's (4.6.99) mdspan-
// based View (its [[no_unique_address]] members): the tracker comes out zeroed instead of "untracked", and
// the first assignment into it decrements a null allocation record (segfault).
#include <Kokkos_Core.hpp>

int main(int argc, char* argv[]) {
  Kokkos::ScopeGuard guard(argc, argv);
  Kokkos::View<double*, Kokkos::HostSpace> a("a", 4);
  Kokkos::View<double*, Kokkos::HostSpace> b;  // default-initialised, as struct members are
  if (b.use_count() != 0 || b.data() != nullptr) return 1;
  b = a;  // the miscompiled build crashes here
  return b.use_count() == 2 && b.extent(0) == 4 ? 0 : 1;
}
