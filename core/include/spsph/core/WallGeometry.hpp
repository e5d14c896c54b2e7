#pragma once
// Rigid walls as 2D polylines (case file [[wall]] points), and the dummy nodes behind them.
//
// Convention: the material lies on the LEFT of each segment a -> b (left normal (-t_y, t_x)). A
// floor along +x is [[0, 0], [L, 0]]; a left wall with the floor, [[0, H], [0, 0], [L, 0]].
//
// Dummy nodes (Section 4.4, Figure 4.6): the points of the node lattice (spacing dx, aligned with
// the first block's nodes) that lie behind the walls, within `layers` x dx of them. With a
// cell-centred block whose face lies on the wall this gives the thesis's three layers, the first dx
// behind the outermost nodes (at dx/2, 3dx/2, 5dx/2 from the wall); with a node-centred block
// (nodes on the wall) the layers sit at dx, 2dx, 3dx. Behind a concave corner the region within
// layers x dx of the corner point is filled, which covers every kernel support that reaches past
// the corner as long as 2h <= layers x dx.

#include <spsph/core/DummyNodeSet.hpp>
#include <spsph/core/Math.hpp>
#include <spsph/core/Types.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace spsph {

/// One straight wall piece from a to b (2D).
struct WallSegment {
  Real ax = 0, ay = 0, bx = 0, by = 0;
};

/// Segments on the device: (ax, ay, bx, by) per row.
template <class MemorySpace>
using WallSegmentField = Kokkos::View<Real* [4], Kokkos::LayoutRight, MemorySpace>;

/// Closest point on segment s to (px, py): distance and the signed side (> 0: material side).
struct WallDistance {
  Real distance;
  Real side;  // n . (p - q) with n the left normal (unnormalised sign only)
};

KOKKOS_INLINE_FUNCTION WallDistance distance_to_segment(Real ax, Real ay, Real bx, Real by, Real px, Real py) {
  const Real tx = bx - ax, ty = by - ay;
  const Real len2 = tx * tx + ty * ty;
  Real s = len2 > 0 ? ((px - ax) * tx + (py - ay) * ty) / len2 : Real(0);
  s = math::clamp(s, Real(0), Real(1));
  const Real qx = ax + s * tx, qy = ay + s * ty;
  const Real dx = px - qx, dy = py - qy;
  return {math::sqrt(dx * dx + dy * dy), -ty * dx + tx * dy};
}

/// Distance from (px, py) to the nearest wall segment (a large number with no segments).
template <class Segments>
KOKKOS_INLINE_FUNCTION Real distance_to_walls(const Segments& segments, int count, Real px, Real py) {
  Real best = Real(1e300);
  for (int s = 0; s < count; ++s) {
    const auto d = distance_to_segment(segments(s, 0), segments(s, 1), segments(s, 2), segments(s, 3), px, py);
    best = math::min(best, d.distance);
  }
  return best;
}

/// Signed distance to the walls: negative behind them. The nearest segment decides the side; where
/// several are equally near (a corner point), the point is behind only if it is behind all of them.
inline Real signed_distance_to_walls(const std::vector<WallSegment>& segments, Real px, Real py) {
  Real best = Real(1e300);
  bool behind = true;
  for (const auto& s : segments) {
    const auto d = distance_to_segment(s.ax, s.ay, s.bx, s.by, px, py);
    const Real tol = Real(1e-9) * math::max(Real(1), best);
    if (d.distance < best - tol) {
      best = d.distance;
      behind = d.side < 0;
    } else if (d.distance <= best + tol) {
      behind = behind && d.side < 0;
    }
  }
  return behind ? -best : best;
}

/// Unit vector from (px, py) towards the nearest point of the walls (host).
inline std::array<Real, 2> direction_to_walls(const std::vector<WallSegment>& segments, Real px, Real py) {
  Real best = Real(1e300);
  std::array<Real, 2> dir{0, 0};
  for (const auto& s : segments) {
    const Real tx = s.bx - s.ax, ty = s.by - s.ay, len2 = tx * tx + ty * ty;
    Real t = len2 > 0 ? ((px - s.ax) * tx + (py - s.ay) * ty) / len2 : Real(0);
    t = math::clamp(t, Real(0), Real(1));
    const Real qx = s.ax + t * tx - px, qy = s.ay + t * ty - py, d = math::sqrt(qx * qx + qy * qy);
    if (d < best && d > 0) best = d, dir = {qx / d, qy / d};
  }
  return dir;
}

/// Polylines -> segments; throws std::invalid_argument naming the wall on degenerate input.
inline std::vector<WallSegment> wall_segments(const std::vector<std::vector<std::array<Real, 2>>>& polylines) {
  std::vector<WallSegment> out;
  for (std::size_t w = 0; w < polylines.size(); ++w) {
    const auto& p = polylines[w];
    if (p.size() < 2) throw std::invalid_argument("wall " + std::to_string(w) + ": needs at least two points");
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      if (p[k][0] == p[k + 1][0] && p[k][1] == p[k + 1][1])
        throw std::invalid_argument("wall " + std::to_string(w) + ": points " + std::to_string(k) + " and " +
                                    std::to_string(k + 1) + " coincide");
      out.push_back({p[k][0], p[k][1], p[k + 1][0], p[k + 1][1]});
    }
  }
  return out;
}

/// Boundary particles of the soft repulsive force (Eqs. (4.66)-(4.69)): points on the segments,
/// `spacing` apart (the thesis: dx/2), both ends included, shared corners once (host).
inline std::vector<std::array<Real, 2>> make_boundary_particles(const std::vector<WallSegment>& segments,
                                                                Real spacing) {
  if (!(spacing > 0)) throw std::invalid_argument("make_boundary_particles: spacing must be > 0");
  std::vector<std::array<Real, 2>> out;
  auto add = [&](Real x, Real y) {
    for (const auto& p : out)
      if (std::abs(p[0] - x) < 1e-9 * spacing && std::abs(p[1] - y) < 1e-9 * spacing) return;
    out.push_back({x, y});
  };
  for (const auto& s : segments) {
    const Real len = std::hypot(s.bx - s.ax, s.by - s.ay);
    const long n = std::max(1L, std::lround(len / spacing));
    for (long k = 0; k <= n; ++k) {
      const Real t = static_cast<Real>(k) / static_cast<Real>(n);
      add(s.ax + t * (s.bx - s.ax), s.ay + t * (s.by - s.ay));
    }
  }
  return out;
}

/// Dummy nodes on the lattice x = origin + (i, j) dx behind `segments`, within layers * dx of them
/// (host). Mass rho0 dx^2, density rho0 (the material's).
inline DummyNodeSet<2, Kokkos::HostSpace> make_dummy_nodes(const std::vector<WallSegment>& segments, Real dx,
                                                           int layers, const std::array<Real, 2>& origin, Real rho0) {
  if (!(dx > 0) || layers < 1) throw std::invalid_argument("make_dummy_nodes: dx > 0 and layers >= 1 required");
  std::vector<std::array<Real, 3>> points;  // x, y, d_B
  if (!segments.empty()) {
    Real lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (const auto& s : segments) {
      lo[0] = math::min(lo[0], math::min(s.ax, s.bx)), hi[0] = math::max(hi[0], math::max(s.ax, s.bx));
      lo[1] = math::min(lo[1], math::min(s.ay, s.by)), hi[1] = math::max(hi[1], math::max(s.ay, s.by));
    }
    const Real reach = layers * dx;
    long first[2], last[2];
    for (int d = 0; d < 2; ++d) {
      first[d] = static_cast<long>(std::floor((lo[d] - reach - origin[d]) / dx)) - 1;
      last[d] = static_cast<long>(std::ceil((hi[d] + reach - origin[d]) / dx)) + 1;
    }
    const Real tol = Real(1e-9) * dx;
    // Row by row, only the columns near some segment (a long or slanted wall would otherwise scan
    // its whole bounding box): the same points, in the same order, as the full scan.
    std::vector<std::pair<long, long>> columns;
    for (long j = first[1]; j <= last[1]; ++j) {
      const Real y = origin[1] + static_cast<Real>(j) * dx;
      columns.clear();
      for (const auto& s : segments) {
        const Real band = reach + dx;  // a point within reach of s is within `band` of it in y
        if (y < math::min(s.ay, s.by) - band || y > math::max(s.ay, s.by) + band) continue;
        Real x_lo = math::min(s.ax, s.bx), x_hi = math::max(s.ax, s.bx);
        if (s.ay != s.by) {  // the x range of the part of s within `band` of this row
          const Real t0 = math::clamp((y - band - s.ay) / (s.by - s.ay), Real(0), Real(1));
          const Real t1 = math::clamp((y + band - s.ay) / (s.by - s.ay), Real(0), Real(1));
          const Real x0 = s.ax + t0 * (s.bx - s.ax), x1 = s.ax + t1 * (s.bx - s.ax);
          x_lo = math::min(x0, x1), x_hi = math::max(x0, x1);
        }
        const long i_lo = static_cast<long>(std::floor((x_lo - reach - origin[0]) / dx)) - 1;
        const long i_hi = static_cast<long>(std::ceil((x_hi + reach - origin[0]) / dx)) + 1;
        columns.emplace_back(std::max(i_lo, first[0]), std::min(i_hi, last[0]));
      }
      std::sort(columns.begin(), columns.end());
      long next = first[0];  // columns below it are done
      for (const auto& [col_lo, col_hi] : columns)
        for (long i = std::max(col_lo, next); i <= col_hi; ++i) {
          const Real x = origin[0] + static_cast<Real>(i) * dx;
          const Real sd = signed_distance_to_walls(segments, x, y);
          if (sd < -tol && -sd <= reach + tol) points.push_back({x, y, -sd});
          next = i + 1;
        }
    }
  }
  DummyNodeSet<2, Kokkos::HostSpace> dummies(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    dummies.position(k, 0) = points[k][0];
    dummies.position(k, 1) = points[k][1];
    dummies.wall_distance(k) = points[k][2];
    dummies.mass(k) = rho0 * dx * dx;
    dummies.density(k) = rho0;
  }
  return dummies;
}

}  // namespace spsph
