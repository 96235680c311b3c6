// The COLREGs predicates and the situation classifier on both sides of every
// angle threshold. Own ship heads north (NED) at 5 m/s; bearings are relative to
// the bow, positive = starboard. The thresholds are the documented defaults:
// ahead 68.5, head-on 22.5 (from reciprocal), crossing 68.5, overtaking 68.5,
// abaft the beam 112.5 degrees, minimum obstacle speed 0.25 m/s; for fine-angle
// vessels (courses within 68.5 deg) the risk gate (straight-line CPA ahead and < d_safe
// 185.2 m) and the Rule 13(c) doubt band between the beam (90) and 112.5 degrees.
#include "pelorus/sbmpc/colregs.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pelorus::sbmpc {
namespace {

const OwnKinematics kOwnNorth{1.0, 0.0, 5.0};

// Obstacle at relative bearing `brg_deg`, range 1000 m, course `crs_deg`, speed `u`.
Relative rel(double brg_deg, double crs_deg, double u, double range = 1000) {
  Relative r;
  r.r_n = range * std::cos(brg_deg * kDeg);
  r.r_e = range * std::sin(brg_deg * kDeg);
  r.v_n = u * std::cos(crs_deg * kDeg);
  r.v_e = u * std::sin(crs_deg * kDeg);
  r.speed = u;
  return r;
}

const double e = 0.1;  // degrees either side of a threshold

TEST(sbmpc_colregs_flags, StarboardSideSignNED) {
  const Params p;
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(+e, 180, 5)).starboard);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(-e, 180, 5)).starboard);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(0, 180, 5)).starboard);  // dead ahead = port
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(170, 180, 5)).starboard);
}

TEST(sbmpc_colregs_flags, AheadThresholdBothSides) {
  const Params p;
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(68.5 - e, 0, 5)).ahead);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(68.5 + e, 0, 5)).ahead);
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(-68.5 + e, 0, 5)).ahead);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(-68.5 - e, 0, 5)).ahead);
  // A degree value compared with radians (public-code bug) would call 100 deg "ahead".
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(100, 0, 5)).ahead);
}

TEST(sbmpc_colregs_flags, HeadOnThresholdBothSides) {
  const Params p;
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(5, 180 - 22.5 + e, 5)).head_on);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(5, 180 - 22.5 - e, 5)).head_on);
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(5, -180 + 22.5 - e, 5)).head_on);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(5, -180 + 22.5 + e, 5)).head_on);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(68.5 + e, 180, 5)).head_on);  // not ahead
}

TEST(sbmpc_colregs_flags, CrossingThresholdsBothSides) {
  const Params p;
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(45, 68.5 + e, 5)).crossing);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(45, 68.5 - e, 5)).crossing);
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(112.5 - e, 270, 5)).crossing);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(112.5 + e, 270, 5)).crossing);
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(-112.5 + e, 90, 5)).crossing);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(-112.5 - e, 90, 5)).crossing);
}

TEST(sbmpc_colregs_flags, OvertakenThresholdAndSpeed) {
  const Params p;
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(180, 68.5 - e, 6)).overtaken);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(180, 68.5 + e, 6)).overtaken);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(180, 0, 5)).overtaken);  // not faster
}

TEST(sbmpc_colregs_flags, MinimumObstacleSpeed) {
  const Params p;
  EXPECT_TRUE(encounter_flags(p, kOwnNorth, rel(5, 180, 0.26)).head_on);
  EXPECT_FALSE(encounter_flags(p, kOwnNorth, rel(5, 180, 0.24)).head_on);
  EXPECT_EQ(classify(p, kOwnNorth, rel(5, 180, 0.24)), Situation::kNone);
}

TEST(sbmpc_colregs_violation, JohansenIndicatorStarboardNED) {
  const Params p;
  // head-on, obstacle fine on the starboard bow: violation (we should pass port to port)
  EXPECT_TRUE(colregs_violation(encounter_flags(p, kOwnNorth, rel(+5, 180, 5))));
  EXPECT_FALSE(colregs_violation(encounter_flags(p, kOwnNorth, rel(-5, 180, 5))));
  // crossing from starboard, not overtaking: violation; from port: none
  EXPECT_TRUE(colregs_violation(encounter_flags(p, kOwnNorth, rel(+45, 270, 5))));
  EXPECT_FALSE(colregs_violation(encounter_flags(p, kOwnNorth, rel(-45, 90, 5))));
}

TEST(sbmpc_colregs_classify, HeadOnEitherBowNED) {
  const Params p;
  EXPECT_EQ(classify(p, kOwnNorth, rel(2, 180, 5)), Situation::kHeadOn);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-2, 180, 5)), Situation::kHeadOn);
  EXPECT_EQ(classify(p, kOwnNorth, rel(2, 180 - 22.5 - e, 5)), Situation::kCrossingFromStarboard);
}

TEST(sbmpc_colregs_classify, CrossingSidesNED) {
  const Params p;
  EXPECT_EQ(classify(p, kOwnNorth, rel(+45, 270, 5)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-45, 90, 5)), Situation::kCrossingFromPort);
  // crossing angle threshold: 68.5 deg between courses
  EXPECT_EQ(classify(p, kOwnNorth, rel(+45, 360 - 68.5 - e, 5)), Situation::kCrossingFromStarboard);
  // Below it a converging vessel on a collision course (r = -200 s (v_i - v_s), CPA 0) is
  // a crossing too (Rule 15 has no minimum angle); it was "none" before.
  {
    const double c = (360 - 68.5 + e) * kDeg;
    const double vn = 5 * std::cos(c), ve = 5 * std::sin(c);
    const Relative sb{-200 * (vn - 5), -200 * ve, vn, ve, 5};
    const Relative port{-200 * (vn - 5), 200 * ve, vn, -ve, 5};
    EXPECT_EQ(classify(p, kOwnNorth, sb), Situation::kCrossingFromStarboard);
    EXPECT_EQ(classify(p, kOwnNorth, port), Situation::kCrossingFromPort);
    // the same courses passing 435 m clear: no risk, no role (as before)
    EXPECT_EQ(classify(p, kOwnNorth, rel(+30, 360 - 68.5 + e, 5)), Situation::kNone);
    EXPECT_EQ(classify(p, kOwnNorth, rel(-30, 68.5 - e, 5)), Situation::kNone);
  }
  // A slow one nearly ahead sees us 101.6 deg from its bow: Rule 13(c) doubt, we overtake.
  EXPECT_EQ(classify(p, kOwnNorth, rel(+10, 360 - 68.5 + e, 1)), Situation::kOvertaking);
}

// Both sides of phi_cr without risk of collision (range 3000 m, straight-line CPA ~1660 m):
// as published, a vessel crossing at more than 68.5 deg is a crossing whatever its CPA;
// at a finer angle it needs the risk gate.
TEST(sbmpc_colregs_classify, CrossingAngleWithoutRiskBothSidesStarboardAndPortNED) {
  const Params p;
  ASSERT_FALSE(fine_angle_risk(p, kOwnNorth, rel(+45, 360 - 68.5 + e, 1, 3000)));
  EXPECT_EQ(classify(p, kOwnNorth, rel(+45, 360 - 68.5 - e, 1, 3000)),
            Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(+45, 360 - 68.5 + e, 1, 3000)), Situation::kNone);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-45, 68.5 + e, 1, 3000)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-45, 68.5 - e, 1, 3000)), Situation::kNone);
}

// Obstacle at (n, e) from the own ship with velocity (vn, ve).
Relative rel_xy(double n, double e, double vn, double ve) {
  return Relative{n, e, vn, ve, std::hypot(vn, ve)};
}

// The risk gate on both sides of d_safe: relative velocity (0, -+3) m/s, i.e. obstacle
// velocity (5, -+3) (course -+31 deg, converging), so the straight-line CPA is exactly
// the lateral offset n. The own ship is forward of the obstacle's beam and vice versa.
TEST(sbmpc_colregs_classify, FineAngleRiskGateDsafeBothSidesStarboardAndPortNED) {
  const Params p;
  const double d = p.d_safe_m;
  EXPECT_EQ(classify(p, kOwnNorth, rel_xy(d - 1, 2000, 5, -3)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel_xy(d + 1, 2000, 5, -3)), Situation::kNone);
  EXPECT_EQ(classify(p, kOwnNorth, rel_xy(d - 1, -2000, 5, 3)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(p, kOwnNorth, rel_xy(d + 1, -2000, 5, 3)), Situation::kNone);
  // CPA behind us (diverging at a fine angle, still inside d_safe so not "passed"): none.
  EXPECT_FALSE(fine_angle_risk(p, kOwnNorth, rel_xy(100, 100, 5, 3)));
  EXPECT_EQ(classify(p, kOwnNorth, rel_xy(100, 100, 5, 3)), Situation::kNone);
  // A larger d_safe widens the gate: the gate is the parameter, not a constant.
  Params wide = p;
  wide.d_safe_m = d + 10;
  EXPECT_EQ(classify(wide, kOwnNorth, rel_xy(d + 1, 2000, 5, -3)),
            Situation::kCrossingFromStarboard);
}

// Rule 13(c) doubt band, obstacle side: a faster fine-angle vessel (8 m/s, converging
// 20 deg) between our beam (90) and the abaft-beam line (112.5) is not overtaking by Rule
// 13(b), and the doubt of 13(c) is the overtaking vessel's, so by default it is crossing
// (from starboard: we give way); abaft 112.5 it overtakes us. With overtaken_doubt_band the
// earlier reading (it overtakes us from 90 deg) is kept.
TEST(sbmpc_colregs_classify, DoubtBandFasterVesselAbaftBeamIsCrossingStarboardAndPortNED) {
  const Params p;
  const double r = 200;  // straight-line CPA 86-136 m < d_safe
  EXPECT_EQ(classify(p, kOwnNorth, rel(90 - e, -20, 8, r)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(90 + e, -20, 8, r)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 - e, -20, 8, r)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 + e, -20, 8, r)), Situation::kOvertaken);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-90 + e, 20, 8, r)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-90 - e, 20, 8, r)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-112.5 + e, 20, 8, r)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-112.5 - e, 20, 8, r)), Situation::kOvertaken);
  Params band = p;
  band.overtaken_doubt_band = true;
  EXPECT_EQ(classify(band, kOwnNorth, rel(90 - e, -20, 8, r)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(band, kOwnNorth, rel(90 + e, -20, 8, r)), Situation::kOvertaken);
  EXPECT_EQ(classify(band, kOwnNorth, rel(112.5 - e, -20, 8, r)), Situation::kOvertaken);
  EXPECT_EQ(classify(band, kOwnNorth, rel(-90 + e, 20, 8, r)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(band, kOwnNorth, rel(-90 - e, 20, 8, r)), Situation::kOvertaken);
  EXPECT_EQ(classify(band, kOwnNorth, rel(-112.5 + e, 20, 8, r)), Situation::kOvertaken);
}

// Rule 13(c) doubt band, own side: we are faster and between the slower vessel's beam and
// its abaft-beam line -> we overtake. Obstacle at bearing b on course c sees us at
// 180 + b - c from its bow; course +-20 deg (converging), 2 m/s.
TEST(sbmpc_colregs_classify, DoubtBandOwnShipAbaftItsBeamIsOvertakingPortAndStarboardNED) {
  const Params p;
  const double r = 200;  // straight-line CPA ~169 m < d_safe
  // obstacle on our port bow, we on its starboard side: 90 deg at b = -70
  EXPECT_EQ(classify(p, kOwnNorth, rel(-70 - e, 20, 2, r)), Situation::kCrossingFromPort);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-70 + e, 20, 2, r)), Situation::kOvertaking);
  // obstacle on our starboard bow, we on its port side
  EXPECT_EQ(classify(p, kOwnNorth, rel(70 + e, -20, 2, r)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(70 - e, -20, 2, r)), Situation::kOvertaking);
}

// Imazu 4 at its first manoeuvre (t = 500 s in the eval): give-way vessel on the port bow
// (bearing -62 deg, 1834 m) steering 51 deg off our course on a collision course.
TEST(sbmpc_colregs_classify, Imazu4FineAngleGiveWayFromPortIsCrossingFromPortNED) {
  const Params p;
  const OwnKinematics own{1.0, 0.0, 9.7};
  // Constant bearing: (0.629 u - U) / -0.469 = 0.777 u / 0.883  ->  u = U / 1.042.
  const Relative r = rel(-62, 51, 9.7 / 1.042, 1834);
  EXPECT_EQ(classify(p, own, r), Situation::kCrossingFromPort);
}

// Imazu 9: ship 2 on the starboard bow, 10 m/s on a course 25 deg to port of ours (we are
// ~87 deg on its port bow). On a collision course it is crossing from starboard.
TEST(sbmpc_colregs_classify, Imazu9FineAngleConvergingFromStarboardIsCrossingFromStarboardNED) {
  const Params p;
  const OwnKinematics own{1.0, 0.0, 9.7};
  const double vn = 10 * std::cos(-25 * kDeg), ve = 10 * std::sin(-25 * kDeg);
  const Relative collision{-360 * (vn - 9.7), -360 * ve, vn, ve, 10};  // bearing ~82 deg, 1.5 km
  EXPECT_EQ(classify(p, own, collision), Situation::kCrossingFromStarboard);
  // The geometry recorded at the first manoeuvre (t = 340 s: bearing 68 deg, 1.6 km) passes
  // ~370 m clear on straight lines (the eval's nominal CPA 467 m): no risk of collision by
  // the gate, so no role; the port alteration there comes from the branch spread, not from
  // a missing crossing role (README, Imazu 9).
  EXPECT_FALSE(fine_angle_risk(p, own, rel(68, -25, 10, 1600)));
  EXPECT_EQ(classify(p, own, rel(68, -25, 10, 1600)), Situation::kNone);
}

TEST(sbmpc_colregs_classify, OvertakenFromAbaftTheBeam) {
  const Params p;
  // Faster obstacle coming up from 112.5 + e (abaft the beam): overtaken.
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 + e, 0, 8)), Situation::kOvertaken);
  // From 112.5 - e, passing 924 m abeam: no risk, no role.
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 - e, 0, 8)), Situation::kNone);
  // At 150 m (CPA 139 m), forward of the abaft-beam line: crossing (Rule 13(b)); it
  // overtakes us there only with overtaken_doubt_band.
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 - e, 0, 8, 150)), Situation::kCrossingFromStarboard);
  EXPECT_EQ(classify(p, kOwnNorth, rel(-112.5 + e, 0, 8, 150)), Situation::kCrossingFromPort);
  Params band = p;
  band.overtaken_doubt_band = true;
  EXPECT_EQ(classify(band, kOwnNorth, rel(112.5 - e, 0, 8, 150)), Situation::kOvertaken);
  EXPECT_EQ(classify(band, kOwnNorth, rel(-112.5 + e, 0, 8, 150)), Situation::kOvertaken);
  // 15 m/s so that the range still closes at a 68.4 deg course difference
  EXPECT_EQ(classify(p, kOwnNorth, rel(180, 68.5 - e, 15)), Situation::kOvertaken);
  EXPECT_NE(classify(p, kOwnNorth, rel(180, 68.5 + e, 15)), Situation::kOvertaken);
}

TEST(sbmpc_colregs_classify, OvertakingWhenAbaftItsBeam) {
  const Params p;
  // Slower obstacle dead ahead on the same course: we come up from its stern.
  EXPECT_EQ(classify(p, kOwnNorth, rel(0, 0, 2)), Situation::kOvertaking);
  // Own ship 112.5 +- e from the obstacle's bow: obstacle at bearing b from us on a
  // course c sees us at 180 + b - c. Course 0, own bearing from it = 180 + b.
  EXPECT_EQ(classify(p, kOwnNorth, rel(67.5 - e, 0, 2)), Situation::kOvertaking);
  EXPECT_NE(classify(p, kOwnNorth, rel(67.5 + e, 0, 2)), Situation::kOvertaking);  // 924 m abeam
  // 112.5 - e from its bow with risk (150 m, CPA 139 m): the Rule 13(c) doubt band, we
  // overtake (was "none").
  EXPECT_EQ(classify(p, kOwnNorth, rel(67.5 + e, 0, 2, 150)), Situation::kOvertaking);
}

TEST(sbmpc_colregs_classify, OpeningEncounterIsPassed) {
  const Params p;
  // Obstacle astern moving away south: no role.
  EXPECT_EQ(classify(p, kOwnNorth, rel(170, 180, 5)), Situation::kNone);
  // ... unless inside d_safe
  EXPECT_NE(classify(p, kOwnNorth, rel(100, 180, 5, 150)), Situation::kHeadOn);
}

TEST(sbmpc_colregs_transition, AbandoningCompliantManoeuvresNED) {
  EncounterFlags sb, port;
  sb.starboard = true;
  port.starboard = false;
  // head-on, obstacle was on port (port-to-port), behaviour brings it to starboard
  EXPECT_TRUE(transition(Situation::kHeadOn, false, sb, 0, 0));
  EXPECT_FALSE(transition(Situation::kHeadOn, false, port, 0, 0));
  EXPECT_FALSE(transition(Situation::kHeadOn, true, sb, 0, 0));
  // crossing from starboard: turning to port of the last offset while it is on starboard
  EXPECT_TRUE(transition(Situation::kCrossingFromStarboard, true, sb, -15 * kDeg, 0));
  EXPECT_TRUE(transition(Situation::kCrossingFromStarboard, true, sb, 15 * kDeg, 30 * kDeg));
  EXPECT_FALSE(transition(Situation::kCrossingFromStarboard, true, sb, 30 * kDeg, 30 * kDeg));
  EXPECT_FALSE(transition(Situation::kCrossingFromStarboard, true, port, -15 * kDeg, 0));
  // overtaking / overtaken: side flip
  EXPECT_TRUE(transition(Situation::kOvertaking, true, port, 0, 0));
  EXPECT_FALSE(transition(Situation::kOvertaking, true, sb, 0, 0));
  EXPECT_TRUE(transition(Situation::kOvertaken, false, sb, 0, 0));
  EXPECT_FALSE(transition(Situation::kCrossingFromPort, false, sb, -90 * kDeg, 0));
}

}  // namespace
}  // namespace pelorus::sbmpc
