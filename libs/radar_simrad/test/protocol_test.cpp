// Protocol codec: encode/decode round trips, exact command bytes, and every malformed-input path.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "pelorus/radar_simrad/navico.hpp"

using namespace pelorus::radar_simrad;

namespace {

std::vector<uint8_t> make_frame(HeaderVariant v, uint32_t n, double range_m, uint16_t heading,
                                std::vector<std::vector<uint8_t>>* samples_out = nullptr) {
  std::vector<std::vector<uint8_t>> samples(n, std::vector<uint8_t>(kSamplesPerSpoke));
  std::vector<SpokeIn> in(n);
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t k = 0; k < kSamplesPerSpoke; ++k) samples[i][k] = uint8_t((k * 7 + i) % 16);
    in[i].angle_raw = uint16_t(2 * (100 + i));
    in[i].heading_raw = heading;
    in[i].range_m = range_m;
    in[i].scan_number = uint16_t(i);
    in[i].samples = samples[i].data();
  }
  std::vector<uint8_t> out;
  encode_spoke_frame(in, v, out);
  if (samples_out) *samples_out = samples;
  return out;
}

// Decoding from an exactly-sized heap copy lets ASan catch any read past the end.
std::optional<Reject> decode_exact(const std::vector<uint8_t>& d, size_t len, SpokeFrame& f,
                                   RejectCounters& c) {
  std::unique_ptr<uint8_t[]> buf(new uint8_t[len ? len : 1]);
  std::copy(d.begin(), d.begin() + long(len), buf.get());
  return decode_spoke_frame({buf.get(), len}, HeaderVariant::kAuto, f, c);
}

}  // namespace

TEST(radar_protocol, Gen3FrameRoundTrip) {
  std::vector<std::vector<uint8_t>> samples;
  auto d = make_frame(HeaderVariant::kGen3Plus, 32, 5655.0, 0x4000 | 1000, &samples);
  ASSERT_EQ(d.size(), 17160u);
  SpokeFrame f;
  RejectCounters c;
  ASSERT_FALSE(decode_spoke_frame(d, HeaderVariant::kAuto, f, c));
  EXPECT_EQ(f.variant, HeaderVariant::kGen3Plus);
  ASSERT_EQ(f.count, 32u);
  EXPECT_EQ(c.total(), 0u);
  for (uint32_t i = 0; i < 32; ++i) {
    const Spoke& s = f.spokes[i];
    EXPECT_EQ(s.angle_raw, 2 * (100 + i));
    EXPECT_EQ(s.spoke_index(), 100 + i);
    EXPECT_TRUE(s.heading_valid);
    EXPECT_TRUE(s.heading_true);
    EXPECT_EQ(s.bearing_index(), (2 * (100 + i) + 1000) / 2);
    EXPECT_DOUBLE_EQ(s.range_m, 5655.0);
    uint8_t out[kSamplesPerSpoke];
    unpack_samples(s.data, out);
    EXPECT_EQ(std::vector<uint8_t>(out, out + kSamplesPerSpoke), samples[i]);
  }
}

TEST(radar_protocol, Br24FrameRoundTripAndAutoDetect) {
  auto d = make_frame(HeaderVariant::kBR24, 32, 1767.0, 0x9234);
  SpokeFrame f;
  RejectCounters c;
  ASSERT_FALSE(decode_spoke_frame(d, HeaderVariant::kAuto, f, c));
  EXPECT_EQ(f.variant, HeaderVariant::kBR24);
  ASSERT_EQ(f.count, 32u);
  EXPECT_FALSE(f.spokes[0].heading_valid);  // 0x9234 is radar_pi's example of an invalid heading
  EXPECT_NEAR(f.spokes[0].range_m, 1767.0, 10.0 / std::sqrt(2.0));
  EXPECT_EQ(f.spokes[0].range_raw, 250u);
}

TEST(radar_protocol, RangeEncodings) {
  EXPECT_DOUBLE_EQ(range_gen3_m(0x80, 392), 98.0);
  EXPECT_DOUBLE_EQ(range_gen3_m(0x80, 0xFFFF), 0.0);
  EXPECT_DOUBLE_EQ(range_gen3_m(1136, 32768), 72704.0);  // x64 rule
  EXPECT_NEAR(range_br24_m(926), 6547.9, 0.1);
  for (double r : {98.0, 1346.0, 5655.0, 16128.0, 22208.0, 44416.0, 72704.0}) {
    auto [l, s] = encode_range_gen3(r);
    EXPECT_NEAR(range_gen3_m(l, s), r, 32.0) << r;
  }
  EXPECT_NEAR(range_br24_m(encode_range_br24(1767.77)), 1767.77, 7.1);
}

TEST(radar_protocol, MalformedFramesRejectedWithReason) {
  auto good = make_frame(HeaderVariant::kGen3Plus, 32, 1000.0, 0x8000);
  SpokeFrame f;
  RejectCounters c;
  // Every truncation: never a crash, always a datagram-level reason (ASan checks the reads).
  for (size_t len = 0; len < good.size(); len += 37) {
    auto r = decode_exact(good, len, f, c);
    if (len > kFrameHeaderLen && (len - kFrameHeaderLen) % kSpokeLineLen == 0) {
      // A shorter but whole frame (radar_pi accepts 1..120 lines).
      ASSERT_FALSE(r.has_value()) << len;
      EXPECT_EQ(f.count, (len - kFrameHeaderLen) / kSpokeLineLen);
      continue;
    }
    ASSERT_TRUE(r.has_value()) << len;
    EXPECT_TRUE(*r == Reject::kShortDatagram || *r == Reject::kSpokeCountMismatch) << len;
  }
  EXPECT_EQ(decode_exact(good, 100, f, c), Reject::kShortDatagram);
  EXPECT_EQ(decode_exact(good, good.size() - 1, f, c), Reject::kSpokeCountMismatch);

  auto bad = good;
  bad[0] = 0x02;
  EXPECT_EQ(decode_spoke_frame(bad, HeaderVariant::kAuto, f, c), Reject::kFrameHeader);

  // 121 lines: more than radar_pi accepts.
  auto big = make_frame(HeaderVariant::kGen3Plus, 120, 1000.0, 0x8000);
  big.resize(big.size() + kSpokeLineLen, 0);
  EXPECT_EQ(decode_spoke_frame(big, HeaderVariant::kAuto, f, c), Reject::kSpokeCountMismatch);

  // Spoke-level defects reject that line only, each with its own counter.
  auto lines = good;
  auto line = [&](int i) { return lines.data() + kFrameHeaderLen + size_t(i) * kSpokeLineLen; };
  line(1)[0] = 0x17;                                                             // header length
  line(2)[1] = 0x05;                                                             // status
  line(3)[5] = 0x45;                                                             // marker 00 44
  line(4)[8] = 0x00, line(4)[9] = 0x10;                                          // angle 4096
  line(5)[6] = 0x80, line(5)[7] = 0x00, line(5)[12] = 0xFF, line(5)[13] = 0xFF;  // range 0
  RejectCounters sc;
  ASSERT_FALSE(decode_spoke_frame(lines, HeaderVariant::kAuto, f, sc));
  EXPECT_EQ(f.lines, 32u);
  EXPECT_EQ(f.count, 27u);
  EXPECT_EQ(sc[Reject::kSpokeHeaderLength], 1u);
  EXPECT_EQ(sc[Reject::kSpokeStatus], 1u);
  EXPECT_EQ(sc[Reject::kSpokeMarker], 1u);
  EXPECT_EQ(sc[Reject::kAngleOutOfRange], 1u);
  EXPECT_EQ(sc[Reject::kRangeInvalid], 1u);
  EXPECT_EQ(sc.total(), 5u);

  // A BR24 frame forced through the Gen3+ layout still decodes (00 44 is common), but a Gen3+
  // frame forced through BR24 fails the 0d 0e mark on every line.
  RejectCounters mc;
  ASSERT_FALSE(decode_spoke_frame(good, HeaderVariant::kBR24, f, mc));
  EXPECT_EQ(f.count, 0u);
  EXPECT_EQ(mc[Reject::kSpokeMarker], 32u);
}

TEST(radar_protocol, Reports) {
  Report r;
  std::vector<uint8_t> st(18, 0);
  st[0] = 0x01, st[1] = 0xC4, st[2] = 0x02;
  ASSERT_FALSE(decode_report(st, r));
  EXPECT_TRUE(r.decoded);
  EXPECT_EQ(*r.power, PowerState::kTransmit);
  EXPECT_EQ(r.label(), "01C4/18");

  std::vector<uint8_t> rep(99, 0);
  rep[0] = 0x02, rep[1] = 0xC4;
  rep[2] = 0x20, rep[3] = 0x4E;  // 20000 dm
  rep[8] = 1, rep[12] = 200, rep[13] = 2, rep[17] = 77, rep[22] = 9, rep[34] = 3;
  ASSERT_FALSE(decode_report(rep, r));
  EXPECT_EQ(*r.range_dm, 20000u);
  EXPECT_TRUE(*r.gain_auto);
  EXPECT_EQ(*r.gain, 200);
  EXPECT_EQ(*r.sea_auto, 2);
  EXPECT_EQ(*r.sea, 77u);
  EXPECT_EQ(*r.rain, 9);
  EXPECT_EQ(*r.interference_rejection, 3);

  EXPECT_EQ(decode_report(std::vector<uint8_t>{0x01}, r), Reject::kShortDatagram);
  EXPECT_EQ(decode_report(std::vector<uint8_t>{0x01, 0xC5, 0}, r), Reject::kReportMarker);
  rep.pop_back();
  EXPECT_EQ(decode_report(rep, r), Reject::kReportLength);
  // Unknown ids with a valid marker are accepted but not decoded.
  ASSERT_FALSE(decode_report(std::vector<uint8_t>{0x55, 0xC4, 1, 2}, r));
  EXPECT_FALSE(r.decoded);
  ASSERT_FALSE(decode_report(std::vector<uint8_t>{0x0F, 0xF5, 1, 2}, r));
}

TEST(radar_protocol, BeaconRoundTripAndRejects) {
  Beacon b;
  b.serial = "1403302452";
  b.radar = make_endpoint(10, 0, 67, 217, 257);
  b.a = default_addresses(RadarType::k4G, Channel::kA);
  b.b = default_addresses(RadarType::k4G, Channel::kB);
  auto d = encode_beacon(b);
  ASSERT_EQ(d.size(), 222u);
  Beacon o;
  ASSERT_FALSE(decode_beacon(d, o));
  EXPECT_EQ(o.serial, b.serial);
  EXPECT_EQ(o.radar, b.radar);
  EXPECT_EQ(o.a.data, make_endpoint(236, 6, 7, 8, 6678));
  ASSERT_TRUE(o.b);
  EXPECT_EQ(o.b->report, make_endpoint(236, 6, 7, 15, 6659));
  EXPECT_FALSE(o.serial_looks_halo());
  // 150 bytes: single-range radar, no B channel.
  ASSERT_FALSE(decode_beacon(std::span(d).first(150), o));
  EXPECT_FALSE(o.b);
  EXPECT_EQ(decode_beacon(std::span(d).first(113), o), Reject::kShortDatagram);
  d[1] = 0xB1;
  EXPECT_EQ(decode_beacon(d, o), Reject::kBeaconMarker);
}

TEST(radar_protocol, CommandBytes) {
  auto on = cmd_transmit(true);
  ASSERT_EQ(on.size(), 2u);
  EXPECT_EQ(on[0], (Datagram{0x00, 0xC1, 0x01}));
  EXPECT_EQ(on[1], (Datagram{0x01, 0xC1, 0x01}));
  EXPECT_EQ(cmd_transmit(false)[1], (Datagram{0x01, 0xC1, 0x00}));
  EXPECT_EQ(cmd_keep_alive(0).size(), 5u);
  EXPECT_EQ(cmd_keep_alive(0)[4], (Datagram{0x0A, 0xC2}));
  EXPECT_EQ(cmd_keep_alive(1), (std::vector<Datagram>{{0xA0, 0xC1}}));
  EXPECT_EQ(cmd_range(1852.0), (Datagram{0x03, 0xC1, 0x58, 0x48, 0x00, 0x00}));  // 18520 dm
  EXPECT_EQ(cmd_range(1e9)[2], uint8_t(727040 & 0xFF));                          // clamped
  EXPECT_EQ(cmd_gain(false, 50), (Datagram{0x06, 0xC1, 0, 0, 0, 0, 0, 0, 0, 0, 130}));
  EXPECT_EQ(cmd_gain(true, 100)[10], 255);
  EXPECT_EQ(cmd_sea(true, 0), (Datagram{0x06, 0xC1, 2, 0, 0, 0, 1, 0, 0, 0, 2}));
  EXPECT_EQ(cmd_rain(10)[2], 4);
  EXPECT_EQ(cmd_interference_rejection(7), (Datagram{0x08, 0xC1, 3}));
  EXPECT_EQ(cmd_beacon_query(), (Datagram{0x01, 0xB1}));

  auto c = decode_command(cmd_range(5000));
  EXPECT_EQ(c.kind, Command::Kind::kRange);
  EXPECT_EQ(c.value, 50000u);
  c = decode_command(cmd_gain(true, 30));
  EXPECT_EQ(c.kind, Command::Kind::kGain);
  EXPECT_TRUE(c.automatic);
  c = decode_command(cmd_transmit(true)[1]);
  EXPECT_EQ(c.kind, Command::Kind::kTransmit);
  EXPECT_TRUE(c.on);
  EXPECT_EQ(decode_command(Datagram{0x03, 0xC1, 0}).kind, Command::Kind::kUnknown);
}
