// The two nodes loaded from pelorus_signalk.so behind the SDK's FakeHost: configuration
// errors, the output node against no server (never blocks, drops counted), the input node
// against an in-process server (NavState values, malformed JSON logged with its offset,
// token from the environment).
#include <gtest/gtest.h>
#include <pelorus/abi/messages.h>

#include <cmath>
#include <cstdlib>
#include <pelorus/sdk/testing.hpp>

#include "pelorus/nmea/geo.hpp"
#include "test_server.hpp"

using pelorus::testing::FakeHost;
using signalk_test::eventually;
using signalk_test::TestServer;

namespace {

const std::string kPlugin = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_signalk.so";
constexpr double kPi = 3.14159265358979323846;

bool logged(const FakeHost& h, const std::string& a, const std::string& b = "") {
  for (const auto& l : h.logs)
    if (l.text.find(a) != std::string::npos && l.text.find(b) != std::string::npos) return true;
  return false;
}

std::string closed_port_url() {
  signalk_test::asio::io_context io;
  signalk_test::tcp::acceptor a(
      io, signalk_test::tcp::endpoint(signalk_test::asio::ip::make_address("127.0.0.1"), 0));
  return "ws://127.0.0.1:" + std::to_string(a.local_endpoint().port()) + "/signalk/v1/stream";
}

}  // namespace

TEST(SignalkNode, ConfigErrorsNameTheProblem) {
  struct Case {
    std::string param, value, expect;
  };
  for (const Case& c : {Case{"url", "http://boat.local:3000/", "ws://"},
                        Case{"url", "wss://boat.local/signalk/v1/stream", "wss://"},
                        Case{"url", "ws://boat.local:70000/", "70000"},
                        Case{"source_label", "has space", "source_label"},
                        Case{"reconnect_max_s", "0.1", "reconnect_max_s"}}) {
    FakeHost h(kPlugin, "org.pelorus.signalk.output");
    h.set("origin_lat_deg", "63.46");
    h.set("origin_lon_deg", "10.37");
    h.set(c.param, c.value);
    EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG) << c.param << "=" << c.value;
    EXPECT_NE(h.last_error().find(c.expect), std::string::npos) << h.last_error();
  }
  FakeHost h(kPlugin, "org.pelorus.signalk.input");
  EXPECT_EQ(h.create_and_configure(), PEL_ERR_CONFIG);  // the origin is required
}

TEST(SignalkNode, OutputWithoutServerCountsDropsAndReportsTheUrl) {
  const std::string url = closed_port_url();
  FakeHost h(kPlugin, "org.pelorus.signalk.output");
  h.set("origin_lat_deg", "63.46");
  h.set("origin_lon_deg", "10.37");
  h.set("url", url);
  h.set("queue_max", "100");
  h.set("reconnect_min_s", "0.05");
  h.set("flush_s", "0.1");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK);
  pel_nav_state_t n{};
  n.header.struct_size = sizeof n;
  n.valid = PEL_NAV_VALID_POSITION;
  for (int i = 0; i < 5000; ++i) {
    n.north_m = i;
    h.now = i * 100000000LL;
    ASSERT_EQ(h.input(0, &n), PEL_OK);
  }
  ASSERT_TRUE(eventually([&] {
    h.step(h.now);
    return logged(h, url, "cannot connect");
  }));
  ASSERT_EQ(h.deactivate(), PEL_OK);
  EXPECT_TRUE(logged(h, url, "5000 queued, 0 sent")) << h.logs.back().text;
  EXPECT_TRUE(logged(h, url, "4900 dropped")) << h.logs.back().text;
}

TEST(SignalkNode, InputPublishesTheServersNavigation) {
  setenv("SIGNALK_NODE_TEST_TOKEN", "from-the-environment", 1);
  TestServer srv(
      101,
      {R"({"name":"t","version":"1.46.3","self":"vessels.urn:mrn:signalk:uuid:abc","roles":["main"]})",
       R"({"updates":[{"values":[{"path":"navigation.speedOverGround","value":}]}]})",
       R"({"context":"vessels.urn:mrn:signalk:uuid:other","updates":[{"values":[{"path":"navigation.speedOverGround","value":9}]}]})",
       R"({"context":"vessels.urn:mrn:signalk:uuid:abc","updates":[{"values":[
          {"path":"navigation.position","value":{"latitude":63.47,"longitude":10.38}},
          {"path":"navigation.courseOverGroundTrue","value":4.0},
          {"path":"navigation.speedOverGround","value":2.5},
          {"path":"navigation.headingTrue","value":3.9}]}]})"});
  FakeHost h(kPlugin, "org.pelorus.signalk.input");
  h.set("origin_lat_deg", "63.46");
  h.set("origin_lon_deg", "10.37");
  h.set("url", srv.url());
  h.set("token_env", "SIGNALK_NODE_TEST_TOKEN");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  std::vector<pel_nav_state_t> got;
  h.on_publish = [&](uint32_t port, const void* m) {
    EXPECT_EQ(port, 0u);
    got.push_back(*static_cast<const pel_nav_state_t*>(m));
  };
  ASSERT_EQ(h.activate(), PEL_OK);
  ASSERT_TRUE(eventually([&] {
    h.now += 100000000;
    h.step(h.now);
    return !got.empty();
  }));
  ASSERT_EQ(h.deactivate(), PEL_OK);
  const pel_nav_state_t& m = got.back();
  EXPECT_EQ(m.valid, PEL_NAV_VALID_POSITION | PEL_NAV_VALID_LATLON | PEL_NAV_VALID_HEADING |
                         PEL_NAV_VALID_VELOCITY);
  double n, e;
  pelorus::nmea::LocalFrame(63.46, 10.37).to_ned(63.47, 10.38, n, e);
  EXPECT_DOUBLE_EQ(m.north_m, n);
  EXPECT_DOUBLE_EQ(m.east_m, e);
  EXPECT_NEAR(m.course_rad, 4.0 - 2 * kPi, 1e-12);
  EXPECT_NEAR(m.heading_rad, 3.9 - 2 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(m.speed_mps, 2.5);  // not the other vessel's 9
  EXPECT_NEAR(m.surge_mps, 2.5 * std::cos(0.1), 1e-12);
  EXPECT_TRUE(logged(h, srv.url(), "malformed JSON at byte offset 68"));
  {
    std::lock_guard<std::mutex> l(srv.m);
    EXPECT_EQ(srv.authorization, "Bearer from-the-environment");
  }
  for (const auto& l : h.logs) EXPECT_EQ(l.text.find("from-the-environment"), std::string::npos);
  // After nav_max_age_s (5 s) everything is stale: a NavState with nothing valid is not sent.
  const size_t before = got.size();
  h.now += 6000000000LL;
  h.step(h.now);
  EXPECT_EQ(got.size(), before);
}
