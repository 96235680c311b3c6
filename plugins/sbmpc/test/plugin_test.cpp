// The built plugin library driven through the C ABI (the SDK's FakeHost, every parameter at
// its descriptor default): descriptor sanity, a decision from messages, and the documented
// fallback (a command on every step: hold the last one, then stop). Frame NED, positive
// offset = starboard.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <pelorus/sdk/testing.hpp>
#include <string>
#include <vector>

namespace {

class sbmpc_plugin : public ::testing::Test {
 protected:
  void SetUp() override {
    host_ = std::make_unique<pelorus::testing::FakeHost>(
        std::string(PELORUS_PLUGIN_DIR) + "/pelorus_sbmpc.so", "org.pelorus.sbmpc", "colav");
    desc_ = host_->descriptor();
    host_->on_publish = [this](uint32_t port, const void* msg) {
      if (port == 0) commands_.push_back(*static_cast<const pel_colav_command_t*>(msg));
      if (port == 1) {
        ++diagnostics_;
        last_behaviours_ = static_cast<const pel_colav_diagnostics_t*>(msg)->behaviours.count;
      }
    };
    ASSERT_EQ(host_->create_and_configure(), PEL_OK) << host_->last_error();
    ASSERT_EQ(host_->activate(), PEL_OK);
  }
  void nav(int64_t t, bool valid = true) {
    pel_nav_state_t n{};
    n.header.struct_size = sizeof n;
    n.header.stamp_ns = t;
    n.valid = valid ? PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY : 0;
    n.surge_mps = 5;
    n.speed_mps = 5;
    ASSERT_EQ(host_->input(0, &n), PEL_OK);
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
    ASSERT_EQ(host_->input(1, &m), PEL_OK);
  }
  pel_colav_command_t step(double t_s) {
    EXPECT_EQ(host_->step(int64_t(t_s * 1e9)), PEL_OK) << host_->last_error();
    EXPECT_FALSE(commands_.empty());
    return commands_.empty() ? pel_colav_command_t{} : commands_.back();
  }
  std::unique_ptr<pelorus::testing::FakeHost> host_;
  const pel_plugin_descriptor_t* desc_ = nullptr;
  std::vector<pel_colav_command_t> commands_;
  int diagnostics_ = 0;
  uint32_t last_behaviours_ = 0;
};

TEST_F(sbmpc_plugin, DescriptorHasDocumentedPorts) {
  ASSERT_EQ(desc_->input_count, 3u);
  EXPECT_STREQ(desc_->inputs[0].name, "nav");
  EXPECT_TRUE(desc_->inputs[0].flags & PEL_PORT_REQUIRED);
  EXPECT_STREQ(desc_->inputs[1].schema, PEL_SCHEMA_OBSTACLES);
  ASSERT_EQ(desc_->output_count, 2u);
  EXPECT_STREQ(desc_->outputs[0].schema, PEL_SCHEMA_COLAV_COMMAND);
  EXPECT_EQ(desc_->kind, uint32_t(PEL_KIND_COLLISION_AVOIDANCE));
}

TEST_F(sbmpc_plugin, HeadOnFromMessagesTurnsStarboardNED) {
  nav(0);
  obstacles(0);
  const pel_colav_command_t c = step(0);
  EXPECT_EQ(c.mode, uint32_t(PEL_COLAV_OFFSETS));
  EXPECT_EQ(c.active, 1u);
  EXPECT_GT(c.course_offset_rad, 0.0);
  EXPECT_EQ(last_behaviours_, 39u);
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
  EXPECT_EQ(commands_.size(), 4u);  // one command per step, always
}

}  // namespace
