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
  std::string error;  // read error, damaged tail, or "no Navico radar traffic"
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
  Report last_by_channel[2];                     // the same per channel (dual range A/B)
  uint64_t reports_by_channel[2] = {0, 0};
  uint64_t revolutions_by_channel[2] = {0, 0};
  double period_by_channel[2] = {0, 0};
  // Median number of accepted spokes in a complete revolution (0 if none was complete).
  uint32_t spokes_per_revolution_measured = 0;
  uint8_t sample_bits = 0;  // of the spoke lines seen (0 = none)
  // HALO: what identified it, Doppler samples (4-bit codes 15/14 while the channel's 08C4
  // reports Doppler on), and the MFD's heading/navigation/speed packets.
  std::string halo_evidence;
  uint64_t doppler_approaching[2] = {0, 0}, doppler_receding[2] = {0, 0};
  uint64_t spokes_with_doppler[2] = {0, 0};
  std::optional<HaloNavPacket> last_heading_packet, last_navigation_packet, last_speed_packet;
  uint64_t beacons = 0;
  std::optional<Beacon> beacon;
};

// Groups to decode besides the well-known and beacon-announced ones: a HALO capture that starts
// after the radar's beacon (ip 0 = not given).
struct CaptureGroups {
  Endpoint data[2], report[2];  // [Channel]
  bool any() const { return data[0].ip || data[1].ip || report[0].ip || report[1].ip; }
  void add_to(NavicoStream& s) const;
};

RadarInfo analyse_capture(const std::string& path, HeaderVariant variant = HeaderVariant::kAuto,
                          const CaptureGroups& groups = {});
std::string radar_info_json(const RadarInfo& info);
// Process exit code for `pelorus radar-info`: 0 Navico radar traffic found, 2 unreadable file,
// 3 no Navico radar traffic.
int radar_info_exit_code(const RadarInfo& info);

}  // namespace pelorus::radar_simrad
