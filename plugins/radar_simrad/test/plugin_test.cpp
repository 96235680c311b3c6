// The shipped plugin module driven through the C ABI: replay, simulator -> extractor, plot
// model, and the driver receiving real UDP multicast on the loopback interface.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <thread>

#include "fake_host.hpp"
#include "pelorus/radar_simrad/halo.hpp"
#include "pelorus/radar_simrad/navico.hpp"

using radar_test::FakeHost;
namespace rs = pelorus::radar_simrad;

namespace {
std::string data(const std::string& f) {
  return std::string(PELORUS_DATA_DIR) + "/" + f;
}

size_t count_port(const FakeHost& h, uint32_t port) {
  size_t n = 0;
  for (auto& p : h.published) n += p.port == port;
  return n;
}
}  // namespace

TEST(radar_plugin, ReplayPublishesEverySpokeAndStopsAtEnd) {
  FakeHost h("org.pelorus.radar_simrad.pcap_replay");
  h.set("file", data("radar_pi/br24-standby-transmit.pcap.gz"));
  h.set("speed", 1000.0);
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();
  for (int64_t t = 0; t < 200 && !h.stop_requested; ++t) ASSERT_EQ(h.step(t * 1'000'000), PEL_OK);
  EXPECT_TRUE(h.stop_requested);
  size_t spokes = 0;
  for (auto& p : h.published) {
    if (p.port != 0) continue;
    auto* m = reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data());
    EXPECT_EQ(m->radar_type, 1u);  // BR24 (from the 03C4 report type code 0x0F)
    spokes += m->spokes.count;
  }
  EXPECT_EQ(spokes, 8480u);
  EXPECT_GT(count_port(h, 1), 0u);  // status from the recorded reports
}

TEST(radar_plugin, ReplayPlaysHaloCaptureWithDopplerFlags) {
  FakeHost h("org.pelorus.radar_simrad.pcap_replay");
  h.set("file", data("navico-halo-pcap/halo_and_0183.pcap"));
  h.set("speed", 1000.0);
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();
  for (int64_t t = 0; t < 200 && !h.stop_requested; ++t) ASSERT_EQ(h.step(t * 1'000'000), PEL_OK);
  EXPECT_TRUE(h.stop_requested);
  size_t spokes = 0, doppler_spokes = 0, messages = 0;
  for (auto& p : h.published) {
    if (p.port != 0) continue;
    auto* m = reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data());
    EXPECT_EQ(m->radar_type, 4u);  // HALO (beacon serial, 03C4 type 0x00, 06C4 "Halo")
    EXPECT_EQ(m->sample_bits, 4u);
    ++messages;
    spokes += m->spokes.count;
    auto* s = static_cast<const pel_radar_spoke_t*>(m->spokes.data);
    for (uint32_t i = 0; i < m->spokes.count; ++i) {
      if (!(s[i].flags & rs::kSpokeFlagDoppler)) continue;
      ++doppler_spokes;
      EXPECT_EQ(rs::speed_from_flags(s[i].flags), 207u);  // 08C4/22: threshold 207 cm/s
      EXPECT_FALSE(s[i].flags & rs::kSpokeFlagDopplerApproachingOnly);
    }
  }
  EXPECT_EQ(messages, 204u);
  EXPECT_EQ(spokes, 6528u);
  // The capture's first 08C4 report (Doppler on) precedes its first spoke frame.
  EXPECT_EQ(doppler_spokes, spokes);
  EXPECT_GT(count_port(h, 1), 0u);
}

namespace {
// A classic pcap (Ethernet) of UDP datagrams, one unfragmented IPv4 packet each, 10 ms apart.
std::string write_pcap(const std::string& name,
                       const std::vector<std::pair<rs::Endpoint, std::vector<uint8_t>>>& dgs) {
  std::vector<uint8_t> f;
  auto p32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) f.push_back(uint8_t(v >> (8 * i)));
  };
  auto p16 = [&](uint16_t v) { f.push_back(uint8_t(v)), f.push_back(uint8_t(v >> 8)); };
  p32(0xa1b2c3d4), p16(2), p16(4), p32(0), p32(0), p32(262144), p32(1);
  uint32_t k = 0;
  for (auto& [ep, pay] : dgs) {
    std::vector<uint8_t> pkt(14, 0);
    pkt[12] = 0x08;
    const uint16_t tot = uint16_t(20 + 8 + pay.size());
    const uint8_t ip[20] = {0x45,
                            0,
                            uint8_t(tot >> 8),
                            uint8_t(tot),
                            0,
                            0,
                            0x40,
                            0,
                            1,
                            17,
                            0,
                            0,
                            10,
                            56,
                            0,
                            24,
                            uint8_t(ep.ip >> 24),
                            uint8_t(ep.ip >> 16),
                            uint8_t(ep.ip >> 8),
                            uint8_t(ep.ip)};
    pkt.insert(pkt.end(), ip, ip + 20);
    const uint16_t ul = uint16_t(8 + pay.size());
    const uint8_t udp[8] = {
        0x1A, 0x2B, uint8_t(ep.port >> 8), uint8_t(ep.port), uint8_t(ul >> 8), uint8_t(ul), 0, 0};
    pkt.insert(pkt.end(), udp, udp + 8);
    pkt.insert(pkt.end(), pay.begin(), pay.end());
    p32(1000 + k / 100), p32((k % 100) * 10000), p32(uint32_t(pkt.size())),
        p32(uint32_t(pkt.size()));
    f.insert(f.end(), pkt.begin(), pkt.end());
    ++k;
  }
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(f.data()), long(f.size()));
  return path;
}
}  // namespace

TEST(radar_plugin, ReplaySplitsDualRangeIntoTwoStreams) {
  // A dual-range 4G: channel A at 1852 m, channel B at 11112 m, 1.5 revolutions each, frames
  // interleaved as on the wire.
  std::vector<uint8_t> samples(1024, 3);
  std::vector<std::pair<rs::Endpoint, std::vector<uint8_t>>> dgs;
  for (uint32_t f = 0; f < 96; ++f) {
    for (int ch = 0; ch < 2; ++ch) {
      std::vector<rs::SpokeIn> in(32);
      for (uint32_t i = 0; i < 32; ++i) {
        in[i].angle_raw = uint16_t((2 * (f * 32 + i)) % 4096);
        in[i].range_m = ch == 0 ? 1852.0 : 11112.0;
        in[i].samples = samples.data();
      }
      std::vector<uint8_t> d;
      rs::encode_spoke_frame(in, rs::HeaderVariant::kGen3Plus, d);
      dgs.emplace_back(
          rs::default_addresses(rs::RadarType::k4G, ch == 0 ? rs::Channel::kA : rs::Channel::kB)
              .data,
          d);
    }
  }
  const std::string file = write_pcap("dual_range.pcap", dgs);
  FakeHost h("org.pelorus.radar_simrad.pcap_replay");
  h.set("file", file);
  h.set("speed", 1000.0);
  h.set("channel", "split");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();
  for (int64_t t = 0; t < 400 && !h.stop_requested; ++t) ASSERT_EQ(h.step(t * 1'000'000), PEL_OK);
  size_t spokes[3] = {0, 0, 0};
  uint32_t last_rev[3] = {0, 0, 0};
  for (auto& p : h.published) {
    if (p.port != 0 && p.port != 2) continue;
    auto* m = reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data());
    auto* s = reinterpret_cast<const pel_radar_spoke_t*>(p.spans[0].data());
    spokes[p.port] += m->spokes.count;
    last_rev[p.port] = m->revolution;
    for (uint32_t i = 0; i < m->spokes.count; ++i)
      ASSERT_DOUBLE_EQ(s[i].range_m, p.port == 0 ? 1852.0 : 11112.0);
  }
  EXPECT_EQ(spokes[0], 96u * 32u);
  EXPECT_EQ(spokes[2], 96u * 32u);
  // Each stream counts its own revolutions (one wrap each), not the interleaved sum.
  EXPECT_EQ(last_rev[0], 1u);
  EXPECT_EQ(last_rev[2], 1u);
  FakeHost bad("org.pelorus.radar_simrad.pcap_replay");
  bad.set("file", file);
  bad.set("channel", "C");
  EXPECT_EQ(bad.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(bad.last_error().find("split"), std::string::npos) << bad.last_error();
}

TEST(radar_plugin, ReplayOfAHaloCaptureWithoutBeaconNeedsItsGroups) {
  // HALO frames and reports on the bundled capture's groups, but no beacon.
  std::vector<uint8_t> samples(1024, 15);
  std::vector<std::pair<rs::Endpoint, std::vector<uint8_t>>> dgs;
  dgs.emplace_back(rs::make_endpoint(236, 6, 9, 51, 7061), rs::encode_model_report(0x00));
  dgs.emplace_back(rs::make_endpoint(236, 6, 9, 51, 7061),
                   rs::encode_halo_advanced_report(rs::DopplerMode::kBoth, 207, 0));
  for (uint32_t f = 0; f < 8; ++f) {
    std::vector<rs::SpokeIn> in(32);
    for (uint32_t i = 0; i < 32; ++i) {
      in[i].angle_raw = uint16_t(2 * (f * 32 + i) + 1);
      in[i].range_m = 25465;
      in[i].samples = samples.data();
    }
    std::vector<uint8_t> d;
    rs::encode_halo_spoke_frame(in, 4, uint16_t(f), d);
    dgs.emplace_back(rs::make_endpoint(236, 6, 9, 51, 7059), d);
  }
  const std::string file = write_pcap("halo_no_beacon.pcap", dgs);
  FakeHost a("org.pelorus.radar_simrad.pcap_replay");
  a.set("file", file);
  EXPECT_EQ(a.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(a.last_error().find("236.6.9.51:7059"), std::string::npos) << a.last_error();
  EXPECT_NE(a.last_error().find("data_group_a"), std::string::npos) << a.last_error();
  FakeHost h("org.pelorus.radar_simrad.pcap_replay");
  h.set("file", file);
  h.set("speed", 1000.0);
  h.set("data_group_a", "236.6.9.51:7059");
  h.set("report_group_a", "236.6.9.51:7061");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK);
  for (int64_t t = 0; t < 100 && !h.stop_requested; ++t) ASSERT_EQ(h.step(t * 1'000'000), PEL_OK);
  size_t spokes = 0, flagged = 0;
  for (auto& p : h.published) {
    if (p.port != 0) continue;
    auto* m = reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data());
    auto* s = reinterpret_cast<const pel_radar_spoke_t*>(p.spans[0].data());
    EXPECT_EQ(m->radar_type, 4u);  // the 03C4 type 0x00 on the given report group
    for (uint32_t i = 0; i < m->spokes.count; ++i)
      flagged += (s[i].flags & rs::kSpokeFlagDoppler) != 0;
    spokes += m->spokes.count;
  }
  EXPECT_EQ(spokes, 256u);
  EXPECT_EQ(flagged, 256u);
  FakeHost bad("org.pelorus.radar_simrad.pcap_replay");
  bad.set("file", file);
  bad.set("data_group_b", "236.6.9");
  EXPECT_EQ(bad.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(bad.last_error().find("data_group_b"), std::string::npos) << bad.last_error();
}

TEST(radar_plugin, BadParametersAreConfigErrors) {
  FakeHost a("org.pelorus.radar_simrad.driver");
  a.set("channel", "C");
  EXPECT_EQ(a.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(a.last_error().find("channel"), std::string::npos);
  FakeHost b("org.pelorus.radar_simrad.simulator");
  b.set("land", "[[[0, 0], [1, 1]]]");
  EXPECT_EQ(b.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(b.last_error().find("fewer than 3"), std::string::npos) << b.last_error();
  FakeHost c("org.pelorus.radar_simrad.driver");
  c.set("data_group", "236.6.7.8");
  EXPECT_EQ(c.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(c.last_error().find("data_group"), std::string::npos);
}

// ---- real UDP multicast on the loopback interface -------------------------------------------

namespace {

struct Sock {
  int fd = -1;
  ~Sock() {
    if (fd >= 0) close(fd);
  }
};

// A receiving socket joined to `group` on 127.0.0.1 (non-blocking).
bool open_rx(Sock& s, const char* group, uint16_t port) {
  s.fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  const int one = 1;
  setsockopt(s.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(s.fd, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  inet_pton(AF_INET, group, &a.sin_addr);
  if (bind(s.fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return false;
  ip_mreq mr{};
  inet_pton(AF_INET, group, &mr.imr_multiaddr);
  inet_pton(AF_INET, "127.0.0.1", &mr.imr_interface);
  return setsockopt(s.fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mr, sizeof mr) == 0;
}

bool open_tx(Sock& s) {
  s.fd = socket(AF_INET, SOCK_DGRAM, 0);
  in_addr lo{};
  inet_pton(AF_INET, "127.0.0.1", &lo);
  const unsigned char loop = 1;
  return setsockopt(s.fd, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo) == 0 &&
         setsockopt(s.fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) == 0;
}

bool send_to(Sock& s, const char* group, uint16_t port, const std::vector<uint8_t>& d) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  inet_pton(AF_INET, group, &a.sin_addr);
  return sendto(s.fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a) ==
         ssize_t(d.size());
}

// Can a 17160-byte datagram go round the loopback interface through a multicast group?
bool multicast_on_lo_works() {
  Sock rx, tx;
  if (!open_rx(rx, "236.6.7.8", 16600) || !open_tx(tx)) return false;
  std::vector<uint8_t> probe(17160, 0x5A);
  if (!send_to(tx, "236.6.7.8", 16600, probe)) return false;
  std::vector<uint8_t> buf(65536);
  for (int i = 0; i < 200; ++i) {
    if (recv(rx.fd, buf.data(), buf.size(), 0) == ssize_t(probe.size())) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

class radar_loopback : public ::testing::Test {
 protected:
  void SetUp() override {
    if (multicast_on_lo_works()) return;
    // As root, a route for 224/4 via lo is the usual fix in containers; remove it afterwards.
    if (geteuid() == 0 && std::system("ip route add 224.0.0.0/4 dev lo 2>/dev/null") == 0) {
      added_route_ = true;
      if (multicast_on_lo_works()) return;
    }
    GTEST_SKIP() << "UDP multicast on the loopback interface does not work in this sandbox "
                    "(tried IP_MULTICAST_IF=127.0.0.1"
                 << (geteuid() == 0 ? " and a 224.0.0.0/4 route via lo" : "") << ")";
  }
  void TearDown() override {
    if (added_route_) [[maybe_unused]]
      int rc = std::system("ip route del 224.0.0.0/4 dev lo 2>/dev/null");
  }
  bool added_route_ = false;
};

std::vector<uint8_t> frame_bytes(uint32_t first_index, double range_m) {
  static std::vector<uint8_t> samples(32 * 1024);
  std::vector<rs::SpokeIn> in(32);
  for (uint32_t i = 0; i < 32; ++i) {
    for (uint32_t k = 0; k < 1024; ++k) samples[i * 1024 + k] = uint8_t((first_index + i + k) % 16);
    in[i].angle_raw = uint16_t(2 * (first_index + i));
    in[i].heading_raw = 0x4000 | 512;
    in[i].range_m = range_m;
    in[i].samples = samples.data() + i * 1024;
  }
  std::vector<uint8_t> out;
  rs::encode_spoke_frame(in, rs::HeaderVariant::kGen3Plus, out);
  return out;
}

}  // namespace

TEST_F(radar_loopback, DriverReceivesSpokesReportsAndSendsCommands) {
  Sock cmd_rx, tx;
  ASSERT_TRUE(open_rx(cmd_rx, "236.6.7.10", 16680));
  ASSERT_TRUE(open_tx(tx));
  FakeHost h("org.pelorus.radar_simrad.driver");
  h.set("interface", "lo");
  h.set("data_group", "236.6.7.8:16678");
  h.set("report_group", "236.6.7.9:16679");
  h.set("command_group", "236.6.7.10:16680");
  h.set("transmit", "true");
  h.set("range_m", 1852.0);
  h.set("gain", -1.0);
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();

  ASSERT_TRUE(send_to(tx, "236.6.7.9", 16679, rs::encode_status_report(rs::PowerState::kTransmit)));
  ASSERT_TRUE(
      send_to(tx, "236.6.7.9", 16679, rs::encode_settings_report(18520, true, 100, 1, 50, 0, 2)));
  std::vector<uint8_t> bad(100, 0x01);  // short spoke datagram: rejected, counted
  ASSERT_TRUE(send_to(tx, "236.6.7.8", 16678, bad));
  size_t received = 0;
  int64_t t = 0;
  // One revolution and a bit, a few frames per step so the socket buffer never overflows.
  for (uint32_t f = 0; f < 66; ++f) {
    ASSERT_TRUE(send_to(tx, "236.6.7.8", 16678, frame_bytes((f * 32) % 2048, 1852.0)));
    if (f % 2 == 1) {
      ASSERT_EQ(h.step(t += 20'000'000), PEL_OK) << h.last_error();
    }
  }
  for (int i = 0; i < 200; ++i) {
    received = 0;
    for (auto& p : h.published)
      if (p.port == 0)
        received += reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data())->spokes.count;
    if (received >= 66 * 32) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(h.step(t += 20'000'000), PEL_OK);
  }
  ASSERT_EQ(received, 66u * 32u);
  // Content of the first message survives the wire: angles, bearing, samples (x17).
  const auto& first =
      *std::find_if(h.published.begin(), h.published.end(), [](auto& p) { return p.port == 0; });
  auto* sp = reinterpret_cast<const pel_radar_spoke_t*>(first.spans[0].data());
  EXPECT_EQ(sp[5].angle_index, 5u);
  EXPECT_TRUE(sp[5].flags & PEL_SPOKE_HEADING_VALID);
  EXPECT_EQ(sp[5].bearing_rad, ((10 + 512) / 2) * 2 * std::numbers::pi / 2048);
  EXPECT_DOUBLE_EQ(sp[5].range_m, 1852.0);
  EXPECT_EQ(first.spans[1][sp[5].sample_offset + 7], uint8_t(((5 + 7) % 16) * 17));
  // Revolution counter advanced at the wrap.
  auto* last = reinterpret_cast<const pel_radar_spokes_t*>(
      std::find_if(h.published.rbegin(), h.published.rend(), [](auto& p) {
        return p.port == 0;
      })->bytes.data());
  EXPECT_EQ(last->revolution, 1u);

  // Status: from the reports, with the rejected datagram counted.
  ASSERT_EQ(h.step(t += 2'000'000'000), PEL_OK);
  const pel_radar_status_t* st = nullptr;
  for (auto& p : h.published)
    if (p.port == 1) st = reinterpret_cast<const pel_radar_status_t*>(p.bytes.data());
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->power_state, 3u);
  EXPECT_DOUBLE_EQ(st->range_m, 1852.0);
  EXPECT_EQ(st->gain, -1);
  EXPECT_EQ(st->datagrams_rejected, 1u);

  // Commands the driver sent on activate and as keep-alive.
  std::vector<rs::Command> cmds;
  std::vector<uint8_t> buf(2048);
  ssize_t n;
  while ((n = recv(cmd_rx.fd, buf.data(), buf.size(), 0)) > 0)
    cmds.push_back(rs::decode_command(std::span(buf.data(), size_t(n))));
  auto has = [&](rs::Command::Kind k) {
    return std::any_of(cmds.begin(), cmds.end(), [&](auto& c) { return c.kind == k; });
  };
  EXPECT_TRUE(has(rs::Command::Kind::kTransmitPrepare));
  EXPECT_TRUE(has(rs::Command::Kind::kTransmit));
  EXPECT_TRUE(has(rs::Command::Kind::kKeepAlive));
  EXPECT_TRUE(has(rs::Command::Kind::kGain));
  ASSERT_TRUE(has(rs::Command::Kind::kRange));
  for (auto& c : cmds)
    if (c.kind == rs::Command::Kind::kRange) {
      EXPECT_EQ(c.value, 18520u);
    }
  ASSERT_EQ(h.deactivate(), PEL_OK);
}

TEST_F(radar_loopback, HaloDriverSendsHaloControlsAndFlagsDopplerSpokes) {
  Sock cmd_rx, tx;
  ASSERT_TRUE(open_rx(cmd_rx, "236.6.9.52", 17060));
  ASSERT_TRUE(open_tx(tx));
  FakeHost h("org.pelorus.radar_simrad.driver");
  h.set("interface", "lo");
  h.set("radar_type", "HALO");
  h.set("data_group", "236.6.9.51:17059");
  h.set("report_group", "236.6.9.51:17061");
  h.set("command_group", "236.6.9.52:17060");
  h.set("sea", 40.0);
  h.set("halo_mode", "offshore");
  h.set("doppler", "approaching");
  h.set("doppler_speed_mps", 2.5);
  h.set("scan_speed", 1.0);
  h.set("no_transmit_sectors", "120:150");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();
  // The radar's side: it is a HALO with Doppler "approaching" at 2.5 m/s, then one frame.
  ASSERT_TRUE(send_to(tx, "236.6.9.51", 17061, rs::encode_model_report(0x00)));
  ASSERT_TRUE(send_to(tx, "236.6.9.51", 17061,
                      rs::encode_halo_advanced_report(rs::DopplerMode::kApproaching, 250, 1)));
  int64_t t = 0;
  for (int i = 0; i < 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_EQ(h.step(t += 20'000'000), PEL_OK);
  }
  std::vector<uint8_t> samples(32 * 1024, 15);
  std::vector<rs::SpokeIn> in(32);
  for (uint32_t i = 0; i < 32; ++i) {
    in[i].angle_raw = uint16_t(2 * i + 1);
    in[i].heading_raw = 0x4D28;
    in[i].range_m = 25465;
    in[i].samples = samples.data() + i * 1024;
  }
  std::vector<uint8_t> frame;
  rs::encode_halo_spoke_frame(in, 4, 100, frame);
  ASSERT_TRUE(send_to(tx, "236.6.9.51", 17059, frame));
  const pel_radar_spokes_t* m = nullptr;
  const pel_radar_spoke_t* sp = nullptr;
  for (int i = 0; i < 200 && !m; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(h.step(t += 20'000'000), PEL_OK);
    for (auto& p : h.published)
      if (p.port == 0) {
        m = reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data());
        sp = reinterpret_cast<const pel_radar_spoke_t*>(p.spans[0].data());
      }
  }
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->radar_type, 4u);
  EXPECT_DOUBLE_EQ(sp[0].range_m, 25465.0);
  EXPECT_TRUE(sp[0].flags & rs::kSpokeFlagDoppler);
  EXPECT_TRUE(sp[0].flags & rs::kSpokeFlagDopplerApproachingOnly);
  EXPECT_EQ(rs::speed_from_flags(sp[0].flags), 250u);

  std::vector<std::vector<uint8_t>> sent;
  std::vector<uint8_t> buf(2048);
  ssize_t n;
  while ((n = recv(cmd_rx.fd, buf.data(), buf.size(), 0)) > 0)
    sent.emplace_back(buf.begin(), buf.begin() + n);
  auto has = [&](const std::vector<uint8_t>& d) {
    return std::find(sent.begin(), sent.end(), d) != sent.end();
  };
  EXPECT_TRUE(has(rs::cmd_halo_mode(rs::HaloMode::kOffshore)));
  EXPECT_TRUE(has(rs::cmd_doppler(rs::DopplerMode::kApproaching)));
  EXPECT_TRUE(has(rs::cmd_doppler_speed(2.5)));
  EXPECT_TRUE(has(rs::cmd_scan_speed(1)));
  for (auto& d : rs::cmd_no_transmit_sector(0, true, 120, 150)) EXPECT_TRUE(has(d));
  for (uint8_t s = 1; s < 4; ++s) EXPECT_TRUE(has(rs::cmd_no_transmit_sector(s, false, 0, 0)[0]));
  for (auto& d : rs::cmd_halo_sea(false, 40)) EXPECT_TRUE(has(d));  // not the 4G's 06 C1 02
  EXPECT_FALSE(has(rs::cmd_sea(false, 40)));
  ASSERT_EQ(h.deactivate(), PEL_OK);
}

TEST_F(radar_loopback, HaloDriverFeedsTheRadarHeadingAndNavigation) {
  Sock rx;
  ASSERT_TRUE(open_rx(rx, "239.238.55.73", 7527));
  FakeHost h("org.pelorus.radar_simrad.driver");
  h.set("interface", "lo");
  h.set("radar_type", "HALO");
  h.set("data_group", "236.6.9.51:17159");
  h.set("report_group", "236.6.9.51:17161");
  h.set("command_group", "236.6.9.52:17160");
  h.set("keep_alive", "false");
  h.set("send_halo_nav", "true");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();
  pel_nav_state_t nav{};
  nav.header.struct_size = sizeof nav;
  nav.valid = PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
  nav.heading_rad = 296.0 * std::numbers::pi / 180;
  nav.course_rad = 301.0 * std::numbers::pi / 180;
  nav.speed_mps = 0.56;
  ASSERT_EQ(h.input(0, &nav), PEL_OK);
  for (int64_t k = 1; k <= 100; ++k) ASSERT_EQ(h.step(k * 10'000'000), PEL_OK);  // 1 s
  size_t heading = 0, navigation = 0;
  std::vector<uint8_t> buf(2048);
  for (int i = 0; i < 50; ++i) {
    ssize_t n;
    while ((n = recv(rx.fd, buf.data(), buf.size(), 0)) > 0) {
      rs::HaloNavPacket p;
      if (rs::decode_halo_info(std::span(buf.data(), size_t(n)), p)) continue;
      if (p.kind == rs::HaloNavPacket::Kind::kHeading && std::abs(p.heading_deg() - 296.0) < 0.05)
        ++heading;
      if (p.kind == rs::HaloNavPacket::Kind::kNavigation && std::abs(p.cog_deg() - 301.0) < 0.01 &&
          std::abs(p.sog_mps() - 0.56) < 1e-9)
        ++navigation;
    }
    if (heading >= 10 && navigation >= 4) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(heading, 10u);    // every 100 ms of graph time
  EXPECT_GE(navigation, 4u);  // every 250 ms
  FakeHost bad("org.pelorus.radar_simrad.driver");
  bad.set("send_halo_nav", "true");
  EXPECT_EQ(bad.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(bad.last_error().find("HALO only"), std::string::npos) << bad.last_error();
}

namespace {

// A simulator sending over UDP on 127.0.0.1 and a driver listening to the same groups.
struct WireRig {
  FakeHost sim{"org.pelorus.radar_simrad.simulator"};
  FakeHost drv{"org.pelorus.radar_simrad.driver"};
  WireRig(const std::string& radar_type, const std::string& data, const std::string& report,
          const std::string& command) {
    sim.set("radar_type", radar_type);
    sim.set("send_udp", "true");
    sim.set("publish", "false");
    sim.set("udp_interface", "127.0.0.1");
    sim.set("udp_data_group", data);
    sim.set("udp_report_group", report);
    sim.set("range_m", 5655.0);
    drv.set("interface", "127.0.0.1");
    drv.set("radar_type", radar_type);
    drv.set("data_group", data);
    drv.set("report_group", report);
    drv.set("command_group", command);
  }
  // Configures and activates both, gives the simulator one vessel `v` (own ship at the origin),
  // runs both for 3 s of graph time at 100 Hz, then lets the driver drain its sockets.
  void run(const pel_vessel_truth_t& v) {
    ASSERT_EQ(sim.create_and_configure(), PEL_OK) << sim.last_error();
    ASSERT_EQ(drv.create_and_configure(), PEL_OK) << drv.last_error();
    ASSERT_EQ(sim.activate(), PEL_OK);
    ASSERT_EQ(drv.activate(), PEL_OK) << drv.last_error();
    pel_nav_state_t nav{};
    nav.header.struct_size = sizeof nav;
    nav.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING;
    pel_ground_truth_t gt{};
    gt.header.struct_size = sizeof gt;
    gt.vessels = {&v, 1, sizeof v};
    ASSERT_EQ(sim.input(0, &nav), PEL_OK);
    ASSERT_EQ(sim.input(1, &gt), PEL_OK);
    for (int64_t k = 1; k <= 300; ++k) {
      ASSERT_EQ(sim.step(k * 10'000'000), PEL_OK) << sim.last_error();
      ASSERT_EQ(drv.step(k * 10'000'000), PEL_OK) << drv.last_error();
    }
    for (int i = 0; i < 100; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      ASSERT_EQ(drv.step(3'000'000'000 + i), PEL_OK);
    }
  }
};

pel_vessel_truth_t vessel_at(double north_m, double east_m) {
  pel_vessel_truth_t v{};
  v.id = 1;
  v.north_m = north_m;
  v.east_m = east_m;
  v.length_m = 20;
  v.width_m = 6;
  return v;
}

}  // namespace

TEST_F(radar_loopback, HaloSimulatorSendsToHaloDriverOverTheWire) {
  WireRig rig("HALO", "236.6.9.51:16859", "236.6.9.51:16861", "236.6.9.52:16860");
  pel_vessel_truth_t v = vessel_at(2000, 0);
  v.v_north_mps = -5;  // approaching
  rig.run(v);
  if (HasFatalFailure()) return;
  FakeHost& drv = rig.drv;
  size_t spokes = 0, flagged = 0, marked = 0;
  bool seen_flag = false, lost_flag = false;
  for (auto& p : drv.published) {
    if (p.port != 0) continue;
    auto* m = reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data());
    auto* sp = reinterpret_cast<const pel_radar_spoke_t*>(p.spans[0].data());
    EXPECT_EQ(m->radar_type, 4u);  // from the simulator's 03C4 (type 0x00) / 06C4 "Halo"
    for (uint32_t i = 0; i < m->spokes.count; ++i) {
      ++spokes;
      ASSERT_DOUBLE_EQ(sp[i].range_m, 5655.0);
      if (sp[i].flags & rs::kSpokeFlagDoppler) {
        ++flagged, seen_flag = true;
        EXPECT_EQ(rs::speed_from_flags(sp[i].flags), 50u);
        for (uint32_t k = 0; k < sp[i].sample_count; ++k)
          marked += p.spans[1][sp[i].sample_offset + k] == 255;
      } else if (seen_flag) {
        lost_flag = true;
      }
    }
  }
  EXPECT_EQ(spokes, 2176u);
  // Doppler is on from the simulator's first 08C4 report on, and stays on.
  EXPECT_GT(flagged, 0u);
  EXPECT_FALSE(lost_flag);
  EXPECT_GT(marked, 0u);  // the approaching vessel's cells
}

TEST_F(radar_loopback, SimulatorSendsToDriverOverTheWire) {
  WireRig rig("4G", "236.6.7.8:16778", "236.6.7.9:16779", "236.6.7.10:16780");
  rig.run(vessel_at(2000, 1000));
  if (HasFatalFailure()) return;
  FakeHost& drv = rig.drv;
  size_t spokes = 0;
  const pel_radar_status_t* st = nullptr;
  for (auto& p : drv.published) {
    if (p.port == 0)
      spokes += reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data())->spokes.count;
    if (p.port == 1) st = reinterpret_cast<const pel_radar_status_t*>(p.bytes.data());
  }
  // 3 s at 2.8 s/rev = 2194 spokes due; whole 32-spoke frames only.
  EXPECT_EQ(spokes, 2176u);
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->power_state, 3u);  // the simulator's 01C4 report
  EXPECT_DOUBLE_EQ(st->range_m, 5655.0);
}

// ---- simulator -> extractor, plot model ------------------------------------------------------

namespace {
struct World {
  pel_nav_state_t nav{};
  pel_vessel_truth_t v[2]{};
  pel_ground_truth_t gt{};
  World(double t_n, double t_e) {
    nav.header.struct_size = sizeof nav;
    nav.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
    nav.heading_rad = 0.5;
    nav.course_rad = 0.5;
    nav.speed_mps = 3;
    v[0].id = 0;
    v[0].flags = PEL_VESSEL_OWN_SHIP;
    v[1].id = 7;
    v[1].north_m = t_n;
    v[1].east_m = t_e;
    v[1].length_m = 30;
    v[1].width_m = 8;
    gt.header.struct_size = sizeof gt;
    gt.vessels = {v, 2, sizeof(pel_vessel_truth_t)};
  }
  void at(int64_t t) {
    nav.header.stamp_ns = gt.header.stamp_ns = t;
    const double s = t * 1e-9;
    nav.north_m = 3 * std::cos(0.5) * s;
    nav.east_m = 3 * std::sin(0.5) * s;
  }
};
}  // namespace

TEST(radar_plugin, SimulatorToExtractorNodesFindTheTarget) {
  FakeHost sim("org.pelorus.radar_simrad.simulator");
  sim.set("range_m", 10752.0);
  sim.set("sea_state", 1.0);
  sim.set("p_d", 1.0);
  FakeHost ex("org.pelorus.radar_simrad.plot_extractor");
  ASSERT_EQ(sim.create_and_configure(), PEL_OK) << sim.last_error();
  ASSERT_EQ(ex.create_and_configure(), PEL_OK) << ex.last_error();
  ASSERT_EQ(sim.activate(), PEL_OK);
  ASSERT_EQ(ex.activate(), PEL_OK);
  World w(-3000, 4000);
  size_t consumed = 0;
  for (int64_t k = 0; k <= 60; ++k) {  // 6 s at 10 Hz: two revolutions complete
    const int64_t t = k * 100'000'000;
    w.at(t);
    ASSERT_EQ(sim.input(0, &w.nav), PEL_OK);
    ASSERT_EQ(sim.input(1, &w.gt), PEL_OK);
    ASSERT_EQ(ex.input(1, &w.nav), PEL_OK);
    ASSERT_EQ(sim.step(t), PEL_OK) << sim.last_error();
    for (; consumed < sim.published.size(); ++consumed) {
      auto& p = sim.published[consumed];
      pel_radar_spokes_t m;
      std::memcpy(&m, p.bytes.data(), sizeof m);
      m.spokes.data = p.spans[0].data();
      m.samples.data = p.spans[1].data();
      ASSERT_EQ(ex.input(0, &m), PEL_OK) << ex.last_error();
      ASSERT_EQ(ex.step(t), PEL_OK) << ex.last_error();
    }
  }
  ASSERT_EQ(count_port(ex, 0), 2u);
  for (auto& p : ex.published) {
    auto* m = reinterpret_cast<const pel_radar_plots_t*>(p.bytes.data());
    EXPECT_NEAR(m->scan_period_s, 2.8, 1e-12);
    auto* plots = reinterpret_cast<const pel_radar_plot_t*>(p.spans[0].data());
    bool found = false;
    for (uint32_t i = 0; i < m->plots.count; ++i) {
      const double d = std::hypot(plots[i].north_m + 3000, plots[i].east_m - 4000);
      // 2 sigma in range plus 2 sigma_theta across at 5 km.
      if (d < 2 * std::hypot(20.0, 5000 * 2.3 * std::numbers::pi / 180)) {
        found = true;
        EXPECT_GT(plots[i].cov_ne[0], 0);
        EXPECT_GT(plots[i].cov_ne[3], 0);
        EXPECT_EQ(plots[i].cov_ne[1], plots[i].cov_ne[2]);
      }
    }
    EXPECT_TRUE(found);
  }
}

TEST(radar_plugin, HaloSimulatorGuardZoneAlarmAndExclusion) {
  FakeHost sim("org.pelorus.radar_simrad.simulator");
  sim.set("radar_type", "HALO");
  sim.set("doppler", "both");
  sim.set("range_m", 10752.0);
  sim.set("sea_state", 1.0);
  sim.set("p_d", 1.0);
  // Guard: the sector around the target (5 km, 98 deg relative to the bow); exclusion: the same.
  const std::string sector = "{name: g, range_m: [4000, 6000], bearing_deg: [80, 120]";
  FakeHost guard("org.pelorus.radar_simrad.plot_extractor");
  guard.set("guard_zones", "[" + sector + ", acquire: true}]");
  FakeHost excl("org.pelorus.radar_simrad.plot_extractor");
  excl.set("exclusion_zones", "[" + sector + "}]");
  for (FakeHost* h : {&sim, &guard, &excl}) {
    ASSERT_EQ(h->create_and_configure(), PEL_OK) << h->last_error();
    ASSERT_EQ(h->activate(), PEL_OK);
  }
  World w(-3000, 4000);
  w.v[1].v_north_mps = 3, w.v[1].v_east_mps = -4;  // 5 m/s straight at the own ship
  size_t consumed = 0;
  for (int64_t k = 0; k <= 60; ++k) {
    const int64_t t = k * 100'000'000;
    w.at(t);
    ASSERT_EQ(sim.input(0, &w.nav), PEL_OK);
    ASSERT_EQ(sim.input(1, &w.gt), PEL_OK);
    ASSERT_EQ(guard.input(1, &w.nav), PEL_OK);
    ASSERT_EQ(excl.input(1, &w.nav), PEL_OK);
    ASSERT_EQ(sim.step(t), PEL_OK) << sim.last_error();
    for (; consumed < sim.published.size(); ++consumed) {
      auto& p = sim.published[consumed];
      pel_radar_spokes_t m;
      std::memcpy(&m, p.bytes.data(), sizeof m);
      EXPECT_EQ(m.radar_type, 4u);
      m.spokes.data = p.spans[0].data();
      m.samples.data = p.spans[1].data();
      for (FakeHost* h : {&guard, &excl}) {
        ASSERT_EQ(h->input(0, &m), PEL_OK) << h->last_error();
        ASSERT_EQ(h->step(t), PEL_OK) << h->last_error();
      }
    }
  }
  auto near_target = [](const pel_radar_plot_t& q) {
    return std::hypot(q.north_m + 3000, q.east_m - 4000) < 250;
  };
  ASSERT_EQ(count_port(guard, 0), 2u);
  EXPECT_EQ(count_port(guard, 1), 2u);  // the alarm: every scan while the target is inside
  size_t flagged = 0;
  for (auto& p : guard.published) {
    auto* m = reinterpret_cast<const pel_radar_plots_t*>(p.bytes.data());
    auto* q = reinterpret_cast<const pel_radar_plot_t*>(p.spans[0].data());
    for (uint32_t i = 0; i < m->plots.count; ++i) {
      if (!near_target(q[i])) continue;
      EXPECT_TRUE(q[i].flags & rs::kPlotFlagApproaching) << q[i].flags;
      EXPECT_TRUE(q[i].flags & rs::kPlotFlagGuardZone) << q[i].flags;
      EXPECT_EQ(rs::speed_from_flags(q[i].flags), 50u);  // the simulator's 0.5 m/s default
      flagged += p.port == 0;
    }
  }
  EXPECT_EQ(flagged, 2u);
  ASSERT_EQ(count_port(excl, 0), 2u);
  EXPECT_EQ(count_port(excl, 1), 0u);
  for (auto& p : excl.published) {
    auto* m = reinterpret_cast<const pel_radar_plots_t*>(p.bytes.data());
    auto* q = reinterpret_cast<const pel_radar_plot_t*>(p.spans[0].data());
    for (uint32_t i = 0; i < m->plots.count; ++i) EXPECT_FALSE(near_target(q[i]));
  }
  FakeHost bad("org.pelorus.radar_simrad.plot_extractor");
  bad.set("guard_zones", "[{name: g, range: [0, 1]}]");
  EXPECT_EQ(bad.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(bad.last_error().find("guard_zones"), std::string::npos) << bad.last_error();
  EXPECT_NE(bad.last_error().find("unknown key 'range'"), std::string::npos) << bad.last_error();
  FakeHost bad2("org.pelorus.radar_simrad.plot_extractor");
  bad2.set("doppler_keep", "fast");
  EXPECT_EQ(bad2.create_and_configure(), PEL_ERR_CONFIG);
  FakeHost bad3("org.pelorus.radar_simrad.driver");
  bad3.set("doppler", "both");  // a 4G has no Doppler
  EXPECT_EQ(bad3.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(bad3.last_error().find("HALO only"), std::string::npos) << bad3.last_error();
  FakeHost bad4("org.pelorus.radar_simrad.driver");
  bad4.set("radar_type", "HALO");  // no beacon discovery and no groups
  EXPECT_EQ(bad4.create_and_configure(), PEL_ERR_CONFIG);
  EXPECT_NE(bad4.last_error().find("discover"), std::string::npos) << bad4.last_error();
}

TEST(radar_plugin, PlotSimulatorScansEveryPeriod) {
  FakeHost ps("org.pelorus.radar_simrad.plot_simulator");
  ps.set("p_d", 1.0);
  ps.set("clutter_per_km2", 0.0);
  ASSERT_EQ(ps.create_and_configure(), PEL_OK) << ps.last_error();
  ASSERT_EQ(ps.activate(), PEL_OK);
  World w(1000, 2000);
  w.v[1].v_north_mps = 5;
  for (int64_t k = 0; k <= 300; ++k) {  // 30 s at 10 Hz
    const int64_t t = k * 100'000'000;
    w.at(t);
    w.v[1].north_m = 1000 + 5 * t * 1e-9;
    ASSERT_EQ(ps.input(0, &w.nav), PEL_OK);
    ASSERT_EQ(ps.input(1, &w.gt), PEL_OK);
    ASSERT_EQ(ps.step(t), PEL_OK) << ps.last_error();
  }
  ASSERT_EQ(count_port(ps, 0), 10u);  // 2.8, 5.6, ..., 28.0 s
  for (auto& p : ps.published) {
    auto* m = reinterpret_cast<const pel_radar_plots_t*>(p.bytes.data());
    ASSERT_EQ(m->plots.count, 1u);
    auto* pl = reinterpret_cast<const pel_radar_plot_t*>(p.spans[0].data());
    const double tn = 1000 + 5 * m->header.stamp_ns * 1e-9;
    EXPECT_LT(std::hypot(pl->north_m - tn, pl->east_m - 2000), 5 * std::hypot(20.0, 2500 * 0.04));
  }
}

TEST_F(radar_loopback, DriverDiscoversGroupsFromBeacon) {
  Sock locator, tx;
  ASSERT_TRUE(open_rx(locator, "236.6.7.5", 6878));
  ASSERT_TRUE(open_tx(tx));
  FakeHost h("org.pelorus.radar_simrad.driver");
  h.set("interface", "127.0.0.1");
  h.set("discover", "true");
  ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
  ASSERT_EQ(h.activate(), PEL_OK) << h.last_error();
  // The driver asks the locator group...
  std::vector<uint8_t> buf(2048);
  ssize_t n = -1;
  for (int i = 0; i < 200 && n != 2; ++i) {
    n = recv(locator.fd, buf.data(), buf.size(), 0);
    if (n != 2) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(n, 2);
  EXPECT_EQ(buf[0], 0x01);
  EXPECT_EQ(buf[1], 0xB1);
  // ... and a 4G answers with groups on unusual ports, which the driver must use.
  rs::Beacon b;
  b.serial = "1403302452";
  b.radar = rs::make_endpoint(127, 0, 0, 1, 257);
  b.a = {rs::make_endpoint(236, 6, 7, 8, 16978), rs::make_endpoint(236, 6, 7, 10, 16980),
         rs::make_endpoint(236, 6, 7, 9, 16979)};
  ASSERT_TRUE(send_to(tx, "236.6.7.5", 6878, rs::encode_beacon(b)));
  int64_t t = 0;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(h.step(t += 10'000'000), PEL_OK) << h.last_error();
    if (std::any_of(h.logs.begin(), h.logs.end(),
                    [](auto& l) { return l.text.find("found by beacon") != std::string::npos; }))
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (uint32_t f = 0; f < 4; ++f)
    ASSERT_TRUE(send_to(tx, "236.6.7.8", 16978, frame_bytes(f * 32, 926.0)));
  size_t spokes = 0;
  for (int i = 0; i < 200 && spokes < 128; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(h.step(t += 10'000'000), PEL_OK);
    spokes = 0;
    for (auto& p : h.published)
      if (p.port == 0)
        spokes += reinterpret_cast<const pel_radar_spokes_t*>(p.bytes.data())->spokes.count;
  }
  EXPECT_EQ(spokes, 128u);
  ASSERT_EQ(h.deactivate(), PEL_OK);
}
