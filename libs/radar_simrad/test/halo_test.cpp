// Navico HALO: the bundled real capture decoded (golden values), the HALO codec (frames, 8-bit
// lines, reports, heading/navigation/speed packets, commands, every reject reason), Doppler
// classes through the plot extractor, guard/exclusion zones, and the simulator's HALO mode.
#include "pelorus/radar_simrad/halo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pelorus/radar_simrad/capture.hpp"
#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"
#include "pelorus/radar_simrad/radar_info.hpp"
#include "pelorus/radar_simrad/radar_sim.hpp"
#include "pelorus/radar_simrad/stream.hpp"
#include "pelorus/radar_simrad/zones.hpp"

using namespace pelorus::radar_simrad;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

std::string data(const std::string& f) {
  return std::string(PELORUS_DATA_DIR) + "/" + f;
}

// Exact-size heap copy, so that ASan sees any read past the end.
std::vector<uint8_t> exact(const std::vector<uint8_t>& v, size_t n) {
  return std::vector<uint8_t>(v.begin(), v.begin() + long(std::min(n, v.size())));
}
}  // namespace

// ---- the real capture ---------------------------------------------------------------------

class HaloCapture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    info_ = new RadarInfo(analyse_capture(data("navico-halo-pcap/halo_and_0183.pcap")));
  }
  static void TearDownTestSuite() { delete info_; }
  static RadarInfo* info_;
};
RadarInfo* HaloCapture::info_ = nullptr;

TEST_F(HaloCapture, IsSupportedAndIdentified) {
  const RadarInfo& i = *info_;
  ASSERT_TRUE(i.read_ok);
  EXPECT_TRUE(i.supported) << i.error;
  EXPECT_TRUE(i.error.empty()) << i.error;
  EXPECT_EQ(radar_info_exit_code(i), 0);
  EXPECT_EQ(i.radar_type, RadarType::kHalo);
  EXPECT_EQ(i.header_variant, HeaderVariant::kGen3Plus);
  EXPECT_NE(i.halo_evidence.find("1902501034"), std::string::npos) << i.halo_evidence;
  ASSERT_TRUE(i.beacon);
  EXPECT_EQ(i.beacon->serial, "1902501034");
  EXPECT_EQ(i.beacon->a.data, make_endpoint(236, 6, 9, 51, 7059));
  ASSERT_TRUE(i.beacon->b);
  EXPECT_EQ(i.beacon->b->report, make_endpoint(236, 6, 9, 53, 7064));
  ASSERT_TRUE(i.last.name);
  EXPECT_EQ(i.last.name->rfind("Halo", 0), 0u);
  ASSERT_TRUE(i.last.radar_type_code);
  EXPECT_EQ(*i.last.radar_type_code, 0x00);
}

TEST_F(HaloCapture, SpokesRevolutionsAndRanges) {
  const RadarInfo& i = *info_;
  // 204 datagrams of 8 + 32 x 536 bytes on 236.6.9.51:7059 (channel A), all lines valid.
  EXPECT_EQ(i.stream.spoke_datagrams, 204u);
  EXPECT_EQ(i.stream.spokes, 6528u);
  EXPECT_EQ(i.spokes_a, 6528u);
  EXPECT_EQ(i.spokes_b, 0u);
  EXPECT_EQ(i.sample_bits, 4);
  EXPECT_EQ(i.stream.rejected_spokes.total(), 0u);
  EXPECT_EQ(i.stream.rejected_datagrams[Reject::kUnsupportedRadar], 0u);
  // Wraps at 1.69, 3.70 and 5.71 s: two complete revolutions of 2048 spokes, ~2.0 s each.
  EXPECT_EQ(i.revolution_starts, 3u);
  EXPECT_EQ(i.revolutions_complete, 2u);
  EXPECT_EQ(i.spokes_per_revolution_measured, 2048u);
  EXPECT_NEAR(i.rotation_period_s, 2.007, 0.01);
  // Spoke range field: largerange 0x6379 x smallrange 512 / 512 = 25465 m of video, while the
  // A channel's 02C4 report says the range setting is 14816 m (8 NM) and B's 22224 m (12 NM).
  EXPECT_EQ(i.range_settings_m, std::vector<uint32_t>{25465});
  ASSERT_TRUE(i.last_by_channel[0].range_dm);
  ASSERT_TRUE(i.last_by_channel[1].range_dm);
  EXPECT_EQ(*i.last_by_channel[0].range_dm, 148160u);
  EXPECT_EQ(*i.last_by_channel[1].range_dm, 222240u);
  // True heading in every spoke, 0x4D28 = 296.0 deg (the capture's $..HDT says 296.0).
  ASSERT_TRUE(i.heading_raw);
  EXPECT_TRUE(i.heading_valid);
  EXPECT_TRUE(i.heading_true);
  EXPECT_NEAR((*i.heading_raw & 0x0FFF) * 360.0 / 4096.0, 296.0, 0.1);
}

TEST_F(HaloCapture, DopplerAndHaloReports) {
  const RadarInfo& i = *info_;
  for (int c = 0; c < 2; ++c) {
    ASSERT_TRUE(i.last_by_channel[c].doppler_mode) << c;
    EXPECT_EQ(*i.last_by_channel[c].doppler_mode, 1) << c;  // approaching + receding
    ASSERT_TRUE(i.last_by_channel[c].doppler_speed_cms);
    EXPECT_EQ(*i.last_by_channel[c].doppler_speed_cms, 207u);
  }
  // Doppler codes in the samples of channel A: its first 08C4 (Doppler on) precedes the first
  // frame, so every spoke is read with Doppler. The capture holds 2683 samples of 15 and 42390 of
  // 14 (counted independently of this decoder); 6 x 6528 of those 14s are the main bang (cells
  // 0-5 of every spoke), which the extractor blanks.
  EXPECT_EQ(i.spokes_with_doppler[0], 6528u);
  EXPECT_EQ(i.doppler_approaching[0], 2683u);
  EXPECT_EQ(i.doppler_receding[0], 42390u);
  EXPECT_EQ(i.spokes_with_doppler[1], 0u);
  // 06C4/74: sector 1 (258-282 deg from the bow) is the only enabled no-transmit sector.
  ASSERT_TRUE(i.last.no_transmit);
  EXPECT_FALSE((*i.last.no_transmit)[0].enabled);
  EXPECT_TRUE((*i.last.no_transmit)[1].enabled);
  EXPECT_EQ((*i.last.no_transmit)[1].start_ddeg, 2580);
  EXPECT_EQ((*i.last.no_transmit)[1].end_ddeg, 2820);
  // MFD -> radar packets: 64 heading and 25 navigation on 239.238.55.73:7527, 26 speed packets.
  EXPECT_EQ(i.stream.halo_heading, 64u);
  EXPECT_EQ(i.stream.halo_navigation, 25u);
  EXPECT_EQ(i.stream.halo_speed, 26u);
  ASSERT_TRUE(i.last_navigation_packet);
  EXPECT_NEAR(i.last_navigation_packet->sog_mps(), 0.0, 0.05);  // $..VTG: 0.00 kn
  const std::string js = radar_info_json(i);
  for (const char* k :
       {"\"supported\":true", "\"radar_type\":\"HALO\"", "\"halo\":{", "\"mode\":\"both\"",
        "\"speed_threshold_mps\":2.07", "\"no_transmit_sectors\":[", "\"nav_packets\":{",
        "\"channels\":{", "\"spokes_per_revolution_measured\":2048"})
    EXPECT_NE(js.find(k), std::string::npos) << k << "\n" << js;
}

// ---- codec --------------------------------------------------------------------------------

TEST(radar_halo, FrameRoundTripIn4And8Bits) {
  std::vector<uint8_t> s4(kSamplesPerSpoke), s8(kSamplesPerSpoke);
  for (size_t k = 0; k < kSamplesPerSpoke; ++k) s4[k] = uint8_t(k % 16), s8[k] = uint8_t(k % 256);
  for (uint8_t bits : {uint8_t(4), uint8_t(8)}) {
    std::vector<SpokeIn> in(3);
    for (int i = 0; i < 3; ++i) {
      in[i].angle_raw = uint16_t(605 + 2 * i);  // odd raw angles, as the HALO sends them
      in[i].heading_raw = 0x4D28;
      in[i].range_m = 25465;
      in[i].scan_number = uint16_t(100 + i);
      in[i].samples = bits == 4 ? s4.data() : s8.data();
    }
    std::vector<uint8_t> d;
    encode_halo_spoke_frame(in, bits, 10477, d);
    EXPECT_EQ(d.size(), 8 + 3 * (bits == 4 ? kSpokeLineLen : kSpokeLineLen8));
    SpokeFrame f;
    RejectCounters c;
    const std::vector<uint8_t> copy = exact(d, d.size());  // the spokes point into it
    ASSERT_FALSE(decode_spoke_frame(copy, HeaderVariant::kAuto, f, c));
    ASSERT_EQ(f.count, 3u);
    EXPECT_EQ(f.sample_bits, bits);
    EXPECT_EQ(f.variant, HeaderVariant::kGen3Plus);
    EXPECT_EQ(f.spokes[1].angle_raw, 607);
    EXPECT_EQ(f.spokes[1].spoke_index(), 303u);
    EXPECT_DOUBLE_EQ(f.spokes[0].range_m, 25465.0);
    EXPECT_EQ(f.spokes[0].range_raw, (0x6379u << 16) | 512u);
    EXPECT_TRUE(f.spokes[0].heading_true);
    EXPECT_EQ(f.spokes[0].rotation, 10477);
    uint8_t out[kSamplesPerSpoke];
    unpack_spoke(f.spokes[2], out);
    for (size_t k = 0; k < kSamplesPerSpoke; ++k)
      ASSERT_EQ(out[k], bits == 4 ? s4[k] : uint8_t(s8[k] >> 4)) << k;
  }
  // A length that is neither 8 + n*536 nor 8 + n*1048.
  std::vector<uint8_t> bad(8 + 1048 + 1, 0);
  bad[0] = 1;
  SpokeFrame f;
  RejectCounters c;
  EXPECT_EQ(decode_spoke_frame(bad, HeaderVariant::kAuto, f, c), Reject::kSpokeCountMismatch);
}

TEST(radar_halo, RangeEncodingRoundTrips) {
  for (double r : {50.0, 75.0, 128.0, 250.5, 1852.0, 14816.0, 22208.0, 25465.0, 64000.0}) {
    auto [l, s] = encode_range_halo(r);
    EXPECT_DOUBLE_EQ(range_gen3_m(l, s), r) << r;
  }
}

TEST(radar_halo, DopplerClassesFollowTheMode) {
  EXPECT_EQ(doppler_class(15, DopplerMode::kBoth), DopplerClass::kApproaching);
  EXPECT_EQ(doppler_class(14, DopplerMode::kBoth), DopplerClass::kReceding);
  EXPECT_EQ(doppler_class(13, DopplerMode::kBoth), DopplerClass::kNone);
  EXPECT_EQ(doppler_class(14, DopplerMode::kApproaching), DopplerClass::kNone);
  EXPECT_EQ(doppler_class(15, DopplerMode::kApproaching), DopplerClass::kApproaching);
  EXPECT_EQ(doppler_class(15, DopplerMode::kOff), DopplerClass::kNone);
  EXPECT_EQ(doppler_mode_from_code(7), DopplerMode::kOff);
}

TEST(radar_halo, ReportsCarryDopplerAndSectors) {
  Report r;
  auto adv = encode_halo_advanced_report(DopplerMode::kApproaching, 321, 1);
  ASSERT_FALSE(decode_report(exact(adv, adv.size()), r));
  EXPECT_EQ(*r.doppler_mode, 2);
  EXPECT_EQ(*r.doppler_speed_cms, 321u);
  EXPECT_EQ(*r.scan_speed, 1);
  auto short08 = adv;
  short08.resize(18);
  ASSERT_FALSE(decode_report(short08, r));
  EXPECT_FALSE(r.doppler_mode);  // the 18-byte form has no Doppler fields
  Report::Sector z[2] = {{true, 1200, 1500}, {false, 0, 0}};
  auto name = encode_halo_name_report("Halo;", z);
  ASSERT_FALSE(decode_report(exact(name, name.size()), r));
  ASSERT_TRUE(r.no_transmit);
  EXPECT_TRUE((*r.no_transmit)[0].enabled);
  EXPECT_EQ((*r.no_transmit)[0].start_ddeg, 1200);
  EXPECT_EQ((*r.no_transmit)[0].end_ddeg, 1500);
  EXPECT_FALSE((*r.no_transmit)[1].enabled);
  EXPECT_EQ(*r.name, "Halo;");
  // 11 C6 00 from the capture: accepted, undecoded.
  ASSERT_FALSE(decode_report(std::vector<uint8_t>{0x11, 0xC6, 0x00}, r));
  EXPECT_FALSE(r.decoded);
}

TEST(radar_halo, NavPacketsDecodeAndRejectWithReasons) {
  HaloNavPacket n;
  auto h = encode_halo_heading(296.0, 24933, 1724680000000ull);
  ASSERT_FALSE(decode_halo_info(exact(h, h.size()), n));
  EXPECT_EQ(n.kind, HaloNavPacket::Kind::kHeading);
  EXPECT_EQ(n.counter, 24933);
  EXPECT_EQ(n.epoch_ms, 1724680000000ull);
  EXPECT_NEAR(n.heading_deg(), 296.0, 1e-9);
  auto v = encode_halo_navigation(208.0, 1.25, 7, 5);
  ASSERT_FALSE(decode_halo_info(exact(v, v.size()), n));
  EXPECT_EQ(n.kind, HaloNavPacket::Kind::kNavigation);
  EXPECT_NEAR(n.cog_deg(), 208.0, 0.01);
  EXPECT_NEAR(n.sog_mps(), 1.25, 1e-9);
  EXPECT_EQ(decode_halo_info(exact(h, 5), n), Reject::kShortDatagram);
  EXPECT_EQ(decode_halo_info(exact(h, 71), n), Reject::kNavLength);
  auto bad = h;
  bad[2] = 'X';
  EXPECT_EQ(decode_halo_info(bad, n), Reject::kNavMarker);
  std::vector<uint8_t> sp = {0x01, 0xD3, 0x01, 0,    0, 0, 0x10, 0x00, 0, 0, 0, 0,
                             0,    0,    0xA4, 0x06, 0, 0, 0,    0,    0, 0, 0};
  ASSERT_FALSE(decode_halo_speed(exact(sp, sp.size()), n));
  EXPECT_EQ(n.kind, HaloNavPacket::Kind::kSpeed);
  EXPECT_EQ(n.sog_raw, 16);
  EXPECT_EQ(n.cog_raw, 0x06A4);
  EXPECT_EQ(decode_halo_speed(exact(sp, 22), n), Reject::kNavLength);
  // Through the stream: a malformed packet on the info group is counted and reported.
  NavicoStream s;
  std::vector<Reject> seen;
  NavicoStream::Handlers hd;
  hd.on_reject = [&](const UdpDatagram&, Reject r, Role) { seen.push_back(r); };
  s.set_handlers(hd);
  UdpDatagram u;
  u.dst_ip = kHaloInfoGroup.ip, u.dst_port = kHaloInfoGroup.port;
  auto trunc = exact(h, 40);
  u.payload = trunc;
  s.feed(u);
  u.payload = h;
  s.feed(u);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], Reject::kNavLength);
  EXPECT_EQ(s.counters().rejected_datagrams[Reject::kNavLength], 1u);
  EXPECT_EQ(s.counters().halo_heading, 1u);
  EXPECT_STREQ(reject_name(Reject::kNavMarker), "nav_marker");
}

TEST(radar_halo, CommandBytesAndDecode) {
  using B = Datagram;
  EXPECT_EQ(cmd_halo_mode(HaloMode::kBird), (B{0x10, 0xC1, 5}));
  EXPECT_EQ(cmd_doppler(DopplerMode::kBoth), (B{0x23, 0xC1, 1}));
  EXPECT_EQ(cmd_doppler_speed(2.07), (B{0x24, 0xC1, 207, 0}));
  EXPECT_EQ(cmd_doppler_speed(100.0), (B{0x24, 0xC1, 0x3A, 0x06}));  // clamped to 1594 cm/s
  EXPECT_EQ(cmd_scan_speed(1), (B{0x0F, 0xC1, 1}));
  EXPECT_EQ(cmd_target_expansion_halo(2), (B{0x12, 0xC1, 2}));
  auto sea_m = cmd_halo_sea(false, 100);
  ASSERT_EQ(sea_m.size(), 2u);
  EXPECT_EQ(sea_m[0], (B{0x11, 0xC1, 0, 0, 0, 1}));
  EXPECT_EQ(sea_m[1], (B{0x11, 0xC1, 0, 0x64, 0x64, 2}));
  auto sea_a = cmd_halo_sea(true, -50);
  EXPECT_EQ(sea_a[1], (B{0x11, 0xC1, 1, 0, 0xCE, 4}));
  auto sea_p = cmd_halo_sea(true, 50);
  EXPECT_EQ(sea_p[1], (B{0x11, 0xC1, 1, 0x32, 0x32, 4}));
  auto z = cmd_no_transmit_sector(1, true, 120.0, -150.0);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_EQ(z[0], (B{0x0D, 0xC1, 1, 0, 0, 0, 1}));
  EXPECT_EQ(z[1], (B{0xC0, 0xC1, 1, 0, 0, 0, 1, 0xB0, 0x04, 0x34, 0x08}));  // 1200, 2100
  EXPECT_EQ(cmd_no_transmit_sector(3, false, 0, 0).size(), 1u);

  Command c = decode_command(cmd_doppler_speed(3.5));
  EXPECT_EQ(c.kind, Command::Kind::kDopplerSpeed);
  EXPECT_EQ(c.value, 350u);
  c = decode_command(z[1]);
  EXPECT_EQ(c.kind, Command::Kind::kNoTransmitSector);
  EXPECT_EQ(c.sector, 1);
  EXPECT_EQ(c.start_ddeg, 1200);
  EXPECT_EQ(c.end_ddeg, 2100);
  c = decode_command(cmd_halo_mode(HaloMode::kWeather));
  EXPECT_EQ(c.kind, Command::Kind::kMode);
  EXPECT_EQ(c.value, 4u);
  c = decode_command(sea_a[1]);
  EXPECT_EQ(c.kind, Command::Kind::kHaloSea);
  EXPECT_TRUE(c.automatic);
  EXPECT_EQ(int32_t(c.value), -50);
  EXPECT_EQ(parse_halo_mode("harbour"), HaloMode::kHarbour);
  EXPECT_FALSE(parse_halo_mode("harbor"));
}

// ---- Doppler through the plot extractor --------------------------------------------------

namespace {
// One revolution of 2048 spokes, 1024 cells over 2048 m (2 m cells). Spokes 100..109 carry a
// static echo (level 12) in cells 300..319 and, right behind it, an approaching one (15) in
// cells 320..339.
std::vector<Plot> extract(ExtractorConfig cfg, DopplerMode mode) {
  cfg.detector = ExtractorConfig::Detector::kThreshold;
  cfg.min_cells = 3;
  PlotExtractor ex(cfg);
  std::vector<uint8_t> line(kSamplesPerSpoke);
  for (uint32_t i = 0; i < 2048; ++i) {
    std::fill(line.begin(), line.end(), 0);
    if (i >= 100 && i < 110) {
      for (int k = 300; k < 320; ++k) line[k] = 12 * 17;
      for (int k = 320; k < 340; ++k) line[k] = 15 * 17;
    }
    SpokeData s;
    s.index = i;
    s.stamp_ns = int64_t(i) * 1'000'000;
    s.bearing_rad = 2 * kPi * i / 2048;
    s.range_m = 2048;
    s.samples = line.data();
    s.count = kSamplesPerSpoke;
    s.doppler = mode;
    s.doppler_speed_cms = 150;
    ex.add_spoke(s);
  }
  return ex.finish_revolution();
}
}  // namespace

TEST(radar_halo, PlotsCarryTheDopplerClass) {
  ExtractorConfig c;
  auto off = extract(c, DopplerMode::kOff);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].flags, 0u);  // no Doppler on the spokes: nothing claimed
  auto joined = extract(c, DopplerMode::kBoth);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].doppler(), DopplerClass::kApproaching);  // half the cells marked
  EXPECT_TRUE(joined[0].flags & kPlotFlagDopplerMeasured);
  EXPECT_EQ(speed_from_flags(joined[0].flags), 150u);
  c.doppler_min_fraction = 0.6;
  EXPECT_EQ(extract(c, DopplerMode::kBoth)[0].doppler(), DopplerClass::kNone);
  c.doppler_min_fraction = 0.3;
  c.doppler_split = true;
  auto split = extract(c, DopplerMode::kBoth);
  ASSERT_EQ(split.size(), 2u);
  const Plot& near = split[0].range_m < split[1].range_m ? split[0] : split[1];
  const Plot& far = split[0].range_m < split[1].range_m ? split[1] : split[0];
  EXPECT_EQ(near.doppler(), DopplerClass::kNone);
  EXPECT_TRUE(near.flags & kPlotFlagDopplerMeasured);  // static: measured, below threshold
  EXPECT_EQ(far.doppler(), DopplerClass::kApproaching);
  EXPECT_NEAR(far.range_m, 330 * 2.0 + 1.0, 2.0);
  c.doppler_keep = ExtractorConfig::DopplerKeep::kMoving;
  auto moving = extract(c, DopplerMode::kBoth);
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_EQ(moving[0].doppler(), DopplerClass::kApproaching);
  c.doppler_keep = ExtractorConfig::DopplerKeep::kStatic;
  auto stat = extract(c, DopplerMode::kBoth);
  ASSERT_EQ(stat.size(), 1u);
  EXPECT_EQ(stat[0].doppler(), DopplerClass::kNone);
}

// ---- zones --------------------------------------------------------------------------------

namespace {
Plot plot_at(double range, double bearing_deg) {
  Plot p;
  p.range_m = range;
  p.bearing_rad = wrap_2pi(bearing_deg * kDeg);
  p.sensor_north_m = 100, p.sensor_east_m = -50;
  p.north_m = 100 + range * std::cos(p.bearing_rad);
  p.east_m = -50 + range * std::sin(p.bearing_rad);
  return p;
}
}  // namespace

TEST(radar_halo, GuardAndExclusionZoneGeometry) {
  auto g = parse_zones(
      "[{name: bow, range_m: [200, 1000], bearing_deg: [-30, 30], acquire: true},"
      " {name: north, range_m: [0, 500], bearing_deg: [350, 10], bearing: true}]",
      true);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_TRUE(g[0].acquire);
  const double heading = 90 * kDeg;                              // own ship heading east
  EXPECT_TRUE(zone_contains(g[0], plot_at(500, 100), heading));  // 10 deg to starboard
  EXPECT_TRUE(zone_contains(g[0], plot_at(500, 61), heading));   // 29 deg to port
  EXPECT_FALSE(zone_contains(g[0], plot_at(500, 50), heading));  // 40 deg to port
  EXPECT_FALSE(zone_contains(g[0], plot_at(150, 90), heading));  // inside the inner radius
  EXPECT_FALSE(zone_contains(g[0], plot_at(1200, 90), heading));
  EXPECT_TRUE(zone_contains(g[1], plot_at(300, 355), heading));  // true bearing, across 0
  EXPECT_FALSE(zone_contains(g[1], plot_at(300, 90), heading));
  auto x = parse_zones(
      "[{name: mast, rect_ship: [-20, -5, -3, 3]}, {name: quay, rect_ned: [0, 200, 400, 500]},"
      " {name: all, range_m: [0, 60], bearing_deg: [0, 0]}]",
      false);
  ASSERT_EQ(x.size(), 3u);
  EXPECT_TRUE(zone_contains(x[0], plot_at(10, 270), heading));  // 10 m astern (west)
  EXPECT_FALSE(zone_contains(x[0], plot_at(10, 90), heading));  // 10 m ahead
  Plot q;
  q.north_m = 100, q.east_m = 450;
  EXPECT_TRUE(zone_contains(x[1], q, 0));
  q.east_m = 550;
  EXPECT_FALSE(zone_contains(x[1], q, 0));
  EXPECT_TRUE(zone_contains(x[2], plot_at(50, 123), heading));  // from == to: full circle
  // Bad input names the zone and the key.
  auto err = [](const std::string& y, bool guard) {
    try {
      parse_zones(y, guard);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(err("[{rect_ned: [0, 1, 0, 1]}]", true).find("guard zones are sectors"),
            std::string::npos);
  EXPECT_NE(err("[{range_m: [5, 1]}]", false).find("zone 0"), std::string::npos);
  EXPECT_NE(err("[{range_m: [0, 1]}, {range_m: [0, .nan]}]", false).find("zone 1"),
            std::string::npos);
  EXPECT_NE(err("[{range: [0, 1]}]", false).find("unknown key 'range'"), std::string::npos);
  EXPECT_NE(err("{a: 1}", false).find("list"), std::string::npos);
}

// ---- the simulator's HALO mode ------------------------------------------------------------

namespace {
// Own ship at the origin, still; one 20 x 6 m vessel 2 km north heading `course` at 6 m/s
// (0 deg = receding, 180 = approaching) and one still vessel 2 km east. One revolution through
// the HALO encoder, the decoder and the extractor.
std::vector<Plot> halo_revolution(DopplerMode mode, double course_deg) {
  SpokeSimConfig c;
  c.range_m = 5556;
  c.sea_state = 0;
  c.p_d = 1.0;
  c.doppler = mode;
  c.doppler_speed_mps = 1.0;
  c.seed = 3;
  SpokeSimulator sim(c);
  OwnMotion own;
  sim.set_own(own);
  SimTarget a, b;
  a.id = 1, a.north_m = 2000, a.heading_rad = course_deg * kDeg, a.length_m = 20, a.width_m = 6;
  a.v_north_mps = 6 * std::cos(a.heading_rad), a.v_east_mps = 6 * std::sin(a.heading_rad);
  b.id = 2, b.east_m = 2000, b.length_m = 20, b.width_m = 6;
  sim.set_targets(0, {a, b});
  sim.start(0);
  PlotExtractor ex;
  SpokeFrame f;
  RejectCounters rc;
  std::vector<uint8_t> bytes, samples(kSamplesPerSpoke);
  sim.render_until(int64_t(c.period_s * 1e9) - 1,
                   [&](std::span<const SpokeIn> lines, std::span<const int64_t> stamps) {
                     bytes.clear();
                     encode_halo_spoke_frame(lines, 4, 0, bytes);
                     ASSERT_FALSE(decode_spoke_frame(bytes, HeaderVariant::kAuto, f, rc));
                     for (uint32_t i = 0; i < f.count; ++i) {
                       unpack_spoke(f.spokes[i], samples.data(), 17);
                       SpokeData s;
                       s.index = f.spokes[i].spoke_index();
                       s.stamp_ns = stamps[i];
                       s.bearing_rad = 2 * kPi * s.index / 2048;
                       s.range_m = f.spokes[i].range_m;
                       s.samples = samples.data();
                       s.count = kSamplesPerSpoke;
                       s.doppler = mode;
                       s.doppler_speed_cms = 100;
                       ex.add_spoke(s);
                     }
                   });
  EXPECT_EQ(rc.total(), 0u);
  return ex.finish_revolution();
}
const Plot* near_to(const std::vector<Plot>& ps, double n, double e) {
  for (const Plot& p : ps)
    if (std::hypot(p.north_m - n, p.east_m - e) < 60) return &p;
  return nullptr;
}
}  // namespace

TEST(radar_halo, SimulatorMarksApproachingAndRecedingTargets) {
  for (double course : {180.0, 0.0}) {
    auto plots = halo_revolution(DopplerMode::kBoth, course);
    const Plot* moving = near_to(plots, 2000, 0);
    const Plot* still = near_to(plots, 0, 2000);
    ASSERT_TRUE(moving) << course;
    ASSERT_TRUE(still) << course;
    EXPECT_EQ(moving->doppler(),
              course == 180.0 ? DopplerClass::kApproaching : DopplerClass::kReceding);
    EXPECT_EQ(still->doppler(), DopplerClass::kNone);
    EXPECT_TRUE(still->flags & kPlotFlagDopplerMeasured);
  }
  // Approaching-only: the receding vessel is not marked.
  auto plots = halo_revolution(DopplerMode::kApproaching, 0.0);
  const Plot* moving = near_to(plots, 2000, 0);
  ASSERT_TRUE(moving);
  EXPECT_EQ(moving->doppler(), DopplerClass::kNone);
  // Crossing (tangential motion): no radial speed, no mark.
  plots = halo_revolution(DopplerMode::kBoth, 90.0);
  moving = near_to(plots, 2000, 0);
  ASSERT_TRUE(moving);
  EXPECT_EQ(moving->doppler(), DopplerClass::kNone);
}

TEST(radar_halo, SimulatorHaloModeIsDeterministic) {
  auto frames = [](uint64_t seed) {
    SpokeSimConfig c;
    c.range_m = 5556;
    c.sea_state = 3;
    c.doppler = DopplerMode::kBoth;
    c.seed = seed;
    SpokeSimulator sim(c);
    SimTarget a;
    a.id = 1, a.north_m = 1500, a.v_north_mps = -6, a.length_m = 20, a.width_m = 6;
    sim.set_targets(0, {a});
    sim.start(0);
    std::vector<uint8_t> all;
    sim.render_until(int64_t(1e9), [&](std::span<const SpokeIn> lines, std::span<const int64_t>) {
      encode_halo_spoke_frame(lines, 4, 0, all);
    });
    return all;
  };
  const auto a = frames(5), b = frames(5), c = frames(6);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST_F(HaloCapture, RealDopplerClassesReachThePlots) {
  // The capture through the stream and the extractor as the replay + extractor nodes do it.
  CaptureReader reader;
  ASSERT_TRUE(reader.open_file(data("navico-halo-pcap/halo_and_0183.pcap"))) << reader.error();
  NavicoStream stream;
  ExtractorConfig cfg;
  cfg.min_range_m = 160;  // the HALO's 6-cell main bang
  cfg.doppler_split = true;
  PlotExtractor ex(cfg);
  RevolutionTracker revs;
  std::vector<std::vector<Plot>> scans;
  uint8_t samples[kSamplesPerSpoke];
  NavicoStream::Handlers h;
  h.on_frame = [&](const UdpDatagram& d, const SpokeFrame& f, Channel ch) {
    for (uint32_t i = 0; i < f.count; ++i) {
      const Spoke& s = f.spokes[i];
      if (revs.add(s.spoke_index(), d.stamp_ns)) {
        auto plots = ex.finish_revolution();
        if (revs.revolution() > 1) scans.push_back(std::move(plots));  // skip the partial first
      }
      unpack_spoke(s, samples, 17);
      SpokeData sd;
      sd.stamp_ns = d.stamp_ns;
      sd.index = s.spoke_index();
      sd.bearing_rad = s.bearing_index() * 2 * kPi / kSpokesPerRev;
      sd.range_m = s.range_m;
      sd.samples = samples;
      sd.count = kSamplesPerSpoke;
      sd.doppler = stream.doppler_mode(ch);
      sd.doppler_speed_cms = stream.doppler_speed_cms(ch);
      ex.add_spoke(sd);
    }
  };
  stream.set_handlers(h);
  UdpDatagram d;
  while (reader.next(d)) stream.feed(d);
  // The two revolutions that are complete (the first wrap closes a partial one, dropped).
  ASSERT_EQ(scans.size(), 2u);
  for (const auto& plots : scans) {
    size_t approaching = 0, receding = 0, measured = 0;
    for (const Plot& p : plots) {
      measured += (p.flags & kPlotFlagDopplerMeasured) != 0;
      approaching += p.doppler() == DopplerClass::kApproaching;
      receding += p.doppler() == DopplerClass::kReceding;
      EXPECT_EQ(speed_from_flags(p.flags), 207u);
    }
    EXPECT_EQ(measured, plots.size());
    EXPECT_GT(approaching, 0u);
    EXPECT_GT(receding, 0u);
    EXPECT_GT(plots.size(), approaching + receding);  // most of a harbour does not move
  }
}
