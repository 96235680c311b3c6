// Private helper: cheap rotation of a (cos, sin) pair by a small angle, shared by
// the RK4 stepper and the predictor so both give the same numbers.
#pragma once

#include <cmath>

namespace pelorus::marine::detail {

// Rotates (c0, s0) = (cos psi, sin psi) by d. The Taylor series to d^7 is exact
// to ~1e-11 for |d| <= 0.3 (0.6 rad/s over 0.5 s) and replaces the sin/cos pairs
// of the RK4 stages, the largest cost of the integration loop.
inline void rotate(double c0, double s0, double d, double& c, double& s) {
  if (std::abs(d) > 0.3) {
    const double cd = std::cos(d), sd = std::sin(d);
    c = c0 * cd - s0 * sd;
    s = s0 * cd + c0 * sd;
    return;
  }
  const double d2 = d * d;
  const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
  const double sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0))));
  c = c0 * cd - s0 * sd;
  s = s0 * cd + c0 * sd;
}

}  // namespace pelorus::marine::detail
