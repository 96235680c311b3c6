// The IMM motion model (motion_model: imm): the mixing and moment-matching steps of
// libs/tracking/imm.hpp, and the tracker with two NCV modes -- it must reduce to the NCV
// tracker when both modes are the same model, keep mode probabilities a distribution, and move
// probability to the manoeuvring mode while the target turns.
#include "pelorus/tracking/imm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "pelorus/ipda/tracker.hpp"
#include "test_scenes.hpp"

using namespace pelorus::ipda;
namespace tr = pelorus::tracking;

namespace {

using test::kSec;

Mat4 random_spd(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Mat4 A;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = n(rng);
  return A * A.transpose() + Mat4::Identity();
}

Plot plot_at(double n, double e) {
  return test::plot_at(n, e, 5.0, 0.5);
}

TrackerParams base_params() {
  TrackerParams p = test::base_params(5.0, 0.5);
  p.process_noise = 0.01;
  return p;
}

// A target at 5 m/s that runs straight for `straight` scans, then turns at `omega` rad/s,
// plots with seeded Gaussian noise every 2.8 s, one clutter plot per scan far away.
std::vector<Scan> turning_target(int straight, int turning, double omega, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::uniform_real_distribution<double> far(2000.0, 3000.0);
  std::vector<Scan> scans;
  double n = 400.0, e = 0.0, course = std::numbers::pi / 2.0;
  const double T = 2.8, v = 5.0;
  for (int k = 0; k < straight + turning; ++k) {
    Scan s;
    s.stamp_ns = static_cast<int64_t>(std::llround((10.0 + k * T) * kSec));
    s.plots = {plot_at(n + noise(rng), e + noise(rng)), plot_at(far(rng), far(rng))};
    scans.push_back(s);
    if (k >= straight) course += omega * T;
    n += v * T * std::cos(course);
    e += v * T * std::sin(course);
  }
  return scans;
}

}  // namespace

TEST(ipda_imm, MixingKeepsADistributionAndIdenticalModesUnchanged) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = u(rng);
    const std::array<double, 2> mu{a, 1.0 - a};
    const auto pi = tr::imm_transition_2(0.5 * u(rng));
    const Vec4 x = Vec4::Random();
    const Mat4 P = random_spd(rng);
    std::array<double, 2> c{};
    std::array<Vec4, 2> x0;
    std::array<Mat4, 2> P0;
    tr::imm_mix<2>(mu, pi, {x, x}, {P, P}, &c, &x0, &P0);
    EXPECT_NEAR(c[0] + c[1], 1.0, 1e-12);
    for (int m = 0; m < 2; ++m) {
      EXPECT_GE(c[m], 0.0);
      EXPECT_TRUE(x0[m].isApprox(x, 1e-12));
      EXPECT_TRUE(P0[m].isApprox(P, 1e-12));
    }
    // Different modes: each mixed condition lies between the two, weighted by mu_{i|j}.
    const Vec4 y = x + Vec4::Random();
    tr::imm_mix<2>(mu, pi, {x, y}, {P, P}, &c, &x0, &P0);
    for (int j = 0; j < 2; ++j) {
      const double w1 = pi[1][j] * mu[1] / c[j];
      EXPECT_TRUE(x0[j].isApprox((1.0 - w1) * x + w1 * y, 1e-12));
    }
  }
}

TEST(ipda_imm, MomentMatchingAddsTheSpreadOfTheMeans) {
  const std::array<double, 2> mu{0.25, 0.75};
  const Vec4 a(0, 0, 0, 0), b(4, 0, 0, 0);
  const Mat4 I = Mat4::Identity();
  Vec4 x;
  Mat4 P;
  tr::moment_match<2>(mu, {a, b}, {I, 2.0 * I}, &x, &P);
  EXPECT_NEAR(x(0), 3.0, 1e-12);
  // Var along north: 0.25 * 1 + 0.75 * 2 + 0.25 * 9 + 0.75 * 1 = 4.75.
  EXPECT_NEAR(P(0, 0), 4.75, 1e-12);
  EXPECT_NEAR(P(1, 1), 1.75, 1e-12);
  EXPECT_NEAR(P(0, 1), 0.0, 1e-12);
}

TEST(ipda_imm, EqualModesReduceToTheNcvTracker) {
  TrackerParams ncv = base_params();
  TrackerParams imm = ncv;
  imm.motion_model = "imm";
  imm.imm_process_noise_high = ncv.process_noise;
  imm.imm_switch_probability = 0.2;
  Tracker a(ncv), b(imm);
  size_t compared = 0;
  for (const Scan& s : turning_target(10, 10, 0.08, 3)) {
    const ScanResult ra = a.process(s), rb = b.process(s);
    ASSERT_EQ(ra.confirmed.size(), rb.confirmed.size());
    ASSERT_EQ(ra.preliminary.size(), rb.preliminary.size());
    for (size_t i = 0; i < ra.confirmed.size(); ++i) {
      const TrackEstimate &ta = ra.confirmed[i], &tb = rb.confirmed[i];
      EXPECT_EQ(ta.id, tb.id);
      EXPECT_NEAR(ta.existence, tb.existence, 1e-9);
      EXPECT_LT((ta.x - tb.x).norm(), 1e-6);
      EXPECT_LT((ta.P - tb.P).norm(), 1e-6 * (1.0 + ta.P.norm()));
      ++compared;
    }
  }
  EXPECT_GT(compared, 10u);
}

TEST(ipda_imm, ModeProbabilityRisesInATurn) {
  TrackerParams imm = base_params();
  imm.process_noise = 0.001;
  imm.motion_model = "imm";
  imm.imm_process_noise_high = 1.0;
  imm.imm_switch_probability = 0.05;
  Tracker ti(imm);
  const int straight = 15, turning = 8;
  const std::vector<Scan> scans = turning_target(straight, turning, 0.12, 5);
  double mu_straight = 0.0, mu_turn = 0.0;
  int n_straight = 0, n_turn = 0;
  for (size_t k = 0; k < scans.size(); ++k) {
    const ScanResult ri = ti.process(scans[k]);
    for (const TrackEstimate& t : ri.confirmed) {
      EXPECT_GE(t.manoeuvre_probability, 0.0);
      EXPECT_LE(t.manoeuvre_probability, 1.0);
      if (k >= 8 && static_cast<int>(k) < straight) {
        mu_straight += t.manoeuvre_probability;
        ++n_straight;
      } else if (static_cast<int>(k) >= straight + 2) {
        mu_turn += t.manoeuvre_probability;
        ++n_turn;
      }
    }
  }
  ASSERT_GT(n_straight, 0);
  ASSERT_GT(n_turn, 0);
  EXPECT_LT(mu_straight / n_straight, 0.5 * (mu_turn / n_turn));
}
