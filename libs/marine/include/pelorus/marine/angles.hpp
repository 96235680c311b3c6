// Angle helpers shared by the vessel model, autopilot, guidance and SB-MPC.
//
// Every heading/course in Pelorus is radians, clockwise from north (NED), and
// errors between two angles must take the short way round across +-pi; doing
// this in one place avoids the classic 359 deg -> 1 deg wrap bugs.
#pragma once

#include <cmath>
#include <numbers>

namespace pelorus::marine {

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to [-pi, pi).
inline double wrap_to_pi(double a) {
  // Fast path: almost every call is within one turn of the range (angle sums and
  // differences); fmod keeps it O(1) for huge inputs.
  if (a >= -kPi && a < kPi) return a;
  if (a >= kPi && a < 3.0 * kPi) return a - 2.0 * kPi;
  if (a < -kPi && a >= -3.0 * kPi) return a + 2.0 * kPi;
  double w = std::fmod(a + kPi, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  return w - kPi;
}

/// Wraps an angle to [0, 2 pi).
inline double wrap_to_2pi(double a) {
  double w = std::fmod(a, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  return w;
}

/// Shortest signed difference a - b, in [-pi, pi). Positive = a is to starboard of b.
inline double angle_diff(double a, double b) {
  return wrap_to_pi(a - b);
}

inline constexpr double deg2rad(double d) {
  return d * (kPi / 180.0);
}
inline constexpr double rad2deg(double r) {
  return r * (180.0 / kPi);
}
inline constexpr double knots2mps(double kn) {
  return kn * (1852.0 / 3600.0);
}
inline constexpr double mps2knots(double mps) {
  return mps * (3600.0 / 1852.0);
}

}  // namespace pelorus::marine
