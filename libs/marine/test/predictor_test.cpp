// Own-ship predictor: same trajectory as the explicit plugin+sim loop, accuracy of
// the fast closed-loop integration, behaviours (offsets, speed factors), buffers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "pelorus/marine/marine.hpp"
#include "test_util.hpp"

namespace pelorus::marine {
namespace {

LosGuidance north_path() {
  return LosGuidance({{0, 0, 7.0}, {3000, 0, 7.0}, {3000, 3000, 7.0}}, LosParams{});
}

VesselState start() {
  VesselState s;
  s.u = 7.0;
  s.east = 30.0;
  return s;
}

TEST(marine_Predictor, ZeroOrderHoldEqualsTheExplicitLoop) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  const Autopilot ap(p);
  PredictionConfig cfg;
  cfg.zero_order_hold = true;
  cfg.dt = 0.1;
  cfg.horizon = 120.0;
  cfg.output_interval = 2.0;
  std::vector<PredictionSample> out(prediction_sample_count(cfg));
  ASSERT_EQ(out.size(), 61u);
  const double chi_m = deg2rad(30.0), u_m = 0.5;
  ASSERT_EQ(predict_own_ship(m, ap, start(), north_path(), chi_m, u_m, cfg, out), out.size());

  Autopilot a2 = ap;
  LosGuidance g = north_path();
  VesselState s = start();
  for (int i = 1; i <= 1200; ++i) {
    const Reference r = g.update(s.north, s.east);
    m.step(s, a2.compute(s, r.course + chi_m, r.speed * u_m, 0.1), 0.1);
    if (i % 20 == 0) {
      const PredictionSample& o = out[i / 20];
      ASSERT_NEAR(o.t, i * 0.1, 1e-9);
      ASSERT_DOUBLE_EQ(o.north, s.north);
      ASSERT_DOUBLE_EQ(o.east, s.east);
      ASSERT_DOUBLE_EQ(o.heading, s.heading);
      const GroundVelocity gv = ground_velocity(s);
      ASSERT_NEAR(o.course, gv.course, 1e-12);
      ASSERT_NEAR(o.speed, gv.speed, 1e-12);
      ASSERT_NEAR(o.v_north, gv.v_north, 1e-12);
    }
  }
}

TEST(marine_Predictor, FastClosedLoopTracksFineReferenceForAll39Behaviours) {
  // Default config (RK4 of the closed loop at 0.5 s) against the plugin's own
  // discretisation at 0.05 s. Bound documented in README.md.
  for (const char* name : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(name));
    const VesselModel m(p);
    const Autopilot ap(p);
    PredictionConfig fast;
    PredictionConfig fine;
    fine.zero_order_hold = true;
    fine.dt = 0.05;
    std::vector<PredictionSample> a(prediction_sample_count(fast)),
        b(prediction_sample_count(fine));
    ASSERT_EQ(a.size(), 61u);
    ASSERT_EQ(b.size(), 61u);
    VesselState s0 = start();
    s0.u = 0.7 * m.max_surge_speed();
    LosGuidance g({{0, 0, s0.u}, {3000, 0, s0.u}, {3000, 3000, s0.u}}, LosParams{});
    double worst = 0.0;
    for (int k = -6; k <= 6; ++k)
      for (double um : {1.0, 0.5, 0.0}) {
        predict_own_ship(m, ap, s0, g, deg2rad(15.0 * k), um, fast, a);
        predict_own_ship(m, ap, s0, g, deg2rad(15.0 * k), um, fine, b);
        for (std::size_t i = 0; i < a.size(); ++i) {
          ASSERT_DOUBLE_EQ(a[i].t, b[i].t);
          worst = std::max(worst, std::hypot(a[i].north - b[i].north, a[i].east - b[i].east));
        }
      }
    std::printf("%s: worst fast-vs-fine position difference %.2f m\n", name, worst);
    EXPECT_LT(worst, 10.0) << name;
  }
}

// The steady-state fast path against the full integration: all 39 behaviours,
// three vessels, course hold and LOS over a path with two turns (leg switches while
// frozen resume the integration), four speeds. Bound documented in README.md.
TEST(marine_Predictor, SteadyStatePathWithinBoundOfFullIntegration) {
  for (const char* name : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(name));
    const VesselModel m(p);
    const Autopilot ap(p);
    PredictionConfig full;
    full.dt = 2.5;  // SB-MPC's guidance step (RK4 sub-steps of 0.5 s)
    PredictionConfig fast = full;
    fast.steady.enabled = true;
    std::vector<PredictionSample> a(prediction_sample_count(full)), b(a.size());
    double worst = 0.0, worst_course = 0.0, worst_speed = 0.0;
    int frozen_runs = 0;
    for (int los = 0; los < 2; ++los)
      for (double frac : {0.3, 0.5, 0.7, 1.0}) {
        const double u = frac * m.max_surge_speed();
        const LosGuidance g({{0, 0, u}, {1500, 0, u}, {1500, 1500, u}, {3000, 1500, u}},
                            LosParams{});
        VesselState s0;
        s0.u = u;
        s0.east = los ? 10.0 : 0.0;
        for (int k = -6; k <= 6; ++k)
          for (double um : {1.0, 0.5, 0.0}) {
            const double chi_m = deg2rad(15.0 * k);
            if (los) {
              predict_own_ship(m, ap, s0, g, chi_m, um, full, a);
              predict_own_ship(m, ap, s0, g, chi_m, um, fast, b);
            } else {
              predict_own_ship_course_hold(m, ap, s0, 0.0, u, chi_m, um, full, a);
              predict_own_ship_course_hold(m, ap, s0, 0.0, u, chi_m, um, fast, b);
            }
            for (std::size_t i = 0; i < a.size(); ++i) {
              ASSERT_EQ(a[i].t, b[i].t);
              worst = std::max(worst, std::hypot(a[i].north - b[i].north, a[i].east - b[i].east));
              worst_speed = std::max(
                  worst_speed, std::hypot(a[i].v_north - b[i].v_north, a[i].v_east - b[i].v_east));
              if (a[i].speed > 1.0)
                worst_course =
                    std::max(worst_course, std::abs(angle_diff(a[i].course, b[i].course)));
            }
            // The fast path must actually engage: the last sample is exactly on the
            // equilibrium (sway 0 => course over ground == heading).
            frozen_runs += b.back().course == b.back().heading;
          }
      }
    std::printf(
        "%s: steady-state path vs full: worst position %.3f m, course (> 1 m/s) "
        "%.4f rad, velocity %.4f m/s; settled in %d of 312 runs\n",
        name, worst, worst_course, worst_speed, frozen_runs);
    EXPECT_LT(worst, 1.0) << name;
    EXPECT_LT(worst_course, deg2rad(2.0)) << name;
    EXPECT_LT(worst_speed, 0.08) << name;
    EXPECT_GT(frozen_runs, 200) << name;
  }
}

// LOS quasi-steady phase against the same prediction without it, on one straight leg
// (position error) and on a zig-zag path (leg switches). Away from switches the error is
// the heading lag the kinematic phase leaves out; at a switch the ship reaches the
// switching point a few decimetres earlier or later, which can move the switch by one
// guidance step (2.5 s) -- the same sensitivity the integration has to its own start state.
TEST(marine_Predictor, QuasiSteadyPhaseWithinBoundOfIntegration) {
  for (const char* name : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(name));
    const VesselModel m(p);
    const Autopilot ap(p);
    PredictionConfig ref;
    ref.dt = 2.5;
    ref.steady.enabled = true;
    PredictionConfig fast = ref;
    fast.steady.quasi_steady = true;
    std::vector<PredictionSample> a(prediction_sample_count(ref)), b(a.size());
    double worst_leg = 0.0, worst_switch = 0.0, worst_speed = 0.0;
    int engaged = 0, runs = 0;
    for (int zigzag = 0; zigzag < 2; ++zigzag)
      for (double frac : {0.3, 0.5, 0.7, 1.0}) {
        const double u = frac * m.max_surge_speed();
        const LosGuidance g =
            zigzag ? LosGuidance({{0, 0, u}, {1500, 0, u}, {1500, 1500, u}, {3000, 1500, u}})
                   : LosGuidance({{0, 0, u}, {20000, 0, u}});
        for (double e0 : {0.0, 10.0, -60.0}) {
          VesselState s0;
          s0.u = u;
          s0.east = e0;
          for (int k = -6; k <= 6; ++k)
            for (double um : {1.0, 0.5}) {
              const double chi_m = deg2rad(15.0 * k);
              predict_own_ship(m, ap, s0, g, chi_m, um, ref, a);
              predict_own_ship(m, ap, s0, g, chi_m, um, fast, b);
              bool on = false;
              for (std::size_t i = 0; i < a.size(); ++i) {
                ASSERT_EQ(a[i].t, b[i].t);
                const double d = std::hypot(a[i].north - b[i].north, a[i].east - b[i].east);
                (zigzag ? worst_switch : worst_leg) =
                    std::max(zigzag ? worst_switch : worst_leg, d);
                if (!zigzag) worst_speed = std::max(worst_speed, std::abs(a[i].speed - b[i].speed));
                // Engaged: no sway in the fast prediction where the integration still has it.
                on |= std::abs(angle_diff(a[i].course, a[i].heading)) > 1e-3 &&
                      std::abs(angle_diff(b[i].course, b[i].heading)) < 1e-9;
              }
              engaged += on;
              ++runs;
            }
        }
      }
    std::printf(
        "%s: quasi-steady vs integration: one leg worst %.2f m (speed %.3f m/s), "
        "with leg switches %.2f m; engaged in %d of %d runs\n",
        name, worst_leg, worst_speed, worst_switch, engaged, runs);
    EXPECT_LT(worst_leg, 20.0) << name;
    EXPECT_LT(worst_speed, 0.05) << name;
    EXPECT_LT(worst_switch, 50.0) << name;
    EXPECT_GT(engaged, runs / 4) << name;
  }
}

TEST(marine_Predictor, SteadyStatePathIsExactOnTheEquilibrium) {
  // Already on the equilibrium of the command: the fast path gives the straight line
  // at constant speed, as the full integration does (up to rounding).
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  const Autopilot ap(p);
  PredictionConfig fast;
  fast.dt = 2.5;
  fast.steady.enabled = true;
  std::vector<PredictionSample> out(prediction_sample_count(fast));
  VesselState s;
  s.u = 6.0;
  s.heading = deg2rad(30.0);
  predict_own_ship_course_hold(m, ap, s, deg2rad(30.0), 6.0, 0.0, 1.0, fast, out);
  for (const PredictionSample& o : out) {
    EXPECT_NEAR(o.north, 6.0 * o.t * std::cos(deg2rad(30.0)), 1e-9);
    EXPECT_NEAR(o.east, 6.0 * o.t * std::sin(deg2rad(30.0)), 1e-9);
    EXPECT_DOUBLE_EQ(o.speed, 6.0);
  }
  // Stop: comes to rest and stays there.
  predict_own_ship_course_hold(m, ap, s, deg2rad(30.0), 6.0, 0.0, 0.0, fast, out);
  EXPECT_EQ(out.back().speed, 0.0);
  EXPECT_EQ(out.back().north, out[out.size() - 2].north);
  // Unreachable speed (above full thrust): settles at the top speed.
  predict_own_ship_course_hold(m, ap, s, deg2rad(30.0), 20.0, 0.0, 1.0, fast, out);
  EXPECT_DOUBLE_EQ(out.back().speed, m.max_surge_speed());
  // With a current the fast path is not used (its equilibrium assumes none).
  fast.current = {0.3, 0.0};
  PredictionConfig full = fast;
  full.steady.enabled = false;
  std::vector<PredictionSample> ref(out.size());
  predict_own_ship_course_hold(m, ap, s, deg2rad(30.0), 6.0, deg2rad(30.0), 1.0, fast, out);
  predict_own_ship_course_hold(m, ap, s, deg2rad(30.0), 6.0, deg2rad(30.0), 1.0, full, ref);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].north, ref[i].north);
}

TEST(marine_Predictor, BehavioursDoWhatTheySay) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  const Autopilot ap(p);
  const PredictionConfig cfg;
  std::vector<PredictionSample> nominal(prediction_sample_count(cfg)), stb(nominal.size()),
      port(nominal.size()), stop(nominal.size()), slow(nominal.size());
  const LosGuidance g({{0, 0, 7.0}, {10000, 0, 7.0}}, LosParams{});
  predict_own_ship(m, ap, start(), g, 0.0, 1.0, cfg, nominal);
  predict_own_ship(m, ap, start(), g, deg2rad(45.0), 1.0, cfg, stb);
  predict_own_ship(m, ap, start(), g, deg2rad(-45.0), 1.0, cfg, port);
  predict_own_ship(m, ap, start(), g, 0.0, 0.0, cfg, stop);
  predict_own_ship(m, ap, start(), g, 0.0, 0.5, cfg, slow);
  const PredictionSample& n = nominal.back();
  EXPECT_NEAR(n.t, 300.0, 1e-9);
  EXPECT_NEAR(n.east, 0.0, 1.0);  // converged onto the path
  EXPECT_NEAR(n.north, 7.0 * 300.0, 30.0);
  EXPECT_NEAR(n.speed, 7.0, 0.05);
  // Offsets are relative to LOS: the ship settles where atan(e / Delta) = chi_m.
  EXPECT_NEAR(stb.back().east, 145.0, 5.0);
  EXPECT_NEAR(port.back().east, -145.0, 5.0);
  EXPECT_NEAR(stb.back().course, 0.0, deg2rad(1.0));
  EXPECT_LT(stop.back().speed, 0.2);
  EXPECT_LT(stop.back().north, 200.0);
  EXPECT_NEAR(slow.back().speed, 3.5, 0.05);
}

TEST(marine_Predictor, CourseHoldAndCurrent) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  const Autopilot ap(p);
  PredictionConfig cfg;
  cfg.current = {0.0, 0.5};
  std::vector<PredictionSample> out(prediction_sample_count(cfg));
  VesselState s;
  s.u = 5.0;
  s.heading = deg2rad(90.0);
  predict_own_ship_course_hold(m, ap, s, deg2rad(90.0), 5.0, deg2rad(-90.0), 1.0, cfg, out);
  // chi_c = 0 (north); the crab compensation holds the course over ground in the
  // eastward current once settled.
  EXPECT_NEAR(out.back().course, 0.0, deg2rad(0.5));
  EXPECT_NEAR(out.back().v_east, 0.0, 0.05);
}

TEST(marine_Predictor, BufferHandlingAndInputsUntouched) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  Autopilot ap(p);
  LosGuidance g = north_path();
  g.update(0.0, 30.0);
  const LosState before = g.state();
  PredictionConfig cfg;
  std::vector<PredictionSample> small(10);
  EXPECT_EQ(predict_own_ship(m, ap, start(), g, 0.0, 1.0, cfg, small), 10u);
  EXPECT_NEAR(small[9].t, 45.0, 1e-9);
  EXPECT_EQ(predict_own_ship(m, ap, start(), g, 0.0, 1.0, cfg, {}), 0u);
  EXPECT_EQ(g.state().leg, before.leg);
  cfg.dt = 0.0;
  EXPECT_EQ(prediction_sample_count(cfg), 0u);
  EXPECT_EQ(predict_own_ship(m, ap, start(), g, 0.0, 1.0, cfg, small), 0u);
  OwnShipPredictor pred(p);
  EXPECT_EQ(pred.sample_count(), 61u);
  std::vector<PredictionSample> full(pred.sample_count());
  EXPECT_EQ(pred.predict(start(), g, 0.0, 1.0, full), 61u);
  EXPECT_EQ(full[0].north, start().north);
}

}  // namespace
}  // namespace pelorus::marine
