#pragma once
// Tick marks for the picture's axes and colour bar (ParticleRender): multiples of a "nice" step
// (1, 2 or 5 times a power of ten), labelled with just enough digits to tell neighbours apart.

#include <string>
#include <vector>

namespace spsph::io::detail {

struct AxisTicks {
  double step = 0;
  std::vector<double> values;  // ascending, inside [lo, hi]
};

/// The multiples of the smallest nice step that gives at most `max_count` (>= 2) ticks in
/// [lo, hi]; ends within 1e-9 steps count as inside. Empty unless lo < hi and hi - lo is finite.
AxisTicks nice_ticks(double lo, double hi, int max_count);

/// `value` with as many decimals as `step` needs ("0.2", "15", "-2.5e-4" style for magnitudes
/// below 1e-3 or from 1e5 on); exact zero as "0".
std::string tick_label(double value, double step);

}  // namespace spsph::io::detail
