// Capture reader: synthetic pcap/pcapng images (fragmented UDP, cooked link layer, damage).
#include "pelorus/radar_simrad/capture.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

using namespace pelorus::radar_simrad;

namespace {

void put32le(std::vector<uint8_t>& v, uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(uint8_t(x >> (8 * i)));
}
void put16le(std::vector<uint8_t>& v, uint16_t x) {
  v.push_back(uint8_t(x)), v.push_back(uint8_t(x >> 8));
}
void put16be(std::vector<uint8_t>& v, uint16_t x) {
  v.push_back(uint8_t(x >> 8)), v.push_back(uint8_t(x));
}
void put32be(std::vector<uint8_t>& v, uint32_t x) {
  for (int i = 3; i >= 0; --i) v.push_back(uint8_t(x >> (8 * i)));
}

// IPv4 fragments (each <= mtu payload bytes) of one UDP datagram.
std::vector<std::vector<uint8_t>> ip_fragments(const std::vector<uint8_t>& payload, uint16_t id,
                                               size_t mtu_payload) {
  std::vector<uint8_t> udp;
  put16be(udp, 5000), put16be(udp, 6678), put16be(udp, uint16_t(payload.size() + 8)),
      put16be(udp, 0);
  udp.insert(udp.end(), payload.begin(), payload.end());
  std::vector<std::vector<uint8_t>> out;
  for (size_t off = 0; off < udp.size(); off += mtu_payload) {
    const size_t n = std::min(mtu_payload, udp.size() - off);
    const bool more = off + n < udp.size();
    std::vector<uint8_t> ip;
    ip.push_back(0x45), ip.push_back(0);
    put16be(ip, uint16_t(20 + n)), put16be(ip, id);
    put16be(ip, uint16_t((more ? 0x2000 : 0) | (off / 8)));
    ip.push_back(64), ip.push_back(17), put16be(ip, 0);
    put32be(ip, 0x0A000001), put32be(ip, 0xEC060708);
    ip.insert(ip.end(), udp.begin() + long(off), udp.begin() + long(off + n));
    out.push_back(ip);
  }
  return out;
}

std::vector<uint8_t> pcap_image(uint32_t link, const std::vector<std::vector<uint8_t>>& frames) {
  std::vector<uint8_t> f;
  put32le(f, 0xA1B2C3D4), put16le(f, 2), put16le(f, 4), put32le(f, 0), put32le(f, 0);
  put32le(f, 65535), put32le(f, link);
  uint32_t t = 0;
  for (auto& fr : frames) {
    put32le(f, 1000 + t), put32le(f, 500), put32le(f, uint32_t(fr.size())),
        put32le(f, uint32_t(fr.size()));
    f.insert(f.end(), fr.begin(), fr.end());
    ++t;
  }
  return f;
}

std::vector<uint8_t> ether(const std::vector<uint8_t>& ip, bool vlan = false) {
  std::vector<uint8_t> e(12, 0xAA);
  if (vlan) put16be(e, 0x8100), put16be(e, 5);
  put16be(e, 0x0800);
  e.insert(e.end(), ip.begin(), ip.end());
  return e;
}

std::vector<uint8_t> payload_of(size_t n) {
  std::vector<uint8_t> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = uint8_t(i * 31 + 7);
  return p;
}

}  // namespace

TEST(radar_capture, ReassemblesOutOfOrderFragmentsOverEthernetAndVlan) {
  auto pl = payload_of(17160);
  auto frags = ip_fragments(pl, 42, 1480);
  ASSERT_GT(frags.size(), 10u);
  std::swap(frags[1], frags[5]);  // out of order
  std::vector<std::vector<uint8_t>> frames;
  for (size_t i = 0; i < frags.size(); ++i) frames.push_back(ether(frags[i], i % 2 == 0));
  CaptureReader r;
  ASSERT_TRUE(r.open_memory(pcap_image(1, frames))) << r.error();
  UdpDatagram d;
  ASSERT_TRUE(r.next(d)) << r.error();
  EXPECT_EQ(d.dst_ip, 0xEC060708u);
  EXPECT_EQ(d.dst_port, 6678);
  EXPECT_EQ(std::vector<uint8_t>(d.payload.begin(), d.payload.end()), pl);
  EXPECT_FALSE(r.next(d));
  EXPECT_TRUE(r.error().empty());
  EXPECT_EQ(r.stats().fragments, frags.size());
  EXPECT_EQ(r.stats().reassembled, 1u);
}

TEST(radar_capture, LinuxCookedAndGzipAndMissingFragment) {
  auto pl = payload_of(5000);
  auto frags = ip_fragments(pl, 7, 1480);
  std::vector<std::vector<uint8_t>> frames;
  for (auto& f : frags) {
    std::vector<uint8_t> sll(14, 0);
    put16be(sll, 0x0800);
    sll.insert(sll.end(), f.begin(), f.end());
    frames.push_back(sll);
  }
  frames.erase(frames.begin() + 1);  // one fragment lost: the datagram never completes
  auto img = pcap_image(113, frames);
  std::vector<uint8_t> gz(compressBound(uLong(img.size())) + 64);
  z_stream zs{};
  ASSERT_EQ(deflateInit2(&zs, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  zs.next_in = img.data(), zs.avail_in = uInt(img.size());
  zs.next_out = gz.data(), zs.avail_out = uInt(gz.size());
  ASSERT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  gz.resize(zs.total_out);
  deflateEnd(&zs);
  CaptureReader r;
  ASSERT_TRUE(r.open_memory(gz)) << r.error();
  EXPECT_TRUE(r.compressed());
  UdpDatagram d;
  EXPECT_FALSE(r.next(d));
  EXPECT_TRUE(r.error().empty());
  EXPECT_EQ(r.stats().reassembled, 0u);
  EXPECT_EQ(r.stats().fragments, frags.size() - 1);

  // Corrupt gzip: clear error, no crash.
  gz[gz.size() / 2] ^= 0xFF;
  gz[gz.size() / 2 + 1] ^= 0x5A;
  CaptureReader r2;
  EXPECT_FALSE(r2.open_memory(gz));
  EXPECT_NE(r2.error().find("gzip"), std::string::npos) << r2.error();
}

TEST(radar_capture, TruncatedAndBadFilesNameTheByte) {
  auto pl = payload_of(100);
  auto img = pcap_image(1, {ether(ip_fragments(pl, 1, 1480)[0])});
  img.resize(img.size() - 10);
  CaptureReader r;
  ASSERT_TRUE(r.open_memory(img));
  UdpDatagram d;
  EXPECT_FALSE(r.next(d));
  EXPECT_NE(r.error().find("at byte 24"), std::string::npos) << r.error();
  CaptureReader r2;
  EXPECT_FALSE(r2.open_memory(std::vector<uint8_t>(40, 0x11)));
  EXPECT_NE(r2.error().find("magic"), std::string::npos);
  CaptureReader r3;
  EXPECT_FALSE(r3.open_file("/nonexistent/x.pcap"));
  EXPECT_NE(r3.error().find("/nonexistent/x.pcap"), std::string::npos);
}

TEST(radar_capture, PcapngEnhancedPackets) {
  auto pl = payload_of(300);
  auto ip = ip_fragments(pl, 9, 1480)[0];
  std::vector<uint8_t> f;
  // Section header block.
  put32le(f, 0x0A0D0D0A), put32le(f, 28), put32le(f, 0x1A2B3C4D), put16le(f, 1), put16le(f, 0);
  put32le(f, 0xFFFFFFFF), put32le(f, 0xFFFFFFFF), put32le(f, 28);
  // Interface description: raw IPv4 (101), tsresol 10^-9.
  put32le(f, 1), put32le(f, 28), put16le(f, 101), put16le(f, 0), put32le(f, 0);
  put16le(f, 9), put16le(f, 1), f.push_back(9), f.push_back(0), f.push_back(0), f.push_back(0);
  put32le(f, 28);
  // Enhanced packet.
  const uint32_t padded = uint32_t((ip.size() + 3) & ~size_t(3));
  const uint32_t len = 32 + padded;
  put32le(f, 6), put32le(f, len), put32le(f, 0), put32le(f, 0), put32le(f, 123456789);
  put32le(f, uint32_t(ip.size())), put32le(f, uint32_t(ip.size()));
  f.insert(f.end(), ip.begin(), ip.end());
  f.resize(f.size() + (padded - ip.size()), 0);
  put32le(f, len);
  CaptureReader r;
  ASSERT_TRUE(r.open_memory(f)) << r.error();
  EXPECT_STREQ(r.format(), "pcapng");
  UdpDatagram d;
  ASSERT_TRUE(r.next(d)) << r.error();
  EXPECT_EQ(d.stamp_ns, 123456789);
  EXPECT_EQ(d.payload.size(), 300u);
}

TEST(radar_capture, ReassemblerBoundsAndCorruptFragments) {
  Ipv4Reassembler ra(2);
  std::vector<uint8_t> out, chunk(8, 1);
  // Three concurrent incomplete datagrams with room for two: the oldest is evicted.
  EXPECT_FALSE(ra.add(0, 1, 2, 1, 17, 0, true, chunk, out));
  EXPECT_FALSE(ra.add(0, 1, 2, 2, 17, 0, true, chunk, out));
  EXPECT_FALSE(ra.add(0, 1, 2, 3, 17, 0, true, chunk, out));
  EXPECT_EQ(ra.dropped(), 1u);
  // A fragment claiming bytes beyond 64 KiB is corrupt.
  EXPECT_FALSE(ra.add(0, 1, 2, 4, 17, 65528, false, chunk, out));
  EXPECT_EQ(ra.dropped(), 2u);
  // Completing datagram 3.
  EXPECT_TRUE(ra.add(0, 1, 2, 3, 17, 8, false, chunk, out));
  EXPECT_EQ(out.size(), 16u);
}
