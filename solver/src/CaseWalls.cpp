// The dummy-node walls of a case ([[wall]] polylines, Section 4.4): dummy lattices behind each
// wall, merged where walls meet, and the optional soft repulsive boundary particles.

#include "CaseSetUp.hpp"

#include <spsph/core/WallGeometry.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace spsph::setup {

namespace {

/// The case reader has checked the points (at least two, no repeats: CaseSectionsWalls.cpp).
std::vector<WallSegment> segments_of(const io::CaseConfig& config, std::size_t w) {
  std::vector<std::array<Real, 2>> points(config.walls[w].points.begin(), config.walls[w].points.end());
  return wall_segments({points});
}

/// Every wall's dummy lattice, concatenated; `segments` receives all wall segments.
DummyNodeSet<2, Kokkos::HostSpace> all_dummy_nodes(const io::CaseConfig& config, const std::array<Real, 2>& origin,
                                                   std::vector<WallSegment>& segments, std::ostream* log) {
  std::vector<DummyNodeSet<2, Kokkos::HostSpace>> parts;
  std::size_t total = 0;
  for (std::size_t w = 0; w < config.walls.size(); ++w) {
    const auto& wc = config.walls[w];
    const auto wall = segments_of(config, w);
    parts.push_back(make_dummy_nodes(wall, config.dx, wc.layers, origin, config.material.density));
    if (wc.free_slip) Kokkos::deep_copy(parts.back().slip, Real(1));
    if (wc.remove_at > 0) Kokkos::deep_copy(parts.back().removal_time, Real(wc.remove_at));
    total += parts.back().size();
    segments.insert(segments.end(), wall.begin(), wall.end());
    if (log) *log << "wall " << wc.name << ": " << parts.back().size() << " dummy nodes\n";
  }
  DummyNodeSet<2, Kokkos::HostSpace> all(total);
  std::size_t offset = 0;
  for (const auto& part : parts) {
    for (std::size_t k = 0; k < part.size(); ++k) {
      for (int d = 0; d < 2; ++d) all.position(offset + k, d) = part.position(k, d);
      all.mass(offset + k) = part.mass(k);
      all.density(offset + k) = part.density(k);
      all.wall_distance(offset + k) = part.wall_distance(k);
      all.slip(offset + k) = part.slip(k);
      all.removal_time(offset + k) = part.removal_time(k);
    }
    offset += part.size();
  }
  return all;
}

/// Two walls meeting at a corner both fill its region: one dummy per lattice point, with d_B to
/// the nearest of all walls. A point that a removable wall (a gate) shares with a permanent one
/// stays when the gate goes.
DummyNodeSet<2, Kokkos::HostSpace> merge_corner_dummies(const DummyNodeSet<2, Kokkos::HostSpace>& all,
                                                        const std::vector<WallSegment>& segments,
                                                        const std::array<Real, 2>& origin, Real dx) {
  std::vector<std::size_t> keep;
  std::map<std::pair<long long, long long>, std::size_t> seen;  // lattice point -> its slot in keep
  std::vector<Real> removal;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto key = std::make_pair(std::llround((all.position(k, 0) - origin[0]) / dx),
                                    std::llround((all.position(k, 1) - origin[1]) / dx));
    const auto [at, fresh] = seen.emplace(key, keep.size());
    if (fresh) {
      keep.push_back(k);
      removal.push_back(all.removal_time(k));
    } else {
      Real& r = removal[at->second];  // 0 (never) wins, else the later removal
      r = (r == 0 || all.removal_time(k) == 0) ? Real(0) : std::max(r, all.removal_time(k));
    }
  }
  DummyNodeSet<2, Kokkos::HostSpace> unique(keep.size());
  for (std::size_t q = 0; q < keep.size(); ++q) {
    const std::size_t k = keep[q];
    for (int d = 0; d < 2; ++d) unique.position(q, d) = all.position(k, d);
    unique.mass(q) = all.mass(k);
    unique.density(q) = all.density(k);
    unique.wall_distance(q) = -signed_distance_to_walls(segments, all.position(k, 0), all.position(k, 1));
    if (!(unique.wall_distance(q) > 0)) unique.wall_distance(q) = all.wall_distance(k);
    unique.slip(q) = all.slip(k);
    unique.removal_time(q) = removal[q];
    const auto n = direction_to_walls(segments, unique.position(q, 0), unique.position(q, 1));
    unique.normal(q, 0) = n[0], unique.normal(q, 1) = n[1];
  }
  return unique;
}

/// The soft repulsive force on the walls that ask for it (Eqs. (4.65)-(4.69)).
void enable_repulsion(const io::CaseConfig& config, DummyWalls<2, MS>& walls) {
  std::vector<WallSegment> repulsive;
  double repulsive_c = 0;
  for (std::size_t w = 0; w < config.walls.size(); ++w)
    if (config.walls[w].repulsive_force) {
      const auto segments = segments_of(config, w);
      repulsive.insert(repulsive.end(), segments.begin(), segments.end());
      repulsive_c = std::max(repulsive_c, config.walls[w].repulsive_sound_speed);
    }
  // c of Eq. (4.66): the material's sqrt(E / rho) unless given. With the AV's 600 m/s the force
  // near a wall, 0.01 c^2 / r ~ 1e5 m/s^2 at r = dx/2, launches the nodes of the bottom row.
  if (repulsive_c == 0) repulsive_c = make_elastic(config.material).sound_speed(config.material.density);
  if (!repulsive.empty())
    walls.enable_repulsive_force(Exec(), repulsive, repulsive_c, config.dx, smoothing_length(config));
}

}  // namespace

template <int Dim>
DummyWalls<Dim, MS> build_walls(const io::CaseConfig& config, const NodeSet<Dim, Kokkos::HostSpace>& host_nodes,
                                Real radius, std::ostream* log) {
  if (config.walls.empty()) return {};
  if constexpr (Dim != 2) {
    (void)host_nodes, (void)radius, (void)log;  // the case reader refuses walls outside 2D
    throw std::logic_error("build_walls: walls in " + std::to_string(Dim) + "D passed the case checks");
  } else {
    const std::array<Real, 2> origin{host_nodes.position(0, 0), host_nodes.position(0, 1)};
    std::vector<WallSegment> segments;
    const auto all = all_dummy_nodes(config, origin, segments, log);
    const auto unique = merge_corner_dummies(all, segments, origin, config.dx);
    DummyWalls<Dim, MS> walls(Exec(), segments, unique, config.walls.front().beta_max, radius);
    enable_repulsion(config, walls);
    return walls;
  }
}

template DummyWalls<1, MS> build_walls<1>(const io::CaseConfig&, const NodeSet<1, Kokkos::HostSpace>&, Real,
                                          std::ostream*);
template DummyWalls<2, MS> build_walls<2>(const io::CaseConfig&, const NodeSet<2, Kokkos::HostSpace>&, Real,
                                          std::ostream*);
template DummyWalls<3, MS> build_walls<3>(const io::CaseConfig&, const NodeSet<3, Kokkos::HostSpace>&, Real,
                                          std::ostream*);

}  // namespace spsph::setup
