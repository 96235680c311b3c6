// Decisions with the LOS quasi-steady own-ship prediction (Params::own_quasi_steady, the
// default) against the same planner without it (the reference: integrated until the
// steady-state path takes over). Randomised single decisions on random waypoint paths;
// README "Speed" documents the bound this checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc {
namespace {

struct Situation {
  marine::LosGuidance path;
  DecisionInput in;
};

// Own ship near the first leg of a 2-4 leg path with turns up to +-90 deg, 1-10 vessels
// inside d_init with random courses and speeds; seeded, so every run sees the same set.
Situation make(std::mt19937_64& rng, double top_speed) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double u = (0.3 + 0.7 * uni(rng)) * top_speed;
  std::vector<marine::Waypoint> wps{{0, 0, u}};
  double n = 0, e = 0, course = 0;
  const int legs = 2 + int(uni(rng) * 3);
  for (int l = 0; l < legs; ++l) {
    const double len = 500 + 2500 * uni(rng);
    n += len * std::cos(course);
    e += len * std::sin(course);
    wps.push_back({n, e, u});
    course += (uni(rng) - 0.5) * kPi;
  }
  Situation s{marine::LosGuidance(wps, marine::LosParams{}), {}};
  s.in.own.north = 200 * uni(rng);
  s.in.own.east = (uni(rng) - 0.5) * 120;
  s.in.own.heading = (uni(rng) - 0.5) * 0.6;
  s.in.own.u = u;
  const int no = 1 + int(uni(rng) * 10);
  for (int i = 0; i < no; ++i) {
    ObstacleInput o;
    o.id = uint64_t(i + 1);
    const double r = 300 + 1500 * uni(rng), b = (uni(rng) - 0.5) * 2 * kPi;
    o.north_m = s.in.own.north + r * std::cos(b);
    o.east_m = s.in.own.east + r * std::sin(b);
    o.course_rad = (uni(rng) - 0.5) * 2 * kPi;
    o.speed_mps = 1 + 7 * uni(rng);
    o.sigma_speed_mps = 0.2;
    o.sigma_course_rad = 0.05;
    o.length_m = 10;
    s.in.obstacles.push_back(o);
  }
  return s;
}

TEST(sbmpc_speed, QuasiSteadyPredictionKeepsTheDecisions) {
  const marine::VesselParams vp = marine::telemetron_params();
  Params fast_p;  // defaults: quasi-steady on
  Params ref_p = fast_p;
  ref_p.own_quasi_steady = false;
  ASSERT_TRUE(fast_p.own_quasi_steady);
  const double top = marine::VesselModel(vp).max_surge_speed();
  std::mt19937_64 rng(20261217);
  const int n = 300;
  int same = 0, active = 0;
  double worst_regret = 0, sum_regret = 0;
  std::vector<double> dcost;
  for (int c = 0; c < n; ++c) {
    Situation s = make(rng, top);
    s.in.los = &s.path;
    Sbmpc fast(fast_p, vp), ref(ref_p, vp);
    const Decision df = fast.decide(s.in);
    const Decision dr = ref.decide(s.in);
    ASSERT_EQ(df.active, dr.active);
    if (!dr.active) continue;
    ++active;
    ASSERT_EQ(df.behaviours.size(), dr.behaviours.size());
    same += df.chosen == dr.chosen;
    // Regret: what the fast choice costs under the reference prediction, above the
    // reference's own choice (0 when the choice is the same).
    const double regret =
        dr.behaviours[size_t(df.chosen)].total - dr.behaviours[size_t(dr.chosen)].total;
    worst_regret = std::max(worst_regret, std::abs(regret));
    sum_regret += std::abs(regret);
    // Cost differences of the competitive behaviours (within 10 of the reference best):
    // a colliding behaviour's cost grows with 1/d^4, so its absolute change says nothing
    // about the choice.
    const double best = dr.behaviours[size_t(dr.chosen)].total;
    for (size_t k = 0; k < dr.behaviours.size(); ++k)
      if (dr.behaviours[k].total <= best + 10.0)
        dcost.push_back(std::abs(df.behaviours[k].total - dr.behaviours[k].total));
  }
  std::sort(dcost.begin(), dcost.end());
  const auto q = [&](double f) { return dcost[size_t(f * double(dcost.size() - 1))]; };
  std::printf(
      "quasi-steady vs reference prediction: %d active of %d decisions, chosen behaviour "
      "identical in %d (%.1f %%); regret of the fast choice under the reference costs: "
      "mean %.4f, worst %.3f; |H_fast - H_ref| of behaviours within 10 of the best: median "
      "%.2g, p95 %.3g, p99 %.3g, max %.3g\n",
      active, n, same, 100.0 * same / std::max(active, 1), sum_regret / std::max(active, 1),
      worst_regret, q(0.5), q(0.95), q(0.99), q(1.0));
  ASSERT_GT(active, n / 2);
  // Bounds documented in README "Speed".
  EXPECT_GE(double(same), 0.95 * active);
  EXPECT_LE(sum_regret / active, 0.05);
  // A different choice is never worse than the hysteresis margin under the reference.
  EXPECT_LE(worst_regret, Params{}.switch_margin);
}

}  // namespace
}  // namespace pelorus::sbmpc
