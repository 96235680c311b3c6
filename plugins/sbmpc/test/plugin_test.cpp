// The built plugin library driven through the C ABI with a minimal fake host:
// descriptor sanity, a decision from messages, and the documented fallback (a command on
// every step: hold the last one, then stop). Frame NED, positive offset = starboard.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <pelorus/abi/pelorus.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

struct FakeHost {
  pel_host_t host{};
  const pel_plugin_descriptor_t* desc = nullptr;
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> strings;
  std::vector<pel_colav_command_t> commands;
  int diagnostics = 0;
  uint32_t last_behaviours = 0;
  int64_t now = 0;
};

FakeHost* self(const pel_host_t* h) {
  return static_cast<FakeHost*>(h->host_data);
}

void h_log(const pel_host_t*, pel_log_level_t, const char* m) {
  std::fprintf(stderr, "log: %s\n", m);
}
int64_t h_now(const pel_host_t* h) {
  return self(h)->now;
}
pel_status_t h_publish(const pel_host_t* h, uint32_t port, const void* msg) {
  if (port == 0) self(h)->commands.push_back(*static_cast<const pel_colav_command_t*>(msg));
  if (port == 1) {
    self(h)->diagnostics++;
    self(h)->last_behaviours = static_cast<const pel_colav_diagnostics_t*>(msg)->behaviours.count;
  }
  return PEL_OK;
}
// Every parameter takes the default of the descriptor (parsed from its YAML text).
pel_status_t h_param(const pel_host_t* h, const char* name, pel_param_value_t* out) {
  FakeHost* f = self(h);
  for (uint32_t i = 0; i < f->desc->param_count; ++i) {
    const pel_param_descriptor_t& p = f->desc->params[i];
    if (std::strcmp(p.name, name) != 0) continue;
    *out = pel_param_value_t{};
    out->type = p.type;
    out->is_set = p.default_yaml != nullptr;
    if (!p.default_yaml) return PEL_OK;
    const std::string y = p.default_yaml;
    switch (p.type) {
      case PEL_PARAM_DOUBLE:
        out->d = std::strtod(y.c_str(), nullptr);
        break;
      case PEL_PARAM_INT:
        out->i = std::strtoll(y.c_str(), nullptr, 10);
        break;
      case PEL_PARAM_BOOL:
        out->i = y == "true";
        break;
      case PEL_PARAM_DOUBLE_ARRAY: {
        auto& v = f->arrays[name];
        v.clear();
        const char* c = y.c_str() + 1;
        while (*c && *c != ']') {
          char* end;
          v.push_back(std::strtod(c, &end));
          c = end;
          while (*c == ',' || *c == ' ') ++c;
        }
        out->array = v.data();
        out->array_count = uint32_t(v.size());
        break;
      }
      default:
        f->strings[name] = "";
        out->s = f->strings[name].c_str();
        out->is_set = 1;
    }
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

class sbmpc_plugin : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_sbmpc.so";
    lib_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(lib_, nullptr) << dlerror();
    auto* entry = static_cast<const pel_plugin_entry_t*>(dlsym(lib_, PEL_ENTRY_SYMBOL));
    ASSERT_NE(entry, nullptr);
    ASSERT_EQ(entry->init(nullptr), PEL_OK);
    const pel_plugin_factory_t* fac =
        static_cast<const pel_plugin_factory_t*>(entry->get_factory(PEL_PLUGIN_FACTORY_ID));
    ASSERT_EQ(fac->plugin_count(fac), 1u);
    fake_.desc = fac->plugin_descriptor(fac, 0);
    ASSERT_STREQ(fake_.desc->id, "org.pelorus.sbmpc");
    fake_.host.struct_size = sizeof(pel_host_t);
    fake_.host.host_data = &fake_;
    fake_.host.node_name = "colav";
    fake_.host.log = h_log;
    fake_.host.now_ns = h_now;
    fake_.host.publish = h_publish;
    fake_.host.get_param = h_param;
    fake_.host.seed = h_seed;
    fake_.host.request_stop = h_stop;
    fake_.host.input_connected = h_connected;
    char err[256] = {0};
    inst_ = fac->create(fac, "org.pelorus.sbmpc", &fake_.host, err, sizeof err);
    ASSERT_NE(inst_, nullptr) << err;
    ASSERT_EQ(inst_->configure(inst_), PEL_OK) << inst_->last_error(inst_);
    ASSERT_EQ(inst_->activate(inst_), PEL_OK);
  }
  void TearDown() override {
    if (inst_) inst_->destroy(inst_);
    // The library stays loaded: unloading while gtest holds no references is fine but
    // unnecessary for a test process.
  }
  void nav(int64_t t, bool valid = true) {
    pel_nav_state_t n{};
    n.header.struct_size = sizeof n;
    n.header.stamp_ns = t;
    n.valid = valid ? PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY : 0;
    n.surge_mps = 5;
    n.speed_mps = 5;
    ASSERT_EQ(inst_->on_input(inst_, 0, &n), PEL_OK);
  }
  void obstacles(int64_t t) {
    pel_obstacle_t o{};
    o.id = 4;
    o.north_m = 1700;
    o.speed_mps = 5;
    o.course_rad = M_PI;
    o.v_north_mps = -5;
    o.length_m = 10;
    o.sigma_speed_mps = 0.1;
    o.sigma_course_rad = 0.02;
    o.age_s = 100;
    o.loss_factor = 1;
    pel_obstacles_t m{};
    m.header.struct_size = sizeof m;
    m.header.stamp_ns = t;
    m.obstacles = {&o, 1, sizeof o};
    ASSERT_EQ(inst_->on_input(inst_, 1, &m), PEL_OK);
  }
  pel_colav_command_t step(double t_s) {
    fake_.now = int64_t(t_s * 1e9);
    EXPECT_EQ(inst_->step(inst_, fake_.now), PEL_OK) << inst_->last_error(inst_);
    EXPECT_FALSE(fake_.commands.empty());
    return fake_.commands.back();
  }
  void* lib_ = nullptr;
  const pel_plugin_t* inst_ = nullptr;
  FakeHost fake_;
};

TEST_F(sbmpc_plugin, DescriptorHasDocumentedPorts) {
  ASSERT_EQ(fake_.desc->input_count, 3u);
  EXPECT_STREQ(fake_.desc->inputs[0].name, "nav");
  EXPECT_TRUE(fake_.desc->inputs[0].flags & PEL_PORT_REQUIRED);
  EXPECT_STREQ(fake_.desc->inputs[1].schema, PEL_SCHEMA_OBSTACLES);
  ASSERT_EQ(fake_.desc->output_count, 2u);
  EXPECT_STREQ(fake_.desc->outputs[0].schema, PEL_SCHEMA_COLAV_COMMAND);
  EXPECT_EQ(fake_.desc->kind, uint32_t(PEL_KIND_COLLISION_AVOIDANCE));
}

TEST_F(sbmpc_plugin, HeadOnFromMessagesTurnsStarboardNED) {
  nav(0);
  obstacles(0);
  const pel_colav_command_t c = step(0);
  EXPECT_EQ(c.mode, uint32_t(PEL_COLAV_OFFSETS));
  EXPECT_EQ(c.active, 1u);
  EXPECT_GT(c.course_offset_rad, 0.0);
  EXPECT_EQ(fake_.last_behaviours, 39u);
}

TEST_F(sbmpc_plugin, AlwaysCommandsThenHoldsThenStopsWhenBlind) {
  // No inputs at all: nominal command, not active.
  pel_colav_command_t c = step(0);
  EXPECT_EQ(c.active, 0u);
  EXPECT_EQ(c.speed_factor, 1.0);
  EXPECT_EQ(c.course_offset_rad, 0.0);
  // A decision, then the inputs stop.
  nav(5000000000LL);
  obstacles(5000000000LL);
  const pel_colav_command_t decided = step(5);
  ASSERT_EQ(decided.active, 1u);
  nav(10000000000LL, false);  // navigation lost its fix
  c = step(10);               // 5 s since the last decision: hold it
  EXPECT_EQ(c.course_offset_rad, decided.course_offset_rad);
  EXPECT_EQ(c.speed_factor, decided.speed_factor);
  c = step(30);  // nav now also stale, 25 s since the last decision: stop, keep the offset
  EXPECT_EQ(c.speed_factor, 0.0);
  EXPECT_EQ(c.active, 1u);
  EXPECT_EQ(c.course_offset_rad, decided.course_offset_rad);
  EXPECT_EQ(fake_.commands.size(), 4u);  // one command per step, always
}

}  // namespace
