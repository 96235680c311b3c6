// Each SB-MPC cost term against numbers computed by hand (see the comments), and
// the composition of H^k in a geometry simple enough to compute exactly.
// Frame NED: x north, y east, positive course offset = starboard.
#include "pelorus/sbmpc/cost.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc {
namespace {

TEST(sbmpc_cost_collision, RiskMatchesHandComputation) {
  Params p;  // p = 1, q = 4
  // (190/100)^4 / 50 = 13.0321 / 50
  EXPECT_NEAR(collision_risk(p, 100, 50, 190), 13.0321 / 50, 1e-12);
  // outside the safety radius: no risk at all
  EXPECT_EQ(collision_risk(p, 190.001, 50, 190), 0.0);
  EXPECT_NEAR(collision_risk(p, 190, 50, 190), 1.0 / 50, 1e-15);  // boundary included
  // time floor (5 s) keeps t = 0 finite: (190/95)^4 / 5 = 16/5
  EXPECT_NEAR(collision_risk(p, 95, 0.0, 190), 16.0 / 5, 1e-12);
  // distance floor 1 m
  EXPECT_NEAR(collision_risk(p, 0.0, 10, 190), std::pow(190.0, 4) / 10, 1e-3);
  p.p = 2;
  p.q = 2;
  EXPECT_NEAR(collision_risk(p, 100, 10, 200), 4.0 / 100, 1e-15);
}

TEST(sbmpc_cost_collision, CostScalesWithRelativeSpeedSquared) {
  Params p;
  p.k_coll = 0.5;
  EXPECT_DOUBLE_EQ(collision_cost(p, 100.0), 50.0);  // |v_rel| = 10 m/s
}

TEST(sbmpc_cost_collision, IntervalCpaFindsMinimumBetweenSamples) {
  // A fast crossing: 100 m abeam at mid-interval, both samples 111.8 m away.
  IntervalCpa c = interval_cpa(100, -50, 100, 50);
  EXPECT_NEAR(c.s, 0.5, 1e-15);
  EXPECT_NEAR(c.d, 100.0, 1e-12);
  c = interval_cpa(300, 0, 200, 0);  // still closing at the end: s = 1
  EXPECT_DOUBLE_EQ(c.s, 1.0);
  EXPECT_DOUBLE_EQ(c.d, 200.0);
  c = interval_cpa(50, 0, 50, 0);  // no relative motion
  EXPECT_DOUBLE_EQ(c.s, 0.0);
  EXPECT_DOUBLE_EQ(c.d, 50.0);
}

TEST(sbmpc_cost_effort, StarboardCheaperThanPortNED) {
  Params p;                                // K_P 10.5, K_DP 0.5, K_CHI 1.5/10.5, K_DCHI 0.5/0.9
  const double a = 30 * kDeg, a2 = a * a;  // 0.27416
  // starboard 30 deg at half speed from (0, 1): 10.5*0.25 + 1.5 a^2 + 0.5*0.25 + 0.5 a^2
  EXPECT_NEAR(effort_cost(p, a, 0.5, 0, 1), 2.625 + 1.5 * a2 + 0.125 + 0.5 * a2, 1e-12);
  // port 30 deg at full speed: 10.5 a^2 + 0.9 a^2
  EXPECT_NEAR(effort_cost(p, -a, 1.0, 0, 1), 10.5 * a2 + 0.9 * a2, 1e-12);
  EXPECT_LT(effort_cost(p, a, 1, 0, 1), effort_cost(p, -a, 1, 0, 1));
  // going back from starboard 30 to 0 is a change to port: K_DCHI_P
  EXPECT_NEAR(effort_cost(p, 0, 1, a, 1), 0.9 * a2, 1e-12);
  EXPECT_DOUBLE_EQ(effort_cost(p, 0, 1, 0, 1), 0.0);
  // stop: K_P + K_DP
  EXPECT_NEAR(effort_cost(p, 0, 0, 0, 1), 10.5 + 0.5, 1e-12);
}

TEST(sbmpc_cost_effort, OffsetsAreRadiansNotDegrees) {
  // A deg/rad mix-up would make a 15 deg offset cost 1.5 * 225 instead of 1.5 * 0.0685.
  Params p;
  EXPECT_LT(effort_cost(p, 15 * kDeg, 1, 15 * kDeg, 1), 0.2);
}

TEST(sbmpc_cost_effort, FirstAlterationMustBeReadilyApparentNED) {
  Params p;  // k_apparent 1, 30 deg
  const double a = 15 * kDeg;
  EXPECT_NEAR(effort_cost(p, a, 1, 0, 1), 1.5 * a * a + 0.5 * a * a + 1.0, 1e-12);
  EXPECT_NEAR(effort_cost(p, -a, 1, 0, 1), 10.5 * a * a + 0.9 * a * a + 1.0, 1e-12);
  // not when the manoeuvre is already under way, nor for 30 deg and more
  EXPECT_NEAR(effort_cost(p, a, 1, 30 * kDeg, 1), 1.5 * a * a + 0.9 * a * a, 1e-12);
  const double b = 30 * kDeg;
  EXPECT_NEAR(effort_cost(p, b, 1, 0, 1), 2.0 * b * b, 1e-12);
}

TEST(sbmpc_cost_grounding, RiskAndMapGeometry) {
  Params p;  // G 1000, d_g 100 m, q_g 4, p 1
  EXPECT_NEAR(grounding_risk(p, 50, 20), 1000.0 * 16 / 20, 1e-9);
  EXPECT_EQ(grounding_risk(p, 100.5, 20), 0.0);
  GroundingMap m({{{0, 0}, {0, 100}, {100, 100}, {100, 0}}});  // square, NED
  EXPECT_EQ(m.distance(50, 50, 100), 0.0);                     // inside
  EXPECT_NEAR(m.distance(150, 50, 100), 50.0, 1e-12);          // 50 m north of it
  EXPECT_TRUE(std::isinf(m.distance(500, 50, 100)));           // beyond the limit: skipped
  EXPECT_TRUE(m.crosses(-10, 50, 110, 50));
  EXPECT_FALSE(m.crosses(-10, 150, 110, 150));
  EXPECT_THROW(GroundingMap({{{0, 0}, {1, 1}}}), std::invalid_argument);
}

TEST(sbmpc_cost_branches, NineBranchesAsSectionIIIDStarboardWiderNED) {
  Params p;
  Branch b[9];
  // sigma_u 0.3 < 2, sigma_chi 0.5 > 0.31 limit
  ASSERT_EQ(obstacle_branches(p, 5.0, 1.0, 0.3, 0.5, b), 9);
  const double us[3] = {5.0 - 1.0 - 0.3, 5.0, 5.0 + 0.1 + 0.3};
  const double cs[3] = {1.0 - 1 * kDeg - 0.31, 1.0, 1.0 + 5 * kDeg + 0.31};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(b[a * 3 + c].speed_mps, us[a], 1e-12) << a << c;
      EXPECT_NEAR(b[a * 3 + c].course_rad, cs[c], 1e-12) << a << c;
    }
  // Slow obstacle: the slower branch is clamped at 0, never negative.
  obstacle_branches(p, 0.5, 0, 0.1, 0.01, b);
  EXPECT_EQ(b[0].speed_mps, 0.0);
  p.branches = 1;
  ASSERT_EQ(obstacle_branches(p, 5.0, 1.0, 0.3, 0.5, b), 1);
  EXPECT_EQ(b[0].speed_mps, 5.0);
}

// The own ship at rest with zero desired speed stays exactly at the origin, heading
// north, for the nominal behaviour; the obstacle passes 100 m east of it heading south
// at 5 m/s, CPA at t = 200 s (a cost sample). By hand (K_coll = 1):
//   c R = 1 * 5^2 * (185.2/100)^4 / 200 = 1.47048...
//   mu  = kappa = 3 (obstacle on starboard, crossing/head-on, within d_close)
//   tau = 0, f = 0 (nominal from nominal), g = 0  ->  H = cR + 3
class sbmpc_cost_exact : public ::testing::Test {
 protected:
  Params params() {
    Params p;
    p.branches = 1;
    p.min_age_s = 0;
    p.k_coll = 1.0;  // keeps the hand computation below readable
    return p;
  }
  DecisionInput input(double loss = 1.0) {
    DecisionInput in;
    in.hold = {0.0, 0.0};
    ObstacleInput o;
    o.id = 1;
    o.north_m = 1000;
    o.east_m = 100;
    o.speed_mps = 5;
    o.course_rad = kPi;
    o.loss_factor = loss;
    in.obstacles.push_back(o);
    return in;
  }
};

TEST_F(sbmpc_cost_exact, NominalBehaviourCostMatchesHandComputation) {
  Sbmpc mpc(params(), marine::telemetron_params());
  const Decision& d = mpc.decide(input());
  ASSERT_TRUE(d.active);
  const BehaviourCost& b = d.behaviours[mpc.nominal_index()];
  const double cr = 25.0 * std::pow(185.2 / 100.0, 4) / 200.0;
  EXPECT_NEAR(b.collision, cr, 1e-6);
  EXPECT_DOUBLE_EQ(b.colregs, 3.0);
  EXPECT_DOUBLE_EQ(b.transitional, 0.0);
  EXPECT_DOUBLE_EQ(b.effort, 0.0);
  EXPECT_DOUBLE_EQ(b.grounding, 0.0);
  EXPECT_NEAR(b.total, cr + 3.0, 1e-6);
  EXPECT_EQ(b.worst_obstacle, 1u);
  ASSERT_EQ(d.obstacles.size(), 1u);
  EXPECT_EQ(d.obstacles[0].situation, Situation::kHeadOn);
}

TEST_F(sbmpc_cost_exact, LossFactorScalesOnlyTheCollisionPart) {
  Sbmpc mpc(params(), marine::telemetron_params());
  const Decision& d = mpc.decide(input(0.5));
  const BehaviourCost& b = d.behaviours[mpc.nominal_index()];
  const double cr = 25.0 * std::pow(185.2 / 100.0, 4) / 200.0;
  EXPECT_NEAR(b.collision, 0.5 * cr, 1e-6);
  EXPECT_NEAR(b.total, 0.5 * cr + 3.0, 1e-6);
}

TEST_F(sbmpc_cost_exact, LengthWidensSafetyRadius) {
  Sbmpc mpc(params(), marine::telemetron_params());
  auto in = input();
  in.obstacles[0].length_m = 20;  // d_safe_i = 185.2 + 10
  const Decision& d = mpc.decide(in);
  EXPECT_NEAR(d.behaviours[mpc.nominal_index()].collision,
              25.0 * std::pow(195.2 / 100.0, 4) / 200.0, 1e-6);
}

TEST_F(sbmpc_cost_exact, ColregsCostOnlyInsideDClose) {
  Params p = params();
  p.d_safe_m = 100;
  p.d_close_m = 150;
  Sbmpc mpc(p, marine::telemetron_params());
  auto in = input();
  in.obstacles[0].east_m = 160;  // CPA 160 m: never inside d_close
  EXPECT_DOUBLE_EQ(mpc.decide(in).behaviours[mpc.nominal_index()].colregs, 0.0);
  in.obstacles[0].east_m = 120;  // CPA 120 m: inside d_close around t = 200 s
  EXPECT_DOUBLE_EQ(mpc.decide(in).behaviours[mpc.nominal_index()].colregs, 3.0);
}

TEST(sbmpc_params, RejectsDegreesWhereRadiansExpected) {
  Params p;
  p.phi_ah_rad = 68.5;  // degrees by mistake
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = Params{};
  p.d_close_m = 100;  // < d_safe
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = Params{};
  p.branches = 3;
  EXPECT_THROW(validate(p), std::invalid_argument);
  EXPECT_NO_THROW(validate(Params{}));
}

}  // namespace
}  // namespace pelorus::sbmpc
