// Motion and measurement models shared by the radar trackers (paper Sec. II,
// eqs. (1)-(2)): plugins/ipda and plugins/jipda use these and no copy of them.
//
// State order is the paper's x = (p_N, v_N, p_E, v_E); the plugin reorders to
// the Tracks message's (north, east, v_north, v_east) only at its output.
// The measurement model converts the radar's polar noise (range, true bearing
// clockwise from north) to a NED covariance, as Sec. II-B prescribes instead
// of a fixed Cartesian covariance.
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace pelorus::tracking {

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;
using Mat4 = Eigen::Matrix4d;
using Mat24 = Eigen::Matrix<double, 2, 4>;
using Mat42 = Eigen::Matrix<double, 4, 2>;

// F_j of eq. (1) for the actual time T between scans.
inline Mat4 ncv_transition(double T) {
  Mat4 F = Mat4::Identity();
  F(0, 1) = T;
  F(2, 3) = T;
  return F;
}

// Q_j of eq. (1): blockdiag(Q1, Q1), Q1 = q [[T^4/4, T^3/2], [T^3/2, T^2]].
inline Mat4 ncv_process_noise(double T, double q) {
  Mat4 Q = Mat4::Zero();
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T;
  for (int b = 0; b < 4; b += 2) {
    Q(b, b) = q * T4 / 4.0;
    Q(b, b + 1) = Q(b + 1, b) = q * T3 / 2.0;
    Q(b + 1, b + 1) = q * T2;
  }
  return Q;
}

// H of eq. (2): picks (p_N, p_E).
inline Mat24 position_matrix() {
  Mat24 H = Mat24::Zero();
  H(0, 0) = 1.0;
  H(1, 2) = 1.0;
  return H;
}

// Covariance in (north, east) of a point at range r and true bearing theta
// with independent polar noise: J diag(sr^2, sb^2) J^T, J = d(N,E)/d(r,theta).
inline Mat2 polar_to_ned_covariance(double r, double theta, double sigma_r, double sigma_b) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double vr = sigma_r * sigma_r, vt = r * r * sigma_b * sigma_b;
  Mat2 R;
  R(0, 0) = vr * c * c + vt * s * s;
  R(1, 1) = vr * s * s + vt * c * c;
  R(0, 1) = R(1, 0) = (vr - vt) * s * c;
  return R;
}

// Same, for a point given in NED relative to the antenna. A point on the
// antenna itself gets the range noise in every direction.
inline Mat2 polar_to_ned_covariance_at(double d_north, double d_east, double sigma_r,
                                       double sigma_b) {
  const double r = std::hypot(d_north, d_east);
  if (r < 1e-9) return Mat2::Identity() * sigma_r * sigma_r;
  return polar_to_ned_covariance(r, std::atan2(d_east, d_north), sigma_r, sigma_b);
}

// chi^2 (2 dof) quantile for gate probability P_G: gamma = -2 ln(1 - P_G).
inline double gate_threshold_2dof(double p_gate) {
  return -2.0 * std::log1p(-p_gate);
}

}  // namespace pelorus::tracking
