// The cost-kernel variants (CostKernel: portable, SSE2, AVX2) against the scalar reference
// loop: every decision field bit for bit, on randomised encounters that reach every term
// (collision inside d_safe_i, COLREGs, transitional, stand-on), with and without the skip
// test (a d_close that makes it inexact is turned off), 9 and 1 branches, LOS and course
// hold, one and two threads.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc {
namespace {

bool same(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// Empty when equal, else the first field that differs.
std::string diff(const Decision& a, const Decision& b) {
  if (a.active != b.active || a.mode != b.mode || a.chosen != b.chosen ||
      !same(a.course_offset_rad, b.course_offset_rad) || !same(a.speed_factor, b.speed_factor))
    return "command";
  if (a.behaviours.size() != b.behaviours.size()) return "behaviour count";
  for (size_t k = 0; k < a.behaviours.size(); ++k) {
    const BehaviourCost &x = a.behaviours[k], &y = b.behaviours[k];
    if (!same(x.total, y.total) || !same(x.collision, y.collision) || !same(x.colregs, y.colregs) ||
        !same(x.transitional, y.transitional) || !same(x.effort, y.effort) ||
        !same(x.grounding, y.grounding) || x.worst_obstacle != y.worst_obstacle ||
        x.worst_valid != y.worst_valid)
      return "behaviour " + std::to_string(k);
  }
  if (a.obstacles.size() != b.obstacles.size()) return "obstacle count";
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleDiag &x = a.obstacles[i], &y = b.obstacles[i];
    if (x.id != y.id || x.situation != y.situation || !same(x.cpa_m, y.cpa_m) ||
        !same(x.tcpa_s, y.tcpa_s) || !same(x.cost, y.cost) || x.stand_on != y.stand_on)
      return "obstacle " + std::to_string(i);
  }
  return {};
}

struct Case {
  marine::LosGuidance path;
  DecisionInput in;
};

// Own ship near the first leg of a random path; 1-10 vessels at 50-1800 m (some inside
// d_safe), random course and speed (some below min_obstacle_speed), random length.
Case make(std::mt19937_64& rng, double top_speed, bool los) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double u = (0.3 + 0.7 * uni(rng)) * top_speed;
  std::vector<marine::Waypoint> wps{{0, 0, u}};
  double n = 0, e = 0, course = 0;
  for (int l = 0; l < 3; ++l) {
    const double len = 500 + 2500 * uni(rng);
    n += len * std::cos(course);
    e += len * std::sin(course);
    wps.push_back({n, e, u});
    course += (uni(rng) - 0.5) * kPi;
  }
  Case c{marine::LosGuidance(wps, marine::LosParams{}), {}};
  c.in.own.north = 200 * uni(rng);
  c.in.own.east = (uni(rng) - 0.5) * 120;
  c.in.own.heading = (uni(rng) - 0.5) * 0.6;
  c.in.own.u = u;
  c.in.hold = {0.0, u};
  if (los) c.in.los = &c.path;
  const int no = 1 + int(uni(rng) * 10);
  for (int i = 0; i < no; ++i) {
    ObstacleInput o;
    o.id = uint64_t(i + 1);
    const double r = 50 + 1750 * uni(rng), b = (uni(rng) - 0.5) * 2 * kPi;
    o.north_m = c.in.own.north + r * std::cos(b);
    o.east_m = c.in.own.east + r * std::sin(b);
    o.course_rad = (uni(rng) - 0.5) * 2 * kPi;
    o.speed_mps = uni(rng) < 0.1 ? 0.1 * uni(rng) : 1 + 9 * uni(rng);
    o.sigma_speed_mps = 0.3 * uni(rng);
    o.sigma_course_rad = 0.1 * uni(rng);
    o.length_m = 40 * uni(rng);
    o.loss_factor = uni(rng) < 0.2 ? uni(rng) : 1.0;
    c.in.obstacles.push_back(o);
  }
  return c;
}

TEST(sbmpc_kernel, EveryVariantGivesTheReferenceDecision) {
  const marine::VesselParams vp = marine::telemetron_params();
  const double top = marine::VesselModel(vp).max_surge_speed();
  std::vector<Params> variants(4);
  variants[1].branches = 1;
  variants[2].threads = 2;
  variants[3].d_close_m = 200;  // chord too long for the skip test: every interval evaluated
  std::vector<CostKernel> kernels;
  for (CostKernel k : {CostKernel::kPortable, CostKernel::kSse2, CostKernel::kAvx2})
    if (Sbmpc(Params{}, vp).set_cost_kernel(k)) kernels.push_back(k);
  ASSERT_FALSE(kernels.empty());
  std::mt19937_64 rng(20261217);
  int compared = 0, coll = 0, colregs = 0, trans = 0, stand_on = 0;
  for (int c = 0; c < 160; ++c) {
    const Params& p = variants[size_t(c) % variants.size()];
    Case cs = make(rng, top, c % 8 != 7);
    Sbmpc ref(p, vp);
    ASSERT_TRUE(ref.set_cost_kernel(CostKernel::kReference));
    std::vector<Sbmpc> fast;
    fast.reserve(kernels.size());
    for (CostKernel k : kernels) {
      fast.emplace_back(p, vp);
      ASSERT_TRUE(fast.back().set_cost_kernel(k));
    }
    // Three decisions in a row: the last command feeds the effort and transitional terms.
    for (int step = 0; step < 3; ++step) {
      const Decision r = ref.decide(cs.in);
      for (const BehaviourCost& b : r.behaviours) {
        coll += b.collision > 0;
        colregs += b.colregs > 0;
        trans += b.transitional > 0;
      }
      for (const ObstacleDiag& o : r.obstacles) stand_on += o.stand_on;
      for (size_t v = 0; v < fast.size(); ++v) {
        const std::string d = diff(fast[v].decide(cs.in), r);
        ASSERT_EQ(d, "") << "case " << c << " step " << step << " kernel " << int(kernels[v]);
        ++compared;
      }
    }
  }
  // Every term was reached (else the comparison proves little).
  EXPECT_GT(coll, 0);
  EXPECT_GT(colregs, 0);
  EXPECT_GT(trans, 0);
  EXPECT_GT(stand_on, 0);
  std::printf(
      "compared %d decisions (%zu kernels); behaviours with collision %d, COLREGs %d, "
      "transitional %d; stand-on roles %d\n",
      compared, kernels.size(), coll, colregs, trans, stand_on);
}

}  // namespace
}  // namespace pelorus::sbmpc
