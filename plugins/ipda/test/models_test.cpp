// NCV matrices against the paper's eq. (1) and the converted polar covariance
// against a Monte-Carlo estimate.
#include "pelorus/ipda/models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace pelorus::ipda;

TEST(ipda_models, TransitionMatchesPaperF) {
  const double T = 2.8;  // Table II
  const Mat4 F = ncv_transition(T);
  // F = blockdiag([[1, T], [0, 1]], [[1, T], [0, 1]]) for x = (pN, vN, pE, vE).
  const double expected[4][4] = {{1, T, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, T}, {0, 0, 0, 1}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(F(i, j), expected[i][j]) << i << "," << j;
}

TEST(ipda_models, ProcessNoiseMatchesPaperQ) {
  const double T = 2.8, q = 0.05 * 0.05;
  const Mat4 Q = ncv_process_noise(T, q);
  // Q1 = q [[T^4/4, T^3/2], [T^3/2, T^2]] written out with T = 2.8:
  const double a = q * 61.4656 / 4.0;  // T^4 = 61.4656
  const double b = q * 21.952 / 2.0;   // T^3 = 21.952
  const double c = q * 7.84;           // T^2
  const double expected[4][4] = {{a, b, 0, 0}, {b, c, 0, 0}, {0, 0, a, b}, {0, 0, b, c}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(Q(i, j), expected[i][j], 1e-15) << i << "," << j;
  // Q is the covariance of a constant acceleration a ~ N(0, q) over T: G q G^T.
  Eigen::Vector2d G(T * T / 2.0, T);
  const Eigen::Matrix2d Q1 = q * G * G.transpose();
  EXPECT_NEAR(Q(0, 0), Q1(0, 0), 1e-15);
  EXPECT_NEAR(Q(0, 1), Q1(0, 1), 1e-15);
  EXPECT_NEAR(Q(1, 1), Q1(1, 1), 1e-15);
}

TEST(ipda_models, MatricesUseTheActualInterval) {
  // Two steps of T/2 give the same mean propagation as one of T.
  const Mat4 F = ncv_transition(1.0) * ncv_transition(1.5);
  EXPECT_TRUE(F.isApprox(ncv_transition(2.5)));
  EXPECT_TRUE(ncv_process_noise(0.0, 1.0).isZero());
}

TEST(ipda_models, PositionMatrixPicksNorthEast) {
  const Vec4 x(10.0, 1.0, -5.0, 2.0);
  const Vec2 z = position_matrix() * x;
  EXPECT_DOUBLE_EQ(z(0), 10.0);
  EXPECT_DOUBLE_EQ(z(1), -5.0);
}

TEST(ipda_models, ConvertedCovarianceMatchesMonteCarlo) {
  std::mt19937_64 rng(42);
  const double sr = 20.0, sb = 2.3 * std::numbers::pi / 180.0;  // Table II
  for (double r : {300.0, 1500.0, 5000.0}) {
    for (double theta : {0.3, 2.0, -2.5}) {
      std::normal_distribution<double> nr(0.0, sr), nb(0.0, sb);
      const int n = 200000;
      Eigen::Matrix2d acc = Eigen::Matrix2d::Zero();
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      std::vector<Eigen::Vector2d> pts(n);
      for (int i = 0; i < n; ++i) {
        const double rr = r + nr(rng), tt = theta + nb(rng);
        pts[i] = Eigen::Vector2d(rr * std::cos(tt), rr * std::sin(tt));
        mean += pts[i];
      }
      mean /= n;
      for (const auto& p : pts) acc += (p - mean) * (p - mean).transpose();
      acc /= (n - 1);
      const Mat2 R = polar_to_ned_covariance(r, theta, sr, sb);
      // Linearisation error at 2.3 deg is below 1 %; sampling error ~0.5 %.
      const double scale = std::sqrt(R.determinant());
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          EXPECT_NEAR(acc(i, j), R(i, j), 0.03 * scale + 0.02 * std::abs(R(i, j)))
              << "r=" << r << " theta=" << theta << " (" << i << "," << j << ")";
      // And the NED helper gives the same for the same geometry.
      const Mat2 R2 = polar_to_ned_covariance_at(r * std::cos(theta), r * std::sin(theta), sr, sb);
      EXPECT_TRUE(R2.isApprox(R, 1e-12));
    }
  }
}

TEST(ipda_models, ConvertedCovarianceAxes) {
  // Target due north: range noise along north, bearing noise (r sigma_b) along east.
  const Mat2 R = polar_to_ned_covariance(1000.0, 0.0, 20.0, 0.01);
  EXPECT_NEAR(R(0, 0), 400.0, 1e-9);
  EXPECT_NEAR(R(1, 1), 100.0, 1e-9);
  EXPECT_NEAR(R(0, 1), 0.0, 1e-9);
  // Due east: swapped.
  const Mat2 E = polar_to_ned_covariance(1000.0, std::numbers::pi / 2, 20.0, 0.01);
  EXPECT_NEAR(E(0, 0), 100.0, 1e-9);
  EXPECT_NEAR(E(1, 1), 400.0, 1e-9);
}

TEST(ipda_models, GateThresholdIsChiSquare2) {
  EXPECT_NEAR(gate_threshold_2dof(0.99), 9.2103, 1e-4);
  EXPECT_NEAR(gate_threshold_2dof(0.95), 5.9915, 1e-4);
}
