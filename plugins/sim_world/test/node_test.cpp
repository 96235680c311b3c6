// The built sim_world module driven through the C ABI (FakeHost): descriptor,
// parameters, published messages, stop request, summary file, config errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <pelorus/sdk/testing.hpp>
#include <sstream>

#include "pelorus/abi/pelorus.h"

namespace fs = std::filesystem;
using pelorus::testing::FakeHost;

namespace {
const std::string kPlugin = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_sim_world.so";
const std::string kSrc = PELORUS_SOURCE_DIR;
const std::string kFig4 = kSrc + "/scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml";
}  // namespace

class sim_world_Node : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kSrc + "/configs/vessels/telemetron.yaml"))
      FAIL() << "no configs/vessels/telemetron.yaml in " << kSrc;
  }
};

TEST_F(sim_world_Node, DescriptorMatchesManifest) {
  FakeHost h(kPlugin, "org.pelorus.sim_world");
  const pel_plugin_descriptor_t* d = h.descriptor();
  EXPECT_EQ(d->kind, uint32_t(PEL_KIND_SIMULATOR));
  ASSERT_EQ(d->input_count, 1u);
  EXPECT_STREQ(d->inputs[0].name, "actuator");
  EXPECT_STREQ(d->inputs[0].schema, PEL_SCHEMA_ACTUATOR_COMMAND);
  EXPECT_EQ(d->inputs[0].flags & PEL_PORT_REQUIRED, 0u);
  ASSERT_EQ(d->output_count, 2u);
  EXPECT_STREQ(d->outputs[0].name, "nav");
  EXPECT_STREQ(d->outputs[1].name, "truth");
  // The manifest is generated (ctest -R manifest checks it is current); this names what it misses.
  std::ifstream mf(kSrc + "/plugins/sim_world/sim_world.plugin.yaml");
  std::stringstream ss;
  ss << mf.rdbuf();
  for (uint32_t i = 0; i < d->param_count; ++i)
    EXPECT_NE(ss.str().find(std::string("- name: ") + d->params[i].name + "\n"), std::string::npos)
        << d->params[i].name;
}

TEST_F(sim_world_Node, PublishesNavAndTruthAndStopsAtTheEnd) {
  FakeHost h(kPlugin, "org.pelorus.sim_world");
  const fs::path out = fs::temp_directory_path() / "pelorus_sim_world_summary.json";
  fs::remove(out);
  h.set("scenario", kFig4);
  h.set("summary_out", out.string());
  int navs = 0, truths = 0;
  pel_nav_state_t last_nav{};
  std::vector<pel_vessel_truth_t> last_truth;
  h.on_publish = [&](uint32_t port, const void* msg) {
    if (port == 0) {
      ++navs;
      last_nav = *static_cast<const pel_nav_state_t*>(msg);
    } else {
      ++truths;
      const auto* g = static_cast<const pel_ground_truth_t*>(msg);
      EXPECT_EQ(g->vessels.stride, sizeof(pel_vessel_truth_t));
      const auto* v = static_cast<const pel_vessel_truth_t*>(g->vessels.data);
      last_truth.assign(v, v + g->vessels.count);
    }
  };
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK);
  // Full thrust ahead, no steering: the own ship runs north on its start course.
  pel_actuator_command_t cmd{};
  cmd.header.struct_size = sizeof cmd;
  cmd.surge_force_n = 2000.0;
  ASSERT_EQ(h.input(0, &cmd), PEL_OK);
  int64_t t = 0;
  for (; !h.stop_requested && t <= int64_t(1100e9); t += int64_t(1e8))
    ASSERT_EQ(h.step(t), PEL_OK) << h.last_error();
  EXPECT_TRUE(h.stop_requested);
  EXPECT_NEAR(double(t) * 1e-9, 1000.1, 1e-6);  // stopped right after the 1000 s duration
  EXPECT_EQ(navs, truths);
  EXPECT_EQ(navs, 10001);
  EXPECT_TRUE(last_nav.valid & PEL_NAV_VALID_LATLON);
  EXPECT_GT(last_nav.north_m, 2000.0);
  ASSERT_EQ(last_truth.size(), 3u);
  EXPECT_EQ(last_truth[0].id, 0u);
  EXPECT_EQ(last_truth[0].flags, uint32_t(PEL_VESSEL_OWN_SHIP));
  EXPECT_STREQ(last_truth[1].name, "Munkholmen II");
  EXPECT_EQ(last_truth[1].flags, 0u);  // non-cooperating
  EXPECT_DOUBLE_EQ(last_truth[1].length_m, 14.0);
  ASSERT_EQ(h.deactivate(), PEL_OK);
  std::ifstream f(out);
  std::stringstream js;
  js << f.rdbuf();
  EXPECT_NE(js.str().find("\"closest_approach_m\""), std::string::npos);
  EXPECT_NE(js.str().find("Ocean Space Drone I"), std::string::npos);
  bool logged = false;
  for (const auto& l : h.logs)
    logged = logged || l.text.find("closest approach") != std::string::npos;
  EXPECT_TRUE(logged);
}

TEST_F(sim_world_Node, BadScenarioIsAConfigErrorWithPosition) {
  const fs::path bad = fs::temp_directory_path() / "pelorus_bad_scenario.yaml";
  std::ofstream(bad) << "schema: pelorus.scenario/1\nduration_s: -5\n";
  FakeHost h(kPlugin, "org.pelorus.sim_world");
  h.set("scenario", bad.string());
  EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(h.last_error().find(bad.string() + ":2:"), std::string::npos) << h.last_error();
  EXPECT_NE(h.last_error().find("must not be negative"), std::string::npos) << h.last_error();
}

TEST_F(sim_world_Node, ColavFileNeedsAVesselForTheOwnShip) {
  FakeHost h(kPlugin, "org.pelorus.sim_world");
  h.set("scenario", std::string(PELORUS_DATA_DIR) + "/imazu/imazu_cases/imazu05.yaml");
  EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(h.last_error().find("own_vessel"), std::string::npos) << h.last_error();
  FakeHost ok(kPlugin, "org.pelorus.sim_world");
  ok.set("scenario", std::string(PELORUS_DATA_DIR) + "/imazu/imazu_cases/imazu05.yaml");
  ok.set("vessel_dir", kSrc + "/configs/vessels");
  ASSERT_EQ(ok.create_and_configure(), PEL_OK) << ok.last_error();
  ASSERT_EQ(ok.activate(), PEL_OK);
  int speed_warnings = 0, map_warnings = 0;
  for (const auto& l : ok.logs) {
    speed_warnings +=
        l.level == PEL_LOG_WARN && l.text.find("reaches at most") != std::string::npos;
    map_warnings += l.level == PEL_LOG_WARN && l.text.find("open water") != std::string::npos;
  }
  EXPECT_EQ(speed_warnings, 1);
  EXPECT_EQ(map_warnings, 1);
}

TEST_F(sim_world_Node, NonFiniteActuatorCommandIsIgnored) {
  FakeHost h(kPlugin, "org.pelorus.sim_world");
  h.set("scenario", kFig4);
  h.set("nav_noise", "false");
  pel_nav_state_t nav{};
  h.on_publish = [&](uint32_t port, const void* msg) {
    if (port == 0) nav = *static_cast<const pel_nav_state_t*>(msg);
  };
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  pel_actuator_command_t cmd{};
  cmd.header.struct_size = sizeof cmd;
  cmd.surge_force_n = std::nan("");
  EXPECT_EQ(h.input(0, &cmd), PEL_OK);
  for (int k = 0; k <= 10; ++k) ASSERT_EQ(h.step(int64_t(k) * 100000000), PEL_OK);
  EXPECT_TRUE(std::isfinite(nav.north_m));
  EXPECT_GT(nav.north_m, 0.0);
}
