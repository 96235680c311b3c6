#include "pelorus/radar_simrad/navico.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pelorus::radar_simrad {
namespace {

uint16_t le16(const uint8_t* p) {
  return uint16_t(p[0] | (p[1] << 8));
}
uint32_t le32(const uint8_t* p) {
  return uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16) | (uint32_t(p[3]) << 24);
}
void put16(uint8_t* p, uint16_t v) {
  p[0] = uint8_t(v);
  p[1] = uint8_t(v >> 8);
}
void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(v >> (8 * i));
}

// Fixed-size ASCII / UTF-16LE fields: stop at the first NUL, keep printable ASCII only so the
// strings are safe to put into JSON and logs.
std::string ascii_field(const uint8_t* p, size_t n) {
  std::string s;
  for (size_t i = 0; i < n && p[i] != 0; ++i)
    s.push_back((p[i] >= 32 && p[i] < 127) ? char(p[i]) : '?');
  return s;
}
std::string utf16_field(const uint8_t* p, size_t chars) {
  std::string s;
  for (size_t i = 0; i < chars; ++i) {
    uint16_t c = le16(p + 2 * i);
    if (c == 0) break;
    s.push_back((c >= 32 && c < 127) ? char(c) : '?');
  }
  return s;
}

// Packed address: IPv4 in network order, then port big-endian (socketutil.h PackedAddress).
Endpoint packed_address(const uint8_t* p) {
  return Endpoint{(uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3],
                  uint16_t((p[4] << 8) | p[5])};
}
void put_packed_address(uint8_t* p, const Endpoint& e) {
  p[0] = uint8_t(e.ip >> 24);
  p[1] = uint8_t(e.ip >> 16);
  p[2] = uint8_t(e.ip >> 8);
  p[3] = uint8_t(e.ip);
  p[4] = uint8_t(e.port >> 8);
  p[5] = uint8_t(e.port);
}

constexpr uint8_t kFrameHeader[kFrameHeaderLen] = {0x01, 0x00, 0x00, 0x00, 0x00, 0x20, 0x00, 0x02};

}  // namespace

const char* radar_type_name(RadarType t) {
  switch (t) {
    case RadarType::kBR24:
      return "BR24";
    case RadarType::k3G:
      return "3G";
    case RadarType::k4G:
      return "4G";
    case RadarType::kHalo:
      return "HALO";
    default:
      return "unknown";
  }
}

const char* header_variant_name(HeaderVariant v) {
  switch (v) {
    case HeaderVariant::kBR24:
      return "BR24";
    case HeaderVariant::kGen3Plus:
      return "4G";
    default:
      return "auto";
  }
}

const char* reject_name(Reject r) {
  switch (r) {
    case Reject::kShortDatagram:
      return "short_datagram";
    case Reject::kFrameHeader:
      return "frame_header";
    case Reject::kSpokeCountMismatch:
      return "spoke_count_mismatch";
    case Reject::kSpokeHeaderLength:
      return "spoke_header_length";
    case Reject::kSpokeStatus:
      return "spoke_status";
    case Reject::kSpokeMarker:
      return "spoke_marker";
    case Reject::kAngleOutOfRange:
      return "angle_out_of_range";
    case Reject::kRangeInvalid:
      return "range_invalid";
    case Reject::kReportMarker:
      return "report_marker";
    case Reject::kReportLength:
      return "report_length";
    case Reject::kBeaconMarker:
      return "beacon_marker";
    case Reject::kUnsupportedRadar:
      return "unsupported_radar";
    case Reject::kNavMarker:
      return "nav_marker";
    case Reject::kNavLength:
      return "nav_length";
    default:
      return "?";
  }
}

uint64_t RejectCounters::total() const {
  uint64_t t = 0;
  for (auto v : n) t += v;
  return t;
}
void RejectCounters::merge(const RejectCounters& o) {
  for (size_t i = 0; i < kRejectCount; ++i) n[i] += o.n[i];
}

uint32_t Spoke::bearing_index() const {
  return ((uint32_t(angle_raw) + (heading_raw & 0x0FFFu)) / 2u) % kSpokesPerRev;
}

double range_br24_m(uint32_t raw24) {
  return double(raw24 & 0xFFFFFFu) * 10.0 / std::sqrt(2.0);
}

double range_gen3_m(uint16_t largerange, uint16_t smallrange) {
  if (largerange == 0x80) {
    if (smallrange == 0xFFFF) return 0.0;
    return smallrange / 4.0;
  }
  // HALO formula; on a 4G smallrange is 32768 whenever largerange != 0x80, so it equals x64.
  return double(largerange) * double(smallrange) / 512.0;
}

std::pair<uint16_t, uint16_t> encode_range_gen3(double range_m) {
  // Short ranges keep 0.25 m resolution like a real 4G; long ones go to the x64 form.
  if (!(range_m > 0.0)) return {0x80, 0xFFFF};
  if (range_m * 4.0 <= 65534.0) return {0x80, uint16_t(std::lround(range_m * 4.0))};
  long large = std::lround(range_m / 64.0);
  large = std::clamp(large, 1L, 65535L);
  if (large == 0x80) large = 0x81;  // 0x80 is the escape for the short form
  return {uint16_t(large), 32768};
}

uint32_t encode_range_br24(double range_m) {
  long raw = std::lround(range_m * std::sqrt(2.0) / 10.0);
  return uint32_t(std::clamp(raw, 1L, 0xFFFFFFL));
}

std::optional<Reject> decode_spoke_frame(std::span<const uint8_t> d, HeaderVariant variant,
                                         SpokeFrame& frame, RejectCounters& counters) {
  frame.count = 0;
  frame.lines = 0;
  frame.sample_bits = 4;
  if (d.size() < kFrameHeaderLen + kSpokeLineLen) return Reject::kShortDatagram;
  // Only byte 0 is known to be constant across all models we have seen; the remaining bytes
  // match kFrameHeader in every capture, but radar_pi does not check them, so neither do we
  // beyond the first byte.
  if (d[0] != kFrameHeader[0]) return Reject::kFrameHeader;
  const size_t body = d.size() - kFrameHeaderLen;
  size_t line_len = kSpokeLineLen;
  if (body % kSpokeLineLen == 0 && body / kSpokeLineLen <= kMaxSpokesPerFrame) {
    frame.sample_bits = 4;
  } else if (body % kSpokeLineLen8 == 0 && body / kSpokeLineLen8 <= kMaxSpokesPerFrame) {
    frame.sample_bits = 8;
    line_len = kSpokeLineLen8;
  } else {
    return Reject::kSpokeCountMismatch;
  }
  frame.lines = uint32_t(body / line_len);

  // Resolve the layout once per frame from its first line (all lines of a frame come from one
  // radar, so mixing is itself a marker error caught per line below).
  const uint8_t* first = d.data() + kFrameHeaderLen;
  HeaderVariant v = variant;
  if (v == HeaderVariant::kAuto) {
    v = (first[4] == 0x00 && first[5] == 0x44 && first[6] == 0x0d && first[7] == 0x0e)
            ? HeaderVariant::kBR24
            : HeaderVariant::kGen3Plus;
  }
  frame.variant = v;

  for (uint32_t i = 0; i < frame.lines; ++i) {
    const uint8_t* h = d.data() + kFrameHeaderLen + size_t(i) * line_len;
    if (h[0] != kSpokeHeaderLen) {
      counters.add(Reject::kSpokeHeaderLength);
      continue;
    }
    if (h[1] != 0x02 && h[1] != 0x12) {
      counters.add(Reject::kSpokeStatus);
      continue;
    }
    Spoke s;
    s.status = h[1];
    s.sample_bits = frame.sample_bits;
    s.scan_number = le16(h + 2);
    s.angle_raw = le16(h + 8);
    s.heading_raw = le16(h + 10);
    if (v == HeaderVariant::kBR24) {
      if (!(h[4] == 0x00 && h[5] == 0x44 && h[6] == 0x0d && h[7] == 0x0e)) {
        counters.add(Reject::kSpokeMarker);
        continue;
      }
      s.range_raw = le32(h + 12) & 0xFFFFFFu;
      s.range_m = range_br24_m(s.range_raw);
    } else {
      if (!(h[4] == 0x00 && h[5] == 0x44)) {
        counters.add(Reject::kSpokeMarker);
        continue;
      }
      const uint16_t large = le16(h + 6), small = le16(h + 12);
      s.range_raw = (uint32_t(large) << 16) | small;
      s.range_m = range_gen3_m(large, small);
      s.rotation = le16(h + 14);
    }
    if (s.angle_raw >= kRawAnglesPerRev) {
      counters.add(Reject::kAngleOutOfRange);
      continue;
    }
    if (!(s.range_m > 0.0)) {
      counters.add(Reject::kRangeInvalid);
      continue;
    }
    s.heading_valid = heading_raw_valid(s.heading_raw);
    s.heading_true = s.heading_valid && (s.heading_raw & kHeadingTrueFlag);
    s.data = h + kSpokeHeaderLen;
    frame.spokes[frame.count++] = s;
  }
  return std::nullopt;
}

namespace {

// 1024 levels (clamped to 15) -> 512 bytes, low nibble first. The samples and the datagram never
// overlap; saying so (restrict) and a fixed trip count let the compiler vectorise the loop.
void pack_samples(const uint8_t* __restrict in, uint8_t* __restrict out) {
  for (size_t k = 0; k < kSpokeDataLen; ++k) {
    const uint8_t lo = in[2 * k] < 15 ? in[2 * k] : 15;
    const uint8_t hi = in[2 * k + 1] < 15 ? in[2 * k + 1] : 15;
    out[k] = uint8_t(lo | (hi << 4));
  }
}

}  // namespace

void unpack_samples(const uint8_t* packed, uint8_t* out, uint8_t scale) {
  // One table look-up per byte (both nibbles) instead of two multiplies: every simulated and
  // replayed spoke passes through here (~730 spokes per simulated second).
  struct Pairs {
    uint16_t v[256];
    explicit Pairs(uint8_t scale) {
      for (int b = 0; b < 256; ++b) {
        const uint8_t two[2] = {uint8_t((b & 0x0F) * scale), uint8_t((b >> 4) * scale)};
        std::memcpy(&v[b], two, 2);
      }
    }
  };
  auto run = [&](const uint16_t* pair) {
    for (size_t i = 0; i < kSpokeDataLen; ++i) std::memcpy(out + 2 * i, &pair[packed[i]], 2);
  };
  if (scale == 17) {  // the RadarSpokes scale (level x 17); other scales build their table
#if defined(__SSE2__)
    // level x 17 == level | level << 4 for a 4-bit level: split, interleave, duplicate nibbles.
    const __m128i low = _mm_set1_epi8(0x0F);
    for (size_t i = 0; i < kSpokeDataLen; i += 16) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(packed + i));
      const __m128i lo = _mm_and_si128(v, low);
      const __m128i hi = _mm_and_si128(_mm_srli_epi16(v, 4), low);
      __m128i a = _mm_unpacklo_epi8(lo, hi), b = _mm_unpackhi_epi8(lo, hi);
      a = _mm_or_si128(a, _mm_slli_epi16(a, 4));
      b = _mm_or_si128(b, _mm_slli_epi16(b, 4));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i), a);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 2 * i + 16), b);
    }
    return;
#endif
    static const Pairs by17(17);
    run(by17.v);
    return;
  }
  const Pairs other(scale);
  run(other.v);
}

void unpack_spoke(const Spoke& s, uint8_t* out, uint8_t scale) {
  if (s.sample_bits == 8) {
    for (size_t i = 0; i < kSamplesPerSpoke; ++i) out[i] = uint8_t((s.data[i] >> 4) * scale);
    return;
  }
  unpack_samples(s.data, out, scale);
}

std::pair<uint16_t, uint16_t> encode_range_halo(double range_m) {
  // The HALO capture sends largerange = metres with smallrange = 512 (x1). Ranges that are not
  // whole metres, short ones and exactly 0x80 m (the short-form escape) use the quarter-metre
  // form while it can hold them, so an encoded range decodes to the same value.
  if (!(range_m > 0.0)) return {0x80, 0xFFFF};
  const long m = std::lround(range_m);
  const bool whole = std::abs(range_m - double(m)) < 1e-6;
  if ((!whole || m <= 0x80) && range_m * 4.0 <= 65534.0)
    return {0x80, uint16_t(std::lround(range_m * 4.0))};
  return {uint16_t(std::clamp(m, 0x81L, 65535L)), 512};
}

void encode_halo_spoke_frame(std::span<const SpokeIn> spokes, uint8_t sample_bits, uint16_t time_ms,
                             std::vector<uint8_t>& out) {
  const bool wide = sample_bits == 8;
  const size_t line = wide ? kSpokeLineLen8 : kSpokeLineLen;
  const size_t n = std::min<size_t>(spokes.size(), kMaxSpokesPerFrame);
  const size_t base = out.size();
  out.resize(base + kFrameHeaderLen + n * line, 0);
  uint8_t* p = out.data() + base;
  std::memcpy(p, kFrameHeader, kFrameHeaderLen);
  p[5] = uint8_t(n);
  for (size_t i = 0; i < n; ++i) {
    const SpokeIn& s = spokes[i];
    uint8_t* h = p + kFrameHeaderLen + i * line;
    h[0] = kSpokeHeaderLen;
    h[1] = 0x02;
    put16(h + 2, uint16_t(0x1000 | (s.scan_number & 0x0FFF)));  // as captured: 12-bit counter
    h[4] = 0x00;
    h[5] = 0x44;
    auto [large, small] = encode_range_halo(s.range_m);
    put16(h + 6, large);
    put16(h + 8, uint16_t(s.angle_raw % kRawAnglesPerRev));
    put16(h + 10, s.heading_raw);
    put16(h + 12, small);
    put16(h + 14, time_ms);
    uint8_t* data = h + kSpokeHeaderLen;
    if (!s.samples) continue;
    if (wide) {
      std::memcpy(data, s.samples, kSpokeDataLen8);
    } else {
      pack_samples(s.samples, data);
    }
  }
}

void encode_spoke_frame(std::span<const SpokeIn> spokes, HeaderVariant variant,
                        std::vector<uint8_t>& out) {
  const size_t n = std::min<size_t>(spokes.size(), kMaxSpokesPerFrame);
  const size_t base = out.size();
  out.resize(base + kFrameHeaderLen + n * kSpokeLineLen, 0);
  uint8_t* p = out.data() + base;
  std::memcpy(p, kFrameHeader, kFrameHeaderLen);
  p[5] = uint8_t(n);  // observed 0x20 for 32 lines; keep it consistent for other counts
  for (size_t i = 0; i < n; ++i) {
    const SpokeIn& s = spokes[i];
    uint8_t* h = p + kFrameHeaderLen + i * kSpokeLineLen;
    h[0] = kSpokeHeaderLen;
    h[1] = 0x02;
    put16(h + 2, s.scan_number);
    h[4] = 0x00;
    h[5] = 0x44;
    put16(h + 8, uint16_t(s.angle_raw % kRawAnglesPerRev));
    put16(h + 10, s.heading_raw);
    if (variant == HeaderVariant::kBR24) {
      h[6] = 0x0d;
      h[7] = 0x0e;
      put32(h + 12, encode_range_br24(s.range_m));
    } else {
      auto [large, small] = encode_range_gen3(s.range_m);
      put16(h + 6, large);
      put16(h + 12, small);
      put16(h + 14, s.scan_number);
      put32(h + 16, 0xFFFFFFFFu);
    }
    if (s.samples) pack_samples(s.samples, h + kSpokeHeaderLen);
  }
}

// ---- reports ------------------------------------------------------------------------------

const char* power_state_name(PowerState s) {
  switch (s) {
    case PowerState::kOff:
      return "off";
    case PowerState::kStandby:
      return "standby";
    case PowerState::kTransmit:
      return "transmit";
    case PowerState::kWarmingUp:
      return "warming_up";
    default:
      return "unknown";
  }
}

std::string Report::label() const {
  char b[32];
  std::snprintf(b, sizeof b, "%02X%02X/%u", id, kind, length);
  return b;
}

RadarType radar_type_from_code(uint8_t code) {
  switch (code) {
    case 0x0F:
      return RadarType::kBR24;
    case 0x08:
      return RadarType::k3G;
    case 0x01:
      return RadarType::k4G;
    case 0x00:
      return RadarType::kHalo;
    default:
      return RadarType::kUnknown;
  }
}

std::optional<Reject> decode_report(std::span<const uint8_t> d, Report& r) {
  r = Report{};
  if (d.size() < 2) return Reject::kShortDatagram;
  r.id = d[0];
  r.kind = d[1];
  r.length = uint32_t(d.size());
  // BR24 F5 family and the HALO's 3-byte C6 messages (11 C6 00): layout unknown, accepted,
  // undecoded.
  if (r.kind == 0xF5 || r.kind == 0xC6) return std::nullopt;
  if (r.kind != 0xC4) return Reject::kReportMarker;
  const uint8_t* p = d.data();
  const size_t n = d.size();
  switch (r.id) {
    case 0x01:
      if (n != 18) return Reject::kReportLength;
      r.status_raw = p[2];
      switch (p[2]) {
        case 0:
          r.power = PowerState::kOff;
          break;
        case 1:
          r.power = PowerState::kStandby;
          break;
        case 2:
          r.power = PowerState::kTransmit;
          break;
        case 5:
          r.power = PowerState::kWarmingUp;
          break;
        default:
          r.power = PowerState::kUnknown;
          break;
      }
      break;
    case 0x02:
      if (n != 99) return Reject::kReportLength;
      r.range_dm = le32(p + 2);
      r.mode = p[7];
      r.gain_auto = le32(p + 8) > 0;
      r.gain = p[12];
      r.sea_auto = p[13];
      r.sea = le32(p + 17);
      r.rain = p[22];
      r.interference_rejection = p[34];
      r.target_expansion = p[38];
      r.target_boost = p[42];
      break;
    case 0x03:
      if (n != 129) return Reject::kReportLength;
      r.radar_type_code = p[2];
      r.operating_hours = le32(p + 34);
      r.firmware_date = utf16_field(p + 58, 16);
      r.firmware_time = utf16_field(p + 90, 16);
      break;
    case 0x04:
      if (n != 66) return Reject::kReportLength;
      r.bearing_alignment_ddeg = int16_t(le16(p + 6));
      r.parking_angle_ddeg = le16(p + 8);
      r.antenna_height_mm = le16(p + 10);
      r.accent_light = p[19];
      break;
    case 0x06: {
      if (n != 68 && n != 74) return Reject::kReportLength;
      r.name = ascii_field(p + 6, std::min<size_t>(30, n - 6));
      std::array<Report::Sector, 4> z{};
      const size_t at = n == 68 ? 36 : 42;
      for (size_t i = 0; i < 4; ++i) {
        const uint8_t* q = p + at + 5 * i;
        z[i].enabled = q[0] != 0;
        z[i].start_ddeg = le16(q + 1);
        z[i].end_ddeg = le16(q + 3);
      }
      r.no_transmit = z;
      break;
    }
    case 0x08:
      if (n != 18 && n != 21 && n != 22 && n != 24) return Reject::kReportLength;
      r.sea_state = p[2];
      r.local_ir = p[3];
      r.scan_speed = p[4];
      r.sidelobe_auto = p[5];
      r.sidelobe = p[9];
      r.noise_rejection = p[12];
      r.target_separation = p[13];
      r.halo_sea = p[14];
      r.halo_sea_auto = int8_t(p[15]);
      if (n >= 21) {
        r.doppler_mode = p[18];
        r.doppler_speed_cms = le16(p + 19);
      }
      break;
    case 0x12:
      if (n != 66) return Reject::kReportLength;
      r.serial = ascii_field(p + 2, 12);
      break;
    default:
      return std::nullopt;  // valid C4 marker, unknown id: accepted and counted as undecoded
  }
  r.decoded = true;
  return std::nullopt;
}

std::vector<uint8_t> encode_status_report(PowerState s) {
  std::vector<uint8_t> d(18, 0);
  d[0] = 0x01;
  d[1] = 0xC4;
  switch (s) {
    case PowerState::kOff:
      d[2] = 0;
      break;
    case PowerState::kStandby:
      d[2] = 1;
      break;
    case PowerState::kTransmit:
      d[2] = 2;
      break;
    case PowerState::kWarmingUp:
      d[2] = 5;
      break;
    default:
      d[2] = 0xFF;
      break;
  }
  return d;
}

std::vector<uint8_t> encode_settings_report(uint32_t range_dm, bool gain_auto, uint8_t gain,
                                            uint8_t sea_auto, uint32_t sea, uint8_t rain,
                                            uint8_t interference_rejection) {
  std::vector<uint8_t> d(99, 0);
  d[0] = 0x02;
  d[1] = 0xC4;
  put32(d.data() + 2, range_dm);
  put32(d.data() + 8, gain_auto ? 1 : 0);
  d[12] = gain;
  d[13] = sea_auto;
  put32(d.data() + 17, sea);
  d[22] = rain;
  d[34] = interference_rejection;
  return d;
}

// ---- beacon -------------------------------------------------------------------------------

std::string Endpoint::str() const {
  char b[32];
  std::snprintf(b, sizeof b, "%u.%u.%u.%u:%u", ip >> 24, (ip >> 16) & 255, (ip >> 8) & 255,
                ip & 255, port);
  return b;
}

bool Beacon::serial_looks_halo() const {
  if (serial.empty() || serial[0] != '1') return true;
  if (serial.size() < 2) return false;
  const char c = serial[1];
  return c == '2' || (c >= '5' && c <= '9');
}

std::optional<Reject> decode_beacon(std::span<const uint8_t> d, Beacon& b) {
  b = Beacon{};
  // addrReportA ends at byte 114: anything shorter cannot tell us where the radar sends.
  if (d.size() < 114) return Reject::kShortDatagram;
  if (d[0] != 0x01 || d[1] != 0xB2) return Reject::kBeaconMarker;
  const uint8_t* p = d.data();
  b.length = uint32_t(d.size());
  b.serial = ascii_field(p + 2, 16);
  b.radar = packed_address(p + 18);
  b.a = {packed_address(p + 88), packed_address(p + 98), packed_address(p + 108)};
  if (d.size() > 150)
    b.b =
        ChannelAddresses{packed_address(p + 124), packed_address(p + 134), packed_address(p + 144)};
  return std::nullopt;
}

std::vector<uint8_t> encode_beacon(const Beacon& b) {
  std::vector<uint8_t> d(222, 0);
  d[0] = 0x01;
  d[1] = 0xB2;
  std::memcpy(d.data() + 2, b.serial.data(), std::min<size_t>(16, b.serial.size()));
  put_packed_address(d.data() + 18, b.radar);
  put_packed_address(d.data() + 46, make_endpoint(236, 6, 7, 22, 6694));
  put_packed_address(d.data() + 88, b.a.data);
  put_packed_address(d.data() + 98, b.a.send);
  put_packed_address(d.data() + 108, b.a.report);
  const ChannelAddresses bb = b.b.value_or(default_addresses(RadarType::k4G, Channel::kB));
  put_packed_address(d.data() + 124, bb.data);
  put_packed_address(d.data() + 134, bb.send);
  put_packed_address(d.data() + 144, bb.report);
  return d;
}

ChannelAddresses default_addresses(RadarType type, Channel ch) {
  if (type == RadarType::k4G && ch == Channel::kB)
    return {make_endpoint(236, 6, 7, 13, 6657), make_endpoint(236, 6, 7, 14, 6658),
            make_endpoint(236, 6, 7, 15, 6659)};
  return {make_endpoint(236, 6, 7, 8, 6678), make_endpoint(236, 6, 7, 10, 6680),
          make_endpoint(236, 6, 7, 9, 6679)};
}

// ---- commands -----------------------------------------------------------------------------

std::vector<Datagram> cmd_transmit(bool on) {
  return {Datagram{0x00, 0xC1, 0x01}, Datagram{0x01, 0xC1, uint8_t(on ? 1 : 0)}};
}

std::vector<Datagram> cmd_keep_alive(uint32_t call) {
  std::vector<Datagram> v{Datagram{0xA0, 0xC1}};
  if (call % 4 == 0) {
    v.push_back({0x03, 0xC2});
    v.push_back({0x04, 0xC2});
    v.push_back({0x05, 0xC2});
    v.push_back({0x0A, 0xC2});
  }
  return v;
}

Datagram cmd_range(double range_m) {
  const double m = std::clamp(std::isfinite(range_m) ? range_m : 50.0, 50.0, 72704.0);
  Datagram d{0x03, 0xC1, 0, 0, 0, 0};
  put32(d.data() + 2, uint32_t(std::lround(m * 10.0)));
  return d;
}

namespace {
uint8_t pct_to_level(int pct) {
  pct = std::clamp(pct, 0, 100);
  return uint8_t(std::min(255, (pct + 1) * 255 / 100));
}
Datagram cmd_06c1(uint8_t sub, bool automatic, uint8_t level) {
  return Datagram{0x06, 0xC1, sub, 0, 0, 0, uint8_t(automatic ? 1 : 0), 0, 0, 0, level};
}
}  // namespace

Datagram cmd_gain(bool automatic, int pct) {
  return cmd_06c1(0x00, automatic, pct_to_level(pct));
}
Datagram cmd_sea(bool automatic, int pct) {
  return cmd_06c1(0x02, automatic, pct_to_level(pct));
}
Datagram cmd_rain(int pct) {
  return cmd_06c1(0x04, false, pct_to_level(pct));
}
Datagram cmd_interference_rejection(uint8_t level) {
  return Datagram{0x08, 0xC1, std::min<uint8_t>(level, 3)};
}
Datagram cmd_beacon_query() {
  return Datagram{0x01, 0xB1};
}

Command decode_command(std::span<const uint8_t> d) {
  Command c;
  if (d.size() < 2) return c;
  if (d[1] == 0xC2) {
    c.kind = Command::Kind::kReportRequest;
    c.value = d[0];
    return c;
  }
  if (d[1] != 0xC1) return c;
  switch (d[0]) {
    case 0x00:
      if (d.size() == 3) c.kind = Command::Kind::kTransmitPrepare;
      break;
    case 0x01:
      if (d.size() == 3) {
        c.kind = Command::Kind::kTransmit;
        c.on = d[2] != 0;
      }
      break;
    case 0xA0:
      if (d.size() == 2) c.kind = Command::Kind::kKeepAlive;
      break;
    case 0x03:
      if (d.size() == 6) {
        c.kind = Command::Kind::kRange;
        c.value = le32(d.data() + 2);
      }
      break;
    case 0x06:
      if (d.size() == 11) {
        c.automatic = d[6] != 0;
        c.value = d[10];
        if (d[2] == 0x00) c.kind = Command::Kind::kGain;
        if (d[2] == 0x02) c.kind = Command::Kind::kSea;
        if (d[2] == 0x04) c.kind = Command::Kind::kRain;
      }
      break;
    case 0x08:
      if (d.size() == 3) {
        c.kind = Command::Kind::kInterferenceRejection;
        c.value = d[2];
      }
      break;
    case 0x11:  // HALO sea: mode (last byte 01), manual value (02), auto offset (04)
      if (d.size() == 6) {
        c.kind = Command::Kind::kHaloSea;
        c.automatic = d[2] != 0;
        c.on = d[5] == 0x01;  // true = the mode datagram
        c.value = d[5] == 0x04 ? uint32_t(int32_t(int8_t(d[4]))) : d[3];
      }
      break;
    case 0x12:
    case 0x0F:
    case 0x10:
    case 0x23:
      if (d.size() == 3) {
        c.kind = d[0] == 0x12   ? Command::Kind::kTargetExpansionHalo
                 : d[0] == 0x0F ? Command::Kind::kScanSpeed
                 : d[0] == 0x10 ? Command::Kind::kMode
                                : Command::Kind::kDoppler;
        c.value = d[2];
      }
      break;
    case 0x24:
      if (d.size() == 4) {
        c.kind = Command::Kind::kDopplerSpeed;
        c.value = le16(d.data() + 2);
      }
      break;
    case 0x0D:
      if (d.size() == 7) {
        c.kind = Command::Kind::kNoTransmitEnable;
        c.sector = d[2];
        c.on = d[6] != 0;
      }
      break;
    case 0xC0:
      if (d.size() == 11) {
        c.kind = Command::Kind::kNoTransmitSector;
        c.sector = d[2];
        c.on = d[6] != 0;
        c.start_ddeg = int16_t(le16(d.data() + 7));
        c.end_ddeg = int16_t(le16(d.data() + 9));
      }
      break;
    default:
      break;
  }
  return c;
}

}  // namespace pelorus::radar_simrad
