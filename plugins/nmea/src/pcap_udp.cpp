#include "pcap_udp.hpp"

#include <cstring>
#include <stdexcept>
#include <vector>

namespace pelorus::nmea_plugin {

namespace {
uint32_t rd32(const unsigned char* p, bool swap) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return swap ? __builtin_bswap32(v) : v;
}
uint16_t be16(const unsigned char* p) {
  return static_cast<uint16_t>((p[0] << 8) | p[1]);
}
uint32_t be32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
}  // namespace

PcapUdpReader::~PcapUdpReader() {
  if (f_) std::fclose(f_);
}

void PcapUdpReader::open(const std::string& path) {
  path_ = path;
  f_ = std::fopen(path.c_str(), "rb");
  if (!f_) throw std::runtime_error("cannot open pcap '" + path + "'");
  unsigned char h[24];
  if (std::fread(h, 1, 24, f_) != 24)
    throw std::runtime_error(path + ": shorter than a pcap header");
  uint32_t magic;
  std::memcpy(&magic, h, 4);
  switch (magic) {
    case 0xa1b2c3d4u:
      break;
    case 0xd4c3b2a1u:
      swapped_ = true;
      break;
    case 0xa1b23c4du:
      nanosecond_ = true;
      break;
    case 0x4d3cb2a1u:
      nanosecond_ = swapped_ = true;
      break;
    default: {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "%s: byte 0: magic 0x%08x is not classic pcap (pcapng is not supported here)",
                    path.c_str(), magic);
      throw std::runtime_error(buf);
    }
  }
  linktype_ = rd32(h + 20, swapped_) & 0x0fffffffu;
  if (linktype_ != 1 && linktype_ != 113 && linktype_ != 101) {
    throw std::runtime_error(path + ": byte 20: link type " + std::to_string(linktype_) +
                             " not supported (Ethernet, Linux cooked or raw IP)");
  }
  offset_ = 24;
}

std::optional<UdpDatagram> PcapUdpReader::next(uint16_t dst_port) {
  if (!f_) return std::nullopt;
  std::vector<unsigned char> buf;
  while (true) {
    unsigned char rh[16];
    size_t got = std::fread(rh, 1, 16, f_);
    if (got == 0) return std::nullopt;
    if (got != 16) {
      truncated_ = true;
      return std::nullopt;
    }
    uint32_t sec = rd32(rh, swapped_), frac = rd32(rh + 4, swapped_);
    uint32_t incl = rd32(rh + 8, swapped_);
    if (incl > 262144) {
      truncated_ = true;  // corrupt length: stop rather than allocate wildly
      return std::nullopt;
    }
    buf.resize(incl);
    if (std::fread(buf.data(), 1, incl, f_) != incl) {
      truncated_ = true;
      return std::nullopt;
    }
    offset_ += 16 + incl;
    ++packets_;
    size_t l2 = linktype_ == 1 ? 14 : (linktype_ == 113 ? 16 : 0);
    if (incl < l2 + 20) continue;
    if (linktype_ == 1) {
      uint16_t et = be16(&buf[12]);
      if (et == 0x8100 && incl >= 18 + 20) {  // one VLAN tag
        et = be16(&buf[16]);
        l2 = 18;
      }
      if (et != 0x0800) continue;
    } else if (linktype_ == 113 && be16(&buf[14]) != 0x0800) {
      continue;
    }
    const unsigned char* ip = &buf[l2];
    if ((ip[0] >> 4) != 4) continue;
    size_t ihl = static_cast<size_t>(ip[0] & 15u) * 4;
    if (ihl < 20 || incl < l2 + ihl + 8 || ip[9] != 17) continue;
    uint16_t frag = be16(ip + 6);
    if ((frag & 0x3fffu) != 0) {  // MF set or non-zero offset
      ++fragments_;
      continue;
    }
    const unsigned char* udp = ip + ihl;
    uint16_t ulen = be16(udp + 4);
    size_t avail = incl - l2 - ihl;
    if (ulen < 8 || ulen > avail) continue;
    UdpDatagram d;
    d.src_ip = be32(ip + 12);
    d.dst_ip = be32(ip + 16);
    d.src_port = be16(udp);
    d.dst_port = be16(udp + 2);
    if (dst_port != 0 && d.dst_port != dst_port) continue;
    d.stamp_ns = int64_t{sec} * 1000000000LL + (nanosecond_ ? int64_t{frac} : int64_t{frac} * 1000);
    d.payload.assign(reinterpret_cast<const char*>(udp + 8), ulen - 8u);
    return d;
  }
}

}  // namespace pelorus::nmea_plugin
