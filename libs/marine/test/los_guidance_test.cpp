// LOS guidance: geometry and sign conventions, leg switching at the acceptance
// radius / on passing, finished flag, and closed-loop cross-track convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pelorus/marine/marine.hpp"
#include "test_util.hpp"

namespace pelorus::marine {
namespace {

LosParams params(double lookahead, double radius, bool on_pass = true) {
  LosParams p;
  p.lookahead_m = lookahead;
  p.acceptance_radius_m = radius;
  p.switch_on_pass = on_pass;
  return p;
}

TEST(marine_Los, GeometryAndSigns) {
  // Leg due east from (0,0) to (0,1000).
  LosGuidance g({{0, 0, 3.0}, {0, 1000, 4.0}}, params(100.0, 20.0));
  Reference r = g.update(0.0, 200.0);  // on the path
  EXPECT_NEAR(r.path_course, kPi / 2, 1e-12);
  EXPECT_NEAR(r.course, kPi / 2, 1e-12);
  EXPECT_NEAR(r.cross_track, 0.0, 1e-12);
  EXPECT_NEAR(r.along_track, 200.0, 1e-12);
  EXPECT_EQ(r.speed, 4.0);  // speed of the waypoint the leg leads to
  EXPECT_EQ(r.leg, 0u);
  // 100 m south of an eastbound path = starboard side: steer left (port), 45 deg.
  r = g.update(-100.0, 200.0);
  EXPECT_NEAR(r.cross_track, 100.0, 1e-9);
  EXPECT_NEAR(r.course, kPi / 2 - kPi / 4, 1e-12);
  r = g.update(100.0, 200.0);  // port side: steer right
  EXPECT_NEAR(r.cross_track, -100.0, 1e-9);
  EXPECT_NEAR(r.course, kPi / 2 + kPi / 4, 1e-12);
}

TEST(marine_Los, CourseNearPiIsWrapped) {
  // Path due south; ship on its starboard side (west) must steer towards south-east.
  LosGuidance g({{0, 0, 3.0}, {-1000, 0, 3.0}}, params(100.0, 20.0));
  const Reference r = g.update(-100.0, -100.0);
  EXPECT_NEAR(std::abs(r.path_course), kPi, 1e-12);
  EXPECT_GE(r.course, -kPi);
  EXPECT_LT(r.course, kPi);
  EXPECT_NEAR(r.course, kPi - kPi / 4, 1e-12);
}

TEST(marine_Los, SwitchesAtAcceptanceRadius) {
  LosGuidance g({{0, 0, 1.0}, {1000, 0, 2.0}, {1000, 1000, 3.0}},
                params(100.0, 50.0, /*on_pass=*/false));
  EXPECT_EQ(g.update(940.0, 30.0).leg, 0u);  // 67 m from waypoint 1: not yet
  EXPECT_EQ(g.update(955.0, 20.0).leg, 1u);  // 49 m: switch
  const Reference r = g.update(955.0, 20.0);
  EXPECT_EQ(r.leg, 1u);
  EXPECT_EQ(r.speed, 3.0);
  EXPECT_NEAR(r.path_course, kPi / 2, 1e-12);
  EXPECT_FALSE(r.finished);
  // Switching never goes back.
  EXPECT_EQ(g.update(0.0, 0.0).leg, 1u);
  const Reference f = g.update(1000.0, 960.0);
  EXPECT_TRUE(f.finished);
  EXPECT_TRUE(g.finished());
  EXPECT_NEAR(f.course, kPi / 2, 1e-12);  // holds the last leg's course
  EXPECT_EQ(f.speed, 3.0);
}

TEST(marine_Los, SwitchOnPassOutsideTheCircle) {
  const std::vector<Waypoint> w{{0, 0, 1.0}, {1000, 0, 2.0}, {1000, 1000, 3.0}};
  LosGuidance strict(w, params(100.0, 20.0, false));
  LosGuidance pass(w, params(100.0, 20.0, true));
  // Abeam and beyond waypoint 1 but 60 m off: only the pass rule switches.
  EXPECT_EQ(strict.update(1010.0, -60.0).leg, 0u);
  EXPECT_EQ(pass.update(1010.0, -60.0).leg, 1u);
}

TEST(marine_Los, SpeedAfterFinishAndSingleWaypoint) {
  LosParams lp = params(50.0, 10.0);
  lp.speed_after_finish_mps = 0.0;
  LosGuidance g({{100, 0, 2.5}}, lp);
  Reference r = g.update(0.0, 0.0);  // leg from the first position to the waypoint
  EXPECT_NEAR(r.course, 0.0, 1e-12);
  EXPECT_EQ(r.speed, 2.5);
  r = g.update(50.0, 10.0);  // 10 m to the side of that leg
  EXPECT_NEAR(r.cross_track, 10.0, 1e-9);
  r = g.update(95.0, 0.0);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.speed, 0.0);
}

TEST(marine_Los, InvalidInputThrows) {
  EXPECT_THROW(LosGuidance({}, LosParams{}), std::invalid_argument);
  EXPECT_THROW(LosGuidance({{0, std::nan(""), 1.0}}, LosParams{}), std::invalid_argument);
  EXPECT_THROW(LosGuidance({{0, 0, -1.0}}, LosParams{}), std::invalid_argument);
  EXPECT_THROW(LosGuidance({{0, 0, 1.0}}, params(0.0, 10.0)), std::invalid_argument);
  EXPECT_THROW(LosGuidance({{0, 0, 1.0}}, params(10.0, -1.0)), std::invalid_argument);
}

TEST(marine_Los, ConstEvaluateMatchesUpdateAndCopiesShareWaypoints) {
  LosGuidance g({{0, 0, 1.0}, {500, 0, 2.0}, {500, 500, 3.0}}, params(80.0, 30.0));
  LosGuidance copy = g;
  EXPECT_EQ(copy.waypoints().data(), g.waypoints().data());  // no deep copy
  LosState st = g.state();
  for (double n = 0; n < 600; n += 25) {
    const Reference a = g.update(n, 0.4 * n);
    const Reference b = copy.evaluate(st, n, 0.4 * n);
    EXPECT_EQ(a.leg, b.leg);
    EXPECT_DOUBLE_EQ(a.course, b.course);
  }
  EXPECT_EQ(copy.state().leg, 0u);  // evaluate() left the copy's own state alone
}

TEST(marine_Los, CrossTrackConvergesOnStraightLegClosedLoop) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  Autopilot ap(m, p.autopilot);
  LosGuidance g({{0, 0, 6.0}, {5000, 0, 6.0}}, params(145.0, 20.0));
  VesselState s;
  s.east = 150.0;  // start 150 m starboard of the path, parallel
  s.u = 6.0;
  const double dt = 0.1;
  double e_at_100 = 0.0, e_max_late = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Reference r = g.update(s.north, s.east);
    if (i == 1000) e_at_100 = std::abs(r.cross_track);
    if (i > 2000) e_max_late = std::max(e_max_late, std::abs(r.cross_track));
    m.step(s, ap.compute(s, r.course, r.speed, dt), dt);
  }
  EXPECT_LT(e_at_100, 30.0);
  EXPECT_LT(e_max_late, 1.0);
  EXPECT_LT(std::abs(s.east), 1.0);
}

}  // namespace
}  // namespace pelorus::marine
