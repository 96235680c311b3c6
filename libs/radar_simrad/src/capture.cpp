#include "pelorus/radar_simrad/capture.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace pelorus::radar_simrad {
namespace {

uint16_t be16(const uint8_t* p) {
  return uint16_t((p[0] << 8) | p[1]);
}
uint32_t be32(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3];
}
uint32_t rd32(const uint8_t* p, bool swapped) {
  uint32_t le =
      uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24);
  return swapped ? __builtin_bswap32(le) : le;
}
uint16_t rd16(const uint8_t* p, bool swapped) {
  uint16_t le = uint16_t(p[0] | (p[1] << 8));
  return swapped ? __builtin_bswap16(le) : le;
}

constexpr uint32_t kLinkNull = 0, kLinkEthernet = 1, kLinkRaw = 101, kLinkRawBsd1 = 12,
                   kLinkRawBsd2 = 14, kLinkIpv4 = 228, kLinkSll = 113, kLinkSll2 = 276;

}  // namespace

bool gunzip(std::span<const uint8_t> in, std::vector<uint8_t>& out, size_t max_out,
            std::string& error) {
  out.clear();
  z_stream zs{};
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) {
    error = "zlib init failed";
    return false;
  }
  zs.next_in = const_cast<Bytef*>(in.data());
  zs.avail_in = uInt(std::min<size_t>(in.size(), 0xFFFFFFFFu));
  std::vector<uint8_t> chunk(1 << 18);
  int rc = Z_OK;
  while (true) {
    zs.next_out = chunk.data();
    zs.avail_out = uInt(chunk.size());
    rc = inflate(&zs, Z_NO_FLUSH);
    const size_t got = chunk.size() - zs.avail_out;
    if (out.size() + got > max_out) {
      inflateEnd(&zs);
      error = "decompressed capture exceeds " + std::to_string(max_out) +
              " bytes (refused: a gzip bomb or not a capture)";
      return false;
    }
    out.insert(out.end(), chunk.begin(), chunk.begin() + long(got));
    if (rc == Z_STREAM_END) {
      // Concatenated gzip members are legal; continue with the next one if bytes remain.
      if (zs.avail_in == 0) break;
      if (inflateReset(&zs) != Z_OK) break;
      continue;
    }
    if (rc != Z_OK) {
      char b[96];
      std::snprintf(b, sizeof b, "gzip data corrupt at compressed byte %lu (zlib %d)",
                    static_cast<unsigned long>(zs.total_in), rc);
      error = b;
      inflateEnd(&zs);
      return false;
    }
    if (zs.avail_in == 0 && got == 0) {
      error = "gzip data truncated";
      inflateEnd(&zs);
      return false;
    }
  }
  inflateEnd(&zs);
  return true;
}

// ---- reassembly ---------------------------------------------------------------------------

Ipv4Reassembler::Ipv4Reassembler(size_t max_pending, int64_t timeout_ns)
    : max_pending_(std::max<size_t>(1, max_pending)), timeout_ns_(timeout_ns) {}

void Ipv4Reassembler::expire(int64_t now_ns) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now_ns - it->second.first_ns > timeout_ns_) {
      it = pending_.erase(it);
      ++dropped_;
    } else {
      ++it;
    }
  }
}

bool Ipv4Reassembler::add(int64_t stamp_ns, uint32_t src, uint32_t dst, uint16_t id, uint8_t proto,
                          uint32_t offset, bool more, std::span<const uint8_t> payload,
                          std::vector<uint8_t>& out) {
  const uint64_t end = uint64_t(offset) + payload.size();
  if (end > 65535u - 20u) {  // beyond the largest IPv4 payload: corrupt
    ++dropped_;
    return false;
  }
  if (more && payload.size() % 8 != 0) {  // only the last fragment may be unaligned
    ++dropped_;
    return false;
  }
  expire(stamp_ns);
  const Key key{src, dst, id, proto};
  auto it = pending_.find(key);
  if (it == pending_.end()) {
    if (pending_.size() >= max_pending_) {
      auto oldest = std::min_element(pending_.begin(), pending_.end(),
                                     [](auto& a, auto& b) { return a.second.seq < b.second.seq; });
      pending_.erase(oldest);
      ++dropped_;
    }
    it = pending_.emplace(key, Pending{}).first;
    it->second.first_ns = stamp_ns;
    it->second.seq = seq_++;
  }
  Pending& p = it->second;
  if (!more) {
    if (p.total >= 0 && uint64_t(p.total) != end) {
      pending_.erase(it);
      ++dropped_;
      return false;
    }
    p.total = int64_t(end);
  }
  // Duplicate or overlapping fragments: a retransmitted fragment carries the same bytes, so the
  // later copy simply overwrites; conflicting overlaps (an attack, not a radar) stay undetected.
  if (p.data.size() < end) p.data.resize(end);
  std::copy(payload.begin(), payload.end(), p.data.begin() + offset);
  p.have.emplace_back(offset, uint32_t(end));
  std::sort(p.have.begin(), p.have.end());
  std::vector<std::pair<uint32_t, uint32_t>> merged;
  for (auto& iv : p.have) {
    if (!merged.empty() && iv.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, iv.second);
    else
      merged.push_back(iv);
  }
  p.have = std::move(merged);
  if (p.total >= 0 && p.have.size() == 1 && p.have[0].first == 0 &&
      int64_t(p.have[0].second) >= p.total) {
    if (int64_t(p.data.size()) > p.total) {  // a fragment claimed bytes past the end: corrupt
      pending_.erase(it);
      ++dropped_;
      return false;
    }
    out = std::move(p.data);
    pending_.erase(it);
    return true;
  }
  return false;
}

// ---- reader -------------------------------------------------------------------------------

bool CaptureReader::fail(const std::string& what) {
  char b[48];
  std::snprintf(b, sizeof b, " (at byte %zu)", off_);
  error_ = what + b;
  return false;
}

bool CaptureReader::open_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    error_ = "cannot open " + path;
    return false;
  }
  // The whole file is read into memory: one larger than the inflation bound
  // could never be a capture we accept, so it is refused before it is read.
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  if (!ec && file_size > kMaxCaptureBytes) {
    error_ = path + ": " + std::to_string(file_size) + " bytes is more than the " +
             std::to_string(kMaxCaptureBytes) +
             " bytes a capture may have (split it, e.g. with editcap -c)";
    return false;
  }
  std::vector<uint8_t> img((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // Real captures inflate about 10-20x; a gzip bomb about 1000x. Bounding by
  // the compressed size refuses a bomb before it takes gigabytes of memory.
  const size_t bound =
      std::min(kMaxCaptureBytes, std::max(size_t(256) << 20, img.size() * size_t(100)));
  if (!open_memory(std::move(img), bound)) {
    error_ = path + ": " + error_;
    return false;
  }
  return true;
}

bool CaptureReader::open_memory(std::vector<uint8_t> image, size_t max_inflated) {
  *this = CaptureReader{};
  if (image.size() >= 2 && image[0] == 0x1f && image[1] == 0x8b) {
    compressed_ = true;
    if (!gunzip(image, image_, max_inflated, error_)) return false;
  } else {
    image_ = std::move(image);
  }
  if (image_.size() < 24) return fail("file too short for a pcap header");
  const uint32_t magic = rd32(image_.data(), false);
  if (magic == 0x0A0D0D0A) {
    pcapng_ = true;
    format_ = "pcapng";
    return true;  // blocks (including the section header) are parsed by next_pcapng
  }
  switch (magic) {
    case 0xA1B2C3D4:
      break;
    case 0xD4C3B2A1:
      swapped_ = true;
      break;
    case 0xA1B23C4D:
      nanosecond_ = true;
      break;
    case 0x4D3CB2A1:
      swapped_ = nanosecond_ = true;
      break;
    default:
      return fail("not a pcap/pcapng file (bad magic)");
  }
  format_ = "pcap";
  link_type_ = rd32(image_.data() + 20, swapped_) & 0x0FFFFFFFu;
  off_ = 24;
  return true;
}

bool CaptureReader::next_pcap(Packet& p) {
  if (off_ == image_.size()) return false;
  if (image_.size() - off_ < 16) return fail("truncated pcap record header");
  const uint8_t* h = image_.data() + off_;
  const uint32_t sec = rd32(h, swapped_), frac = rd32(h + 4, swapped_);
  const uint32_t incl = rd32(h + 8, swapped_);
  if (incl > image_.size() - off_ - 16) return fail("pcap record runs past end of file");
  p.stamp_ns = int64_t(sec) * 1'000'000'000 + int64_t(frac) * (nanosecond_ ? 1 : 1000);
  p.link_type = link_type_;
  p.data = std::span<const uint8_t>(h + 16, incl);
  off_ += 16 + size_t(incl);
  return true;
}

bool CaptureReader::next_pcapng(Packet& p) {
  while (true) {
    if (off_ == image_.size()) return false;
    if (image_.size() - off_ < 12) return fail("truncated pcapng block");
    const uint8_t* b = image_.data() + off_;
    const uint32_t type = rd32(b, swapped_);
    if (type == 0x0A0D0D0A) {
      const uint32_t bom = rd32(b + 8, false);
      if (bom == 0x1A2B3C4D)
        swapped_ = false;
      else if (bom == 0x4D3C2B1A)
        swapped_ = true;
      else
        return fail("pcapng section header with bad byte-order magic");
      interfaces_.clear();
    }
    const uint32_t len = rd32(b + 4, swapped_);
    if (len < 12 || len % 4 != 0 || len > image_.size() - off_)
      return fail("pcapng block length invalid");
    const size_t start = off_;
    off_ += len;
    const uint8_t* body = b + 8;
    const size_t body_len = len - 12;
    if (type == 1) {  // interface description
      if (body_len < 8) return fail("pcapng IDB too short");
      Interface ifc{rd16(body, swapped_), 1000.0};
      // Options: look for if_tsresol (code 9).
      size_t o = 8;
      while (o + 4 <= body_len) {
        const uint16_t code = rd16(body + o, swapped_), olen = rd16(body + o + 2, swapped_);
        if (code == 0) break;
        if (o + 4 + olen > body_len) break;
        if (code == 9 && olen >= 1) {
          const uint8_t r = body[o + 4];
          const int e = r & 0x7F;
          if (e < 30) ifc.tick_ns = (r & 0x80) ? 1e9 / double(1ull << e) : 1e9 / std::pow(10.0, e);
        }
        o += 4 + ((olen + 3u) & ~3u);
      }
      interfaces_.push_back(ifc);
      if (interfaces_.size() == 1) link_type_ = ifc.link_type;
      continue;
    }
    if (type == 6) {  // enhanced packet
      if (body_len < 20) return fail("pcapng EPB too short");
      const uint32_t ifid = rd32(body, swapped_);
      const uint64_t ts = (uint64_t(rd32(body + 4, swapped_)) << 32) | rd32(body + 8, swapped_);
      const uint32_t cap = rd32(body + 12, swapped_);
      if (cap > body_len - 20) {
        off_ = start;
        return fail("pcapng EPB captured length past block end");
      }
      if (ifid >= interfaces_.size()) {
        off_ = start;
        return fail("pcapng EPB for undeclared interface");
      }
      p.stamp_ns = int64_t(double(ts) * interfaces_[ifid].tick_ns);
      p.link_type = interfaces_[ifid].link_type;
      p.data = std::span<const uint8_t>(body + 20, cap);
      return true;
    }
    if (type == 3) {  // simple packet: interface 0, no time stamp
      if (body_len < 4 || interfaces_.empty()) continue;
      const uint32_t orig = rd32(body, swapped_);
      p.stamp_ns = 0;
      p.link_type = interfaces_[0].link_type;
      p.data = std::span<const uint8_t>(body + 4, std::min<size_t>(orig, body_len - 4));
      return true;
    }
    // Anything else (name resolution, statistics, custom) carries no packets.
  }
}

bool CaptureReader::next_packet(Packet& p) {
  return pcapng_ ? next_pcapng(p) : next_pcap(p);
}

bool CaptureReader::handle_packet(const Packet& p, UdpDatagram& out) {
  std::span<const uint8_t> d = p.data;
  uint16_t ethertype = 0;
  size_t l2 = 0;
  switch (p.link_type) {
    case kLinkEthernet:
      if (d.size() < 14) {
        ++stats_.truncated;
        return false;
      }
      ethertype = be16(d.data() + 12);
      l2 = 14;
      while ((ethertype == 0x8100 || ethertype == 0x88A8) && d.size() >= l2 + 4) {
        ethertype = be16(d.data() + l2 + 2);
        l2 += 4;
      }
      break;
    case kLinkSll:
      if (d.size() < 16) {
        ++stats_.truncated;
        return false;
      }
      ethertype = be16(d.data() + 14);
      l2 = 16;
      break;
    case kLinkSll2:
      if (d.size() < 20) {
        ++stats_.truncated;
        return false;
      }
      ethertype = be16(d.data());
      l2 = 20;
      break;
    case kLinkRaw:
    case kLinkRawBsd1:
    case kLinkRawBsd2:
    case kLinkIpv4:
      ethertype = 0x0800;
      break;
    case kLinkNull:
      if (d.size() < 4) {
        ++stats_.truncated;
        return false;
      }
      ethertype = (d[0] == 2 || d[3] == 2) ? 0x0800 : 0;
      l2 = 4;
      break;
    default:
      ++stats_.unsupported_link;
      return false;
  }
  if (ethertype != 0x0800) {
    ++stats_.non_ipv4;
    return false;
  }
  d = d.subspan(l2);
  if (d.size() < 20 || (d[0] >> 4) != 4) {
    ++stats_.bad_ip_header;
    return false;
  }
  const size_t ihl = size_t(d[0] & 0x0F) * 4;
  const size_t total = be16(d.data() + 2);
  if (ihl < 20 || total < ihl) {
    ++stats_.bad_ip_header;
    return false;
  }
  if (total > d.size()) {
    ++stats_.truncated;
    return false;
  }
  // Ethernet pads short frames; the IP total length is authoritative.
  d = d.first(total);
  const uint16_t id = be16(d.data() + 4);
  const uint16_t frag = be16(d.data() + 6);
  const uint8_t proto = d[9];
  const uint32_t src = be32(d.data() + 12), dst = be32(d.data() + 16);
  std::span<const uint8_t> l4 = d.subspan(ihl);
  const bool more = frag & 0x2000;
  const uint32_t foff = uint32_t(frag & 0x1FFF) * 8;
  if (more || foff != 0) {
    ++stats_.fragments;
    const uint64_t before = reasm_.dropped();
    const bool done = reasm_.add(p.stamp_ns, src, dst, id, proto, foff, more, l4, reassembled_);
    stats_.reassembly_dropped += reasm_.dropped() - before;
    if (!done) return false;
    ++stats_.reassembled;
    l4 = reassembled_;
  }
  if (proto != 17) {
    ++stats_.non_udp;
    return false;
  }
  if (l4.size() < 8) {
    ++stats_.truncated;
    return false;
  }
  const size_t ulen = be16(l4.data() + 4);
  if (ulen < 8 || ulen > l4.size()) {
    ++stats_.truncated;
    return false;
  }
  out.stamp_ns = p.stamp_ns;
  out.src_ip = src;
  out.dst_ip = dst;
  out.src_port = be16(l4.data());
  out.dst_port = be16(l4.data() + 2);
  out.payload = l4.subspan(8, ulen - 8);
  ++stats_.udp_datagrams;
  return true;
}

bool CaptureReader::next(UdpDatagram& out) {
  if (!error_.empty()) return false;
  Packet p;
  while (next_packet(p)) {
    ++stats_.packets;
    if (handle_packet(p, out)) return true;
  }
  return false;
}

}  // namespace pelorus::radar_simrad
