// los_guidance module through the C ABI, and the end-to-end waypoint mission:
// sim_world.so + los_guidance.so + the marine autopilot closing the loop.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <pelorus/sdk/testing.hpp>
#include <sstream>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using pelorus::testing::FakeHost;

namespace {
const std::string kSrc = PELORUS_SOURCE_DIR;
const std::string kTelemetron = kSrc + "/configs/vessels/telemetron.yaml";

pel_nav_state_t nav_at(double n, double e) {
  pel_nav_state_t m{};
  m.header.struct_size = sizeof m;
  m.valid = PEL_NAV_VALID_POSITION;
  m.north_m = n;
  m.east_m = e;
  return m;
}
}  // namespace

TEST(los_guidance_Node, InlineWaypoints) {
  FakeHost h(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance");
  h.set("waypoints", "[{north: 0, east: 0, speed: 3}, {north: 1000, east: 0, speed: 4}]");
  std::vector<pel_guidance_reference_t> out;
  h.on_publish = [&](uint32_t, const void* m) {
    out.push_back(*static_cast<const pel_guidance_reference_t*>(m));
  };
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.step(0), PEL_OK);
  EXPECT_TRUE(out.empty());          // nothing before the first nav
  const auto nav = nav_at(100, 50);  // 50 m to starboard of the path
  ASSERT_EQ(h.input(0, &nav), PEL_OK);
  ASSERT_EQ(h.step(100000000), PEL_OK);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].header.stamp_ns, 100000000);
  EXPECT_NEAR(out[0].cross_track_m, 50.0, 1e-9);
  EXPECT_NEAR(out[0].course_rad, std::atan(-50.0 / 145.0), 1e-9);  // steer back to port
  EXPECT_NEAR(out[0].speed_mps, 4.0, 1e-12);
  EXPECT_EQ(out[0].leg, 0u);
  EXPECT_EQ(out[0].finished, 0u);
  const auto end = nav_at(1000, 0);
  ASSERT_EQ(h.input(0, &end), PEL_OK);
  ASSERT_EQ(h.step(200000000), PEL_OK);
  EXPECT_EQ(out.back().finished, 1u);
}

TEST(los_guidance_Node, ConfigErrors) {
  {
    FakeHost h(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance");
    EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
    EXPECT_NE(h.last_error().find("exactly one"), std::string::npos) << h.last_error();
  }
  {
    FakeHost h(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance");
    h.set("waypoints", "[{north: 0, east: 0, speed: 3}, {north: 10, eest: 0, speed: 3}]");
    EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
    EXPECT_NE(h.last_error().find("unknown key 'eest'"), std::string::npos) << h.last_error();
  }
  {
    FakeHost h(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance");
    h.set("waypoints", "[{north: 0, east: 0, speed: 3}]");
    EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
    EXPECT_NE(h.last_error().find("at least 2"), std::string::npos) << h.last_error();
  }
  {
    const fs::path bad = fs::temp_directory_path() / "pelorus_los_bad.yaml";
    std::ofstream(bad) << "schema: pelorus.scenario/1\nduration_s: 10\nown_ship: {waypoints: []}\n";
    FakeHost h(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance");
    h.set("scenario", bad.string());
    EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
    EXPECT_NE(h.last_error().find(bad.string() + ":3:"), std::string::npos) << h.last_error();
  }
}

TEST(los_guidance_Node, ScenarioMissionAndSpeedClamp) {
  if (!fs::exists(kTelemetron)) FAIL() << "no " << kTelemetron;
  FakeHost h(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance");
  h.set("scenario", std::string(PELORUS_DATA_DIR) + "/imazu/imazu_cases/imazu01.yaml");
  h.set("max_speed_mps", "9.5");
  std::vector<pel_guidance_reference_t> out;
  h.on_publish = [&](uint32_t, const void* m) {
    out.push_back(*static_cast<const pel_guidance_reference_t*>(m));
  };
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  const auto nav = nav_at(3100, 7507.362032);
  ASSERT_EQ(h.input(0, &nav), PEL_OK);
  ASSERT_EQ(h.step(0), PEL_OK);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].course_rad, 0.0, 1e-6);  // due north
  EXPECT_DOUBLE_EQ(out[0].speed_mps, 9.5);    // 10 m/s clamped
}

// End to end: a three-leg mission sailed by the simulated Telemetron under LOS
// guidance and the marine autopilot, every component the built module or the
// shared library. Bound (documented in plugins/los_guidance/README.md): once
// the first leg is done, |cross-track error| stays below 25 m at all times
// (the overshoot of the 90 deg turns at 5 m/s) and below 2 m once 90 s have
// passed since the last waypoint switch.
TEST(los_guidance_EndToEnd, WaypointMissionCrossTrackBound) {
  if (!fs::exists(kTelemetron)) FAIL() << "no " << kTelemetron;
  const fs::path scen = fs::temp_directory_path() / "pelorus_los_e2e.yaml";
  std::ofstream(scen) << "schema: pelorus.scenario/1\nname: e2e\nduration_s: 1000\n"
                         "own_ship:\n  vessel: "
                      << kTelemetron
                      << "\n  length_m: 8\n  width_m: 3\n"
                         "  waypoints:\n"
                         "    - {north_m: 0, east_m: 0, speed_mps: 5}\n"
                         "    - {north_m: 1200, east_m: 0}\n"
                         "    - {north_m: 1200, east_m: 1200}\n"
                         "    - {north_m: 0, east_m: 1200}\n"
                         "environment:\n  nav_noise: {position_m: 0.1, heading_deg: 0.1}\n";
  FakeHost sim(SIM_WORLD_PLUGIN, "org.pelorus.sim_world", "sim");
  sim.set("scenario", scen.string());
  FakeHost los(LOS_GUIDANCE_PLUGIN, "org.pelorus.los_guidance", "los");
  los.set("scenario", scen.string());
  pelorus::marine::Autopilot ap(pelorus::marine::load_vessel_params(kTelemetron));

  pel_nav_state_t nav{};
  bool have_nav = false;
  sim.on_publish = [&](uint32_t port, const void* m) {
    if (port != 0) return;
    nav = *static_cast<const pel_nav_state_t*>(m);
    have_nav = true;
    ASSERT_EQ(los.input(0, m), PEL_OK);
  };
  pel_guidance_reference_t ref{};
  bool have_ref = false;
  los.on_publish = [&](uint32_t, const void* m) {
    ref = *static_cast<const pel_guidance_reference_t*>(m);
    have_ref = true;
  };
  ASSERT_EQ(sim.create_and_configure(), PEL_OK) << sim.last_error();
  ASSERT_EQ(los.create_and_configure(), PEL_OK) << los.last_error();
  ASSERT_EQ(sim.activate(), PEL_OK);
  ASSERT_EQ(los.activate(), PEL_OK);

  double worst_after_first = 0.0, worst_settled = 0.0;
  double last_switch_t = 0.0;
  uint32_t leg = 0;
  const double dt = 0.1;
  for (int k = 0; k <= 10000 && !sim.stop_requested; ++k) {
    const int64_t t = int64_t(k) * 100000000;
    ASSERT_EQ(sim.step(t), PEL_OK) << sim.last_error();
    ASSERT_TRUE(have_nav);
    ASSERT_EQ(los.step(t), PEL_OK) << los.last_error();
    ASSERT_TRUE(have_ref);
    if (ref.leg != leg) {
      leg = ref.leg;
      last_switch_t = k * dt;
    }
    if (ref.leg >= 1 && !ref.finished) {
      worst_after_first = std::max(worst_after_first, std::abs(ref.cross_track_m));
      if (k * dt - last_switch_t > 90.0)
        worst_settled = std::max(worst_settled, std::abs(ref.cross_track_m));
    }
    const pelorus::marine::VesselState st{nav.north_m,   nav.east_m,   nav.heading_rad,
                                          nav.surge_mps, nav.sway_mps, nav.yaw_rate_radps};
    const pelorus::marine::Tau tau = ap.compute(st, ref.course_rad, ref.speed_mps, dt);
    pel_actuator_command_t cmd{};
    cmd.header.struct_size = sizeof cmd;
    cmd.header.stamp_ns = t;
    cmd.surge_force_n = tau.surge_n;
    cmd.sway_force_n = tau.sway_n;
    cmd.yaw_moment_nm = tau.yaw_nm;
    ASSERT_EQ(sim.input(0, &cmd), PEL_OK);
  }
  EXPECT_EQ(leg, 2u);  // reached the last leg
  EXPECT_LT(worst_after_first, 25.0);
  EXPECT_LT(worst_settled, 2.0);
  RecordProperty("worst_cross_track_after_first_leg_m", std::to_string(worst_after_first));
  RecordProperty("worst_settled_cross_track_m", std::to_string(worst_settled));
  std::printf("worst |e| after first leg %.2f m, settled %.2f m\n", worst_after_first,
              worst_settled);
  ASSERT_EQ(sim.deactivate(), PEL_OK);
}

// ---- through the real host: `pelorus run` on test/data/mission_graph.yaml ----

namespace {

const std::string kGraph = kSrc + "/plugins/los_guidance/test/data/mission_graph.yaml";

using pelorus_test::bin;

bool have_host_and_autopilot() {
  const std::string exe = bin();
  return !exe.empty() && fs::exists(exe) &&
         fs::exists(fs::path(PELORUS_PLUGIN_DIR) / "pelorus_autopilot_pd.so") &&
         fs::exists(kTelemetron);
}

using pelorus_test::slurp;

// Runs the graph; returns the exit code. Output goes to `log`.
int run_graph(const fs::path& dir, const std::string& extra) {
  const std::string cmd = "'" + bin() + "' run '" + kGraph + "' --record '" +
                          (dir / "run.mcap").string() + "' " + extra + " > '" +
                          (dir / "log.txt").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

int export_csv(const fs::path& dir, const std::string& topic, const fs::path& out) {
  const std::string cmd = "'" + bin() + "' export '" + (dir / "run.mcap").string() + "' --topic " +
                          topic + " --format csv --out '" + out.string() + "' > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p,
                                               std::vector<std::string>& header) {
  std::ifstream f(p);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(l);
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (std::getline(f, line)) header = split(line);
  while (std::getline(f, line)) rows.push_back(split(line));
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

}  // namespace

class los_guidance_Host : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_host_and_autopilot()) GTEST_SKIP() << "needs PELORUS_BIN and the autopilot_pd plugin";
    dir_ = fs::temp_directory_path() /
           ("pelorus_los_host_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Same bound as los_guidance_EndToEnd, now with the autopilot_pd plugin and the
// host's scheduler (actuator fed back with one tick delay).
TEST_F(los_guidance_Host, MissionCrossTrackBound) {
  const fs::path summary = dir_ / "summary.json";
  ASSERT_EQ(run_graph(dir_, "--seed 5 --set sim.summary_out=" + summary.string()), 0)
      << slurp(dir_ / "log.txt");
  const std::string js = slurp(summary);
  EXPECT_NE(js.find("\"distance_sailed_m\""), std::string::npos);
  EXPECT_NE(js.find("\"bystander\""), std::string::npos);
  // The run ends on the scenario's duration, reported by sim_world.
  EXPECT_NE(slurp(dir_ / "log.txt").find("duration reached"), std::string::npos);

  ASSERT_EQ(export_csv(dir_, "/guidance/guidance", dir_ / "g.csv"), 0);
  std::vector<std::string> h;
  const auto rows = read_csv(dir_ / "g.csv", h);
  ASSERT_GT(rows.size(), 8000u);
  const size_t c_t = column(h, "log_time_ns"), c_e = column(h, "cross_track_m"),
               c_leg = column(h, "leg"), c_fin = column(h, "finished");
  double worst_after_first = 0.0, worst_settled = 0.0, last_switch = 0.0;
  unsigned leg = 0;
  for (const auto& r : rows) {
    const double t = std::stod(r[c_t]) * 1e-9;
    const unsigned l = unsigned(std::stoul(r[c_leg]));
    if (l != leg) {
      leg = l;
      last_switch = t;
    }
    if (l >= 1 && r[c_fin] == "0") {
      const double e = std::abs(std::stod(r[c_e]));
      worst_after_first = std::max(worst_after_first, e);
      if (t - last_switch > 90.0) worst_settled = std::max(worst_settled, e);
    }
  }
  EXPECT_EQ(leg, 2u);
  EXPECT_LT(worst_after_first, 25.0);
  EXPECT_LT(worst_settled, 2.0);
  std::printf("host run: worst |e| after first leg %.2f m, settled %.2f m\n", worst_after_first,
              worst_settled);
}

TEST_F(los_guidance_Host, SameSeedSameTrajectoriesOtherSeedOtherNoise) {
  auto run = [&](const std::string& seed, const std::string& tag) {
    const fs::path d = dir_ / tag;
    fs::create_directories(d);
    EXPECT_EQ(run_graph(d, "--seed " + seed + " --duration 120"), 0) << slurp(d / "log.txt");
    EXPECT_EQ(export_csv(d, "/sim/truth", d / "truth.csv"), 0);
    EXPECT_EQ(export_csv(d, "/sim/nav", d / "nav.csv"), 0);
    return std::make_pair(slurp(d / "truth.csv"), slurp(d / "nav.csv"));
  };
  const auto a = run("11", "a"), b = run("11", "b"), c = run("12", "c");
  ASSERT_GT(a.first.size(), 10000u);
  EXPECT_EQ(a.first, b.first);  // byte-identical ground truth
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.second, c.second);  // the nav noise follows the seed
}
