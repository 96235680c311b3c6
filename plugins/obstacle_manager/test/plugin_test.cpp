// The built obstacle-manager plugin through the C ABI with a minimal fake host:
// ground-truth mode skips the own ship, output is sorted and carries age / l_i, and a
// scan going back in time is rejected without failing the call.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <pelorus/abi/pelorus.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

struct FakeHost {
  pel_host_t host{};
  const pel_plugin_descriptor_t* desc = nullptr;
  std::vector<std::vector<pel_obstacle_t>> outputs;
  std::vector<std::string> warnings;
  int64_t now = 0;
  std::map<std::string, std::string> strings;  // string/path parameters set by a test
};
FakeHost* self(const pel_host_t* h) {
  return static_cast<FakeHost*>(h->host_data);
}
void h_log(const pel_host_t* h, pel_log_level_t lv, const char* m) {
  if (lv >= PEL_LOG_WARN) self(h)->warnings.push_back(m);
}
int64_t h_now(const pel_host_t* h) {
  return self(h)->now;
}
pel_status_t h_publish(const pel_host_t* h, uint32_t, const void* msg) {
  const auto* m = static_cast<const pel_obstacles_t*>(msg);
  std::vector<pel_obstacle_t> v;
  for (uint32_t i = 0; i < m->obstacles.count; ++i)
    v.push_back(static_cast<const pel_obstacle_t*>(m->obstacles.data)[i]);
  self(h)->outputs.push_back(v);
  return PEL_OK;
}
pel_status_t h_param(const pel_host_t* h, const char* name, pel_param_value_t* out) {
  FakeHost* f = self(h);
  for (uint32_t i = 0; i < f->desc->param_count; ++i) {
    const pel_param_descriptor_t& p = f->desc->params[i];
    if (std::strcmp(p.name, name) != 0) continue;
    *out = pel_param_value_t{};
    out->type = p.type;
    out->is_set = 1;
    const std::string y = p.default_yaml ? p.default_yaml : "0";
    if (auto it = f->strings.find(name); it != f->strings.end())
      out->s = it->second.c_str();
    else if (p.type == PEL_PARAM_BOOL)
      out->i = y == "true";
    else
      out->d = std::strtod(y.c_str(), nullptr);
    return PEL_OK;
  }
  return PEL_ERR_NOT_FOUND;
}
uint64_t h_seed(const pel_host_t*) {
  return 1;
}
void h_stop(const pel_host_t*, const char*) {}
int h_connected(const pel_host_t*, uint32_t) {
  return 1;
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
  const std::string path = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_obstacle_manager.so";
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(lib, nullptr) << dlerror();
  auto* entry = static_cast<const pel_plugin_entry_t*>(dlsym(lib, PEL_ENTRY_SYMBOL));
  ASSERT_NE(entry, nullptr);
  const pel_plugin_factory_t* fac =
      static_cast<const pel_plugin_factory_t*>(entry->get_factory(PEL_PLUGIN_FACTORY_ID));
  FakeHost f;
  f.desc = fac->plugin_descriptor(fac, 0);
  ASSERT_STREQ(f.desc->id, "org.pelorus.obstacle_manager");
  EXPECT_EQ(f.desc->kind, uint32_t(PEL_KIND_OBSTACLE_MANAGER));
  f.host.struct_size = sizeof f.host;
  f.host.host_data = &f;
  f.host.node_name = "om";
  f.host.log = h_log;
  f.host.now_ns = h_now;
  f.host.publish = h_publish;
  f.host.get_param = h_param;
  f.host.seed = h_seed;
  f.host.request_stop = h_stop;
  f.host.input_connected = h_connected;
  char err[256] = {0};
  const pel_plugin_t* p =
      fac->create(fac, "org.pelorus.obstacle_manager", &f.host, err, sizeof err);
  ASSERT_NE(p, nullptr) << err;
  ASSERT_EQ(p->configure(p), PEL_OK) << p->last_error(p);
  ASSERT_EQ(p->activate(p), PEL_OK);
  for (int t = 0; t <= 20; ++t) {
    std::vector<pel_vessel_truth_t> vs = {vessel(7, 0, 2000 - 3.0 * t, 300),
                                          vessel(0, PEL_VESSEL_OWN_SHIP, 0, 0),
                                          vessel(3, 0, 1500 - 3.0 * t, -200)};
    pel_ground_truth_t g{};
    g.header.struct_size = sizeof g;
    g.header.stamp_ns = int64_t(t) * 1000000000LL;
    g.vessels = {vs.data(), uint32_t(vs.size()), sizeof(pel_vessel_truth_t)};
    ASSERT_EQ(p->on_input(p, 1, &g), PEL_OK);
    f.now = g.header.stamp_ns;
    ASSERT_EQ(p->step(p, f.now), PEL_OK);
  }
  ASSERT_EQ(f.outputs.back().size(), 2u);  // own ship skipped
  const pel_obstacle_t& a = f.outputs.back()[0];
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
  ASSERT_EQ(p->on_input(p, 1, &old), PEL_OK);
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_NE(f.warnings.back().find("backwards"), std::string::npos);
  p->destroy(p);
}

// Tracks on the scenario's charted land (here Munkholmen, an island polygon at the origin of
// scenarios/trondheim) are not obstacles; a track in the water next to it is.
TEST(obstacle_manager_plugin, TracksOnChartedLandAreIgnored) {
  const std::string path = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_obstacle_manager.so";
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(lib, nullptr) << dlerror();
  auto* entry = static_cast<const pel_plugin_entry_t*>(dlsym(lib, PEL_ENTRY_SYMBOL));
  const pel_plugin_factory_t* fac =
      static_cast<const pel_plugin_factory_t*>(entry->get_factory(PEL_PLUGIN_FACTORY_ID));
  for (bool masked : {false, true}) {
    FakeHost f;
    f.desc = fac->plugin_descriptor(fac, 0);
    if (masked)
      f.strings["scenario"] =
          std::string(PELORUS_SOURCE_DIR) + "/scenarios/trondheim/trd04_headon_munkholmen.yaml";
    f.host.struct_size = sizeof f.host;
    f.host.host_data = &f;
    f.host.node_name = "om";
    f.host.log = h_log;
    f.host.now_ns = h_now;
    f.host.publish = h_publish;
    f.host.get_param = h_param;
    f.host.seed = h_seed;
    f.host.request_stop = h_stop;
    f.host.input_connected = h_connected;
    char err[256] = {0};
    const pel_plugin_t* p =
        fac->create(fac, "org.pelorus.obstacle_manager", &f.host, err, sizeof err);
    ASSERT_NE(p, nullptr) << err;
    ASSERT_EQ(p->configure(p), PEL_OK) << p->last_error(p);
    ASSERT_EQ(p->activate(p), PEL_OK);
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
      ASSERT_EQ(p->on_input(p, 0, &m), PEL_OK);
      f.now = m.header.stamp_ns;
      ASSERT_EQ(p->step(p, f.now), PEL_OK);
    }
    ASSERT_EQ(f.outputs.back().size(), masked ? 1u : 2u) << masked;
    EXPECT_EQ(f.outputs.back().back().id, 2u);
    p->destroy(p);
  }
}

}  // namespace
