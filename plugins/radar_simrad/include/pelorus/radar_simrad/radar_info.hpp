// radar-info: one-shot analysis of a capture, the first thing a user runs on a new radar.
//
// Reads a .pcap/.pcapng (optionally .gz) through CaptureReader and NavicoStream and summarises
// it as one JSON object (field names documented in the plugin README): radar type and spoke
// header variant, spoke and revolution counts, rotation period, range settings, heading, the
// reports seen and their decoded values, beacons, and every rejected datagram by reason.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/stream.hpp"

namespace pelorus::radar_simrad {

struct RadarInfo {
  bool read_ok = false;
  std::string error;  // read error, unsupported radar, or "no Navico radar traffic"
  bool supported = false;
  std::string file, format;
  bool compressed = false;
  uint32_t link_type = 0;
  CaptureStats capture;
  double duration_s = 0;
  RadarType radar_type = RadarType::kUnknown;
  HeaderVariant header_variant = HeaderVariant::kAuto;
  StreamCounters stream;
  uint64_t spokes_a = 0, spokes_b = 0;
  uint64_t revolutions_complete = 0;
  double rotation_period_s = 0;            // median over complete revolutions
  double rotation_period_mean_s = 0;       // mean wrap-to-wrap interval over all wraps
  uint64_t revolution_starts = 0;          // angle wraps seen
  std::vector<uint32_t> range_settings_m;  // distinct, ascending, floor(metres)
  uint32_t range_changes = 0;
  std::optional<uint16_t> heading_raw;  // first heading field seen
  bool heading_valid = false, heading_true = false;
  uint32_t heading_distinct = 0;
  std::map<std::string, uint64_t> report_types;  // "01C4/18" -> count
  Report last;                                   // merged last-seen decoded report fields
  uint64_t beacons = 0;
  std::optional<Beacon> beacon;
};

RadarInfo analyse_capture(const std::string& path, HeaderVariant variant = HeaderVariant::kAuto);
std::string radar_info_json(const RadarInfo& info);
// Process exit code for `pelorus radar-info`: 0 supported radar found, 2 unreadable file,
// 3 unsupported radar or no radar traffic.
int radar_info_exit_code(const RadarInfo& info);

}  // namespace pelorus::radar_simrad
