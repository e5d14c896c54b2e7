#pragma once
// What a Standard SPH stage loop reads of each neighbour j, packed once per stage into one row per
// node: m_j, V_j = m_j / rho_j, rho_j, u_j and the stress term t_j (in 2D eight doubles, one
// 64-byte cache line). A pair then gathers one row instead of four Views (velocity, mass, density,
// stress: five cache lines), and the divisions of the symmetric form (4.37), m_j / rho_i^2 and
// m_j / rho_j^2 per pair, become one per node:
//
//   t_j = sigma_j / rho_j^2   (symmetric form, Eq. (4.37):  sum_j m_j (t_i + t_j) . grad W_ij)
//   t_j = sigma_j             (CSPM difference form:        (1/rho_i) sum_j V_j (t_j - t_i) . grad~W_ij)
//
// Only the in-plane (Dim x Dim) stress block enters the momentum balance (load_stress_matrix).
// With the artificial stress on, each row also carries the node's R (Eqs. (4.84)-(4.90)), so that
// its pair term (Eq. (4.82)) is summed in the same pass from the row already gathered.

#include <spsph/core/ArtificialStress.hpp>
#include <spsph/core/StressLayout.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/MomentumRate.hpp>
#include <spsph/kernels/ParticleViews.hpp>

#include <stdexcept>
#include <string>

namespace spsph {

template <int Dim, class MemorySpace>
struct StandardSphSources {
  static constexpr int stress_count = Dim * (Dim + 1) / 2;  // in-plane symmetric components
  // Columns of a row; the stress term's components are xx (, yy, xy) (, zz, xy, yz, xz in 3D).
  // With the artificial stress on, R follows in the same order (`artificial_stress` .. `width`).
  enum : int {
    mass = 0,
    volume = 1,
    density = 2,
    velocity = 3,
    stress = 3 + Dim,
    artificial_stress = 3 + Dim + stress_count,
    base_width = artificial_stress,
    width_with_artificial_stress = artificial_stress + stress_count
  };
  Kokkos::View<Real**, Kokkos::LayoutRight, MemorySpace> rows;
  bool difference_form = false;        // t_j = sigma_j (CSPM); else sigma_j / rho_j^2
  bool has_artificial_stress = false;  // R_j in the row (Eqs. (4.84)-(4.90))

  std::size_t size() const { return rows.extent(0); }
};

/// The (row, a, b) entry index of the packed symmetric Dim x Dim stress term.
template <int Dim>
KOKKOS_INLINE_FUNCTION constexpr int packed_stress_index(int a, int b) {
  if (a == b) return a;
  if constexpr (Dim == 2) return 2;
  const int lo = a < b ? a : b, hi = a < b ? b : a;  // 3D: xy = 3, yz = 4, xz = 5
  return lo == 0 ? (hi == 1 ? 3 : 5) : 4;
}

/// Packs `nodes` (stage velocity, mass, density) and their stage `stress` into `sources`, allocating
/// it on first use or when the node count or row width changed. `difference_form`: CSPM's
/// t = sigma. `artificial_stress_epsilon` > 0 (1D/2D): also R of each node from its stage stress
/// and density (core/ArtificialStress.hpp), for the artificial stress term of the stage loop.
template <class ExecSpace, int Dim, class MemorySpace, class StressView>
void pack_standard_sph_sources(const ExecSpace& exec, const MovingParticles<Dim, MemorySpace>& nodes,
                               const StressView& stress, bool difference_form, Real artificial_stress_epsilon,
                               StandardSphSources<Dim, MemorySpace>& sources) {
  using S = StandardSphSources<Dim, MemorySpace>;
  const bool with_r = artificial_stress_epsilon > 0;
  if (with_r && Dim > 2) throw std::invalid_argument("pack_standard_sph_sources: the artificial stress is 1D/2D only");
  const std::size_t n = nodes.mass.extent(0);
  const std::size_t width = with_r ? S::width_with_artificial_stress : S::base_width;
  if (sources.rows.extent(0) != n || sources.rows.extent(1) != width)
    sources.rows = decltype(sources.rows)(
        Kokkos::view_alloc(std::string("spsph::StandardSphSources"), Kokkos::WithoutInitializing), n, width);
  sources.difference_form = difference_form;
  sources.has_artificial_stress = with_r;
  const auto rows = sources.rows;
  const auto velocity = nodes.velocity;
  const auto mass = nodes.mass;
  const auto density = nodes.density;
  Kokkos::parallel_for(
      "spsph::pack_standard_sph_sources", Kokkos::RangePolicy<ExecSpace>(exec, 0, n), KOKKOS_LAMBDA(const int j) {
        // Named before the `if constexpr` below: nvcc refuses a first capture inside one.
        const bool pack_r = with_r;
        const Real epsilon = artificial_stress_epsilon;
        const Real m = mass(j), rho = density(j);
        rows(j, S::mass) = m;
        rows(j, S::volume) = m / rho;
        rows(j, S::density) = rho;
        for (int d = 0; d < Dim; ++d) rows(j, S::velocity + d) = velocity(j, d);
        Real s[Dim][Dim];
        load_stress_matrix<Dim>(stress, j, s);
        const Real scale = difference_form ? Real(1) : 1 / (rho * rho);
        for (int a = 0; a < Dim; ++a)
          for (int b = a; b < Dim; ++b) rows(j, S::stress + packed_stress_index<Dim>(a, b)) = s[a][b] * scale;
        if constexpr (Dim <= 2) {
          if (pack_r) {
            Real r[Dim][Dim];
            artificial_stress<Dim>(s, rho, epsilon, r);
            for (int a = 0; a < Dim; ++a)
              for (int b = a; b < Dim; ++b) rows(j, S::artificial_stress + packed_stress_index<Dim>(a, b)) = r[a][b];
          }
        }
        (void)pack_r, (void)epsilon;  // unused in 3D
      });
}

/// Row j's stress term as a Dim x Dim matrix.
template <int Dim, class Rows>
KOKKOS_INLINE_FUNCTION void load_packed_stress(const Rows& rows, int j, int first, Real (&t)[Dim][Dim]) {
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) t[a][b] = t[b][a] = rows(j, first + packed_stress_index<Dim>(a, b));
}

}  // namespace spsph
