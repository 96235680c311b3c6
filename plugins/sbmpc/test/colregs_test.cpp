// The COLREGs predicates and the situation classifier on both sides of every
// angle threshold. Own ship heads north (NED) at 5 m/s; bearings are relative to
// the bow, positive = starboard. The thresholds are the documented defaults:
// ahead 68.5, head-on 22.5 (from reciprocal), crossing 68.5, overtaking 68.5,
// abaft the beam 112.5 degrees, minimum obstacle speed 0.25 m/s.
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
  EXPECT_EQ(classify(p, kOwnNorth, rel(+10, 360 - 68.5 + e, 1)), Situation::kNone);
}

TEST(sbmpc_colregs_classify, OvertakenFromAbaftTheBeam) {
  const Params p;
  // Faster obstacle coming up from 112.5 + e (abaft the beam): overtaken.
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 + e, 0, 8)), Situation::kOvertaken);
  // From 112.5 - e it is not overtaking (Rule 13); same course so not crossing either.
  EXPECT_EQ(classify(p, kOwnNorth, rel(112.5 - e, 0, 8)), Situation::kNone);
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
  EXPECT_NE(classify(p, kOwnNorth, rel(67.5 + e, 0, 2)), Situation::kOvertaking);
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
