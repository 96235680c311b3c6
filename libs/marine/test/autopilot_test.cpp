// Autopilot: course/speed step responses settle within the bounds documented in
// libs/marine/README.md without steady-state error, saturation, wrapping, crab
// compensation and integral action with anti-windup.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pelorus/marine/marine.hpp"
#include "test_util.hpp"

namespace pelorus::marine {
namespace {

using test::course_step;

// Bounds documented in README.md ("Autopilot step responses").
constexpr double kOvershootDeg = 3.0;
constexpr double kSettleS = 100.0;  // into +-1 deg, sway of a light hull decays slowly
constexpr double kFinalErrDeg = 0.05;

TEST(marine_Autopilot, CourseStepsSettleWithoutSteadyStateError) {
  for (const char* name : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(name));
    const double vmax = VesselModel(p).max_surge_speed();
    for (double step_deg : {10.0, 30.0, 90.0, 170.0, -45.0}) {
      for (double u : {0.4 * vmax, 0.9 * vmax}) {
        const test::StepResult r =
            course_step(p, 0.0, deg2rad(step_deg), u, 30.0, 200.0, deg2rad(1.0));
        SCOPED_TRACE(std::string(name) + " step " + std::to_string(step_deg) + " u " +
                     std::to_string(u));
        EXPECT_LT(rad2deg(r.overshoot), kOvershootDeg);
        EXPECT_GE(r.settle_time, 0.0);
        EXPECT_LT(r.settle_time, kSettleS);
        EXPECT_LT(std::abs(rad2deg(r.final_error)), kFinalErrDeg);
        EXPECT_LT(std::abs(r.final_speed_error), 1e-3);
      }
    }
  }
}

TEST(marine_Autopilot, OutputAlwaysWithinActuatorLimits) {
  for (const char* name : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(name));
    const VesselModel m(p);
    Autopilot ap(m, p.autopilot);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> A(-10.0, 10.0);
    for (int i = 0; i < 2000; ++i) {
      const VesselState s{0, 0, A(rng), A(rng), A(rng) * 0.3, A(rng) * 0.1};
      const Tau t = ap.compute(s, A(rng), std::abs(A(rng)) * 2.0, 0.1);
      ASSERT_GE(t.surge_n, p.surge_force_min_n);
      ASSERT_LE(t.surge_n, p.surge_force_max_n);
      ASSERT_GE(t.sway_n, p.sway_force_min_n);
      ASSERT_LE(t.sway_n, p.sway_force_max_n);
      ASSERT_GE(t.yaw_nm, m.yaw_moment_min() - 1e-9);
      ASSERT_LE(t.yaw_nm, m.yaw_moment_max() + 1e-9);
      if (p.yaw_actuation == YawActuation::kRudderLever) {
        ASSERT_NEAR(t.yaw_nm, p.rudder_lever_m * t.sway_n, 1e-9);
      }
    }
  }
}

TEST(marine_Autopilot, LargeStepIsSaturatedAndRateLimited) {
  const VesselParams p = telemetron_params();
  const test::StepResult r = course_step(p, 0.0, deg2rad(120.0), 6.0, 5.0, 100.0, deg2rad(1.0));
  EXPECT_DOUBLE_EQ(r.max_abs_sway_force, p.sway_force_max_n);  // full rudder used
  EXPECT_LE(r.max_abs_surge_force, p.surge_force_max_n);
  // The turn rate stays near the configured limit instead of what the rudder allows.
  const VesselModel m(p);
  Autopilot ap(m, p.autopilot);
  VesselState s;
  s.u = 6.0;
  double r_max = 0.0;
  for (int i = 0; i < 400; ++i) {
    m.step(s, ap.compute(s, deg2rad(120.0), 6.0, 0.1), 0.1);
    r_max = std::max(r_max, std::abs(s.r));
  }
  EXPECT_LT(r_max, 1.15 * p.autopilot.yaw_rate_max_radps);
  EXPECT_GT(r_max, 0.8 * p.autopilot.yaw_rate_max_radps);
}

TEST(marine_Autopilot, SpeedStepIsFirstOrderWithoutSteadyStateError) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  Autopilot ap(m, p.autopilot);
  VesselState s;
  s.u = 2.0;
  const double dt = 0.01;
  // Feedback linearisation makes u_dot = kp_u (u_c - u) while unsaturated: after
  // one time constant 63 % of a small step is done.
  const double u_c = 3.0;
  for (int i = 0; i < static_cast<int>(1.0 / p.autopilot.kp_u / dt); ++i)
    m.step(s, ap.compute(s, 0.0, u_c, dt), dt);
  EXPECT_NEAR((s.u - 2.0) / (u_c - 2.0), 1.0 - std::exp(-1.0), 0.01);
  for (int i = 0; i < 3000; ++i) m.step(s, ap.compute(s, 0.0, u_c, dt), dt);
  EXPECT_NEAR(s.u, u_c, 1e-6);
  // A request above what the vessel can do ends at full thrust and max speed.
  for (int i = 0; i < 20000; ++i) m.step(s, ap.compute(s, 0.0, 20.0, dt), dt);
  EXPECT_NEAR(s.u, m.max_surge_speed(), 1e-3);
  EXPECT_DOUBLE_EQ(ap.compute(s, 0.0, 20.0, dt).surge_n, p.surge_force_max_n);
  EXPECT_TRUE(ap.diagnostics().surge_saturated);
}

TEST(marine_Autopilot, HeadingErrorWrapsTheShortWayAcrossPi) {
  const VesselParams p = telemetron_params();
  Autopilot ap(p);
  VesselState s;
  s.u = 5.0;
  s.heading = deg2rad(179.0);
  // Target -179 deg is 2 deg to starboard, not 358 deg to port.
  Tau t = ap.compute_heading(s, deg2rad(-179.0), 5.0);
  EXPECT_GT(t.yaw_nm, 0.0);
  EXPECT_NEAR(ap.diagnostics().heading_error, deg2rad(2.0), 1e-12);
  s.heading = deg2rad(-179.0);
  t = ap.compute_heading(s, deg2rad(179.0), 5.0);
  EXPECT_LT(t.yaw_nm, 0.0);
  EXPECT_NEAR(ap.diagnostics().heading_error, deg2rad(-2.0), 1e-12);
  // Closed loop across the seam: from 170 to -170 deg is a 20 deg starboard turn.
  const test::StepResult r =
      course_step(p, deg2rad(170.0), deg2rad(-170.0), 5.0, 30.0, 150.0, deg2rad(1.0));
  EXPECT_LT(rad2deg(r.overshoot), kOvershootDeg);
  EXPECT_LT(std::abs(rad2deg(r.final_error)), kFinalErrDeg);
  EXPECT_GE(r.settle_time, 0.0);
}

TEST(marine_Autopilot, CrabCompensationRemovesCourseErrorInCrossCurrent) {
  VesselParams p = telemetron_params();
  const Current cross{0.0, 0.5};  // 0.5 m/s setting east while steering north
  const test::StepResult with =
      course_step(p, 0.0, deg2rad(10.0), 5.0, 100.0, 300.0, deg2rad(1.0), 0.1, cross);
  EXPECT_LT(std::abs(rad2deg(with.final_error)), kFinalErrDeg);
  p.autopilot.crab_compensation = false;
  const test::StepResult without =
      course_step(p, 0.0, deg2rad(10.0), 5.0, 100.0, 300.0, deg2rad(1.0), 0.1, cross);
  // Without it the ship sails the heading, and the current sets it off course.
  EXPECT_GT(std::abs(rad2deg(without.final_error)), 3.0);
}

TEST(marine_Autopilot, SpeedIntegralRemovesCurrentInducedSpeedError) {
  // Feedback linearisation cancels damping of the ground velocity, but damping acts
  // on the water-relative velocity: in a current a P-only speed loop keeps an error.
  VesselParams p = telemetron_params();
  const Current head{-0.8, 0.0};
  const test::StepResult p_only =
      course_step(p, 0.0, 0.0, 5.0, 10.0, 200.0, deg2rad(1.0), 0.1, head);
  EXPECT_GT(std::abs(p_only.final_speed_error), 0.1);
  p.autopilot.ki_u = 0.2;
  const test::StepResult pi = course_step(p, 0.0, 0.0, 5.0, 10.0, 200.0, deg2rad(1.0), 0.1, head);
  EXPECT_LT(std::abs(pi.final_speed_error), 1e-3);
}

TEST(marine_Autopilot, AntiWindupLimitsOvershootAfterLongSaturation) {
  VesselParams p = telemetron_params();
  p.autopilot.ki_u = 0.2;
  p.autopilot.integral_limit_u = 50.0;  // a loose clamp: conditional integration must act
  const VesselModel m(p);
  Autopilot ap(m, p.autopilot);
  VesselState s;
  const double dt = 0.1;
  // 100 s asking for an unreachable 15 m/s: integrating the error would wind up.
  for (int i = 0; i < 1000; ++i) m.step(s, ap.compute(s, 0.0, 15.0, dt), dt);
  ASSERT_NEAR(s.u, m.max_surge_speed(), 0.01);
  // Then 9 m/s, just below the maximum: a wound-up integrator would hold full thrust.
  for (int i = 0; i < 150; ++i) m.step(s, ap.compute(s, 0.0, 9.0, dt), dt);
  EXPECT_NEAR(s.u, 9.0, 0.05);
}

TEST(marine_Autopilot, HeadingIntegralIsBoundedAndConverges) {
  VesselParams p = load_vessel_params(test::vessel_file("osd1"));
  p.autopilot.ki_psi = 0.05;
  const test::StepResult r = course_step(p, 0.0, deg2rad(60.0), 3.0, 10.0, 300.0, deg2rad(1.0));
  EXPECT_LT(std::abs(rad2deg(r.final_error)), kFinalErrDeg);
  EXPECT_LT(rad2deg(r.overshoot), 10.0);
}

TEST(marine_Autopilot, CopiesCarryIndependentState) {
  VesselParams p = telemetron_params();
  p.autopilot.ki_u = 0.5;
  Autopilot a(p);
  VesselState s;
  s.u = 1.0;
  for (int i = 0; i < 10; ++i) a.compute(s, 0.0, 3.0, 0.1);
  Autopilot b = a;  // the predictor copies like this
  const Tau ta = a.compute(s, 0.0, 3.0, 0.1);
  const Tau tb = b.compute(s, 0.0, 3.0, 0.1);
  EXPECT_DOUBLE_EQ(ta.surge_n, tb.surge_n);
  b.reset();
  EXPECT_LT(b.compute(s, 0.0, 3.0, 0.0).surge_n, a.compute(s, 0.0, 3.0, 0.0).surge_n);
}

}  // namespace
}  // namespace pelorus::marine
