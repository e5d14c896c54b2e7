// The size of a case, checked before anything is built: coordinates the lattice can resolve, the
// number of particles (nodes, stress-points, dummy nodes) against 32-bit indices, and an estimate
// of the memory a run needs against what this process may use. Without these a mistyped extent
// (a wall to x = 2e9 m, a block of 2147483647 nodes a side) hangs the set-up or ends in
// std::bad_alloc halfway through a run.

#include "CaseSections.hpp"

#include <spsph/io/Names.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

namespace spsph::io::detail {

namespace {

/// Farthest a coordinate may lie from the origin [m]: beyond it a case is not about soil on Earth
/// (its radius is 6.4e6 m) but a mistyped number.
constexpr double kMaxCoordinate = 1e8;

/// Farthest a coordinate may lie from the origin in lattice spacings: at 1e10 dx a double still
/// resolves x_i - x_j to 2e-6 dx.
constexpr double kMaxCoordinateOverDx = 1e10;

/// Particles per set: the neighbour search indexes them with 32-bit integers (CellGrid.hpp).
constexpr double kMaxParticlesPerSet = INT_MAX / 2;

/// Bytes a particle needs beyond its neighbour pairs (fields, RK4 state, grid), and per pair (the
/// index and the kernel cache): measured 1.4 kB per node at h = 1.2 dx in 2D, which this
/// estimate (2.4 kB) covers.
constexpr double kBytesPerParticle = 1024, kBytesPerPair = 64;

std::string gigabytes(double bytes) { return fmt(std::round(bytes / 1e7) / 100) + " GB"; }

/// Memory this process may use: physical memory, or less under a ulimit (-v, -d).
double usable_memory_bytes() {
  double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit limit{};
    if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      bytes = std::min(bytes, static_cast<double>(limit.rlim_cur));
  }
  return bytes > 0 ? bytes : 1e12;
}

/// Neighbours of a particle within the search radius (support 2h with the 10 % Verlet skin), for
/// a lattice of spacing dx.
double neighbours_per_particle(const CaseConfig& c) {
  const double r = 2.2 * c.method.h_over_dx;  // in units of dx
  switch (c.dim) {
    case 1:
      return 2 * r;
    case 2:
      return 3.14159265358979 * r * r;
    default:
      return 4.18879020478639 * r * r * r;
  }
}

/// `what` names the coordinate in the message, e.g. "the block reaches".
void check_coordinate(const std::string& key, const std::string& what, double x, double dx, const Checker& check) {
  if (!(std::abs(x) <= kMaxCoordinate))
    check.fail(key, what + " " + fmt(x) + " m, beyond " + fmt(kMaxCoordinate) + " m from the origin");
  if (!(std::abs(x) <= kMaxCoordinateOverDx * dx))
    check.fail(key, what + " " + fmt(x) + " m, " + fmt(std::abs(x) / dx) + " dx from the origin, beyond the " +
                        fmt(kMaxCoordinateOverDx) + " dx at which the lattice spacing dx = " + fmt(dx) +
                        " m can still be resolved");
}

/// Dummy nodes behind wall w: within layers x dx of its segments (make_dummy_nodes), at most.
double dummy_node_estimate(const WallConfig& w, double dx) {
  double n = 0;
  for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
    const double length = std::hypot(w.points[k + 1][0] - w.points[k][0], w.points[k + 1][1] - w.points[k][1]);
    n += (length / dx + 2.0 * w.layers + 3) * (w.layers + 2);
  }
  return n;
}

struct Contributor {
  std::string key;
  double particles = 0;
};

}  // namespace

void check_case_size(const CaseConfig& c, const Checker& check) {
  // Coordinates: the blocks' corners and the walls' points.
  for (std::size_t b = 0; b < c.blocks.size(); ++b) {
    const BlockConfig& block = c.blocks[b];
    const std::string p = index_key("block", b);
    for (int d = 0; d < c.dim; ++d) {
      check_coordinate(p + ".origin", "the block starts at", block.origin[d], c.dx, check);
      check_coordinate(p + ".count", "the block reaches", block.origin[d] + block.count[d] * c.dx, c.dx, check);
    }
  }
  for (std::size_t w = 0; w < c.walls.size(); ++w)
    for (std::size_t k = 0; k < c.walls[w].points.size(); ++k)
      for (int d = 0; d < 2; ++d)
        check_coordinate(index_key(index_key("wall", w) + ".points", k), "the point lies at", c.walls[w].points[k][d],
                         c.dx, check);

  // Particle counts, per set and by the key that sets them.
  std::vector<Contributor> parts;
  double nodes = 0, dummies = 0;  // dummies: an estimate, rounded
  for (std::size_t b = 0; b < c.blocks.size(); ++b) {
    double n = 1;
    for (int d = 0; d < c.dim; ++d) n *= c.blocks[b].count[d];
    nodes += n;
    parts.push_back({index_key("block", b) + ".count", n});
  }
  for (std::size_t w = 0; w < c.walls.size(); ++w) {
    const double n = std::round(dummy_node_estimate(c.walls[w], c.dx));
    dummies += n;
    parts.push_back({index_key("wall", w) + ".points", n});
  }
  double points = 0;
  if (c.method.method == Method::StressParticleSph) {
    const StressPointLayoutName* layout = find_name(kStressPointLayoutNames, c.stress_points.configuration);
    const int per_node = layout && layout->per_node > 0 ? layout->per_node : 4;  // inside: at most 4 per quad
    points = per_node * nodes;
    parts.push_back({"stress_points.configuration", points});
  }
  const auto largest = *std::max_element(
      parts.begin(), parts.end(), [](const Contributor& a, const Contributor& b) { return a.particles < b.particles; });
  if (nodes > kMaxParticlesPerSet || points > kMaxParticlesPerSet || dummies > kMaxParticlesPerSet)
    check.fail(largest.key, "the case has " + fmt(nodes) + " nodes, " + fmt(points) + " stress-points and about " +
                                fmt(dummies) + " dummy nodes; a set may hold at most " + fmt(kMaxParticlesPerSet) +
                                " (32-bit indices)");
  const double pairs = (nodes + points) * neighbours_per_particle(c);
  if (pairs > kMaxParticlesPerSet * 2)
    check.fail(largest.key, "about " + fmt(std::round(pairs)) + " neighbour pairs (h = " + fmt(c.method.h_over_dx) +
                                " dx), more than 32-bit list offsets hold (" + fmt(INT_MAX) + ")");

  // Memory.
  const double bytes = (nodes + points + dummies) * kBytesPerParticle + pairs * kBytesPerPair;
  const double usable = usable_memory_bytes();
  if (bytes > usable)
    check.fail(largest.key, fmt(nodes) + " nodes, " + fmt(points) + " stress-points and about " + fmt(dummies) +
                                " dummy nodes need about " + gigabytes(bytes) + " of memory, more than the " +
                                gigabytes(usable) + " this process may use; use fewer nodes or a coarser dx");
}

}  // namespace spsph::io::detail
