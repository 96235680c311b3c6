// Decision-level tests of the SB-MPC core: single decisions and short closed-loop
// runs (libs/marine own ship, constant-velocity obstacles). Own ship starts at the
// origin heading north (NED) at 5 m/s unless stated; "starboard" = positive offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closed_loop.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc {
namespace {

using test::RunResult;
using test::Target;

Target at(double n, double e, double speed, double course_deg, uint64_t id = 1) {
  Target t;
  t.id = id;
  t.n = n;
  t.e = e;
  t.speed = speed;
  t.course = course_deg * kDeg;
  return t;
}

void print(const char* name, const RunResult& r) {
  std::printf(
      "%s: min %.1f m, first manoeuvre t=%.0f s offset %.0f deg u %.1f, max |off| %.0f,"
      " min u %.1f, cross_along %.0f, flip %d\n",
      name, r.min_dist, r.t_first_manoeuvre, r.first_offset / kDeg, r.first_speed_factor,
      r.max_abs_offset / kDeg, r.min_speed_factor, r.cross_along, int(r.side_flip));
}

marine::VesselParams vessel() {
  return marine::telemetron_params();
}

TEST(sbmpc_scenario, HeadOnTurnsToStarboardNED) {
  Sbmpc mpc(Params{}, vessel());
  const RunResult r = test::run_closed_loop(mpc, {at(3000, 0, 5, 180)}, 500);
  print("head-on", r);
  EXPECT_GT(r.first_offset, 0.0);
  EXPECT_FALSE(r.side_flip);
  EXPECT_GE(r.min_dist, Params{}.d_safe_m);
}

TEST(sbmpc_scenario, CrossingFromStarboardGivesWayAsternNED) {
  Sbmpc mpc(Params{}, vessel());
  // Collision course: obstacle heading west at 5 m/s meets the own ship at (1500, 0).
  const RunResult r = test::run_closed_loop(mpc, {at(1500, 1500, 5, 270)}, 500);
  print("crossing from starboard", r);
  EXPECT_TRUE(r.first_offset > 0.0 || r.first_speed_factor < 1.0);
  EXPECT_FALSE(r.side_flip);
  EXPECT_LT(r.cross_along, 0.0);  // passes astern of the obstacle
  EXPECT_GE(r.min_dist, Params{}.d_safe_m);
}

TEST(sbmpc_scenario, CrossingFromPortStandsOnNED) {
  Sbmpc mpc(Params{}, vessel());
  const RunResult r = test::run_closed_loop(mpc, {at(1300, -1300, 5, 90)}, 500);
  print("crossing from port", r);
  // Stand on while the give-way vessel is far, act when it fails to (Rule 17).
  EXPECT_GT(r.t_first_manoeuvre, 0.0);
  EXPECT_GE(r.min_dist, Params{}.d_safe_m * 0.5);
}

// Imazu 4 geometry (own ship stands on): the give-way vessel on the port bow (bearing
// -62 deg, 1834 m) steers only 51 deg off our course, on a collision course. It used to be
// classified "none" (crossing needed > 68.5 deg) and the own ship slowed down at 1.8 km.
// Now it is crossing from port: stand on while it is beyond stand_on_range_m (1000 m),
// act when it fails to (Rule 17).
TEST(sbmpc_scenario, Imazu4FineAngleCrossingFromPortStandsOnNED) {
  Sbmpc mpc(Params{}, vessel());
  const double u = 5.0 / 1.042;  // constant bearing with own 5 m/s (see colregs_test)
  const double b = -62 * kDeg, range = 1834;
  const Target tg = at(range * std::cos(b), range * std::sin(b), u, 51);
  // Closing speed |v_i - v_own| = 4.22 m/s: the range falls below 1000 m after ~198 s.
  const double t_far = (range - Params{}.stand_on_range_m) / 4.3;
  const RunResult r = test::run_closed_loop(mpc, {tg}, 700);
  print("imazu 4 fine-angle crossing from port", r);
  for (size_t k = 0; k * Params{}.sample_time_s < t_far; ++k) {
    EXPECT_EQ(r.offsets[k], 0.0) << "decision " << k;
    EXPECT_EQ(r.speed_factors[k], 1.0) << "decision " << k;
  }
  EXPECT_GT(r.t_first_manoeuvre, t_far);
  EXPECT_FALSE(r.side_flip);
  EXPECT_GE(r.min_dist, Params{}.d_safe_m);
}

TEST(sbmpc_scenario, OvertakingPassesClear) {
  Sbmpc mpc(Params{}, vessel());
  const RunResult r = test::run_closed_loop(mpc, {at(1200, 0, 2, 0)}, 700);
  print("overtaking", r);
  EXPECT_GE(r.min_dist, Params{}.d_safe_m);
}

TEST(sbmpc_scenario, OvertakenKeepsCourseAndSpeed) {
  Sbmpc mpc(Params{}, vessel());
  const RunResult r = test::run_closed_loop(mpc, {at(-1500, -300, 8, 0)}, 300);
  print("overtaken", r);
  EXPECT_DOUBLE_EQ(r.max_abs_offset, 0.0);
  EXPECT_DOUBLE_EQ(r.min_speed_factor, 1.0);
}

// ---- single-decision helpers ----------------------------------------------------------
DecisionInput own_north(double speed = 5) {
  DecisionInput in;
  in.own.u = speed;
  in.hold = {0.0, speed};
  return in;
}
ObstacleInput obst(uint64_t id, double n, double e, double speed, double course_deg,
                   double length = 10) {
  ObstacleInput o;
  o.id = id;
  o.north_m = n;
  o.east_m = e;
  o.speed_mps = speed;
  o.course_rad = course_deg * kDeg;
  o.length_m = length;
  o.sigma_speed_mps = 0.1;
  o.sigma_course_rad = 0.02;
  return o;
}

TEST(sbmpc_pitfall, PermutingObstacleListGivesSameCommand) {
  DecisionInput in = own_north();
  in.obstacles = {obst(7, 1500, 100, 5, 180), obst(3, 1200, 1200, 5, 270),
                  obst(9, 900, -900, 4, 90)};
  std::vector<int> order = {0, 1, 2};
  std::vector<double> ref;
  int ref_chosen = -2;
  do {
    Sbmpc mpc(Params{}, vessel());
    DecisionInput pin = in;
    for (int k = 0; k < 3; ++k) pin.obstacles[k] = in.obstacles[order[k]];
    const Decision& d = mpc.decide(pin);
    std::vector<double> totals;
    for (const auto& b : d.behaviours) totals.push_back(b.total);
    if (ref_chosen == -2) {
      ref_chosen = d.chosen;
      ref = totals;
    }
    EXPECT_EQ(d.chosen, ref_chosen);
    EXPECT_EQ(totals, ref);  // bit-identical, not just close
    ASSERT_EQ(d.obstacles.size(), 3u);
    EXPECT_EQ(d.obstacles[0].id, 3u);  // diagnostics sorted by id
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(sbmpc_pitfall, ActivationDecidedByAllObstacles) {
  for (int first_far : {0, 1}) {
    Sbmpc mpc(Params{}, vessel());
    DecisionInput in = own_north();
    ObstacleInput far = obst(1, 6000, 0, 5, 180), near = obst(2, 1500, 50, 5, 180);
    in.obstacles = first_far ? std::vector{far, near} : std::vector{near, far};
    EXPECT_TRUE(mpc.decide(in).active) << first_far;
  }
  Sbmpc mpc(Params{}, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 6000, 0, 5, 180), obst(2, 2500, 0, 5, 180)};
  EXPECT_FALSE(mpc.decide(in).active);
  // Hysteresis: activate below d_init, stay active up to d_init + d_init_hysteresis.
  in.obstacles[1].north_m = 1800;
  EXPECT_TRUE(mpc.decide(in).active);
  in.obstacles[1].north_m = 1990;
  EXPECT_TRUE(mpc.decide(in).active);
  in.obstacles[1].north_m = 2050;
  EXPECT_FALSE(mpc.decide(in).active);
}

TEST(sbmpc_pitfall, EveryObstacleBranchIsUsed) {
  // Own ship keeps 5 m/s north (a straight line in steady state). For each branch b the
  // obstacle (crossing from starboard, heading west) is placed so that branch b meets
  // the own ship at t = 200 s, making b the worst branch. The 9-branch
  // collision cost must equal the cost of an obstacle sailing exactly branch b's
  // speed and course evaluated alone, and exceed that of every other branch alone.
  Params p;
  Params p1 = p;
  p1.branches = 1;
  const double sig_u = 1.0, sig_c = 0.31, t_hit = 200, u_own = 5;
  Branch br[9];
  obstacle_branches(p, 5.0, 270 * kDeg, sig_u, sig_c, br);
  for (int b = 0; b < 9; ++b) {
    const double n0 = u_own * t_hit - br[b].speed_mps * std::cos(br[b].course_rad) * t_hit;
    const double e0 = -br[b].speed_mps * std::sin(br[b].course_rad) * t_hit;
    DecisionInput in = own_north(u_own);
    ObstacleInput o = obst(1, n0, e0, 5.0, 270.0, 10.0);
    o.sigma_speed_mps = sig_u;
    o.sigma_course_rad = sig_c;
    in.obstacles = {o};
    Sbmpc mpc(p, vessel());
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active) << "branch " << b;
    EXPECT_EQ(d.obstacles[0].branches, 9u);
    const double c9 = d.behaviours[mpc.nominal_index()].collision;
    double c1[9];
    for (int c = 0; c < 9; ++c) {
      DecisionInput in1 = in;
      in1.obstacles[0].speed_mps = br[c].speed_mps;
      in1.obstacles[0].course_rad = br[c].course_rad;
      Sbmpc mpc1(p1, vessel());
      c1[c] = mpc1.decide(in1).behaviours[mpc1.nominal_index()].collision;
    }
    EXPECT_EQ(c9, c1[b]) << "branch " << b;
    for (int c = 0; c < 9; ++c)
      if (c != b) {
        EXPECT_LT(c1[c], c1[b]) << "branch " << b << " vs " << c;
      }
  }
}

TEST(sbmpc_pitfall, ModerateStarboardOffsetPreferredOverNinetyDegreesNED) {
  Sbmpc mpc(Params{}, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 1800, 0, 5, 180)};
  const Decision& d = mpc.decide(in);
  ASSERT_TRUE(d.active);
  EXPECT_GT(d.course_offset_rad, 0.0);
  EXPECT_LT(std::abs(d.course_offset_rad), 89 * kDeg);
  // the 90 deg starboard behaviour is clear too, but costs more
  int k90 = -1;
  for (size_t k = 0; k < d.behaviours.size(); ++k)
    if (std::abs(d.behaviours[k].course_offset_rad - 90 * kDeg) < 1e-9 &&
        d.behaviours[k].speed_factor == 1.0)
      k90 = int(k);
  ASSERT_GE(k90, 0);
  EXPECT_LT(d.behaviours[d.chosen].total, d.behaviours[k90].total);
}

TEST(sbmpc_pitfall, NoSideFlipBetweenIdenticalCallsNED) {
  Sbmpc mpc(Params{}, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 1700, 0, 5, 180)};  // dead ahead: both sides geometrically equal
  const int first = mpc.decide(in).chosen;
  EXPECT_GT(mpc.decide(in).course_offset_rad, 0.0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(mpc.decide(in).chosen, first);
}

TEST(sbmpc_parallel, ThreadsGiveBitIdenticalCosts) {
  DecisionInput in = own_north();
  for (int i = 0; i < 12; ++i)
    in.obstacles.push_back(
        obst(uint64_t(i + 1), 300 + 120 * i, (i % 2 ? 1 : -1) * 90.0 * i, 2 + 0.3 * i, 40.0 * i));
  Params p1;
  Sbmpc a(p1, vessel());
  p1.threads = 3;
  Sbmpc b(p1, vessel());
  const Decision da = a.decide(in);
  const Decision& db = b.decide(in);
  ASSERT_EQ(da.behaviours.size(), db.behaviours.size());
  for (size_t k = 0; k < da.behaviours.size(); ++k) {
    EXPECT_EQ(da.behaviours[k].total, db.behaviours[k].total) << k;
    EXPECT_EQ(da.behaviours[k].collision, db.behaviours[k].collision) << k;
  }
  EXPECT_EQ(da.chosen, db.chosen);
}

TEST(sbmpc_robustness, FalseTrackYoungerThanTminCausesNoManoeuvre) {
  // A 10 s false track on a collision course at close range.
  auto script_for = [](double age0) {
    return [age0](double t, std::vector<Target>& tg) {
      if (t < 60) {
        tg.clear();
      } else if (t < 70) {
        if (tg.empty()) {
          Target x = at(900, 0, 5, 180);
          x.n = 900 - 0;  // appears 900 m ahead
          x.age0 = age0 - 60;
          tg.push_back(x);
        }
      } else {
        tg.clear();  // terminated and (lived < t_min) dropped by the obstacle manager
      }
    };
  };
  Sbmpc mpc(Params{}, vessel());
  RunResult r = test::run_closed_loop(mpc, {}, 150, 5, 0, script_for(0));
  EXPECT_LT(r.t_first_manoeuvre, 0.0);
  // The same target with a long history does make it manoeuvre (the test can fail).
  Sbmpc mpc2(Params{}, vessel());
  r = test::run_closed_loop(mpc2, {}, 150, 5, 0, script_for(1000));
  EXPECT_GE(r.t_first_manoeuvre, 60.0);
}

TEST(sbmpc_robustness, ShortTrackLossAtCloseRangeNoAbruptTurnNED) {
  // Crossing from starboard; the track is lost at t = 150 s (range ~ 700 m) and the
  // obstacle manager predicts it open loop with l_i = T_s / t_lost (t_lost >= T_s) until
  // t_lost_max = 15 s, then drops it. Meanwhile the real vessel keeps going.
  Sbmpc mpc(Params{}, vessel());
  const double t_loss = 150, t_lost_max = 15;
  std::vector<double> lfac;
  auto r = test::run_closed_loop(mpc, {at(1500, 1500, 5, 270)}, 230, 5, 0,
                                 [&](double t, std::vector<Target>& tg) {
                                   (void)tg;
                                   (void)t;
                                 });
  // Re-run with the loss applied through a wrapper: emulate the manager's output.
  Sbmpc mpc2(Params{}, vessel());
  const auto vp = marine::telemetron_params();
  marine::VesselModel model(vp);
  marine::Autopilot ap(vp);
  marine::VesselState s;
  s.u = 5;
  Target tg = at(1500, 1500, 5, 270);
  double chi = 0, u = 1;
  std::vector<double> offs;
  for (int i = 0; i * 0.1 <= 230; ++i) {
    const double t = i * 0.1;
    if (i % 50 == 0) {
      DecisionInput in;
      in.own = s;
      in.hold = {0, 5};
      const double t_lost = t - t_loss;
      if (t_lost <= t_lost_max) {
        ObstacleInput o = obst(1, tg.n, tg.e, tg.speed, 270);
        if (t_lost > 0) o.loss_factor = t_lost >= 5 ? 5.0 / t_lost : 1.0;
        in.obstacles = {o};
      }
      const Decision& d = mpc2.decide(in);
      chi = d.course_offset_rad;
      u = d.speed_factor;
      offs.push_back(chi);
    }
    model.step(s, ap.compute(s, chi, 5 * u, 0.1), 0.1);
    tg.n += tg.speed * std::cos(tg.course) * 0.1;
    tg.e += tg.speed * std::sin(tg.course) * 0.1;
  }
  const size_t k_loss = size_t(t_loss / 5);
  for (size_t k = 0; k < offs.size(); ++k) std::printf("%zu:%.0f ", k, offs[k] / kDeg);
  std::printf("\n");
  ASSERT_GT(offs.size(), k_loss + 4);
  EXPECT_GT(offs[k_loss], 0.0) << "giving way to starboard when the track is lost";
  for (size_t k = k_loss; k <= k_loss + size_t(t_lost_max / 5); ++k) {
    EXPECT_LE(std::abs(offs[k] - offs[k - 1]), 15 * kDeg + 1e-9) << "decision " << k;
    EXPECT_GE(offs[k], 0.0) << "no turn towards the lost obstacle, decision " << k;
  }
  (void)r;
}

TEST(sbmpc_robustness, BadObstacleDataRejectedWithReason) {
  Sbmpc mpc(Params{}, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, NAN, 0, 5, 180), obst(2, 1500, 0, 5, 180, -3)};
  in.obstacles[1].loss_factor = 7;
  const Decision& d = mpc.decide(in);
  EXPECT_TRUE(d.active);
  ASSERT_EQ(d.obstacles.size(), 1u);
  EXPECT_EQ(d.obstacles[0].id, 2u);
  EXPECT_GE(d.warnings.size(), 3u);
  DecisionInput bad = own_north();
  bad.own.north = NAN;
  EXPECT_THROW(mpc.decide(bad), std::invalid_argument);
}

TEST(sbmpc_robustness, InactiveWithoutObstaclesCommandsNominal) {
  Sbmpc mpc(Params{}, vessel());
  const Decision& d = mpc.decide(own_north());
  EXPECT_FALSE(d.active);
  EXPECT_EQ(d.course_offset_rad, 0.0);
  EXPECT_EQ(d.speed_factor, 1.0);
  EXPECT_EQ(d.chosen, mpc.nominal_index());
}

TEST(sbmpc_grounding, AvoidsTurningOntoLandNED) {
  // Head-on, but land 250 m to starboard of the track: the starboard escape is blocked
  // so the behaviour must not run into the polygon.
  Params p;
  Sbmpc mpc(p, vessel());
  mpc.set_grounding(GroundingMap({{{-500, 250}, {-500, 3000}, {3000, 3000}, {3000, 250}}}));
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 1800, 0, 5, 180)};
  const Decision& d = mpc.decide(in);
  const BehaviourCost& c = d.behaviours[d.chosen];
  EXPECT_LT(c.grounding, 1.0);
  int k90 = -1;
  for (size_t k = 0; k < d.behaviours.size(); ++k)
    if (std::abs(d.behaviours[k].course_offset_rad - 90 * kDeg) < 1e-9 &&
        d.behaviours[k].speed_factor == 1.0)
      k90 = int(k);
  EXPECT_GT(d.behaviours[k90].grounding, 1.0);
}
}  // namespace
}  // namespace pelorus::sbmpc
