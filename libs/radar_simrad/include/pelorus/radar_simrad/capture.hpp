// Reading network captures: pcap / pcapng (optionally gzip-compressed) down to UDP datagrams.
//
// The radar's spoke datagrams are 17160 bytes and arrive IP-fragmented, so a capture holds
// fragments, not datagrams; this reader undoes the link layer (Ethernet with VLAN tags, Linux
// cooked v1/v2, raw IPv4, BSD loopback) and reassembles IPv4 fragments before handing out UDP
// payloads. The parser works on an in-memory image of the file (gunzipped with zlib) so that
// the same code path is fuzzed and used; it never reads outside that image and reports the byte
// offset of anything it cannot parse.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace pelorus::radar_simrad {

struct UdpDatagram {
  int64_t stamp_ns = 0;             // capture time stamp (ns since the epoch)
  uint32_t src_ip = 0, dst_ip = 0;  // host byte order
  uint16_t src_port = 0, dst_port = 0;
  std::span<const uint8_t> payload;  // valid until the next call to CaptureReader::next()
};

struct CaptureStats {
  uint64_t packets = 0;
  uint64_t non_ipv4 = 0;       // ARP, IPv6, ... (skipped, not an error)
  uint64_t non_udp = 0;        // TCP, ICMP, ... (skipped)
  uint64_t truncated = 0;      // snaplen cut the packet, or lengths inconsistent
  uint64_t bad_ip_header = 0;  // IHL/total length/version nonsense
  uint64_t fragments = 0;
  uint64_t reassembled = 0;
  uint64_t reassembly_dropped = 0;  // incomplete / overlapping / evicted fragment sets
  uint64_t udp_datagrams = 0;
  uint64_t unsupported_link = 0;
};

// Reassembles IPv4 datagrams from fragments. Bounded memory: at most `max_pending` datagrams in
// progress (oldest evicted) and fragment sets older than `timeout_ns` are dropped.
class Ipv4Reassembler {
 public:
  explicit Ipv4Reassembler(size_t max_pending = 64, int64_t timeout_ns = 30'000'000'000);
  // Feeds a fragment's payload. Returns true and fills `out` when the datagram is complete.
  bool add(int64_t stamp_ns, uint32_t src, uint32_t dst, uint16_t id, uint8_t proto,
           uint32_t offset, bool more, std::span<const uint8_t> payload, std::vector<uint8_t>& out);
  uint64_t dropped() const { return dropped_; }

 private:
  struct Key {
    uint32_t src, dst;
    uint16_t id;
    uint8_t proto;
    auto operator<=>(const Key&) const = default;
  };
  struct Pending {
    int64_t first_ns = 0;
    uint64_t seq = 0;
    std::vector<uint8_t> data;
    std::vector<std::pair<uint32_t, uint32_t>> have;  // received [begin, end), sorted, disjoint
    int64_t total = -1;                               // known once the last fragment arrived
  };
  void expire(int64_t now_ns);
  size_t max_pending_;
  int64_t timeout_ns_;
  uint64_t seq_ = 0;
  uint64_t dropped_ = 0;
  std::map<Key, Pending> pending_;  // ordered: eviction order is deterministic
};

// Largest capture image, compressed file or inflated (4 GiB): more is refused, not read.
inline constexpr size_t kMaxCaptureBytes = size_t(4) << 30;

class CaptureReader {
 public:
  // Reads the whole file (gunzipping if it starts with 1f 8b). False + error() on failure.
  bool open_file(const std::string& path);
  // Takes an in-memory file image (plain or gzip). `max_inflated` bounds decompression.
  bool open_memory(std::vector<uint8_t> image, size_t max_inflated = kMaxCaptureBytes);
  // Next UDP datagram; false at end of file or on a fatal format error (then error() is set).
  bool next(UdpDatagram& out);
  const std::string& error() const { return error_; }
  const CaptureStats& stats() const { return stats_; }
  const char* format() const { return format_; }  // "pcap", "pcapng"
  uint32_t link_type() const { return link_type_; }
  bool compressed() const { return compressed_; }

 private:
  struct Packet {
    int64_t stamp_ns;
    uint32_t link_type;
    std::span<const uint8_t> data;
  };
  bool next_packet(Packet& p);
  bool next_pcap(Packet& p);
  bool next_pcapng(Packet& p);
  bool handle_packet(const Packet& p, UdpDatagram& out);
  bool fail(const std::string& what);

  std::vector<uint8_t> image_;
  size_t off_ = 0;
  std::string error_;
  CaptureStats stats_;
  const char* format_ = "";
  bool compressed_ = false;
  bool swapped_ = false;
  bool nanosecond_ = false;
  bool pcapng_ = false;
  uint32_t link_type_ = 0;
  struct Interface {
    uint32_t link_type;
    double tick_ns;
  };
  std::vector<Interface> interfaces_;
  Ipv4Reassembler reasm_;
  std::vector<uint8_t> reassembled_;
};

// Inflates gzip (possibly multi-member) data. False with a message on corrupt data or when the
// output would exceed max_out.
bool gunzip(std::span<const uint8_t> in, std::vector<uint8_t>& out, size_t max_out,
            std::string& error);

}  // namespace pelorus::radar_simrad
