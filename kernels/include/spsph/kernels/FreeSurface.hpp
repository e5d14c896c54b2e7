#pragma once
// Free-surface detection of Marrone et al. (2010), "Fast free-surface detection and level-set
// function definition in SPH solvers", J. Comput. Phys. 229, the method the thesis cites in
// Section 4.4.1 (there via Blanc 2011, without the details, which are given here).
//
// Step 1 (renormalisation matrix). For every node i, over its material neighbours j and, optionally,
// a second source set (dummy wall nodes, so that a wall is not taken for a free surface):
//
//   B_i[a][b] = sum_j V_j (x_j - x_i)_a dW_ij/dx_i[b],   V_j = m_j / rho_j,
//
// which is the identity for a full kernel support (up to the lattice's quadrature error) and loses
// about half of itself in the direction normal to a free surface. lambda_i is the smallest
// eigenvalue of its symmetric part (closed form in 1D/2D, Jacobi rotations in 3D):
//
//   lambda_i <= 0.2          free surface (Marrone: only isolated particles, thin jets, corners)
//   lambda_i  > 0.75         interior
//   0.2 < lambda_i <= 0.75   candidate, decided by step 2
//
// Step 2 (normal and scan region), for lambda_i <= 0.75 (needs the neighbours' lambda, so a second
// kernel):
//
//   grad lambda_i = sum_j V_j (lambda_j - lambda_i) dW~_ij   over the material neighbours only,
//   n_i = -grad lambda_i / |grad lambda_i|
//
// with the renormalised (CSPM) gradient dW~_b = sum_c dW_c (B_m^-1)_cb, B_m the matrix above over the
// same material neighbours, i.e. L_i = B_m^-1 applied as in CspmCorrection.hpp (exact for a linear
// field; for a radial kernel B is symmetric and this is Marrone's L_i grad W). Dummies carry no
// lambda, so they are left out of this sum (as if lambda_dummy = lambda_i: no gradient along a
// wall). When B_m is singular (too few neighbours) or grad lambda vanishes, n_i = -grad C_i /
// |grad C_i|, grad C_i = sum_j V_j grad W_ij over material and dummy neighbours; when that vanishes
// too, n_i = 0. Dummies do take part in lambda (step 1), in grad C and in the scan test below.
//
// A candidate is a free-surface particle unless some neighbour j (material j != i, or dummy) lies in
// the "umbrella" scan region above it: with T = x_i + h n_i,
//
//   |x_j - x_i| >= sqrt(2) h  and  |x_j - T| < h, or
//   |x_j - x_i| <  sqrt(2) h  and  |n_i . (x_j - T)| + |(I - n_i (x) n_i)(x_j - T)| < h.
//
// In 2D the tangential term is |tau_i . (x_j - T)| (Marrone's 2D test); in 3D it is the distance
// from the axis, which makes the inner region a double cone; in 1D it is zero. A candidate whose
// normal cannot be determined (n_i = 0) is taken as free surface.
//
// Outputs: surface(i) = 1 on free-surface particles, 0 elsewhere; lambda(i) for every particle;
// normal(i) the outward unit normal on free-surface particles (0 on the others). h is the kernel's
// smoothing length (kernel.h). Every particle sums its own neighbours in list order (gathers), so the
// result does not depend on the thread count.

#include <spsph/core/Math.hpp>
#include <spsph/core/SmallMatrix.hpp>
#include <spsph/core/Types.hpp>
#include <spsph/kernels/NeighbourList.hpp>
#include <spsph/kernels/ShepardInterpolation.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace spsph {

/// A second source set for node sums (typically dummy wall nodes): the list node -> these sources
/// and their positions, masses and densities. A list with no targets (the default) means "none".
template <int Dim, class MemorySpace>
struct DummySources {
  NeighbourList<MemorySpace> list;
  VectorField<Dim, MemorySpace> position;
  ScalarField<MemorySpace> mass;
  ScalarField<MemorySpace> density;

  bool active() const { return list.num_targets() > 0; }
};

struct FreeSurfaceParameters {
  Real surface_threshold = 0.2;    // lambda <= this: free surface without the scan test
  Real interior_threshold = 0.75;  // lambda > this: interior
};

/// Smallest eigenvalue of the symmetric part of b.
template <int Dim>
KOKKOS_INLINE_FUNCTION Real smallest_symmetric_eigenvalue(const Real (&b)[Dim][Dim]) {
  if constexpr (Dim == 1) {
    return b[0][0];
  } else if constexpr (Dim == 2) {
    const Real mean = Real(0.5) * (b[0][0] + b[1][1]);
    const Real half_diff = Real(0.5) * (b[0][0] - b[1][1]);
    const Real off = Real(0.5) * (b[0][1] + b[1][0]);
    return mean - math::sqrt(half_diff * half_diff + off * off);
  } else {
    // Cyclic Jacobi rotations (square roots only); quadratic convergence, 3x3 needs a handful.
    Real a[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) a[r][c] = Real(0.5) * (b[r][c] + b[c][r]);
    for (int sweep = 0; sweep < 12; ++sweep) {
      const Real off = math::abs(a[0][1]) + math::abs(a[0][2]) + math::abs(a[1][2]);
      const Real diag = math::abs(a[0][0]) + math::abs(a[1][1]) + math::abs(a[2][2]);
      if (!(off > Real(1e-300)) || off <= Real(1e-17) * diag) break;
      for (int p = 0; p < 2; ++p)
        for (int q = p + 1; q < 3; ++q) {
          const Real apq = a[p][q];
          if (apq == 0) continue;
          const Real theta = (a[q][q] - a[p][p]) / (2 * apq);
          const Real t = (theta >= 0 ? Real(1) : Real(-1)) / (math::abs(theta) + math::sqrt(theta * theta + 1));
          const Real c = 1 / math::sqrt(t * t + 1);
          const Real s = t * c;
          a[p][p] -= t * apq;
          a[q][q] += t * apq;
          a[p][q] = a[q][p] = 0;
          const int r = 3 - p - q;
          const Real arp = a[r][p], arq = a[r][q];
          a[r][p] = a[p][r] = c * arp - s * arq;
          a[r][q] = a[q][r] = s * arp + c * arq;
        }
    }
    return math::min(a[0][0], math::min(a[1][1], a[2][2]));
  }
}

/// Adds V (x_j - x_i) (x) dW to b (x_ij = x_i - x_j).
template <int Dim>
KOKKOS_INLINE_FUNCTION void accumulate_renormalisation_pair(Real volume, const Vec<Dim>& xij, const Vec<Dim>& dw,
                                                            Real (&b)[Dim][Dim]) {
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) b[r][c] -= volume * xij[r] * dw[c];
}

/// Whether point x_j (relative position x_j - x_i = rel) blocks the scan region of a particle with
/// unit normal n and smoothing length h.
/// grad C_i += sum over i's dummy neighbours b of V_b grad_i W_ib: the walls' share of the particle
/// concentration gradient (Eq. (4.93)), used by the free-surface normal and by particle shifting.
template <int Dim, class List, class Positions, class DummyPositions, class Scalars, class Kernel>
KOKKOS_INLINE_FUNCTION void accumulate_dummy_concentration_gradient(const List& dummy_list, const Positions& position,
                                                                    int i, const DummyPositions& dummy_position,
                                                                    const Scalars& dummy_mass,
                                                                    const Scalars& dummy_density, const Kernel& kernel,
                                                                    Vec<Dim>& grad_c) {
  for (int k = dummy_list.begin(i); k < dummy_list.end(i); ++k) {
    const int j = dummy_list.neighbour(k);
    const auto pair = pair_geometry<Dim>(position, i, dummy_position, j);
    const auto dw = kernel.gradient(pair.xij, pair.r);
    for (int d = 0; d < Dim; ++d) grad_c[d] += dummy_mass(j) / dummy_density(j) * dw[d];
  }
}

template <int Dim>
KOKKOS_INLINE_FUNCTION bool in_scan_region(const Vec<Dim>& rel, const Vec<Dim>& n, Real h) {
  Real r2 = 0, along = 0;
  Vec<Dim> to_t;  // x_j - T
  for (int d = 0; d < Dim; ++d) {
    r2 += rel[d] * rel[d];
    to_t[d] = rel[d] - h * n[d];
    along += n[d] * to_t[d];
  }
  if (r2 >= 2 * h * h) {
    Real t2 = 0;
    for (int d = 0; d < Dim; ++d) t2 += to_t[d] * to_t[d];
    return t2 < h * h;
  }
  Real tangential2 = 0;
  for (int d = 0; d < Dim; ++d) tangential2 += math::square(to_t[d] - along * n[d]);
  return math::abs(along) + math::sqrt(tangential2) < h;
}

namespace detail {

template <class List, class Positions>
void check_free_surface_sizes(const char* name, const List& list, const Positions& position) {
  if (list.num_targets() != position.extent(0))
    throw std::invalid_argument(std::string(name) + ": the neighbour list has " + std::to_string(list.num_targets()) +
                                " targets for " + std::to_string(position.extent(0)) + " particles");
}

}  // namespace detail

/// lambda_i (step 1) for every node; a building block of detect_free_surface.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
void compute_free_surface_lambda(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                                 const VectorField<Dim, MemorySpace>& position,
                                 const nondeduced_t<ScalarField<MemorySpace>>& mass,
                                 const nondeduced_t<ScalarField<MemorySpace>>& density,
                                 const nondeduced_t<DummySources<Dim, MemorySpace>>& dummies, const Kernel& kernel,
                                 const nondeduced_t<ScalarField<MemorySpace>>& lambda) {
  detail::check_free_surface_sizes("compute_free_surface_lambda", list, position);
  if (dummies.active())
    detail::check_free_surface_sizes("compute_free_surface_lambda (dummies)", dummies.list, position);
  if (lambda.extent(0) != position.extent(0))
    throw std::invalid_argument("compute_free_surface_lambda: lambda has the wrong size");
  const bool use_dummies = dummies.active();
  const auto dummy_list = dummies.list;
  const auto dummy_position = dummies.position;
  const auto dummy_mass = dummies.mass;
  const auto dummy_density = dummies.density;
  Kokkos::parallel_for(
      "spsph::free_surface_lambda", Kokkos::RangePolicy<ExecSpace>(exec, 0, list.num_targets()),
      KOKKOS_LAMBDA(const int i) {
        Real b[Dim][Dim] = {};
        for (int k = list.begin(i); k < list.end(i); ++k) {
          const int j = list.neighbour(k);
          const auto pair = pair_geometry<Dim>(position, i, position, j);
          accumulate_renormalisation_pair<Dim>(mass(j) / density(j), pair.xij, kernel.gradient(pair.xij, pair.r), b);
        }
        if (use_dummies)
          for (int k = dummy_list.begin(i); k < dummy_list.end(i); ++k) {
            const int j = dummy_list.neighbour(k);
            const auto pair = pair_geometry<Dim>(position, i, dummy_position, j);
            accumulate_renormalisation_pair<Dim>(dummy_mass(j) / dummy_density(j), pair.xij,
                                                 kernel.gradient(pair.xij, pair.r), b);
          }
        lambda(i) = smallest_symmetric_eigenvalue<Dim>(b);
      });
}

/// Step 2 from a lambda field: flags, normals, and the number of free-surface particles.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
std::size_t classify_free_surface(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const VectorField<Dim, MemorySpace>& position,
    const nondeduced_t<ScalarField<MemorySpace>>& mass, const nondeduced_t<ScalarField<MemorySpace>>& density,
    const nondeduced_t<DummySources<Dim, MemorySpace>>& dummies, const Kernel& kernel,
    const nondeduced_t<ScalarField<MemorySpace>>& lambda, const nondeduced_t<FlagField<MemorySpace>>& surface,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& normal, const FreeSurfaceParameters& params = {}) {
  detail::check_free_surface_sizes("classify_free_surface", list, position);
  if (dummies.active()) detail::check_free_surface_sizes("classify_free_surface (dummies)", dummies.list, position);
  const std::size_t n = position.extent(0);
  if (lambda.extent(0) != n || surface.extent(0) != n || normal.extent(0) != n)
    throw std::invalid_argument("classify_free_surface: lambda, surface and normal must have one entry per particle");
  const bool use_dummies = dummies.active();
  const auto dummy_list = dummies.list;
  const auto dummy_position = dummies.position;
  const auto dummy_mass = dummies.mass;
  const auto dummy_density = dummies.density;
  const Real h = kernel.h;
  const Real tiny = Real(1e-10) / kernel.support_radius();  // |gradient| below this: no direction
  const Real surface_threshold = params.surface_threshold;
  const Real interior_threshold = params.interior_threshold;
  int count = 0;
  Kokkos::parallel_reduce(
      "spsph::free_surface_classify", Kokkos::RangePolicy<ExecSpace>(exec, 0, n),
      KOKKOS_LAMBDA(const int i, int& flagged) {
        const Real li = lambda(i);
        Vec<Dim> ni;
        for (int d = 0; d < Dim; ++d) ni[d] = 0;
        std::uint32_t flag = 0;
        if (li <= interior_threshold) {
          Real bm[Dim][Dim] = {};
          Vec<Dim> grad_lambda, grad_c;
          for (int d = 0; d < Dim; ++d) grad_lambda[d] = grad_c[d] = 0;
          for (int k = list.begin(i); k < list.end(i); ++k) {
            const int j = list.neighbour(k);
            const auto pair = pair_geometry<Dim>(position, i, position, j);
            const auto dw = kernel.gradient(pair.xij, pair.r);
            const Real volume = mass(j) / density(j);
            accumulate_renormalisation_pair<Dim>(volume, pair.xij, dw, bm);
            for (int d = 0; d < Dim; ++d) {
              grad_lambda[d] += volume * (lambda(j) - li) * dw[d];
              grad_c[d] += volume * dw[d];
            }
          }
          if (use_dummies)
            accumulate_dummy_concentration_gradient<Dim>(dummy_list, position, i, dummy_position, dummy_mass,
                                                         dummy_density, kernel, grad_c);
          Real norm2 = 0;
          if (invert_small_matrix<Dim>(bm)) {
            for (int b = 0; b < Dim; ++b) {
              ni[b] = 0;
              for (int c = 0; c < Dim; ++c) ni[b] -= grad_lambda[c] * bm[c][b];
              norm2 += ni[b] * ni[b];
            }
          }
          if (!(math::sqrt(norm2) > tiny)) {
            norm2 = 0;
            for (int d = 0; d < Dim; ++d) {
              ni[d] = -grad_c[d];
              norm2 += ni[d] * ni[d];
            }
          }
          const Real norm = math::sqrt(norm2);
          const bool has_normal = norm > tiny;
          for (int d = 0; d < Dim; ++d) ni[d] = has_normal ? ni[d] / norm : Real(0);

          if (li <= surface_threshold || !has_normal) {
            flag = 1;
          } else {
            bool blocked = false;
            for (int k = list.begin(i); k < list.end(i) && !blocked; ++k) {
              const int j = list.neighbour(k);
              if (j == i) continue;
              Vec<Dim> rel;
              for (int d = 0; d < Dim; ++d) rel[d] = position(j, d) - position(i, d);
              blocked = in_scan_region<Dim>(rel, ni, h);
            }
            if (use_dummies)
              for (int k = dummy_list.begin(i); k < dummy_list.end(i) && !blocked; ++k) {
                const int j = dummy_list.neighbour(k);
                Vec<Dim> rel;
                for (int d = 0; d < Dim; ++d) rel[d] = dummy_position(j, d) - position(i, d);
                blocked = in_scan_region<Dim>(rel, ni, h);
              }
            flag = blocked ? 0u : 1u;
          }
        }
        surface(i) = flag;
        for (int d = 0; d < Dim; ++d) normal(i, d) = flag ? ni[d] : Real(0);
        flagged += flag ? 1 : 0;
      },
      count);
  return static_cast<std::size_t>(count);
}

/// Marrone et al. (2010) free-surface detection on the nodes (list: node -> node, self pairs
/// included or not), with optional dummy sources (pass {} for none). Fills surface, lambda and
/// normal (one entry per node) and returns the number of free-surface nodes.
template <class ExecSpace, int Dim, class MemorySpace, class Kernel>
std::size_t detect_free_surface(
    const ExecSpace& exec, const NeighbourList<MemorySpace>& list, const VectorField<Dim, MemorySpace>& position,
    const nondeduced_t<ScalarField<MemorySpace>>& mass, const nondeduced_t<ScalarField<MemorySpace>>& density,
    const nondeduced_t<DummySources<Dim, MemorySpace>>& dummies, const Kernel& kernel,
    const nondeduced_t<FlagField<MemorySpace>>& surface, const nondeduced_t<ScalarField<MemorySpace>>& lambda,
    const nondeduced_t<VectorField<Dim, MemorySpace>>& normal, const FreeSurfaceParameters& params = {}) {
  compute_free_surface_lambda(exec, list, position, mass, density, dummies, kernel, lambda);
  return classify_free_surface(exec, list, position, mass, density, dummies, kernel, lambda, surface, normal, params);
}

}  // namespace spsph
