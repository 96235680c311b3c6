// Reads the UDP datagrams of a classic libpcap capture (Ethernet or Linux
// cooked, IPv4, unfragmented UDP), which is how NMEA-over-UDP traffic of a
// bridge network is usually recorded (e.g. the HALO + NMEA 0183 capture).
// Fragmented datagrams are skipped and counted: NMEA datagrams are small,
// and the large fragmented ones in such captures are radar spokes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace pelorus::nmea_plugin {

struct UdpDatagram {
  int64_t stamp_ns = 0;             // capture time, ns since the epoch
  uint32_t src_ip = 0, dst_ip = 0;  // host byte order
  uint16_t src_port = 0, dst_port = 0;
  std::string payload;
};

class PcapUdpReader {
 public:
  PcapUdpReader() = default;
  ~PcapUdpReader();
  PcapUdpReader(const PcapUdpReader&) = delete;
  PcapUdpReader& operator=(const PcapUdpReader&) = delete;

  // Throws std::runtime_error naming the file and byte offset on a bad header.
  void open(const std::string& path);
  // Next UDP datagram (optionally only to `dst_port`, 0 = any), or nullopt at
  // end of file. A truncated last record ends the file and sets truncated().
  std::optional<UdpDatagram> next(uint16_t dst_port = 0);

  uint64_t packets() const { return packets_; }
  uint64_t skipped_fragments() const { return fragments_; }
  bool truncated() const { return truncated_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  bool swapped_ = false;
  bool nanosecond_ = false;
  uint32_t linktype_ = 1;
  uint64_t offset_ = 0;
  uint64_t packets_ = 0;
  uint64_t fragments_ = 0;
  bool truncated_ = false;
};

}  // namespace pelorus::nmea_plugin
