// Plugin-level tests: the nodes loaded from pelorus_nmea.so behind a fake host,
// the nmea-decode command through the real `pelorus` binary, and our
// TTM/TLL/OSD read back by Debian's pynmea2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fake_host.hpp"
#include "fusion.hpp"
#include "pelorus/nmea/ais.hpp"
#include "pelorus/nmea/geo.hpp"
#include "pelorus/nmea/json.hpp"
#include "pelorus/nmea/sentence.hpp"
#include "state.hpp"

namespace fs = std::filesystem;
using namespace pelorus::nmea;
using namespace pelorus::nmea_plugin;

namespace {

const std::string kPlugin = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_nmea.so";
constexpr double kDeg = pelorus::marine::deg2rad(1.0);
constexpr int64_t kMs = 1000000;

fs::path temp_dir() {
  fs::path d = fs::path(PELORUS_BINARY_DIR) / "nmea_test_tmp" /
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream o(p, std::ios::binary);
  o << text;
}

std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) {
    status = -1;
    return out;
  }
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  int rc = pclose(f);
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l))
    if (!l.empty()) out.push_back(l);
  return out;
}

const char* kType19 = "!AIVDM,1,1,,A,C5N3SRP02FJLhfT;;OaI7wc@62PaLELTBJ:V00000000S0D:R220,0*5F";

}  // namespace

TEST(NmeaPluginInput, FileReplayPublishesNavAndAisInNed) {
  nmea_test::Library lib(kPlugin);
  fs::path log = temp_dir() / "own.nmea";
  std::string text;
  for (int i = 0; i < 3; ++i) {
    char min[16];
    std::snprintf(min, sizeof min, "%07.4f", 10.8 + 0.01 * i);  // 18.5 m north per step
    text += finish_sentence("$GPGGA,12000" + std::to_string(i) + ".00,29" + min +
                            ",N,08844.0000,W,1,08,0.9,5.0,M,0.0,M,,");
    text += finish_sentence("$HEHDT,90.0,T");
    text += finish_sentence("$GPVTG,80.0,T,,M,10.0,N,18.5,K,A");
    text += finish_sentence("$HEROT,6.0,A");
    if (i == 1) text += std::string(kType19) + "\r\n$GPGGA,garbage*00\r\n";
  }
  write_file(log, text);
  nmea_test::Node n(lib, "org.pelorus.nmea.input",
                    {{"source", "file"},
                     {"path", log.string()},
                     {"origin_lat_deg", "29.18"},
                     {"origin_lon_deg", "-88.74"}});
  ASSERT_EQ(n.configure(), PEL_OK) << n.error();
  ASSERT_EQ(n.activate(), PEL_OK) << n.error();
  // Replay paced by the GGA times (1 s apart): at 0.5 s only the first epoch is out.
  int64_t t = 0;
  for (; t <= 500 * kMs; t += 100 * kMs) ASSERT_EQ(n.step(t), PEL_OK) << n.error();
  EXPECT_EQ(n.out.nav.size(), 1u);
  for (; t <= 5000 * kMs && !n.stop_requested; t += 100 * kMs)
    ASSERT_EQ(n.step(t), PEL_OK) << n.error();
  EXPECT_TRUE(n.stop_requested);
  ASSERT_EQ(n.out.nav.size(), 3u);
  const pel_nav_state_t& m = n.out.nav.back();
  ASSERT_EQ(m.valid & (PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY),
            PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY);
  LocalFrame f(29.18, -88.74);
  double north = 0, east = 0;
  f.to_ned(29 + 10.82 / 60.0, -(88 + 44.0 / 60.0), north, east);
  EXPECT_NEAR(m.north_m, north, 1e-6);
  EXPECT_NEAR(m.east_m, east, 1e-6);
  EXPECT_GT(east, 600.0);  // 0.4 arc-minutes of longitude east of the origin
  EXPECT_NEAR(m.heading_rad, 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(m.course_rad, 80.0 * kDeg, 1e-12);
  EXPECT_NEAR(m.speed_mps, 10.0 * 1852.0 / 3600.0, 1e-12);
  // Course 10 deg port of the heading: sway is negative (to port).
  EXPECT_NEAR(m.surge_mps, m.speed_mps * std::cos(-10.0 * kDeg), 1e-12);
  EXPECT_NEAR(m.sway_mps, m.speed_mps * std::sin(-10.0 * kDeg), 1e-12);
  EXPECT_NEAR(m.yaw_rate_radps, 0.1 * kDeg, 1e-15);
  ASSERT_EQ(n.out.ais.size(), 1u);
  ASSERT_EQ(n.out.ais[0].size(), 1u);
  const pel_ais_target_t& a = n.out.ais[0][0];
  EXPECT_EQ(a.mmsi, 367059850u);
  EXPECT_EQ(a.msg_type, 19u);
  EXPECT_TRUE(a.flags & PEL_AIS_HAS_DIMENSIONS);
  EXPECT_DOUBLE_EQ(a.to_bow_m + a.to_stern_m, 26.0);
  EXPECT_STREQ(a.name, "CAPT.J.RIMES");
  double an = 0, ae = 0;
  f.to_ned(a.lat_rad / kDeg, a.lon_rad / kDeg, an, ae);
  EXPECT_NEAR(a.north_m, an, 1e-6);
  EXPECT_NEAR(a.sog_mps, 0.9 * 1852.0 / 3600.0, 1e-12);
  EXPECT_FALSE(a.flags & PEL_AIS_HAS_HEADING);  // 511 = not available
  ASSERT_EQ(n.deactivate(), PEL_OK);
  // The bad line was counted and reported, not dropped silently.
  EXPECT_TRUE(n.logged("bad_checksum")) << n.last_log();
}

// A required parameter the host did not check (this fake host checks nothing) is an error
// naming it, not the struct's default taken as a position of 0 deg.
TEST(NmeaPluginInput, AMissingRequiredOriginIsNamed) {
  nmea_test::Library lib(kPlugin);
  nmea_test::Node n(lib, "org.pelorus.nmea.input", {{"origin_lat_deg", "63.43"}});
  EXPECT_EQ(n.configure(), PEL_ERR_CONFIG);
  EXPECT_NE(n.error().find("'origin_lon_deg' is required"), std::string::npos) << n.error();
}

TEST(NmeaPluginInput, BadConfigurationIsAConfigError) {
  nmea_test::Library lib(kPlugin);
  nmea_test::Node n(
      lib, "org.pelorus.nmea.input",
      {{"source", "carrier-pigeon"}, {"origin_lat_deg", "0"}, {"origin_lon_deg", "0"}});
  EXPECT_EQ(n.configure(), PEL_ERR_CONFIG);
  EXPECT_NE(n.error().find("carrier-pigeon"), std::string::npos) << n.error();
  nmea_test::Node m(lib, "org.pelorus.nmea.input",
                    {{"source", "file"},
                     {"path", "/nonexistent/x.nmea"},
                     {"origin_lat_deg", "0"},
                     {"origin_lon_deg", "0"}});
  ASSERT_EQ(m.configure(), PEL_OK);
  EXPECT_NE(m.activate(), PEL_OK);
  EXPECT_NE(m.error().find("/nonexistent/x.nmea"), std::string::npos) << m.error();
}

TEST(NmeaPluginInput, HaloCaptureNmeaStreamReplays) {
  nmea_test::Library lib(kPlugin);
  nmea_test::Node n(
      lib, "org.pelorus.nmea.input",
      {{"source", "pcap"},
       {"path", std::string(PELORUS_DATA_DIR) + "/navico-halo-pcap/halo_and_0183.pcap"},
       {"port", "10110"},
       {"origin_lat_deg", "53.179"},
       {"origin_lon_deg", "5.268"}});
  ASSERT_EQ(n.configure(), PEL_OK) << n.error();
  ASSERT_EQ(n.activate(), PEL_OK) << n.error();
  for (int64_t t = 0; t <= 20000 * kMs && !n.stop_requested; t += 100 * kMs)
    ASSERT_EQ(n.step(t), PEL_OK) << n.error();
  EXPECT_TRUE(n.stop_requested) << "6.4 s capture should end within 20 s of replay";
  ASSERT_GT(n.out.nav.size(), 20u);
  const auto& m = n.out.nav.back();
  EXPECT_TRUE(m.valid & PEL_NAV_VALID_POSITION);  // from GLL
  EXPECT_TRUE(m.valid & PEL_NAV_VALID_HEADING);   // from HDT
  EXPECT_LT(std::hypot(m.north_m, m.east_m), 2000.0);
  EXPECT_NEAR(m.heading_rad / kDeg, -64.0, 1.0);  // HDT ~296 deg
  ASSERT_FALSE(n.out.ais.empty());
  EXPECT_FALSE(n.out.ais.back().empty());
  ASSERT_EQ(n.deactivate(), PEL_OK);
  EXPECT_TRUE(n.logged(" 0 rejected")) << n.last_log();
}

namespace {

pel_track_t make_track(uint64_t id, uint32_t status, double n, double e, double vn, double ve) {
  pel_track_t t;
  std::memset(&t, 0, sizeof t);
  t.id = id;
  t.status = status;
  t.state[0] = n;
  t.state[1] = e;
  t.state[2] = vn;
  t.state[3] = ve;
  t.cov[0] = t.cov[5] = 25.0;
  t.cov[10] = t.cov[15] = 1.0;
  t.existence = 0.99;
  t.speed_mps = std::hypot(vn, ve);
  t.course_rad = std::atan2(ve, vn);
  return t;
}

}  // namespace

TEST(NmeaPluginOutput, PynmeaReadsOurTtmTllOsd) {
  if (!fs::exists("/usr/bin/python3") ||
      std::system("/usr/bin/python3 -c 'import pynmea2' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "Debian python3-nmea2 not installed (apt-get install python3-nmea2)";
  }
  nmea_test::Library lib(kPlugin);
  fs::path out = temp_dir() / "arpa.nmea";
  fs::remove(out);
  nmea_test::Node n(
      lib, "org.pelorus.nmea.output",
      {{"file", out.string()}, {"origin_lat_deg", "63.43"}, {"origin_lon_deg", "10.39"}}, {0, 1});
  ASSERT_EQ(n.configure(), PEL_OK) << n.error();
  ASSERT_EQ(n.activate(), PEL_OK) << n.error();
  pel_nav_state_t nav;
  std::memset(&nav, 0, sizeof nav);
  nav.header.struct_size = sizeof nav;
  nav.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
  nav.north_m = 100.0;
  nav.heading_rad = 45.0 * kDeg;
  nav.course_rad = 40.0 * kDeg;
  nav.speed_mps = 5.0;
  ASSERT_EQ(n.input(1, &nav), PEL_OK);
  std::vector<pel_track_t> tr = {
      make_track(11, PEL_TRACK_CONFIRMED, 1100.0, 1000.0, -3.0, 0.0),  // NE of us, heading south
      make_track(12, PEL_TRACK_PRELIMINARY, 500.0, 0.0, 0.0, 0.0),     // not sent
      make_track(13, PEL_TRACK_CONFIRMED, -400.0, -800.0, 0.0, 4.0)};
  pel_tracks_t msg;
  std::memset(&msg, 0, sizeof msg);
  msg.header.struct_size = sizeof msg;
  msg.header.stamp_ns = (13 * 3600 + 14 * 60 + 15) * 1000000000LL;
  msg.tracks = {tr.data(), static_cast<uint32_t>(tr.size()), sizeof(pel_track_t)};
  ASSERT_EQ(n.input(0, &msg), PEL_OK) << n.error();
  // Track 11 ends: one final report with status L.
  std::vector<pel_track_t> tr2 = {make_track(11, PEL_TRACK_TERMINATED, 1100.0, 1000.0, -3.0, 0.0)};
  msg.tracks = {tr2.data(), 1, sizeof(pel_track_t)};
  ASSERT_EQ(n.input(0, &msg), PEL_OK) << n.error();
  ASSERT_EQ(n.deactivate(), PEL_OK);

  fs::path script = temp_dir() / "read.py";
  write_file(script,
             "import json, sys, pynmea2\n"
             "for line in open(sys.argv[1]):\n"
             "    m = pynmea2.parse(line.strip(), check=True)\n"
             "    d = {'type': m.sentence_type, 'talker': m.talker}\n"
             "    for f in m.fields:\n"
             "        v = getattr(m, f[1])\n"
             "        d[f[1]] = None if v is None else str(v)\n"
             "    if m.sentence_type == 'TLL':\n"
             "        d['latitude'] = m.latitude\n"
             "        d['longitude'] = m.longitude\n"
             "    print(json.dumps(d))\n");
  int status = 0;
  std::string py = run("/usr/bin/python3 " + script.string() + " " + out.string(), status);
  ASSERT_EQ(status, 0) << py;
  auto lines = lines_of(py);
  // 2 x (TTM + TLL) + OSD, then TTM + TLL (lost) + OSD.
  ASSERT_EQ(lines.size(), 8u) << py;
  std::vector<Json> msgs;
  for (const auto& l : lines) msgs.push_back(Json::parse(l));
  auto num = [](const Json& j, const char* k) { return std::stod(j.at(k).get<std::string>()); };
  auto str = [](const Json& j, const char* k) { return j.at(k).get<std::string>(); };
  // TTM of track 11 relative to the own ship at (100, 0).
  const Json& ttm = msgs[0];
  EXPECT_EQ(str(ttm, "type"), "TTM");
  EXPECT_EQ(str(ttm, "talker"), "RA");
  EXPECT_EQ(str(ttm, "target_number"), "1");
  EXPECT_NEAR(num(ttm, "distance"), std::hypot(1000.0, 1000.0) / 1852.0, 0.0005);
  EXPECT_NEAR(num(ttm, "bearing"), 45.0, 0.05);
  EXPECT_EQ(str(ttm, "brg_ref"), "T");
  EXPECT_NEAR(num(ttm, "speed"), 3.0 / (1852.0 / 3600.0), 0.05);
  EXPECT_NEAR(num(ttm, "cog"), 180.0, 0.05);
  EXPECT_EQ(str(ttm, "dist_unit"), "N");
  EXPECT_EQ(str(ttm, "status"), "T");
  EXPECT_EQ(str(ttm, "acquisition"), "A");
  EXPECT_EQ(str(ttm, "name"), "TRK11");
  EXPECT_EQ(str(ttm, "timestamp"), "13:14:15");
  // CPA/TCPA against the own ship's velocity (5 m/s at 40 deg).
  double rvn = -3.0 - 5.0 * std::cos(40 * kDeg), rve = -5.0 * std::sin(40 * kDeg);
  double tcpa = -(1000.0 * rvn + 1000.0 * rve) / (rvn * rvn + rve * rve);
  EXPECT_NEAR(num(ttm, "time_cpa"), tcpa / 60.0, 0.05);
  EXPECT_NEAR(num(ttm, "dist_cpa"), std::hypot(1000.0 + rvn * tcpa, 1000.0 + rve * tcpa) / 1852.0,
              0.0005);
  const Json& tll = msgs[1];
  EXPECT_EQ(str(tll, "type"), "TLL");
  EXPECT_EQ(str(tll, "target_number"), "1");
  LocalFrame f(63.43, 10.39);
  double lat = 0, lon = 0;
  f.to_latlon(1100.0, 1000.0, lat, lon);
  EXPECT_NEAR(tll.at("latitude").get<double>(), lat, 2e-6);
  EXPECT_NEAR(tll.at("longitude").get<double>(), lon, 2e-6);
  EXPECT_EQ(str(tll, "target_status"), "T");
  EXPECT_EQ(str(msgs[2], "type"), "TTM");
  EXPECT_EQ(str(msgs[2], "target_number"), "2");  // the preliminary track was skipped
  EXPECT_NEAR(num(msgs[2], "bearing"), std::atan2(-800.0, -500.0) / kDeg + 360.0, 0.05);
  const Json& osd = msgs[4];
  EXPECT_EQ(str(osd, "type"), "OSD");
  EXPECT_NEAR(num(osd, "heading"), 45.0, 0.05);
  EXPECT_EQ(str(osd, "status"), "A");
  EXPECT_NEAR(num(osd, "course"), 40.0, 0.05);
  EXPECT_NEAR(num(osd, "speed"), 5.0 / (1852.0 / 3600.0), 0.05);
  EXPECT_EQ(str(osd, "speed_unit"), "N");
  EXPECT_EQ(str(msgs[5], "type"), "TTM");
  EXPECT_EQ(str(msgs[5], "target_number"), "1");
  EXPECT_EQ(str(msgs[5], "status"), "L");
  EXPECT_EQ(str(msgs[6], "target_status"), "L");
}

TEST(NmeaPluginOutput, NeedsADestination) {
  nmea_test::Library lib(kPlugin);
  nmea_test::Node n(lib, "org.pelorus.nmea.output",
                    {{"origin_lat_deg", "0"}, {"origin_lon_deg", "0"}});
  EXPECT_EQ(n.configure(), PEL_ERR_CONFIG);
  nmea_test::Node m(lib, "org.pelorus.nmea.output",
                    {{"udp_host", "not-an-ip"}, {"origin_lat_deg", "0"}, {"origin_lon_deg", "0"}});
  EXPECT_EQ(m.configure(), PEL_ERR_CONFIG);
  EXPECT_NE(m.error().find("not-an-ip"), std::string::npos);
}

TEST(NmeaPluginFusion, GatesPredictsAndAddsAisOnlyTargets) {
  FusionParams p;
  std::map<uint32_t, int64_t> first;
  const int64_t now = 100 * 1000000000LL;
  pel_ais_target_t a;
  std::memset(&a, 0, sizeof a);
  a.mmsi = 257000001;
  a.flags = PEL_AIS_HAS_SPEED | PEL_AIS_HAS_COURSE | PEL_AIS_HAS_DIMENSIONS;
  a.report_stamp_ns = now - 10 * 1000000000LL;  // 10 s old
  a.north_m = 1000.0;
  a.east_m = 0.0;
  a.sog_mps = 5.0;
  a.cog_rad = 0.0;  // north: predicted to 1050
  a.to_bow_m = 30.0;
  a.to_stern_m = 10.0;
  pel_ais_target_t far = a;
  far.mmsi = 257000002;
  far.north_m = -3000.0;
  // The radar sees the first vessel where the prediction puts it.
  auto t1 = make_track(1, PEL_TRACK_CONFIRMED, 1052.0, 3.0, 5.0, 0.2);
  // A radar track at the AIS report position (not the predicted one) but with
  // an opposite velocity must not associate.
  auto t2 = make_track(2, PEL_TRACK_CONFIRMED, -3000.0 + 50.0, 0.0, -5.0, 0.0);
  FusionResult r = fuse({t1, t2}, {a, far}, now, p, first);
  ASSERT_EQ(r.associations.size(), 1u);
  EXPECT_EQ(r.associations.at(1), 257000001u);
  ASSERT_EQ(r.tracks.size(), 3u);
  EXPECT_DOUBLE_EQ(r.tracks[0].length_m, 40.0);
  EXPECT_DOUBLE_EQ(r.tracks[1].length_m, 0.0);
  const pel_track_t& only = r.tracks[2];
  EXPECT_EQ(only.id, kAisTrackIdBase + 257000002u);
  EXPECT_NEAR(only.state[0], -3000.0 + 50.0, 1e-9);  // predicted 10 s at 5 m/s north
  EXPECT_DOUBLE_EQ(only.length_m, 40.0);
  EXPECT_GT(only.cov[0], p.ais_sigma_m * p.ais_sigma_m);  // grown by the prediction
  // Without prediction the first pair (52 m off with sigma 5/10 m) would fail the gate.
  FusionParams no_pred = p;
  no_pred.max_prediction_s = 0.0;
  EXPECT_TRUE(fuse({t1}, {a}, now, no_pred, first).associations.empty());
  // Stale AIS is ignored.
  FusionParams strict = p;
  strict.max_ais_age_s = 5.0;
  auto s = fuse({t1}, {a}, now, strict, first);
  EXPECT_TRUE(s.associations.empty());
  EXPECT_EQ(s.tracks.size(), 1u);
}

TEST(NmeaPluginFusion, NodeTerminatesVanishedAisOnlyTracks) {
  nmea_test::Library lib(kPlugin);
  nmea_test::Node n(lib, "org.pelorus.nmea.ais_fusion", {}, {0, 1});
  ASSERT_EQ(n.configure(), PEL_OK) << n.error();
  ASSERT_EQ(n.activate(), PEL_OK);
  pel_ais_target_t a;
  std::memset(&a, 0, sizeof a);
  a.mmsi = 1234;
  a.report_stamp_ns = 0;
  pel_ais_targets_t am;
  std::memset(&am, 0, sizeof am);
  am.header.struct_size = sizeof am;
  am.targets = {&a, 1, sizeof a};
  ASSERT_EQ(n.input(1, &am), PEL_OK);
  pel_tracks_t tm;
  std::memset(&tm, 0, sizeof tm);
  tm.header.struct_size = sizeof tm;
  tm.header.stamp_ns = 1000000000LL;
  ASSERT_EQ(n.input(0, &tm), PEL_OK) << n.error();
  ASSERT_EQ(n.out.tracks.size(), 1u);
  ASSERT_EQ(n.out.tracks[0].size(), 1u);
  EXPECT_EQ(n.out.tracks[0][0].status, static_cast<uint32_t>(PEL_TRACK_CONFIRMED));
  tm.header.stamp_ns = 1000 * 1000000000LL;  // AIS now too old
  ASSERT_EQ(n.input(0, &tm), PEL_OK);
  ASSERT_EQ(n.out.tracks[1].size(), 1u);
  EXPECT_EQ(n.out.tracks[1][0].status, static_cast<uint32_t>(PEL_TRACK_TERMINATED));
  ASSERT_EQ(n.input(0, &tm), PEL_OK);
  EXPECT_TRUE(n.out.tracks[2].empty());  // reported exactly once
}

TEST(NmeaPluginCommand, DecodeGoldenFileAndRejectLines) {
  // PELORUS_BIN from the test environment; the build layout as a fallback.
  const char* env = std::getenv("PELORUS_BIN");
  std::string bin_path = env && *env ? env : std::string(PELORUS_BINARY_DIR) + "/bin/pelorus";
  ASSERT_TRUE(fs::exists(bin_path)) << bin_path;
  const char* bin = bin_path.c_str();
  int status = 0;
  std::string out = run(std::string(bin) + " nmea-decode " + PELORUS_DATA_DIR +
                            "/libais/typeexamples.nmea 2>/dev/null",
                        status);
  EXPECT_EQ(status, 0);
  auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 26u);
  for (const auto& l : lines) {
    const Json j = Json::parse(l);
    EXPECT_EQ(j.at("class"), "AIS");
    EXPECT_TRUE(j.contains("mmsi"));
  }
  fs::path bad = temp_dir() / "mixed.nmea";
  write_file(bad, "$GPHDT,12.0,T*00\n" + finish_sentence("$GPHDT,12.0,T") + "garbage\n");
  out = run(std::string(bin) + " nmea-decode - < " + bad.string() + " 2>/dev/null", status);
  EXPECT_EQ(status, 3);
  lines = lines_of(out);
  ASSERT_EQ(lines.size(), 3u) << out;
  const Json j0 = Json::parse(lines[0]), j1 = Json::parse(lines[1]), j2 = Json::parse(lines[2]);
  EXPECT_EQ(j0.at("reason"), "bad_checksum");
  EXPECT_EQ(j1.at("class"), "HDT");
  EXPECT_DOUBLE_EQ(j1.at("heading").get<double>(), 12.0);
  EXPECT_EQ(j2.at("reason"), "no_start_delimiter");
  EXPECT_EQ(j2.at("line"), 3);
}

TEST(NmeaPluginAisTable, FixTimeFromUtcSecondAndStaleTargetsDropped) {
  // Type 1 from typeexamples.nmea: position with "second": 56.
  auto d = decode_ais_payload("15N1u<PP1FJuvSRHOE6QIwwh0HQ6", 0);
  ASSERT_TRUE(d.message);
  LocalFrame f(42.8, -70.35);
  const int64_t now = (60LL * 28333333 + 58) * 1000000000LL + 400000000LL;  // UTC second 58.4
  AisOptions by_second;
  by_second.fix_time_from_second = true;
  AisTable a(f, by_second);
  ASSERT_TRUE(a.update(*d.message, now));
  auto snap = a.snapshot(now);
  ASSERT_EQ(snap.size(), 1u);
  EXPECT_EQ(snap[0].report_stamp_ns, (60LL * 28333333 + 56) * 1000000000LL);
  AisTable b(f, AisOptions{});
  ASSERT_TRUE(b.update(*d.message, now));
  EXPECT_EQ(b.snapshot(now)[0].report_stamp_ns, now);
  // Older than ais_max_age_s (360 s): gone.
  EXPECT_TRUE(b.snapshot(now + 361 * 1000000000LL).empty());
  EXPECT_EQ(b.size(), 0u);
}

TEST(NmeaPluginGraph, HaloReplayConfigRunsEndToEnd) {
  const char* env = std::getenv("PELORUS_BIN");
  std::string bin = env && *env ? env : std::string(PELORUS_BINARY_DIR) + "/bin/pelorus";
  ASSERT_TRUE(fs::exists(bin)) << bin;
  // The draft lives here until it is moved to the top-level configs/.
  fs::path cfg = fs::path(PELORUS_SOURCE_DIR) / "configs" / "halo-replay.yaml";
  if (!fs::exists(cfg)) cfg = fs::path(NMEA_PLUGIN_SOURCE_DIR) / "configs" / "halo-replay.yaml";
  ASSERT_TRUE(fs::exists(cfg)) << cfg;
  fs::path arpa = temp_dir() / "halo-arpa.nmea";
  fs::remove(arpa);
  int status = 0;
  std::string log =
      run(bin + " run " + cfg.string() + " --no-record --set vars.capture=" + PELORUS_DATA_DIR +
              "/navico-halo-pcap/halo_and_0183.pcap" + " --set vars.arpa_file=" + arpa.string() +
              " 2>&1",
          status);
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("0 rejected"), std::string::npos) << log;
  std::ifstream in(arpa);
  ASSERT_TRUE(in.good()) << log;
  std::string l;
  size_t ttm = 0, tll = 0, osd = 0;
  while (std::getline(in, l)) {
    auto p = parse_sentence(l);
    ASSERT_TRUE(p.ok()) << l;
    if (p.sentence->formatter == "TTM") {
      ++ttm;
      EXPECT_EQ(p.sentence->fields.at(10).substr(0, 3), "AIS") << l;  // AIS-only tracks
    }
    tll += p.sentence->formatter == "TLL";
    osd += p.sentence->formatter == "OSD";
  }
  EXPECT_GT(ttm, 50u);
  EXPECT_EQ(ttm, tll);
  EXPECT_GT(osd, 3u);
}
