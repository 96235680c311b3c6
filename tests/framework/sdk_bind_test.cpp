// The SDK's declarative plugin style, through the C ABI (FakeHost, which checks no
// choices, like a host of ABI 1.1): what the descriptor says about bound, optional
// and choice parameters, what the plugin reads, and publishing by typed handle.
#include <gtest/gtest.h>

#include <cstring>
#include <pelorus/sdk/plugin.hpp>
#include <pelorus/sdk/testing.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace {

const pel_param_descriptor_t* param(const pel_plugin_descriptor_t* d, const char* name) {
  for (uint32_t i = 0; i < d->param_count; ++i)
    if (std::strcmp(pel_param_at(d->params, i)->name, name) == 0) return pel_param_at(d->params, i);
  return nullptr;
}

std::string logged(const pelorus::testing::FakeHost& h) {
  std::string all;
  for (const auto& l : h.logs) all += l.text + "\n";
  return all;
}

TEST(SdkBind, DescriptorTakesDefaultsFromTheConfigStruct) {
  pelorus::testing::FakeHost h(TEST_NODES_SO, "org.pelorus.test.bound");
  const auto* d = h.descriptor();
  const auto* gain = param(d, "gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_EQ(gain->type, uint32_t(PEL_PARAM_DOUBLE));
  EXPECT_STREQ(gain->default_yaml, "2");
  EXPECT_EQ(gain->flags, uint32_t(PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX));
  EXPECT_EQ(gain->max, 10.0);
  // std::optional: no default and not required, but still ranged.
  const auto* limit = param(d, "limit");
  ASSERT_NE(limit, nullptr);
  EXPECT_EQ(limit->default_yaml, nullptr);
  EXPECT_EQ(limit->flags & PEL_PARAM_REQUIRED, 0u);
  EXPECT_EQ(limit->max, 100.0);
  EXPECT_STREQ(limit->unit, "m");
  const auto* flag = param(d, "flag");
  ASSERT_NE(flag, nullptr);
  EXPECT_EQ(flag->type, uint32_t(PEL_PARAM_BOOL));
  EXPECT_EQ(flag->default_yaml, nullptr);
  // Choices: a string with its allowed values, the default as its name.
  const auto* mode = param(d, "mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->type, uint32_t(PEL_PARAM_STRING));
  EXPECT_STREQ(mode->default_yaml, "\"copy\"");
  ASSERT_EQ(mode->choice_count, 2u);
  EXPECT_STREQ(mode->choices[0], "copy");
  EXPECT_STREQ(mode->choices[1], "scale");
  EXPECT_EQ(param(d, "label")->choice_count, 2u);
  EXPECT_EQ(param(d, "count")->choice_count, 0u);
  EXPECT_STREQ(param(d, "weights")->default_yaml, "[1, 2]");
  EXPECT_STREQ(param(d, "count")->default_yaml, "3");
  // Handles keep the stable id the SDK always used (FNV-1a of the name).
  EXPECT_EQ(d->inputs[0].id, pelorus::sdk_detail::port_id("in"));
}

TEST(SdkBind, DefaultsAndAbsentOptionalsReachThePlugin) {
  pelorus::testing::FakeHost h(TEST_NODES_SO, "org.pelorus.test.bound");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  EXPECT_NE(logged(h).find("gain 2.000000 limit absent mode copy label x flag absent count 3 "
                           "weights 2"),
            std::string::npos)
      << logged(h);
}

TEST(SdkBind, GivenValuesReachThePluginAndTheHandlerPublishesOnItsHandle) {
  pelorus::testing::FakeHost h(TEST_NODES_SO, "org.pelorus.test.bound");
  h.set("gain", "3");
  h.set("limit", "10");
  h.set("mode", "\"scale\"");
  h.set("label", "y");
  h.set("flag", "false");
  h.set("count", "5");
  h.set("weights", "[4, 5, 6]");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  EXPECT_NE(logged(h).find("gain 3.000000 limit 10.000000 mode scale label y flag false count 5 "
                           "weights 3"),
            std::string::npos)
      << logged(h);
  ASSERT_EQ(h.activate(), PEL_OK);
  std::vector<std::pair<uint32_t, pel_nav_state_t>> got;
  h.on_publish = [&](uint32_t port, const void* m) {
    got.emplace_back(port, *static_cast<const pel_nav_state_t*>(m));
  };
  for (double north : {2.0, 5.0}) {
    auto n = pelorus::make_message<pel_nav_state_t>(0);
    n.north_m = north;
    ASSERT_EQ(h.input(0, &n), PEL_OK) << h.last_error();
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, 1u) << "`out` is the second output";
  EXPECT_EQ(got[0].second.north_m, 6.0);
  EXPECT_EQ(got[1].second.north_m, 10.0) << "15 limited to 10";
  EXPECT_EQ(got[1].second.east_m, 1.0);
}

TEST(SdkBind, TheSdkRefusesANumberOutOfRange) {
  pelorus::testing::FakeHost h(TEST_NODES_SO, "org.pelorus.test.bound");
  h.set("limit", "-0.5");
  ASSERT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(h.last_error().find("parameter 'limit' = -0.5 is out of range [0, 100]"),
            std::string::npos)
      << h.last_error();
}

TEST(SdkBind, TheSdkRefusesAValueOutsideTheChoicesNamingThem) {
  // FakeHost, like a 1.1 host, does not check choices: the plugin must.
  for (auto [name, value, allowed] :
       {std::tuple{"mode", "\"fast\"", "copy, scale"}, std::tuple{"label", "z", "x, y"}}) {
    pelorus::testing::FakeHost h(TEST_NODES_SO, "org.pelorus.test.bound");
    h.set(name, value);
    ASSERT_EQ(h.create_and_configure(), PEL_ERR_CONFIG) << name;
    EXPECT_NE(h.last_error().find(std::string("parameter '") + name + "'"), std::string::npos)
        << h.last_error();
    EXPECT_NE(h.last_error().find(std::string("is not one of: ") + allowed), std::string::npos)
        << h.last_error();
  }
}

}  // namespace
