#pragma once
// The rigid walls of a run: the dummy nodes behind them (fixed), the wall segments, a cell grid of
// the dummies, and beta_max. The simulation keeps one and hands it to every phase, which refreshes a
// DummyWallPairs per target set (its nodes; in Stress-Particle SPH also its stress-points) whenever
// the targets move.

#include <spsph/core/DummyNodeSet.hpp>
#include <spsph/core/WallGeometry.hpp>
#include <spsph/kernels/CellGrid.hpp>
#include <spsph/kernels/DummyWallTerms.hpp>
#include <spsph/kernels/FreeSurface.hpp>
#include <spsph/kernels/RepulsiveWallForce.hpp>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace spsph {

template <int Dim, class MemorySpace>
class DummyWalls {
 public:
  DummyWalls() = default;
  /// `dummies` on the host (make_dummy_nodes), copied to MemorySpace.
  template <class ExecSpace>
  DummyWalls(const ExecSpace& exec, const std::vector<WallSegment>& segments,
             const DummyNodeSet<Dim, Kokkos::HostSpace>& dummies, Real beta_max, Real search_radius)
      : beta_max_(beta_max) {
    if constexpr (Dim != 2) {
      if (!segments.empty()) throw std::invalid_argument("dummy-node walls are implemented in 2D only");
    }
    if (!(beta_max >= 1)) throw std::invalid_argument("dummy-node walls: beta_max must be >= 1");
    segments_ = WallSegmentField<MemorySpace>("walls.segments", segments.size());
    auto host_segments = Kokkos::create_mirror_view(segments_);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      host_segments(s, 0) = segments[s].ax, host_segments(s, 1) = segments[s].ay;
      host_segments(s, 2) = segments[s].bx, host_segments(s, 3) = segments[s].by;
    }
    Kokkos::deep_copy(segments_, host_segments);
    dummies_ = DummyNodeSet<Dim, MemorySpace>(dummies.size());
    Kokkos::deep_copy(dummies_.position, dummies.position);
    Kokkos::deep_copy(dummies_.mass, dummies.mass);
    Kokkos::deep_copy(dummies_.density, dummies.density);
    Kokkos::deep_copy(dummies_.wall_distance, dummies.wall_distance);
    Kokkos::deep_copy(dummies_.normal, dummies.normal);
    Kokkos::deep_copy(dummies_.slip, dummies.slip);
    Kokkos::deep_copy(dummies_.removal_time, dummies.removal_time);
    for (std::size_t b = 0; b < dummies.size(); ++b)
      if (dummies.removal_time(b) > 0) pending_removals_.push_back(dummies.removal_time(b));
    std::sort(pending_removals_.begin(), pending_removals_.end());
    pending_removals_.erase(std::unique(pending_removals_.begin(), pending_removals_.end()), pending_removals_.end());
    if (dummies.size() > 0) grid_ = build_cell_grid(exec, dummies_.position, search_radius);
    radius_ = search_radius;
  }

  /// Adds the soft repulsive force (kernels/RepulsiveWallForce.hpp) from boundary particles dx/2
  /// apart on the walls, with sound speed c, lattice spacing dx and smoothing length h.
  template <class ExecSpace>
  void enable_repulsive_force(const ExecSpace& exec, const std::vector<WallSegment>& segments, Real sound_speed,
                              Real dx, Real h) {
    if constexpr (Dim == 2) {
      const auto points = make_boundary_particles(segments, dx / 2);
      boundary_ = VectorField<Dim, MemorySpace>("walls.boundary_particles", points.size());
      auto host = Kokkos::create_mirror_view(boundary_);
      for (std::size_t k = 0; k < points.size(); ++k) host(k, 0) = points[k][0], host(k, 1) = points[k][1];
      Kokkos::deep_copy(boundary_, host);
      boundary_grid_ = build_cell_grid(exec, boundary_, Real(1.5) * dx);
      repulsion_c_ = sound_speed, repulsion_dx_ = dx, repulsion_h_ = h;
    } else {
      (void)exec, (void)segments, (void)sound_speed, (void)dx, (void)h;
    }
  }
  bool repulsive_force() const { return boundary_.extent(0) > 0; }
  const VectorField<Dim, MemorySpace>& boundary_particles() const { return boundary_; }

  /// A phase's node pairs after the nodes moved: the dummy pairs within the neighbour radius
  /// (support plus the Verlet skin when nodes move; rebuilt when `rebuild`) and the repulsion pairs.
  /// Without walls nothing happens (the pairs stay inactive).
  template <class ExecSpace, class Kernel>
  void refresh_node_pairs(const ExecSpace& exec, DummyWallPairs<Dim, MemorySpace>& pairs,
                          NeighbourList<MemorySpace>& repulsion, const VectorField<Dim, MemorySpace>& position,
                          const Kernel& kernel, Real radius, bool rebuild) const {
    if (!active()) return;
    refresh(exec, pairs, position, kernel, radius, rebuild);
    refresh_repulsion(exec, repulsion, position);
  }

  /// Node -> boundary-particle pairs for the current positions (rebuilt every call: few pairs).
  template <class ExecSpace>
  void refresh_repulsion(const ExecSpace& exec, NeighbourList<MemorySpace>& list,
                         const VectorField<Dim, MemorySpace>& position) const {
    if (repulsive_force())
      update_neighbour_list(exec, list, position, boundary_grid_, Real(1.5) * repulsion_dx_, SelfPairs::Include);
  }
  /// Adds the repulsive acceleration to `acceleration` (a no-op without the force).
  template <class ExecSpace>
  void add_repulsion(const ExecSpace& exec, const NeighbourList<MemorySpace>& list,
                     const VectorField<Dim, MemorySpace>& position,
                     const VectorField<Dim, MemorySpace>& acceleration) const {
    if (repulsive_force())
      add_repulsive_wall_force(exec, list, position, boundary_, repulsion_c_, repulsion_dx_, repulsion_h_,
                               acceleration);
  }

  /// Removes the walls due by time t (a lock gate, wall.remove_at): zeroes their dummies' masses,
  /// which every pair sum weighs by (the phases share these Views). Returns whether any wall went.
  /// Idempotent, and derived from t alone: a restored run calls it with its restored time.
  template <class ExecSpace>
  bool remove_due(const ExecSpace& exec, Real t) {
    if (pending_removals_.empty() || pending_removals_.front() > t) return false;
    const auto mass = dummies_.mass;
    const auto removal = dummies_.removal_time;
    Kokkos::parallel_for(
        "spsph::remove_walls", Kokkos::RangePolicy<ExecSpace>(exec, 0, dummies_.size()), KOKKOS_LAMBDA(const int b) {
          if (removal(b) > 0 && removal(b) <= t) mass(b) = 0;
        });
    exec.fence();
    while (!pending_removals_.empty() && pending_removals_.front() <= t)
      pending_removals_.erase(pending_removals_.begin());
    return true;
  }

  bool active() const { return dummies_.size() > 0; }
  const DummyNodeSet<Dim, MemorySpace>& dummies() const { return dummies_; }
  /// The dummies as neighbours of the targets of `pairs` (free-surface detection, shifting);
  /// inactive without walls.
  DummySources<Dim, MemorySpace> dummy_sources(const DummyWallPairs<Dim, MemorySpace>& pairs) const {
    DummySources<Dim, MemorySpace> sources;
    if (active()) {
      sources.list = pairs.list;
      sources.position = dummies_.position;
      sources.mass = dummies_.mass;
      sources.density = dummies_.density;
    }
    return sources;
  }
  Real beta_max() const { return beta_max_; }

  /// Refreshes `pairs` for targets at `position` (list rebuilt when `rebuild`), pairs within `radius`.
  template <class ExecSpace, class Kernel>
  void refresh(const ExecSpace& exec, DummyWallPairs<Dim, MemorySpace>& pairs,
               const VectorField<Dim, MemorySpace>& position, const Kernel& kernel, Real radius, bool rebuild) const {
    pairs.beta_max = beta_max_;
    if constexpr (Dim == 2) {
      if (radius > radius_) throw std::invalid_argument("DummyWalls: query radius exceeds the dummy grid's");
      update_dummy_wall_pairs(exec, pairs, position, dummies_, grid_, segments_, kernel, radius, rebuild);
    } else {
      pairs.active = false;
      (void)exec, (void)position, (void)kernel, (void)radius, (void)rebuild;
    }
  }

 private:
  DummyNodeSet<Dim, MemorySpace> dummies_;
  WallSegmentField<MemorySpace> segments_;
  CellGrid<Dim, MemorySpace> grid_;
  Real beta_max_ = 1.5;
  Real radius_ = 0;
  VectorField<Dim, MemorySpace> boundary_;  // repulsive boundary particles (empty: no force)
  CellGrid<Dim, MemorySpace> boundary_grid_;
  Real repulsion_c_ = 0, repulsion_dx_ = 0, repulsion_h_ = 0;
  std::vector<Real> pending_removals_;  // removal times not reached yet, ascending (host)
};

}  // namespace spsph
