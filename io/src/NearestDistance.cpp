#include <spsph/io/ParticleRender.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace spsph::io {

double median_nearest_distance(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("median_nearest_distance: x and y differ in size");
  // Finite points only.
  std::vector<std::size_t> points;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) points.push_back(i);
  const std::size_t n = points.size();
  if (n < 2) return 0;
  double xmin = x[points[0]], xmax = xmin, ymin = y[points[0]], ymax = ymin;
  for (std::size_t i : points) {
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]);
    ymax = std::max(ymax, y[i]);
  }
  const double wx = xmax - xmin, wy = ymax - ymin;
  if (wx == 0 && wy == 0) return 0;
  // Cells of about one point each (a line of points: extent / n), at most ~4n + 16 cells in all.
  double cell = (wx > 0 && wy > 0) ? std::sqrt(wx * wy / static_cast<double>(n)) : std::max(wx, wy) / n;
  auto cells_along = [&](double w) { return static_cast<long>(std::floor(w / cell)) + 1; };
  while (static_cast<double>(cells_along(wx)) * static_cast<double>(cells_along(wy)) > 4.0 * n + 16) cell *= 1.5;
  const long nx = cells_along(wx), ny = cells_along(wy);
  auto cell_x = [&](double v) { return std::min(nx - 1, static_cast<long>((v - xmin) / cell)); };
  auto cell_y = [&](double v) { return std::min(ny - 1, static_cast<long>((v - ymin) / cell)); };

  // Counting sort of the points into cells.
  std::vector<std::size_t> start(static_cast<std::size_t>(nx * ny) + 1, 0), sorted(n);
  std::vector<long> cell_of(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell_of[k] = cell_y(y[points[k]]) * nx + cell_x(x[points[k]]);
    ++start[static_cast<std::size_t>(cell_of[k]) + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) sorted[fill[static_cast<std::size_t>(cell_of[k])]++] = points[k];
  }

  std::vector<double> nearest;
  nearest.reserve(n);
  const long max_ring = std::max(nx, ny);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = points[k];
    const long ci = cell_of[k] % nx, cj = cell_of[k] / nx;
    double best2 = std::numeric_limits<double>::infinity();
    for (long ring = 0; ring <= max_ring; ++ring) {
      for (long b = cj - ring; b <= cj + ring; ++b) {
        if (b < 0 || b >= ny) continue;
        const bool edge_row = (b == cj - ring || b == cj + ring);
        for (long a = ci - ring; a <= ci + ring; a += (edge_row || ring == 0) ? 1 : 2 * ring) {
          if (a < 0 || a >= nx) continue;
          const auto c = static_cast<std::size_t>(b * nx + a);
          for (std::size_t s = start[c]; s < start[c + 1]; ++s) {
            const std::size_t j = sorted[s];
            const double dx = x[j] - x[i], dy = y[j] - y[i], d2 = dx * dx + dy * dy;
            if (d2 > 0 && d2 < best2) best2 = d2;  // coincident points do not count
          }
        }
      }
      // Points in further rings are at least ring * cell away.
      const double reach = static_cast<double>(ring) * cell;
      if (best2 <= reach * reach) break;
    }
    if (std::isfinite(best2)) nearest.push_back(std::sqrt(best2));
  }
  if (nearest.empty()) return 0;
  auto mid = nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2);
  std::nth_element(nearest.begin(), mid, nearest.end());
  return *mid;
}

}  // namespace spsph::io
