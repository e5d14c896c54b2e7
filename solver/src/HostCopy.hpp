#pragma once
// A device View copied to the host as a flat, row-major std::vector<double> (particle-major:
// x0, y0, x1, y1, ...), what the output writers and the flow metrics take.

#include <Kokkos_Core.hpp>

#include <vector>

namespace spsph::setup {

template <class View>
std::vector<double> flatten(const View& v) {
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  const std::size_t n = h.extent(0);
  const std::size_t nc = static_cast<int>(View::rank) == 1 ? 1 : h.extent(1);
  std::vector<double> out(n * nc);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < nc; ++c) {
      if constexpr (static_cast<int>(View::rank) == 1)
        out[i] = h(i);
      else
        out[i * nc + c] = h(i, c);
    }
  return out;
}

}  // namespace spsph::setup
