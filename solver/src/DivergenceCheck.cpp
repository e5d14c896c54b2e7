// The per-step blow-up check: the first particle whose velocity is not finite or exceeds the
// phase's sound speed, or whose stress is not finite.

#include "RunOutput.hpp"

#include <cmath>
#include <sstream>

namespace spsph::setup {

namespace {

/// Index of the first particle for which `bad(i)` holds, or -1. A Min reduction: the same
/// answer for any thread count.
template <class Bad>
long first_bad_particle(const char* label, std::size_t n, const Bad& bad) {
  long first = static_cast<long>(n);
  Kokkos::parallel_reduce(
      label, Kokkos::RangePolicy<Exec>(0, n),
      KOKKOS_LAMBDA(const std::size_t i, long& f) {
        if (bad(i) && static_cast<long>(i) < f) f = static_cast<long>(i);
      },
      Kokkos::Min<long>(first));
  return first < static_cast<long>(n) ? first : -1;
}

}  // namespace

template <int Dim>
std::optional<Divergence> find_divergence(Simulation<Dim, MS>& simulation) {
  for (std::size_t p = 0; p < simulation.phase_count(); ++p) {
    auto& phase = simulation.phase_output(p);
    const auto nodes = phase.node_fields();
    const auto velocity = nodes.velocity;
    const double c = phase.sound_speed(), c2 = c * c;
    const long node = first_bad_particle(
        "spsph::find_divergence.velocity", nodes.size(), KOKKOS_LAMBDA(const std::size_t i) {
          double u2 = 0;
          for (int d = 0; d < Dim; ++d) u2 += velocity(i, d) * velocity(i, d);
          return !(u2 <= c2);  // also NaN and inf
        });
    if (node >= 0) {
      auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(velocity, node, Kokkos::ALL));
      double u2 = 0;
      for (int d = 0; d < Dim; ++d) u2 += u(d) * u(d);
      std::ostringstream what;
      what << "node " << node << " of phase " << p << " has ";
      if (std::isfinite(u2))
        what << "speed " << std::sqrt(u2) << " m/s, above the sound speed c = " << c
             << " m/s (the weakly compressible model needs |u| << c)";
      else
        what << "a non-finite velocity";
      return Divergence{static_cast<int>(p), "nodes", node, what.str()};
    }
    const auto carrier = phase.stress_carrier();
    const auto stress = carrier.stress;
    const long point = first_bad_particle(
        "spsph::find_divergence.stress", carrier.size(), KOKKOS_LAMBDA(const std::size_t i) {
          double s = 0;
          for (std::size_t k = 0; k < stress.extent(1); ++k) s += stress(i, k);
          return !(s - s == 0);  // NaN or inf (portable: no isfinite on every backend)
        });
    if (point >= 0) {
      const std::string set = phase.stress_point_fields().size() > 0 ? "stress_points" : "nodes";
      const std::string name = set == "nodes" ? "node " : "stress-point ";
      return Divergence{static_cast<int>(p), set, point,
                        name + std::to_string(point) + " of phase " + std::to_string(p) + " has a non-finite stress"};
    }
  }
  return std::nullopt;
}

template std::optional<Divergence> find_divergence<1>(Simulation<1, MS>&);
template std::optional<Divergence> find_divergence<2>(Simulation<2, MS>&);
template std::optional<Divergence> find_divergence<3>(Simulation<3, MS>&);

}  // namespace spsph::setup
