// Vessel model: steady speed vs damping, energy decay, turning, saturation, RK4
// order, current, wrapping.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pelorus/marine/marine.hpp"
#include "test_util.hpp"

namespace pelorus::marine {
namespace {

// Kinetic energy 0.5 nu^T M nu with the symmetric mass matrix.
double kinetic_energy(const VesselModel& m, const VesselState& s) {
  return 0.5 * (m.m11() * s.u * s.u + m.m22() * s.v * s.v + 2.0 * m.m23() * s.v * s.r +
                m.m33() * s.r * s.r);
}

TEST(marine_VesselModel, SteadySurgeAtFullThrustMatchesDamping) {
  const VesselModel m(telemetron_params());
  // 13100 = 50 u + 135 u^2  =>  u = (-50 + sqrt(50^2 + 4 * 135 * 13100)) / (2 * 135)
  const double expected = (-50.0 + std::sqrt(2500.0 + 4.0 * 135.0 * 13100.0)) / 270.0;
  EXPECT_NEAR(expected, 9.667, 1e-3);
  EXPECT_NEAR(m.max_surge_speed(), expected, 1e-9);

  VesselState s;
  // Ask for more than the limit: saturation must cap it at 13100 N.
  m.advance(s, Tau{1e6, 0.0, 0.0}, 120.0, 0.1);
  EXPECT_NEAR(s.u, expected, 1e-3);
  EXPECT_NEAR(s.v, 0.0, 1e-12);
  EXPECT_NEAR(s.heading, 0.0, 1e-12);
  EXPECT_NEAR(s.east, 0.0, 1e-9);
  EXPECT_GT(s.north, 900.0);
}

TEST(marine_VesselModel, SteadySurgeSpeedOfOtherVessels) {
  for (const char* name : {"munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(name));
    const VesselModel m(p);
    VesselState s;
    m.advance(s, Tau{p.surge_force_max_n, 0.0, 0.0}, 400.0, 0.1);
    EXPECT_NEAR(s.u, m.max_surge_speed(), 1e-3) << name;
    // The files document full thrust ~ their nominal maximum speed.
    EXPECT_NEAR(s.u, p.max_speed_mps, 0.05) << name;
  }
}

TEST(marine_VesselModel, UnforcedMotionLosesEnergyMonotonically) {
  for (const char* name : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselModel m(load_vessel_params(test::vessel_file(name)));
    VesselState s;
    s.u = 6.0;
    s.v = -1.0;
    s.r = 0.2;
    double e_prev = kinetic_energy(m, s);
    for (int i = 0; i < 6000; ++i) {
      m.step(s, Tau{}, 0.1);
      const double e = kinetic_energy(m, s);
      ASSERT_LE(e, e_prev + 1e-9) << name << " step " << i;
      e_prev = e;
    }
    EXPECT_LT(e_prev, 1e-3 * kinetic_energy(m, VesselState{0, 0, 0, 6.0, -1.0, 0.2})) << name;
  }
}

TEST(marine_VesselModel, PowerBalanceCoriolisDoesNoWork) {
  // dE/dt = nu^T M nu_dot = -nu^T D(nu) nu for tau = 0: Coriolis (rigid-body and
  // added mass) must be energy neutral. Random states, vessel with added mass.
  const VesselParams p = load_vessel_params(test::vessel_file("munkholmen2"));
  const VesselModel m(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-5.0, 5.0), R(-0.5, 0.5);
  for (int i = 0; i < 200; ++i) {
    VesselState s{0.0, 0.0, U(rng), U(rng), U(rng) * 0.3, R(rng)};
    const StateDerivative d = m.derivative(s, Tau{});
    const double power = s.u * m.m11() * d.u + s.v * (m.m22() * d.v + m.m23() * d.r) +
                         s.r * (m.m23() * d.v + m.m33() * d.r);
    const double dissipation =
        -(s.u * (p.X_u * s.u + p.X_uu * std::abs(s.u) * s.u + p.X_uuu * std::pow(s.u, 3)) +
          s.v * (p.Y_v * s.v + p.Y_r * s.r + p.Y_vv * std::abs(s.v) * s.v +
                 p.Y_vvv * std::pow(s.v, 3)) +
          s.r * (p.N_v * s.v + p.N_r * s.r + p.N_rr * std::abs(s.r) * s.r +
                 p.N_rrr * std::pow(s.r, 3)));
    EXPECT_NEAR(power, -dissipation, 1e-6 * (1.0 + std::abs(dissipation)));
    EXPECT_LE(power, 1e-9);
  }
}

TEST(marine_VesselModel, TurningCircleIsStarboardAndSane) {
  const VesselParams p = telemetron_params();
  const VesselModel m(p);
  VesselState s;
  s.u = 5.0;
  // Full surge thrust, full positive (starboard) rudder.
  const Tau tau{1e9, 1e9, 0.0};
  const Tau sat = m.saturate(tau);
  EXPECT_DOUBLE_EQ(sat.yaw_nm, p.rudder_lever_m * p.sway_force_max_n);
  m.advance(s, tau, 120.0, 0.05);  // reach the steady turn
  EXPECT_GT(s.r, 0.0);             // starboard
  double n_min = 1e9, n_max = -1e9, e_min = 1e9, e_max = -1e9;
  const double r_before = s.r;
  for (int i = 0; i < 2000; ++i) {  // 100 s, several circles
    m.step(s, tau, 0.05);
    n_min = std::min(n_min, s.north);
    n_max = std::max(n_max, s.north);
    e_min = std::min(e_min, s.east);
    e_max = std::max(e_max, s.east);
  }
  EXPECT_NEAR(s.r, r_before, 1e-6);  // steady
  const GroundVelocity g = ground_velocity(s);
  const double diameter_from_rates = 2.0 * g.speed / s.r;
  // The swept box of a steady circle is a square of side = tactical diameter.
  EXPECT_NEAR(n_max - n_min, diameter_from_rates, 0.02 * diameter_from_rates);
  EXPECT_NEAR(e_max - e_min, diameter_from_rates, 0.02 * diameter_from_rates);
  // Sanity: a few boat lengths, not a pirouette nor a straight line.
  EXPECT_GT(diameter_from_rates, 1.0 * p.length_m);
  EXPECT_LT(diameter_from_rates, 50.0 * p.length_m);
  // In a starboard turn the bow points inside the circle: drift (beta) is to port.
  EXPECT_LT(s.v, 0.0);
}

TEST(marine_VesselModel, SaturationRudderLeverAndIndependent) {
  const VesselModel t(telemetron_params());
  Tau out = t.saturate(Tau{-1e9, -1e9, 12345.0});
  EXPECT_DOUBLE_EQ(out.surge_n, -6550.0);
  EXPECT_DOUBLE_EQ(out.sway_n, -645.0);
  EXPECT_DOUBLE_EQ(out.yaw_nm, -645.0 * 4.0);  // lever * Fy, commanded N ignored
  out = t.saturate(Tau{100.0, 10.0, 0.0});
  EXPECT_DOUBLE_EQ(out.surge_n, 100.0);
  EXPECT_DOUBLE_EQ(out.yaw_nm, 40.0);
  out = t.saturate(Tau{std::nan(""), std::nan(""), 0.0});
  EXPECT_EQ(out.surge_n, 0.0);
  EXPECT_EQ(out.sway_n, 0.0);

  const VesselParams mp = load_vessel_params(test::vessel_file("munkholmen2"));
  ASSERT_EQ(mp.yaw_actuation, YawActuation::kIndependent);
  const VesselModel mk(mp);
  out = mk.saturate(Tau{1e9, 1e9, -1e9});
  EXPECT_DOUBLE_EQ(out.surge_n, mp.surge_force_max_n);
  EXPECT_DOUBLE_EQ(out.sway_n, mp.sway_force_max_n);
  EXPECT_DOUBLE_EQ(out.yaw_nm, mp.yaw_moment_min_nm);
  EXPECT_DOUBLE_EQ(mk.yaw_moment_max(), mp.yaw_moment_max_nm);
}

TEST(marine_VesselModel, Rk4IsFourthOrder) {
  const VesselModel m(load_vessel_params(test::vessel_file("osd1")));
  const Tau tau{3000.0, 500.0, 0.0};
  auto run = [&](double dt) {
    VesselState s;
    s.u = 2.0;
    s.r = 0.1;
    m.advance(s, tau, 20.0, dt);
    return s;
  };
  const VesselState ref = run(0.005);
  const VesselState a = run(0.4), b = run(0.2);
  const double ea = std::hypot(a.north - ref.north, a.east - ref.east);
  const double eb = std::hypot(b.north - ref.north, b.east - ref.east);
  ASSERT_GT(eb, 0.0);
  // Halving the step should cut the error ~16x; accept >= 10x.
  EXPECT_GT(ea / eb, 10.0) << ea << " " << eb;
}

TEST(marine_VesselModel, UnforcedShipDriftsWithTheCurrent) {
  const VesselModel m(load_vessel_params(test::vessel_file("munkholmen2")));
  const Current c{0.3, -0.8};
  VesselState s;
  s.heading = 1.0;
  s.u = 2.0;
  m.advance(s, Tau{}, 3000.0, 0.2, c);
  const GroundVelocity g = ground_velocity(s);
  EXPECT_NEAR(g.v_north, c.north_mps, 1e-3);
  EXPECT_NEAR(g.v_east, c.east_mps, 1e-3);
  EXPECT_NEAR(s.r, 0.0, 1e-6);
}

TEST(marine_VesselModel, HeadingWrapsAcrossPi) {
  const VesselModel m(telemetron_params());
  VesselState s;
  s.heading = deg2rad(175.0);
  s.u = 5.0;
  s.r = 0.2;
  bool crossed = false;
  double prev = s.heading;
  for (int i = 0; i < 100; ++i) {
    m.step(s, Tau{}, 0.1);
    ASSERT_GE(s.heading, -kPi);
    ASSERT_LT(s.heading, kPi);
    if (prev > 3.0 && s.heading < -3.0) crossed = true;
    prev = s.heading;
  }
  EXPECT_TRUE(crossed);
}

TEST(marine_Angles, WrapAndDiff) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(kPi), -kPi);
  EXPECT_NEAR(wrap_to_pi(3.0 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_to_pi(-7.0 * kPi - 0.1), kPi - 0.1, 1e-9);
  EXPECT_NEAR(wrap_to_pi(1e6), std::remainder(1e6, 2.0 * kPi), 1e-6);
  EXPECT_NEAR(angle_diff(deg2rad(-179.0), deg2rad(179.0)), deg2rad(2.0), 1e-12);
  EXPECT_NEAR(angle_diff(deg2rad(179.0), deg2rad(-179.0)), deg2rad(-2.0), 1e-12);
  EXPECT_NEAR(wrap_to_2pi(-0.5), 2.0 * kPi - 0.5, 1e-12);
  EXPECT_NEAR(knots2mps(10.0), 5.1444, 1e-4);
}

}  // namespace
}  // namespace pelorus::marine
