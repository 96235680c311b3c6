// Navico HALO extras on top of the Gen3+ codec in navico.hpp: Doppler sample codes, the
// heading / navigation / speed packets an MFD sends to the radar, and the HALO control set.
//
// A HALO speaks the 4G protocol for spokes and reports, on groups its beacon announces
// (236.6.9.51:7059 and up in the bundled capture instead of 236.6.7.8:6678). With Doppler on it
// reuses the two top 4-bit sample values as marks: 15 = approaching, 14 = receding (only 15 in
// the "approaching only" mode), so intensity then tops out at 13. The MFD feeds the radar its
// heading and speed over ground (the radar needs them to subtract own motion from Doppler);
// those packets are decoded here so that a capture or a live network can be reported fully.
// Everything is pure byte work, bounds-checked like navico.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "pelorus/radar_simrad/navico.hpp"

namespace pelorus::radar_simrad {

// 08C4 byte 18 and the 23 C1 command: which Doppler marks the radar puts into its samples.
enum class DopplerMode : uint8_t { kOff = 0, kBoth = 1, kApproaching = 2 };
const char* doppler_mode_name(DopplerMode m);
// Unknown codes (> 2) read as kOff: a sample is never classified on a guess.
DopplerMode doppler_mode_from_code(uint8_t code);

// Radial motion class of one sample (relative to the water-stabilised radar, as the HALO
// measures it): approaching = closing faster than the speed threshold, receding = opening faster.
enum class DopplerClass : uint8_t { kNone = 0, kApproaching = 1, kReceding = 2 };
const char* doppler_class_name(DopplerClass c);
// `level` on the 4-bit scale (0..15).
inline DopplerClass doppler_class(uint8_t level, DopplerMode m) {
  if (m == DopplerMode::kOff) return DopplerClass::kNone;
  if (level == 15) return DopplerClass::kApproaching;
  if (level == 14 && m == DopplerMode::kBoth) return DopplerClass::kReceding;
  return DopplerClass::kNone;
}
inline constexpr uint8_t kDopplerApproachingLevel = 15;
inline constexpr uint8_t kDopplerRecedingLevel = 14;
inline constexpr uint16_t kDopplerSpeedMaxCms = 1594;  // largest threshold radar_pi accepts

// ---- Doppler in the framework's radar messages ---------------------------------------------
// RadarSpokes and RadarPlots have a `flags` word per spoke / plot; these bits are how Doppler
// travels in them (pelorus.msg.RadarSpokes/1 and RadarPlots/1 unchanged).
// Spoke: samples carry HALO Doppler codes (level 15 -> 255 approaching; level 14 -> 238 receding
// unless kSpokeFlagDopplerApproachingOnly); bits 16..31 = the radar's speed threshold in cm/s.
inline constexpr uint32_t kSpokeFlagDoppler = 1u << 1;
inline constexpr uint32_t kSpokeFlagDopplerApproachingOnly = 1u << 2;
// Plot: bit 0 approaching, bit 1 receding, bit 2 the plot was measured with Doppler on (set
// without bits 0/1 = static: below the threshold); bit 3 inside a guard zone; bits 16..31 = the
// radial speed bound (cm/s) the class implies: |v_radial| > bound for approaching/receding,
// |v_radial| <= bound for static.
inline constexpr uint32_t kPlotFlagApproaching = 1u << 0;
inline constexpr uint32_t kPlotFlagReceding = 1u << 1;
inline constexpr uint32_t kPlotFlagDopplerMeasured = 1u << 2;
inline constexpr uint32_t kPlotFlagGuardZone = 1u << 3;
inline uint32_t speed_bits(uint16_t cms) {
  return uint32_t(cms) << 16;
}
inline uint16_t speed_from_flags(uint32_t flags) {
  return uint16_t(flags >> 16);
}

// ---- MFD -> radar packets -----------------------------------------------------------------

// 239.238.55.73:7527 ("NKOE" + 00 01 90 02, 72 bytes); subtype at 36 selects heading (12 F1)
// or navigation (02 F8). Layout as in radar_pi's halo_heading_packet / halo_navigation_packet.
inline constexpr Endpoint kHaloInfoGroup = make_endpoint(239, 238, 55, 73, 7527);
inline constexpr size_t kHaloInfoLen = 72;
// The speed packet (01 D3 01 00 00 00, 23 bytes) goes to the radar's speed groups
// (236.6.7.20:6690 / 236.6.7.15:6005 by default; the HALO beacon announces others).
inline constexpr size_t kHaloSpeedLen = 23;

struct HaloNavPacket {
  enum class Kind : uint8_t { kHeading, kNavigation, kSpeed, kOther } kind = Kind::kOther;
  uint16_t counter = 0;     // big-endian at 8 (info packets)
  uint64_t epoch_ms = 0;    // milliseconds since 1970 at 40 (info packets)
  int16_t heading_raw = 0;  // heading packet, 65-66, 0.1 deg
  uint16_t cog_raw = 0;     // navigation packet 66-67 (63488 = 360 deg); speed packet 14-15
  uint16_t sog_raw = 0;     // navigation packet 68-69 (0.01 m/s); speed packet 6-7
  double heading_deg() const { return heading_raw * 0.1; }
  double cog_deg() const { return cog_raw * 360.0 / 63488.0; }  // navigation packet scale
  double sog_mps() const { return sog_raw * 0.01; }             // navigation packet scale
};
// Info packet (heading/navigation; other subtypes decode as kOther). Rejects: kShortDatagram,
// kNavMarker (no NKOE / preamble), kNavLength (not 72 bytes).
std::optional<Reject> decode_halo_info(std::span<const uint8_t> d, HaloNavPacket& out);
// Speed packet. Rejects: kShortDatagram, kNavMarker, kNavLength.
std::optional<Reject> decode_halo_speed(std::span<const uint8_t> d, HaloNavPacket& out);
// Encoders (for the simulator's MFD side and the tests).
Datagram encode_halo_heading(double heading_deg, uint16_t counter, uint64_t epoch_ms);
Datagram encode_halo_navigation(double cog_deg, double sog_mps, uint16_t counter,
                                uint64_t epoch_ms);
// Doppler-capable HALO reports: 08C4/22 with mode and threshold, 06C4/74 with name and sectors.
Datagram encode_halo_advanced_report(DopplerMode mode, uint16_t speed_cms, uint8_t scan_speed);
Datagram encode_halo_name_report(const std::string& name, std::span<const Report::Sector> sectors);
Datagram encode_model_report(uint8_t type_code);  // 03C4/129

// ---- HALO control commands ----------------------------------------------------------------
// Modes of the 10 C1 command (radar_pi / mayara): custom, harbour, offshore, weather, bird.
enum class HaloMode : uint8_t { kCustom = 0, kHarbour = 1, kOffshore = 2, kWeather = 4, kBird = 5 };
const char* halo_mode_name(HaloMode m);
std::optional<HaloMode> parse_halo_mode(const std::string& s);

Datagram cmd_halo_mode(HaloMode m);
// 11 C1: HALO sea clutter, two datagrams (radar_pi's captured MFD traffic): the mode, then the
// value. Manual (value = 0..100 %): `11 C1 00 00 00 01`, `11 C1 00 v v 02`. Automatic (value =
// offset -50..50): `11 C1 01 00 00 01`, `11 C1 01 max(0,v) v 04` (v as i8).
std::vector<Datagram> cmd_halo_sea(bool automatic, int value);
Datagram cmd_doppler(DopplerMode m);                // 23 C1 v
Datagram cmd_doppler_speed(double speed_mps);       // 24 C1 + u16 LE cm/s (0..15.94 m/s)
Datagram cmd_scan_speed(uint8_t level);             // 0F C1 v (0 normal, 1 fast)
Datagram cmd_target_expansion_halo(uint8_t level);  // 12 C1 v (0..2)
// No-transmit sector s (0..3): `0D C1 s 00 00 00 en`, then, when enabled,
// `C0 C1 s 00 00 00 01 start end` (deci-degrees relative to the bow, i16 LE).
std::vector<Datagram> cmd_no_transmit_sector(uint8_t sector, bool enabled, double start_deg,
                                             double end_deg);

}  // namespace pelorus::radar_simrad
