// The built obstacle-manager plugin through the C ABI (SDK FakeHost): ground-truth mode
// skips the own ship, output is sorted and carries age / l_i, a scan going back in time is
// rejected without failing the call, and tracks on charted land are not obstacles.
#include <gtest/gtest.h>

#include <pelorus/sdk/testing.hpp>
#include <string>
#include <vector>

namespace {

using pelorus::testing::FakeHost;

const std::string kPlugin = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_obstacle_manager.so";

// An Obstacles message's entries, copied (spans are valid only during publish).
std::vector<pel_obstacle_t> obstacles(const void* msg) {
  const auto* m = static_cast<const pel_obstacles_t*>(msg);
  const auto* o = static_cast<const pel_obstacle_t*>(m->obstacles.data);
  return {o, o + m->obstacles.count};
}

pel_vessel_truth_t vessel(uint32_t id, uint32_t flags, double n, double e) {
  pel_vessel_truth_t v{};
  v.id = id;
  v.flags = flags;
  v.north_m = n;
  v.east_m = e;
  v.v_north_mps = -3;
  v.speed_mps = 3;
  v.length_m = 14;
  return v;
}

TEST(obstacle_manager_plugin, GroundTruthModeThroughTheAbi) {
  FakeHost h(kPlugin, "org.pelorus.obstacle_manager", "om");
  ASSERT_STREQ(h.descriptor()->id, "org.pelorus.obstacle_manager");
  EXPECT_EQ(h.descriptor()->kind, uint32_t(PEL_KIND_OBSTACLE_MANAGER));
  std::vector<std::vector<pel_obstacle_t>> outputs;
  h.on_publish = [&](uint32_t, const void* msg) { outputs.push_back(obstacles(msg)); };
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK);
  for (int t = 0; t <= 20; ++t) {
    std::vector<pel_vessel_truth_t> vs = {vessel(7, 0, 2000 - 3.0 * t, 300),
                                          vessel(0, PEL_VESSEL_OWN_SHIP, 0, 0),
                                          vessel(3, 0, 1500 - 3.0 * t, -200)};
    pel_ground_truth_t g{};
    g.header.struct_size = sizeof g;
    g.header.stamp_ns = int64_t(t) * 1000000000LL;
    g.vessels = {vs.data(), uint32_t(vs.size()), sizeof(pel_vessel_truth_t)};
    ASSERT_EQ(h.input(1, &g), PEL_OK);
    ASSERT_EQ(h.step(g.header.stamp_ns), PEL_OK);
  }
  ASSERT_EQ(outputs.back().size(), 2u);  // own ship skipped
  const pel_obstacle_t& a = outputs.back()[0];
  EXPECT_EQ(a.id, 3u);  // sorted by id
  EXPECT_EQ(a.source, uint32_t(PEL_OBSTACLE_SRC_TRUTH));
  EXPECT_EQ(a.status, uint32_t(PEL_OBSTACLE_TRACKED));
  EXPECT_NEAR(a.north_m, 1440, 2.0);
  EXPECT_NEAR(a.speed_mps, 3.0, 0.05);
  EXPECT_DOUBLE_EQ(a.length_m, 14.0);
  EXPECT_DOUBLE_EQ(a.age_s, 20.0);
  EXPECT_DOUBLE_EQ(a.loss_factor, 1.0);
  // A message from the past: rejected with a warning, the call itself succeeds.
  pel_ground_truth_t old{};
  old.header.struct_size = sizeof old;
  old.header.stamp_ns = 5000000000LL;
  ASSERT_EQ(h.input(1, &old), PEL_OK);
  ASSERT_FALSE(h.logs.empty());
  EXPECT_GE(h.logs.back().level, PEL_LOG_WARN);
  EXPECT_NE(h.logs.back().text.find("backwards"), std::string::npos) << h.logs.back().text;
}

// Tracks on the scenario's charted land (here Munkholmen, an island polygon at the origin of
// scenarios/trondheim) are not obstacles; a track in the water next to it is.
TEST(obstacle_manager_plugin, TracksOnChartedLandAreIgnored) {
  for (bool masked : {false, true}) {
    FakeHost h(kPlugin, "org.pelorus.obstacle_manager", "om");
    if (masked)
      h.set("scenario",
            std::string(PELORUS_SOURCE_DIR) + "/scenarios/trondheim/trd04_headon_munkholmen.yaml");
    std::vector<std::vector<pel_obstacle_t>> outputs;
    h.on_publish = [&](uint32_t, const void* msg) { outputs.push_back(obstacles(msg)); };
    ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
    ASSERT_EQ(h.activate(), PEL_OK);
    for (int t = 0; t <= 5; ++t) {
      pel_track_t on_island{}, afloat{};
      on_island.id = 1;
      on_island.status = PEL_TRACK_CONFIRMED;
      on_island.state[0] = 10;  // Munkholmen: about 120 m x 200 m around (0, 0)
      on_island.state[1] = -20;
      afloat.id = 2;
      afloat.status = PEL_TRACK_CONFIRMED;
      afloat.state[0] = 1000 - 3.0 * t;
      afloat.state[1] = 300;
      afloat.state[2] = -3;
      std::vector<pel_track_t> ts = {on_island, afloat};
      pel_tracks_t m{};
      m.header.struct_size = sizeof m;
      m.header.stamp_ns = int64_t(t) * 1000000000LL;
      m.tracks = {ts.data(), uint32_t(ts.size()), sizeof(pel_track_t)};
      ASSERT_EQ(h.input(0, &m), PEL_OK);
      ASSERT_EQ(h.step(m.header.stamp_ns), PEL_OK);
    }
    ASSERT_EQ(outputs.back().size(), masked ? 1u : 2u) << masked;
    EXPECT_EQ(outputs.back().back().id, 2u);
  }
}

}  // namespace
