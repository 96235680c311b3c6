// Navico (Simrad BR24 / 3G / 4G / HALO) Ethernet radar protocol: pure byte-level codec.
//
// This is the part of the radar driver that knows the wire format and nothing else: no sockets,
// no files, no framework. It decodes spoke frames (8-byte frame header + N x 536-byte spoke lines,
// BR24 and Gen3+ spoke headers), the C4-type reports, the 01B2 locator beacon, and encodes the
// control commands and spoke frames (the simulator and the tests produce real datagrams with it).
// Every malformed input is rejected with a reason from `Reject`, counted in `RejectCounters`;
// decoders only ever read inside the span they are given.
//
// Angles on the wire are on a 4096 scale per revolution; the radar delivers 2048 spokes per
// revolution (a 4G sends even raw angles, the HALO capture odd ones). Range encodings differ
// between BR24 and Gen3+, see range_br24_m() / range_gen3_m(). HALO uses the Gen3+ spoke
// header; its extras (Doppler sample codes, reports, heading/navigation packets, commands) are
// in halo.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pelorus::radar_simrad {

// Numbering matches pel_radar_spokes_t::radar_type.
enum class RadarType : uint8_t { kUnknown = 0, kBR24 = 1, k3G = 2, k4G = 3, kHalo = 4 };
const char* radar_type_name(RadarType t);

// Which spoke-header layout a frame uses. kAuto picks BR24 when bytes 4..7 are the BR24 mark
// `00 44 0d 0e` and Gen3+ otherwise (the 3G capture proves a "3G" can send BR24 headers, so the
// radar type alone does not decide it).
enum class HeaderVariant : uint8_t { kAuto = 0, kBR24 = 1, kGen3Plus = 2 };
const char* header_variant_name(HeaderVariant v);

inline constexpr uint32_t kRawAnglesPerRev = 4096;
inline constexpr uint32_t kSpokesPerRev = 2048;
inline constexpr uint32_t kSamplesPerSpoke = 1024;
inline constexpr size_t kFrameHeaderLen = 8;
inline constexpr size_t kSpokeHeaderLen = 24;
inline constexpr size_t kSpokeDataLen = 512;  // 1024 samples x 4 bits
inline constexpr size_t kSpokeLineLen = kSpokeHeaderLen + kSpokeDataLen;
// One byte per sample. Every capture and public decoder we know of carries 4-bit lines; the
// 8-bit line is accepted so that a radar sending full-depth video is decoded, not refused. The
// datagram length decides (8 + n*536 or 8 + n*1048: no length is both for n <= 120).
inline constexpr size_t kSpokeDataLen8 = 1024;
inline constexpr size_t kSpokeLineLen8 = kSpokeHeaderLen + kSpokeDataLen8;
inline constexpr uint32_t kMaxSpokesPerFrame = 120;  // radar_pi's radar_frame_pkt upper bound
inline constexpr uint32_t kNominalSpokesPerFrame = 32;

// Why an input was refused. Datagram-level reasons reject the whole datagram; spoke-level
// reasons (kSpoke*) reject one line inside an otherwise good frame.
enum class Reject : uint8_t {
  kShortDatagram = 0,   // shorter than the smallest valid message of its kind
  kFrameHeader,         // frame header bytes are not a Navico spoke frame header
  kSpokeCountMismatch,  // length is not 8 + n*536 (or 8 + n*1048) with 1 <= n <= 120
  kSpokeHeaderLength,   // spoke line header length byte != 0x18
  kSpokeStatus,         // spoke status not 0x02 / 0x12
  kSpokeMarker,         // BR24 mark 00 44 0d 0e or Gen3+ 00 44 missing
  kAngleOutOfRange,     // raw angle >= 4096
  kRangeInvalid,        // range field decodes to 0 / not representable
  kReportMarker,        // byte 1 is neither 0xC4 nor 0xF5
  kReportLength,        // a known report id with a length radar_pi does not accept
  kBeaconMarker,        // not 01 B2
  kUnsupportedRadar,    // a spoke frame on a 236.6/16 group no beacon announced
  kNavMarker,           // HALO heading/navigation/speed packet without its marker
  kNavLength,           // HALO heading/navigation/speed packet of the wrong length
  kCount
};
inline constexpr size_t kRejectCount = static_cast<size_t>(Reject::kCount);
const char* reject_name(Reject r);

struct RejectCounters {
  std::array<uint64_t, kRejectCount> n{};
  void add(Reject r) { ++n[static_cast<size_t>(r)]; }
  uint64_t operator[](Reject r) const { return n[static_cast<size_t>(r)]; }
  uint64_t total() const;
  void merge(const RejectCounters& o);
};

// ---- spokes -------------------------------------------------------------------------------

struct Spoke {
  uint16_t angle_raw = 0;    // 0..4095, clockwise from the bow
  uint16_t heading_raw = 0;  // as sent; see heading_valid
  bool heading_valid = false;
  bool heading_true = false;  // 0x4000 flag: true (not magnetic) heading
  uint8_t status = 0;
  uint8_t sample_bits = 4;  // 4: `data` holds 512 packed bytes; 8: 1024 bytes, one per sample
  uint16_t scan_number = 0;
  uint16_t rotation = 0;          // Gen3+ only
  uint32_t range_raw = 0;         // BR24: low 24 bits; Gen3+: (largerange << 16) | smallrange
  double range_m = 0.0;           // range of the far edge of sample 1023
  const uint8_t* data = nullptr;  // 512 packed (or 1024 8-bit) bytes inside the datagram

  uint32_t spoke_index() const { return angle_raw / 2u; }  // 0..2047
  // Bearing index on the 2048 scale, (angle + heading)/2 like radar_pi; only if heading_valid.
  uint32_t bearing_index() const;
  double heading_deg() const { return (heading_raw & 0x0FFF) * 360.0 / kRawAnglesPerRev; }
};

struct SpokeFrame {
  HeaderVariant variant = HeaderVariant::kAuto;  // the layout actually used
  uint8_t sample_bits = 4;                       // 4 or 8, from the datagram length
  uint32_t lines = 0;                            // spoke lines in the datagram
  uint32_t count = 0;                            // accepted spokes in `spokes`
  std::array<Spoke, kMaxSpokesPerFrame> spokes;
};

// Decodes one spoke datagram. Returns nullopt on success (frame.count may still be 0 when every
// line was bad) or the datagram-level reason. Spoke-level rejects are added to `counters`.
std::optional<Reject> decode_spoke_frame(std::span<const uint8_t> datagram, HeaderVariant variant,
                                         SpokeFrame& frame, RejectCounters& counters);

// Expands 512 packed bytes into 1024 samples (low nibble first), each nibble x `scale`
// (1 keeps 0..15, 17 maps to 0..255).
void unpack_samples(const uint8_t* packed, uint8_t* out, uint8_t scale = 1);
// The spoke's 1024 samples on the 4-bit scale (8-bit lines: value >> 4), each x `scale`.
void unpack_spoke(const Spoke& s, uint8_t* out, uint8_t scale = 1);

double range_br24_m(uint32_t raw24);
double range_gen3_m(uint16_t largerange, uint16_t smallrange);
// Nearest Gen3+ encoding of a range (used by the simulator); returns {largerange, smallrange}.
std::pair<uint16_t, uint16_t> encode_range_gen3(double range_m);
uint32_t encode_range_br24(double range_m);

inline constexpr uint16_t kHeadingTrueFlag = 0x4000;
inline bool heading_raw_valid(uint16_t h) {
  return (h & ~(kHeadingTrueFlag | 0x0FFF)) == 0;
}

// One spoke to encode: 1024 samples of 0..15 (values above 15 are clipped).
struct SpokeIn {
  uint16_t angle_raw = 0;
  uint16_t heading_raw = 0x8000;  // invalid unless set
  double range_m = 0.0;
  uint16_t scan_number = 0;
  const uint8_t* samples = nullptr;  // kSamplesPerSpoke values
};
// Appends a complete frame datagram (frame header + lines) to `out`.
void encode_spoke_frame(std::span<const SpokeIn> spokes, HeaderVariant variant,
                        std::vector<uint8_t>& out);
// The same in the HALO form seen on the wire: Gen3+ header, range as largerange = metres with
// smallrange 512 (encode_range_halo), a millisecond counter in the rotation field; samples are
// 4-bit (values 14/15 are the Doppler codes when Doppler is on) or 8-bit (0..255).
void encode_halo_spoke_frame(std::span<const SpokeIn> spokes, uint8_t sample_bits, uint16_t time_ms,
                             std::vector<uint8_t>& out);
std::pair<uint16_t, uint16_t> encode_range_halo(double range_m);

// ---- reports ------------------------------------------------------------------------------

enum class PowerState : uint8_t { kUnknown = 0, kOff, kStandby, kTransmit, kWarmingUp };
const char* power_state_name(PowerState s);

// A decoded report. Only the fields the report id carries are set.
struct Report {
  uint8_t id = 0;    // byte 0
  uint8_t kind = 0;  // byte 1: 0xC4 or 0xF5
  uint32_t length = 0;
  bool decoded = false;  // a known (id, length) pair; false = valid marker, fields unknown
  std::optional<PowerState> power;
  std::optional<uint8_t> status_raw;
  std::optional<uint32_t> range_dm;
  std::optional<uint8_t> mode;
  std::optional<bool> gain_auto;
  std::optional<uint8_t> gain;
  std::optional<uint8_t> sea_auto;
  std::optional<uint32_t> sea;
  std::optional<uint8_t> rain;
  std::optional<uint8_t> interference_rejection;
  std::optional<uint8_t> target_expansion;
  std::optional<uint8_t> target_boost;
  std::optional<uint8_t> radar_type_code;  // 03C4 byte 2
  std::optional<uint32_t> operating_hours;
  std::optional<std::string> firmware_date, firmware_time, name, serial;
  std::optional<int16_t> bearing_alignment_ddeg;
  std::optional<uint16_t> parking_angle_ddeg;
  std::optional<uint16_t> antenna_height_mm;
  std::optional<uint8_t> accent_light;
  std::optional<uint8_t> sea_state, local_ir, scan_speed, sidelobe_auto, sidelobe, noise_rejection,
      target_separation;
  // HALO: 08C4 bytes 14/15 (sea, auto-sea offset) and, in the 21+ byte forms, 18 (Doppler
  // mode: 0 off, 1 approaching+receding, 2 approaching) and 19-20 (speed threshold, cm/s).
  std::optional<uint8_t> halo_sea;
  std::optional<int8_t> halo_sea_auto;
  std::optional<uint8_t> doppler_mode;
  std::optional<uint16_t> doppler_speed_cms;
  // 06C4: the four no-transmit sectors (angles in deci-degrees, relative to the bow).
  struct Sector {
    bool enabled = false;
    uint16_t start_ddeg = 0, end_ddeg = 0;
  };
  std::optional<std::array<Sector, 4>> no_transmit;
  // "01C4/18" style label.
  std::string label() const;
};
std::optional<Reject> decode_report(std::span<const uint8_t> datagram, Report& out);
// 03C4 byte 2 -> radar type (0x0F BR24, 0x08 3G, 0x01 4G/new 3G, 0x00 HALO).
RadarType radar_type_from_code(uint8_t code);

// Report encoders (the simulator plays the radar's side): 01C4/18 status and 02C4/99 settings.
std::vector<uint8_t> encode_status_report(PowerState s);
std::vector<uint8_t> encode_settings_report(uint32_t range_dm, bool gain_auto, uint8_t gain,
                                            uint8_t sea_auto, uint32_t sea, uint8_t rain,
                                            uint8_t interference_rejection);

// ---- locator beacon -----------------------------------------------------------------------

struct Endpoint {
  uint32_t ip = 0;  // host byte order, e.g. 0xEC060708 = 236.6.7.8
  uint16_t port = 0;
  bool operator==(const Endpoint&) const = default;
  std::string str() const;
};
inline constexpr Endpoint make_endpoint(uint8_t a, uint8_t b, uint8_t c, uint8_t d, uint16_t port) {
  return Endpoint{(uint32_t(a) << 24) | (uint32_t(b) << 16) | (uint32_t(c) << 8) | d, port};
}

struct ChannelAddresses {
  Endpoint data, send, report;
};
struct Beacon {
  std::string serial;
  Endpoint radar;  // addr0
  ChannelAddresses a;
  std::optional<ChannelAddresses> b;  // only dual-range radars (length > 150)
  uint32_t length = 0;
  bool serial_looks_halo() const;  // radar_pi's serial heuristic
};
std::optional<Reject> decode_beacon(std::span<const uint8_t> datagram, Beacon& out);
// Encodes a 222-byte 4G-style beacon (for the simulator / tests).
std::vector<uint8_t> encode_beacon(const Beacon& b);

// Well-known groups (radar_pi br24type.h/br4g[ab]type.h, NavicoLocate.cpp).
enum class Channel : uint8_t { kA = 0, kB = 1 };
ChannelAddresses default_addresses(RadarType type, Channel ch);
inline constexpr Endpoint kBeaconGen3 = make_endpoint(236, 6, 7, 5, 6878);
inline constexpr Endpoint kBeaconBR24 = make_endpoint(236, 6, 7, 4, 6768);

// ---- commands -----------------------------------------------------------------------------

using Datagram = std::vector<uint8_t>;
std::vector<Datagram> cmd_transmit(bool on);
// Call once per second with an incrementing counter: every 4th call also requests reports.
std::vector<Datagram> cmd_keep_alive(uint32_t call_counter);
Datagram cmd_range(double range_m);          // 50..72704 m, clamped
Datagram cmd_gain(bool automatic, int pct);  // pct 0..100
Datagram cmd_sea(bool automatic, int pct);
Datagram cmd_rain(int pct);
Datagram cmd_interference_rejection(uint8_t level);  // 0..3
Datagram cmd_beacon_query();                         // 01 B1

// Decoded view of a command datagram (the simulator's radar side and the tests use it).
struct Command {
  enum class Kind : uint8_t {
    kUnknown,
    kTransmitPrepare,
    kTransmit,
    kKeepAlive,
    kReportRequest,
    kRange,
    kGain,
    kSea,
    kRain,
    kInterferenceRejection,
    // HALO set (halo.hpp)
    kHaloSea,
    kTargetExpansionHalo,
    kScanSpeed,
    kMode,
    kDoppler,
    kDopplerSpeed,
    kNoTransmitEnable,
    kNoTransmitSector
  } kind = Kind::kUnknown;
  uint8_t sector = 0;                    // no-transmit sector 0..3
  int16_t start_ddeg = 0, end_ddeg = 0;  // no-transmit sector angles
  bool automatic = false;
  bool on = false;
  uint32_t value = 0;  // range dm, raw 0..255 level, IR/mode/Doppler level, threshold, request id
};
Command decode_command(std::span<const uint8_t> datagram);

}  // namespace pelorus::radar_simrad
