#include "AxisTicks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>

namespace spsph::io::detail {

namespace {

constexpr double tolerance = 1e-9;  // relative: rounding in lo / step must not drop an end tick

/// The smallest of 1, 2, 5 times a power of ten that is >= raw (> 0).
double nice_step(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double mantissa : {1.0, 2.0, 5.0})
    if (raw <= mantissa * power * (1 + tolerance)) return mantissa * power;
  return 10 * power;
}

/// The nice step after `step` (1 -> 2 -> 5 -> 10).
double next_nice_step(double step) { return nice_step(step * (1 + 10 * tolerance)); }

/// The multiples of `step` in [lo, hi], as the first and last multiplier.
std::pair<double, double> multiples(double lo, double hi, double step) {
  return {std::ceil(lo / step - tolerance), std::floor(hi / step + tolerance)};
}

/// "1.5e+05" as "1.5e5", "2e-04" as "2e-4".
std::string compact_exponent(const std::string& text) {
  const auto e = text.find('e');
  if (e == std::string::npos) return text;
  std::string mantissa = text.substr(0, e), exponent = text.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return mantissa + "e" + sign + exponent;
}

}  // namespace

AxisTicks nice_ticks(double lo, double hi, int max_count) {
  AxisTicks ticks;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return ticks;
  max_count = std::max(max_count, 2);
  // Below span / (max_count + 1) there would be more than max_count multiples in any case.
  ticks.step = nice_step(span / (max_count + 1));
  auto [first, last] = multiples(lo, hi, ticks.step);
  while (last - first + 1 > max_count) {
    ticks.step = next_nice_step(ticks.step);
    std::tie(first, last) = multiples(lo, hi, ticks.step);
  }
  for (double k = first; k <= last; ++k) {
    const double v = k * ticks.step;
    ticks.values.push_back(std::abs(v) < tolerance * ticks.step ? 0.0 : v);  // no "-0" or 1e-17
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  if (value == 0) return "0";
  char buffer[48];
  const double magnitude = std::max(std::abs(value), step);
  const int step_exponent = static_cast<int>(std::floor(std::log10(step) + tolerance));
  if (magnitude >= 1e5 || magnitude < 1e-3) {
    const int digits = std::max(0, static_cast<int>(std::floor(std::log10(magnitude) + tolerance)) - step_exponent);
    std::snprintf(buffer, sizeof buffer, "%.*e", digits, value);
    return compact_exponent(buffer);
  }
  std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, -step_exponent), value);
  return buffer;
}

}  // namespace spsph::io::detail
