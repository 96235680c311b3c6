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
