// Signal K delta encoding/decoding (malformed input included) and the WebSocket client
// against a small in-process Beast server (token header, refused upgrade, drop-oldest queue).
#include <gtest/gtest.h>

// clang-format off
#include <utility>
// clang-format on

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "delta.hpp"
#include "stream_client.hpp"
#include "test_server.hpp"

using namespace pelorus::signalk;
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

constexpr double kPi = 3.14159265358979323846;

EncodeOptions options() {
  EncodeOptions o;
  o.frame = pelorus::nmea::LocalFrame(63.46, 10.37);
  return o;
}

const json* find_value(const json& delta, const std::string& path) {
  for (const auto& u : delta.at("updates"))
    for (const auto& v : u.at("values"))
      if (v.at("path") == path) return &v.at("value");
  return nullptr;
}

pel_track_t track(uint64_t id, double n, double e, double vn, double ve) {
  pel_track_t t{};
  t.id = id;
  t.status = PEL_TRACK_CONFIRMED;
  t.state[0] = n, t.state[1] = e, t.state[2] = vn, t.state[3] = ve;
  t.existence = 0.97;
  return t;
}

}  // namespace

TEST(SignalkDelta, OwnShipUnitsAndFrame) {
  pel_nav_state_t n{};
  n.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
  n.north_m = 1000, n.east_m = -500;
  n.heading_rad = -kPi / 2;  // west: Signal K wants [0, 2 pi)
  n.course_rad = -kPi / 4;
  n.speed_mps = 5.5;
  n.yaw_rate_radps = 0.01;
  auto d = encode_own_ship(n, 0, options());
  ASSERT_TRUE(d);
  EXPECT_EQ((*d)["context"], "vessels.self");
  EXPECT_FALSE((*d)["updates"][0].contains("timestamp"));  // simulated clock
  double lat, lon;
  options().frame.to_latlon(1000, -500, lat, lon);
  EXPECT_DOUBLE_EQ(find_value(*d, "navigation.position")->at("latitude").get<double>(), lat);
  EXPECT_DOUBLE_EQ(find_value(*d, "navigation.position")->at("longitude").get<double>(), lon);
  EXPECT_GT(lat, 63.46);
  EXPECT_LT(lon, 10.37);
  EXPECT_NEAR(find_value(*d, "navigation.headingTrue")->get<double>(), 1.5 * kPi, 1e-12);
  EXPECT_NEAR(find_value(*d, "navigation.courseOverGroundTrue")->get<double>(), 1.75 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(find_value(*d, "navigation.speedOverGround")->get<double>(), 5.5);
  EXPECT_DOUBLE_EQ(find_value(*d, "navigation.rateOfTurn")->get<double>(), 0.01);
}

TEST(SignalkDelta, OwnShipOnlyValidFieldsAndNothingIfNothingValid) {
  pel_nav_state_t n{};
  n.valid = PEL_NAV_VALID_HEADING;
  n.heading_rad = 0.5;
  n.north_m = NAN;
  auto d = encode_own_ship(n, 0, options());
  ASSERT_TRUE(d);
  EXPECT_EQ(find_value(*d, "navigation.position"), nullptr);
  EXPECT_EQ(find_value(*d, "navigation.speedOverGround"), nullptr);
  n.valid = 0;
  EXPECT_FALSE(encode_own_ship(n, 0, options()));
}

TEST(SignalkDelta, WallClockTimestamps) {
  EXPECT_EQ(iso8601(0), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(iso8601(1797528600123456789LL), "2026-12-17T17:30:00.123Z");
  auto o = options();
  o.timestamps = true;
  pel_nav_state_t n{};
  n.valid = PEL_NAV_VALID_HEADING;
  auto d = encode_own_ship(n, 1797528600123456789LL, o);
  EXPECT_EQ((*d)["updates"][0]["timestamp"], "2026-12-17T17:30:00.123Z");
  EXPECT_EQ((*d)["updates"][0]["$source"], "pelorus");
}

TEST(SignalkDelta, TrackIsAVesselWithArpaFields) {
  pel_nav_state_t own{};
  own.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_VELOCITY;
  own.north_m = 0, own.east_m = 0, own.course_rad = 0, own.speed_mps = 5;
  // 1000 m north, coming south at 5 m/s: head-on, CPA 0 in 100 s.
  auto t = track(42, 1000, 0, -5, 0);
  t.length_m = 30;
  auto d = encode_track(t, &own, 0, options());
  ASSERT_TRUE(d);
  const std::string ctx = (*d)["context"];
  EXPECT_EQ(ctx.rfind("vessels.urn:mrn:signalk:uuid:", 0), 0u) << ctx;
  EXPECT_EQ(ctx, track_context(42, options().uuid_namespace));
  EXPECT_NE(ctx, track_context(43, options().uuid_namespace));
  EXPECT_NE(ctx, track_context(42, fnv1a32("other")));
  EXPECT_NEAR(find_value(*d, "navigation.courseOverGroundTrue")->get<double>(), kPi, 1e-12);
  EXPECT_DOUBLE_EQ(find_value(*d, "navigation.speedOverGround")->get<double>(), 5.0);
  EXPECT_NEAR(find_value(*d, "navigation.closestApproach")->at("distance").get<double>(), 0, 1e-9);
  EXPECT_NEAR(find_value(*d, "navigation.closestApproach")->at("timeTo").get<double>(), 100, 1e-9);
  EXPECT_DOUBLE_EQ(find_value(*d, "pelorus.track.range")->get<double>(), 1000);
  EXPECT_NEAR(find_value(*d, "pelorus.track.bearingTrue")->get<double>(), 0, 1e-12);
  EXPECT_EQ(find_value(*d, "pelorus.track.status")->get<std::string>(), "tracking");
  EXPECT_EQ(find_value(*d, "pelorus.track.id")->get<uint64_t>(), 42u);
  EXPECT_DOUBLE_EQ(find_value(*d, "design.length")->at("overall").get<double>(), 30);
  EXPECT_EQ(find_value(*d, "")->at("name"), "Radar target 42");
  // The position is the NMEA edge's conversion of the NED state.
  double lat, lon;
  options().frame.to_latlon(1000, 0, lat, lon);
  EXPECT_DOUBLE_EQ(find_value(*d, "navigation.position")->at("latitude").get<double>(), lat);
}

TEST(SignalkDelta, TrackWithoutOwnShipAndNonFinite) {
  auto d = encode_track(track(1, 10, 10, 1, 1), nullptr, 0, options());
  ASSERT_TRUE(d);
  EXPECT_EQ(find_value(*d, "navigation.closestApproach"), nullptr);
  EXPECT_EQ(find_value(*d, "pelorus.track.range"), nullptr);
  EXPECT_FALSE(encode_track(track(1, NAN, 10, 1, 1), nullptr, 0, options()));
  EXPECT_FALSE(encode_track(track(1, 0, 0, INFINITY, 1), nullptr, 0, options()));
  auto lost = track(1, 10, 10, 1, 1);
  lost.status = PEL_TRACK_TERMINATED;
  EXPECT_EQ(find_value(*encode_track(lost, nullptr, 0, options()), "pelorus.track.status")
                ->get<std::string>(),
            "lost");
}

TEST(SignalkDelta, AisTarget) {
  pel_ais_target_t a{};
  a.mmsi = 257123450;
  a.flags = PEL_AIS_HAS_COURSE | PEL_AIS_HAS_SPEED | PEL_AIS_HAS_DIMENSIONS;
  a.lat_rad = 63.5 * kPi / 180, a.lon_rad = 10.4 * kPi / 180;
  a.cog_rad = -0.1, a.sog_mps = 3.2, a.heading_rad = 1.0;  // heading not flagged
  a.to_bow_m = 20, a.to_stern_m = 5, a.to_port_m = 3, a.to_starboard_m = 4;
  std::strncpy(a.name, "NORNE@@@", sizeof a.name);
  auto d = encode_ais(a, 0, options());
  ASSERT_TRUE(d);
  EXPECT_EQ((*d)["context"], "vessels.urn:mrn:imo:mmsi:257123450");
  EXPECT_EQ(find_value(*d, "")->at("name"), "NORNE");
  EXPECT_EQ(find_value(*d, "")->at("mmsi"), "257123450");
  EXPECT_NEAR(find_value(*d, "navigation.position")->at("latitude").get<double>(), 63.5, 1e-12);
  EXPECT_NEAR(find_value(*d, "navigation.courseOverGroundTrue")->get<double>(), 2 * kPi - 0.1,
              1e-12);
  EXPECT_EQ(find_value(*d, "navigation.headingTrue"), nullptr);
  EXPECT_DOUBLE_EQ(find_value(*d, "design.length")->at("overall").get<double>(), 25);
  EXPECT_DOUBLE_EQ(find_value(*d, "design.beam")->get<double>(), 7);
  a.mmsi = 0;
  EXPECT_FALSE(encode_ais(a, 0, options()));
}

TEST(SignalkDelta, ColavStatus) {
  pel_colav_command_t c{};
  c.active = 1, c.mode = PEL_COLAV_OFFSETS, c.course_offset_rad = 0.5, c.speed_factor = 0.5;
  c.behaviour = 7;
  auto d = encode_colav(c, 0, options());
  EXPECT_EQ(d["context"], "vessels.self");
  EXPECT_EQ(find_value(d, "pelorus.colav.active")->get<bool>(), true);
  EXPECT_DOUBLE_EQ(find_value(d, "pelorus.colav.courseOffset")->get<double>(), 0.5);
  EXPECT_EQ(find_value(d, "pelorus.colav.behaviour")->get<int>(), 7);
  EXPECT_EQ(find_value(d, "pelorus.colav.mode")->get<std::string>(), "offsets");
}

TEST(SignalkDecode, OwnShipDelta) {
  const char* text = R"({"context":"vessels.self","updates":[{"$source":"x","values":[
    {"path":"navigation.position","value":{"latitude":63.5,"longitude":10.4}},
    {"path":"navigation.courseOverGroundTrue","value":6.0},
    {"path":"navigation.speedOverGround","value":4.5},
    {"path":"navigation.headingTrue","value":5.9},
    {"path":"environment.depth.belowKeel","value":3}]}]})";
  Decoded d = decode(text, "");
  ASSERT_EQ(d.kind, Decoded::Kind::kDelta) << d.error;
  EXPECT_EQ(*d.nav.lat_deg, 63.5);
  EXPECT_EQ(*d.nav.lon_deg, 10.4);
  EXPECT_EQ(*d.nav.cog_rad, 6.0);
  EXPECT_EQ(*d.nav.sog_mps, 4.5);
  EXPECT_EQ(*d.nav.heading_rad, 5.9);
  EXPECT_FALSE(d.nav.rot_radps);
  EXPECT_EQ(d.rejected_values, 0u);
}

TEST(SignalkDecode, HelloAndSelfContext) {
  Decoded h = decode(
      R"({"name":"signalk-server","version":"1.46.3","self":"vessels.urn:mrn:signalk:uuid:abc","roles":["master","main"]})",
      "");
  ASSERT_EQ(h.kind, Decoded::Kind::kHello);
  EXPECT_EQ(h.self, "vessels.urn:mrn:signalk:uuid:abc");
  const char* own =
      R"({"context":"vessels.urn:mrn:signalk:uuid:abc","updates":[{"values":[{"path":"navigation.speedOverGround","value":1}]}]})";
  EXPECT_EQ(decode(own, h.self).kind, Decoded::Kind::kDelta);
  EXPECT_EQ(decode(own, "vessels.urn:mrn:signalk:uuid:other").kind, Decoded::Kind::kOther);
  const char* none =
      R"({"updates":[{"values":[{"path":"navigation.speedOverGround","value":1}]}]})";
  EXPECT_EQ(*decode(none, "").nav.sog_mps, 1.0);
}

TEST(SignalkDecode, MalformedJsonNamesTheByte) {
  Decoded d = decode(R"({"updates": [ {"values": [}]})", "");
  ASSERT_EQ(d.kind, Decoded::Kind::kMalformed);
  EXPECT_NE(d.error.find("byte offset 26 of 29"), std::string::npos) << d.error;
  EXPECT_EQ(decode("", "").kind, Decoded::Kind::kMalformed);
  EXPECT_NE(decode("{\"updates\":[", "").error.find("byte offset 12 of 12"), std::string::npos);
  EXPECT_EQ(decode("[1,2]", "").kind, Decoded::Kind::kMalformed);
  EXPECT_EQ(decode("\xff\xfe", "").kind, Decoded::Kind::kMalformed);
}

TEST(SignalkDecode, MalformedStructureNamesTheField) {
  EXPECT_NE(decode(R"({"updates":{}})", "").error.find("'updates' is not an array"),
            std::string::npos);
  EXPECT_NE(decode(R"({"context":5,"updates":[]})", "").error.find("context"), std::string::npos);
  EXPECT_NE(
      decode(R"({"updates":[{"values":[{"value":1}]}]})", "").error.find("updates[0].values[0]"),
      std::string::npos);
  EXPECT_NE(decode(R"({"updates":[{"values":[{"path":"a"}]}]})", "").error.find("no 'value'"),
            std::string::npos);
  EXPECT_NE(decode(R"({"updates":[3]})", "").error.find("updates[0] is not an object"),
            std::string::npos);
  // A malformed message yields no partial navigation.
  Decoded d = decode(
      R"({"updates":[{"values":[{"path":"navigation.speedOverGround","value":1},{"path":7,"value":1}]}]})",
      "");
  EXPECT_EQ(d.kind, Decoded::Kind::kMalformed);
  EXPECT_FALSE(d.nav.sog_mps);
}

TEST(SignalkDecode, WrongTypesAndRangesAreRejectedNotUsed) {
  const char* text = R"({"updates":[{"values":[
    {"path":"navigation.position","value":{"latitude":95,"longitude":10}},
    {"path":"navigation.courseOverGroundTrue","value":"north"},
    {"path":"navigation.speedOverGround","value":-1},
    {"path":"navigation.headingTrue","value":null},
    {"path":"navigation.rateOfTurn","value":0.02}]}]})";
  Decoded d = decode(text, "");
  ASSERT_EQ(d.kind, Decoded::Kind::kDelta);
  EXPECT_EQ(d.rejected_values, 4u);
  EXPECT_FALSE(d.nav.lat_deg);
  EXPECT_FALSE(d.nav.cog_rad);
  EXPECT_FALSE(d.nav.sog_mps);
  EXPECT_FALSE(d.nav.heading_rad);
  EXPECT_EQ(*d.nav.rot_radps, 0.02);
}

TEST(SignalkDecode, RoundTripOwnShip) {
  pel_nav_state_t n{};
  n.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
  n.north_m = 321.5, n.east_m = 123.25, n.heading_rad = 2.5, n.course_rad = -2.0;
  n.speed_mps = 7.25;
  Decoded d = decode(encode_own_ship(n, 0, options())->dump(), "");
  ASSERT_EQ(d.kind, Decoded::Kind::kDelta);
  double north, east;
  options().frame.to_ned(*d.nav.lat_deg, *d.nav.lon_deg, north, east);
  EXPECT_NEAR(north, 321.5, 1e-6);
  EXPECT_NEAR(east, 123.25, 1e-6);
  EXPECT_NEAR(*d.nav.cog_rad, 2 * kPi - 2.0, 1e-12);
  EXPECT_EQ(*d.nav.sog_mps, 7.25);
}

TEST(SignalkUrl, ParsesAndRefuses) {
  auto u = parse_ws_url("ws://localhost:3000/signalk/v1/stream?subscribe=none");
  EXPECT_EQ(u.host, "localhost");
  EXPECT_EQ(u.port, "3000");
  EXPECT_EQ(u.target, "/signalk/v1/stream?subscribe=none");
  EXPECT_EQ(parse_ws_url("ws://10.0.0.1").port, "80");
  EXPECT_EQ(parse_ws_url("ws://10.0.0.1").target, "/");
  EXPECT_EQ(parse_ws_url("ws://[::1]:3000/x").host, "::1");
  for (const char* bad : {"http://x/", "wss://x/", "ws://", "ws://:80/", "ws://x:0/",
                          "ws://x:99999/", "ws://x:abc/", "ws://u:p@x/", "localhost:3000"}) {
    EXPECT_THROW(parse_ws_url(bad), std::invalid_argument) << bad;
  }
  try {
    parse_ws_url("wss://boat.local/signalk/v1/stream");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wss://boat.local"), std::string::npos);
  }
}

// ---- the client against an in-process server

using signalk_test::eventually;
using signalk_test::TestServer;

TEST(SignalkClient, DeliversInOrderWithTheToken) {
  TestServer srv(101, {R"({"name":"test","roles":["main"],"self":"vessels.self"})"});
  ClientOptions o;
  o.url = srv.url();
  o.token = "secret-token";
  o.receive = true;
  StreamClient c(o);
  c.start();
  for (int i = 0; i < 50; ++i) c.send("{\"n\":" + std::to_string(i) + "}");
  ASSERT_TRUE(eventually([&] { return srv.count() == 50; })) << srv.count();
  ASSERT_TRUE(eventually([&] { return c.take_received().size() == 1 || c.stats().received == 1; }));
  c.stop(1.0);
  std::lock_guard<std::mutex> l(srv.m);
  EXPECT_EQ(srv.authorization, "Bearer secret-token");
  for (int i = 0; i < 50; ++i) EXPECT_EQ(srv.messages[i], "{\"n\":" + std::to_string(i) + "}");
  EXPECT_EQ(c.stats().sent, 50u);
  EXPECT_EQ(c.stats().dropped, 0u);
  EXPECT_EQ(c.stats().connects, 1u);
}

TEST(SignalkClient, RefusedUpgradeIsLoggedWithUrlAndStatus) {
  TestServer srv(401);
  ClientOptions o;
  o.url = srv.url();
  o.token = "t0ken-x7q";
  o.backoff_min_s = 0.05;
  StreamClient c(o);
  c.start();
  ASSERT_TRUE(eventually([&] { return c.stats().failures >= 2; }));
  c.stop(0);
  auto log = c.take_log();
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log[0].text.find(srv.url()), std::string::npos) << log[0].text;
  EXPECT_NE(log[0].text.find("HTTP 401"), std::string::npos) << log[0].text;
  EXPECT_NE(log[0].text.find("access token"), std::string::npos) << log[0].text;
  for (const auto& l : log) EXPECT_EQ(l.text.find("t0ken-x7q"), std::string::npos) << l.text;
  EXPECT_EQ(c.stats().connects, 0u);
}

TEST(SignalkClient, NoServerNeverBlocksAndDropsOldest) {
  // A port that was free a moment ago: connection refused.
  uint16_t port;
  {
    asio::io_context io;
    tcp::acceptor a(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    port = a.local_endpoint().port();
  }
  ClientOptions o;
  o.url = "ws://127.0.0.1:" + std::to_string(port) + "/signalk/v1/stream";
  o.queue_max = 10;
  o.backoff_min_s = 0.05;
  o.backoff_max_s = 0.2;
  StreamClient c(o);
  c.start();
  for (int i = 0; i < 1000; ++i) c.send("x");
  ASSERT_TRUE(eventually([&] { return c.stats().failures >= 3; }));
  c.stop(0.1);
  const auto s = c.stats();
  EXPECT_EQ(s.queued, 1000u);
  EXPECT_EQ(s.dropped, 990u);
  EXPECT_EQ(s.sent, 0u);
  auto log = c.take_log();
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log[0].text.find(o.url), std::string::npos);
  EXPECT_NE(log[0].text.find("cannot connect"), std::string::npos) << log[0].text;
}
