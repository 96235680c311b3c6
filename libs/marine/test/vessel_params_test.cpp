// Vessel parameter files: the shipped files load and match the reference; every
// kind of bad input is rejected with file:line and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pelorus/marine/marine.hpp"
#include "test_util.hpp"

namespace pelorus::marine {
namespace {

const char* kGood = R"(name: t
length_m: 8.0
width_m: 3.0
rigid_body: {mass_kg: 3980.0, inertia_z_kgm2: 19703.0}
linear_damping: {X_u: -50.0, Y_v: -200.0, N_r: -1281.0}
quadratic_damping: {X_uu: -135.0, Y_vv: -2000.0}
cubic_damping: {N_rrr: -3224.0}
actuators:
  surge_force_n: [-6550.0, 13100.0]
  sway_force_n: [-645.0, 645.0]
  rudder_lever_m: 4.0
)";

std::string error_of(const std::string& text) {
  try {
    parse_vessel_params(text, "v.yaml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

TEST(marine_VesselParams, ShippedTelemetronMatchesReference) {
  const VesselParams p = load_vessel_params(test::vessel_file("telemetron"));
  const VesselParams r = telemetron_params();
  EXPECT_EQ(p.name, "telemetron");
  EXPECT_EQ(p.mass_kg, 3980.0);
  EXPECT_EQ(p.inertia_z_kgm2, 19703.0);
  EXPECT_EQ(p.length_m, 8.0);
  EXPECT_EQ(p.width_m, 3.0);
  for (auto [a, b] : {std::pair{p.X_u, r.X_u},
                      {p.Y_v, r.Y_v},
                      {p.N_r, r.N_r},
                      {p.X_uu, r.X_uu},
                      {p.Y_vv, r.Y_vv},
                      {p.N_rrr, r.N_rrr},
                      {p.surge_force_min_n, -6550.0},
                      {p.surge_force_max_n, 13100.0},
                      {p.sway_force_max_n, 645.0},
                      {p.rudder_lever_m, 4.0},
                      {p.X_udot, 0.0}})
    EXPECT_EQ(a, b);
  EXPECT_EQ(p.autopilot.kp_u, 1.0);
  EXPECT_EQ(p.autopilot.kp_psi, 5.0);
  EXPECT_EQ(p.autopilot.kd_psi, 1.0);
  EXPECT_NEAR(p.max_speed_mps, knots2mps(34.0), 1e-12);
  EXPECT_NE(p.source.find("telemetron.yaml"), std::string::npos);
}

TEST(marine_VesselParams, AllShippedFilesLoad) {
  for (const char* n : {"telemetron", "munkholmen2", "osd1"}) {
    const VesselParams p = load_vessel_params(test::vessel_file(n));
    EXPECT_EQ(p.name, n);
    EXPECT_NO_THROW(VesselModel{p});
  }
  const VesselParams m = load_vessel_params(test::vessel_file("munkholmen2"));
  EXPECT_EQ(m.length_m, 14.0);
  EXPECT_EQ(m.width_m, 6.0);
  const VesselParams o = load_vessel_params(test::vessel_file("osd1"));
  EXPECT_EQ(o.length_m, 12.0);
  EXPECT_EQ(o.width_m, 3.0);
}

TEST(marine_VesselParams, MinimalTextParsesWithDefaults) {
  const VesselParams p = parse_vessel_params(kGood, "v.yaml");
  EXPECT_EQ(p.yaw_actuation, YawActuation::kRudderLever);
  EXPECT_EQ(p.cg_x_m, 0.0);
  EXPECT_EQ(p.autopilot.kp_psi, AutopilotGains{}.kp_psi);
}

TEST(marine_VesselParams, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of(replace(kGood, "  rudder_lever_m: 4.0", "  rudder_levr_m: 4.0"));
  EXPECT_NE(e.find("v.yaml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("actuators.rudder_levr_m"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  const std::string top = error_of(std::string(kGood) + "colour: red\n");
  EXPECT_NE(top.find("v.yaml:12:"), std::string::npos) << top;
  EXPECT_NE(top.find("colour"), std::string::npos) << top;
}

TEST(marine_VesselParams, NanAndInfAreRejected) {
  std::string e = error_of(replace(kGood, "mass_kg: 3980.0", "mass_kg: .nan"));
  EXPECT_NE(e.find("v.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("rigid_body.mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
  e = error_of(replace(kGood, "X_u: -50.0", "X_u: -.inf"));
  EXPECT_NE(e.find("linear_damping.X_u"), std::string::npos) << e;
}

TEST(marine_VesselParams, NegativeOrZeroMassAndSizesAreRejected) {
  std::string e = error_of(replace(kGood, "mass_kg: 3980.0", "mass_kg: -3980.0"));
  EXPECT_NE(e.find("v.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = error_of(replace(kGood, "length_m: 8.0", "length_m: 0"));
  EXPECT_NE(e.find("v.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("length_m"), std::string::npos) << e;
  e = error_of(replace(kGood, "inertia_z_kgm2: 19703.0", "inertia_z_kgm2: 0"));
  EXPECT_NE(e.find("inertia_z_kgm2"), std::string::npos) << e;
}

TEST(marine_VesselParams, WrongSignDampingIsRejected) {
  const std::string e = error_of(replace(kGood, "Y_v: -200.0", "Y_v: 200.0"));
  EXPECT_NE(e.find("v.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("linear_damping.Y_v"), std::string::npos) << e;
  EXPECT_NE(e.find("<= 0"), std::string::npos) << e;
}

TEST(marine_VesselParams, MissingAndMalformedFieldsAreRejected) {
  std::string e = error_of(replace(kGood, "  sway_force_n: [-645.0, 645.0]\n", ""));
  EXPECT_NE(e.find("actuators.sway_force_n"), std::string::npos) << e;
  EXPECT_NE(e.find("required"), std::string::npos) << e;
  e = error_of(replace(kGood, "[-645.0, 645.0]", "[645.0, -645.0]"));
  EXPECT_NE(e.find("v.yaml:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("min > max"), std::string::npos) << e;
  e = error_of(replace(kGood, "[-645.0, 645.0]", "[-645.0]"));
  EXPECT_NE(e.find("[min, max]"), std::string::npos) << e;
  e = error_of(replace(kGood, "width_m: 3.0", "width_m: wide"));
  EXPECT_NE(e.find("v.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  e = error_of(replace(kGood, "name: t\n", ""));
  EXPECT_NE(e.find("name"), std::string::npos) << e;
  e = error_of(std::string(kGood) + "  yaw: sideways\n");
  EXPECT_NE(e.find("actuators.yaw"), std::string::npos) << e;
  EXPECT_NE(e.find("sideways"), std::string::npos) << e;
  e = error_of(
      replace(kGood, "  rudder_lever_m: 4.0\n", "  rudder_lever_m: 4.0\n  rudder_lever_m: 5.0\n"));
  EXPECT_NE(e.find("duplicate"), std::string::npos) << e;
  e = error_of("");
  EXPECT_NE(e.find("v.yaml"), std::string::npos) << e;
}

TEST(marine_VesselParams, SyntaxErrorAndMissingFile) {
  std::string e = error_of(replace(kGood, "width_m: 3.0", "width_m: [3.0"));
  EXPECT_NE(e.find("v.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax"), std::string::npos) << e;
  try {
    load_vessel_params("/nonexistent/boat.yaml");
    FAIL() << "no throw";
  } catch (const ParamError& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/boat.yaml"), std::string::npos);
  }
}

TEST(marine_VesselParams, AutopilotSectionAndIndependentYaw) {
  const std::string txt =
      replace(kGood, "  rudder_lever_m: 4.0\n",
              "  yaw: independent\n  yaw_moment_nm: [-100.0, 200.0]\n") +
      "autopilot: {kp_psi: 2.0, kd_psi: 3.0, yaw_rate_max_deg_s: 10.0, crab_compensation: "
      "false}\n";
  const VesselParams p = parse_vessel_params(txt, "v.yaml");
  EXPECT_EQ(p.yaw_actuation, YawActuation::kIndependent);
  EXPECT_EQ(p.yaw_moment_min_nm, -100.0);
  EXPECT_EQ(p.yaw_moment_max_nm, 200.0);
  EXPECT_EQ(p.autopilot.kp_psi, 2.0);
  EXPECT_EQ(p.autopilot.kd_psi, 3.0);
  EXPECT_NEAR(p.autopilot.yaw_rate_max_radps, deg2rad(10.0), 1e-12);
  EXPECT_FALSE(p.autopilot.crab_compensation);
  const std::string e = error_of(std::string(kGood) + "autopilot: {kp_psi: -1}\n");
  EXPECT_NE(e.find("autopilot.kp_psi"), std::string::npos) << e;
  EXPECT_NE(e.find("v.yaml:12:"), std::string::npos) << e;
}

TEST(marine_VesselParams, ValidateCatchesCodeBuiltNonsense) {
  VesselParams p = telemetron_params();
  p.mass_kg = -1.0;
  EXPECT_THROW(VesselModel{p}, ParamError);
  p = telemetron_params();
  p.X_u = p.X_uu = p.X_uuu = 0.0;  // no surge damping: infinite speed
  EXPECT_THROW(validate_vessel_params(p), ParamError);
  p = telemetron_params();
  p.N_rrr = std::nan("");
  EXPECT_THROW(validate_vessel_params(p), ParamError);
}

}  // namespace
}  // namespace pelorus::marine
