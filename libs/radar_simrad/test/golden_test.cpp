// Golden tests on the real captures: the numbers come from data/radar_pi/README.md
// (decoded there by an independent reader) and the radar_pi report logs.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "pelorus/radar_simrad/radar_info.hpp"

using namespace pelorus::radar_simrad;

namespace {
std::string data(const std::string& f) {
  return std::string(PELORUS_DATA_DIR) + "/" + f;
}

RadarInfo load(const std::string& f) {
  RadarInfo info = analyse_capture(data(f));
  EXPECT_TRUE(info.read_ok) << info.error;
  return info;
}

// "... N bytes:  AA BB ..." lines of a radar_pi debug log.
std::vector<std::vector<uint8_t>> log_dumps(const std::string& f) {
  std::ifstream in(data(f));
  std::vector<std::vector<uint8_t>> out;
  std::string line;
  const std::regex re("([0-9]+) bytes: +([0-9A-Fa-f ]+)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, re)) continue;
    std::istringstream hex(m[2]);
    std::vector<uint8_t> v;
    std::string b;
    while (hex >> b) v.push_back(uint8_t(std::stoul(b, nullptr, 16)));
    if (v.size() == std::stoul(m[1])) out.push_back(v);
  }
  return out;
}
}  // namespace

TEST(radar_golden, FourGRangesMixed) {
  RadarInfo i = load("radar_pi/4g-ranges-mixed.pcap.gz");
  EXPECT_TRUE(i.supported);
  EXPECT_EQ(i.radar_type, RadarType::k4G);
  EXPECT_EQ(i.header_variant, HeaderVariant::kGen3Plus);
  EXPECT_EQ(i.stream.spoke_datagrams, 1442u);
  EXPECT_EQ(i.stream.spokes, 46144u);
  EXPECT_EQ(i.range_settings_m,
            (std::vector<uint32_t>{98, 146, 195, 453, 673, 1346, 2020, 2693, 4039, 5655, 8079,
                                   10752, 16128, 22208, 36352, 44416, 72704}));
  EXPECT_NEAR(i.rotation_period_mean_s, 2.50, 0.005);
  EXPECT_EQ(i.revolution_starts, 23u);
  // The robust per-revolution median is the physical period (README's figure includes a short
  // first partial revolution).
  EXPECT_NEAR(i.rotation_period_s, 2.52, 0.01);
  ASSERT_TRUE(i.heading_raw);
  EXPECT_EQ(*i.heading_raw, 0x09FE);
  EXPECT_TRUE(i.heading_valid);
  EXPECT_FALSE(i.heading_true);  // magnetic
  EXPECT_NEAR((*i.heading_raw & 0xFFF) * 360.0 / 4096, 224.8, 0.05);
  for (const char* t : {"01C4/18", "02C4/99", "03C4/129", "04C4/66", "08C4/18"})
    EXPECT_GT(i.report_types.count(t), 0u) << t;
  EXPECT_EQ(i.beacons, 3u);
  ASSERT_TRUE(i.beacon);
  EXPECT_EQ(i.beacon->length, 222u);
  EXPECT_EQ(i.beacon->a.data, make_endpoint(236, 6, 7, 8, 6678));
  EXPECT_EQ(i.beacon->radar.ip, 0x0A0043D9u);  // 10.0.67.217
  ASSERT_TRUE(i.beacon->b);
  EXPECT_EQ(i.beacon->b->report, make_endpoint(236, 6, 7, 15, 6659));
  EXPECT_EQ(i.stream.rejected_datagrams.total(), 0u);
  EXPECT_EQ(i.stream.rejected_spokes.total(), 0u);
  EXPECT_NEAR(i.duration_s, 91.8, 0.05);
  EXPECT_EQ(*i.last.radar_type_code, 0x01);
}

TEST(radar_golden, FourGHeading) {
  RadarInfo i = load("radar_pi/4g-heading.pcap.gz");
  EXPECT_EQ(i.stream.spoke_datagrams, 1193u);
  EXPECT_EQ(i.stream.spokes, 38176u);
  EXPECT_EQ(i.range_settings_m, std::vector<uint32_t>{488});
  EXPECT_EQ(*i.heading_raw, 0x07DD);
  EXPECT_TRUE(i.heading_valid);
  EXPECT_NEAR((0x07DD & 0xFFF) * 360.0 / 4096, 176.9, 0.05);
  EXPECT_NEAR(i.rotation_period_mean_s, 2.48, 0.005);
  EXPECT_NEAR(i.duration_s, 52.7, 0.05);
}

TEST(radar_golden, Br24StandbyTransmit) {
  RadarInfo i = load("radar_pi/br24-standby-transmit.pcap.gz");
  EXPECT_EQ(i.radar_type, RadarType::kBR24);
  EXPECT_EQ(i.header_variant, HeaderVariant::kBR24);
  EXPECT_EQ(i.stream.spoke_datagrams, 265u);
  EXPECT_EQ(i.stream.spokes, 8480u);
  EXPECT_EQ(i.range_settings_m, std::vector<uint32_t>{1767});
  EXPECT_EQ(*i.heading_raw, 0x9234);
  EXPECT_FALSE(i.heading_valid);
  EXPECT_NEAR(i.rotation_period_mean_s, 2.62, 0.005);
  EXPECT_EQ(i.stream.command_datagrams, 10u);  // A0 C1 x8, 00 C1 01 x2
  for (const char* t : {"01C4/18", "02C4/99", "03C4/129", "04C4/66", "05C4/564", "07C4/780"})
    EXPECT_GT(i.report_types.count(t), 0u) << t;
  EXPECT_EQ(*i.last.radar_type_code, 0x0F);
}

TEST(radar_golden, ThreeGUsesBr24Header) {
  RadarInfo i = load("radar_pi/3g.pcap.gz");
  EXPECT_EQ(i.header_variant, HeaderVariant::kBR24);
  EXPECT_EQ(i.radar_type, RadarType::k3G);  // from the 03C4 type code 0x08
  EXPECT_EQ(i.stream.spoke_datagrams, 331u);
  EXPECT_EQ(i.range_settings_m, std::vector<uint32_t>{6547});
  EXPECT_NEAR(i.rotation_period_mean_s, 2.50, 0.005);
  EXPECT_EQ(i.stream.rejected_datagrams.total(), 0u);
  EXPECT_GT(i.stream.other, 0u);  // the NMEA $AIVDM traffic is not radar and not an error
}

TEST(radar_golden, BeaconOnlyCapture) {
  RadarInfo i = load("radar_pi/4g-withhalo-23hrs.pcap.gz");
  EXPECT_TRUE(i.supported);
  EXPECT_EQ(i.stream.spokes, 0u);
  ASSERT_TRUE(i.beacon);
  EXPECT_EQ(i.beacon->length, 222u);
  EXPECT_EQ(i.beacon->serial.rfind("1403", 0), 0u);
  EXPECT_EQ(i.beacon->a.data, make_endpoint(236, 6, 7, 8, 6678));
  EXPECT_EQ(i.radar_type, RadarType::k4G);
}

TEST(radar_golden, HaloIsDecoded) {
  // The full HALO golden values are in radar_halo_test (HaloCapture.*).
  RadarInfo i = analyse_capture(data("navico-halo-pcap/halo_and_0183.pcap"));
  EXPECT_TRUE(i.read_ok);
  EXPECT_TRUE(i.supported) << i.error;
  EXPECT_EQ(i.radar_type, RadarType::kHalo);
  EXPECT_EQ(i.stream.spokes, 6528u);
  EXPECT_EQ(i.stream.rejected_datagrams[Reject::kUnsupportedRadar], 0u);
  EXPECT_EQ(radar_info_exit_code(i), 0);
}

TEST(radar_golden, UnreadableFileExitCode) {
  RadarInfo i = analyse_capture(data("radar_pi/README.md"));
  EXPECT_FALSE(i.read_ok);
  EXPECT_EQ(radar_info_exit_code(i), 2);
  EXPECT_NE(i.error.find("magic"), std::string::npos) << i.error;
}

TEST(radar_golden, ReportLogsDecodeToDocumentedFields) {
  auto dumps = log_dumps("radar_pi/4g-report.log");
  ASSERT_GE(dumps.size(), 3u);
  int decoded = 0;
  for (auto& d : dumps) {
    Report r;
    if (d.size() < 2 || d[1] != 0xC4) continue;
    ASSERT_FALSE(decode_report(d, r)) << r.label();
    ++decoded;
    if (d[0] == 0x03) {
      EXPECT_EQ(radar_type_from_code(*r.radar_type_code), RadarType::k4G);
      EXPECT_EQ(*r.firmware_date, "Oct 26 2012");
      EXPECT_EQ(*r.firmware_time, "17:02:39 57");
      EXPECT_EQ(*r.operating_hours, 462u);
    }
    if (d[0] == 0x04) {
      EXPECT_EQ(*r.antenna_height_mm, 7000);
      EXPECT_EQ(*r.bearing_alignment_ddeg, 10);
    }
  }
  EXPECT_GE(decoded, 3);
  // 3G log: 03C4 type code 0x08 and BR24-style F5 reports accepted.
  int f5 = 0;
  for (auto& d : log_dumps("radar_pi/3g-report.log")) {
    Report r;
    if (d.size() >= 2 && (d[1] == 0xC4 || d[1] == 0xF5)) {
      ASSERT_FALSE(decode_report(d, r)) << r.label();
      if (d[1] == 0xF5) ++f5;
      if (d[0] == 0x03 && d[1] == 0xC4) {
        EXPECT_EQ(*r.radar_type_code, 0x08);
      }
    }
  }
  EXPECT_GT(f5, 0);
}
