// Tests of the decision layer on top of argmin H (README "Decision layer"): Rule 17 stand-on
// point and 17(c), give-way by a readily apparent course change, overtaking that passes,
// hysteresis and commitment, the d_init gate, multi-vessel priority, emergency escalation.
// Each new threshold is tested on both sides. Own ship at the origin heading north (NED)
// at 5 m/s, course-hold prediction; positive offset = starboard.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closed_loop.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc {
namespace {

marine::VesselParams vessel() {
  return marine::telemetron_params();
}

DecisionInput own_north(double speed = 5) {
  DecisionInput in;
  in.own.u = speed;
  in.hold = {0.0, speed};
  return in;
}

ObstacleInput obst(uint64_t id, double n, double e, double speed, double course_deg) {
  ObstacleInput o;
  o.id = id;
  o.north_m = n;
  o.east_m = e;
  o.speed_mps = speed;
  o.course_rad = course_deg * kDeg;
  o.length_m = 10;
  o.sigma_speed_mps = 0.1;
  o.sigma_course_rad = 0.02;
  return o;
}

const ObstacleDiag& diag(const Decision& d, uint64_t id) {
  for (const auto& o : d.obstacles)
    if (o.id == id) return o;
  static ObstacleDiag none;
  ADD_FAILURE() << "no diagnostics for obstacle " << id;
  return none;
}

// A vessel crossing from port (heading east) that meets the own ship (north, 5 m/s) at
// (x, 0) after x / 5 s, at speed u: it starts at (x, -u x / 5).
ObstacleInput port_crosser(double x, double u, uint64_t id = 1) {
  return obst(id, x, -u * x / 5.0, u, 90);
}

// ---- Rule 17(a)(ii) point: CPA < d_safe_i, range <= 1000 m, time to CPA <= 90 s ----------
TEST(sbmpc_rule17, StandOnEndsOnlyWhenTimeToCpaIsShortNED) {
  Params p;
  p.stand_on_time_to_dsafe = false;  // the time-to-CPA definition (see TimeToDsafe below)
  for (double x : {460.0, 440.0}) {  // t_cpa 92 s / 88 s, range 650 / 622 m
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {port_crosser(x, 5)};
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    EXPECT_EQ(diag(d, 1).situation, Situation::kCrossingFromPort);
    const bool standing = x > 450;
    EXPECT_EQ(diag(d, 1).stand_on, standing) << x;
    if (standing) {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_EQ(d.speed_factor, 1.0);
    } else {
      // Acts (17(a)(ii)), and not to port for a vessel on the port side (17(c)).
      EXPECT_TRUE(d.course_offset_rad != 0.0 || d.speed_factor != 1.0);
      EXPECT_GE(d.course_offset_rad, 0.0);
    }
  }
}

TEST(sbmpc_rule17, StandOnEndsOnlyInsideStandOnRangeNED) {
  const Params p;
  // A fast give-way vessel (15 m/s): t_cpa 66 / 60 s (both < 90), range 1043 / 949 m.
  for (double x : {330.0, 300.0}) {
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {port_crosser(x, 15)};
    const Decision& d = mpc.decide(in);
    const double range = std::hypot(x, 3 * x);
    EXPECT_EQ(diag(d, 1).stand_on, range > p.stand_on_range_m) << x;
  }
}

TEST(sbmpc_rule17, StandOnKeptWhenGiveWayVesselPassesClearNED) {
  const Params p;
  // Inside 1000 m and t_cpa < 90 s, but the vessel crosses 300 m ahead of us (CPA ~212 m
  // > d_safe_i, t_cpa 80 s) or 150 m ahead (CPA ~106 m, t_cpa 65 s): only the second ends
  // the stand-on.
  for (double ahead : {300.0, 150.0}) {
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    ObstacleInput o = port_crosser(250, 5);
    o.north_m += ahead;
    in.obstacles = {o};
    const Decision& d = mpc.decide(in);
    EXPECT_EQ(diag(d, 1).stand_on, ahead > 200) << ahead;
  }
}

TEST(sbmpc_rule17, OvertakenStandsOnUntilTheRule17PointNED) {
  const Params p;
  // Overtaking vessel dead astern, 8 m/s vs our 5: closing 3 m/s. At 1300 m (t_cpa 433 s)
  // we keep course and speed; at 250 m (t_cpa 83 s) the stand-on ends.
  for (double r : {1300.0, 250.0}) {
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, -r, -20, 8, 0)};
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    EXPECT_EQ(diag(d, 1).situation, Situation::kOvertaken);
    EXPECT_EQ(diag(d, 1).stand_on, r > 300) << r;
    if (r > 300) {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_EQ(d.speed_factor, 1.0);
    }
  }
}

TEST(sbmpc_rule17, OvertakenClosedLoopKeepsCourseAndSpeedWhileFar) {
  Sbmpc mpc(Params{}, vessel());
  // Overtaking vessel 1400 m astern, slightly to port, on a collision course with our
  // stern (the 1.3-1.4 km case): no manoeuvre before the Rule 17(a)(ii) point.
  test::Target t;
  t.n = -1400;
  t.e = -10;
  t.speed = 8;
  t.course = 0;
  const test::RunResult r = test::run_closed_loop(mpc, {t}, 600);
  ASSERT_GT(r.t_first_manoeuvre, 0.0);
  // Range at first manoeuvre = 1400 - 3 t; the stand-on point is 90 s before the range
  // falls below d_safe_i (190.2 m), i.e. at 190 + 270 = 460 m (plus one decision step).
  EXPECT_LE(1400 - 3 * r.t_first_manoeuvre, 480.0);
  EXPECT_GE(1400 - 3 * r.t_first_manoeuvre, 400.0) << "acted before the Rule 17 point";
  EXPECT_GE(r.min_dist, Params{}.d_safe_m / 2);
}

TEST(sbmpc_rule17, KeepsPresentCourseForApproachingGiveWayVesselNED) {
  // A manoeuvre made for a head-on vessel that has now passed: with a give-way vessel
  // approaching from port (stand-on role) the present offset is kept instead of returning
  // to the path (a course change, 17(a)(i)); without it the planner returns.
  for (bool with_port : {true, false}) {
    Sbmpc mpc(Params{}, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, 1500, 30, 5, 180)};
    const double chi0 = mpc.decide(in).course_offset_rad;
    ASSERT_GT(chi0, 0.0);
    in.obstacles = {obst(1, -400, 300, 5, 180)};
    if (with_port) in.obstacles.push_back(port_crosser(1300, 5, 2));
    const Decision& d = mpc.decide(in);
    if (with_port) {
      EXPECT_TRUE(diag(d, 2).stand_on);
      EXPECT_EQ(d.mode, DecisionMode::kStandOn);
      EXPECT_EQ(d.course_offset_rad, chi0);
    } else {
      EXPECT_NE(d.mode, DecisionMode::kStandOn);
      EXPECT_LT(d.course_offset_rad, chi0);  // returning towards the path
    }
  }
}

TEST(sbmpc_rule17, NoPortAlterationForVesselOnPortSideNED) {
  // Make port alterations cheap, so that argmin H would take one; Rule 17(c) forbids it
  // while the stand-on-role vessel on our port side is inside d_close (and allows it when
  // the rule is switched off).
  for (bool rule : {true, false}) {
    Params p;
    p.k_chi_p = 0;
    p.k_dchi_p = 0;
    p.k_chi_sb = 50;
    p.stand_on_no_port = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {port_crosser(400, 5)};  // t_cpa 80 s: stand-on ended
    const Decision& d = mpc.decide(in);
    ASSERT_FALSE(diag(d, 1).stand_on);
    if (rule)
      EXPECT_GE(d.course_offset_rad, 0.0);
    else
      EXPECT_LT(d.course_offset_rad, 0.0);
  }
}

// ---- give-way by a readily apparent course change -----------------------------------------
// Effort weights under which argmin H prefers slowing down to turning.
Params speed_cheap() {
  Params p;
  p.k_p = 0;
  p.k_dp = 0;
  p.k_chi_sb = p.k_chi_p = 40;
  p.k_dchi_sb = p.k_dchi_p = 10;
  return p;
}

TEST(sbmpc_giveway, SpeedOnlyReplacedByStarboardCourseChangeNED) {
  // Speed changes free of effort and course changes dear: argmin H slows down for a vessel
  // crossing from starboard (collision at (1000, 0) after 200 s); the rule takes the
  // cheapest available starboard course change >= 30 deg instead.
  for (bool rule : {true, false}) {
    Params p = speed_cheap();
    p.course_change_first = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, 1000, 1000, 5, 270)};
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    if (rule) {
      EXPECT_EQ(d.mode, DecisionMode::kCourseChange);
      EXPECT_GE(d.course_offset_rad, p.min_apparent_offset_rad - 1e-9);
      EXPECT_EQ(d.speed_factor, 1.0);
    } else {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_LT(d.speed_factor, 1.0);
    }
  }
}

TEST(sbmpc_giveway, SpeedOnlyOnlyWhenNoCourseChangeIsAvailableAndThenLargeNED) {
  // Land on both sides (a channel 2 x 150 m wide): every course change grounds, so none is
  // available; the speed-only action must halve the speed at least, even where a grid
  // with 0.75 would make a smaller reduction cheapest.
  for (bool channel : {true, false}) {
    Params p = speed_cheap();
    p.speed_factors = {1.0, 0.75, 0.5, 0.0};
    Sbmpc mpc(p, vessel());
    if (channel)
      mpc.set_grounding(GroundingMap({{{-500, 150}, {-500, 3000}, {5000, 3000}, {5000, 150}},
                                      {{-500, -3000}, {-500, -150}, {5000, -150}, {5000, -3000}}}));
    DecisionInput in = own_north();
    in.obstacles = {obst(1, 1000, 1000, 5, 270)};
    const Decision& d = mpc.decide(in);
    if (channel) {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_LE(d.speed_factor, 0.5);
    } else {
      EXPECT_GE(d.course_offset_rad, p.min_apparent_offset_rad - 1e-9);
      EXPECT_EQ(d.speed_factor, 1.0);
    }
  }
}

TEST(sbmpc_giveway, OvertakingPassesInsteadOfTrailingNED) {
  // A slow vessel dead ahead; slowing down is cheap, so argmin H would trail behind it.
  for (bool rule : {true, false}) {
    Params p = speed_cheap();
    p.course_change_first = rule;
    Sbmpc mpc(p, vessel());
    test::Target t;
    t.n = 600;
    t.speed = 2;
    const test::RunResult r = test::run_closed_loop(mpc, {t}, 700);
    std::printf("overtaking rule %d: min %.0f m, min u %.1f\n", int(rule), r.min_dist,
                r.min_speed_factor);
    if (rule) {
      EXPECT_EQ(r.min_speed_factor, 1.0);                // never slowed down
      EXPECT_GT(r.final_n, r.final_targets[0].n + 200);  // passed it ...
      EXPECT_GE(r.min_dist, p.d_safe_m);                 // ... clear
    } else {
      EXPECT_LT(r.min_speed_factor, 1.0);
    }
  }
}

// ---- hysteresis and commitment ------------------------------------------------------------
TEST(sbmpc_stability, HysteresisKeepsPreviousManoeuvreWithinMargin) {
  // Commitment off, so every decision is free, and a fine offset grid so that neighbouring
  // behaviours cost nearly the same. Over a family of head-on geometries the planner
  // either takes argmin H or keeps the previous manoeuvre when that costs at most
  // switch_margin more (mode held). With margin 0 it never holds.
  for (double margin : {0.5, 0.0}) {
    Params p;
    p.commit = false;
    p.switch_margin = margin;
    p.course_offsets_rad.clear();
    for (int a = -30; a <= 90; a += 3) p.course_offsets_rad.push_back(a * kDeg);
    int held = 0, switched = 0;
    for (int i = 0; i < 16; ++i) {
      Sbmpc mpc(p, vessel());
      DecisionInput in = own_north();
      in.obstacles = {obst(1, 1400, 20, 5, 180)};
      const Decision& d0 = mpc.decide(in);
      const double chi0 = d0.course_offset_rad, u0 = d0.speed_factor;
      ASSERT_TRUE(chi0 != 0 || u0 != 1);
      in.obstacles = {obst(1, 1380 - 10 * i, 20 + 12 * i, 5, 180 + 1.5 * i)};
      const Decision& d = mpc.decide(in);
      double min_total = 1e300;
      int last = -1;
      for (size_t k = 0; k < d.behaviours.size(); ++k) {
        min_total = std::min(min_total, d.behaviours[k].total);
        if (d.behaviours[k].course_offset_rad == chi0 && d.behaviours[k].speed_factor == u0)
          last = int(k);
      }
      ASSERT_GE(last, 0);
      if (d.mode == DecisionMode::kHeld) {
        ++held;
        EXPECT_EQ(d.chosen, last);
        EXPECT_LE(d.behaviours[last].total - min_total, margin + 1e-12);
      } else if (d.mode == DecisionMode::kCost && d.chosen != last) {
        ++switched;
        EXPECT_EQ(d.behaviours[d.chosen].total, min_total);
        EXPECT_GT(d.behaviours[last].total - min_total, margin);
      }
    }
    std::printf("margin %.1f: held %d, switched %d\n", margin, held, switched);
    if (margin > 0)
      EXPECT_GT(held, 0);
    else
      EXPECT_EQ(held, 0);
    EXPECT_GT(held + switched, 0);
  }
}

TEST(sbmpc_stability, CommittedManoeuvreHeldUntilSituationChanges) {
  const Params p;
  Sbmpc mpc(p, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 1500, 30, 5, 180)};
  const Decision& d0 = mpc.decide(in);
  ASSERT_TRUE(d0.course_offset_rad > 0);
  const double chi0 = d0.course_offset_rad;
  // Same situation a little later, the obstacle drifted: held.
  in.obstacles = {obst(1, 1450, 60, 5, 182)};
  const Decision& d1 = mpc.decide(in);
  EXPECT_EQ(d1.mode, DecisionMode::kCommitted);
  EXPECT_EQ(d1.course_offset_rad, chi0);
  // A new vessel: released (a free decision).
  in.obstacles.push_back(obst(2, 1200, -900, 5, 90));
  const Decision& d2 = mpc.decide(in);
  EXPECT_NE(d2.mode, DecisionMode::kCommitted);
}

TEST(sbmpc_stability, CommitmentReleasedWhenPlanNoLongerClears) {
  const Params p;
  Sbmpc mpc(p, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 1500, 30, 5, 180)};
  const double chi0 = mpc.decide(in).course_offset_rad;
  ASSERT_GT(chi0, 0);
  // The head-on vessel turns onto a collision course with our committed track (to its
  // port, towards our new course): the committed behaviour's CPA falls below d_safe.
  const double a = chi0;  // own ship's new course
  in.obstacles = {obst(1, 1500 * std::cos(a), 1500 * std::sin(a), 5, 180 + a / kDeg)};
  const Decision& d = mpc.decide(in);
  EXPECT_NE(d.mode, DecisionMode::kCommitted);
  // ... and the same vessel staying clear keeps it committed.
  Sbmpc mpc2(p, vessel());
  in.obstacles = {obst(1, 1500, 30, 5, 180)};
  mpc2.decide(in);
  in.obstacles = {obst(1, 1450, 30, 5, 180)};
  EXPECT_EQ(mpc2.decide(in).mode, DecisionMode::kCommitted);
}

TEST(sbmpc_stability, HeadOnClosedLoopFewSwitchesNoSideReversal) {
  Sbmpc mpc(Params{}, vessel());
  test::Target t;
  t.n = 3000;
  t.e = 20;
  t.speed = 5;
  t.course = kPi;
  const test::RunResult r = test::run_closed_loop(mpc, {t}, 700);
  int switches = 0;
  for (size_t k = 1; k < r.offsets.size(); ++k)
    switches += r.offsets[k] != r.offsets[k - 1] || r.speed_factors[k] != r.speed_factors[k - 1];
  std::printf("head-on: %d switches, min %.0f m\n", switches, r.min_dist);
  EXPECT_LE(switches, 3);
  EXPECT_FALSE(r.side_flip);
  EXPECT_GT(r.first_offset, 0.0);
  EXPECT_GE(r.min_dist, Params{}.d_safe_m);
  EXPECT_EQ(r.offsets.back(), 0.0);  // back on course after the CPA
}

// ---- perception: the d_init gate ----------------------------------------------------------
TEST(sbmpc_perception, TrackBeyondDinitNotConsideredUntilInside) {
  const Params p;
  // A harmless vessel at 1500 m keeps the planner active; a second one on a collision
  // course is at 1900 m (beyond d_init = 1852 m, never inside): not considered.
  Sbmpc mpc(p, vessel());
  DecisionInput in = own_north();
  in.obstacles = {obst(1, 0, 1500, 5, 90), obst(2, 1900, 0, 10, 180)};
  const Decision& d = mpc.decide(in);
  ASSERT_TRUE(d.active);
  EXPECT_TRUE(diag(d, 2).far);
  EXPECT_EQ(d.course_offset_rad, 0.0);
  EXPECT_EQ(d.speed_factor, 1.0);
  // At 1800 m it is inside: considered.
  in.obstacles[1].north_m = 1800;
  const Decision& d1 = mpc.decide(in);
  EXPECT_FALSE(diag(d1, 2).far);
  // Once inside, it stays considered out to d_init + hysteresis (e.g. 1950 m) ...
  in.obstacles[1].north_m = 1950;
  EXPECT_FALSE(diag(mpc.decide(in), 2).far);
  // ... and not beyond it.
  in.obstacles[1].north_m = 2100;
  EXPECT_TRUE(diag(mpc.decide(in), 2).far);
  // Gate off: considered at 1900 m.
  Params q = p;
  q.gate_obstacles_at_d_init = false;
  Sbmpc mpc2(q, vessel());
  in.obstacles[1].north_m = 1900;
  EXPECT_FALSE(diag(mpc2.decide(in), 2).far);
}

// ---- multi-vessel priority ----------------------------------------------------------------
TEST(sbmpc_priority, GiveWayObligationSuspendsStandOnForAnotherVesselNED) {
  const Params p;
  // Vessel 1 crossing from port, far (stand-on); vessel 2 crossing from starboard on a
  // collision course (give-way with risk). With 2 present the stand-on for 1 is
  // suspended; without it, 1 keeps its stand-on.
  for (bool with_gw : {true, false}) {
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {port_crosser(1300, 5, 1)};
    if (with_gw) in.obstacles.push_back(obst(2, 1200, 1200, 5, 270));
    const Decision& d = mpc.decide(in);
    EXPECT_EQ(diag(d, 1).situation, Situation::kCrossingFromPort);
    EXPECT_EQ(diag(d, 1).stand_on, !with_gw);
    if (with_gw) {
      EXPECT_EQ(diag(d, 2).situation, Situation::kCrossingFromStarboard);
    }
  }
}

// ---- emergency ----------------------------------------------------------------------------
TEST(sbmpc_emergency, InsideDsafeClosingEscalatesNED) {
  const Params p;
  struct Case {
    double n, course_deg;
    bool expect;
  };
  // 150 m ahead closing / 150 m ahead opening (same way, faster) / 260 m ahead closing.
  for (const Case& c : {Case{150, 180, true}, Case{150, 0, false}, Case{260, 180, false}}) {
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, c.n, 40, c.course_deg == 0 ? 8 : 5, c.course_deg)};
    in.obstacles[0].age_s = 1e6;
    const Decision& d = mpc.decide(in);
    EXPECT_EQ(d.mode == DecisionMode::kEmergency, c.expect) << c.n << " " << c.course_deg;
    if (c.expect) {
      double chi_max = 0;
      for (double o : p.course_offsets_rad) chi_max = std::max(chi_max, o);
      EXPECT_TRUE(d.course_offset_rad == chi_max || d.speed_factor == 0.0);
    }
  }
}

}  // namespace
}  // namespace pelorus::sbmpc

namespace pelorus::sbmpc {
namespace {

// ---- action required (Rules 8(d), 17(a)(ii)) ------------------------------------------------
// A vessel overtaking us from 1400 m astern, 250-350 m to port, 8.3 m/s on a course 6 deg
// converging to starboard, which holds on (it does not give way). Its collision cost scales
// with the squared relative speed (~3.4 m/s), so argmin H alone leaves the Rule 17 point
// with too small a manoeuvre (closest approach 127-167 m); with the rule the own ship takes
// a plan predicted to pass at d_safe (the realised distance is within the closed loop's
// transient of it).
TEST(sbmpc_action_required, SlowConvergingOvertakerIsPassedAtDsafeNED) {
  for (double lateral : {250.0, 300.0, 350.0}) {
    double min_on = 0, min_off = 0;
    for (bool on : {true, false}) {
      Params p;
      p.action_required = on;
      // The control arm without the action point also goes without the last-moment
      // escalation inside d_safe, which since it keeps to the side already taken partly
      // rescues the case (167 m instead of < 148 m).
      p.emergency = on;
      Sbmpc mpc(p, vessel());
      test::Target t;
      t.n = -1400;
      t.e = -lateral;
      t.speed = 8.3;
      t.course = 6 * kDeg;
      const test::RunResult r = test::run_closed_loop(mpc, {t}, 600);
      (on ? min_on : min_off) = r.min_dist;
    }
    const double d_safe = Params{}.d_safe_m;
    EXPECT_GE(min_on, 0.97 * d_safe) << lateral;
    if (lateral == 250.0) {
      EXPECT_LT(min_off, 0.8 * d_safe) << "the case no longer needs the rule";
    }
  }
}

}  // namespace
}  // namespace pelorus::sbmpc

namespace pelorus::sbmpc {
namespace {

// ---- course change first for a vessel without a role -------------------------------------
// A fine-angle vessel on the starboard bow (course 294 deg, 5 m/s, 66 deg off ours) whose
// straight-line CPA is 260 m (outside d_safe: no role), but whose uncertainty branches make
// keeping course costly. With speed changes cheap, argmin H slows down; the rule makes the
// action a full-speed starboard course change of >= 30 deg, as for a crossing vessel.
TEST(sbmpc_giveway, NoRoleVesselGetsStarboardCourseChangeNED) {
  // Collision point (1000, 0) after 200 s, start shifted 260 m across the relative motion
  // w = (-2.97, -4.57) m/s, towards its stern side.
  const double vn = 5 * std::cos(294 * kDeg), ve = 5 * std::sin(294 * kDeg);
  const double wn = vn - 5, we = ve, w = std::hypot(wn, we);
  const double n0 = 1000 - vn * 200 - 260 * we / w, e0 = -ve * 200 + 260 * wn / w;
  for (bool rule : {true, false}) {
    Params p = speed_cheap();
    p.course_change_no_role = rule;
    p.sigma_chi_max_rad = 0.2;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, n0, e0, 5, 294)};
    in.obstacles[0].sigma_course_rad = 0.2;
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    ASSERT_EQ(diag(d, 1).situation, Situation::kNone) << "the vessel must have no role";
    const int nom = [&] {
      for (size_t k = 0; k < d.behaviours.size(); ++k)
        if (d.behaviours[k].course_offset_rad == 0.0 && d.behaviours[k].speed_factor == 1.0)
          return static_cast<int>(k);
      return -1;
    }();
    ASSERT_GE(nom, 0);
    ASSERT_GT(d.behaviours[size_t(nom)].collision, 0.0) << "keeping course must be costly";
    if (rule) {
      EXPECT_EQ(d.mode, DecisionMode::kCourseChange);
      EXPECT_GE(d.course_offset_rad, p.min_apparent_offset_rad - 1e-9);
      EXPECT_EQ(d.speed_factor, 1.0);
    } else {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_LT(d.speed_factor, 1.0);
    }
  }
}

// ---- Rule 17(b): best aid when no plan passes at d_safe -----------------------------------
// A vessel overtaking us from 250 m astern that holds on: (a) 30 m to starboard, 10 m/s,
// parallel; (b) 30 m to port, 15 m/s, converging 10 deg to starboard. The stand-on point has
// passed and no plan of the grid passes it at d_safe_i. argmin H takes a plan with a smaller
// CPA (in (b) it keeps course: 35 m); the rule takes the one with the largest CPA: away from
// it, to port in (a), to starboard in (b) (17(c) forbids port there).
TEST(sbmpc_action_required, NoPlanPassesTakesLargestCpaNED) {
  struct Case {
    double e, speed, course_deg;
    int side;
  };
  for (const Case& c : {Case{30, 10, 0, -1}, Case{-30, 15, 10, 1}}) {
    double cpa_on = 0, cpa_off = 0;
    for (bool on : {true, false}) {
      Params p;
      p.best_aid = on;
      Sbmpc mpc(p, vessel());
      DecisionInput in = own_north();
      in.obstacles = {obst(1, -250, c.e, c.speed, c.course_deg)};
      const Decision& d = mpc.decide(in);
      ASSERT_TRUE(d.active);
      ASSERT_NE(d.mode, DecisionMode::kEmergency);
      ASSERT_LT(diag(d, 1).cpa_m, Params{}.d_safe_m) << "a plan passes: not the 17(b) case";
      (on ? cpa_on : cpa_off) = diag(d, 1).cpa_m;
      if (on) {
        EXPECT_EQ(d.mode, DecisionMode::kRequired) << c.e;
        EXPECT_EQ(d.course_offset_rad > 0 ? 1 : -1, c.side) << c.e;
      }
    }
    EXPECT_GT(cpa_on, cpa_off + Params{}.best_aid_margin_m) << c.e;
  }
}

// ---- emergency keeps the side already taken ----------------------------------------------
// Single vessel overtaking us on the starboard quarter: at its action point no plan passes
// and the own ship turns away to port (17(b), test above). When it is then inside d_safe
// and closing, the escalation continues to port (hard over to port, or a stop with a port
// or zero offset); the hard-starboard swing across its path would be the side reversal.
// Without the earlier port turn the same geometry escalates to starboard or stops.
TEST(sbmpc_emergency, KeepsTheSideAlreadyTakenInASingleVesselEncounterNED) {
  for (bool turned : {true, false}) {
    Sbmpc mpc(Params{}, vessel());
    DecisionInput in = own_north();
    if (turned) {
      in.obstacles = {obst(1, -250, 30, 10, 0)};
      ASSERT_LT(mpc.decide(in).course_offset_rad, 0.0) << "precondition: a port turn first";
    }
    in.obstacles = {obst(1, -120, 60, 12, 0)};
    const Decision& d = mpc.decide(in);
    ASSERT_EQ(d.mode, DecisionMode::kEmergency);
    double chi_min = 0, chi_max = 0;
    for (double o : Params{}.course_offsets_rad) {
      chi_min = std::min(chi_min, o);
      chi_max = std::max(chi_max, o);
    }
    if (turned) {
      EXPECT_TRUE(d.course_offset_rad == chi_min ||
                  (d.speed_factor == 0.0 && d.course_offset_rad <= 0))
          << d.course_offset_rad << " " << d.speed_factor;
    } else {
      EXPECT_TRUE(d.course_offset_rad == chi_max || d.speed_factor == 0.0)
          << d.course_offset_rad << " " << d.speed_factor;
    }
  }
}

}  // namespace
}  // namespace pelorus::sbmpc

namespace pelorus::sbmpc {
namespace {

// ---- Rule 17(a)(ii) point by the time until the range falls below d_safe_i ---------------
// Crossing from port at 5 m/s, relative speed 7.07 m/s, so the range reaches d_safe_i
// (190.2 m) 26.9 s before the CPA: time to d_safe 93 s at x = 600 (stand on), 87 s at
// x = 570 (act); by the time to CPA (120 s / 114 s) both would still stand on.
TEST(sbmpc_rule17, StandOnEndsByTimeToDsafeNED) {
  for (bool rule : {true, false}) {
    for (double x : {600.0, 570.0}) {
      Params p;
      p.stand_on_time_to_dsafe = rule;
      Sbmpc mpc(p, vessel());
      DecisionInput in = own_north();
      in.obstacles = {port_crosser(x, 5)};
      const Decision& d = mpc.decide(in);
      ASSERT_TRUE(d.active);
      ASSERT_EQ(diag(d, 1).situation, Situation::kCrossingFromPort);
      const bool standing = !rule || x > 585;
      EXPECT_EQ(diag(d, 1).stand_on, standing) << x << " rule " << rule;
      if (!standing) {
        EXPECT_GE(d.course_offset_rad, 0.0) << "17(c)";
      }
    }
  }
}

// A vessel overtaking 1 m/s faster, 50 m to starboard, 260 m astern: its CPA (50 m) is 260 s
// away, but it is inside d_safe_i in 77 s. By the time to CPA we would stand on until it is
// ~90 m away; by the time to d_safe the stand-on ends now.
TEST(sbmpc_rule17, SlowOvertakerEndsStandOnBeforeItIsInsideDsafeNED) {
  for (bool rule : {true, false}) {
    Params p;
    p.stand_on_time_to_dsafe = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, -260, 50, 6, 0)};
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    ASSERT_EQ(diag(d, 1).situation, Situation::kOvertaken);
    EXPECT_EQ(diag(d, 1).stand_on, !rule);
    if (rule) {
      EXPECT_TRUE(d.course_offset_rad != 0.0 || d.speed_factor != 1.0);
    } else {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_EQ(d.speed_factor, 1.0);
    }
  }
}

// ---- give-way: course change with reduced speed before speed only -------------------------
// The generated dev case cr_gw_097 at its first decision inside d_init, rotated to an own
// course of north (own ship 5.78 m/s on an LOS path, as scenario runs predict): a faster vessel
// (9.72 m/s) 1846 m away just abaft the starboard beam (90.7 deg), converging 53.7 deg,
// straight-line CPA ~560 m (no role) but keep-course costly through its branches. No full-speed
// course change clears it; argmin H halves the speed. The rule takes a starboard course change of
// >= 30 deg with the speed reduced instead.
TEST(sbmpc_giveway, FasterVesselFromAbaftBeamGetsStarboardTurnWithSpeedReductionNED) {
  const double n0 = 1846 * std::cos(90.7 * kDeg), e0 = 1846 * std::sin(90.7 * kDeg);
  const double course = 306.3, speed = 9.72;
  for (bool rule : {true, false}) {
    Params p;
    p.course_change_slow = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north(5.78);
    const marine::LosGuidance path({{0, 0, 5.78}, {6000, 0, 5.78}}, marine::LosParams{});
    in.los = &path;
    in.obstacles = {obst(1, n0, e0, speed, course)};
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    std::printf("rule %d: chi %.0f u %.2f mode %s\n", rule, d.course_offset_rad / kDeg,
                d.speed_factor, to_string(d.mode));
    if (rule) {
      EXPECT_GE(d.course_offset_rad, p.min_apparent_offset_rad - 1e-9);
      EXPECT_GE(d.speed_factor, 0.5);
    } else {
      EXPECT_EQ(d.course_offset_rad, 0.0);
      EXPECT_LE(d.speed_factor, 0.5);
    }
  }
}

// A slow vessel fine on the starboard bow (relative bearing 17 deg, 1818 m), on a course
// 58 deg to port of ours, crossing ahead: we are faster and 105 deg from her bow, between
// her beam and the abaft-beam line, so Rule 13(c) makes us overtaking, while she sees a
// crossing from her port side and stands on. With doubt_overtaking_starboard the
// give-way action is a starboard alteration (pass astern, Rule 15); without it the
// overtaking transitional cost on starboard offsets makes argmin H turn to port
// (generated dev2 suite, cr_gw_021: -60 deg at 1818 m).
TEST(sbmpc_giveway, DoubtBandOvertakingFromStarboardGivesWayToStarboardNED) {
  const double n0 = 1818 * std::cos(17 * kDeg), e0 = 1818 * std::sin(17 * kDeg);
  for (bool rule : {true, false}) {
    Params p;
    p.doubt_overtaking_starboard = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north(7.55);
    const marine::LosGuidance path({{0, 0, 7.55}, {9000, 0, 7.55}}, marine::LosParams{});
    in.los = &path;
    in.obstacles = {obst(1, n0, e0, 2.36, 302)};
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    std::printf("rule %d: chi %.0f u %.2f mode %s\n", rule, d.course_offset_rad / kDeg,
                d.speed_factor, to_string(d.mode));
    EXPECT_EQ(diag(d, 1).situation, Situation::kOvertaking);
    if (rule) {
      EXPECT_GE(d.course_offset_rad, p.min_apparent_offset_rad - 1e-9);
      EXPECT_EQ(d.speed_factor, 1.0);
    } else {
      EXPECT_LT(d.course_offset_rad, 0.0);
    }
  }
}

// The band itself: the same vessel classified from 105 deg off her bow is in doubt; from
// 130 deg (clearly abaft her beam) or on our port side it is not.
TEST(sbmpc_giveway, OvertakingInDoubtStarboardBandNED) {
  Params p;
  const OwnKinematics own{1, 0, 7.55};
  auto rel = [](double brg_deg, double course_deg) {
    const double r = 1500, v = 2.36;
    return Relative{r * std::cos(brg_deg * kDeg), r * std::sin(brg_deg * kDeg),
                    v * std::cos(course_deg * kDeg), v * std::sin(course_deg * kDeg), v};
  };
  EXPECT_TRUE(overtaking_in_doubt_starboard(p, own, rel(17, 302)));
  EXPECT_EQ(classify(p, own, rel(17, 302)), Situation::kOvertaking);
  // Own ship 130 deg from her bow (course 327 deg): plainly overtaking by Rule 13(b).
  EXPECT_EQ(classify(p, own, rel(17, 327)), Situation::kOvertaking);
  EXPECT_FALSE(overtaking_in_doubt_starboard(p, own, rel(17, 327)));
  // Mirror image on our port side: in the band, but not from starboard.
  EXPECT_FALSE(overtaking_in_doubt_starboard(p, own, rel(-17, 58)));
}

// A vessel crossing from port, 612 m off (bearing -11 deg), moving east at 1 m/s, on a
// collision course with the path (both at (600, 0) after 120 s). First decision heading
// north (the path): the role is latched. Second decision heading east (turned away from
// it): the range opens, but back on the path (north) it comes inside d_safe_i again. With
// passed_on_path it is not passed and keeps its role; without, the opening range ends the
// role (and would release a commitment made for it).
TEST(sbmpc_stability, TurnedAwayIsNotPassedWhileThePathClosesAgainNED) {
  for (bool rule : {true, false}) {
    Params p;
    p.passed_on_path = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, 600, -120, 1, 90)};
    ASSERT_TRUE(mpc.decide(in).active);
    EXPECT_EQ(diag(mpc.decide(in), 1).situation, Situation::kCrossingFromPort);
    in.own.heading = 90 * kDeg;  // turned away; the path (hold course) is still north
    const Decision& d = mpc.decide(in);
    ASSERT_TRUE(d.active);
    EXPECT_EQ(diag(d, 1).situation, rule ? Situation::kCrossingFromPort : Situation::kNone);
  }
}

// ---- track continuity: a re-initiated track is the same vessel ----------------------------
// Head-on vessel 1500 m ahead: the own ship commits to a starboard manoeuvre. Next decision
// the track is lost (l_i 0.5) and a new id starts 30 m from it: with the successor gate the
// commitment is held and the new id keeps the head-on role; without it the new id is a new
// vessel that releases the commitment.
TEST(sbmpc_stability, SuccessorTrackKeepsCommitmentAndRoleNED) {
  for (bool rule : {true, false}) {
    Params p;
    p.successor_gate_m = rule ? 200.0 : 0.0;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, 1500, 20, 5, 180)};
    const Decision& d0 = mpc.decide(in);
    ASSERT_TRUE(d0.active);
    ASSERT_EQ(diag(d0, 1).situation, Situation::kHeadOn);
    ASSERT_GT(d0.course_offset_rad, 0.0) << "must start a starboard manoeuvre";
    const double chi0 = d0.course_offset_rad, u0 = d0.speed_factor;
    // 5 s later: both vessels moved 25 m towards each other.
    in.own.north = 25;
    ObstacleInput lost = obst(1, 1475, 20, 5, 180);
    lost.loss_factor = 0.5;
    ObstacleInput fresh = obst(2, 1470, 45, 5.3, 183);
    fresh.age_s = 20;
    in.obstacles = {lost, fresh};
    const Decision& d1 = mpc.decide(in);
    ASSERT_TRUE(d1.active);
    if (rule) {
      EXPECT_EQ(d1.mode, DecisionMode::kCommitted);
      EXPECT_EQ(d1.course_offset_rad, chi0);
      EXPECT_EQ(d1.speed_factor, u0);
      EXPECT_EQ(diag(d1, 2).situation, Situation::kHeadOn);
    } else {
      EXPECT_NE(d1.mode, DecisionMode::kCommitted);
    }
  }
}

// ---- return to the path in one step once passed -------------------------------------------
// Head-on vessel: the own ship commits to a starboard manoeuvre; next decision the vessel is
// 400 m astern and opening (passed). With return_direct the command is (0, 1) at once;
// without it the course-change effort makes argmin H return in steps (an offset between).
TEST(sbmpc_stability, ReturnsToPathInOneStepOncePassedNED) {
  for (bool rule : {true, false}) {
    Params p;
    p.return_direct = rule;
    Sbmpc mpc(p, vessel());
    DecisionInput in = own_north();
    in.obstacles = {obst(1, 1500, 20, 5, 180)};
    const Decision& d0 = mpc.decide(in);
    ASSERT_TRUE(d0.active);
    ASSERT_GT(d0.course_offset_rad, 0.0);
    in.obstacles = {obst(1, -400, 150, 5, 180)};
    const Decision& d1 = mpc.decide(in);
    ASSERT_TRUE(d1.active);
    if (rule) {
      EXPECT_EQ(d1.course_offset_rad, 0.0);
      EXPECT_EQ(d1.speed_factor, 1.0);
    } else {
      EXPECT_GT(d1.course_offset_rad, 0.0) << "the stepwise return the rule replaces";
    }
  }
}

}  // namespace
}  // namespace pelorus::sbmpc
