#pragma once
// d'Alembert solution of the 1D elastic bar of Section 5.2 (Dyka et al. 1995/1997 set-up): a bar of
// length L with free ends, the left quarter moving at v0 and the rest at rest, zero initial stress.
// With V the even, 2L-periodic extension of the initial velocity (free ends reflect stress with a
// sign change, velocity without):
//   v(x, t) = [V(x - ct) + V(x + ct)] / 2,   sigma(x, t) = rho c [V(x + ct) - V(x - ct)] / 2.

#include <cmath>

namespace spsph::test {

struct BarAnalytic {
  double length, v0, rho, c;

  double initial_velocity_extension(double x) const {
    double y = std::fmod(x, 2 * length);
    if (y < 0) y += 2 * length;
    if (y > length) y = 2 * length - y;  // even extension about x = L
    return y < length / 4 ? v0 : 0.0;
  }
  double velocity(double x, double t) const {
    return 0.5 * (initial_velocity_extension(x - c * t) + initial_velocity_extension(x + c * t));
  }
  double stress(double x, double t) const {
    return 0.5 * rho * c * (initial_velocity_extension(x + c * t) - initial_velocity_extension(x - c * t));
  }
};

}  // namespace spsph::test
