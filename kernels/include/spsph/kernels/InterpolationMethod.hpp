#pragma once
// The node <-> stress-point interpolation of Stress-Particle SPH (thesis Section 4.8.3): Average,
// Eqs. (4.123)-(4.124); SPH-CSPM (Shepard), Eqs. (4.125)-(4.126), the thesis's choice; linear MLS,
// Eqs. (4.127)-(4.137). The solver applies them through precomputed weights
// (InterpolationWeights.hpp).

#include <stdexcept>

namespace spsph {

enum class InterpolationMethod {
  Average,  // average_interpolate, Eqs. (4.123)-(4.124)
  Shepard,  // shepard_interpolate, Eqs. (4.125)-(4.126)
  Mls,      // mls_interpolate, Eqs. (4.127)-(4.137)
};

/// "average", "shepard", "mls".
inline const char* to_string(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::Average:
      return "average";
    case InterpolationMethod::Shepard:
      return "shepard";
    case InterpolationMethod::Mls:
      return "mls";
  }
  throw std::invalid_argument("unknown interpolation method");
}

}  // namespace spsph
