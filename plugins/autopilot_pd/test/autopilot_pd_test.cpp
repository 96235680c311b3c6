// autopilot_pd: the core (input combination, validation, timeouts, closed loop)
// and the built module loaded with dlopen and driven through the C ABI.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <pelorus/abi/pelorus.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <map>
#include <pelorus/sdk/testing.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "autopilot_pd_core.hpp"
#include "pelorus/marine/marine.hpp"

namespace pelorus::autopilot_pd {
namespace {

const std::string kVessel = std::string(PELORUS_SOURCE_DIR) + "/configs/vessels/telemetron.yaml";
constexpr int64_t kMs = 1000000;

pel_nav_state_t nav_of(const marine::VesselState& s, int64_t t_ns) {
  pel_nav_state_t n{};
  n.header.struct_size = sizeof n;
  n.header.stamp_ns = t_ns;
  n.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
  n.north_m = s.north;
  n.east_m = s.east;
  n.heading_rad = s.heading;
  n.surge_mps = s.u;
  n.sway_mps = s.v;
  n.yaw_rate_radps = s.r;
  const marine::GroundVelocity g = marine::ground_velocity(s);
  n.course_rad = g.course;
  n.speed_mps = g.speed;
  return n;
}

pel_guidance_reference_t guidance(double chi, double u, int64_t t_ns) {
  pel_guidance_reference_t g{};
  g.header.struct_size = sizeof g;
  g.header.stamp_ns = t_ns;
  g.course_rad = chi;
  g.speed_mps = u;
  return g;
}

pel_colav_command_t offsets(double chi_m, double u_m, int64_t t_ns) {
  pel_colav_command_t c{};
  c.header.struct_size = sizeof c;
  c.header.stamp_ns = t_ns;
  c.mode = PEL_COLAV_OFFSETS;
  c.course_offset_rad = chi_m;
  c.speed_factor = u_m;
  c.behaviour = -1;
  return c;
}

CoreConfig config() {
  CoreConfig c;
  c.vessel = marine::load_vessel_params(kVessel);
  return c;
}

TEST(autopilot_pd_Core, NeedsGuidanceAndValidNav) {
  AutopilotPdCore core(config());
  marine::VesselState s;
  s.u = 5.0;
  std::string why;
  EXPECT_FALSE(core.on_nav(nav_of(s, 0), &why));
  EXPECT_NE(why.find("no guidance"), std::string::npos);
  EXPECT_TRUE(core.on_guidance(guidance(0.0, 5.0, 0)).empty());
  pel_nav_state_t bad = nav_of(s, 100 * kMs);
  bad.valid = PEL_NAV_VALID_POSITION;
  EXPECT_FALSE(core.on_nav(bad, &why));
  EXPECT_NE(why.find("heading"), std::string::npos);
  bad = nav_of(s, 100 * kMs);
  bad.yaw_rate_radps = std::nan("");
  EXPECT_FALSE(core.on_nav(bad, &why));
  EXPECT_NE(why.find("non-finite"), std::string::npos);
  EXPECT_TRUE(core.on_nav(nav_of(s, 200 * kMs), &why));
  EXPECT_FALSE(core.on_guidance(guidance(std::nan(""), 5.0, 0)).empty());
  EXPECT_FALSE(core.on_guidance(guidance(0.0, -1.0, 0)).empty());
}

TEST(autopilot_pd_Core, ColavOffsetsReferencesAndTimeout) {
  AutopilotPdCore core(config());
  marine::VesselState s;
  s.u = 5.0;
  core.on_guidance(guidance(marine::deg2rad(170.0), 6.0, 0));
  EXPECT_TRUE(core.on_colav(offsets(marine::deg2rad(30.0), 0.5, 0)).empty());
  auto out = core.on_nav(nav_of(s, 100 * kMs), nullptr);
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->colav_applied);
  EXPECT_NEAR(out->course_cmd, marine::deg2rad(-160.0), 1e-12);  // 170 + 30 wrapped
  EXPECT_NEAR(out->speed_cmd, 3.0, 1e-12);

  pel_colav_command_t ref = offsets(0.0, 1.0, 200 * kMs);
  ref.mode = PEL_COLAV_REFERENCES;
  ref.course_ref_rad = 0.5;
  ref.speed_ref_mps = 2.0;
  EXPECT_TRUE(core.on_colav(ref).empty());
  core.on_guidance(guidance(marine::deg2rad(170.0), 6.0, 200 * kMs));
  out = core.on_nav(nav_of(s, 300 * kMs), nullptr);
  EXPECT_NEAR(out->course_cmd, 0.5, 1e-12);
  EXPECT_NEAR(out->speed_cmd, 2.0, 1e-12);

  // Invalid commands are refused and the previous one stays.
  EXPECT_FALSE(core.on_colav(offsets(std::nan(""), 1.0, 0)).empty());
  EXPECT_FALSE(core.on_colav(offsets(0.0, -0.5, 0)).empty());
  pel_colav_command_t weird = offsets(0.0, 1.0, 0);
  weird.mode = 7;
  EXPECT_FALSE(core.on_colav(weird).empty());

  // 16 s later the COLAV command (stamped 0.2 s) is stale: guidance alone.
  core.on_guidance(guidance(1.0, 4.0, 16000 * kMs));
  out = core.on_nav(nav_of(s, 16100 * kMs), nullptr);
  EXPECT_FALSE(out->colav_applied);
  EXPECT_NEAR(out->course_cmd, 1.0, 1e-12);
  EXPECT_NEAR(out->speed_cmd, 4.0, 1e-12);
  // And 10 s without guidance: hold the course, stop making way.
  out = core.on_nav(nav_of(s, 26100 * kMs), nullptr);
  EXPECT_NEAR(out->course_cmd, 1.0, 1e-12);
  EXPECT_EQ(out->speed_cmd, 0.0);
}

TEST(autopilot_pd_Core, ClosedLoopCourseStepSettles) {
  // Core at 10 Hz driving the model: the plugin path gives the library's response.
  const CoreConfig cfg = config();
  AutopilotPdCore core(cfg);
  const marine::VesselModel model(cfg.vessel);
  marine::VesselState s;
  s.u = 6.0;
  const double target = marine::deg2rad(-100.0);
  core.on_guidance(guidance(target, 6.0, 0));
  for (int i = 0; i < 1500; ++i) {
    const int64_t t = int64_t(i) * 100 * kMs;
    core.on_guidance(guidance(target, 6.0, t));
    const auto out = core.on_nav(nav_of(s, t), nullptr);
    ASSERT_TRUE(out);
    const pel_actuator_command_t& a = out->command;
    ASSERT_LE(std::abs(a.sway_force_n), cfg.vessel.sway_force_max_n);
    ASSERT_LE(a.surge_force_n, cfg.vessel.surge_force_max_n);
    ASSERT_EQ(a.header.stamp_ns, t);
    model.step(s, marine::Tau{a.surge_force_n, a.sway_force_n, a.yaw_moment_nm}, 0.1);
  }
  EXPECT_NEAR(marine::angle_diff(marine::ground_velocity(s).course, target), 0.0,
              marine::deg2rad(0.05));
  EXPECT_NEAR(s.u, 6.0, 1e-3);
}

// ---- the built module through the C ABI ------------------------------------

// The SDK's FakeHost on the autopilot module; `params` are the graph values, applied when
// the test configures, and every actuator command is kept.
class Module : public pelorus::testing::FakeHost {
 public:
  Module()
      : pelorus::testing::FakeHost(AUTOPILOT_PD_PLUGIN, "org.pelorus.autopilot_pd", "autopilot") {
    desc = descriptor();
    on_publish = [this](uint32_t, const void* m) {
      published.push_back(*static_cast<const pel_actuator_command_t*>(m));
    };
  }
  pel_status_t configure() {
    for (const auto& [k, v] : params) set(k, v);
    return create_and_configure();
  }
  std::string error() const { return last_error(); }

  std::map<std::string, std::string> params;
  std::vector<pel_actuator_command_t> published;
  const pel_plugin_descriptor_t* desc = nullptr;
};

TEST(autopilot_pd_Module, DescriptorMatchesManifest) {
  Module m;
  EXPECT_EQ(m.desc->kind, uint32_t(PEL_KIND_CONTROLLER));
  ASSERT_EQ(m.desc->input_count, 3u);
  EXPECT_STREQ(m.desc->inputs[0].name, "nav");
  EXPECT_STREQ(m.desc->inputs[0].schema, PEL_SCHEMA_NAV_STATE);
  EXPECT_EQ(m.desc->inputs[0].flags & PEL_PORT_REQUIRED, PEL_PORT_REQUIRED);
  EXPECT_STREQ(m.desc->inputs[1].name, "guidance");
  EXPECT_STREQ(m.desc->inputs[1].schema, PEL_SCHEMA_GUIDANCE_REFERENCE);
  EXPECT_STREQ(m.desc->inputs[2].name, "colav");
  EXPECT_STREQ(m.desc->inputs[2].schema, PEL_SCHEMA_COLAV_COMMAND);
  EXPECT_EQ(m.desc->inputs[2].flags & PEL_PORT_REQUIRED, 0u);
  ASSERT_EQ(m.desc->output_count, 1u);
  EXPECT_STREQ(m.desc->outputs[0].name, "actuator");
  EXPECT_STREQ(m.desc->outputs[0].schema, PEL_SCHEMA_ACTUATOR_COMMAND);
  // The manifest is generated (ctest -R manifest checks it is current); this names what it misses.
  std::ifstream f(std::string(PELORUS_SOURCE_DIR) +
                  "/plugins/autopilot_pd/autopilot_pd.plugin.yaml");
  const std::string manifest((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  for (uint32_t i = 0; i < m.desc->param_count; ++i)
    EXPECT_NE(manifest.find(std::string("- name: ") + m.desc->params[i].name + "\n"),
              std::string::npos)
        << m.desc->params[i].name;
}

TEST(autopilot_pd_Module, ConfigErrorsAreReported) {
  {
    Module m;
    EXPECT_EQ(m.configure(), PEL_ERR_CONFIG);
    EXPECT_NE(m.error().find("vessel"), std::string::npos) << m.error();
  }
  {
    Module m;
    m.params["vessel"] = "/nonexistent.yaml";
    EXPECT_EQ(m.configure(), PEL_ERR_CONFIG);
    EXPECT_NE(m.error().find("/nonexistent.yaml"), std::string::npos) << m.error();
  }
  {
    Module m;
    m.params["vessel"] = kVessel;
    m.params["kd_psi"] = "-0.5";
    EXPECT_EQ(m.configure(), PEL_ERR_CONFIG);
    EXPECT_NE(m.error().find("kd_psi"), std::string::npos) << m.error();
  }
}

TEST(autopilot_pd_Module, PublishesOneCommandPerNav) {
  Module m;
  m.params["vessel"] = kVessel;
  m.params["kp_psi"] = "4.0";
  ASSERT_EQ(m.configure(), PEL_OK) << m.error();
  ASSERT_EQ(m.activate(), PEL_OK);
  marine::VesselState s;
  s.u = 5.0;
  s.heading = marine::deg2rad(179.0);
  const pel_nav_state_t nav = nav_of(s, 100 * kMs);
  // Nav before any guidance: nothing published, noted in the log.
  ASSERT_EQ(m.input(0, &nav), PEL_OK);
  ASSERT_EQ(m.step(100 * kMs), PEL_OK);
  EXPECT_TRUE(m.published.empty());
  EXPECT_FALSE(m.logs.empty());
  const pel_guidance_reference_t g = guidance(marine::deg2rad(-179.0), 5.0, 100 * kMs);
  ASSERT_EQ(m.input(1, &g), PEL_OK);
  const pel_nav_state_t nav2 = nav_of(s, 200 * kMs);
  ASSERT_EQ(m.input(0, &nav2), PEL_OK);
  ASSERT_EQ(m.step(200 * kMs), PEL_OK);
  ASSERT_EQ(m.published.size(), 1u);
  const pel_actuator_command_t& a = m.published[0];
  EXPECT_EQ(a.header.struct_size, sizeof(pel_actuator_command_t));
  EXPECT_EQ(a.header.stamp_ns, 200 * kMs);
  // 2 deg to starboard across the +-pi seam (4 * 19703 * 0.035 = 2751 N m with the
  // kp_psi override: full starboard rudder, yaw moment = lever 4 m * Fy).
  EXPECT_GT(a.yaw_moment_nm, 0.0);
  EXPECT_NEAR(a.yaw_moment_nm, 4.0 * a.sway_force_n, 1e-9);
  // No new nav: a step publishes nothing more.
  ASSERT_EQ(m.step(300 * kMs), PEL_OK);
  EXPECT_EQ(m.published.size(), 1u);
  // COLAV offsets take effect.
  const pel_colav_command_t c = offsets(marine::deg2rad(-10.0), 1.0, 300 * kMs);
  ASSERT_EQ(m.input(2, &c), PEL_OK);
  const pel_nav_state_t nav3 = nav_of(s, 400 * kMs);
  ASSERT_EQ(m.input(0, &nav3), PEL_OK);
  ASSERT_EQ(m.step(400 * kMs), PEL_OK);
  ASSERT_EQ(m.published.size(), 2u);
  EXPECT_LT(m.published[1].yaw_moment_nm, 0.0);  // -179 - 10 = 171 deg: now to port
  ASSERT_EQ(m.deactivate(), PEL_OK);
}

}  // namespace
}  // namespace pelorus::autopilot_pd
