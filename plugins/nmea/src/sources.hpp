// Byte/line sources of the NMEA input node: UDP (unicast, broadcast,
// multicast), TCP client, serial device, log file and pcap capture replay.
//
// Every source is non-blocking: poll() returns whatever lines are available at
// graph time `now_ns` and never waits, so one slow device cannot stall the
// single-threaded scheduler. File and pcap sources pace their lines by the
// recorded time (tag block c:, NMEA UTC time, or capture time) relative to the
// first one, scaled by `speed`, or at a fixed line rate.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pcap_udp.hpp"
#include "pelorus/nmea/stream.hpp"

namespace pelorus::nmea_plugin {

struct SourceLine {
  std::string text;
  bool overflow = false;  // cut at the splitter's limit: will be rejected as too long
};

class Source {
 public:
  virtual ~Source() = default;
  virtual void open() = 0;  // throws std::runtime_error with a clear message
  virtual void poll(int64_t now_ns, std::vector<SourceLine>& out) = 0;
  virtual bool finished() const { return false; }  // replay reached its end
  virtual void close() {}
  virtual std::string describe() const = 0;
};

struct SourceConfig {
  std::string kind = "udp";  // udp | tcp | serial | file | pcap
  std::string host = "0.0.0.0";
  int port = 10110;
  std::string multicast_group;
  std::string interface_addr;
  std::string device;
  int baud = 4800;
  std::string path;
  std::string tcp_init;  // sent after a TCP connect (e.g. gpsd ?WATCH)
  double reconnect_s = 2.0;
  std::string replay = "timestamps";  // timestamps | rate | all
  double speed = 1.0;
  double lines_per_s = 10.0;
  int max_lines_per_poll = 10000;
  bool loop = false;
};

// Throws std::runtime_error for an unknown kind or inconsistent settings.
std::unique_ptr<Source> make_source(const SourceConfig& c);

// Time of a line for replay pacing, seconds: tag-block c: (epoch) if present,
// else the UTC time of day of GGA/RMC/GLL/ZDA/GNS/GBS. `epoch` tells which.
std::optional<double> line_time_s(const std::string& line, bool& epoch);

}  // namespace pelorus::nmea_plugin
